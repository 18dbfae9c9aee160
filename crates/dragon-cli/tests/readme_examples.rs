//! The documented examples are what `dragon` prints. Every fenced block of README.md and of
//! each `docs/*.md` whose first line is `$ dragon …` is run with the test binary in a fresh
//! temporary directory (with a copy of `routes/` when the command names a file there), and its
//! stdout is compared with the rest of the block, line by line:
//!
//! - a line that is exactly `...` stands for any number of output lines, none included;
//! - `[..]` inside a line stands for any text within that line;
//! - trailing whitespace on a line, and blank lines at the end, do not matter.
//!
//! The command must exit 0 within [`TIME_LIMIT`]. A block too slow to run here is skipped only
//! when its info string carries [`SKIP_MARKER`] (```` ```text skip-test ````), so a skip is
//! visible in the README itself. The same rules are written in the README's "Working on it".

use std::path::Path;
use std::time::Duration;

mod common;

/// Longer than any example takes in the test profile (about a second each), short enough
/// that a hang fails the suite instead of stalling it.
const TIME_LIMIT: Duration = Duration::from_secs(120);

/// The info-string word that marks an example as not run by this test.
const SKIP_MARKER: &str = "skip-test";

/// One documented example: the command and the output its page shows for it.
#[derive(Debug)]
struct Example {
    /// The page it is on, as cited in messages (`README`, `docs/interface.md`).
    page: String,
    /// 1-based line of the `$ dragon …` line on its page.
    line: usize,
    /// The command's arguments after `dragon`.
    args: Vec<String>,
    /// The block's lines after the command.
    expected: Vec<String>,
    skip: bool,
}

/// Every `$ dragon` block of `readme`, the text of page `page`, or what is wrong with one.
fn examples(page: &str, readme: &str) -> Result<Vec<Example>, String> {
    let mut found = Vec::new();
    let mut lines = readme.lines().enumerate();
    while let Some((at, line)) = lines.next() {
        let Some(info) = line.trim_start().strip_prefix("```") else {
            continue;
        };
        let body: Vec<&str> = lines
            .by_ref()
            .map(|(_, l)| l)
            .take_while(|l| l.trim() != "```")
            .collect();
        let Some(command) = body.first().and_then(|l| l.strip_prefix("$ dragon")) else {
            continue;
        };
        let line = at + 2;
        // Unknown words after the language are refused, so a misspelt marker cannot
        // silently turn a skipped example into a run one or the other way round.
        let mut skip = false;
        for word in info.split([' ', ',']).filter(|w| !w.is_empty()).skip(1) {
            if word == SKIP_MARKER {
                skip = true;
            } else {
                return Err(format!(
                    "{page} line {}: unknown word `{word}` in the info string (only `{SKIP_MARKER}` is understood)",
                    at + 1
                ));
            }
        }
        // The command is split on spaces, not run by a shell: refuse what a shell would
        // have read differently rather than run something else than the README shows.
        if let Some(c) = command.chars().find(|c| "'\"\\|&;<>$*?`(){}~".contains(*c)) {
            return Err(format!(
                "{page} line {line}: `{c}` in the command; the harness runs commands without a shell"
            ));
        }
        if !command.is_empty() && !command.starts_with(' ') {
            return Err(format!(
                "{page} line {line}: the command must be `dragon …`"
            ));
        }
        if let Some(k) = body[1..].iter().position(|l| l.starts_with("$ ")) {
            return Err(format!(
                "{page} line {}: a second command in one block; give it a block of its own",
                line + 1 + k
            ));
        }
        found.push(Example {
            page: page.to_owned(),
            line,
            args: command.split_whitespace().map(str::to_owned).collect(),
            expected: body[1..].iter().map(|l| (*l).to_owned()).collect(),
            skip,
        });
    }
    Ok(found)
}

/// Whether `actual` matches the expected line `pattern`, where `[..]` is any text.
fn line_matches(pattern: &str, actual: &str) -> bool {
    let (pattern, actual) = (pattern.trim_end(), actual.trim_end());
    let pieces: Vec<&str> = pattern.split("[..]").collect();
    let [first, middle @ .., last] = pieces.as_slice() else {
        return pattern == actual;
    };
    // Anchor both ends, then find the middle pieces in order in what lies between: leftmost
    // matches are enough when the only wildcard is "any text".
    if actual.len() < first.len() + last.len()
        || !actual.starts_with(first)
        || !actual.ends_with(last)
    {
        return false;
    }
    let mut rest = &actual[first.len()..actual.len() - last.len()];
    for piece in middle {
        match rest.find(piece) {
            Some(k) => rest = &rest[k + piece.len()..],
            None => return false,
        }
    }
    true
}

/// Where the output first departs from the block.
#[derive(Debug, PartialEq)]
enum Mismatch {
    /// Expected line `expected` (index into the block) matched nothing; `actual` is the
    /// index of the output line it was compared with first (the output's length at its end).
    Line { expected: usize, actual: usize },
    /// The block ended but the output goes on from this line (an index).
    Extra { actual: usize },
}

/// Compare the output's lines with the block's, `...` and `[..]` as wildcards.
fn compare(expected: &[String], actual: &[&str]) -> Result<(), Mismatch> {
    let trim = |n: usize, blank: &dyn Fn(usize) -> bool| {
        (0..n).rev().find(|&k| !blank(k)).map_or(0, |k| k + 1)
    };
    let n = trim(expected.len(), &|k| expected[k].trim().is_empty());
    let m = trim(actual.len(), &|k| actual[k].trim().is_empty());
    // reach[i][j]: the first i block lines match the first j output lines.
    let mut reach = vec![vec![false; m + 1]; n + 1];
    reach[0][0] = true;
    for i in 0..n {
        let any = expected[i].trim_end() == "...";
        for j in 0..=m {
            if !reach[i][j] {
                continue;
            }
            if any {
                reach[i + 1][j] = true;
                if j < m {
                    reach[i][j + 1] = true;
                }
            } else if j < m && line_matches(&expected[i], actual[j]) {
                reach[i + 1][j + 1] = true;
            }
        }
    }
    if reach[n][m] {
        return Ok(());
    }
    // Report the furthest block line that was reached, against the first output line it met.
    let i = (0..=n)
        .rev()
        .find(|&i| reach[i].iter().any(|&r| r))
        .unwrap_or(0);
    if i == n {
        let j = (0..=m).rev().find(|&j| reach[n][j]).unwrap_or(0);
        return Err(Mismatch::Extra { actual: j });
    }
    let j = reach[i].iter().position(|&r| r).unwrap_or(0);
    Err(Mismatch::Line {
        expected: i,
        actual: j,
    })
}

/// Run `dragon args` in `dir` within [`TIME_LIMIT`]; its stdout, or why it failed.
fn run(dir: &Path, args: &[String]) -> Result<String, String> {
    let out = common::dragon_limited(dir, args, TIME_LIMIT).map_err(|why| {
        format!("{why} (mark the block `{SKIP_MARKER}` if it is meant to be this slow)")
    })?;
    if !out.status.success() {
        return Err(format!(
            "exited with {}; stderr:\n{}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Copy the repository's `routes/` into `dir`.
fn copy_routes(repo: &Path, dir: &Path) {
    let to = dir.join("routes");
    std::fs::create_dir(&to).unwrap();
    for entry in std::fs::read_dir(repo.join("routes")).unwrap() {
        let entry = entry.unwrap();
        std::fs::copy(entry.path(), to.join(entry.file_name())).unwrap();
    }
}

/// Run one example; `None` when it matches, else the report naming the README lines.
fn check(repo: &Path, example: &Example) -> Option<String> {
    let dir = tempfile::tempdir().unwrap();
    if example.args.iter().any(|a| a.starts_with("routes/")) {
        copy_routes(repo, dir.path());
    }
    let title = format!(
        "{} line {}: `dragon {}`",
        example.page,
        example.line,
        example.args.join(" ")
    );
    let output = match run(dir.path(), &example.args) {
        Ok(output) => output,
        Err(why) => return Some(format!("{title}: {why}")),
    };
    let actual: Vec<&str> = output.lines().collect();
    let shown = |j: usize| {
        actual
            .get(j)
            .map_or("the end of the output".to_owned(), |l| {
                format!("output line {}: `{l}`", j + 1)
            })
    };
    let Err(mismatch) = compare(&example.expected, &actual) else {
        return None;
    };
    let why = match mismatch {
        // After `...` every later output line was tried, so name where the search began.
        Mismatch::Line {
            expected,
            actual: j,
        } if expected > 0 && example.expected[expected - 1].trim_end() == "..." => {
            format!(
                "{} line {} `{}` matches no output line from line {} on",
                example.page,
                example.line + 1 + expected,
                example.expected[expected],
                j + 1
            )
        }
        Mismatch::Line {
            expected,
            actual: j,
        } => format!(
            "{} line {} `{}` does not match {}",
            example.page,
            example.line + 1 + expected,
            example.expected[expected],
            shown(j)
        ),
        Mismatch::Extra { actual: j } => format!(
            "the block ends ({} line {}) but the output goes on; {} (end the block with `...` to elide the rest)",
            example.page,
            example.line + example.expected.len(),
            shown(j)
        ),
    };
    Some(format!("{title}:\n  {why}\n  the whole output:\n{output}"))
}

/// The pages whose examples are checked: README.md, then each `docs/*.md` by name.
fn pages(repo: &Path) -> Vec<(String, String)> {
    let mut docs: Vec<_> = std::fs::read_dir(repo.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    let mut pages = vec![(
        "README".to_owned(),
        std::fs::read_to_string(repo.join("README.md")).unwrap(),
    )];
    for path in docs {
        let name = format!("docs/{}", path.file_name().unwrap().to_string_lossy());
        pages.push((name, std::fs::read_to_string(&path).unwrap()));
    }
    pages
}

#[test]
fn every_documented_example_prints_what_its_page_shows() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let pages = pages(&repo);
    assert!(
        pages.iter().any(|(name, _)| name == "docs/interface.md"),
        "docs/interface.md, the contract, is missing"
    );
    let mut examples = Vec::new();
    for (name, text) in &pages {
        let found = examples_of(name, text);
        assert!(
            name != "README" || found.iter().any(|e| !e.skip),
            "no `$ dragon` block to run in README.md: the harness found nothing to check"
        );
        examples.extend(found);
    }
    let run: Vec<&Example> = examples.iter().filter(|e| !e.skip).collect();
    for skipped in examples.iter().filter(|e| e.skip) {
        eprintln!(
            "skipped (`{SKIP_MARKER}`): {} line {}",
            skipped.page, skipped.line
        );
    }
    let failures: Vec<String> = run.iter().filter_map(|e| check(&repo, e)).collect();
    assert!(
        failures.is_empty(),
        "{} of {} documented examples differ from what dragon prints:\n\n{}",
        failures.len(),
        run.len(),
        failures.join("\n\n")
    );
}

/// The examples of one page; a malformed block fails the test.
fn examples_of(page: &str, text: &str) -> Vec<Example> {
    examples(page, text).unwrap_or_else(|e| panic!("{e}"))
}

fn lines(text: &str) -> Vec<String> {
    text.lines().map(str::to_owned).collect()
}

#[test]
fn wildcards_in_a_line_stand_for_any_text_and_nothing_else() {
    assert!(line_matches("T = [..] s", "T = 412.47 s"));
    assert!(line_matches("T = [..] s", "T =  s"));
    assert!(line_matches("[..]", "anything"));
    assert!(line_matches("a[..]b[..]c", "a-b-b-c"));
    assert!(line_matches("same  ", "same"));
    assert!(!line_matches("T = [..] s", "T = 412.47 ms!"));
    assert!(
        !line_matches("ab[..]ba", "aba"),
        "the two ends must not overlap"
    );
    assert!(!line_matches("a[..]x[..]c", "a-c"));
    assert!(!line_matches("exact", "exactly"));
}

#[test]
fn an_ellipsis_line_stands_for_any_number_of_lines() {
    let out = ["head", "one", "two", "tail", ""];
    assert_eq!(compare(&lines("head\n...\ntail"), &out), Ok(()));
    assert_eq!(
        compare(&lines("head\none\n...\ntwo\ntail\n\n"), &out),
        Ok(())
    );
    assert_eq!(compare(&lines("..."), &out), Ok(()));
    assert_eq!(compare(&lines("head\n..."), &out), Ok(()));
    assert_eq!(
        compare(&lines("head\n...\nmissing"), &out),
        Err(Mismatch::Line {
            expected: 2,
            actual: 1
        })
    );
    assert_eq!(
        compare(&lines("head\none\nthree\ntail"), &out),
        Err(Mismatch::Line {
            expected: 2,
            actual: 2
        })
    );
    assert_eq!(
        compare(&lines("head\none"), &out),
        Err(Mismatch::Extra { actual: 2 })
    );
    assert_eq!(
        compare(&lines("head\none\ntwo\ntail\nmore"), &out),
        Err(Mismatch::Line {
            expected: 4,
            actual: 4
        })
    );
}

#[test]
fn blocks_are_found_by_their_command_and_markers_are_checked() {
    let readme = "text\n```sh\ncargo test\n```\n```text\n$ dragon coil --pitch 0.6\nQuestion 1\n...\n```\n\
                  ```text skip-test\n$ dragon map\nslow\n```\n";
    let found = examples("README", readme).unwrap();
    assert_eq!(found.len(), 2);
    assert_eq!(found[0].line, 6);
    assert_eq!(found[0].args, ["coil", "--pitch", "0.6"]);
    assert_eq!(found[0].expected, ["Question 1", "..."]);
    assert!(!found[0].skip && found[1].skip);
    assert!(examples("README", "```text skip\n$ dragon coil\n```\n").is_err());
    assert!(examples("README", "```text\n$ dragon coil | head\n```\n").is_err());
    assert!(examples("README", "```text\n$ dragon coil\n$ dragon turn\n```\n").is_err());
    assert!(examples("README", "```text\n$ dragonfly\n```\n").is_err());
}

/// The lines of `text` outside fenced code blocks, with their 1-based numbers.
fn prose_lines(text: &str) -> Vec<(usize, &str)> {
    let mut fenced = false;
    let mut prose = Vec::new();
    for (at, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        } else if !fenced {
            prose.push((at + 1, line));
        }
    }
    prose
}

/// The targets of the Markdown links and images on one line, outside inline code.
fn link_targets(line: &str) -> Vec<&str> {
    let mut targets = Vec::new();
    for (k, piece) in line.split('`').enumerate() {
        if k % 2 == 1 {
            continue;
        }
        let mut rest = piece;
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let Some(end) = after.find(')') else { break };
            targets.push(&after[..end]);
            rest = &after[end..];
        }
    }
    targets
}

/// The anchor GitHub gives a heading: lower case, only letters, digits, `-` and `_` kept,
/// spaces turned into `-`.
fn heading_anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | ' '))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of every heading of a Markdown page (duplicates numbered as GitHub does).
fn anchors(text: &str) -> Vec<String> {
    let mut found: Vec<String> = Vec::new();
    for (_, line) in prose_lines(text) {
        let Some(heading) = line.strip_prefix('#') else {
            continue;
        };
        let heading = heading.trim_start_matches('#');
        if !heading.starts_with(' ') {
            continue;
        }
        let base = heading_anchor(heading);
        let n = found
            .iter()
            .filter(|a| {
                **a == base
                    || a.strip_prefix(&format!("{base}-"))
                        .is_some_and(|k| k.parse::<usize>().is_ok())
            })
            .count();
        found.push(if n == 0 { base } else { format!("{base}-{n}") });
    }
    found
}

#[test]
fn every_relative_link_of_the_pages_points_at_a_file_and_heading_that_exist() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut broken = Vec::new();
    let mut checked = 0;
    for (name, text) in pages(&repo) {
        let (file, dir) = if name == "README" {
            ("README.md".to_owned(), repo.clone())
        } else {
            (name.clone(), repo.join("docs"))
        };
        for (line, prose) in prose_lines(&text) {
            for target in link_targets(prose) {
                if target.contains("://") || target.starts_with("mailto:") {
                    continue;
                }
                checked += 1;
                let (path, anchor) = target.split_once('#').unwrap_or((target, ""));
                let linked = if path.is_empty() {
                    repo.join(&file)
                } else {
                    dir.join(path)
                };
                if !linked.exists() {
                    broken.push(format!("{file} line {line}: `{target}`: no file {path}"));
                    continue;
                }
                if anchor.is_empty() {
                    continue;
                }
                let page = std::fs::read_to_string(&linked).unwrap_or_default();
                if !anchors(&page).iter().any(|a| a == anchor) {
                    broken.push(format!(
                        "{file} line {line}: `{target}`: no heading with the anchor #{anchor}"
                    ));
                }
            }
        }
    }
    assert!(
        checked > 0,
        "no relative link found: the link check checks nothing"
    );
    assert!(
        broken.is_empty(),
        "{} broken links:\n{}",
        broken.len(),
        broken.join("\n")
    );
}

#[test]
fn headings_get_the_anchors_github_gives_them() {
    assert_eq!(
        heading_anchor(" `dragon coil` — question 1"),
        "dragon-coil--question-1"
    );
    assert_eq!(
        heading_anchor(" The live explorer: `dragon serve`"),
        "the-live-explorer-dragon-serve"
    );
    assert_eq!(
        anchors("# A\n```toml\n# not a heading\n```\n## A\n#hashtag\n"),
        ["a", "a-1"]
    );
    assert_eq!(
        link_targets("see [x](a.md#b), ![y](p.png) and `[z](not.md)`"),
        ["a.md#b", "p.png"]
    );
}

#[test]
fn every_crate_root_opens_with_a_paragraph_saying_what_the_crate_is() {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut missing = Vec::new();
    let mut seen = 0;
    for entry in std::fs::read_dir(&crates).unwrap() {
        let dir = entry.unwrap().path();
        let Some(root) = ["src/lib.rs", "src/main.rs"]
            .iter()
            .map(|f| dir.join(f))
            .find(|p| p.exists())
        else {
            continue;
        };
        seen += 1;
        let text = std::fs::read_to_string(&root).unwrap();
        let first = text.lines().next().unwrap_or("");
        let said = first.strip_prefix("//! ").map(str::trim).unwrap_or("");
        if said.split_whitespace().count() < 3 {
            missing.push(root.strip_prefix(&crates).unwrap().display().to_string());
        }
    }
    assert!(
        seen >= 7,
        "found only {seen} crates under {}",
        crates.display()
    );
    assert!(
        missing.is_empty(),
        "these crate roots do not open with a `//!` paragraph saying what the crate is: {}",
        missing.join(", ")
    );
}

#[test]
fn the_ci_runs_the_readme_test_command() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = std::fs::read_to_string(repo.join("README.md")).unwrap();
    let after = &readme[readme
        .find("Run the tests")
        .expect("the README says `Run the tests` above its test command")..];
    let start = after
        .find("```sh\n")
        .expect("a ```sh block after `Run the tests`")
        + 6;
    let command = after[start..].lines().next().unwrap().trim();
    let ci = std::fs::read_to_string(repo.join(".ci/run")).unwrap();
    assert!(
        ci.lines().any(|l| l.trim() == command),
        ".ci/run does not run the README's test command `{command}`"
    );
}

#[test]
fn the_readme_table_lists_every_subcommand_of_dragon_help() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = std::fs::read_to_string(repo.join("README.md")).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_dragon"))
        .arg("--help")
        .output()
        .unwrap();
    let help = String::from_utf8_lossy(&out.stdout);
    let commands: Vec<&str> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|name| *name != "help")
        .collect();
    assert!(commands.len() > 10, "read no subcommands from:\n{help}");
    let missing: Vec<&&str> = commands
        .iter()
        .filter(|name| !readme.contains(&format!("| `dragon {name}` |")))
        .collect();
    assert!(
        missing.is_empty(),
        "the README's subcommand table lacks {missing:?}"
    );
}
