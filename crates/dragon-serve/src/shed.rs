//! Load shedding per class of answers: a class computes a few answers at once and lets a
//! bounded number wait; a request past both is refused at once with 503 rather than queued
//! without end. Fast and slow answers have separate gates, so a formation never waits for a
//! slot that a minimum-pitch search holds.

use std::sync::Arc;

use tokio::sync::{OwnedSemaphorePermit, Semaphore};

/// The gate of one class.
pub struct Gate {
    admitted: Arc<Semaphore>,
    computing: Arc<Semaphore>,
    queue: usize,
}

/// A request let in: computing, or waiting for a slot.
pub struct Admitted {
    _permit: OwnedSemaphorePermit,
}

/// A request computing.
pub struct Computing {
    _permit: OwnedSemaphorePermit,
}

impl Gate {
    /// `at_once` answers computed at once, `queue` more waiting.
    pub fn new(at_once: usize, queue: usize) -> Self {
        let at_once = at_once.max(1);
        Self {
            admitted: Arc::new(Semaphore::new(at_once + queue)),
            computing: Arc::new(Semaphore::new(at_once)),
            queue,
        }
    }

    /// Let a request in, or `None` if the class is full.
    pub fn admit(&self) -> Option<Admitted> {
        Arc::clone(&self.admitted)
            .try_acquire_owned()
            .ok()
            .map(|permit| Admitted { _permit: permit })
    }

    /// Wait for a slot to compute in.
    pub async fn start(&self, _admitted: &Admitted) -> Computing {
        let permit = Arc::clone(&self.computing)
            .acquire_owned()
            .await
            .expect("the semaphore is never closed");
        Computing { _permit: permit }
    }

    /// How many may wait.
    pub fn queue(&self) -> usize {
        self.queue
    }
}
