//! Question 1: the dragon coiling in along the Archimedean spiral, its head starting on the
//! positive x axis at θ = 2π·start_turn and moving inwards at constant speed.

use crate::chain::Dragon;
use crate::chain::Motion;
use crate::chain::{StateTable, time_grid};
use crate::error::{InputError, Quantity, Role, Subject, positive};
use crate::geometry::Spiral;
use crate::route::Route;

/// The coil-in setting of questions 1–3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoilIn {
    /// The dragon.
    pub dragon: Dragon,
    /// Pitch of the spiral.
    pub pitch_m: f64,
    /// Number of turns at the head's start: θ₀ = 2π·start_turn.
    pub start_turn: f64,
    /// Head speed.
    pub head_speed_m_s: f64,
}

impl CoilIn {
    /// The contest setting: pitch 0.55 m, head on the 16th turn, 1 m/s.
    pub const CONTEST: CoilIn = CoilIn {
        dragon: Dragon::CONTEST,
        pitch_m: 0.55,
        start_turn: 16.0,
        head_speed_m_s: 1.0,
    };

    /// Check the numbers, naming the configuration key at fault.
    pub fn validate(&self) -> Result<(), InputError> {
        positive(Quantity::new(Subject::CoilIn, Role::Pitch), self.pitch_m)?;
        positive(
            Quantity::new(Subject::CoilIn, Role::StartTurn),
            self.start_turn,
        )?;
        positive(
            Quantity::new(Subject::CoilIn, Role::HeadSpeed),
            self.head_speed_m_s,
        )?;
        Ok(())
    }

    /// The spiral.
    pub fn spiral(&self) -> Spiral {
        Spiral::new(self.pitch_m)
    }

    /// Polar angle of the head at t = 0.
    pub fn start_theta_rad(&self) -> f64 {
        std::f64::consts::TAU * self.start_turn
    }

    /// The motion: σ = 0 at the spiral centre, the head at σ = −s(θ₀) at t = 0.
    pub fn motion(&self) -> Motion {
        let spiral = self.spiral();
        Motion {
            route: Route::coil_in(spiral),
            dragon: self.dragon,
            head_sigma_at_zero_m: -spiral.arc_length_m(self.start_theta_rad()),
            head_speed_m_s: self.head_speed_m_s,
        }
    }

    /// Time at which the head would reach the spiral centre.
    pub fn time_to_centre_s(&self) -> f64 {
        self.spiral().arc_length_m(self.start_theta_rad()) / self.head_speed_m_s
    }
}

/// The question-1 table: every handle at t = 0, step, …, duration.
pub fn coil_table(setup: &CoilIn, duration_s: f64, step_s: f64) -> Result<StateTable, InputError> {
    setup.validate()?;
    if !(duration_s.is_finite() && duration_s >= 0.0) {
        return Err(InputError::new(
            Quantity::new(Subject::CoilIn, Role::To),
            format!("must be a finite non-negative time, got {duration_s}"),
        ));
    }
    positive(Quantity::new(Subject::CoilIn, Role::Step), step_s)?;
    let centre = setup.time_to_centre_s();
    if duration_s >= centre {
        return Err(InputError::new(
            Quantity::new(Subject::CoilIn, Role::To),
            format!(
                "the head reaches the spiral centre after {centre:.3} s, before the {duration_s} s asked for"
            ),
        ));
    }
    let times = time_grid(0.0, duration_s, step_s);
    StateTable::compute(&setup.motion(), &times).map_err(|e| {
        InputError::new(
            Quantity::new(Subject::CoilIn, Role::StartTurn),
            e.to_string(),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_close;

    /// The published question-1 values from problem.md: (handle, time, x, y, speed).
    const PUBLISHED: &[(usize, usize, f64, f64, f64)] = &[
        (0, 0, 8.800000, 0.000000, 1.0),
        (0, 60, 5.799209, -5.771092, 1.0),
        (0, 120, -4.084887, -6.304479, 1.0),
        (0, 180, -2.963609, 6.094780, 1.0),
        (0, 240, 2.594494, -5.356743, 1.0),
        (0, 300, 4.420274, 2.320429, 1.0),
        (1, 0, 8.363824, 2.826544, 0.999971),
        (1, 60, 7.456758, -3.440399, 0.999961),
        (1, 120, -1.445473, -7.405883, 0.999945),
        (1, 180, -5.237118, 4.359627, 0.999917),
        (1, 240, 4.821221, -3.561949, 0.999859),
        (1, 300, 2.459489, 4.402476, 0.999709),
        (51, 0, -9.518732, 1.341137, 0.999742),
        (51, 300, -6.301346, 0.465829, 0.998065),
        (223, 0, -5.305444, -10.676584, 0.999311),
        (223, 300, 1.785033, 9.301164, 0.996478),
    ];

    fn round6(v: f64) -> f64 {
        (v * 1e6).round() / 1e6
    }

    #[test]
    fn published_question_one_values_to_six_decimals() {
        let table = coil_table(&CoilIn::CONTEST, 300.0, 1.0).unwrap();
        for &(h, t, x, y, v) in PUBLISHED {
            let p = table.position(t, h);
            assert_close(round6(p.x), x, 1e-9);
            assert_close(round6(p.y), y, 1e-9);
            assert_close(round6(table.speed_m_s(t, h)), v, 1e-9);
        }
    }

    #[test]
    fn duration_past_the_centre_is_refused() {
        let err = coil_table(&CoilIn::CONTEST, 1e6, 1.0).unwrap_err();
        assert_eq!(err.quantity, Quantity::new(Subject::CoilIn, Role::To));
    }
}
