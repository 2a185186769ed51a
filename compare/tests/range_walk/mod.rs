//! What the range walks share (issue 24, item 3): the documented range
//! table expanded to concrete field paths of a fixture, the edge values of
//! a range, TOML edits, and the classification of every command's end as
//! `ok`, a named refusal or a named failure, checked for NaN.
#![allow(dead_code)]

pub mod commands;

use std::collections::BTreeMap;

use toml::{Table, Value};
use vehicle::Range;

/// Relative distance of "just inside" and "just outside" from a bound [-]:
/// 0.1 % of the bound, or of the range's width at a zero bound.
pub const EDGE_STEP: f64 = 1e-3;

/// The names a `*` of the range table stands for.
pub const WILDCARDS: &[&str] = &[
    "rear",
    "front",
    "rider",
    "swingarm",
    "fork",
    "longitudinal",
    "lateral",
];

/// Inertia products: optional in the files (0 when absent).
pub const PRODUCTS: &[&str] = &["xy", "xz", "yz"];

/// Every concrete name a range-table pattern stands for (`*` over
/// [`WILDCARDS`], `{a,b}` over its members), unfiltered.
pub fn expand(pattern: &str) -> Vec<String> {
    if let Some(open) = pattern.find('{') {
        let close = open + pattern[open..].find('}').expect("closed brace");
        return pattern[open + 1..close]
            .split(',')
            .flat_map(|alt| {
                expand(&format!(
                    "{}{alt}{}",
                    &pattern[..open],
                    &pattern[close + 1..]
                ))
            })
            .collect();
    }
    if let Some(star) = pattern.find('*') {
        return WILDCARDS
            .iter()
            .flat_map(|w| expand(&format!("{}{w}{}", &pattern[..star], &pattern[star + 1..])))
            .collect();
    }
    vec![pattern.to_string()]
}

/// One segment of a dotted path: a key, or a key and an index into its
/// array (`friction[0]`).
fn segment(p: &str) -> (&str, Option<usize>) {
    match p.split_once('[') {
        Some((key, rest)) => (key, rest.trim_end_matches(']').parse().ok()),
        None => (p, None),
    }
}

/// The value at dotted `path` of `doc` (segments may index an array,
/// `road.friction[0].scale`), if any.
pub fn get<'a>(doc: &'a Table, path: &str) -> Option<&'a Value> {
    let mut t = doc;
    let mut parts = path.split('.').peekable();
    while let Some(p) = parts.next() {
        let (key, index) = segment(p);
        let mut v = t.get(key)?;
        if let Some(i) = index {
            v = v.as_array()?.get(i)?;
        }
        if parts.peek().is_none() {
            return Some(v);
        }
        t = v.as_table()?;
    }
    None
}

/// `doc` with the leaf at dotted `path` set to `x` (its table must exist;
/// segments may index an array, as in [`get`]).
pub fn set(doc: &Table, path: &str, x: f64) -> Table {
    let mut d = doc.clone();
    let (parent, leaf) = path.rsplit_once('.').map_or(("", path), |(p, l)| (p, l));
    let mut t = &mut d;
    if !parent.is_empty() {
        for p in parent.split('.') {
            let (key, index) = segment(p);
            let mut v = t.get_mut(key).expect("parent exists");
            if let Some(i) = index {
                v = v
                    .as_array_mut()
                    .and_then(|a| a.get_mut(i))
                    .expect("indexed parent exists");
            }
            t = v.as_table_mut().expect("parent is a table");
        }
    }
    t.insert(leaf.to_string(), Value::Float(x));
    d
}

/// The concrete fields of `ranges` that `doc` holds (or, for an inertia
/// product, whose tensor it holds), each with its range; and the rows that
/// stand for none of them.
pub fn concrete_fields(
    doc: &Table,
    ranges: &[(&'static str, Range)],
) -> (Vec<(String, Range)>, Vec<&'static str>) {
    let mut fields = Vec::new();
    let mut empty_rows = Vec::new();
    for (pattern, range) in ranges {
        let before = fields.len();
        for name in expand(pattern) {
            let (parent, leaf) = name.rsplit_once('.').unwrap_or(("", &name));
            let held = get(doc, &name).is_some_and(|v| v.is_float() || v.is_integer());
            let product = PRODUCTS.contains(&leaf) && get(doc, parent).is_some_and(Value::is_table);
            if held || product {
                fields.push((name, *range));
            }
        }
        if fields.len() == before {
            empty_rows.push(*pattern);
        }
    }
    (fields, empty_rows)
}

/// Every numeric leaf of `doc` as a dotted path.
pub fn numeric_leaves(doc: &Table) -> Vec<String> {
    fn walk(t: &Table, prefix: &str, out: &mut Vec<String>) {
        for (k, v) in t {
            let name = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            match v {
                Value::Table(t) => walk(t, &name, out),
                Value::Float(_) | Value::Integer(_) => out.push(name),
                _ => {}
            }
        }
    }
    let mut out = Vec::new();
    walk(doc, "", &mut out);
    out
}

/// How far "just inside" or "just outside" lies from `bound` in a range of
/// `width` [unit of the field].
fn step(bound: f64, width: f64) -> f64 {
    EDGE_STEP
        * if bound == 0.0 {
            EDGE_STEP * width
        } else {
            bound.abs()
        }
}

/// The accepted edges of `r`: min, just inside min, just inside max, max.
pub fn inside(r: &Range) -> [(&'static str, f64); 4] {
    let w = r.max - r.min;
    [
        ("min", r.min),
        ("min+", r.min + step(r.min, w)),
        ("max-", r.max - step(r.max, w)),
        ("max", r.max),
    ]
}

/// The refused edges of `r`: just below min, just above max.
pub fn outside(r: &Range) -> [(&'static str, f64); 2] {
    let w = r.max - r.min;
    [
        ("min-", r.min - step(r.min, w)),
        ("max+", r.max + step(r.max, w)),
    ]
}

/// Whether `message` names a field: a backticked name of letters, digits,
/// dots, underscores or indices (`wheels.rear.spin_inertia`,
/// `road.friction[0].scale`).
pub fn names_a_field(message: &str) -> bool {
    message.split('`').skip(1).step_by(2).any(|name| {
        !name.is_empty()
            && name.chars().next().is_some_and(|c| c.is_ascii_lowercase())
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "._[]".contains(c))
    })
}

/// Most significant digits a computed number in a message may show [-]
/// (`vehicle::fmt_value`); a user's value is shown exactly instead.
pub const MESSAGE_DIGITS: usize = 6;

/// The numbers of `message` with more than [`MESSAGE_DIGITS`] significant
/// digits, except those in `exact` (the user's value and the bounds, which
/// are printed exactly as parsed, `vehicle::fmt_exact`).
pub fn long_numbers(message: &str, exact: &[f64]) -> Vec<String> {
    let allowed: Vec<String> = exact.iter().map(|x| vehicle::fmt_exact(*x)).collect();
    message
        .split(|c: char| !(c.is_ascii_digit() || ".eE+-".contains(c)))
        .map(|t| t.trim_end_matches('.').trim_start_matches('+'))
        .filter(|t| t.parse::<f64>().is_ok())
        .filter(|t| {
            let mantissa = t
                .trim_start_matches('-')
                .split(['e', 'E'])
                .next()
                .unwrap_or("");
            let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
            digits.trim_start_matches('0').trim_end_matches('0').len() > MESSAGE_DIGITS
        })
        .filter(|t| {
            !allowed
                .iter()
                .any(|a| a == t.trim_start_matches('-') || a == t)
        })
        .map(String::from)
        .collect()
}

/// Whether `message`, where it shows `` `field` = value``, shows the
/// user's `x` exactly as parsed (`vehicle::fmt_exact`), not rounded to a
/// number that could be the bound it breaks.
pub fn shows_value_exactly(message: &str, field: &str, x: f64) -> bool {
    let key = format!("`{field}` = ");
    message.match_indices(&key).all(|(at, _)| {
        let shown = message[at + key.len()..]
            .split([':', ' ', ','])
            .next()
            .unwrap_or("");
        shown == vehicle::fmt_exact(x)
    })
}

/// Failure messages that say only that something failed, not what: a
/// failure must carry its reason (issue 24, item 2).
pub const REASONLESS: &[&str] = &["the plant's observation is not finite"];

/// How one command on one input ended.
#[derive(Debug, Clone, PartialEq)]
pub enum End {
    /// Ran to the end, every output finite.
    Ok,
    /// Refused before running, with the message.
    Refused(String),
    /// Ran and failed with a status word and its message.
    Failed(String, String),
}

impl End {
    /// A short word for the tally: `ok`, `refused`, or the status.
    pub fn word(&self) -> String {
        match self {
            End::Ok => "ok".into(),
            End::Refused(_) => "refused".into(),
            End::Failed(s, _) => s.clone(),
        }
    }

    /// Why this end breaks the contract, if it does: a refusal that names
    /// no field, a failure without a status or a reason, a number past six
    /// significant digits that is not one of `exact` (the user's value and
    /// the bounds, shown as parsed).
    pub fn fault(&self, exact: &[f64]) -> Option<String> {
        let message = match self {
            End::Ok => "",
            End::Refused(m) | End::Failed(_, m) => m,
        };
        if message.contains("s's ") {
            return Some(format!("a plural's possessive misspelt: {message}"));
        }
        let long = long_numbers(message, exact);
        if !long.is_empty() {
            return Some(format!(
                "numbers past {MESSAGE_DIGITS} digits {long:?}: {message}"
            ));
        }
        match self {
            End::Ok => None,
            End::Refused(m) if !names_a_field(m) => Some(format!("refusal names no field: {m}")),
            End::Refused(_) => None,
            End::Failed(s, m) if s.is_empty() || m.is_empty() => {
                Some(format!("failure without status or message: `{s}` {m}"))
            }
            End::Failed(s, m) if REASONLESS.iter().any(|r| m.contains(r)) => {
                Some(format!("failure `{s}` without a reason: {m}"))
            }
            End::Failed(..) => None,
        }
    }
}

/// Ends counted by command and end word, for the printed tally.
#[derive(Default)]
pub struct Tally(pub BTreeMap<(String, String), usize>);

impl Tally {
    /// Count `end` of `command`.
    pub fn add(&mut self, command: &str, end: &End) {
        *self.0.entry((command.to_string(), end.word())).or_default() += 1;
    }

    /// Print the tally, one line per command.
    pub fn print(&self, what: &str) {
        let mut by_command: BTreeMap<&str, Vec<String>> = BTreeMap::new();
        for ((c, w), n) in &self.0 {
            by_command.entry(c).or_default().push(format!("{w} {n}"));
        }
        for (c, ends) in by_command {
            println!("{what} {c}: {}", ends.join(", "));
        }
    }
}

/// Whether every number of a serializable output is finite (serde_json
/// writes NaN and inf as null).
pub fn all_finite(x: &impl serde::Serialize) -> bool {
    fn finite(v: &serde_json::Value) -> bool {
        match v {
            serde_json::Value::Null => false,
            serde_json::Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
            serde_json::Value::Array(a) => a.iter().all(finite),
            serde_json::Value::Object(o) => o.values().all(finite),
            _ => true,
        }
    }
    serde_json::to_value(x).is_ok_and(|v| finite(&v))
}
