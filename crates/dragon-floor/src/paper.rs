//! Paper sizes and drawing scales: the sheets a plan prints on (ISO A4 to A1, landscape) and
//! the standard scales 1:N, of which the plan takes the largest that fits.

/// An ISO 216 sheet, used in landscape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Paper {
    /// 297 mm × 210 mm.
    A4,
    /// 420 mm × 297 mm (the default).
    A3,
    /// 594 mm × 420 mm.
    A2,
    /// 841 mm × 594 mm.
    A1,
}

impl Paper {
    /// Every sheet, smallest first.
    pub const ALL: [Paper; 4] = [Paper::A4, Paper::A3, Paper::A2, Paper::A1];

    /// The sheet named `name` (`a4`, `a3`, `a2`, `a1`, any case).
    pub fn parse(name: &str) -> Option<Paper> {
        Self::ALL
            .into_iter()
            .find(|p| p.name().eq_ignore_ascii_case(name))
    }

    /// The name, `A3` etc.
    pub fn name(self) -> &'static str {
        match self {
            Paper::A4 => "A4",
            Paper::A3 => "A3",
            Paper::A2 => "A2",
            Paper::A1 => "A1",
        }
    }

    /// Width and height in millimetres, landscape.
    pub fn size_mm(self) -> (f64, f64) {
        match self {
            Paper::A4 => (297.0, 210.0),
            Paper::A3 => (420.0, 297.0),
            Paper::A2 => (594.0, 420.0),
            Paper::A1 => (841.0, 594.0),
        }
    }
}

/// The standard scales a team's tape can use directly, largest first (1:N with these N).
pub const STANDARD_SCALES: [u32; 6] = [20, 25, 50, 100, 200, 500];

/// The largest scale 1:N at which `width_m` × `height_m` of ground fits into `width_mm` ×
/// `height_mm` of paper: the first of [`STANDARD_SCALES`] that fits, or beyond them the
/// 1-2-5 series 1:1000, 1:2000, 1:5000, … for very large routes.
pub fn largest_scale(width_m: f64, height_m: f64, width_mm: f64, height_mm: f64) -> u32 {
    let fits = |n: u32| {
        let mm_per_m = 1000.0 / n as f64;
        width_m * mm_per_m <= width_mm && height_m * mm_per_m <= height_mm
    };
    if let Some(n) = STANDARD_SCALES.into_iter().find(|&n| fits(n)) {
        return n;
    }
    let mut decade = 1000_u32;
    loop {
        for m in [1, 2, 5] {
            let n = decade.saturating_mul(m);
            if fits(n) || n == u32::MAX {
                return n;
            }
        }
        decade = decade.saturating_mul(10);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_names_parse_in_any_case() {
        assert_eq!(Paper::parse("a3"), Some(Paper::A3));
        assert_eq!(Paper::parse("A1"), Some(Paper::A1));
        assert_eq!(Paper::parse("a5"), None);
    }

    #[test]
    fn the_largest_standard_scale_that_fits_is_taken() {
        // 47 m on 300 mm: 1:100 needs 470 mm, 1:200 needs 235 mm.
        assert_eq!(largest_scale(47.0, 46.0, 300.0, 270.0), 200);
        assert_eq!(largest_scale(4.0, 3.0, 300.0, 270.0), 20);
        assert_eq!(largest_scale(400.0, 300.0, 300.0, 270.0), 2000);
    }
}
