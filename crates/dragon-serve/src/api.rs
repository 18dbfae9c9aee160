//! The JSON API: routing, request limits, configuration parsing, and the answers.
//!
//! Every `POST /api/...` body is a JSON object whose `config` holds the TOML file's tables
//! and keys (every key optional). Bad input is answered with status 400 and
//! `{ "error": "<key>: <reason>" }`, the line the CLI prints; work that is unreasonable for
//! one request (too many benches or frames, a body over the size limit) with another 4xx
//! that says which limit. Nothing here panics on input, and nothing touches the file system:
//! the only paths served are the embedded assets.

use std::collections::VecDeque;
use std::io::{Cursor, Read};
use std::sync::Mutex;

use dragon_io::Config;
use serde_json::{Value, json};
use tiny_http::{Header, Method, Request, Response};

use crate::{assets, formation};

/// Limits on what one request may ask for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Largest request body accepted, in bytes.
    pub max_body_bytes: usize,
    /// Most benches one request may compute with.
    pub max_benches: usize,
    /// Most frames one formation request may ask for.
    pub max_frames: usize,
    /// Most handle states (frames × handles) one formation request may ask for.
    pub max_handle_states: usize,
    /// Threads for the slow endpoints (the questions, first contact, workbooks): they are
    /// computed apart from the workers, so that formations always find a free one.
    pub slow_at_once: usize,
    /// Slow requests that may wait for those threads; more are refused with 503.
    pub slow_queue: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_body_bytes: 4 << 20,
            max_benches: 10_000,
            max_frames: 100_000,
            max_handle_states: 2_000_000,
            slow_at_once: 2,
            slow_queue: 64,
        }
    }
}

/// A request that cannot be answered: the status and the one-line reason.
#[derive(Clone, Debug, PartialEq)]
pub struct ApiError {
    /// HTTP status, 4xx for the client's fault, 500 otherwise.
    pub status: u16,
    /// One line: `<key>: <reason>`.
    pub message: String,
}

impl ApiError {
    /// Bad input (400).
    pub fn input(message: impl Into<String>) -> Self {
        Self {
            status: 400,
            message: message.into(),
        }
    }

    /// Valid input that asks for more work than one request may (422).
    pub fn too_much(message: impl Into<String>) -> Self {
        Self {
            status: 422,
            message: message.into(),
        }
    }

    /// A failure of the server's own (500).
    pub fn failure(message: impl Into<String>) -> Self {
        Self {
            status: 500,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for ApiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {}", self.status, self.message)
    }
}

impl std::error::Error for ApiError {}

impl From<dragon_io::ConfigError> for ApiError {
    fn from(e: dragon_io::ConfigError) -> Self {
        Self::input(e.to_string())
    }
}

impl From<dragon_core::InputError> for ApiError {
    fn from(e: dragon_core::InputError) -> Self {
        Self::input(dragon_io::keys::input_message(&e))
    }
}

/// Answers of the slow endpoints, kept by (endpoint, body): a class that asks the same
/// question gets it computed once.
type Cache = Mutex<VecDeque<(String, Result<Vec<u8>, ApiError>)>>;
const CACHE_ENTRIES: usize = 64;

/// What a successful answer carries.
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
        Self {
            status: 200,
            content_type: "application/json",
            body: value.to_string().into_bytes(),
        }
    }
}

/// The request handler shared by every worker.
pub struct Api {
    limits: Limits,
    initial: Value,
    cache: Cache,
    /// Answer only requests addressed to a loopback name (against DNS rebinding: a web page
    /// elsewhere whose name resolves to 127.0.0.1 cannot read the API).
    loopback_hosts_only: bool,
}

/// A slow request with its body read, waiting for a slow thread.
pub struct SlowJob {
    request: Request,
    endpoint: String,
    body: Vec<u8>,
}

/// The slow endpoints: the question documents and the workbooks.
const DOCUMENTS: [&str; 6] = [
    "collide",
    "min-pitch",
    "turn",
    "max-speed",
    "perform",
    "tempo",
];

impl Api {
    /// A handler with these limits; the page starts from the configuration `initial` (the
    /// JSON form of a TOML file, `{}` for the contest values).
    pub fn new(limits: Limits, initial: Value) -> Self {
        Self {
            limits,
            initial,
            cache: Mutex::new(VecDeque::new()),
            loopback_hosts_only: false,
        }
    }

    /// Refuse (403) requests whose `Host` is not a loopback name: for a server bound to a
    /// loopback address.
    pub fn with_loopback_hosts_only(mut self, on: bool) -> Self {
        self.loopback_hosts_only = on;
        self
    }

    /// The limits in force.
    pub fn limits(&self) -> &Limits {
        &self.limits
    }

    /// Answer one request (errors are answered too; a client gone away is ignored), or,
    /// for a slow endpoint, read its body and hand it back to be answered by
    /// [`Api::answer_slow`] on another thread.
    pub fn answer(&self, mut request: Request) -> Option<SlowJob> {
        let path = request.url().split('?').next().unwrap_or("").to_string();
        let method = request.method().clone();
        if self.loopback_hosts_only
            && let Some(host) = request
                .headers()
                .iter()
                .find(|h| h.field.equiv("Host"))
                .map(|h| h.value.as_str().to_string())
            && !is_loopback_host(&host)
        {
            respond(
                request,
                Err(ApiError {
                    status: 403,
                    message: format!(
                        "Host: {host} is not a name of this machine's loopback; open http://127.0.0.1 or http://localhost"
                    ),
                }),
            );
            return None;
        }
        let reply = match (&method, path.as_str()) {
            (Method::Get | Method::Head, p) if !p.starts_with("/api/") => match assets::find(p) {
                Some(asset) => Ok(Reply {
                    status: 200,
                    content_type: asset.content_type,
                    body: asset.body.to_vec(),
                }),
                None => Err(ApiError {
                    status: 404,
                    message: format!("{p}: no such page (the explorer serves / and its API)"),
                }),
            },
            (Method::Post, p) if p.starts_with("/api/") => {
                let endpoint = &p["/api/".len()..];
                match self.read_body(&mut request) {
                    Ok(body) if is_slow(endpoint) => {
                        return Some(SlowJob {
                            request,
                            endpoint: endpoint.to_string(),
                            body,
                        });
                    }
                    Ok(body) => self.post(endpoint, &body),
                    Err(e) => Err(e),
                }
            }
            (_, p) if p.starts_with("/api/") => Err(ApiError {
                status: 405,
                message: format!("{p}: use POST with a JSON body"),
            }),
            (_, p) => Err(ApiError {
                status: 405,
                message: format!("{p}: only GET is served here"),
            }),
        };
        respond(request, reply);
        None
    }

    /// Compute and send the answer of a slow request.
    pub fn answer_slow(&self, job: SlowJob) {
        let reply = self.post(&job.endpoint, &job.body);
        respond(job.request, reply);
    }

    /// Refuse a slow request because too many are waiting.
    pub fn refuse_busy(&self, job: SlowJob) {
        respond(
            job.request,
            Err(ApiError {
                status: 503,
                message: format!(
                    "/api/{}: the server is busy with {} answers; try again shortly",
                    job.endpoint, self.limits.slow_queue
                ),
            }),
        );
    }

    fn read_body(&self, request: &mut Request) -> Result<Vec<u8>, ApiError> {
        let max = self.limits.max_body_bytes;
        let too_big = || ApiError {
            status: 413,
            message: format!("request body: larger than the limit of {max} bytes"),
        };
        if request.body_length().is_some_and(|n| n > max) {
            return Err(too_big());
        }
        let mut body = Vec::new();
        request
            .as_reader()
            .take(max as u64 + 1)
            .read_to_end(&mut body)
            .map_err(|e| ApiError::input(format!("request body: cannot be read: {e}")))?;
        if body.len() > max {
            return Err(too_big());
        }
        Ok(body)
    }

    /// Answer `POST /api/<endpoint>` with this body.
    pub fn post(&self, endpoint: &str, body: &[u8]) -> Result<Reply, ApiError> {
        let request: Value = serde_json::from_slice(body)
            .map_err(|e| ApiError::input(format!("request body: not JSON: {e}")))?;
        if !request.is_object() {
            return Err(ApiError::input("request body: must be a JSON object"));
        }
        match endpoint {
            "formation" => {
                let config = self.config(&request)?;
                let text = formation::frames(&config, &request, &self.limits)?;
                Ok(Reply {
                    status: 200,
                    content_type: "application/json",
                    body: text.into_bytes(),
                })
            }
            "motion" => {
                let config = self.config(&request)?;
                Ok(Reply::json(&formation::motion_info(&config, &request)?))
            }
            "first-contact" => self.slow(endpoint, body, || {
                let config = self.config(&request)?;
                let value = formation::first_contact(&config, &request)?;
                Ok(value.to_string().into_bytes())
            }),
            "parse-toml" => Ok(Reply::json(&parse_toml(&request)?)),
            "initial-config" => Ok(Reply::json(&json!({ "config": self.initial }))),
            "examples" => Ok(Reply::json(&formation::examples())),
            "workbook" => {
                let bytes = self.slow(endpoint, body, || {
                    let config = self.config(&request)?;
                    formation::workbook(&config, &request)
                })?;
                Ok(Reply {
                    status: 200,
                    content_type: "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet",
                    body: bytes.body,
                })
            }
            e if DOCUMENTS.contains(&e) => self.slow(endpoint, body, || {
                let config = self.config(&request)?;
                Ok(document(e, &config)?.to_string().into_bytes())
            }),
            other => Err(ApiError {
                status: 404,
                message: format!(
                    "/api/{other}: no such endpoint (formation, motion, first-contact, collide, min-pitch, turn, max-speed, perform, tempo, workbook, parse-toml, initial-config, examples)"
                ),
            }),
        }
    }

    /// A slow answer: from the cache, or computed behind the gate and cached.
    fn slow(
        &self,
        endpoint: &str,
        body: &[u8],
        compute: impl FnOnce() -> Result<Vec<u8>, ApiError>,
    ) -> Result<Reply, ApiError> {
        let key = format!("{endpoint}\n{}", String::from_utf8_lossy(body));
        let cached = {
            let cache = self.cache.lock().unwrap_or_else(|e| e.into_inner());
            cache
                .iter()
                .find(|(k, _)| *k == key)
                .map(|(_, v)| v.clone())
        };
        let result = match cached {
            Some(r) => r,
            None => {
                let result = compute();
                let mut cache = self.cache.lock().unwrap_or_else(|e| e.into_inner());
                if cache.len() >= CACHE_ENTRIES {
                    cache.pop_front();
                }
                cache.push_back((key, result.clone()));
                result
            }
        };
        result.map(|body| Reply {
            status: 200,
            content_type: "application/json",
            body,
        })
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

fn header(name: &str, value: &str) -> Header {
    // Both are ASCII constants of this module, never input.
    Header::from_bytes(name.as_bytes(), value.as_bytes()).expect("ASCII header")
}

/// The configuration a request carries in `config` (absent or null: the contest values),
/// read and checked by the same code as the TOML file.
pub fn config_from_request(request: &Value) -> Result<Config, ApiError> {
    let value = request.get("config").unwrap_or(&Value::Null);
    Config::from_json(value).map_err(|e| ApiError::input(e.to_string()))
}

/// The document of `dragon <endpoint> --json` for `config`, without its `files`.
pub fn document(endpoint: &str, config: &Config) -> Result<Value, ApiError> {
    let asked = dragon_answers::Asked::from_name(endpoint).ok_or_else(|| ApiError {
        status: 404,
        message: format!("/api/{endpoint}: no such document"),
    })?;
    asked.document(config).map_err(ApiError::from)
}

impl From<dragon_answers::Problem> for ApiError {
    fn from(p: dragon_answers::Problem) -> Self {
        use dragon_answers::ProblemKind;
        match p.kind {
            ProblemKind::BadInput | ProblemKind::NoAnswer => Self::input(p.to_string()),
            ProblemKind::Failure => Self::failure(p.to_string()),
        }
    }
}

/// `POST /api/parse-toml` with `{ "toml": "..." }`: the configuration as JSON tables, after
/// the same validation as `dragon --config`.
pub fn parse_toml(request: &Value) -> Result<Value, ApiError> {
    let text = request
        .get("toml")
        .and_then(Value::as_str)
        .ok_or_else(|| ApiError::input("toml: must be a string holding a configuration file"))?;
    Ok(json!({ "config": toml_to_json(text, "toml")? }))
}

/// A configuration file's text as the JSON `config` of a request, after the same
/// validation as `dragon --config`; `origin` names the text in messages.
pub fn toml_to_json(text: &str, origin: &str) -> Result<Value, ApiError> {
    Config::from_toml(text, origin).map_err(|e| ApiError::input(e.to_string()))?;
    let table: toml::Table =
        toml::from_str(text).map_err(|e| ApiError::input(format!("{origin}: {}", e.message())))?;
    serde_json::to_value(table).map_err(|e| ApiError::failure(e.to_string()))
}

/// Send `reply` (an error as `{ "error": ... }`); a client gone away is ignored.
fn respond(request: Request, reply: Result<Reply, ApiError>) {
    let reply = reply.unwrap_or_else(|e| Reply {
        status: e.status,
        content_type: "application/json",
        body: json!({ "error": e.message }).to_string().into_bytes(),
    });
    let head = *request.method() == Method::Head;
    let length = reply.body.len();
    let mut response = Response::new(
        reply.status.into(),
        vec![
            header("Content-Type", reply.content_type),
            header("Cache-Control", "no-store"),
            header("X-Content-Type-Options", "nosniff"),
        ],
        Cursor::new(reply.body),
        Some(length),
        None,
    );
    if head {
        response = response.with_data(Cursor::new(Vec::new()), Some(0));
    }
    let _ = request.respond(response);
}

/// Whether a `Host` header names the loopback: `localhost`, `127.x.y.z` or `[::1]`, any port.
pub fn is_loopback_host(host: &str) -> bool {
    let name = if let Some(rest) = host.strip_prefix('[') {
        rest.split(']').next().unwrap_or("")
    } else {
        host.split(':').next().unwrap_or("")
    };
    name.eq_ignore_ascii_case("localhost")
        || name
            .parse::<std::net::IpAddr>()
            .is_ok_and(|ip| ip.is_loopback())
}

/// The endpoints answered by the slow threads.
fn is_slow(endpoint: &str) -> bool {
    DOCUMENTS.contains(&endpoint) || endpoint == "first-contact" || endpoint == "workbook"
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn loopback_hosts() {
        for h in [
            "localhost",
            "localhost:8080",
            "127.0.0.1:9",
            "127.1.2.3",
            "[::1]:8080",
        ] {
            assert!(is_loopback_host(h), "{h}");
        }
        for h in [
            "evil.example:8080",
            "10.0.0.1",
            "[2001:db8::1]",
            "localhost.evil",
        ] {
            assert!(!is_loopback_host(h), "{h}");
        }
    }

    #[test]
    fn parsed_toml_comes_back_as_json_tables() {
        let v = parse_toml(&json!({ "toml": "[dragon]\nbenches = 50\n" })).unwrap();
        assert_eq!(v, json!({ "config": { "dragon": { "benches": 50 } } }));
        let e = parse_toml(&json!({ "toml": "[dragon]\nbenches = 1\n" })).unwrap_err();
        assert!(e.message.starts_with("dragon.benches:"), "{}", e.message);
    }

    #[test]
    fn slow_answers_are_cached_by_body() {
        let a = api();
        let body = br#"{"config":{"coil":{"pitch_m":0.7}}}"#;
        let first = a.post("collide", body).ok().unwrap().body;
        assert_eq!(a.cache.lock().unwrap().len(), 1);
        assert_eq!(a.post("collide", body).ok().unwrap().body, first);
        assert_eq!(a.cache.lock().unwrap().len(), 1);
    }
}
