//! The dragon as a chain of rigid benches: its dimensions ([`Dragon`]), the chain solver
//! that places it on a route ([`Formation`], [`Motion`]), the state tables of a motion
//! ([`StateTable`]), where the chain cannot follow its route ([`Jump`]), and its speed ratios
//! as the head moves on ([`RatioScan`], [`ratio_slopes`]).
//!
//! The chain solver: given the head's place on a route, place every following handle and
//! give every handle's speed.
//!
//! Each follower is the first point behind its predecessor along the route at straight-line
//! distance equal to its bench's handle spacing ([`Route::chord_behind`]). Speeds come from
//! the rigid-bench identity: both handles of a bench have the same velocity component along
//! the bench, so u₍ᵢ₊₁₎ (τ₍ᵢ₊₁₎·e) = uᵢ (τᵢ·e). They are kept as ratios to the head's speed,
//! because the kinematics do not depend on how fast the head goes.
//!
//! [`Formation::place_until`] is the one chain step: the full formation, the contact search's
//! prefixes and the speed-ratio scans all place handles through it, so a new segment kind
//! needs no change here. It reuses its storage: placing a formation allocates nothing.

use glam::DVec2;

use crate::geometry::Rect;
use crate::route::{Route, RoutePoint};

mod dragon;
mod jump;
mod ratio_peak;
mod ratio_slope;
mod table;

pub use dragon::{Dragon, DragonError};
pub use jump::{
    JUMP_GRIP, JUMP_MARGIN_M, JUMP_SCAN_STEP_M, Jump, first_jump_on, jump_seen_on, jumps_on,
};
pub use ratio_peak::{RatioPeak, RatioScan};
pub use ratio_slope::{CurvatureOverride, ratio_slopes};
pub use table::{StateTable, time_grid};

/// One handle's state at one moment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Handle {
    /// Where on the route the handle is.
    pub at: RoutePoint,
    /// Position of the handle centre.
    pub position: DVec2,
    /// Unit tangent of the route there, in the direction of motion.
    pub tangent: DVec2,
    /// The handle's speed along the route divided by the head's speed.
    pub speed_ratio: f64,
}

impl Handle {
    /// Velocity vector at the given head speed.
    #[inline]
    pub fn velocity(&self, head_speed_m_s: f64) -> DVec2 {
        self.tangent * (self.speed_ratio * head_speed_m_s)
    }
}

/// Why a formation cannot be placed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PlaceError {
    /// The head's σ is not on the route (beyond its end, or not finite).
    HeadOffRoute {
        /// The requested head σ.
        sigma_m: f64,
    },
    /// No point behind this handle's predecessor lies at the bench's spacing.
    NoRoomBehind {
        /// The handle that could not be placed (0-based).
        handle: usize,
    },
}

impl std::fmt::Display for PlaceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::HeadOffRoute { sigma_m } => {
                write!(f, "the head's route position {sigma_m} m is off the route")
            }
            Self::NoRoomBehind { handle } => write!(
                f,
                "handle {handle} has no place on the route behind its predecessor"
            ),
        }
    }
}

impl std::error::Error for PlaceError {}

/// The state of every handle of a dragon at one moment.
#[derive(Clone, Debug)]
pub struct Formation {
    handles: Vec<Handle>,
    head_sigma_m: f64,
}

impl Formation {
    /// Storage for a formation of `dragon`; call [`Formation::place`] to fill it.
    pub fn new(dragon: &Dragon) -> Self {
        let zero = Handle {
            at: RoutePoint {
                segment: 0,
                param: 0.0,
            },
            position: DVec2::ZERO,
            tangent: DVec2::X,
            speed_ratio: 0.0,
        };
        Self {
            handles: vec![zero; dragon.handles()],
            head_sigma_m: f64::NAN,
        }
    }

    /// Place every handle with the head's front handle at route arc length `head_sigma_m`.
    ///
    /// Resizes only if the dragon has changed size since the last call.
    #[inline]
    pub fn place(
        &mut self,
        route: &Route,
        dragon: &Dragon,
        head_sigma_m: f64,
    ) -> Result<(), PlaceError> {
        self.place_until(route, dragon, head_sigma_m, |_, _, _| false)
            .map(|_| ())
    }

    /// Place the head and the first `benches` benches (handles `0..=benches`); the handles
    /// behind keep whatever they held. For searches that need only the front of the dragon.
    pub fn place_prefix(
        &mut self,
        route: &Route,
        dragon: &Dragon,
        head_sigma_m: f64,
        benches: usize,
    ) -> Result<(), PlaceError> {
        let benches = benches.min(dragon.benches());
        self.place_until(route, dragon, head_sigma_m, |bench, _, _| {
            bench + 1 >= benches
        })
        .map(|_| ())
    }

    /// The chain step, the one place where handles are placed: the head at `head_sigma_m`,
    /// then each follower by the chord query and its speed by the rigid-bench identity, until
    /// `stop(bench, front, rear)` says so after placing bench `bench`'s rear handle (or the
    /// dragon ends). Returns the number of handles placed.
    pub fn place_until(
        &mut self,
        route: &Route,
        dragon: &Dragon,
        head_sigma_m: f64,
        mut stop: impl FnMut(usize, &Handle, &Handle) -> bool,
    ) -> Result<usize, PlaceError> {
        let head = route.locate(head_sigma_m).ok_or(PlaceError::HeadOffRoute {
            sigma_m: head_sigma_m,
        })?;
        if self.handles.len() != dragon.handles() {
            self.handles.resize(dragon.handles(), self.handles[0]);
        }
        self.head_sigma_m = head_sigma_m;
        let mut frame = route.frame(head);
        let mut prev = Handle {
            at: head,
            position: frame.position,
            tangent: frame.tangent,
            speed_ratio: 1.0,
        };
        self.handles[0] = prev;
        let mut history = StepHistory::default();
        for bench in 0..dragon.benches() {
            let spacing = dragon.spacing_m(bench);
            let hint = if route.segments()[prev.at.segment].is_spiral() {
                history.hint(prev.at, spacing)
            } else {
                None
            };
            let (at, framed) = route
                .chord_behind_framed(prev.at, &frame, spacing, hint)
                .ok_or(PlaceError::NoRoomBehind { handle: bench + 1 })?;
            let (position, tangent) = (framed.position, framed.tangent);
            frame = framed;
            let e = (prev.position - position) / spacing;
            let speed_ratio = prev.speed_ratio * prev.tangent.dot(e) / tangent.dot(e);
            history.record(prev.at, at, spacing);
            let rear = Handle {
                at,
                position,
                tangent,
                speed_ratio,
            };
            self.handles[bench + 1] = rear;
            if stop(bench, &prev, &rear) {
                return Ok(bench + 2);
            }
            prev = rear;
        }
        Ok(dragon.handles())
    }

    /// Every handle, head first.
    #[inline]
    pub fn handles(&self) -> &[Handle] {
        &self.handles
    }

    /// The head's route arc length at this formation.
    #[inline]
    pub fn head_sigma_m(&self) -> f64 {
        self.head_sigma_m
    }

    /// Outline of bench `bench` (0-based).
    #[inline]
    pub fn outline(&self, dragon: &Dragon, bench: usize) -> Rect {
        dragon.outline(
            bench,
            self.handles[bench].position,
            self.handles[bench + 1].position,
        )
    }

    /// The largest handle speed ratio and its handle.
    pub fn max_speed_ratio(&self) -> (f64, usize) {
        self.handles
            .iter()
            .enumerate()
            .fold((f64::NEG_INFINITY, 0), |best, (i, h)| {
                if h.speed_ratio > best.0 {
                    (h.speed_ratio, i)
                } else {
                    best
                }
            })
    }
}

/// The last few spiral steps Δθ of one spacing, to guess the next one.
///
/// Along a spiral r² falls almost linearly from bench to bench (each bench sweeps about
/// pitch × spacing / π of area), and 1/Δθ² ∝ r², so a quadratic extrapolation of 1/Δθ²
/// lands within about 1e-8 m of the root on open coils: Newton then needs a single evaluation.
#[derive(Clone, Copy, Debug, Default)]
struct StepHistory {
    /// 1/Δθ² of the last steps, newest last.
    inv_sq: [f64; 3],
    count: usize,
    /// (segment, spacing) the history belongs to.
    key: (usize, f64),
    /// θ of the last step's front handle.
    last_theta: f64,
}

impl StepHistory {
    fn hint(&self, from: RoutePoint, spacing_m: f64) -> Option<f64> {
        if self.count == 0 || self.key.0 != from.segment {
            return None;
        }
        let [a, b, c] = self.inv_sq;
        let w = if self.key.1 != spacing_m {
            // Another spacing: Δθ scales with the spacing and (on a spiral) 1/θ.
            let dtheta = 1.0 / c.sqrt() * (spacing_m / self.key.1) * (self.last_theta / from.param);
            return Some(dtheta);
        } else if self.count >= 3 {
            3.0 * c - 3.0 * b + a
        } else if self.count == 2 {
            2.0 * c - b
        } else {
            c * (from.param / self.last_theta).powi(2)
        };
        (w > 0.0).then(|| 1.0 / w.sqrt())
    }

    fn record(&mut self, front: RoutePoint, rear: RoutePoint, spacing_m: f64) {
        let dtheta = (rear.param - front.param).abs();
        if rear.segment != front.segment || dtheta.is_nan() || dtheta <= 0.0 {
            self.count = 0;
            return;
        }
        if self.key != (rear.segment, spacing_m) {
            self.count = 0;
            self.key = (rear.segment, spacing_m);
        }
        self.inv_sq = [self.inv_sq[1], self.inv_sq[2], 1.0 / (dtheta * dtheta)];
        self.count = (self.count + 1).min(3);
        self.last_theta = front.param;
    }
}

/// A dragon moving along a route, its head at constant speed: the map from time to formation.
#[derive(Clone, Debug)]
pub struct Motion {
    /// The route.
    pub route: Route,
    /// The dragon.
    pub dragon: Dragon,
    /// Head σ at t = 0.
    pub head_sigma_at_zero_m: f64,
    /// Head speed along the route.
    pub head_speed_m_s: f64,
}

impl Motion {
    /// Head σ at time t.
    #[inline]
    pub fn head_sigma_m(&self, time_s: f64) -> f64 {
        self.head_sigma_at_zero_m + self.head_speed_m_s * time_s
    }

    /// Time at which the head reaches σ.
    #[inline]
    pub fn time_at_sigma_s(&self, sigma_m: f64) -> f64 {
        (sigma_m - self.head_sigma_at_zero_m) / self.head_speed_m_s
    }

    /// Place `formation` at time t.
    #[inline]
    pub fn place(&self, formation: &mut Formation, time_s: f64) -> Result<(), PlaceError> {
        formation.place(&self.route, &self.dragon, self.head_sigma_m(time_s))
    }

    /// A new formation placed at time t.
    pub fn formation_at(&self, time_s: f64) -> Result<Formation, PlaceError> {
        let mut f = Formation::new(&self.dragon);
        self.place(&mut f, time_s)?;
        Ok(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Spiral;
    use crate::testutil::assert_close;

    fn contest_motion() -> Motion {
        let spiral = Spiral::new(0.55);
        let route = Route::coil_in(spiral);
        let head = -spiral.arc_length_m(32.0 * std::f64::consts::PI);
        Motion {
            route,
            dragon: Dragon::CONTEST,
            head_sigma_at_zero_m: head,
            head_speed_m_s: 1.0,
        }
    }

    #[test]
    fn chords_equal_spacings() {
        let m = contest_motion();
        let f = m.formation_at(100.0).unwrap();
        for (i, w) in f.handles().windows(2).enumerate() {
            assert_close(
                (w[0].position - w[1].position).length(),
                m.dragon.spacing_m(i),
                1e-12,
            );
        }
    }

    #[test]
    fn speeds_match_finite_differences() {
        let m = contest_motion();
        let h = 1e-4; // θ near 100 rad carries ~1e-14 rad of rounding, so keep h well above it
        let (a, b, c) = (
            m.formation_at(50.0 - h).unwrap(),
            m.formation_at(50.0 + h).unwrap(),
            m.formation_at(50.0).unwrap(),
        );
        for i in 0..m.dragon.handles() {
            let fd = (b.handles()[i].position - a.handles()[i].position) / (2.0 * h);
            let v = c.handles()[i].velocity(1.0);
            assert_close(fd.x, v.x, 1e-7);
            assert_close(fd.y, v.y, 1e-7);
        }
    }

    #[test]
    fn published_head_and_first_body_at_zero() {
        let f = contest_motion().formation_at(0.0).unwrap();
        let b1 = f.handles()[1].position;
        assert_close(b1.x, 8.363824, 5e-7);
        assert_close(b1.y, 2.826544, 5e-7);
    }
}
