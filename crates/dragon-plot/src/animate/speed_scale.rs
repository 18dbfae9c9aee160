//! The speed colour scale of the animation, shared by the GIF and the HTML page so that a
//! colour means the same speed in both.
//!
//! Bench speeds differ from the head's by hundredths to tenths of a percent on a coil and by
//! tens of percent on a turn. A linear ramp from the slowest to the fastest bench would paint
//! the whole coil one colour. So the ramp is laid out in the relative difference
//! x = v / v_head − 1 on a symmetric logarithm, g(x) = sign(x) · ln(1 + |x| / knee): every
//! decade of difference above the knee gets the same share of the colours, the slowest bench
//! is one end and the fastest the other. Outliers cannot flatten the rest (a tenfold larger
//! difference costs one decade of the ramp), so the ends are the true extremes, and the
//! legend states them with the head speed and ticks in percent of the head speed.

use crate::colour::SPEED_LEVELS;

/// Relative speed difference below which the scale is linear: 0.01 % of the head speed
/// (0.1 mm/s at 1 m/s). Smaller differences are not worth a colour of their own; the smallest
/// that matter on the contest coil (body 1 at the start, 0.003 %) still move off the head's.
pub const KNEE_REL: f64 = 1e-4;

/// A colour scale of bench speeds about the head speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedScale {
    /// The head's speed in m/s: the reference of the relative differences.
    pub head_speed_m_s: f64,
    /// The slowest speed, at the slow end of the ramp, in m/s.
    pub slowest_m_s: f64,
    /// The fastest speed, at the fast end of the ramp, in m/s.
    pub fastest_m_s: f64,
    /// Relative difference below which the ramp is linear.
    pub knee_rel: f64,
}

/// A labelled position on the ramp.
#[derive(Clone, Debug, PartialEq)]
pub struct Tick {
    /// Where on the ramp, 0 at the slow end and 1 at the fast end.
    pub at: f64,
    /// The relative difference from the head speed.
    pub rel: f64,
}

impl SpeedScale {
    /// The scale over `speeds_m_s` about `head_speed_m_s`. The head speed is always inside it.
    /// `None` without a finite positive head speed.
    pub fn new(head_speed_m_s: f64, speeds_m_s: impl IntoIterator<Item = f64>) -> Option<Self> {
        if !(head_speed_m_s.is_finite() && head_speed_m_s > 0.0) {
            return None;
        }
        let (lo, hi) = speeds_m_s
            .into_iter()
            .filter(|v| v.is_finite())
            .fold((head_speed_m_s, head_speed_m_s), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        Some(Self {
            head_speed_m_s,
            slowest_m_s: lo,
            fastest_m_s: hi,
            knee_rel: KNEE_REL,
        })
    }

    /// The relative difference of `speed_m_s` from the head speed.
    pub fn rel(&self, speed_m_s: f64) -> f64 {
        speed_m_s / self.head_speed_m_s - 1.0
    }

    fn g(&self, rel: f64) -> f64 {
        rel.signum() * (rel.abs() / self.knee_rel).ln_1p()
    }

    /// Where `speed_m_s` falls on the ramp: 0 at the slowest, 1 at the fastest (clamped).
    pub fn position(&self, speed_m_s: f64) -> f64 {
        let (a, b) = (
            self.g(self.rel(self.slowest_m_s)),
            self.g(self.rel(self.fastest_m_s)),
        );
        if b.partial_cmp(&a) != Some(std::cmp::Ordering::Greater) {
            return 1.0;
        }
        let t = (self.g(self.rel(speed_m_s)) - a) / (b - a);
        if t.is_finite() {
            t.clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// Which of the [`SPEED_LEVELS`] colours `speed_m_s` gets.
    pub fn level(&self, speed_m_s: f64) -> usize {
        ((self.position(speed_m_s) * (SPEED_LEVELS - 1) as f64).round() as usize)
            .min(SPEED_LEVELS - 1)
    }

    /// Ticks at the head speed and at ±0.01 %, ±0.1 %, ±1 %, ±10 %, ±100 % of it, as far as
    /// the ramp reaches, dropping any closer than `min_gap` (of the ramp) to one kept
    /// before; the head's tick is kept first.
    pub fn ticks(&self, min_gap: f64) -> Vec<Tick> {
        let (lo, hi) = (self.rel(self.slowest_m_s), self.rel(self.fastest_m_s));
        let mut candidates = vec![0.0];
        for k in (-4..=0).rev() {
            let d = 10f64.powi(k);
            candidates.extend([-d, d]);
        }
        let mut ticks: Vec<Tick> = Vec::new();
        for rel in candidates {
            if rel < lo || rel > hi {
                continue;
            }
            let at = self.position(self.head_speed_m_s * (1.0 + rel));
            if ticks.iter().all(|t| (t.at - at).abs() >= min_gap) {
                ticks.push(Tick { at, rel });
            }
        }
        ticks.sort_by(|a, b| a.at.total_cmp(&b.at));
        ticks
    }
}

/// A relative difference as a signed percentage with the decimals it needs: "+1%",
/// "−0.1%", "−0.35%".
pub fn percent(rel: f64) -> String {
    let pct = 100.0 * rel;
    if pct.abs() < 5e-7 {
        return "0%".to_string();
    }
    // Two significant figures, at most four decimals.
    let decimals = (1.0 - pct.abs().log10().floor()).clamp(0.0, 4.0) as usize;
    let text = format!("{:.decimals$}", pct.abs());
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    format!("{}{text}%", if pct < 0.0 { "\u{2212}" } else { "+" })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coil_differences_of_a_tenth_of_a_percent_get_colours_apart() {
        // A coil: everything within 0.4 % below the head.
        let s = SpeedScale::new(1.0, [0.9965, 0.999, 0.9999, 0.99997]).unwrap();
        assert_eq!(s.level(1.0), SPEED_LEVELS - 1);
        assert_eq!(s.level(0.9965), 0);
        // On a linear ramp 0.999 and 0.9999 would be 7 levels apart; here about twice that.
        assert!(s.level(0.9999) - s.level(0.999) >= 10);
    }

    #[test]
    fn a_turn_keeps_room_for_the_coil() {
        // A turn: the coil's tenths of a percent and the turn's +60 % on one ramp.
        let s = SpeedScale::new(1.0, [0.9965, 1.605]).unwrap();
        let head = s.level(1.0);
        assert!(head > 5 && head < SPEED_LEVELS - 10, "head at level {head}");
        assert!(head - s.level(0.999) >= 3);
        assert!(s.level(1.1) < s.level(1.5));
        assert_eq!(s.level(1.605), SPEED_LEVELS - 1);
    }

    #[test]
    fn ticks_lie_on_the_ramp_in_order() {
        let s = SpeedScale::new(1.0, [0.9965, 1.605]).unwrap();
        let ticks = s.ticks(0.06);
        let rels: Vec<f64> = ticks.iter().map(|t| t.rel).collect();
        assert!(rels.contains(&0.0) && rels.contains(&-1e-3) && rels.contains(&0.1));
        assert!(!rels.contains(&1.0), "+100 % is off this ramp");
        for w in ticks.windows(2) {
            assert!(w[1].at - w[0].at >= 0.06);
        }
        for t in &ticks {
            assert!((s.position(1.0 + t.rel) - t.at).abs() < 1e-12);
        }
    }

    #[test]
    fn percentages_read_naturally() {
        assert_eq!(percent(0.0), "0%");
        assert_eq!(percent(0.01), "+1%");
        assert_eq!(percent(-1e-3), "\u{2212}0.1%");
        assert_eq!(percent(-0.0035), "\u{2212}0.35%");
        assert_eq!(percent(0.6045), "+60%");
        assert_eq!(percent(1e-4), "+0.01%");
    }
}
