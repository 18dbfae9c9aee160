//! One moment of a motion for a notebook: every handle's position, velocity and speed, every
//! bench's outline as its four corners, and the closest pair of non-neighbouring benches.

use dragon_answers::formation::MomentPlacer;
use dragon_core::{Dragon, Motion};
use numpy::ndarray::{Array2, Array3};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyString;

use crate::error::Error;

/// The `t_s` argument in seconds. pyo3's own conversion would raise a `TypeError` that says
/// "must be real number, not str" without naming the argument; this one names it and quotes
/// the value.
pub fn time_argument(t_s: &Bound<'_, PyAny>) -> PyResult<f64> {
    // A bool is an int in Python, but `True` is not a moment; the configuration refuses it
    // for numbers too.
    if t_s.is_instance_of::<PyString>() || t_s.is_instance_of::<pyo3::types::PyBool>() {
        return Err(not_a_time(t_s));
    }
    t_s.extract::<f64>().map_err(|_| not_a_time(t_s))
}

fn not_a_time(t_s: &Bound<'_, PyAny>) -> PyErr {
    let written = t_s
        .repr()
        .map_or_else(|_| "?".to_string(), |r| r.to_string());
    PyTypeError::new_err(format!("t_s: must be a number of seconds, got {written}"))
}

/// A placed formation, in arrays.
pub struct FormationArrays {
    /// The moment.
    pub time_s: f64,
    /// The head's arc length along the route (m).
    pub head_sigma_m: f64,
    /// `(H, 2)` handle positions.
    pub positions_m: Array2<f64>,
    /// `(H, 2)` handle velocities.
    pub velocities_m_s: Array2<f64>,
    /// `(H,)` handle speeds.
    pub speeds_m_s: Vec<f64>,
    /// `(B, 4, 2)` bench outline corners, counterclockwise from front-left.
    pub outlines_m: Array3<f64>,
    /// The closest non-neighbouring pair, 1-based, and its signed separation (negative when
    /// they overlap).
    pub closest: Option<((usize, usize), f64)>,
}

/// Place the dragon of `motion` at `time_s`.
pub fn at(motion: &Motion, time_s: f64) -> Result<FormationArrays, Error> {
    if !time_s.is_finite() {
        return Err(Error::input(format!(
            "t_s: must be a finite time, got {time_s}"
        )));
    }
    let dragon: &Dragon = &motion.dragon;
    let moment = MomentPlacer::default()
        .place(motion, time_s)
        .map_err(|e| Error::input(format!("t_s: no formation at {time_s} s: {e}")))?;
    let formation = &moment.formation;
    let handles = formation.handles();
    let h = handles.len();
    let b = dragon.benches();
    let v = motion.head_speed_m_s;
    let positions_m = Array2::from_shape_fn((h, 2), |(i, k)| handles[i].position.to_array()[k]);
    let velocities_m_s =
        Array2::from_shape_fn((h, 2), |(i, k)| handles[i].velocity(v).to_array()[k]);
    let speeds_m_s = handles.iter().map(|x| (x.speed_ratio * v).abs()).collect();
    let corners: Vec<_> = (0..b)
        .map(|bench| formation.outline(dragon, bench).corners())
        .collect();
    let outlines_m = Array3::from_shape_fn((b, 4, 2), |(i, c, k)| corners[i][c].to_array()[k]);
    let closest = moment
        .closest
        .map(|p| ((p.benches.0 + 1, p.benches.1 + 1), p.separation.distance_m));
    Ok(FormationArrays {
        time_s,
        head_sigma_m: formation.head_sigma_m(),
        positions_m,
        velocities_m_s,
        speeds_m_s,
        outlines_m,
        closest,
    })
}
