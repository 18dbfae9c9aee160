//! Question 2: keep coiling in along the spiral of question 1 and find the termination time T,
//! the first moment at which two non-neighbouring benches touch, before the head would reach
//! the spiral centre.

use crate::chain::Formation;
use crate::contact::{Contact, ContactError, ContactOptions, ContactSearch};
use crate::error::{InputError, Quantity, Role, Subject};
use crate::solve::coil::CoilIn;

/// The state at the termination time.
#[derive(Clone, Debug)]
pub struct Termination {
    /// The first contact (time, pair, feature).
    pub contact: Contact,
    /// Every handle at the contact time.
    pub formation: Formation,
    /// Polar angle of the head's front handle on the spiral.
    pub head_theta_rad: f64,
    /// Distance of the head's front handle from the centre.
    pub head_radius_m: f64,
}

/// How the coil-in ends.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// Two benches touch: the coil terminates.
    Contact(Box<Termination>),
    /// No contact happens before the head reaches the spiral centre at this time.
    ReachesCentre {
        /// When the head would reach the centre.
        time_s: f64,
        /// No contact is certified up to here: `time_s`, or earlier where a bench spans the
        /// spiral's innermost turn, tighter than half its spacing, and the contact search can
        /// no longer prove its motion ([`ContactError::Unfollowable`]).
        certified_to_s: f64,
    },
}

/// Find the termination of the coil-in `setup`.
pub fn termination(setup: &CoilIn, opts: &ContactOptions) -> Result<Outcome, InputError> {
    setup.validate()?;
    let motion = setup.motion();
    let t_centre = setup.time_to_centre_s();
    let mut search = ContactSearch::new(&setup.dragon);
    let mut certified_to_s = t_centre;
    let mut found = search.first_contact(&motion, 0.0, t_centre, opts);
    if let Err(ContactError::Unfollowable { time_s, .. }) = found
        && time_s > 0.0
    {
        // The innermost turn of the spiral: certified up to where the search stopped.
        certified_to_s = time_s;
        found = search.first_contact(&motion, 0.0, time_s, opts);
    }
    let found = found.map_err(|e| match e {
        ContactError::Place(p) => InputError::new(
            Quantity::new(Subject::CoilIn, Role::StartTurn),
            p.to_string(),
        ),
        ContactError::StepLimit { .. }
        | ContactError::Cancelled { .. }
        | ContactError::Unfollowable { .. } => {
            InputError::new(Quantity::new(Subject::CoilIn, Role::Pitch), e.to_string())
        }
    })?;
    let Some(contact) = found else {
        return Ok(Outcome::ReachesCentre {
            time_s: t_centre,
            certified_to_s,
        });
    };
    // Benches that touch from the start leave nothing to terminate: the input is unusable.
    if contact.time_s <= 0.0 {
        return Err(InputError::new(
            Quantity::new(Subject::CoilIn, Role::Pitch),
            format!(
                "benches {} and {} already touch at t = 0: the pitch is too tight for this dragon",
                contact.benches.0 + 1,
                contact.benches.1 + 1,
            ),
        ));
    }
    let formation = motion.formation_at(contact.time_s).map_err(|e| {
        InputError::new(
            Quantity::new(Subject::CoilIn, Role::StartTurn),
            e.to_string(),
        )
    })?;
    let head = formation.handles()[0];
    Ok(Outcome::Contact(Box::new(Termination {
        contact,
        head_theta_rad: head.at.param,
        head_radius_m: head.position.length(),
        formation,
    })))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collide::{Collider, PairFilter};
    use crate::testutil::assert_close;

    #[test]
    fn benches_touching_from_the_start_are_bad_input() {
        let setup = CoilIn {
            pitch_m: 0.2,
            ..CoilIn::CONTEST
        };
        let err = termination(&setup, &ContactOptions::default()).unwrap_err();
        assert_eq!(err.quantity, Quantity::new(Subject::CoilIn, Role::Pitch));
        assert!(err.reason.contains("already touch at t = 0"), "{err}");
    }

    fn contest() -> Termination {
        match termination(&CoilIn::CONTEST, &ContactOptions::default()).unwrap() {
            Outcome::Contact(t) => *t,
            Outcome::ReachesCentre { .. } => panic!("the contest coil must terminate"),
        }
    }

    #[test]
    fn published_termination_time_and_pair() {
        let t = contest();
        assert_close((t.contact.time_s * 1e6).round() / 1e6, 412.473838, 1e-9);
        assert_eq!(t.contact.benches, (0, 8));
        let h = t.formation.handles();
        assert_close(h[0].position.x, 1.209931, 5e-7);
        assert_close(h[0].position.y, 1.942784, 5e-7);
        assert_close(h[1].position.x, -1.643792, 5e-7);
        assert_close(h[1].speed_ratio, 0.991551, 5e-7);
        assert_close(
            t.head_radius_m,
            t.head_theta_rad * 0.55 / std::f64::consts::TAU,
            1e-12,
        );
    }

    #[test]
    fn separation_stays_non_negative_until_t_and_is_negative_just_after() {
        // Recomputed directly on a 0.01 s grid, independently of the walk.
        let t = contest();
        let m = CoilIn::CONTEST.motion();
        let d = m.dragon;
        let mut f = Formation::new(&d);
        let mut c = Collider::new();
        let n = (t.contact.time_s / 0.01).floor() as usize;
        for k in 0..=n {
            m.place(&mut f, k as f64 * 0.01).unwrap();
            let p = c.closest_pair(&d, &f, PairFilter::All).unwrap();
            assert!(
                p.separation.distance_m >= 0.0,
                "overlap {} at t = {}",
                p.separation.distance_m,
                k as f64 * 0.01
            );
        }
        m.place(&mut f, t.contact.time_s + 1e-3).unwrap();
        let p = c.closest_pair(&d, &f, PairFilter::All).unwrap();
        assert!(p.separation.distance_m < 0.0);
        assert_eq!(p.benches, (0, 8));
    }

    #[test]
    fn wider_benches_terminate_earlier() {
        let t0 = contest().contact.time_s;
        let mut wide = CoilIn::CONTEST;
        wide.dragon = crate::Dragon::new(223, 3.41, 2.2, 0.34, 0.275).unwrap();
        match termination(&wide, &ContactOptions::default()).unwrap() {
            Outcome::Contact(t) => assert!(t.contact.time_s < t0 - 1.0),
            Outcome::ReachesCentre { .. } => panic!("wider benches must still terminate"),
        }
    }

    #[test]
    fn a_short_wide_pitched_dragon_is_certified_up_to_the_innermost_turn() {
        let mut s = CoilIn::CONTEST;
        s.dragon = crate::Dragon::new(3, 3.41, 2.2, 0.3, 0.275).unwrap();
        s.pitch_m = 1.7;
        s.start_turn = 3.0;
        // Certified free of contact until the head bench spans the spiral's innermost turn,
        // tighter than half its spacing; there the search says it cannot go on.
        match termination(&s, &ContactOptions::default()).unwrap() {
            Outcome::ReachesCentre {
                time_s,
                certified_to_s,
            } => {
                assert!(certified_to_s < time_s, "{certified_to_s} {time_s}");
                assert!(certified_to_s > 0.8 * time_s, "{certified_to_s} {time_s}");
            }
            Outcome::Contact(t) => panic!("no contact expected: {:?}", t.contact),
        }
    }
}
