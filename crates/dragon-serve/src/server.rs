//! The HTTP server: a listener, a pool of worker threads that each take the next request
//! from tiny_http's queue, and a stop flag that ends them all within a tenth of a second.
//!
//! tiny_http reads requests on its own small thread pool and queues them; the workers here
//! answer the fast ones (formations, the page) and pass the slow ones (the questions, first
//! contacts, workbooks) to a few threads of their own through a bounded queue, so a
//! minimum-pitch search never holds up the formations other clients ask for.

use std::net::{SocketAddr, TcpListener, ToSocketAddrs};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::api::{Api, Limits, SlowJob};

/// How long a worker waits for a request before it looks at the stop flag again.
const POLL: Duration = Duration::from_millis(100);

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
    http: Arc<tiny_http::Server>,
    address: SocketAddr,
    api: Arc<Api>,
    limits: Limits,
    workers: usize,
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
        let listener = TcpListener::bind(&addrs[..]).map_err(|source| ServeError::Bind {
            address: address.to_string(),
            source,
        })?;
        // tiny_http writes a reply's headers and a body over 1 kB in two writes; with
        // Nagle's algorithm the second waits for the client's delayed ACK (40 ms). Accepted
        // connections inherit TCP_NODELAY from the listener on Linux.
        socket2::SockRef::from(&listener)
            .set_tcp_nodelay(true)
            .map_err(|source| ServeError::Bind {
                address: address.to_string(),
                source,
            })?;
        let bound = listener.local_addr().map_err(|source| ServeError::Bind {
            address: address.to_string(),
            source,
        })?;
        let http =
            tiny_http::Server::from_listener(listener, None).map_err(|e| ServeError::Bind {
                address: address.to_string(),
                source: std::io::Error::other(e.to_string()),
            })?;
        Ok(Self {
            http: Arc::new(http),
            address: bound,
            api: Arc::new(
                Api::new(limits, serde_json::json!({}))
                    .with_loopback_hosts_only(bound.ip().is_loopback()),
            ),
            limits,
            workers: workers.max(1),
        })
    }

    /// Start the page from this configuration (the JSON form of a TOML file) instead of the
    /// contest values.
    pub fn with_initial_config(mut self, config: serde_json::Value) -> Self {
        self.api = Arc::new(
            Api::new(self.limits, config).with_loopback_hosts_only(self.address.ip().is_loopback()),
        );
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

    /// Serve until `stop` becomes true; requests being answered then are finished first.
    pub fn run(self, stop: &AtomicBool) {
        let slow_threads = self.limits.slow_at_once.max(1);
        let (slow_tx, slow_rx) = mpsc::sync_channel::<SlowJob>(self.limits.slow_queue.max(1));
        let slow_rx = Mutex::new(slow_rx);
        std::thread::scope(|scope| {
            for _ in 0..self.workers {
                let (http, api, slow_tx) = (&self.http, &self.api, slow_tx.clone());
                scope.spawn(move || {
                    while !stop.load(Ordering::Relaxed) {
                        match http.recv_timeout(POLL) {
                            Ok(Some(request)) => {
                                if let Some(job) = api.answer(request) {
                                    match slow_tx.try_send(job) {
                                        Ok(()) => {}
                                        Err(
                                            mpsc::TrySendError::Full(job)
                                            | mpsc::TrySendError::Disconnected(job),
                                        ) => api.refuse_busy(job),
                                    }
                                }
                            }
                            Ok(None) => {}
                            Err(_) => std::thread::sleep(POLL),
                        }
                    }
                });
            }
            for _ in 0..slow_threads {
                let (api, slow_rx) = (&self.api, &slow_rx);
                scope.spawn(move || {
                    while !stop.load(Ordering::Relaxed) {
                        let job = {
                            let rx = slow_rx.lock().unwrap_or_else(|e| e.into_inner());
                            rx.recv_timeout(POLL)
                        };
                        if let Ok(job) = job {
                            api.answer_slow(job);
                        }
                    }
                });
            }
            drop(slow_tx);
        });
    }

    /// Serve on a background thread until [`Running::stop`] (for tests and measurements).
    pub fn spawn(self) -> Running {
        let stop = Arc::new(AtomicBool::new(false));
        let address = self.address;
        let url = self.url();
        let flag = Arc::clone(&stop);
        let thread = std::thread::spawn(move || self.run(&flag));
        Running {
            stop,
            thread: Some(thread),
            address,
            url,
        }
    }
}

/// A server serving on a background thread. Dropping it stops it.
pub struct Running {
    stop: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
    address: SocketAddr,
    url: String,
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

/// Worker threads: enough for a class of clients asking for formations while a few slow
/// answers are computed.
pub fn default_workers() -> usize {
    let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
    (2 * cores).clamp(4, 16)
}
