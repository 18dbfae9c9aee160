//! The HTTP server: a listener, a tokio runtime, and hyper serving the [`crate::service`]
//! on each connection, with a time limit on every request's head; a stop flag ends it.
//!
//! Accepting never gives up: a failure to accept (the process out of open files, say) closes
//! the oldest idle connection, waits a moment and tries again. The number of connections is
//! bounded ([`crate::connections`]), and so is what each class of answers takes on
//! ([`crate::shed`]).

use std::net::{SocketAddr, TcpListener, ToSocketAddrs};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use axum::body::Body;
use hyper::server::conn::http1;
use hyper_util::rt::{TokioIo, TokioTimer};

use crate::api::Api;
use crate::connections::{Connections, fitting_limit};
use crate::host::HostPolicy;
use crate::limits::Limits;
use crate::service::{Shared, router};

/// How often the stop flag is looked at.
const POLL: Duration = Duration::from_millis(100);
/// How long requests in progress at a stop may take to finish.
const DRAIN: Duration = Duration::from_secs(5);

/// Why the server could not start.
#[derive(Debug)]
pub enum ServeError {
    /// The address could not be bound (in use, not permitted, not an address of this host).
    Bind {
        /// What was asked for, as written.
        address: String,
        /// The system's reason.
        source: std::io::Error,
    },
    /// The host and port do not name an address.
    Address(String),
}

impl std::fmt::Display for ServeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Bind { address, source } => {
                if source.kind() == std::io::ErrorKind::AddrInUse {
                    write!(
                        f,
                        "--port: {address} is already in use (another server is listening there; choose another port)"
                    )
                } else {
                    write!(f, "--host: cannot listen on {address}: {source}")
                }
            }
            Self::Address(a) => write!(f, "--host: {a} is not an address to listen on"),
        }
    }
}

impl std::error::Error for ServeError {}

/// A bound server, ready to run.
pub struct Server {
    listener: TcpListener,
    address: SocketAddr,
    host: HostPolicy,
    limits: Limits,
    initial: serde_json::Value,
    workers: usize,
    computed: Arc<AtomicUsize>,
}

impl Server {
    /// Bind `address` (port 0 picks a free port) with the default limits and worker count.
    pub fn bind(address: &str) -> Result<Self, ServeError> {
        Self::bind_with(address, Limits::default(), default_workers())
    }

    /// Bind `address` with the given limits and number of worker threads.
    pub fn bind_with(address: &str, limits: Limits, workers: usize) -> Result<Self, ServeError> {
        let addrs: Vec<SocketAddr> = address
            .to_socket_addrs()
            .map_err(|_| ServeError::Address(address.to_string()))?
            .collect();
        if addrs.is_empty() {
            return Err(ServeError::Address(address.to_string()));
        }
        let bind_error = |source| ServeError::Bind {
            address: address.to_string(),
            source,
        };
        let listener = listen(&addrs).map_err(bind_error)?;
        let bound = listener.local_addr().map_err(bind_error)?;
        let name = address
            .rsplit_once(':')
            .map_or(address, |(host, _)| host)
            .to_string();
        Ok(Self {
            listener,
            address: bound,
            host: HostPolicy::new(bound, &name),
            limits,
            initial: serde_json::Value::Object(serde_json::Map::new()),
            workers: workers.max(1),
            computed: Arc::new(AtomicUsize::new(0)),
        })
    }

    /// Start the page from this configuration (the JSON form of a TOML file) instead of the
    /// contest values.
    pub fn with_initial_config(mut self, config: serde_json::Value) -> Self {
        self.initial = config;
        self
    }

    /// The address actually bound.
    pub fn local_addr(&self) -> SocketAddr {
        self.address
    }

    /// The page's URL.
    pub fn url(&self) -> String {
        match self.address {
            SocketAddr::V6(a) => format!("http://[{}]:{}/", a.ip(), a.port()),
            SocketAddr::V4(a) => format!("http://{}:{}/", a.ip(), a.port()),
        }
    }

    /// Serve until `stop` becomes true; requests being answered then are given a few
    /// seconds to finish.
    pub fn run(self, stop: &AtomicBool) {
        let runtime = match tokio::runtime::Builder::new_multi_thread()
            .worker_threads(self.workers)
            .thread_name("dragon-serve")
            .enable_all()
            .build()
        {
            Ok(r) => r,
            Err(e) => {
                eprintln!("dragon serve: cannot start the server's threads: {e}");
                return;
            }
        };
        runtime.block_on(self.serve(stop));
        runtime.shutdown_timeout(Duration::from_millis(100));
    }

    async fn serve(self, stop: &AtomicBool) {
        let listener = match tokio::net::TcpListener::from_std(self.listener) {
            Ok(l) => l,
            Err(e) => {
                eprintln!("dragon serve: cannot listen: {e}");
                return;
            }
        };
        let api = Api::new(self.limits, self.initial);
        let shared = Arc::new(Shared::new(api, self.host, self.computed));
        let app = router(shared);
        let connections = Arc::new(Connections::new(fitting_limit(self.limits.max_connections)));
        let mut http = http1::Builder::new();
        http.timer(TokioTimer::new())
            .header_read_timeout(self.limits.header_timeout)
            .keep_alive(true);
        let mut last_complaint: Option<Instant> = None;
        loop {
            let accepted = tokio::select! {
                a = listener.accept() => a,
                () = tokio::time::sleep(POLL) => {
                    if stop.load(Ordering::Relaxed) { break; }
                    continue;
                }
            };
            let stream = match accepted {
                Ok((stream, _)) => stream,
                Err(e) => {
                    // Out of open files (or another passing failure): make room and retry.
                    connections.evict_idle();
                    if last_complaint.is_none_or(|t| t.elapsed() > Duration::from_secs(60)) {
                        eprintln!("dragon serve: cannot accept a connection ({e}); retrying");
                        last_complaint = Some(Instant::now());
                    }
                    tokio::time::sleep(Duration::from_millis(10)).await;
                    continue;
                }
            };
            let _ = stream.set_nodelay(true);
            let registry = Arc::clone(&connections);
            let (app, http) = (app.clone(), http.clone());
            tokio::spawn(async move {
                let Some(registered) = registry.register() else {
                    return; // every connection busy: this one is closed at once
                };
                let conn = Arc::clone(&registered.conn);
                let service = hyper::service::service_fn(move |request| {
                    let busy = conn.busy();
                    let mut app = app.clone();
                    async move {
                        let response = tower::Service::call(&mut app, request.map(Body::new)).await;
                        drop(busy);
                        response
                    }
                });
                let serving = http.serve_connection(TokioIo::new(stream), service);
                tokio::pin!(serving);
                tokio::select! {
                    _ = serving.as_mut() => {}
                    () = registered.conn.close.notified() => {
                        serving.as_mut().graceful_shutdown();
                        let _ = tokio::time::timeout(DRAIN, serving).await;
                    }
                }
            });
        }
        drop(listener);
        connections.close_all();
        let drained = Instant::now() + DRAIN;
        while !connections.is_empty() && Instant::now() < drained {
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
    }

    /// Serve on a background thread until [`Running::stop`] (for tests and measurements).
    pub fn spawn(self) -> Running {
        let stop = Arc::new(AtomicBool::new(false));
        let address = self.address;
        let url = self.url();
        let computed = Arc::clone(&self.computed);
        let flag = Arc::clone(&stop);
        let thread = std::thread::spawn(move || self.run(&flag));
        Running {
            stop,
            thread: Some(thread),
            address,
            url,
            computed,
        }
    }
}

/// A listener on the first of `addrs` that can be bound, non-blocking, with a backlog long
/// enough for a burst of connections (the standard library's is 128).
fn listen(addrs: &[SocketAddr]) -> std::io::Result<TcpListener> {
    use socket2::{Domain, Socket, Type};
    let mut last = None;
    for addr in addrs {
        let socket = Socket::new(Domain::for_address(*addr), Type::STREAM, None)?;
        #[cfg(unix)]
        socket.set_reuse_address(true)?;
        if let Err(e) = socket.bind(&(*addr).into()) {
            last = Some(e);
            continue;
        }
        socket.listen(BACKLOG)?;
        socket.set_nonblocking(true)?;
        return Ok(socket.into());
    }
    Err(last.unwrap_or_else(|| std::io::Error::other("no address to bind")))
}

/// Connections the system may hold for the server before it accepts them.
const BACKLOG: i32 = 4096;

/// A server serving on a background thread. Dropping it stops it.
pub struct Running {
    stop: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
    address: SocketAddr,
    url: String,
    computed: Arc<AtomicUsize>,
}

impl Running {
    /// The address bound.
    pub fn local_addr(&self) -> SocketAddr {
        self.address
    }

    /// The page's URL.
    pub fn url(&self) -> &str {
        &self.url
    }

    /// Slow answers computed so far (requests answered from another's computation or from
    /// the kept answers not counted).
    pub fn slow_computations(&self) -> usize {
        self.computed.load(Ordering::Relaxed)
    }

    /// Stop serving and wait for the workers to finish.
    pub fn stop(mut self) {
        self.shutdown();
    }

    fn shutdown(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        self.shutdown();
    }
}

/// Worker threads of the runtime: enough to read and write many connections while answers
/// are computed on threads of their own.
pub fn default_workers() -> usize {
    let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
    (2 * cores).clamp(4, 16)
}
