//! The JSON API's answers: each endpoint's request, as JSON, turned into its reply, with no
//! HTTP in sight (the transport is [`crate::service`]).
//!
//! Every `POST /api/...` body is a JSON object whose `config` holds the TOML file's tables
//! and keys (every key optional). Bad input is answered with status 400 and
//! `{ "error": "<key>: <reason>" }`, the line the CLI prints; work that is unreasonable for
//! one request (too many benches or frames) with another 4xx that says which limit. Nothing
//! here panics on input, and nothing touches the file system.

use dragon_answers::{
    Asked, PitchScanQuestion, Question, Quiet, RoutePreviewQuestion, ScanRange, answer_document,
};
use dragon_io::Config;
use dragon_io::tempo::Sections;
use serde_json::{Map, Value};

use crate::endpoint::Endpoint;
pub use crate::error::ApiError;
pub use crate::limits::Limits;
use crate::{floor_plan, formation};

/// What a successful answer carries.
#[derive(Clone, Debug, PartialEq)]
pub struct Reply {
    /// HTTP status.
    pub status: u16,
    /// The `Content-Type`.
    pub content_type: &'static str,
    /// The body.
    pub body: Vec<u8>,
}

impl Reply {
    fn json(value: &Value) -> Self {
        Self::json_bytes(value.to_string().into_bytes())
    }

    /// A JSON reply of these bytes.
    pub fn json_bytes(body: Vec<u8>) -> Self {
        Self {
            status: 200,
            content_type: "application/json",
            body,
        }
    }
}

/// The `Content-Type` of a workbook.
pub const XLSX: &str = "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet";

/// The answers, shared by every request.
pub struct Api {
    limits: Limits,
    initial: Value,
}

impl Api {
    /// A handler with these limits; the page starts from the configuration `initial` (the
    /// JSON form of a TOML file, `{}` for the contest values).
    pub fn new(limits: Limits, initial: Value) -> Self {
        Self { limits, initial }
    }

    /// The limits in force.
    pub fn limits(&self) -> &Limits {
        &self.limits
    }

    /// Answer `POST /api/<endpoint>` with this body, computed here and now: the body read
    /// strictly, then [`Api::answer`].
    pub fn post(&self, endpoint: &str, body: &[u8]) -> Result<Reply, ApiError> {
        let request = parse_request(body)?;
        let endpoint = Endpoint::parse(endpoint).ok_or_else(|| no_such_endpoint(endpoint))?;
        self.answer(endpoint, &request)
    }

    /// The reply of `endpoint` to `request` (a JSON object).
    pub fn answer(&self, endpoint: Endpoint, request: &Value) -> Result<Reply, ApiError> {
        match endpoint {
            Endpoint::Formation => {
                let config = self.config(request)?;
                let text = formation::frames(&config, request, &self.limits)?;
                Ok(Reply::json_bytes(text.into_bytes()))
            }
            Endpoint::Motion => {
                let config = self.config(request)?;
                Ok(Reply::json(&formation::motion_info(&config, request)?))
            }
            Endpoint::FirstContact => {
                let config = self.config(request)?;
                Ok(Reply::json(&formation::first_contact(&config, request)?))
            }
            Endpoint::ParseToml => Ok(Reply::json(&parse_toml(request)?)),
            Endpoint::InitialConfig => Ok(Reply::json(&with_config(self.initial.clone()))),
            Endpoint::Examples => Ok(Reply::json(&formation::examples()?)),
            Endpoint::Workbook => {
                let config = self.config(request)?;
                Ok(Reply {
                    status: 200,
                    content_type: XLSX,
                    body: formation::workbook(&config, request)?,
                })
            }
            Endpoint::Route => {
                let config = self.config(&with_route(request)?)?;
                let preview = RoutePreviewQuestion::default().solve(&config, &Quiet)?;
                let body =
                    serde_json::to_vec(&preview).map_err(|e| ApiError::failure(e.to_string()))?;
                Ok(Reply::json_bytes(body))
            }
            Endpoint::Fit => Ok(Reply::json(&crate::fit::fit(self, request, &self.limits)?)),
            Endpoint::FloorPlan => {
                let config = self.config(request)?;
                Ok(Reply {
                    status: 200,
                    content_type: floor_plan::PDF,
                    body: floor_plan::floor_plan_pdf(&config, request)?,
                })
            }
            // `scan` asks question 3 over a range of pitches, as `dragon min-pitch --scan`.
            Endpoint::Document(Asked::MinPitch)
                if request.get("scan").is_some_and(|s| !s.is_null()) =>
            {
                let config = self.config(request)?;
                let question = PitchScanQuestion {
                    range: ScanRange::from_json(&request["scan"], "scan")?,
                    separations: false,
                    key: "scan".into(),
                };
                Ok(Reply::json(&answer_document(&question, &config)?))
            }
            // `sections` asks for the sectioned plan, as `dragon tempo --sections`.
            Endpoint::Document(Asked::Tempo)
                if request.get("sections").is_some_and(|s| !s.is_null()) =>
            {
                let mut config = self.config(request)?;
                let sections: Sections = serde_json::from_value(request["sections"].clone())
                    .map_err(|e| ApiError::input(format!("sections: {e}")))?;
                config.tempo.sections = Some(sections);
                Ok(Reply::json(&Asked::Tempo.document(&config)?))
            }
            Endpoint::Document(asked) => {
                let config = self.config(request)?;
                Ok(Reply::json(&asked.document(&config)?))
            }
        }
    }

    /// The request's `config`, validated, within the work limits.
    pub fn config(&self, request: &Value) -> Result<Config, ApiError> {
        let config = config_from_request(request)?;
        let benches = config.dragon.benches;
        if benches > self.limits.max_benches as i64 {
            return Err(ApiError::too_much(format!(
                "dragon.benches: the explorer computes at most {} benches per request, got {benches}",
                self.limits.max_benches
            )));
        }
        Ok(config)
    }
}

/// A request body: a JSON object, read strictly (no key given twice).
pub fn parse_request(body: &[u8]) -> Result<Value, ApiError> {
    let request = crate::json::parse_body(body)?;
    if !request.is_object() {
        return Err(ApiError::input("request body: must be a JSON object"));
    }
    Ok(request)
}

/// The answer to `POST /api/<name>` for a name that is no endpoint.
pub fn no_such_endpoint(name: &str) -> ApiError {
    ApiError::new(
        404,
        format!("/api/{name}: no such endpoint ({})", Endpoint::list()),
    )
}

/// The configuration a request carries in `config` (absent or null: the contest values),
/// read and checked by the same code as the TOML file.
pub fn config_from_request(request: &Value) -> Result<Config, ApiError> {
    let value = request.get("config").unwrap_or(&Value::Null);
    Config::from_json(value).map_err(ApiError::from)
}

/// The request with its `route` (a `[route]` table as JSON, if given) laid over its
/// `config`'s, as `dragon --route` lays a route file over `--config`: the route is replaced
/// whole, the other tables kept.
pub fn with_route(request: &Value) -> Result<Value, ApiError> {
    let Some(route) = request.get("route").filter(|r| !r.is_null()) else {
        return Ok(request.clone());
    };
    if !route.is_object() {
        return Err(ApiError::input(format!(
            "route: must be a [route] table (a JSON object), got {route}"
        ))
        .with_key("route"));
    }
    let mut config = match request.get("config") {
        None | Some(Value::Null) => Value::Object(Map::new()),
        Some(c) if c.is_object() => c.clone(),
        Some(other) => {
            return Err(ApiError::input(format!(
                "config: must be an object of configuration tables, got {other}"
            ))
            .with_key("config"));
        }
    };
    config["route"] = route.clone();
    Ok(with_config(config))
}

/// `{ "config": config }`: a request, or the reply that hands a configuration back.
fn with_config(config: Value) -> Value {
    Value::Object(Map::from_iter([("config".to_string(), config)]))
}

/// `POST /api/parse-toml` with `{ "toml": "..." }`: the configuration as JSON tables, after
/// the same validation as `dragon --config`.
pub fn parse_toml(request: &Value) -> Result<Value, ApiError> {
    let text = request
        .get("toml")
        .and_then(Value::as_str)
        .ok_or_else(|| ApiError::input("toml: must be a string holding a configuration file"))?;
    Ok(with_config(toml_to_json(text, "toml")?))
}

/// A configuration file's text as the JSON `config` of a request, after the same
/// validation as `dragon --config`; `origin` names the text in messages.
pub fn toml_to_json(text: &str, origin: &str) -> Result<Value, ApiError> {
    Config::from_toml(text, origin).map_err(|e| ApiError::input(e.to_string()))?;
    let table: toml::Table =
        toml::from_str(text).map_err(|e| ApiError::input(format!("{origin}: {}", e.message())))?;
    serde_json::to_value(table).map_err(|e| ApiError::failure(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn api() -> Api {
        Api::new(Limits::default(), json!({}))
    }

    #[test]
    fn absent_config_is_the_contest_and_bad_values_name_their_key() {
        assert_eq!(config_from_request(&json!({})).unwrap(), Config::default());
        let e = config_from_request(&json!({ "config": { "turn": { "ratio": 0 } } })).unwrap_err();
        assert_eq!(e.status, 400);
        assert!(e.message.starts_with("turn.ratio:"), "{}", e.message);
    }

    #[test]
    fn work_limits_are_4xx_not_work() {
        let tight = Api::new(
            Limits {
                max_benches: 100,
                ..Limits::default()
            },
            json!({}),
        );
        let e = tight
            .config(&json!({ "config": { "dragon": { "benches": 101 } } }))
            .unwrap_err();
        assert_eq!(e.status, 422);
        assert!(e.message.starts_with("dragon.benches:"), "{}", e.message);
        let body = json!({ "times_s": vec![0.0; 9_000] }).to_string();
        let e = api().post("formation", body.as_bytes()).err().unwrap();
        assert_eq!(e.status, 422);
        assert!(e.message.starts_with("times_s:"), "{}", e.message);
    }

    #[test]
    fn parsed_toml_comes_back_as_json_tables() {
        let v = parse_toml(&json!({ "toml": "[dragon]\nbenches = 50\n" })).unwrap();
        assert_eq!(v, json!({ "config": { "dragon": { "benches": 50 } } }));
        let e = parse_toml(&json!({ "toml": "[dragon]\nbenches = 1\n" })).unwrap_err();
        assert!(e.message.starts_with("dragon.benches:"), "{}", e.message);
    }

    #[test]
    fn every_endpoint_is_answered_and_an_unknown_one_is_listed() {
        let a = api();
        let e = a.post("nope", b"{}").unwrap_err();
        assert_eq!(e.status, 404);
        assert!(
            e.message.contains("(formation, motion, first-contact"),
            "{}",
            e.message
        );
        let r = a
            .post("collide", br#"{"config":{"coil":{"pitch_m":0.7}}}"#)
            .unwrap();
        assert_eq!(r.content_type, "application/json");
        assert_eq!(
            a.post("initial-config", b"{}").unwrap().body,
            br#"{"config":{}}"#
        );
        assert_eq!(a.post("formation", b"[]").unwrap_err().status, 400);
    }
}
