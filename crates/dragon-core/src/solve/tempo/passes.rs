//! The reachability passes of TOPP-RA over the intervals. A backward pass gives each station
//! the largest x from which the end is still reachable: a 2-D linear programme, the largest x
//! at which a convex piecewise-linear function stays at most a level, which is the least of
//! the bounds its few envelope lines set. A forward pass then takes from each station the
//! largest x reachable at the next, which TOPP-RA shows is time-optimal for the discretised
//! problem, and the accelerations that reach it.

use super::constraints::{Interval, Line};
use super::profile::x_within;
use super::{Binding, TempoLimits};

/// The largest x in [0, hi] with `ok(x)`, for a predicate true on an interval from 0.
pub(super) fn largest_where(hi: f64, ok: impl Fn(f64) -> bool) -> f64 {
    if ok(hi) {
        return hi;
    }
    let (mut lo, mut hi) = (0.0, hi);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid
        } else {
            hi = mid
        }
        if hi - lo <= 4.0 * f64::EPSILON * hi {
            break;
        }
    }
    lo
}

/// The largest x in [0, `hi`] with x + c·(scale·αᵢ + βᵢx) ≤ `w` for every line i of `lines`,
/// which `ok` tests: that is, with x + c·(highest lower line) or x − Δ·(lowest upper line)
/// at most w. Each line bounds x by (w − c·scale·αᵢ) / (1 + c·βᵢ) while 1 + c·βᵢ > 0, which
/// every interval keeps (Δ·|r′/r| < 1), so the root is the least of those bounds, found in
/// one sweep; where a line breaks that, or rounding leaves the bound just outside `ok`, the
/// bisection of [`largest_where`] decides instead.
fn largest_on_lines(
    lines: &[Line],
    c: f64,
    scale: f64,
    w: f64,
    hi: f64,
    ok: impl Fn(f64) -> bool,
) -> f64 {
    let mut x = hi;
    for l in lines {
        let g = 1.0 + c * l.beta;
        if g.is_nan() || g <= 0.0 {
            return largest_where(hi, ok);
        }
        x = x.min((w - c * scale * l.alpha) / g);
    }
    if x.is_nan() || x < 0.0 {
        x = 0.0;
    }
    if ok(x) { x } else { largest_where(x, ok) }
}

/// The head's squared speed x and acceleration α at each end of every interval: between its
/// ends α is linear in σ, so x is quadratic and x_b = x_a + Δ(α_a + α_b).
#[derive(Clone, Debug)]
pub(super) struct Passes {
    pub(super) x: Vec<f64>,
    pub(super) alpha_a: Vec<f64>,
    pub(super) alpha_b: Vec<f64>,
    pub(super) binding: Vec<Binding>,
}

impl Passes {
    /// The plan on interval `k`.
    #[inline]
    pub(super) fn on(&self, k: usize) -> IntervalPlan {
        IntervalPlan {
            x_a: self.x[k],
            alpha_a: self.alpha_a[k],
            alpha_b: self.alpha_b[k],
            x_b: self.x[k + 1],
        }
    }
}

/// The plan on one interval: x and α at its start, α at its end and x there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct IntervalPlan {
    pub(super) x_a: f64,
    pub(super) alpha_a: f64,
    pub(super) alpha_b: f64,
    pub(super) x_b: f64,
}

impl IntervalPlan {
    /// (xₐ, αₐ, α_b), which fix the plan on an interval of known length.
    #[inline]
    pub(super) fn key(&self) -> [f64; 3] {
        [self.x_a, self.alpha_a, self.alpha_b]
    }

    /// x at fraction λ of the interval, `d` long.
    #[inline]
    pub(super) fn x_at(&self, d: f64, lambda: f64) -> f64 {
        x_within(self.x_a, self.alpha_a, self.alpha_b, d, lambda)
    }

    /// α at fraction λ.
    #[inline]
    pub(super) fn alpha_at(&self, lambda: f64) -> f64 {
        self.alpha_a + (self.alpha_b - self.alpha_a) * lambda
    }
}

/// The backward pass (the largest x at every station from which the end is reachable) and the
/// forward pass (from each station the largest reachable x at the next), both exact up to
/// bisection on monotone piecewise-linear functions.
///
/// With the head's acceleration αₐ at the start of an interval and α_b at its end,
/// w = xₐ + Δαₐ = x_b − Δα_b. For Δ·|r′/r| < 1, which every interval keeps, xₐ ↦ xₐ + Δαₐ and
/// x_b ↦ x_b − Δα_b are increasing over each end's admissible accelerations, so each
/// reachability question is one root of an increasing function.
pub(super) fn passes(intervals: &[Interval], limits: &TempoLimits) -> Passes {
    let n = intervals.len();
    let mut reachable = vec![0.0; n + 1];
    reachable[n] = if limits.from_rest {
        0.0
    } else {
        let last = &intervals[n - 1];
        let b = &last.ends[1];
        (b.cap * last.shrink).min(b.feasible)
    };
    for k in (0..n).rev() {
        let iv = &intervals[k];
        let [a, b] = &iv.ends;
        let (d, sc) = (iv.delta(), iv.accel_scale);
        let hi_b = reachable[k + 1].min(b.cap * iv.shrink).min(b.feasible);
        // The largest w any admissible end state reaches: x_b − Δ·(lowest α_b) at x_b = hi_b.
        let w_hi = hi_b - d * b.accel.lower_at(hi_b, sc).0;
        let top = (a.cap * iv.shrink).min(a.feasible);
        let ok = |x: f64| {
            let (lo, _) = a.accel.lower_at(x, sc);
            let (up, _) = a.accel.upper_at(x, sc);
            lo <= up && x + d * lo <= w_hi
        };
        // Below `top` the lower line stays under the upper one, so the root is that of
        // x + Δ·(lowest α), a maximum of lines.
        reachable[k] = largest_on_lines(&a.accel.lower, d, sc, w_hi, top, ok);
    }
    let mut x = vec![0.0; n + 1];
    let mut alpha_a = vec![0.0; n];
    let mut alpha_b = vec![0.0; n];
    let mut binding = vec![Binding::Rest; n + 1];
    x[0] = if limits.from_rest { 0.0 } else { reachable[0] };
    for k in 0..n {
        let iv = &intervals[k];
        let [a, b] = &iv.ends;
        let (d, sc) = (iv.delta(), iv.accel_scale);
        let xa = x[k];
        let (up_a, up_handle) = a.accel.upper_at(xa, sc);
        let (lo_a, lo_handle) = a.accel.lower_at(xa, sc);
        let w_max = xa + d * up_a;
        let hi_b = reachable[k + 1].min(b.cap * iv.shrink).min(b.feasible);
        let xb = largest_on_lines(&b.accel.upper, -d, sc, w_max, hi_b, |y| {
            y - d * b.accel.upper_at(y, sc).0 <= w_max
        });
        // Any w in this range reaches x_b. Take the chord (equal accelerations at both ends)
        // where it is admissible: it keeps x inside the interval between its end values
        // instead of bulging above them.
        let w_hi = w_max.min(xb - d * b.accel.lower_at(xb, sc).0);
        let w_lo = (xa + d * lo_a).max(xb - d * b.accel.upper_at(xb, sc).0);
        // On the speed envelope at both ends, follow its tangents instead, so that x hugs
        // the envelope to third order and the between-stations check seldom bites.
        let near_cap = |x: f64, cap: f64| x >= cap * iv.shrink * (1.0 - 1e-3);
        let pref = if near_cap(xa, a.cap) && near_cap(xb, b.cap) {
            // The envelope's slope, scaled to where the plan runs beneath it.
            let slope = |x: f64, cap: f64, slope_inv: f64| -2.0 * x * cap.sqrt() * slope_inv;
            let from_a = xa + 0.5 * d * slope(xa, a.cap, a.slope_inv);
            let from_b = xb - 0.5 * d * slope(xb, b.cap, b.slope_inv);
            0.5 * (from_a + from_b)
        } else {
            0.5 * (xa + xb)
        };
        let w = pref.min(w_hi).max(w_lo.min(w_hi));
        let (aa, ab) = if d > 0.0 {
            ((w - xa) / d, (xb - w) / d)
        } else {
            (0.0, 0.0)
        };
        x[k + 1] = xb;
        alpha_a[k] = if aa.is_finite() { aa } else { 0.0 };
        alpha_b[k] = if ab.is_finite() { ab } else { 0.0 };
        let tol = 1e-9 * (1.0 + up_a.abs().min(1e6));
        binding[k] = if k == 0 && limits.from_rest {
            Binding::Rest
        } else if xa >= a.cap * iv.shrink * (1.0 - 1e-9) {
            a.cap_by
        } else if up_handle != u32::MAX && aa >= up_a - tol {
            Binding::HandleAccel {
                handle: up_handle as usize,
            }
        } else if lo_handle != u32::MAX && aa <= lo_a + tol {
            Binding::HandleAccel {
                handle: lo_handle as usize,
            }
        } else {
            b.cap_by
        };
    }
    binding[n] = if limits.from_rest {
        Binding::Rest
    } else {
        intervals[n - 1].ends[1].cap_by
    };
    Passes {
        x,
        alpha_a,
        alpha_b,
        binding,
    }
}
