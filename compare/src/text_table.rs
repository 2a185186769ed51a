//! Aligned tables for the terminal and for Markdown logs, whatever the
//! cells' length (model names such as `multibody_equivalent` used to push
//! fixed-width columns out). One layout engine, `comfy-table` (no terminal
//! probing: the same rows give the same text). Uses nothing of the crate.

use comfy_table::{CellAlignment, ContentArrangement, Table, presets};

/// A table: header, rows, and which columns are right-aligned (numbers).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TextTable {
    /// Column titles.
    pub header: Vec<String>,
    /// The rows, each as many cells as the header (short rows are padded).
    pub rows: Vec<Vec<String>>,
    /// Indices of right-aligned columns.
    pub right: Vec<usize>,
}

impl TextTable {
    /// A table with these column titles and no rows.
    pub fn new<S: AsRef<str>>(header: &[S], right: &[usize]) -> Self {
        Self {
            header: header.iter().map(|h| h.as_ref().to_string()).collect(),
            rows: Vec::new(),
            right: right.to_vec(),
        }
    }

    /// Append a row.
    pub fn row<S: AsRef<str>>(&mut self, cells: &[S]) {
        self.rows
            .push(cells.iter().map(|c| c.as_ref().to_string()).collect());
    }

    /// The comfy-table layout of this table under `preset`.
    fn layout(&self, preset: &str, cell: impl Fn(&str) -> String) -> Table {
        let mut t = Table::new();
        t.load_preset(preset)
            .set_content_arrangement(ContentArrangement::Disabled)
            .set_header(self.header.iter().map(|h| cell(h)));
        for r in &self.rows {
            let mut cells: Vec<String> = r.iter().map(|c| cell(c)).collect();
            cells.resize(self.header.len().max(r.len()), String::new());
            t.add_row(cells);
        }
        for &i in &self.right {
            if let Some(c) = t.column_mut(i) {
                c.set_cell_alignment(CellAlignment::Right);
            }
        }
        t
    }

    /// Plain text: columns two spaces apart, a dashed line under the
    /// header, no trailing blanks.
    pub fn plain(&self) -> String {
        let mut t = self.layout(presets::NOTHING, str::to_string);
        for c in t.column_iter_mut() {
            c.set_padding((0, 2));
        }
        let text = t.to_string();
        let lines: Vec<&str> = text
            .lines()
            .map(|l| l.strip_prefix(' ').unwrap_or(l).trim_end())
            .filter(|l| !l.is_empty())
            .collect();
        let mut o = String::new();
        for (k, l) in lines.iter().enumerate() {
            o.push_str(l);
            o.push('\n');
            if k == 0 {
                o.push_str(&"-".repeat(l.chars().count()));
                o.push('\n');
            }
        }
        o
    }

    /// A GitHub-flavoured Markdown table with padded (aligned) columns;
    /// `|` in cells escaped, right-aligned columns marked `---:`.
    pub fn markdown(&self) -> String {
        let t = self.layout(presets::ASCII_MARKDOWN, |s| {
            s.replace('|', "\\|").replace('\n', " ")
        });
        let text = t.to_string();
        let mut o = String::new();
        for (k, l) in text.lines().enumerate() {
            if k == 1 {
                // The separator row `|-----|-----|`: colons for the alignment.
                let parts: Vec<String> = l
                    .trim_matches('|')
                    .split('|')
                    .enumerate()
                    .map(|(i, p)| {
                        if self.right.contains(&i) && p.len() > 1 {
                            format!("{}:", &p[..p.len() - 1])
                        } else {
                            p.to_string()
                        }
                    })
                    .collect();
                o.push('|');
                o.push_str(&parts.join("|"));
                o.push('|');
            } else {
                o.push_str(l.trim_end());
            }
            o.push('\n');
        }
        o
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> TextTable {
        let mut t = TextTable::new(&["model", "max|φ| deg"], &[1]);
        t.row(&["symbolic", "1.00"]);
        t.row(&["multibody_equivalent", "12.50"]);
        t
    }

    /// Reference: alignment by display width (every line of a column starts
    /// at one offset; `φ` is one column wide). Bug caught: a long model name
    /// pushing the next column out (the fixed `{:<10}` widths of old).
    #[test]
    fn plain_columns_line_up_whatever_the_names_length() {
        let p = sample().plain();
        let lines: Vec<&str> = p.lines().collect();
        assert_eq!(lines.len(), 4, "{p}");
        let end = |l: &str| l.chars().count();
        // Right-aligned numbers end in the same column as the header.
        assert_eq!(end(lines[0]), end(lines[2]), "{p}");
        assert_eq!(end(lines[2]), end(lines[3]), "{p}");
        assert!(lines[1].chars().all(|c| c == '-'), "{p}");
        assert!(lines[3].starts_with("multibody_equivalent  "), "{p}");
    }

    /// Reference: GitHub-flavoured Markdown tables (a separator row, `---:`
    /// for right alignment, `\|` inside cells). Bug caught: a cell's `|`
    /// splitting a column, or the separator losing a column.
    #[test]
    fn markdown_is_a_valid_aligned_table() {
        let m = sample().markdown();
        let lines: Vec<&str> = m.lines().collect();
        assert_eq!(lines.len(), 4, "{m}");
        assert!(lines[0].contains("max\\|φ\\| deg"), "{m}");
        assert!(
            lines[1].starts_with("|-") && lines[1].ends_with(":|"),
            "{m}"
        );
        let width = lines[0].chars().count();
        assert!(lines.iter().all(|l| l.chars().count() == width), "{m}");
        assert!(
            lines
                .iter()
                .all(|l| l.matches('|').count() - l.matches("\\|").count() == 3)
        );
    }
}
