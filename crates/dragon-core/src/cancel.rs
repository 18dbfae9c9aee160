//! A cooperative stop for the long searches: a [`Cancel`] token carries an optional deadline,
//! and the loops that can run for long (the contact search's walk, the minimum-pitch scan,
//! the shortest-turn scan, the stages of a performance) ask it whether to go on. A stopped
//! search returns an error, never a partial answer.
//!
//! A token may also carry a [`Stop`]: a flag its owner raises when nobody wants the answer
//! any more (a server's client went away), or simply by dropping it.
//!
//! The token is `Copy` and costs one clock read (and one atomic load with a stop) per check.
//! [`Cancel::default`] never cancels, so every existing caller behaves as before. A caller
//! that cannot reach the options of a search deep inside another function (a server
//! answering a question, a sweep giving each point a time budget) installs a token for the
//! current thread with [`Cancel::run`]; [`ContactOptions::default`](crate::ContactOptions)
//! and the scans pick it up from there with [`Cancel::current`].

use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Whether a search should stop: a deadline, a [`Stop`] raised, or neither.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Cancel {
    deadline: Option<Instant>,
    /// The stop's slot and the generation it was claimed at.
    stop: Option<(usize, u64)>,
}

/// A search stopped by its [`Cancel`] token.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cancelled;

impl std::fmt::Display for Cancelled {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("its deadline passed or its answer is no longer wanted")
    }
}

impl std::error::Error for Cancelled {}

thread_local! {
    static CURRENT: Cell<Cancel> = const { Cell::new(Cancel::NEVER) };
}

/// How many stops may be held at once; past that, [`Stop::new`] gives none and a token keeps
/// its deadline only.
const STOPS: usize = 256;

/// Each slot's generation: a token of generation g in slot k is stopped once slot k's
/// generation is no longer g. Raising a stop and dropping it both move the generation on, so
/// a token outliving its stop stops too, and a slot claimed again never stops old tokens'
/// searches by accident or lets them run on.
static GENERATIONS: [AtomicU64; STOPS] = [const { AtomicU64::new(0) }; STOPS];
static CLAIMED: [AtomicBool; STOPS] = [const { AtomicBool::new(false) }; STOPS];

/// A flag that stops every search whose token carries it ([`Cancel::with_stop`]): raised by
/// [`Stop::raise`], or when the stop is dropped. A server holds one for each answer it
/// computes while a client waits, so an answer nobody waits for any more stops computing.
#[derive(Debug)]
pub struct Stop {
    slot: usize,
    generation: u64,
}

impl Stop {
    /// A stop of its own, or `None` when 256 are held already.
    pub fn new() -> Option<Self> {
        (0..STOPS).find_map(|slot| {
            CLAIMED[slot]
                .compare_exchange(false, true, Ordering::AcqRel, Ordering::Relaxed)
                .ok()
                .map(|_| Self {
                    slot,
                    generation: GENERATIONS[slot].load(Ordering::Acquire),
                })
        })
    }

    /// Stop the searches now.
    pub fn raise(&self) {
        GENERATIONS[self.slot].fetch_add(1, Ordering::AcqRel);
    }
}

impl Drop for Stop {
    fn drop(&mut self) {
        // Move the generation on before the slot is free, so no new claim sees the old one.
        GENERATIONS[self.slot].fetch_add(1, Ordering::AcqRel);
        CLAIMED[self.slot].store(false, Ordering::Release);
    }
}

impl Cancel {
    /// A token that never cancels (the same as `Default`).
    pub const NEVER: Self = Self {
        deadline: None,
        stop: None,
    };

    /// A token that cancels from `deadline` on.
    pub fn at(deadline: Instant) -> Self {
        Self {
            deadline: Some(deadline),
            stop: None,
        }
    }

    /// A token that cancels once `budget` has passed from now; a budget past what the clock
    /// can represent never cancels.
    pub fn after(budget: Duration) -> Self {
        Self {
            deadline: Instant::now().checked_add(budget),
            stop: None,
        }
    }

    /// The same token, which also cancels once `stop` is raised or dropped.
    pub fn with_stop(self, stop: &Stop) -> Self {
        Self {
            stop: Some((stop.slot, stop.generation)),
            ..self
        }
    }

    /// The deadline, if there is one.
    pub fn deadline(&self) -> Option<Instant> {
        self.deadline
    }

    /// Whether the token's stop was raised or dropped.
    pub fn is_stopped(&self) -> bool {
        self.stop
            .is_some_and(|(slot, g)| GENERATIONS[slot].load(Ordering::Acquire) != g)
    }

    /// Whether the deadline has passed or the stop was raised.
    pub fn is_cancelled(&self) -> bool {
        self.is_stopped() || self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// `Err(Cancelled)` once the deadline has passed or the stop was raised.
    pub fn check(&self) -> Result<(), Cancelled> {
        if self.is_cancelled() {
            Err(Cancelled)
        } else {
            Ok(())
        }
    }

    /// The token installed on this thread by [`Cancel::run`] (never cancels outside one).
    pub fn current() -> Self {
        CURRENT.with(Cell::get)
    }

    /// Run `f` with this token installed on the current thread, then restore the one before
    /// (also when `f` panics).
    pub fn run<T>(self, f: impl FnOnce() -> T) -> T {
        struct Restore(Cancel);
        impl Drop for Restore {
            fn drop(&mut self) {
                CURRENT.with(|c| c.set(self.0));
            }
        }
        let _restore = Restore(CURRENT.with(|c| c.replace(self)));
        f()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_never_cancels_and_a_past_deadline_does() {
        assert!(!Cancel::default().is_cancelled());
        assert!(!Cancel::after(Duration::MAX).is_cancelled());
        assert_eq!(Cancel::at(Instant::now()).check(), Err(Cancelled));
    }

    #[test]
    fn a_stop_cancels_its_tokens_when_raised_or_dropped_and_no_others() {
        let stop = Stop::new().unwrap();
        let token = Cancel::NEVER.with_stop(&stop);
        let other = Stop::new().unwrap();
        let bystander = Cancel::after(Duration::MAX).with_stop(&other);
        assert!(!token.is_cancelled() && !bystander.is_cancelled());
        stop.raise();
        assert_eq!(token.check(), Err(Cancelled));
        assert!(!bystander.is_cancelled());
        let dropped = Cancel::NEVER.with_stop(&other);
        drop(other);
        assert!(dropped.is_cancelled() && bystander.is_cancelled());
        // A slot claimed again does not revive the tokens of its last owner.
        let again: Vec<Stop> = (0..4).filter_map(|_| Stop::new()).collect();
        assert!(dropped.is_cancelled());
        assert!(
            again
                .iter()
                .all(|s| !Cancel::NEVER.with_stop(s).is_cancelled())
        );
    }

    #[test]
    fn run_installs_the_token_for_the_thread_only_while_it_runs() {
        let past = Cancel::at(Instant::now());
        assert!(!Cancel::current().is_cancelled());
        assert!(past.run(|| Cancel::current().is_cancelled()));
        assert!(!Cancel::current().is_cancelled());
        let other = std::thread::spawn(|| Cancel::current().is_cancelled());
        assert!(past.run(|| !other.join().unwrap()));
    }

    #[test]
    fn a_contact_search_past_its_deadline_stops_with_an_error() {
        use crate::contact::{ContactError, ContactOptions};
        let setup = crate::CoilIn::CONTEST;
        let motion = setup.motion();
        let opts = Cancel::at(Instant::now()).run(ContactOptions::default);
        let mut search = crate::ContactSearch::new(&setup.dragon);
        let e = search
            .first_contact(&motion, 0.0, setup.time_to_centre_s(), &opts)
            .unwrap_err();
        assert!(matches!(e, ContactError::Cancelled { .. }), "{e:?}");
    }
}
