//! `fit`: the answers layer's fit of a figure to the configuration's hall, as
//! `dragon fit --json` asks it.

use dragon_answers::fit::{FAMILY_NAMES, Family};
use dragon_answers::{FitFor, FitQuestion, Problem, answer_document};
use pyo3::prelude::*;

use crate::config;
use crate::error::{Error, guarded};

/// `benches`: `None` (the configuration's), a whole number, or `"max"`.
fn benches_wanted(benches: Option<&Bound<'_, PyAny>>) -> Result<(Option<i64>, FitFor), Error> {
    let Some(b) = benches.filter(|b| !b.is_none()) else {
        return Ok((None, FitFor::Scale));
    };
    if let Ok(s) = b.extract::<String>() {
        return if s == "max" {
            Ok((None, FitFor::MostBenches))
        } else {
            Err(Error::input(format!(
                "benches: must be a whole number of benches or \"max\", got {s:?}"
            )))
        };
    }
    if b.is_instance_of::<pyo3::types::PyBool>() {
        return Err(Error::input(
            "benches: must be a whole number of benches or \"max\", got a bool",
        ));
    }
    b.extract::<i64>()
        .map(|n| (Some(n), FitFor::Scale))
        .map_err(|_| {
            Error::input(format!(
                "benches: must be a whole number of benches or \"max\", got {}",
                b.repr().map_or_else(|_| "?".into(), |r| r.to_string())
            ))
        })
}

/// The largest size of a figure that the dragon performs inside the configuration's hall.
///
/// ``config`` must have a ``venue`` (the hall: ``width_m``, ``depth_m``, ``clearance_m``,
/// ``obstacles``, ``entrance``). ``figure`` is a built-in figure (``circle``, ``eight``,
/// ``serpentine`` of ``lanes`` straights, ``coil``, ``double-spiral``), or ``None`` to scale
/// the route in force (``config["route"]``); ``benches`` sets ``dragon.benches``, or with
/// ``"max"`` the most benches that fit the route as given are found instead; ``rotate=True``
/// searches the rotation continuously, not in quarter turns only; ``entrance=True`` brings a
/// built-in figure in through the venue's door (``dragon fit --entrance``).
///
/// Returns the document of ``dragon fit --json`` (without ``files``): ``fits``, ``figure``,
/// ``sized_by``, ``scale``, ``rotation_deg``, ``offset``, ``margin_m``, ``benches``,
/// ``length_m``, ``head_speed_limit_m_s``, the fitted performance's ``venue`` check,
/// ``most_benches`` and ``alternatives`` when nothing fits, ``message`` (the one-line answer)
/// and ``trials``.
#[pyfunction]
#[pyo3(signature = (config=None, figure=None, lanes=3, benches=None, rotate=false, entrance=false))]
pub fn fit<'py>(
    py: Python<'py>,
    config: Option<&Bound<'py, PyAny>>,
    figure: Option<&str>,
    lanes: i64,
    benches: Option<&Bound<'py, PyAny>>,
    rotate: bool,
    entrance: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let lanes = u32::try_from(lanes)
        .map_err(|_| Error::input(format!("lanes: {lanes} lanes; a serpentine has 1 to 20")))?;
    let figure = figure
        .map(|name| Family::parse(name, lanes))
        .transpose()
        .map_err(|p| {
            let key = p
                .key
                .as_deref()
                .unwrap_or("figure")
                .trim_start_matches("--");
            Error::input(format!("{key}: {}", p.reason))
        })?;
    let (count, wanted) = benches_wanted(benches)?;
    let mut config = config::from_py(config)?;
    if let Some(n) = count {
        config.dragon.benches = n;
        config.validate().map_err(Error::from)?;
    }
    if figure.is_none() && config.route.is_none() {
        return Err(Error::input(format!(
            "figure: fit needs a figure ({FAMILY_NAMES}) or a route (config[\"route\"])"
        ))
        .into());
    }
    let question = FitQuestion {
        figure,
        wanted,
        rotate,
        through_door: entrance,
    };
    let value = py.detach(|| {
        guarded(|| Ok(answer_document(&question, &config).map_err(Problem::for_request)?))
    })?;
    pythonize::pythonize(py, &value)
        .map_err(|e| Error::failure(format!("cannot convert the document: {e}")).into())
}
