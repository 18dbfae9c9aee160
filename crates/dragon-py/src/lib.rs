//! `bench_dragon`: the exact bench-dragon engine as a Python extension module.
//!
//! Each function takes `config`, a dict with the TOML file's tables and keys (or `None` for the
//! contest values), validates it with the CLI's own code, releases the GIL while the engine
//! runs, and returns numpy arrays (tables, formations) or the CLI's `--json` documents as
//! dicts. Bad input raises `ValueError` with the CLI's one-line message; any other failure,
//! a Rust panic included, raises `RuntimeError`. The Python side (`python/bench_dragon`)
//! re-exports these functions and carries the type stub.

mod config;
mod error;
mod fit;
mod moment;
mod tables;

use dragon_answers::{Asked, PitchScanQuestion, ScanRange, answer_document};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error::{Error, guarded};
use crate::tables::TableArrays;
use dragon_answers::formation::MotionKind;

/// Positions and speeds of every handle along the coil-in spiral (question 1).
///
/// The times are 0, ``coil.step_s``, … ``coil.duration_s`` (300 s every 1 s by default).
/// Returns ``(times_s, positions, speeds)``: float64 arrays of shapes ``(T,)``, ``(T, H, 2)``
/// (x, y in metres) and ``(T, H)`` (speed magnitudes in m/s), H the number of handles
/// (handle 0 is the head's front handle, H-1 the tail's rear handle).
#[pyfunction]
#[pyo3(signature = (config=None))]
fn coil_table<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<TableArrays<'py>> {
    let config = config::from_py(config)?;
    let table = py.detach(|| guarded(|| tables::coil(&config)))?;
    Ok(tables::to_numpy(py, table)?)
}

/// Positions and speeds of every handle through the S-curve turnaround (question 4).
///
/// The clock has t = 0 when the head starts the turn; the times are ``turn.from_s``, …
/// ``turn.to_s`` every ``turn.step_s`` (-100 s to 100 s every 1 s by default). Returns
/// ``(times_s, positions, speeds)`` shaped as in :func:`coil_table`.
#[pyfunction]
#[pyo3(signature = (config=None))]
fn turn_table<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<TableArrays<'py>> {
    let config = config::from_py(config)?;
    let table = py.detach(|| guarded(|| tables::turn(&config)))?;
    Ok(tables::to_numpy(py, table)?)
}

/// Positions and speeds of every handle over a whole performance on the route in force.
///
/// The route is ``config["route"]`` (the TOML ``[route]`` table with its ``[[route.segment]]``
/// list), or without one the contest route of question 4 built from ``[turn]``. The times run
/// over the span ``dragon perform`` analyses (``route.from_s`` … ``route.to_s``; by default from
/// the head at the route's start until the tail's rear handle reaches its end) every
/// ``route.step_s``, on the route's clock (t = 0 when the head reaches the start of segment
/// ``route.clock_segment``). Returns ``(times_s, positions, speeds)`` shaped as in
/// :func:`coil_table`: the table of ``dragon perform --table``.
#[pyfunction]
#[pyo3(signature = (config=None))]
fn route_table<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<TableArrays<'py>> {
    let config = config::from_py(config)?;
    let table = py.detach(|| guarded(|| tables::route(&config)))?;
    Ok(tables::to_numpy(py, table)?)
}

/// The whole dragon at one moment ``t_s`` (seconds) of a motion.
///
/// ``motion`` is ``"coil"`` (questions 1-2: coiling in, t = 0 at the start) or ``"route"``
/// (the route in force, as in :func:`route_table`: ``config["route"]`` or question 4's route,
/// on which t = 0 when the head starts the turn). Returns a dict with
/// ``time_s``, ``head_sigma_m`` (the head's arc length along the route), ``positions_m``
/// ``(H, 2)``, ``velocities_m_s`` ``(H, 2)``, ``speeds_m_s`` ``(H,)``, ``outlines_m``
/// ``(B, 4, 2)`` (each bench's corners, counterclockwise from its front-left one) and
/// ``closest``: ``{"benches": (a, b), "separation_m": d}`` for the closest pair of
/// non-neighbouring benches (1-based; ``d < 0`` when they overlap), or ``None``.
#[pyfunction]
#[pyo3(signature = (t_s, config=None, motion="coil"))]
fn formation<'py>(
    py: Python<'py>,
    t_s: &Bound<'py, PyAny>,
    config: Option<&Bound<'py, PyAny>>,
    motion: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let t_s = moment::time_argument(t_s)?;
    let kind = MotionKind::from_name(motion).map_err(Error::from)?;
    let config = config::from_py(config)?;
    let f = py.detach(|| {
        guarded(|| {
            let motion = kind.motion(&config).map_err(Error::from)?;
            moment::at(&motion, t_s)
        })
    })?;
    let d = PyDict::new(py);
    d.set_item("time_s", f.time_s)?;
    d.set_item("head_sigma_m", f.head_sigma_m)?;
    d.set_item("positions_m", f.positions_m.into_pyarray(py))?;
    d.set_item("velocities_m_s", f.velocities_m_s.into_pyarray(py))?;
    d.set_item("speeds_m_s", PyArray1::from_vec(py, f.speeds_m_s))?;
    d.set_item("outlines_m", f.outlines_m.into_pyarray(py))?;
    match f.closest {
        Some((benches, separation_m)) => {
            let c = PyDict::new(py);
            c.set_item("benches", benches)?;
            c.set_item("separation_m", separation_m)?;
            d.set_item("closest", c)?;
        }
        None => d.set_item("closest", py.None())?,
    }
    Ok(d)
}

/// Solve a question's document from `config` with the GIL released, as a dict.
fn document<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
    asked: Asked,
) -> PyResult<Bound<'py, PyAny>> {
    let config = config::from_py(config)?;
    let value = py.detach(|| guarded(|| Ok(asked.document(&config)?)))?;
    pythonize::pythonize(py, &value)
        .map_err(|e| Error::failure(format!("cannot convert the document: {e}")).into())
}

/// Question 2: the termination time T, the first moment two non-neighbouring benches touch.
///
/// Returns the document of ``dragon collide --json`` (without ``files``): ``time_s``,
/// ``benches`` ``[a, b]`` (1-based, 1 = head), ``names``, ``head`` (``x_m``, ``y_m``,
/// ``theta_rad``, ``r_m``), the touching ``corner`` and ``side``, ``separation_m`` and
/// ``steps``; ``terminates`` is ``False`` (and ``time_s`` ``None``) if the head reaches the
/// spiral centre first.
#[pyfunction]
#[pyo3(signature = (config=None))]
fn collide<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    document(py, config, Asked::Collide)
}

/// Question 3: the smallest pitch (m) for which the head coils in to the turnaround circle of
/// radius ``turn.radius_m`` with no contact on the way, to 1e-8 m.
///
/// Returns the document of ``dragon min-pitch --json``: ``pitch_m``, ``head_r_m`` (the head's
/// radius at the limiting contact), ``benches`` ``[a, b]``, ``time_s``, ``bracket_m`` and the
/// evidence that the answer is exact (``below_pitch_m``, ``overlap_below_m``).
///
/// With ``scan={"from_m": a, "to_m": b, "step_m": h}``, every pitch a, a + h, … b is decided
/// instead, in parallel, and the document is that of ``dragon min-pitch --scan a:b:h --json``
/// (without ``files``): ``radius_m``, ``intervals_m`` (the runs of feasible pitches, each
/// ``[first, last]``) and ``points`` (``pitch_m``, ``feasible``, ``contact_time_s``,
/// ``benches``, ``min_separation_m``).
#[pyfunction]
#[pyo3(signature = (config=None, scan=None))]
fn min_pitch<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
    scan: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let Some(scan) = scan.filter(|s| !s.is_none()) else {
        return document(py, config, Asked::MinPitch);
    };
    let range: serde_json::Value = pythonize::depythonize(scan).map_err(|e| {
        Error::input(format!(
            "scan: must be a dict {{\"from_m\", \"to_m\", \"step_m\"}} of numbers: {e}"
        ))
    })?;
    let question = PitchScanQuestion {
        range: ScanRange::from_json(&range, "scan").map_err(Error::from)?,
        separations: false,
        key: "scan".into(),
    };
    let config = config::from_py(config)?;
    let value = py.detach(|| guarded(|| Ok(answer_document(&question, &config)?)))?;
    pythonize::pythonize(py, &value)
        .map_err(|e| Error::failure(format!("cannot convert the document: {e}")).into())
}

/// Question 4: the S-curve turnaround of ``[turn]``.
///
/// Returns the document of ``dragon turn --json`` (without ``files``): ``length_m``,
/// ``radii_m`` ``[first, second]``, ``angle_rad``, ``entry`` and ``exit`` (``x_m``, ``y_m``),
/// the arc ``centres``, the ``ratio_table`` that answers whether changing the ratio shortens
/// the turn, ``chain_jump`` and a ``summary`` of the table (use :func:`turn_table` for all of it).
#[pyfunction]
#[pyo3(signature = (config=None))]
fn turn<'py>(py: Python<'py>, config: Option<&Bound<'py, PyAny>>) -> PyResult<Bound<'py, PyAny>> {
    document(py, config, Asked::Turn)
}

/// Question 5: the largest head speed (m/s) on the question-4 route for which no handle moves
/// faster than ``turn.max_handle_speed_m_s``.
///
/// Returns the document of ``dragon max-speed --json``: ``head_speed_m_s``, ``max_ratio``
/// (the largest handle-to-head speed ratio), ``time_s`` (when, at 1 m/s on the question-4
/// clock), ``handle`` (0-based) and the answer for other radius ratios.
#[pyfunction]
#[pyo3(signature = (config=None))]
fn max_speed<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    document(py, config, Asked::MaxSpeed)
}

/// The whole performance on the route in force (``config["route"]``, or the contest route of
/// question 4 built from ``[turn]``).
///
/// Returns the document of ``dragon perform --json`` (without ``files``): ``length_m``,
/// ``segments`` (``kind``, ``length_m``, ``start``, ``end``), ``time_s`` ``[from, to]``,
/// ``first_contact`` (``None`` or ``{"time_s", "benches"}``), every contact window in
/// ``contacts``, ``chain_jump``, ``max_ratio``, ``max_ratio_time_s``, ``max_ratio_handle``,
/// ``head_speed_limit_m_s`` and the ``footprint`` of every bench outline over the span; with a
/// ``[venue]`` in ``config``, ``venue``: the performance checked against the hall (``fits``,
/// ``margin_m``, ``worst``, ``gaps``, ``touches``), the CLI's document.
#[pyfunction]
#[pyo3(signature = (config=None))]
fn perform<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    document(py, config, Asked::Perform)
}

/// The tempo plan: the fastest head-speed schedule along the route in force under
/// ``[tempo]``'s handle speed and acceleration limits.
///
/// Returns the document of ``dragon tempo --json`` (without ``files``): ``time_s``,
/// ``exact_time_s``, ``constant`` (``head_speed_m_s``, ``time_s``), ``envelope_time_s``,
/// ``saving`` and the ``profile`` (``station_m``, ``time_s``, ``head_speed_m_s``,
/// ``binding``) at every station; with a ``[venue]`` in ``config``, ``venue``, the same check
/// of the hall as :func:`perform`'s.
///
/// With ``sections=K`` (a whole number from 1 to 12, or ``"auto"``; ``tempo.sections``
/// otherwise) the plan is the fastest of at most K constant head speeds, the document that of
/// ``dragon tempo --sections K --json``: ``time_s`` and the profile are the sectioned plan's,
/// ``exact_time_s`` the exact plan's, and ``sections`` lists each section's stations, times,
/// ``head_speed_m_s``, ``beats_per_minute`` and ``binding``.
#[pyfunction]
#[pyo3(signature = (config=None, sections=None))]
fn tempo<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
    sections: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let Some(sections) = sections.filter(|s| !s.is_none()) else {
        return document(py, config, Asked::Tempo);
    };
    let value: serde_json::Value = pythonize::depythonize(sections)
        .map_err(|e| Error::input(format!("sections: must be a whole number or \"auto\": {e}")))?;
    let sections: dragon_io::tempo::Sections =
        serde_json::from_value(value).map_err(|e| Error::input(format!("sections: {e}")))?;
    let mut config = config::from_py(config)?;
    config.tempo.sections = Some(sections);
    let value = py.detach(|| guarded(|| Ok(Asked::Tempo.document(&config)?)))?;
    pythonize::pythonize(py, &value)
        .map_err(|e| Error::failure(format!("cannot convert the document: {e}")).into())
}

/// A question's document as JSON text, byte for byte what ``dragon serve`` answers at
/// ``/api/<question>`` and what ``dragon <question> --json`` prints without ``files``:
/// all three come from one function of the answers layer.
///
/// ``question`` is one of ``collide``, ``min-pitch``, ``turn``, ``max-speed``, ``perform``,
/// ``tempo``.
#[pyfunction]
#[pyo3(signature = (question, config=None))]
fn document_json<'py>(
    py: Python<'py>,
    question: &str,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<String> {
    let asked = Asked::from_name(question).ok_or_else(|| {
        let names: Vec<&str> = Asked::ALL.iter().map(|q| q.name()).collect();
        Error::input(format!(
            "question: {question:?} is not a question with a document; one of {}",
            names.join(", ")
        ))
    })?;
    let config = config::from_py(config)?;
    Ok(py.detach(|| guarded(|| Ok(asked.document(&config)?.to_string())))?)
}

/// Read a TOML configuration file into the dict that ``config`` arguments take.
///
/// The file is checked as ``dragon --config FILE`` checks it: a bad value raises
/// ``ValueError`` with the CLI's message (``FILE line N: ...`` or ``key: reason``), an unreadable
/// file ``OSError``. The dict holds the keys written in the file; missing keys keep their
/// contest values.
#[pyfunction]
fn load_config<'py>(py: Python<'py>, path: std::path::PathBuf) -> PyResult<Bound<'py, PyAny>> {
    // The CLI's reader, capped at the CLI's size: a device or a huge file is refused, not
    // read until memory runs out.
    let (text, _) = dragon_io::Config::read_text(&path).map_err(|e| match e {
        dragon_io::ConfigError::Read(..) => pyo3::exceptions::PyOSError::new_err(e.to_string()),
        other => PyErr::from(Error::from(other)),
    })?;
    let table = config::toml_table(&text, &path.display().to_string())?;
    Ok(pythonize::pythonize(py, &table)
        .map_err(|e| Error::failure(format!("cannot convert the configuration: {e}")))?)
}

/// Parse TOML text (the configuration file's format) into the dict that ``config`` arguments
/// take, checked as :func:`load_config` checks a file; messages name the source ``config``.
#[pyfunction]
fn parse_config<'py>(py: Python<'py>, toml_text: &str) -> PyResult<Bound<'py, PyAny>> {
    let table = config::toml_table(toml_text, "config")?;
    Ok(pythonize::pythonize(py, &table)
        .map_err(|e| Error::failure(format!("cannot convert the configuration: {e}")))?)
}

/// Test hook: panics inside the engine's guard, which must raise ``RuntimeError`` rather than
/// abort the interpreter.
#[pyfunction]
fn _panic_inside_guard(py: Python<'_>) -> PyResult<()> {
    py.detach(|| {
        guarded(|| -> Result<(), Error> { panic!("deliberate panic from _panic_inside_guard") })
    })?;
    Ok(())
}

/// The native module `bench_dragon._native`.
#[pymodule]
#[pyo3(name = "_native")]
fn bench_dragon(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(coil_table, m)?)?;
    m.add_function(wrap_pyfunction!(turn_table, m)?)?;
    m.add_function(wrap_pyfunction!(formation, m)?)?;
    m.add_function(wrap_pyfunction!(collide, m)?)?;
    m.add_function(wrap_pyfunction!(min_pitch, m)?)?;
    m.add_function(wrap_pyfunction!(turn, m)?)?;
    m.add_function(wrap_pyfunction!(max_speed, m)?)?;
    m.add_function(wrap_pyfunction!(perform, m)?)?;
    m.add_function(wrap_pyfunction!(tempo, m)?)?;
    m.add_function(wrap_pyfunction!(document_json, m)?)?;
    m.add_function(wrap_pyfunction!(route_table, m)?)?;
    m.add_function(wrap_pyfunction!(load_config, m)?)?;
    m.add_function(wrap_pyfunction!(parse_config, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_inside_guard, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
