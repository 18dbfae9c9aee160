//! The words of an unknown key, the same in a configuration table and in a route segment:
//! `unknown key of [coil]; did you mean `pitch_m`?` when a known key is close to what was
//! written (by edit distance, or one that starts with it, as `radius` does `radius_m`), else
//! the keys the table takes.

/// The known key closest to `typed`, if it is close enough to be the one meant: within a
/// third of its length in edits (at least 2), or one that begins with what was typed (a
/// unit left off).
pub fn closest<'a>(typed: &str, known: &[&'a str]) -> Option<&'a str> {
    let typed_lower = typed.to_lowercase();
    let reach = (typed.chars().count() / 3).max(2);
    known
        .iter()
        .map(|k| (edit_distance(&typed_lower, &k.to_lowercase()), *k))
        .filter(|&(d, k)| d <= reach || (typed.len() >= 3 && k.starts_with(typed)))
        .min_by_key(|&(d, _)| d)
        .map(|(_, k)| k)
}

/// The reason an unknown key `typed` of `of` (`[coil]`, `an arc segment`) is refused: the
/// close key it may have meant, or else every key `of` takes.
pub fn unknown_key(typed: &str, known: &[&str], of: &str) -> String {
    match closest(typed, known) {
        Some(meant) => format!("unknown key of {of}; did you mean `{meant}`?"),
        None if known.is_empty() => format!("unknown key of {of}, which takes no keys"),
        None => {
            let all: Vec<String> = known.iter().map(|k| format!("`{k}`")).collect();
            format!("unknown key of {of}, which takes {}", all.join(", "))
        }
    }
}

/// The keys a serde "unknown field `x`, expected one of `a`, `b`" (or "expected `a`", or
/// "there are no fields") message lists: the unknown one, and the known ones.
pub fn from_serde_message(message: &str) -> Option<(&str, Vec<&str>)> {
    let rest = message.strip_prefix("unknown field `")?;
    let (typed, rest) = rest.split_once('`')?;
    let known = match rest.split_once("expected") {
        Some((_, list)) => list.split('`').skip(1).step_by(2).collect(),
        None => Vec::new(),
    };
    Some((typed, known))
}

/// Levenshtein distance in characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_count_edits() {
        assert_eq!(edit_distance("radius", "radius_m"), 2);
        assert_eq!(edit_distance("pitch_n", "pitch_m"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }

    #[test]
    fn a_key_without_its_unit_or_with_a_slip_finds_the_one_meant() {
        let arc = ["radius_m", "angle_deg", "turn"];
        assert_eq!(closest("radius", &arc), Some("radius_m"));
        assert_eq!(closest("angle", &arc), Some("angle_deg"));
        assert_eq!(closest("Radius_M", &arc), Some("radius_m"));
        assert_eq!(closest("trun", &arc), Some("turn"));
        assert_eq!(closest("colour", &arc), None);
        let coil = [
            "pitch_m",
            "start_turn",
            "head_speed_m_s",
            "duration_s",
            "step_s",
        ];
        assert_eq!(closest("pitch", &coil), Some("pitch_m"));
        assert_eq!(closest("head_speed", &coil), Some("head_speed_m_s"));
        assert_eq!(closest("step", &coil), Some("step_s"));
    }

    #[test]
    fn the_reason_suggests_or_lists() {
        let arc = ["radius_m", "angle_deg", "turn"];
        assert_eq!(
            unknown_key("radius", &arc, "an arc segment"),
            "unknown key of an arc segment; did you mean `radius_m`?"
        );
        assert_eq!(
            unknown_key("colour", &arc, "an arc segment"),
            "unknown key of an arc segment, which takes `radius_m`, `angle_deg`, `turn`"
        );
    }

    #[test]
    fn serde_messages_give_their_keys() {
        let (typed, known) =
            from_serde_message("unknown field `radius`, expected one of `radius_m`, `angle_deg`")
                .unwrap();
        assert_eq!((typed, known), ("radius", vec!["radius_m", "angle_deg"]));
        let (typed, known) = from_serde_message("unknown field `x`, expected `length_m`").unwrap();
        assert_eq!((typed, known), ("x", vec!["length_m"]));
        let (_, known) = from_serde_message("unknown field `x`, there are no fields").unwrap();
        assert!(known.is_empty());
        assert!(from_serde_message("missing field `kind`").is_none());
    }
}
