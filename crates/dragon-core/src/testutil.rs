//! Shared helpers for the unit tests.

/// Panic unless |a − b| ≤ tol, showing both values.
#[track_caller]
pub fn assert_close(a: f64, b: f64, tol: f64) {
    assert!(
        (a - b).abs() <= tol,
        "{a} and {b} differ by {} > {tol}",
        (a - b).abs()
    );
}

/// A `2·hl` × `2·hw` rectangle centred on (cx, cy), its axis at `angle` radians.
pub fn rect(cx: f64, cy: f64, angle: f64, hl: f64, hw: f64) -> crate::Rect {
    let (s, c) = f64::sin_cos(angle);
    crate::Rect {
        centre: crate::DVec2::new(cx, cy),
        axis: crate::DVec2::new(c, s),
        half_length_m: hl,
        half_width_m: hw,
    }
}

/// A reproducible stream of numbers uniform in [0, 1) from `seed` (nonzero), by xorshift: for
/// generated test cases that must be the same on every run.
pub fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    }
}
