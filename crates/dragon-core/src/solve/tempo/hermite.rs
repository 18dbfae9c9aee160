//! The models of a handle's ratio between stations, from its exact ratios and slopes. The
//! speed check models |rᵢ| on each interval by the cubic Hermite interpolant of the values
//! and slopes at its ends (error Δ⁴·max|r⁗|/384, about 1e-12 at the default step, but
//! measured up to 2.3e-9 in the S-turn), and where that is too close to call, by the quintic
//! Hermite interpolant that adds the formation at the middle. The acceleration check and the
//! subdivision use the quintic throughout (error O(Δ⁶·r⁽⁶⁾), below 1e-12 of the ratio at
//! the default step).

use super::grid::StationState;

/// The cubic Hermite interpolant of (r_a, Δr′_a, r_b, Δr′_b) at λ ∈ [0, 1].
#[inline]
pub(super) fn hermite(h: &[f64; 4], l: f64) -> f64 {
    let (l2, l3) = (l * l, l * l * l);
    (2.0 * l3 - 3.0 * l2 + 1.0) * h[0]
        + (l3 - 2.0 * l2 + l) * h[1]
        + (-2.0 * l3 + 3.0 * l2) * h[2]
        + (l3 - l2) * h[3]
}

/// The nodes of the quintic Hermite interpolant on [0, 1]: each of 0, ½ and 1 twice.
const QUINTIC_NODES: [f64; 6] = [0.0, 0.0, 0.5, 0.5, 1.0, 1.0];

/// The quintic Hermite interpolant of a handle's exact ratio and slope at the start, middle
/// and end of an interval `span_m` long, on t ∈ [0, 1], evaluated over the part of it from
/// t = `from`, `width` long, as λ ∈ [0, 1].
#[derive(Clone, Copy, Debug)]
pub(super) struct ModelSpan {
    pub(super) span_m: f64,
    pub(super) from: f64,
    pub(super) width: f64,
}

impl ModelSpan {
    /// The model of a whole interval `span_m` long.
    pub(super) fn whole(span_m: f64) -> Self {
        Self {
            span_m,
            from: 0.0,
            width: 1.0,
        }
    }

    /// The Newton coefficients of the quintic through ratios `r` and slopes `s` (per metre)
    /// at the interval's start, middle and end (divided differences on the doubled nodes
    /// [`QUINTIC_NODES`]).
    pub(super) fn quintic(&self, r: [f64; 3], s: [f64; 3]) -> [f64; 6] {
        let z = QUINTIC_NODES;
        let df = s.map(|v| v * self.span_m);
        let mut c = [r[0], r[0], r[1], r[1], r[2], r[2]];
        for j in 1..6 {
            for i in (j..6).rev() {
                c[i] = if j == 1 && i % 2 == 1 {
                    df[i / 2]
                } else {
                    (c[i] - c[i - 1]) / (z[i] - z[i - j])
                };
            }
        }
        c
    }

    /// The quintic of handle `i`'s ratio from its exact ratios and slopes in the states at
    /// an interval's start, middle and end.
    pub(super) fn quintic_of(&self, [a, m, b]: [&StationState; 3], i: usize) -> [f64; 6] {
        self.quintic(
            [a.ratios[i], m.ratios[i], b.ratios[i]],
            [a.slopes_after[i], m.slopes_after[i], b.slopes_before[i]],
        )
    }

    /// The modelled ratio and its slope (per metre) at fraction `l` of the part modelled.
    #[inline]
    pub(super) fn at(&self, c: &[f64; 6], l: f64) -> (f64, f64) {
        let l = self.from + self.width * l;
        let z = QUINTIC_NODES;
        let (mut p, mut dp) = (c[5], 0.0);
        for k in (0..5).rev() {
            dp = dp * (l - z[k]) + p;
            p = p * (l - z[k]) + c[k];
        }
        (p, dp / self.span_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_reproduces_a_cubic() {
        let f = |t: f64| 1.0 + 0.3 * t - 0.2 * t * t + 0.05 * t * t * t;
        let df = |t: f64| 0.3 - 0.4 * t + 0.15 * t * t;
        let h = [f(0.0), df(0.0), f(1.0), df(1.0)];
        for l in [0.0, 0.2, 0.5, 0.9, 1.0] {
            assert!((hermite(&h, l) - f(l)).abs() < 1e-15);
        }
    }

    /// The quintic model of a quintic is that quintic, in value and slope per metre, over
    /// the whole interval and over a part of it.
    #[test]
    fn the_quintic_model_reproduces_a_quintic() {
        let d = 0.05;
        let r = |s: f64| 0.9 - 2.0 * s + 30.0 * s * s - 500.0 * s.powi(3) + 4e4 * s.powi(5);
        let dr = |s: f64| -2.0 + 60.0 * s - 1500.0 * s * s + 2e5 * s.powi(4);
        let whole = ModelSpan::whole(d);
        let c = whole.quintic([r(0.0), r(0.5 * d), r(d)], [dr(0.0), dr(0.5 * d), dr(d)]);
        for l in [0.0, 0.1, 0.37, 0.5, 0.8, 1.0] {
            let (v, s) = whole.at(&c, l);
            assert!((v - r(d * l)).abs() < 1e-14, "value at {l}");
            assert!((s - dr(d * l)).abs() < 1e-11, "slope at {l}");
        }
        let part = ModelSpan {
            span_m: d,
            from: 0.25,
            width: 0.25,
        };
        for l in [0.0, 0.5, 1.0] {
            let (v, _) = part.at(&c, l);
            assert!((v - r(d * (0.25 + 0.25 * l))).abs() < 1e-14, "part at {l}");
        }
    }
}
