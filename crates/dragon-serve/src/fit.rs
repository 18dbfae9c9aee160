//! `POST /api/fit`: the largest size of a built-in figure, or of the route in force, that the
//! dragon performs inside the configuration's `[venue]` with no contact and no chain jump,
//! and where it stands: the answers layer's [`FitQuestion`], as `dragon fit --json` asks it,
//! with the fitted route's `fit.toml` as text under `toml` when something fits.
//!
//! The request is the configuration (`config`, with its `[venue]`) and, as `/api/route`
//! takes it, an optional `route` laid over it; then `figure` (one of
//! [`FAMILY_NAMES`], absent or null for the route in force), `lanes` (a serpentine's, 3
//! unless given) and `benches` (a number for `dragon.benches`, or `"max"` for the most that
//! fit the route as given), `rotate` (`true` to search the rotation continuously, not in
//! quarter turns only) and `entrance` (`true` to bring a built-in figure in through the
//! venue's door). A fit performs the route dozens of times, so it is bounded
//! further than one performance: at most [`Limits::max_fit_bench_metres`], the benches times
//! the hall's longer side.

use dragon_answers::fit::family::MAX_LANES;
use dragon_answers::fit::files::fit_toml;
use dragon_answers::fit::{FAMILY_NAMES, Family};
use dragon_answers::{FitFor, FitQuestion, Problem, Question, Quiet, document};
use serde_json::Value;

use crate::api::{Api, ApiError, Limits, with_route};

/// The keys a fit request may carry.
const KEYS: [&str; 7] = [
    "config", "route", "figure", "lanes", "benches", "rotate", "entrance",
];

/// The request's `figure` and `lanes` as a built-in figure (`None`: the route in force).
fn figure(request: &Value) -> Result<Option<Family>, ApiError> {
    let lanes = match request.get("lanes") {
        None | Some(Value::Null) => 3,
        Some(v) => v
            .as_u64()
            .filter(|n| (1..=u64::from(MAX_LANES)).contains(n))
            .ok_or_else(|| {
                ApiError::input(format!(
                    "lanes: must be a whole number of lanes from 1 to {MAX_LANES}, got {v}"
                ))
                .with_key("lanes")
            })? as u32,
    };
    match request.get("figure") {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(name)) => Family::parse(name, lanes)
            .map(Some)
            .map_err(|p| ApiError::input(format!("figure: {}", p.reason)).with_key("figure")),
        Some(other) => Err(ApiError::input(format!(
            "figure: must be the name of a figure ({FAMILY_NAMES}) or null, got {other}"
        ))
        .with_key("figure")),
    }
}

/// The request's switch `key` (`rotate`: the rotation is searched continuously; `entrance`:
/// a built-in figure comes in through the venue's door), false when absent.
fn switch(request: &Value, key: &str) -> Result<bool, ApiError> {
    match request.get(key) {
        None | Some(Value::Null) => Ok(false),
        Some(Value::Bool(b)) => Ok(*b),
        Some(other) => {
            Err(ApiError::input(format!("{key}: must be true or false, got {other}")).with_key(key))
        }
    }
}

/// The request's `benches`: `Some(n)` to set `dragon.benches`, and whether the most that fit
/// is asked.
fn benches(request: &Value) -> Result<(Option<i64>, FitFor), ApiError> {
    match request.get("benches") {
        None | Some(Value::Null) => Ok((None, FitFor::Scale)),
        Some(Value::String(s)) if s == "max" => Ok((None, FitFor::MostBenches)),
        Some(v) => match v.as_i64() {
            Some(n) => Ok((Some(n), FitFor::Scale)),
            None => Err(ApiError::input(format!(
                "benches: must be a whole number of benches or \"max\", got {v}"
            ))
            .with_key("benches")),
        },
    }
}

/// The request as a fit question and the configuration it is asked of, within the limits.
fn question(
    api: &Api,
    request: &Value,
    limits: &Limits,
) -> Result<(FitQuestion, dragon_io::Config), ApiError> {
    if let Some(map) = request.as_object()
        && let Some(unknown) = map.keys().find(|k| !KEYS.contains(&k.as_str()))
    {
        return Err(ApiError::input(format!(
            "{unknown}: not a key of a fit request ({})",
            KEYS.join(", ")
        ))
        .with_key(unknown.clone()));
    }
    let figure = figure(request)?;
    let (count, wanted) = benches(request)?;
    let rotate = switch(request, "rotate")?;
    let through_door = switch(request, "entrance")?;
    let mut request = with_route(request)?;
    if let Some(n) = count {
        let config = match request.get_mut("config") {
            Some(c @ Value::Object(_)) => c,
            Some(other) if !other.is_null() => {
                return Err(ApiError::input(format!(
                    "config: must be an object of configuration tables, got {other}"
                ))
                .with_key("config"));
            }
            _ => {
                request["config"] = Value::Object(Default::default());
                &mut request["config"]
            }
        };
        match config.get_mut("dragon") {
            Some(Value::Object(dragon)) => {
                dragon.insert("benches".into(), n.into());
            }
            _ => config["dragon"] = serde_json::json!({ "benches": n }),
        }
    }
    let config = api.config(&request)?;
    if config.venue.is_none() {
        return Err(ApiError::input(
            "venue: fit needs the hall: a [venue] table with width_m and depth_m in config",
        )
        .with_key("venue"));
    }
    if figure.is_none() && config.route.is_none() {
        return Err(ApiError::input(format!(
            "figure: fit needs a figure ({FAMILY_NAMES}) or a route (config.route or route)"
        ))
        .with_key("figure"));
    }
    // The search for the most benches bisects on the count, up to 300, on the route as
    // given: a few dozen performances, bounded by the search itself and the deadline.
    let benches = config.dragon.benches as f64;
    let side = config
        .venue
        .as_ref()
        .map_or(0.0, |v| v.width_m.max(v.depth_m));
    let work = benches * side;
    if wanted == FitFor::Scale && work > limits.max_fit_bench_metres {
        return Err(ApiError::too_much(format!(
            "dragon.benches: a fit performs the route dozens of times, and the explorer fits at most {} bench-metres (benches × the hall's longer side) per request, got {benches} × {side} m",
            limits.max_fit_bench_metres
        ))
        .with_key("dragon.benches"));
    }
    Ok((
        FitQuestion {
            figure,
            wanted,
            rotate,
            through_door,
        },
        config,
    ))
}

/// The fit document, with the fitted route's TOML under `toml` (null when nothing fits).
pub fn fit(api: &Api, request: &Value, limits: &Limits) -> Result<Value, ApiError> {
    let (question, config) = question(api, request, limits)?;
    let answer = question
        .solve(&config, &Quiet)
        .map_err(Problem::for_request)?;
    let mut doc = document(&answer)?;
    let toml = match &answer.fitted {
        Some(f) => Value::String(fit_toml(&answer, f)?),
        None => Value::Null,
    };
    if let Value::Object(map) = &mut doc {
        map.insert("toml".into(), toml);
    }
    Ok(doc)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn api() -> Api {
        Api::new(Limits::default(), json!({}))
    }

    fn hall() -> Value {
        json!({ "width_m": 24.0, "depth_m": 18.0, "clearance_m": 1.0 })
    }

    #[test]
    fn bad_keys_are_named_and_too_many_benches_refused_before_any_work() {
        let a = api();
        let l = Limits::default();
        let err = |r: Value| fit(&a, &r, &l).unwrap_err();
        let e = err(json!({ "config": { "venue": hall() }, "figure": "square" }));
        assert_eq!((e.status, e.key.as_deref()), (400, Some("figure")));
        assert!(e.message.contains("circle, eight"), "{}", e.message);
        let e = err(json!({ "config": { "venue": hall() }, "figure": "serpentine", "lanes": 0 }));
        assert_eq!((e.status, e.key.as_deref()), (400, Some("lanes")));
        let e =
            err(json!({ "config": { "venue": hall() }, "figure": "circle", "benches": "most" }));
        assert_eq!((e.status, e.key.as_deref()), (400, Some("benches")));
        let e = err(json!({ "config": {}, "figure": "circle" }));
        assert_eq!((e.status, e.key.as_deref()), (400, Some("venue")));
        let e = err(json!({ "config": { "venue": hall() } }));
        assert_eq!((e.status, e.key.as_deref()), (400, Some("figure")));
        let e = err(json!({ "config": { "venue": hall() }, "figure": "circle", "colour": 1 }));
        assert_eq!((e.status, e.key.as_deref()), (400, Some("colour")));
        let e = err(json!({ "config": { "venue": hall() }, "figure": "circle", "benches": 1 }));
        assert_eq!(e.status, 400);
        assert!(e.message.starts_with("dragon.benches:"), "{}", e.message);
        // 209 benches × 24 m is more than 5,000 bench-metres; so is the contest's 223 in a
        // hall of 30 m.
        let e = err(json!({ "config": { "venue": hall() }, "figure": "circle", "benches": 209 }));
        assert_eq!((e.status, e.key.as_deref()), (422, Some("dragon.benches")));
        let wide = json!({ "width_m": 30.0, "depth_m": 18.0 });
        let e = err(json!({ "config": { "venue": wide }, "figure": "circle" }));
        assert_eq!((e.status, e.key.as_deref()), (422, Some("dragon.benches")));
    }

    /// The door's refusals name the request's keys, without the command line's dashes.
    #[test]
    fn an_entrance_request_names_its_keys() {
        let a = api();
        let l = Limits::default();
        let small = json!({ "benches": 12 });
        let err = |r: Value| fit(&a, &r, &l).unwrap_err();
        let e = err(json!({ "config": { "venue": hall() }, "figure": "circle", "entrance": 1 }));
        assert_eq!((e.status, e.key.as_deref()), (400, Some("entrance")));
        let e = err(json!({
            "config": { "venue": hall(), "dragon": small },
            "figure": "circle",
            "entrance": true,
        }));
        assert_eq!((e.status, e.key.as_deref()), (400, Some("venue.entrance")));
        let mut door = hall();
        door["entrance"] = json!({ "x_m": 12.0, "y_m": 0.0, "width_m": 2.5 });
        let e = err(json!({
            "config": { "venue": door, "dragon": small },
            "figure": "circle",
            "entrance": true,
            "rotate": true,
        }));
        assert_eq!((e.status, e.key.as_deref()), (400, Some("rotate")));
        assert!(e.message.starts_with("rotate: "), "{}", e.message);
    }

    #[test]
    fn a_circle_that_fits_comes_with_its_toml() {
        let r = json!({
            "config": { "venue": hall(), "dragon": { "benches": 12 } },
            "figure": "circle",
        });
        let doc = fit(&api(), &r, &Limits::default()).unwrap();
        assert_eq!(doc["fits"], true, "{doc}");
        assert_eq!(doc["benches"], 12);
        let text = doc["toml"].as_str().unwrap();
        let c = dragon_io::Config::from_toml(text, "toml").unwrap();
        assert!(c.route.is_some() && c.venue.is_some(), "{text}");
    }
}
