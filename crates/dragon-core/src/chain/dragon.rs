//! The dragon: a chain of rigid benches joined by handles, with their handle spacings,
//! outlines and the names used in the official result files.
//!
//! Bench i (0-based here; the contest counts from 1) spans handle i (its front) and handle
//! i + 1 (its rear). Bench 0 is the head, the last bench is the tail.

use glam::DVec2;

use crate::geometry::Rect;

/// Why a dragon description cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub enum DragonError {
    /// Fewer than two benches.
    TooFewBenches(usize),
    /// A length that is not finite and positive; names the field.
    BadLength(&'static str, f64),
    /// The hole offset is not under half of a board; names the board.
    HoleOffsetTooLarge(&'static str),
}

impl std::fmt::Display for DragonError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::TooFewBenches(n) => write!(f, "a dragon needs at least 2 benches, got {n}"),
            Self::BadLength(name, v) => {
                write!(f, "{name} must be a finite positive length, got {v}")
            }
            Self::HoleOffsetTooLarge(board) => {
                write!(f, "the hole offset must be under half of the {board} board")
            }
        }
    }
}

impl std::error::Error for DragonError {}

/// A bench dragon: the head, the body benches and the tail.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dragon {
    benches: usize,
    head_length_m: f64,
    body_length_m: f64,
    width_m: f64,
    hole_offset_m: f64,
}

impl Dragon {
    /// The contest dragon: 223 benches, head board 3.41 m, others 2.20 m, 0.30 m wide,
    /// holes 0.275 m from the board ends.
    pub const CONTEST: Dragon = Dragon {
        benches: 223,
        head_length_m: 3.41,
        body_length_m: 2.20,
        width_m: 0.30,
        hole_offset_m: 0.275,
    };

    /// A dragon of `benches` benches (head + body + tail) with the given board dimensions.
    pub fn new(
        benches: usize,
        head_length_m: f64,
        body_length_m: f64,
        width_m: f64,
        hole_offset_m: f64,
    ) -> Result<Self, DragonError> {
        if benches < 2 {
            return Err(DragonError::TooFewBenches(benches));
        }
        for (name, v) in [
            ("head_length_m", head_length_m),
            ("body_length_m", body_length_m),
            ("width_m", width_m),
            ("hole_offset_m", hole_offset_m),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(DragonError::BadLength(name, v));
            }
        }
        if 2.0 * hole_offset_m >= head_length_m {
            return Err(DragonError::HoleOffsetTooLarge("head"));
        }
        if 2.0 * hole_offset_m >= body_length_m {
            return Err(DragonError::HoleOffsetTooLarge("body"));
        }
        Ok(Self {
            benches,
            head_length_m,
            body_length_m,
            width_m,
            hole_offset_m,
        })
    }

    /// Number of benches (head, body sections and tail).
    #[inline]
    pub fn benches(&self) -> usize {
        self.benches
    }

    /// Number of handles: one more than the benches.
    #[inline]
    pub fn handles(&self) -> usize {
        self.benches + 1
    }

    /// Board length of the head.
    pub fn head_length_m(&self) -> f64 {
        self.head_length_m
    }

    /// Board length of every body bench and the tail.
    pub fn body_length_m(&self) -> f64 {
        self.body_length_m
    }

    /// Board width.
    pub fn width_m(&self) -> f64 {
        self.width_m
    }

    /// Distance from a hole centre to the nearest board end.
    pub fn hole_offset_m(&self) -> f64 {
        self.hole_offset_m
    }

    /// Board length of bench `bench` (0-based).
    #[inline]
    pub fn board_length_m(&self, bench: usize) -> f64 {
        if bench == 0 {
            self.head_length_m
        } else {
            self.body_length_m
        }
    }

    /// The longest handle spacing of any bench.
    pub fn max_spacing_m(&self) -> f64 {
        // The head has one spacing, every other bench the same other one.
        self.spacing_m(0).max(self.spacing_m(self.benches() - 1))
    }

    /// Distance between the two handle centres of bench `bench` (0-based).
    #[inline]
    pub fn spacing_m(&self, bench: usize) -> f64 {
        self.board_length_m(bench) - 2.0 * self.hole_offset_m
    }

    /// The outline of bench `bench` with its front handle at `front` and rear at `rear`.
    #[inline]
    pub fn outline(&self, bench: usize, front: DVec2, rear: DVec2) -> Rect {
        let axis = (front - rear) / self.spacing_m(bench);
        Rect {
            centre: 0.5 * (front + rear),
            axis,
            half_length_m: 0.5 * self.board_length_m(bench),
            half_width_m: 0.5 * self.width_m,
        }
    }

    /// The official name of handle `handle` (0-based): 龙头, 第k节龙身, 龙尾, 龙尾（后）.
    pub fn handle_name(&self, handle: usize) -> String {
        if handle == self.benches {
            "龙尾（后）".to_string()
        } else {
            self.bench_name(handle)
        }
    }

    /// The official name of bench `bench` (0-based), which is also its front handle's name.
    pub fn bench_name(&self, bench: usize) -> String {
        if bench == 0 {
            "龙头".to_string()
        } else if bench + 1 == self.benches {
            "龙尾".to_string()
        } else {
            format!("第{bench}节龙身")
        }
    }

    /// An English name for handle `handle` (0-based), for human-readable tables.
    pub fn handle_name_en(&self, handle: usize) -> String {
        if handle == 0 {
            "head".to_string()
        } else if handle == self.benches {
            "tail rear".to_string()
        } else if handle + 1 == self.benches {
            "tail".to_string()
        } else {
            format!("body {handle}")
        }
    }

    /// An English name for bench `bench` (0-based).
    pub fn bench_name_en(&self, bench: usize) -> String {
        self.handle_name_en(bench)
    }

    /// The handles the paper tabulates: head, body sections 1, 51, 101, 151, 201 (those that
    /// exist), the tail's rear handle.
    pub fn summary_handles(&self) -> Vec<usize> {
        let mut v = vec![0];
        v.extend(
            [1, 51, 101, 151, 201]
                .into_iter()
                .filter(|&k| k + 1 < self.benches),
        );
        v.push(self.benches);
        v
    }
}

impl Default for Dragon {
    fn default() -> Self {
        Self::CONTEST
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contest_spacings() {
        let d = Dragon::CONTEST;
        assert!((d.spacing_m(0) - 2.86).abs() < 1e-12);
        assert!((d.spacing_m(1) - 1.65).abs() < 1e-12);
        assert!((d.spacing_m(222) - 1.65).abs() < 1e-12);
        assert_eq!(d.handles(), 224);
    }

    #[test]
    fn names_follow_the_template() {
        let d = Dragon::CONTEST;
        assert_eq!(d.handle_name(0), "龙头");
        assert_eq!(d.handle_name(1), "第1节龙身");
        assert_eq!(d.handle_name(221), "第221节龙身");
        assert_eq!(d.handle_name(222), "龙尾");
        assert_eq!(d.handle_name(223), "龙尾（后）");
        assert_eq!(d.bench_name(8), "第8节龙身");
    }

    #[test]
    fn outline_reaches_past_the_handles() {
        let d = Dragon::CONTEST;
        let r = d.outline(1, DVec2::new(1.65, 0.0), DVec2::ZERO);
        assert!((r.half_length_m - 1.1).abs() < 1e-12);
        assert!((r.corners()[0].x - (1.65 + 0.275)).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_descriptions() {
        assert!(Dragon::new(1, 3.41, 2.2, 0.3, 0.275).is_err());
        assert!(Dragon::new(5, f64::NAN, 2.2, 0.3, 0.275).is_err());
        assert!(Dragon::new(5, 3.41, 2.2, 0.3, 1.1).is_err());
    }
}
