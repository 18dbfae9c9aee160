//! `summary.md` renders as the Markdown it means to be. `dragon solve` is run once and its
//! summary parsed with pulldown-cmark (GitHub tables on): every part's heading is there in
//! order, each table is a real table with its header cells and row count, each sentence is a
//! paragraph of its own (nothing swallowed into a table, a code block or a neighbour's
//! paragraph), and a continuation line is a hard break inside its paragraph.

use std::path::Path;
use std::time::Duration;

use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};

mod common;

/// One top-level block of the rendered document, reduced to what the checks need.
#[derive(Debug)]
enum Block {
    Heading(u8, String),
    Paragraph {
        text: String,
        /// Line breaks that Markdown turns into spaces: a line joined to the one before.
        soft_breaks: usize,
        hard_breaks: usize,
        /// `*` or `_` read as emphasis, which no part means to write.
        emphasis: bool,
        images: Vec<String>,
    },
    Table {
        head: Vec<String>,
        rows: Vec<Vec<String>>,
    },
    List(Vec<String>),
    Code(String),
    Other(String),
}

/// The document's top-level blocks.
fn blocks(md: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut depth = 0;
    let mut text = String::new();
    let mut current: Option<Block> = None;
    let mut in_head = false;
    for event in Parser::new_ext(md, Options::ENABLE_TABLES) {
        match event {
            Event::Start(tag) => {
                if depth == 0 {
                    text.clear();
                    current = Some(match &tag {
                        Tag::Heading { level, .. } => Block::Heading(*level as u8, String::new()),
                        Tag::Paragraph => Block::Paragraph {
                            text: String::new(),
                            soft_breaks: 0,
                            hard_breaks: 0,
                            emphasis: false,
                            images: Vec::new(),
                        },
                        Tag::Table(_) => Block::Table {
                            head: Vec::new(),
                            rows: Vec::new(),
                        },
                        Tag::List(_) => Block::List(Vec::new()),
                        Tag::CodeBlock(_) => Block::Code(String::new()),
                        other => Block::Other(format!("{other:?}")),
                    });
                } else {
                    match (&tag, current.as_mut()) {
                        (Tag::TableHead, _) => in_head = true,
                        (Tag::TableRow, Some(Block::Table { rows, .. })) => rows.push(Vec::new()),
                        (Tag::TableCell | Tag::Item, _) => text.clear(),
                        (Tag::Emphasis | Tag::Strong, Some(Block::Paragraph { emphasis, .. })) => {
                            *emphasis = true
                        }
                        (Tag::Image { dest_url, .. }, Some(Block::Paragraph { images, .. })) => {
                            images.push(dest_url.to_string())
                        }
                        _ => {}
                    }
                }
                depth += 1;
            }
            Event::End(tag) => {
                depth -= 1;
                match (tag, current.as_mut()) {
                    (TagEnd::TableHead, _) => in_head = false,
                    (TagEnd::TableCell, Some(Block::Table { head, rows })) => {
                        let cell = std::mem::take(&mut text).trim().to_owned();
                        match rows.last_mut() {
                            Some(row) if !in_head => row.push(cell),
                            _ => head.push(cell),
                        }
                    }
                    (TagEnd::Item, Some(Block::List(items))) => {
                        items.push(std::mem::take(&mut text).trim().to_owned())
                    }
                    _ => {}
                }
                if depth == 0 {
                    let mut block = current.take().expect("a block was open");
                    match &mut block {
                        Block::Heading(_, t)
                        | Block::Paragraph { text: t, .. }
                        | Block::Code(t) => *t = std::mem::take(&mut text).trim().to_owned(),
                        _ => {}
                    }
                    out.push(block);
                }
            }
            Event::Text(t) | Event::Code(t) => text.push_str(&t),
            Event::SoftBreak => {
                text.push(' ');
                if let Some(Block::Paragraph { soft_breaks, .. }) = current.as_mut() {
                    *soft_breaks += 1;
                }
            }
            Event::HardBreak => {
                text.push('\n');
                if let Some(Block::Paragraph { hard_breaks, .. }) = current.as_mut() {
                    *hard_breaks += 1;
                }
            }
            Event::Html(h) | Event::InlineHtml(h) => out.push(Block::Other(h.to_string())),
            Event::Rule => out.push(Block::Other("rule".into())),
            other => text.push_str(&format!("{other:?}")),
        }
    }
    out
}

/// What one block of a part should be.
#[derive(Debug)]
enum Want {
    /// A paragraph starting with this text, with this many hard line breaks.
    Paragraph(&'static str, usize),
    /// A table with these header cells and this many body rows.
    Table(&'static [&'static str], usize),
    /// A list whose items start with these texts.
    List(&'static [&'static str]),
}

/// The handle tables: 7 handles (head, bodies 1, 51, 101, 151, 201, tail rear), x, y, speed.
const HANDLE_ROWS: usize = 21;

/// Why `block` is not what `want` says, if it is not.
fn differs(block: &Block, want: &Want) -> Option<String> {
    match (block, want) {
        (
            Block::Paragraph {
                text, hard_breaks, ..
            },
            Want::Paragraph(start, breaks),
        ) => {
            if !text.starts_with(start) {
                Some(format!("the paragraph should start with `{start}`"))
            } else if hard_breaks != breaks {
                Some(format!("{hard_breaks} hard line breaks, not {breaks}"))
            } else {
                None
            }
        }
        (Block::Table { head, rows }, Want::Table(want_head, want_rows)) => {
            if head != want_head {
                Some(format!("header cells {head:?}, not {want_head:?}"))
            } else if rows.len() != *want_rows {
                Some(format!("{} rows, not {want_rows}", rows.len()))
            } else {
                None
            }
        }
        (Block::List(items), Want::List(starts)) => {
            let ok = items.len() == starts.len()
                && items.iter().zip(*starts).all(|(i, s)| i.starts_with(s));
            (!ok).then(|| format!("list items should start with {starts:?}"))
        }
        _ => Some(format!("should be {want:?}")),
    }
}

#[test]
fn the_summary_renders_as_headings_tables_and_paragraphs() {
    let dir = tempfile::tempdir().unwrap();
    let out = common::dragon_limited(
        dir.path(),
        &["solve", "--out", "res"],
        Duration::from_secs(600),
    )
    .unwrap_or_else(|why| panic!("dragon solve: {why}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let md = std::fs::read_to_string(dir.path().join("res/summary.md")).unwrap();
    let all = blocks(&md);

    // Nothing anywhere is a code block, raw HTML, emphasis read into a `*` or `_`, or a
    // paragraph that took in a line that should have stood alone or been a table row.
    for b in &all {
        let bad = match b {
            Block::Code(code) => Some(format!("a code block: {code}")),
            Block::Other(what) => Some(format!("not a heading, paragraph, table or list: {what}")),
            Block::Paragraph { soft_breaks, .. } if *soft_breaks > 0 => {
                Some("a line joined to the paragraph before it".to_owned())
            }
            Block::Paragraph { emphasis: true, .. } => Some("emphasis".to_owned()),
            Block::Paragraph { text, .. } if text.contains('|') => {
                Some("a table row read as prose".to_owned())
            }
            _ => None,
        };
        if let Some(why) = bad {
            panic!("{why}: {b:?}\nin summary.md:\n{md}");
        }
    }

    assert!(
        matches!(&all[0], Block::Heading(1, t) if t == "bench-dragon: results"),
        "{:?}",
        all[0]
    );
    // The questions run side by side, so the table is introduced by a note on its times.
    assert!(
        matches!(&all[1], Block::Paragraph { text, .. } if text.starts_with("The questions run side by side")),
        "{:?}",
        all[1]
    );
    let Block::Table { head, rows } = &all[2] else {
        panic!("the timing table should follow the note: {:?}", all[2]);
    };
    assert_eq!(head, &["part", "time (ms)", "files"]);
    let names: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(
        names,
        [
            "coil",
            "collide",
            "min-pitch",
            "turn",
            "max-speed",
            "plot",
            "total"
        ]
    );
    for row in rows {
        let ms: f64 = row[1].parse().unwrap_or_else(|_| panic!("time of {row:?}"));
        assert!(ms >= 0.0, "{row:?}");
    }
    assert!(rows[0][2].ends_with("result1.xlsx"), "{:?}", rows[0]);

    let q1: &[&str] = &[
        "handle", "", "0 s", "60 s", "120 s", "180 s", "240 s", "300 s",
    ];
    let q2: &[&str] = &["handle", "", "412.473837682 s"];
    let q4: &[&str] = &["handle", "", "-100 s", "-50 s", "0 s", "50 s", "100 s"];
    let ratios: &[&str] = &["k = r1/r2", "r1 (m)", "r2 (m)", "angle (rad)", "length (m)"];
    let speeds: &[&str] = &["k = r1/r2", "max ratio", "v_max (m/s)", "at t (s)"];
    let parts: [(&str, Vec<Want>); 5] = [
        ("Question 1: coiling in", vec![Want::Table(q1, HANDLE_ROWS)]),
        (
            "Question 2: termination",
            vec![
                Want::Paragraph("Termination time T = 412.473838 s", 0),
                Want::Paragraph("First contact: bench 1 (龙头) and bench 9 (第8节龙身)", 0),
                Want::Paragraph("Head at (1.209931, 1.942784) m", 0),
                Want::Table(q2, HANDLE_ROWS),
            ],
        ),
        (
            "Question 3: minimum pitch",
            vec![
                Want::Paragraph("Minimum pitch for the turnaround circle r = 4.5 m", 0),
                Want::Paragraph("Limiting contact: bench 1 (龙头) and bench 20", 1),
                Want::Paragraph("Evidence that it is exact:", 0),
                Want::List(&[
                    "closest approach on the way",
                    "worst overlap on the way",
                    "overlap at",
                    "scan bracket",
                ]),
            ],
        ),
        (
            "Question 4: turnaround",
            vec![
                Want::Table(&["quantity", "value"], 9),
                Want::Table(ratios, 5),
                Want::Paragraph("No: with the tangent points fixed", 0),
                Want::Paragraph("Shortest passable turn (same tangencies, ratio 2)", 2),
                Want::Paragraph("With equal arcs (k = 1) instead:", 0),
                Want::Paragraph("Shortest passable turn (same tangencies, ratio 1)", 2),
                Want::Table(q4, HANDLE_ROWS),
            ],
        ),
        (
            "Question 5: maximum head speed",
            vec![
                Want::Paragraph("v_max = 1.246266358 m/s (limit 2 m/s)", 0),
                Want::Paragraph("searched head positions", 0),
                Want::Table(speeds, 3),
                Want::Paragraph("* k = 3: the chain cannot follow this turn", 0),
            ],
        ),
    ];

    // The parts, each from its level-2 heading to the next.
    let sections: Vec<(&str, &[Block])> = {
        let starts: Vec<usize> = (0..all.len())
            .filter(|&i| matches!(all[i], Block::Heading(2, _)))
            .collect();
        starts
            .iter()
            .enumerate()
            .map(|(n, &i)| {
                let end = starts.get(n + 1).copied().unwrap_or(all.len());
                let Block::Heading(_, title) = &all[i] else {
                    unreachable!()
                };
                (title.as_str(), &all[i + 1..end])
            })
            .collect()
    };
    let titles: Vec<&str> = sections.iter().map(|s| s.0).collect();
    let mut want_titles: Vec<&str> = parts.iter().map(|p| p.0).collect();
    want_titles.push("Figures");
    assert_eq!(titles, want_titles, "the parts' headings");
    assert_eq!(
        sections.len(),
        want_titles.len(),
        "no part before the first heading"
    );

    for ((title, got), (_, want)) in sections.iter().zip(&parts) {
        for (k, w) in want.iter().enumerate() {
            let Some(block) = got.get(k) else {
                panic!("{title}: block {} missing, wanted {w:?}", k + 1);
            };
            if let Some(why) = differs(block, w) {
                panic!("{title}: block {}: {why}\n  got {block:?}", k + 1);
            }
        }
        assert_eq!(
            got.len(),
            want.len(),
            "{title}: blocks beyond the expected ones: {:?}",
            &got[want.len().min(got.len())..]
        );
    }
    // The question-3 continuation line stays in its sentence's paragraph.
    let q3 = sections[2].1;
    assert!(
        matches!(&q3[1], Block::Paragraph { text, .. } if text.contains("\nat t = 216.33821 s")),
        "{:?}",
        q3[1]
    );

    // Figures: one image to a paragraph, each a PNG that was written.
    let figures = sections[5].1;
    assert!(!figures.is_empty(), "no figures in the summary");
    for b in figures {
        let Block::Paragraph { images, text, .. } = b else {
            panic!("Figures: {b:?} is not a paragraph");
        };
        assert_eq!(images.len(), 1, "Figures: {b:?}");
        assert!(
            images[0].ends_with(".png") && text.ends_with(".png"),
            "{b:?}"
        );
        assert!(
            Path::new(dir.path()).join("res").join(&images[0]).is_file(),
            "{} was not written",
            images[0]
        );
    }
}
