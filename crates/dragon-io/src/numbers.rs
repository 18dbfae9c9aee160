//! Numbers as messages and files write them: short, whatever their size, and read back as
//! the same value where a file holds them.

/// A count for a message, two significant figures past ten million (`2.3e10`).
pub fn short_count(v: f64) -> String {
    if v.is_finite() && v.abs() >= 1e7 {
        format!("{v:.1e}")
    } else {
        format!("{v:.0}")
    }
}

/// A number for a message: short, whatever its size (no 300-digit echoes), and rounded where
/// it was computed. A value as written (`1000.0000001`, `0.55`) is given as it reads back;
/// one whose shortest exact form needs more than 12 significant digits is a computed one
/// (`1.6500000000000001`, `0.30000000000000004`), and the reader needs 6 of them.
pub fn short(v: f64) -> String {
    let v = if significant_digits(v) > 12 {
        format!("{v:.5e}").parse().unwrap_or(v)
    } else {
        v
    };
    if v != 0.0 && v.is_finite() && !(1e-4..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A number as a file writes it (`map.csv`, `stakes.csv`): the shortest text that reads back
/// as the same value, with an exponent from 1e16 up and under 1e-5 (`1e308`, `2.5e-7`, as
/// JSON writes them), never a run of hundreds of digits.
pub fn round_trip(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-5..1e16).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// How many significant digits the shortest exact form of `v` has (0 for 0 and non-finite).
fn significant_digits(v: f64) -> usize {
    if v == 0.0 || !v.is_finite() {
        return 0;
    }
    let text = format!("{:e}", v.abs());
    let mantissa = text.split('e').next().unwrap_or("");
    mantissa.chars().filter(char::is_ascii_digit).count()
}

/// `text` with every number longer than 17 characters (`1000…000` as Rust writes 1e300,
/// `0.000…0001`) written short, as [`short`] does: the last guard of a one-line message,
/// whichever layer wrote the number.
pub fn readable_numbers(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find(|c: char| c.is_ascii_digit()) {
        let (before, from) = rest.split_at(start);
        out.push_str(before);
        let len = from
            .find(|c: char| !(c.is_ascii_digit() || c == '.'))
            .unwrap_or(from.len());
        let token = from[..len].trim_end_matches('.');
        match token.parse::<f64>() {
            Ok(v) if token.len() > 17 && v.is_finite() => out.push_str(&short(v)),
            Ok(_) if token.len() > 17 => out.push_str(&beyond_floats(token)),
            _ => out.push_str(token),
        }
        rest = &from[token.len()..];
    }
    out.push_str(rest);
    out
}

/// A run of digits too large for any float, written short from its digits: `1e400`,
/// `2.5e312`.
fn beyond_floats(token: &str) -> String {
    let whole = token
        .split('.')
        .next()
        .unwrap_or(token)
        .trim_start_matches('0');
    let exponent = whole.len().saturating_sub(1);
    let lead = whole.get(..1).unwrap_or("0");
    let rest = whole.get(1..4).unwrap_or("").trim_end_matches('0');
    if rest.is_empty() {
        format!("{lead}e{exponent}")
    } else {
        format!("{lead}.{rest}e{exponent}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_in_messages_are_written_short() {
        let huge = format!("{}", 1e300);
        assert!(huge.len() > 300);
        assert_eq!(
            readable_numbers(&format!("turn.to_s: got {huge} and -{huge}.")),
            "turn.to_s: got 1e300 and -1e300."
        );
        let tiny = format!("{}", 1e-300);
        assert_eq!(readable_numbers(&format!("x = {tiny} m")), "x = 1e-300 m");
        let beyond = format!("1{}", "0".repeat(400));
        assert_eq!(readable_numbers(&format!("got {beyond}")), "got 1e400");
        let beyond = format!("25{}", "0".repeat(311));
        assert_eq!(readable_numbers(&format!("got {beyond}.")), "got 2.5e312.");
        let kept = "segment[2] at 0.55 m, 16 turns, 2026-12-21, 3.141592653589793";
        assert_eq!(readable_numbers(kept), kept);
    }

    #[test]
    fn huge_and_tiny_numbers_stay_short() {
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(0.55), "0.55");
        assert_eq!(short(-2.5e-9), "-2.5e-9");
        assert_eq!(short(f64::NAN), "NaN");
    }

    #[test]
    fn computed_values_in_messages_are_rounded_and_typed_ones_kept() {
        assert_eq!(short(1.65 + 1e-16), "1.65");
        assert_eq!(short(0.1 + 0.2), "0.3");
        assert_eq!(short(2.0 / 3.0), "0.666667");
        assert_eq!(short(1e300 / 3.0), "3.33333e299");
        assert_eq!(short(1000.0000001), "1000.0000001");
        assert_eq!(short(0.123456789012), "0.123456789012");
    }

    #[test]
    fn numbers_in_files_read_back_exactly_in_few_characters() {
        for v in [
            1e308,
            -1e308,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            1.6500000000000001,
            0.1,
            2.5e-7,
            123456789.125,
            1e15,
            0.0,
            -0.0,
        ] {
            let text = round_trip(v);
            assert_eq!(
                text.parse::<f64>().unwrap().to_bits(),
                v.to_bits(),
                "{text}"
            );
            assert!(text.len() <= 24, "{text}");
        }
        assert_eq!(round_trip(1e308), "1e308");
        assert_eq!(round_trip(4.25), "4.25");
        assert_eq!(round_trip(3.0), "3");
        assert_eq!(round_trip(1e-7), "1e-7");
    }
}
