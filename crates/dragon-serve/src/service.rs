//! The HTTP face of the API, as an axum service: the `Host` check, the body read within its
//! size and time limits, the page's assets, and each endpoint's answer computed in its class
//! (fast ones at once, slow ones under a deadline and once for identical requests in flight),
//! every reply with the same headers and every error as `{ "error": ... }`.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use axum::Router;
use axum::body::Body;
use axum::extract::{Request, State};
use axum::http::{HeaderValue, Method, StatusCode, header};
use axum::middleware::{self, Next};
use axum::response::Response;
use dragon_core::{Cancel, Stop};
use tower_http::limit::RequestBodyLimitLayer;
use tower_http::timeout::RequestBodyTimeoutLayer;

use crate::api::{Api, Reply, no_such_endpoint, parse_request};
use crate::assets;
use crate::endpoint::{Class, Endpoint};
use crate::error::ApiError;
use crate::flight::Flights;
use crate::host::HostPolicy;
use crate::limits::Limits;
use crate::shed::Gate;

/// What every request shares.
pub struct Shared {
    api: Api,
    limits: Limits,
    host: HostPolicy,
    fast: Gate,
    slow: Gate,
    flights: Flights,
    /// Slow answers computed (not taken from another request's computation).
    computed: Arc<AtomicUsize>,
}

impl Shared {
    /// The state of a server with these answers and limits, answering to `host`;
    /// `computed` counts the slow answers computed.
    pub fn new(api: Api, host: HostPolicy, computed: Arc<AtomicUsize>) -> Self {
        let limits = *api.limits();
        Self {
            fast: Gate::new(limits.fast_at_once, limits.fast_queue),
            slow: Gate::new(limits.slow_at_once, limits.slow_queue),
            api,
            limits,
            host,
            flights: Flights::default(),
            computed,
        }
    }
}

/// The service: the `Host` check outermost, then the body limits, then the answer.
pub fn router(shared: Arc<Shared>) -> Router {
    let limits = shared.limits;
    Router::new()
        .fallback(answer)
        .layer(RequestBodyTimeoutLayer::new(limits.body_timeout))
        .layer(RequestBodyLimitLayer::new(limits.max_body_bytes))
        .layer(middleware::from_fn_with_state(
            Arc::clone(&shared),
            declared_length,
        ))
        .layer(middleware::from_fn_with_state(
            Arc::clone(&shared),
            check_host,
        ))
        .with_state(shared)
}

/// Refuse a request whose `Host` does not name this server.
async fn check_host(State(s): State<Arc<Shared>>, request: Request, next: Next) -> Response {
    let host = request
        .headers()
        .get(header::HOST)
        .map(|h| h.to_str().unwrap_or("\u{fffd}"));
    match s.host.check(host) {
        Ok(()) => next.run(request).await,
        Err(e) => respond(Err(e), false),
    }
}

/// Refuse a body declared larger than the limit before reading any of it (the limit layer
/// stops a longer one while it is read).
async fn declared_length(State(s): State<Arc<Shared>>, request: Request, next: Next) -> Response {
    let declared = request
        .headers()
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    let max = s.limits.max_body_bytes as u64;
    if let Some(n) = declared.filter(|&n| n > max) {
        // A body a little over the limit is read and dropped first, so that the client (which
        // may send it all before it reads) gets the answer rather than a reset connection;
        // a larger one is not waited for.
        if n <= DRAIN_FACTOR * max {
            drain(request.into_body(), s.limits.body_timeout).await;
        }
        let mut r = respond(Err(too_big(&s.limits)), false);
        r.headers_mut()
            .insert(header::CONNECTION, HeaderValue::from_static("close"));
        return r;
    }
    next.run(request).await
}

/// Bodies declared up to this many times the limit are read and dropped before the 413.
const DRAIN_FACTOR: u64 = 4;

/// Read and drop a body, for at most `timeout`.
async fn drain(mut body: Body, timeout: Duration) {
    use http_body_util::BodyExt;
    let _ = tokio::time::timeout(timeout, async {
        while let Some(Ok(_)) = body.frame().await {}
    })
    .await;
}

fn too_big(limits: &Limits) -> ApiError {
    ApiError::new(
        413,
        format!(
            "request body: larger than the limit of {} bytes",
            limits.max_body_bytes
        ),
    )
}

/// Answer one request.
async fn answer(State(s): State<Arc<Shared>>, request: Request) -> Response {
    let arrival = Instant::now();
    let method = request.method().clone();
    let path = request.uri().path().to_string();
    let head = method == Method::HEAD;
    let reply = if let Some(name) = path.strip_prefix("/api/") {
        if method == Method::POST {
            post(&s, name, request.into_body(), arrival).await
        } else {
            Err(ApiError::new(
                405,
                format!("{path}: use POST with a JSON body"),
            ))
        }
    } else if method == Method::GET || head {
        match assets::find(&path) {
            Some(asset) => Ok(Reply {
                status: 200,
                content_type: asset.content_type,
                body: asset.body.to_vec(),
            }),
            None => Err(ApiError::new(
                404,
                format!("{path}: no such page (the explorer serves / and its API)"),
            )),
        }
    } else {
        Err(ApiError::new(
            405,
            format!("{path}: only GET is served here"),
        ))
    };
    respond(reply, head)
}

/// Read the body within its limits.
async fn read_body(s: &Shared, body: Body) -> Result<Vec<u8>, ApiError> {
    let timeout = s.limits.body_timeout;
    match tokio::time::timeout(timeout, axum::body::to_bytes(body, usize::MAX)).await {
        Ok(Ok(bytes)) => Ok(bytes.to_vec()),
        Ok(Err(e)) => {
            let mut cause: Option<&(dyn std::error::Error + 'static)> = Some(&e);
            while let Some(c) = cause {
                if c.is::<http_body_util::LengthLimitError>() {
                    return Err(too_big(&s.limits));
                }
                if c.is::<tower_http::timeout::TimeoutError>() {
                    return Err(slow_body(timeout));
                }
                cause = c.source();
            }
            Err(ApiError::input(format!(
                "request body: cannot be read: {e}"
            )))
        }
        Err(_) => Err(slow_body(timeout)),
    }
}

fn slow_body(timeout: Duration) -> ApiError {
    ApiError::new(
        408,
        format!(
            "request body: not received within {} s",
            timeout.as_secs_f64()
        ),
    )
}

/// `POST /api/<name>`.
async fn post(
    s: &Arc<Shared>,
    name: &str,
    body: Body,
    arrival: Instant,
) -> Result<Reply, ApiError> {
    let body = read_body(s, body).await?;
    let request = parse_request(&body)?;
    let endpoint = Endpoint::parse(name).ok_or_else(|| no_such_endpoint(name))?;
    match endpoint.class_of(&request) {
        Class::Fast => fast(s, endpoint, request).await,
        Class::Slow => {
            let key = format!("{name}\n{}", String::from_utf8_lossy(&body));
            s.flights
                .answer(key, || slow(s, endpoint, request, arrival))
                .await
        }
    }
}

/// A class full: every slot computing and every place in its queue taken. Its answers take
/// milliseconds (fast) to seconds (slow), so the request is worth sending again after
/// [`RETRY_FAST_S`] or [`RETRY_SLOW_S`].
fn busy(endpoint: Endpoint, gate: &Gate, retry_after_s: u32) -> ApiError {
    ApiError::busy(
        format!(
            "/api/{}: the server is busy with {} answers; try again in {retry_after_s} s",
            endpoint.name(),
            gate.queue()
        ),
        retry_after_s,
    )
}

/// `Retry-After` of a busy answer of the fast class (formations, the page's helpers).
pub const RETRY_FAST_S: u32 = 1;

/// `Retry-After` of a busy answer of the slow class (the questions, first contact).
pub const RETRY_SLOW_S: u32 = 5;

fn failed(endpoint: Endpoint, e: tokio::task::JoinError) -> ApiError {
    ApiError::failure(format!("/api/{}: the answer failed: {e}", endpoint.name()))
}

/// A fast answer: computed as soon as the class has a slot.
async fn fast(
    s: &Arc<Shared>,
    endpoint: Endpoint,
    request: serde_json::Value,
) -> Result<Reply, ApiError> {
    let admitted = s
        .fast
        .admit()
        .ok_or_else(|| busy(endpoint, &s.fast, RETRY_FAST_S))?;
    let computing = s.fast.start(&admitted).await;
    let shared = Arc::clone(s);
    tokio::task::spawn_blocking(move || {
        let _slot = (admitted, computing);
        shared.api.answer(endpoint, &request)
    })
    .await
    .map_err(|e| failed(endpoint, e))?
}

/// A slow answer: computed when the class has a slot, stopped at the deadline.
async fn slow(
    s: &Arc<Shared>,
    endpoint: Endpoint,
    request: serde_json::Value,
    arrival: Instant,
) -> Result<Reply, ApiError> {
    let budget = s.limits.slow_deadline;
    let late = || {
        ApiError::unavailable(format!(
            "/api/{}: took longer than {} s; the computation was stopped (ask for less: fewer benches, a shorter route or span)",
            endpoint.name(),
            budget.as_secs_f64()
        ))
    };
    let deadline = arrival.checked_add(budget);
    let until = |d: Option<Instant>| {
        let d = d.and_then(|d| d.checked_add(Duration::from_millis(200)));
        async move {
            match d {
                Some(d) => tokio::time::sleep_until(d.into()).await,
                None => std::future::pending().await,
            }
        }
    };
    let admitted = s
        .slow
        .admit()
        .ok_or_else(|| busy(endpoint, &s.slow, RETRY_SLOW_S))?;
    let computing = tokio::select! {
        c = s.slow.start(&admitted) => c,
        () = until(deadline) => return Err(late()),
    };
    // The stop is dropped with this future: when the client goes away (the page asks again
    // after an edit and aborts the request before), the computation stops at its next check
    // and frees its slot, where it would have run to its deadline for nobody.
    let stop = Stop::new();
    let mut cancel = deadline.map_or(Cancel::NEVER, Cancel::at);
    if let Some(stop) = &stop {
        cancel = cancel.with_stop(stop);
    }
    let shared = Arc::clone(s);
    let task = tokio::task::spawn_blocking(move || {
        let _slot = (admitted, computing);
        shared.computed.fetch_add(1, Ordering::Relaxed);
        cancel.run(|| shared.api.answer(endpoint, &request))
    });
    let answer = tokio::select! {
        r = task => match r.map_err(|e| failed(endpoint, e))? {
            Err(_) if cancel.is_cancelled() => Err(late()),
            r => r,
        },
        () = until(deadline) => Err(late()),
    };
    drop(stop);
    answer
}

/// The HTTP response of a reply or an error, with the headers every reply carries.
pub fn respond(reply: Result<Reply, ApiError>, head: bool) -> Response {
    let retry_after_s = reply.as_ref().err().and_then(|e| e.retry_after_s);
    let reply = reply.unwrap_or_else(|e| Reply {
        status: e.status,
        content_type: "application/json",
        body: e.to_json().to_string().into_bytes(),
    });
    let body = if head { Vec::new() } else { reply.body };
    let mut response = Response::new(Body::from(body));
    *response.status_mut() =
        StatusCode::from_u16(reply.status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
    let headers = response.headers_mut();
    headers.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static(reply.content_type),
    );
    headers.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    headers.insert(
        header::X_CONTENT_TYPE_OPTIONS,
        HeaderValue::from_static("nosniff"),
    );
    if let Some(seconds) = retry_after_s {
        headers.insert(header::RETRY_AFTER, HeaderValue::from(seconds));
    }
    response
}
