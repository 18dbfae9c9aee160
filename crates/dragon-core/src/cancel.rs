//! A cooperative stop for the long searches: a [`Cancel`] token carries an optional deadline,
//! and the loops that can run for long (the contact search's walk, the minimum-pitch scan,
//! the shortest-turn scan, the stages of a performance) ask it whether to go on. A stopped
//! search returns an error, never a partial answer.
//!
//! The token is `Copy` and costs one clock read per check. [`Cancel::default`] never
//! cancels, so every existing caller behaves as before. A caller that cannot reach the
//! options of a search deep inside another function (a server answering a question, a sweep
//! giving each point a time budget) installs a token for the current thread with
//! [`Cancel::run`]; [`ContactOptions::default`](crate::ContactOptions) and the scans pick it
//! up from there with [`Cancel::current`].

use std::cell::Cell;
use std::time::{Duration, Instant};

/// Whether a search should stop: a deadline, or none.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Cancel {
    deadline: Option<Instant>,
}

/// A search stopped by its [`Cancel`] token.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cancelled;

impl std::fmt::Display for Cancelled {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("the search was stopped at its deadline")
    }
}

impl std::error::Error for Cancelled {}

thread_local! {
    static CURRENT: Cell<Cancel> = const { Cell::new(Cancel { deadline: None }) };
}

impl Cancel {
    /// A token that never cancels (the same as `Default`).
    pub const NEVER: Self = Self { deadline: None };

    /// A token that cancels from `deadline` on.
    pub fn at(deadline: Instant) -> Self {
        Self {
            deadline: Some(deadline),
        }
    }

    /// A token that cancels once `budget` has passed from now; a budget past what the clock
    /// can represent never cancels.
    pub fn after(budget: Duration) -> Self {
        Self {
            deadline: Instant::now().checked_add(budget),
        }
    }

    /// The deadline, if there is one.
    pub fn deadline(&self) -> Option<Instant> {
        self.deadline
    }

    /// Whether the deadline has passed.
    pub fn is_cancelled(&self) -> bool {
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// `Err(Cancelled)` once the deadline has passed.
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
