//! The colours of every figure and of the animation, and the speed colour map.
//!
//! One table, so that a bench means the same colour everywhere: the head is red, the body
//! benches blue, the two benches of a contact orange and purple.

/// An opaque colour, 8 bits per channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// The colour as plotters sees it.
    pub fn plotters(self) -> plotters::style::RGBColor {
        plotters::style::RGBColor(self.0, self.1, self.2)
    }

    /// `#rrggbb`, for HTML and CSS.
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }

    /// The straight mix `(1 − t)·self + t·other`.
    pub fn mix(self, other: Rgb, t: f64) -> Rgb {
        let m = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * t).round() as u8;
        Rgb(m(self.0, other.0), m(self.1, other.1), m(self.2, other.2))
    }
}

/// Page background.
pub const BACKGROUND: Rgb = Rgb(255, 255, 255);
/// Text and axes.
pub const INK: Rgb = Rgb(0, 0, 0);
/// Light grid lines.
pub const GRID: Rgb = Rgb(225, 225, 225);
/// The route the handles ride (spiral, arcs).
pub const PATH: Rgb = Rgb(150, 150, 150);
/// Fill of a body or tail bench.
pub const BODY_FILL: Rgb = Rgb(150, 185, 222);
/// Outline of a body or tail bench.
pub const BODY_EDGE: Rgb = Rgb(40, 75, 125);
/// Fill of the head bench.
pub const HEAD_FILL: Rgb = Rgb(220, 30, 30);
/// Outline of the head bench.
pub const HEAD_EDGE: Rgb = Rgb(120, 0, 0);
/// The first bench of a contact pair.
pub const CONTACT_A: Rgb = Rgb(255, 140, 0);
/// The second bench of a contact pair.
pub const CONTACT_B: Rgb = Rgb(150, 40, 200);
/// Benches drawn only for context (not part of the highlight).
pub const CONTEXT_FILL: Rgb = Rgb(205, 215, 228);
/// Marks of special moments and values (T, the minimum pitch, the maximum ratio).
pub const MARK: Rgb = Rgb(200, 0, 0);
/// Shading of contact windows.
pub const CONTACT_SHADE: Rgb = Rgb(255, 205, 205);
/// Shading of feasible intervals.
pub const FEASIBLE_SHADE: Rgb = Rgb(200, 235, 200);
/// Shading of the turn on time axes.
pub const TURN_SHADE: Rgb = Rgb(230, 230, 245);

/// Line colours for series (a colour-blind friendly cycle).
pub const SERIES: [Rgb; 8] = [
    Rgb(31, 119, 180),
    Rgb(255, 127, 14),
    Rgb(44, 160, 44),
    Rgb(214, 39, 40),
    Rgb(148, 103, 189),
    Rgb(140, 86, 75),
    Rgb(227, 119, 194),
    Rgb(23, 190, 207),
];

/// The colour of series `i`, cycling.
pub fn series(i: usize) -> Rgb {
    SERIES[i % SERIES.len()]
}

/// Anchors of the viridis map at t = 0, 1/8, …, 1.
const VIRIDIS: [Rgb; 9] = [
    Rgb(68, 1, 84),
    Rgb(72, 40, 120),
    Rgb(62, 73, 137),
    Rgb(49, 104, 142),
    Rgb(38, 130, 142),
    Rgb(31, 158, 137),
    Rgb(53, 183, 121),
    Rgb(110, 206, 88),
    Rgb(253, 231, 37),
];

/// Number of distinct colours of the speed map. The animation's palette holds them exactly.
pub const SPEED_LEVELS: usize = 32;

/// The viridis colour at `t` in [0, 1] (clamped).
pub fn viridis(t: f64) -> Rgb {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    VIRIDIS[i].mix(VIRIDIS[i + 1], x - i as f64)
}

/// The speed map: [`SPEED_LEVELS`] colours from slow to fast.
pub fn speed_levels() -> [Rgb; SPEED_LEVELS] {
    std::array::from_fn(|k| viridis(k as f64 / (SPEED_LEVELS - 1) as f64))
}

/// Which of the [`SPEED_LEVELS`] a speed falls in, for speeds spanning `[lo, hi]`.
pub fn speed_level(speed: f64, lo: f64, hi: f64) -> usize {
    let t = if hi > lo {
        (speed - lo) / (hi - lo)
    } else {
        0.5
    };
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((t * (SPEED_LEVELS - 1) as f64).round() as usize).min(SPEED_LEVELS - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_ends_and_levels() {
        assert_eq!(viridis(0.0), VIRIDIS[0]);
        assert_eq!(viridis(1.0), VIRIDIS[8]);
        assert_eq!(speed_level(1.0, 1.0, 2.0), 0);
        assert_eq!(speed_level(2.0, 1.0, 2.0), SPEED_LEVELS - 1);
        assert_eq!(speed_level(5.0, 1.0, 2.0), SPEED_LEVELS - 1);
        let levels = speed_levels();
        for w in levels.windows(2) {
            assert_ne!(w[0], w[1]);
        }
    }

    #[test]
    fn hex_is_css() {
        assert_eq!(Rgb(255, 0, 16).hex(), "#ff0010");
    }
}
