//! Tables and prose for people: aligned plain text for a terminal, or Markdown for
//! `summary.md`.

use crate::report::Form;

/// Printed prose as Markdown, for `summary.md`. Markdown would join consecutive lines into one
/// paragraph, so each line becomes its own paragraph; a line indented by two spaces continues
/// the one before (a hard line break), or, after a line ending in `:`, is an item of a list.
/// A leading `*`, `-`, `+`, `#` or `>` is escaped so that a footnote stays text.
pub fn prose_markdown(text: &str) -> String {
    let escape = |line: &str| {
        if line.starts_with(['*', '-', '+', '#', '>']) {
            format!("\\{line}")
        } else {
            line.to_owned()
        }
    };
    let mut out = String::new();
    let mut lines = text.lines().peekable();
    while let Some(line) = lines.next() {
        if line.trim().is_empty() {
            continue;
        }
        let mut more = Vec::new();
        while let Some(next) = lines.next_if(|l| l.starts_with("  ") && !l.trim().is_empty()) {
            more.push(escape(next.trim()));
        }
        out.push_str(&escape(line.trim()));
        if line.trim_end().ends_with(':') && !more.is_empty() {
            out.push_str("\n\n");
            for item in &more {
                out.push_str(&format!("- {item}\n"));
            }
        } else {
            for cont in &more {
                out.push_str(&format!("\\\n{cont}"));
            }
            out.push('\n');
        }
        out.push('\n');
    }
    out
}

/// Render rows (the first is the header) as Markdown or aligned text.
pub fn render_rows(rows: &[Vec<String>], form: Form) -> String {
    let mut out = String::new();
    if form == Form::Markdown {
        for (i, row) in rows.iter().enumerate() {
            out.push_str("| ");
            out.push_str(&row.join(" | "));
            out.push_str(" |\n");
            if i == 0 {
                out.push_str(&"|---".repeat(row.len()));
                out.push_str("|\n");
            }
        }
        return out;
    }
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
    let width = |c: usize| {
        rows.iter()
            .filter_map(|r| r.get(c))
            .map(|s| display_width(s))
            .max()
            .unwrap_or(0)
    };
    let widths: Vec<usize> = (0..cols).map(width).collect();
    for row in rows {
        let mut line = String::new();
        for (c, cell) in row.iter().enumerate() {
            let pad = widths[c].saturating_sub(display_width(cell));
            if c < 2 {
                line.push_str(cell);
                line.push_str(&" ".repeat(pad + 2));
            } else {
                line.push_str(&" ".repeat(pad));
                line.push_str(cell);
                line.push_str("  ");
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// Terminal columns taken by `s`: CJK ideographs and full-width forms take two.
fn display_width(s: &str) -> usize {
    s.chars()
        .map(|c| {
            if ('\u{2E80}'..='\u{FFEF}').contains(&c) {
                2
            } else {
                1
            }
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prose_lines_become_paragraphs_breaks_and_lists() {
        let text = "First line,\n  continued.\nEvidence:\n  one\n  two\n\n* a footnote\n";
        assert_eq!(
            prose_markdown(text),
            "First line,\\\ncontinued.\n\nEvidence:\n\n- one\n- two\n\n\\* a footnote\n\n"
        );
    }
}
