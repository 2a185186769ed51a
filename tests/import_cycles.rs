//! No two files of a crate import each other, directly or round a longer
//! loop (issue 11, item 2). Each crate's module tree is read from its `mod`
//! declarations (from `lib.rs` and, separately, `main.rs`); every path a
//! file names (`use` trees, `crate::…`, `super::…`, `self::…` and paths that
//! start with one of its child modules) is resolved to the file of the
//! deepest module it reaches, and the strongly connected components of the
//! resulting file graph are reported. `mod x;` itself is not an import, and
//! a `super::` inside an inline `mod tests { … }` means the file itself.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The workspace crates whose files are checked.
const CRATES: [&str; 5] = ["vehicle", "symbolic", "multibody", "compare", "fmu"];

/// Files of the circles still open (issue 11). A circle all of whose files
/// are listed is tolerated, not required: drop the entries once those
/// circles are gone. (multibody's `machine` ↔ `observe` ↔ `chatter` and
/// `modes` ↔ `modes::naming` are gone, and so is symbolic's generated
/// evaluation circle: the generated code names only the leaf `types`, the
/// AD passes live in `ad`, which knows nothing of the generated code, and
/// `dynamics` alone dispatches between them.)
const KNOWN: &[&str] = &[];

/// One module: its path below the crate root and its file.
#[derive(Debug)]
struct Module {
    path: Vec<String>,
    file: PathBuf,
}

/// The module tree of the crate rooted at `root` (`lib.rs` or `main.rs`).
fn module_tree(root: &Path) -> Vec<Module> {
    let mut out = Vec::new();
    let mut todo = vec![(Vec::<String>::new(), root.to_path_buf())];
    while let Some((path, file)) = todo.pop() {
        let text = std::fs::read_to_string(&file).unwrap_or_default();
        let name = file.file_name().and_then(|n| n.to_str()).unwrap_or("");
        let dir = if matches!(name, "lib.rs" | "main.rs" | "mod.rs") {
            file.parent().unwrap().to_path_buf()
        } else {
            file.with_extension("")
        };
        for line in text.lines() {
            let l = line.trim();
            let l = l
                .strip_prefix("pub(crate) ")
                .or_else(|| l.strip_prefix("pub(super) "))
                .or_else(|| l.strip_prefix("pub "))
                .unwrap_or(l);
            let Some(child) = l.strip_prefix("mod ").and_then(|r| r.strip_suffix(';')) else {
                continue;
            };
            let child = child.trim().to_string();
            let flat = dir.join(format!("{child}.rs"));
            let nested = dir.join(&child).join("mod.rs");
            let f = if flat.is_file() { flat } else { nested };
            if f.is_file() {
                let mut p = path.clone();
                p.push(child);
                todo.push((p, f));
            }
        }
        out.push(Module { path, file });
    }
    out
}

/// Expand a `use` tree (the text after `use`, without `;`) into full paths.
fn expand_use(tree: &str) -> Vec<Vec<String>> {
    fn split_top(s: &str) -> Vec<&str> {
        let (mut depth, mut start, mut parts) = (0, 0, Vec::new());
        for (i, c) in s.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    parts.push(&s[start..i]);
                    start = i + 1;
                }
                _ => {}
            }
        }
        parts.push(&s[start..]);
        parts
    }
    fn go(prefix: &[String], s: &str, out: &mut Vec<Vec<String>>) {
        let s = s.trim();
        if s.is_empty() {
            return;
        }
        if let Some(inner) = s.strip_prefix('{').and_then(|r| r.strip_suffix('}')) {
            for part in split_top(inner) {
                go(prefix, part, out);
            }
            return;
        }
        if let Some(i) = s.find("::{") {
            let mut p = prefix.to_vec();
            p.extend(s[..i].split("::").map(|x| x.trim().to_string()));
            go(&p, &s[i + 2..], out);
            return;
        }
        let s = s.split(" as ").next().unwrap_or(s);
        let mut p = prefix.to_vec();
        for seg in s.split("::").map(str::trim) {
            if (seg != "self" || p.is_empty()) && seg != "*" {
                p.push(seg.to_string());
            }
        }
        out.push(p);
    }
    let mut out = Vec::new();
    go(&[], tree, &mut out);
    out
}

/// Every path a file names, as written (first segment `crate`, `super`,
/// `self` or a plain name), with whether it sits inside an inline module.
fn named_paths(text: &str) -> Vec<(Vec<String>, bool)> {
    let mut code = String::new();
    for line in text.lines() {
        code.push_str(line.split("//").next().unwrap_or(""));
        code.push('\n');
    }
    let mut out = Vec::new();
    let mut inline_from = usize::MAX;
    let mut offset = 0;
    for line in code.lines() {
        let l = line.trim();
        let l = l
            .strip_prefix("pub(crate) ")
            .or_else(|| l.strip_prefix("pub(super) "))
            .or_else(|| l.strip_prefix("pub "))
            .unwrap_or(l);
        if inline_from == usize::MAX && l.starts_with("mod ") && l.ends_with('{') {
            inline_from = offset;
        }
        offset += line.len() + 1;
    }
    // `use` statements, whole trees.
    let mut rest = code.as_str();
    let mut base = 0;
    while let Some(i) = rest.find("use ") {
        let at = base + i;
        let before = code[..at].chars().last();
        let stmt_start = before.is_none_or(|c| c.is_whitespace() || c == ';' || c == '{');
        if let Some(end) = code[at..].find(';').filter(|_| stmt_start) {
            for p in expand_use(&code[at + 4..at + end]) {
                out.push((p, at > inline_from));
            }
        }
        base = at + 4;
        rest = &code[base..];
    }
    // `crate::…`, `super::…` and `self::…` paths anywhere in the code.
    let bytes = code.as_bytes();
    for start in ["crate::", "super::", "self::"] {
        let mut from = 0;
        while let Some(i) = code[from..].find(start) {
            let at = from + i;
            from = at + start.len();
            if at > 0 && (bytes[at - 1].is_ascii_alphanumeric() || bytes[at - 1] == b'_') {
                continue;
            }
            let tail: String = code[at..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            let p: Vec<String> = tail
                .split("::")
                .filter(|s| !s.is_empty())
                .map(str::to_string)
                .collect();
            out.push((p, at > inline_from));
        }
    }
    out
}

/// The file graph of one crate root: file → files it names.
fn edges(root: &Path) -> BTreeMap<PathBuf, BTreeSet<PathBuf>> {
    let tree = module_tree(root);
    let by_path: BTreeMap<Vec<String>, PathBuf> = tree
        .iter()
        .map(|m| (m.path.clone(), m.file.clone()))
        .collect();
    let mut graph = BTreeMap::new();
    for m in &tree {
        let text = std::fs::read_to_string(&m.file).unwrap_or_default();
        let mut to = BTreeSet::new();
        for (p, inline) in named_paths(&text) {
            let Some(first) = p.first() else { continue };
            let mut abs: Vec<String> = match first.as_str() {
                "crate" => p[1..].to_vec(),
                "super" if inline => [m.path.clone(), p[1..].to_vec()].concat(),
                "super" => {
                    let mut here = m.path.clone();
                    let mut segs = &p[..];
                    while segs.first().is_some_and(|s| s == "super") {
                        here.pop();
                        segs = &segs[1..];
                    }
                    [here, segs.to_vec()].concat()
                }
                "self" => [m.path.clone(), p[1..].to_vec()].concat(),
                child => {
                    let mut c = m.path.clone();
                    c.push(child.to_string());
                    if !by_path.contains_key(&c) {
                        continue;
                    }
                    [m.path.clone(), p.clone()].concat()
                }
            };
            while !abs.is_empty() && !by_path.contains_key(&abs) {
                abs.pop();
            }
            let target = &by_path[&abs];
            if *target != m.file {
                to.insert(target.clone());
            }
        }
        graph.insert(m.file.clone(), to);
    }
    graph
}

/// Strongly connected components with more than one file (Tarjan).
fn circles(graph: &BTreeMap<PathBuf, BTreeSet<PathBuf>>) -> Vec<Vec<PathBuf>> {
    struct T<'g> {
        g: &'g BTreeMap<PathBuf, BTreeSet<PathBuf>>,
        index: BTreeMap<&'g PathBuf, usize>,
        low: BTreeMap<&'g PathBuf, usize>,
        stack: Vec<&'g PathBuf>,
        on: BTreeSet<&'g PathBuf>,
        out: Vec<Vec<PathBuf>>,
    }
    fn visit<'g>(t: &mut T<'g>, v: &'g PathBuf) {
        let n = t.index.len();
        t.index.insert(v, n);
        t.low.insert(v, n);
        t.stack.push(v);
        t.on.insert(v);
        for w in t.g.get(v).into_iter().flatten() {
            let Some((w, _)) = t.g.get_key_value(w) else {
                continue;
            };
            if !t.index.contains_key(w) {
                visit(t, w);
                let lw = t.low[w];
                let lv = t.low.get_mut(v).unwrap();
                *lv = (*lv).min(lw);
            } else if t.on.contains(w) {
                let iw = t.index[w];
                let lv = t.low.get_mut(v).unwrap();
                *lv = (*lv).min(iw);
            }
        }
        if t.low[v] == t.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = t.stack.pop() {
                t.on.remove(w);
                comp.push(w.clone());
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                t.out.push(comp);
            }
        }
    }
    let mut t = T {
        g: graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in graph.keys() {
        if !t.index.contains_key(v) {
            visit(&mut t, v);
        }
    }
    t.out
}

/// The workspace root.
fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every circle of every crate, file paths relative to the workspace root.
fn all_circles() -> Vec<Vec<String>> {
    let ws = root();
    let mut out = Vec::new();
    for krate in CRATES {
        for entry in ["lib.rs", "main.rs"] {
            let f = ws.join(krate).join("src").join(entry);
            if f.is_file() {
                for c in circles(&edges(&f)) {
                    out.push(
                        c.iter()
                            .map(|p| p.strip_prefix(&ws).unwrap_or(p).display().to_string())
                            .collect(),
                    );
                }
            }
        }
    }
    out
}

#[test]
fn no_file_imports_another_that_imports_it() {
    // `IMPORT_CYCLES_DEBUG=vehicle/src/lib.rs` prints that crate's file graph.
    if let Ok(f) = std::env::var("IMPORT_CYCLES_DEBUG") {
        let g = edges(&root().join(&f));
        for (k, v) in &g {
            eprintln!("{} -> {:?}", k.display(), v);
        }
    }
    let found = all_circles();
    for c in &found {
        eprintln!("import circle: {}", c.join(" -> "));
    }
    let unknown: Vec<&Vec<String>> = found
        .iter()
        .filter(|c| !c.iter().all(|f| KNOWN.contains(&f.as_str())))
        .collect();
    assert!(unknown.is_empty(), "import circles: {unknown:?}");
}

/// The detector sees a circle when there is one: a two-file crate whose
/// files name each other, and not when only one names the other.
#[test]
fn the_detector_finds_a_planted_circle() {
    let dir = std::env::temp_dir().join(format!("awd-import-cycles-{}", std::process::id()));
    let src = dir.join("src");
    std::fs::create_dir_all(&src).unwrap();
    std::fs::write(src.join("lib.rs"), "mod a;\nmod b;\n").unwrap();
    std::fs::write(src.join("a.rs"), "use crate::b::B;\npub struct A;\n").unwrap();
    std::fs::write(src.join("b.rs"), "pub struct B(crate::a::A);\n").unwrap();
    let found = circles(&edges(&src.join("lib.rs")));
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(found[0], vec![src.join("a.rs"), src.join("b.rs")]);
    std::fs::write(src.join("b.rs"), "pub struct B;\n").unwrap();
    assert!(circles(&edges(&src.join("lib.rs"))).is_empty());
    // A test module's `super::` is the file itself, not its parent.
    std::fs::write(
        src.join("b.rs"),
        "pub struct B;\n#[cfg(test)]\nmod tests {\n    use super::*;\n}\n",
    )
    .unwrap();
    std::fs::write(src.join("lib.rs"), "mod a;\nmod b;\npub use a::A;\n").unwrap();
    assert!(circles(&edges(&src.join("lib.rs"))).is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}
