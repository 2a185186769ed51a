//! `report.html`: the suite's `report.md` as one self-contained page to open
//! in a browser: the same Markdown rendered by `pulldown-cmark`, every
//! figure inlined as its SVG, a side bar to each manoeuvre, tables sorted
//! by a click on a column (a few lines of inline script), and a content
//! security policy that forbids any network load.

use std::path::Path;

use pulldown_cmark::{CowStr, Event, Options, Parser, Tag, TagEnd, html};

use crate::report::output::OutputError;
use crate::suite::summary::SuiteSummary;

/// The page's style: a fixed side bar, readable tables, figures at page width.
const STYLE: &str = "body{font-family:sans-serif;margin:0;color:#111;background:#fff}\
nav{position:fixed;top:0;left:0;bottom:0;width:15rem;overflow:auto;background:#f3f4f6;\
padding:1rem;box-sizing:border-box;font-size:.9rem}nav a{display:block;padding:.15rem 0;\
color:#1d4ed8;text-decoration:none}nav h2{font-size:1rem;margin:.2rem 0 .6rem}\
main{margin-left:15rem;padding:1rem 2rem;max-width:110rem}table{border-collapse:collapse;\
margin:.5rem 0 1rem;font-size:.85rem}th,td{border:1px solid #d1d5db;padding:.2rem .45rem}\
th{background:#e5e7eb}th.sortable{cursor:pointer}th[aria-sort=ascending]::after{content:' ▲'}\
th[aria-sort=descending]::after{content:' ▼'}figure{margin:1rem 0}figure svg{max-width:100%;\
height:auto;border:1px solid #e5e7eb}figcaption{font-size:.8rem;color:#555}code{font-size:.85em}";

/// Sorting: a click on a header cell sorts the body rows by that column,
/// numbers as numbers (a leading number is the key), the rest as text; a
/// second click reverses. Marks the body `data-ready` when set up.
const SCRIPT: &str = "(function(){\
function key(t){var s=t.trim().replace(/\\u2212/g,'-');\
return /^[-+]?(\\d|\\.\\d)/.test(s)?parseFloat(s):null;}\
document.querySelectorAll('table').forEach(function(table){\
var head=table.tHead,body=table.tBodies[0];if(!head||!body)return;\
var cells=head.rows[0].cells;\
Array.prototype.forEach.call(cells,function(th,col){\
th.classList.add('sortable');th.tabIndex=0;\
th.addEventListener('click',function(){\
var asc=th.getAttribute('aria-sort')!=='ascending';\
Array.prototype.forEach.call(cells,function(o){o.removeAttribute('aria-sort');});\
th.setAttribute('aria-sort',asc?'ascending':'descending');\
var rows=Array.prototype.slice.call(body.rows);\
rows.sort(function(a,b){\
var x=a.cells[col]?a.cells[col].textContent:'',y=b.cells[col]?b.cells[col].textContent:'';\
var p=key(x),q=key(y);var c=(p!==null&&q!==null)?p-q:x.localeCompare(y);\
return asc?c:-c;});\
rows.forEach(function(r){body.appendChild(r);});});});});\
document.body.setAttribute('data-ready','1');})();";

/// No network: styles and scripts inline only, images only as data.
const CSP: &str =
    "default-src 'none'; style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:";

/// A heading's anchor as GitHub makes it (lower case; letters, digits, `-`
/// and `_` kept; spaces to `-`), so the Markdown's `(#name)` links hold.
pub fn slug(text: &str) -> String {
    text.trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// Escape text for HTML.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The figure at `dest` (relative to `out`) as inline markup: its SVG
/// without the XML prolog, captioned with its file name.
fn inline_figure(out: &Path, dest: &str) -> Result<String, OutputError> {
    let path = out.join(dest);
    let svg = std::fs::read_to_string(&path).map_err(|source| OutputError::Io {
        path: path.clone(),
        action: "read the figure to inline it in report.html",
        source,
    })?;
    let start = svg.find("<svg").unwrap_or(0);
    Ok(format!(
        "<figure>{}<figcaption>{}</figcaption></figure>",
        &svg[start..],
        escape(dest)
    ))
}

/// Give every heading its GitHub anchor (repeats get `-1`, `-2`, …) and
/// replace every image by its inline SVG.
fn transform<'a>(events: Vec<Event<'a>>, out: &Path) -> Result<Vec<Event<'a>>, OutputError> {
    let mut seen: Vec<String> = Vec::new();
    let mut result = Vec::with_capacity(events.len());
    let mut i = 0;
    while i < events.len() {
        match &events[i] {
            Event::Start(Tag::Heading { level, .. }) => {
                let end = (i..events.len())
                    .find(|&j| matches!(events[j], Event::End(TagEnd::Heading(_))))
                    .unwrap_or(events.len());
                let text: String = events[i..end]
                    .iter()
                    .filter_map(|e| match e {
                        Event::Text(t) | Event::Code(t) => Some(t.as_ref()),
                        _ => None,
                    })
                    .collect();
                let base = slug(&text);
                let n = seen.iter().filter(|s| **s == base).count();
                seen.push(base.clone());
                let id = if n == 0 { base } else { format!("{base}-{n}") };
                result.push(Event::Start(Tag::Heading {
                    level: *level,
                    id: Some(CowStr::from(id)),
                    classes: Vec::new(),
                    attrs: Vec::new(),
                }));
                i += 1;
            }
            Event::Start(Tag::Image { dest_url, .. }) => {
                result.push(Event::Html(CowStr::from(inline_figure(out, dest_url)?)));
                while i < events.len() && !matches!(events[i], Event::End(TagEnd::Image)) {
                    i += 1;
                }
                i += 1;
            }
            e => {
                result.push(e.clone());
                i += 1;
            }
        }
    }
    Ok(result)
}

/// The page of `markdown` (the suite's report.md), its figures read from
/// `out`, with a side bar to each manoeuvre of `s`.
pub fn report_html(s: &SuiteSummary, markdown: &str, out: &Path) -> Result<String, OutputError> {
    let events: Vec<Event> = Parser::new_ext(markdown, Options::ENABLE_TABLES).collect();
    let mut body = String::new();
    html::push_html(&mut body, transform(events, out)?.into_iter());
    let title = markdown
        .lines()
        .find_map(|l| l.strip_prefix("# "))
        .unwrap_or("report");
    let mut nav = String::from("<nav><h2>Manoeuvres</h2>");
    for m in &s.manoeuvres {
        nav.push_str(&format!(
            "<a href=\"#{}\">{}</a>",
            escape(&slug(&m.name)),
            escape(&m.name)
        ));
    }
    nav.push_str("</nav>");
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
<meta http-equiv=\"Content-Security-Policy\" content=\"{CSP}\">\
<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
<title>{}</title><style>{STYLE}</style></head>\n<body>{nav}\n<main>\n{body}</main>\n\
<script>{SCRIPT}</script></body></html>\n",
        escape(title)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: GitHub's heading anchors (the index's `(#name)` links).
    /// Bug caught: a manoeuvre link that points nowhere.
    #[test]
    fn slugs_match_github_anchors() {
        assert_eq!(slug("accel_mu03_rwd"), "accel_mu03_rwd");
        assert_eq!(slug("Model against model"), "model-against-model");
        assert_eq!(
            slug("Root locus (symbolic, 2–40 m/s)"),
            "root-locus-symbolic-240-ms"
        );
    }

    /// Reference: the page's contract (inline SVG in place of the image,
    /// unique anchors, no external reference). Bug caught: an `<img>` left
    /// pointing at a file, or two sections with one anchor.
    #[test]
    fn images_become_inline_svg_and_anchors_are_unique() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("figures")).unwrap();
        std::fs::write(
            dir.path().join("figures/a.svg"),
            "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>",
        )
        .unwrap();
        let md = "# T\n\n## m\n\n### Runs\n\n## n\n\n### Runs\n\n![a](figures/a.svg)\n\n| a | b |\n|---|---|\n| 1 | 2 |\n";
        let s: SuiteSummary = SuiteSummary {
            vehicle_file: String::new(),
            models: Vec::new(),
            reference_model: String::new(),
            symbolic_options: symbolic::Options::default(),
            manoeuvres: Vec::new(),
            root_locus: Vec::new(),
            root_locus_failures: Vec::new(),
            steady_family: None,
            family_modes: Vec::new(),
            multibody_root_locus: Vec::new(),
            toroidal_root_locus: Vec::new(),
            roll_sweep: Vec::new(),
            figures: Vec::new(),
        };
        let h = report_html(&s, md, dir.path()).unwrap();
        assert!(h.contains("<figure><svg"), "{h}");
        assert!(!h.contains("<img") && !h.contains("<?xml"), "{h}");
        assert!(
            h.contains("id=\"runs\"") && h.contains("id=\"runs-1\""),
            "{h}"
        );
        assert!(h.contains("<table>") && h.contains("<thead>"), "{h}");
        assert!(report_html(&s, "![b](figures/missing.svg)", dir.path()).is_err());
    }
}
