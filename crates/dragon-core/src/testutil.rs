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
