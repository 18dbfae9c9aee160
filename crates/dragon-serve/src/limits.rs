//! What one request, one class of answers and the server as a whole may take: body size,
//! work per request, answers computed and waiting at once per class, connections, read
//! timeouts and the deadline of a slow answer. Past a work limit a request gets a 4xx that
//! names it; past a capacity limit, a 503 that says to try again; nothing waits unbounded.

use std::time::Duration;

/// Limits on what one request may ask for and on what the server takes on at once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Largest request body accepted, in bytes; enforced while the body is read.
    pub max_body_bytes: usize,
    /// Most benches one request may compute with.
    pub max_benches: usize,
    /// Most work one fit (`/api/fit`) may ask for, in bench-metres: the benches times the
    /// hall's longer side. A fit performs the route dozens of times (two hundred when
    /// nothing fits), each performance about as long as the benches and the route, which the
    /// hall sizes; 5,000 is the contest's 223 benches in a hall of 22 m, answered in about
    /// 25 s when nothing fits. A search for the most benches (`benches = "max"`) bisects on
    /// the count on the route as given and is not counted so.
    pub max_fit_bench_metres: f64,
    /// Most frames one formation request may ask for.
    pub max_frames: usize,
    /// Most handle states (frames × handles) one formation request may ask for.
    pub max_handle_states: usize,
    /// Slow answers (the questions, first contact, workbooks) computed at once: they run
    /// apart from the fast ones, so that formations never wait behind them.
    pub slow_at_once: usize,
    /// Slow requests that may wait for those; more are refused with 503.
    pub slow_queue: usize,
    /// Fast answers (formations, the page's helpers) computed at once.
    pub fast_at_once: usize,
    /// Fast requests that may wait for those; more are refused with 503.
    pub fast_queue: usize,
    /// Open connections at most (also kept below the limit on open files); past it the
    /// oldest connection with no request in progress is closed to make room.
    pub max_connections: usize,
    /// Time a client has to send a request's line and headers, from the connection's start
    /// or the end of the previous answer.
    pub header_timeout: Duration,
    /// Time a client has to send a request's whole body.
    pub body_timeout: Duration,
    /// Time a slow answer may take, from its request's arrival; its computation is then
    /// stopped and the request answered 503.
    pub slow_deadline: Duration,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_body_bytes: 4 << 20,
            max_benches: 10_000,
            max_fit_bench_metres: 5_000.0,
            max_frames: 100_000,
            max_handle_states: 2_000_000,
            slow_at_once: 2,
            slow_queue: 64,
            fast_at_once: 16,
            fast_queue: 256,
            max_connections: 10_000,
            header_timeout: Duration::from_secs(10),
            body_timeout: Duration::from_secs(10),
            slow_deadline: Duration::from_secs(60),
        }
    }
}
