//! The state tables of questions 1 and 4 as numpy arrays: the core's flat, time-major
//! [`StateTable`] is reshaped into `(T,)`, `(T, H, 2)` and `(T, H)` float64 arrays that own
//! the Rust buffers, with no Python object per element.

use dragon_answers::state_tables::turn_state_table;
use dragon_answers::{CoilQuestion, Question, Quiet, RouteTableQuestion};
use dragon_core::StateTable;
use dragon_io::Config;
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;

use crate::error::Error;

/// `(times_s, positions, speeds)` as numpy arrays.
pub type TableArrays<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray3<f64>>,
    Bound<'py, PyArray2<f64>>,
);

/// The question-1 table of `config`: t = 0, `coil.step_s`, … `coil.duration_s`.
pub fn coil(config: &Config) -> Result<StateTable, Error> {
    Ok(CoilQuestion.solve(config, &Quiet)?.table)
}

/// The table of `dragon perform --table`: every handle over the span analysed (`route.from_s`
/// … `route.to_s`, by default from the head at the route's start until the tail's rear handle
/// reaches its end), every `route.step_s`, refused where `dragon perform --table` refuses it.
pub fn route(config: &Config) -> Result<StateTable, Error> {
    Ok(RouteTableQuestion.solve(config, &Quiet)?.table)
}

/// The question-4 table of `config`: t = `turn.from_s`, … `turn.to_s` every `turn.step_s`,
/// refused where `dragon turn` refuses its workbook.
pub fn turn(config: &Config) -> Result<StateTable, Error> {
    Ok(turn_state_table(config)?)
}

/// Move a table into numpy arrays.
pub fn to_numpy<'py>(py: Python<'py>, table: StateTable) -> Result<TableArrays<'py>, Error> {
    let times = table.times_s.len();
    let handles = table.handles;
    let flat: Vec<f64> = table.positions.iter().flat_map(|p| [p.x, p.y]).collect();
    let positions = Array3::from_shape_vec((times, handles, 2), flat)
        .map_err(|e| Error::failure(format!("position table has the wrong shape: {e}")))?;
    let speeds = Array2::from_shape_vec((times, handles), table.speeds_m_s)
        .map_err(|e| Error::failure(format!("speed table has the wrong shape: {e}")))?;
    Ok((
        table.times_s.into_pyarray(py),
        positions.into_pyarray(py),
        speeds.into_pyarray(py),
    ))
}
