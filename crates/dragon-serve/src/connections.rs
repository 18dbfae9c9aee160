//! The open connections, bounded: each is registered with whether it has a request in
//! progress. At the limit the oldest connection with none (an idle keep-alive, or a client
//! that connected and sent nothing) is told to close to make room for the new one; if every
//! one is busy, the new one is closed at once. The limit is kept below the process's limit
//! on open files, so that accepting never runs out of them in the ordinary way.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use tokio::sync::Notify;

/// One connection's state, shared by its task and the registry.
#[derive(Default)]
pub struct Conn {
    busy: AtomicUsize,
    told: AtomicBool,
    /// Notified when the connection is to close.
    pub close: Notify,
}

impl Conn {
    /// Mark a request in progress until the guard is dropped.
    pub fn busy(self: &Arc<Self>) -> Busy {
        self.busy.fetch_add(1, Ordering::AcqRel);
        Busy(Arc::clone(self))
    }

    fn tell(&self) {
        self.told.store(true, Ordering::Release);
        self.close.notify_one();
    }
}

/// A request in progress on a connection.
pub struct Busy(Arc<Conn>);

impl Drop for Busy {
    fn drop(&mut self) {
        self.0.busy.fetch_sub(1, Ordering::AcqRel);
    }
}

/// The registry of open connections.
pub struct Connections {
    limit: usize,
    next: AtomicU64,
    open: Mutex<BTreeMap<u64, Arc<Conn>>>,
}

/// A registered connection; dropping it unregisters it.
pub struct Registered<'a> {
    id: u64,
    registry: &'a Connections,
    /// Its state.
    pub conn: Arc<Conn>,
}

impl Drop for Registered<'_> {
    fn drop(&mut self) {
        self.registry.lock().remove(&self.id);
    }
}

impl Connections {
    /// At most `limit` open at once.
    pub fn new(limit: usize) -> Self {
        Self {
            limit: limit.max(1),
            next: AtomicU64::new(0),
            open: Mutex::new(BTreeMap::new()),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, BTreeMap<u64, Arc<Conn>>> {
        self.open.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The limit in force.
    pub fn limit(&self) -> usize {
        self.limit
    }

    /// Open connections (some may be closing).
    pub fn len(&self) -> usize {
        self.lock().len()
    }

    /// Whether none is open.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Register a new connection, making room if the limit is reached; `None` if every
    /// open connection has a request in progress.
    pub fn register(&self) -> Option<Registered<'_>> {
        let mut open = self.lock();
        if open.len() >= self.limit {
            let closing = open
                .values()
                .filter(|c| c.told.load(Ordering::Acquire))
                .count();
            if open.len() - closing >= self.limit && !Self::evict(&open) {
                return None;
            }
        }
        let id = self.next.fetch_add(1, Ordering::Relaxed);
        let conn = Arc::new(Conn::default());
        open.insert(id, Arc::clone(&conn));
        Some(Registered {
            id,
            registry: self,
            conn,
        })
    }

    /// Tell the oldest idle connection to close; whether there was one.
    pub fn evict_idle(&self) -> bool {
        Self::evict(&self.lock())
    }

    fn evict(open: &BTreeMap<u64, Arc<Conn>>) -> bool {
        let idle = open
            .values()
            .find(|c| c.busy.load(Ordering::Acquire) == 0 && !c.told.load(Ordering::Acquire));
        match idle {
            Some(c) => {
                c.tell();
                true
            }
            None => false,
        }
    }

    /// Tell every connection to close (when the server stops).
    pub fn close_all(&self) {
        for c in self.lock().values() {
            c.tell();
        }
    }
}

/// The connection limit that fits the open-file limit: `wanted`, but below the soft limit
/// on open files (raised to the hard one first) less a reserve for everything else.
pub fn fitting_limit(wanted: usize) -> usize {
    const RESERVE: u64 = 128;
    match open_file_limit() {
        Some(files) => wanted.min(files.saturating_sub(RESERVE).max(16) as usize),
        None => wanted,
    }
}

#[cfg(unix)]
fn open_file_limit() -> Option<u64> {
    use nix::sys::resource::{Resource, getrlimit, setrlimit};
    let (soft, hard) = getrlimit(Resource::RLIMIT_NOFILE).ok()?;
    if soft < hard && setrlimit(Resource::RLIMIT_NOFILE, hard, hard).is_ok() {
        return Some(hard);
    }
    Some(soft)
}

#[cfg(not(unix))]
fn open_file_limit() -> Option<u64> {
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_the_limit_the_oldest_idle_connection_is_told_to_close() {
        let c = Connections::new(2);
        let a = c.register().unwrap();
        let b = c.register().unwrap();
        let _busy = a.conn.busy();
        let third = c.register().expect("b is idle: room is made");
        assert!(b.conn.told.load(Ordering::Acquire));
        assert!(!a.conn.told.load(Ordering::Acquire));
        let _busy3 = third.conn.busy();
        assert!(c.register().is_none(), "a and the third are busy");
        drop(b);
        assert_eq!(c.len(), 2);
    }
}
