//! Slow answers computed once: requests that ask the same question while it is being
//! computed wait for that one computation (single-flight), and the last few answers are kept
//! for the requests that ask again. An answer refused for the moment (503: too busy, too
//! slow) is handed to the requests waiting for it but not kept.

use std::collections::VecDeque;
use std::future::Future;
use std::sync::{Arc, Mutex};

use tokio::sync::OnceCell;

use crate::api::Reply;
use crate::error::ApiError;

/// Answers kept, finished or in flight.
const ENTRIES: usize = 64;

type Answer = Result<Reply, ApiError>;

/// Answers by key (the endpoint and the request body).
#[derive(Default)]
pub struct Flights {
    entries: Mutex<VecDeque<(String, Arc<OnceCell<Answer>>)>>,
}

impl Flights {
    /// The answer for `key`: kept, being computed (then waited for), or computed by
    /// `compute` now.
    pub async fn answer<F, Fut>(&self, key: String, compute: F) -> Answer
    where
        F: FnOnce() -> Fut,
        Fut: Future<Output = Answer>,
    {
        let cell = {
            let mut entries = self.entries.lock().unwrap_or_else(|e| e.into_inner());
            match entries.iter().find(|(k, _)| *k == key) {
                Some((_, cell)) => Arc::clone(cell),
                None => {
                    if entries.len() >= ENTRIES {
                        entries.pop_front();
                    }
                    let cell = Arc::new(OnceCell::new());
                    entries.push_back((key.clone(), Arc::clone(&cell)));
                    cell
                }
            }
        };
        let answer = cell.get_or_init(compute).await.clone();
        if answer.as_ref().is_err_and(|e| e.status == 503) {
            let mut entries = self.entries.lock().unwrap_or_else(|e| e.into_inner());
            entries.retain(|(_, c)| !Arc::ptr_eq(c, &cell));
        }
        answer
    }

    /// Answers kept or in flight.
    pub fn len(&self) -> usize {
        self.entries.lock().unwrap_or_else(|e| e.into_inner()).len()
    }

    /// Whether none is.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}
