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

#[cfg(test)]
mod tests {
    use std::sync::atomic::{AtomicUsize, Ordering};

    use super::*;

    #[test]
    fn identical_keys_share_one_computation_and_a_refusal_is_not_kept() {
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_time()
            .build()
            .unwrap();
        let flights = Flights::default();
        let computed = AtomicUsize::new(0);
        let compute = |status: u16| {
            let computed = &computed;
            move || async move {
                computed.fetch_add(1, Ordering::Relaxed);
                tokio::time::sleep(std::time::Duration::from_millis(20)).await;
                if status == 200 {
                    Ok(Reply::json_bytes(b"{}".to_vec()))
                } else {
                    Err(ApiError::new(status, "no"))
                }
            }
        };
        runtime.block_on(async {
            let (a, b) = tokio::join!(
                flights.answer("k".into(), compute(200)),
                flights.answer("k".into(), compute(200))
            );
            assert_eq!(a, b);
            assert_eq!(computed.load(Ordering::Relaxed), 1);
            let _ = flights.answer("busy".into(), compute(503)).await;
            let _ = flights.answer("busy".into(), compute(503)).await;
            assert_eq!(computed.load(Ordering::Relaxed), 3);
            let _ = flights.answer("bad".into(), compute(400)).await;
            let _ = flights.answer("bad".into(), compute(400)).await;
            assert_eq!(computed.load(Ordering::Relaxed), 4);
        });
        assert_eq!(flights.len(), 2);
    }
}
