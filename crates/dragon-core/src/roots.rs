//! One-dimensional root finding and maximisation on a bracket.
//!
//! Contracts: [`brent_root`] needs `f(lo)` and `f(hi)` of opposite signs (or one of them
//! zero) and returns a point within `tol` of a sign change inside `[lo, hi]`.
//! [`golden_max`] assumes `f` unimodal on `[lo, hi]` and returns the maximiser to `tol`;
//! on a multimodal interval it still returns a local maximum that is no worse than the ends.

/// Default absolute tolerance on the argument for time roots, in seconds.
pub const TIME_TOL_S: f64 = 1e-10;

/// Brent's method: a root of `f` in `[lo, hi]` to within `tol`, given a sign change.
///
/// Returns `None` when the ends do not bracket a sign change.
pub fn brent_root(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64, tol: f64) -> Option<f64> {
    let (mut a, mut b) = (lo, hi);
    let (mut fa, mut fb) = (f(a), f(b));
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    if fa.signum() == fb.signum() || fa.is_nan() || fb.is_nan() {
        return None;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol1 || fb == 0.0 {
            return Some(b);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(m) };
        fb = f(b);
    }
    Some(b)
}

/// Golden-section search for a maximum of `f` on `[lo, hi]`, to within `tol` in the argument
/// (or a few units in the last place of the arguments, where `tol` is finer than they can
/// resolve: far from zero the bracket stops shrinking before a tiny absolute `tol`).
/// Returns `(argmax, max)`, never worse than the better end point.
pub fn golden_max(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64, tol: f64) -> (f64, f64) {
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let tol = tol.max(8.0 * f64::EPSILON * lo.abs().max(hi.abs()));
    let (mut a, mut b) = (lo, hi);
    let mut x1 = b - INV_PHI * (b - a);
    let mut x2 = a + INV_PHI * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    // Each step shrinks the bracket by 1/φ; 200 steps take any finite bracket below any tol.
    let mut steps = 0;
    while (b - a).abs() > tol && steps < 200 {
        steps += 1;
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + INV_PHI * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - INV_PHI * (b - a);
            f1 = f(x1);
        }
    }
    let mut best = if f1 > f2 { (x1, f1) } else { (x2, f2) };
    for x in [lo, hi] {
        let fx = f(x);
        if fx > best.1 {
            best = (x, fx);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn golden_search_far_from_zero_ends_with_a_tolerance_finer_than_the_arguments() {
        // At 500 one unit in the last place is 1.1e-13, so a 1e-13 bracket cannot be reached.
        let (x, _) = golden_max(|x| -(x - 500.3).powi(2), 500.0, 501.0, 1e-13);
        assert!((x - 500.3).abs() < 1e-6);
    }
    use crate::testutil::assert_close;

    #[test]
    fn brent_finds_cosine_root() {
        let r = brent_root(f64::cos, 0.0, 3.0, 1e-14).unwrap();
        assert_close(r, std::f64::consts::FRAC_PI_2, 1e-13);
    }

    #[test]
    fn brent_refuses_without_sign_change() {
        assert!(brent_root(|x| x * x + 1.0, -1.0, 1.0, 1e-12).is_none());
    }

    #[test]
    fn golden_finds_a_kinked_maximum() {
        let (x, fx) = golden_max(|x: f64| 1.0 - (x - 0.3).abs(), 0.0, 1.0, 1e-12);
        assert_close(x, 0.3, 1e-10);
        assert_close(fx, 1.0, 1e-10);
    }
}
