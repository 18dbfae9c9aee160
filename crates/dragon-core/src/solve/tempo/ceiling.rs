//! The constant-speed ceiling: the fastest head speed w(σ) that, held constant, keeps every
//! handle within both limits at station σ. Held constant (α = 0), handle i moves at rᵢv and its
//! speed changes at r′ᵢv², so w = min(V / max rᵢ, √(A / max |r′ᵢ|), the head's cap).
//!
//! The ceiling is read off the exact plan's final intervals, whose stations are cut at every
//! kink (with r′ on each side) and corner and are finest where either limit binds: at each
//! end, the speed cap is the end's own and the acceleration ceiling is where its envelope
//! lines leave α = 0 admissible. Each interval then gives the cells of a lattice of candidate
//! bounds that it overlaps the lower of its two ends' ceilings, and a cell's ceiling is the
//! least it is given: the slowest speed that some sampled station of the cell allows.

use super::Binding;
use super::constraints::{End, Interval};

/// The constant-speed ceiling over the cells of a lattice on the span.
#[derive(Clone, Debug)]
pub(super) struct Ceiling {
    /// The lattice's bounds, increasing, from the span's start to its end (one more than the
    /// cells).
    pub(super) bounds_m: Vec<f64>,
    /// The least ceiling sampled in each cell, m/s.
    pub(super) speed_m_s: Vec<f64>,
    /// What sets it, and where.
    pub(super) binding: Vec<(Binding, f64)>,
}

/// The ceiling at one end of an interval, m/s, and what sets it.
fn at_end(end: &End) -> (f64, Binding) {
    let mut best = (end.cap, end.cap_by);
    // α = 0 lies under an upper line α ≤ a + b·x (a > 0) while x ≤ a / (−b) for b < 0, and
    // over a lower one α ≥ a + b·x (a < 0) while x ≤ −a / b for b > 0.
    for l in &end.accel.upper {
        if l.beta < 0.0 {
            let x = l.alpha / -l.beta;
            if x < best.0 {
                best = (
                    x,
                    Binding::HandleAccel {
                        handle: l.handle as usize,
                    },
                );
            }
        }
    }
    for l in &end.accel.lower {
        if l.beta > 0.0 {
            let x = -l.alpha / l.beta;
            if x < best.0 {
                best = (
                    x,
                    Binding::HandleAccel {
                        handle: l.handle as usize,
                    },
                );
            }
        }
    }
    (best.0.max(0.0).sqrt(), best.1)
}

impl Ceiling {
    /// The ceiling of `intervals` (consecutive, over `span_m`) on cells `cell_m` long (the
    /// last one shorter).
    pub(super) fn of(intervals: &[Interval], span_m: (f64, f64), cell_m: f64) -> Self {
        let (s0, s1) = span_m;
        let cells = (((s1 - s0) / cell_m).ceil() as usize).max(1);
        let mut bounds_m: Vec<f64> = (0..cells).map(|j| s0 + cell_m * j as f64).collect();
        bounds_m.push(s1);
        let mut speed_m_s = vec![f64::INFINITY; cells];
        let mut binding = vec![(Binding::HeadSpeed, s0); cells];
        let cell_of =
            |sigma: f64| (((sigma - s0) / cell_m).floor().max(0.0) as usize).min(cells - 1);
        for iv in intervals {
            let [a, b] = &iv.ends;
            let (wa, ba) = at_end(a);
            let (wb, bb) = at_end(b);
            let (w, by, at) = if wa <= wb {
                (wa, ba, a.sigma)
            } else {
                (wb, bb, b.sigma)
            };
            for c in cell_of(a.sigma)..=cell_of(b.sigma) {
                if w < speed_m_s[c] {
                    speed_m_s[c] = w;
                    binding[c] = (by, at);
                }
            }
        }
        Self {
            bounds_m,
            speed_m_s,
            binding,
        }
    }

    /// The number of cells.
    pub(super) fn cells(&self) -> usize {
        self.speed_m_s.len()
    }

    /// The least ceiling over cells `from..to`, and the cell that sets it.
    pub(super) fn least(&self, from: usize, to: usize) -> (f64, usize) {
        (from..to).fold((f64::INFINITY, from), |best, c| {
            if self.speed_m_s[c] < best.0 {
                (self.speed_m_s[c], c)
            } else {
                best
            }
        })
    }
}
