//! Exact kinematics of the bench dragon (板凳龙): the route its handles ride, the chain of
//! rigid benches placed along it, and the solvers of the contest's questions.
//!
//! The crate does no I/O. Positions are in metres, times in seconds, angles in radians, with
//! the spiral centre at the origin.
//!
//! # Where things live
//!
//! | concept | module | main items (re-exported here) |
//! |---|---|---|
//! | plane curves and shapes | `geometry` | [`Spiral`], [`Arc`], [`Rect`] |
//! | the path the handles ride | `route` | [`Route`], [`RoutePoint`], [`Segment`], [`RouteDescription`], [`TurnGeometry`] (the S-turn), [`Flatness`] |
//! | the dragon as a chain of benches | `chain` | [`Dragon`], [`Formation`], [`Motion`], [`StateTable`], [`Jump`], [`RatioScan`] |
//! | two outlines, or a formation, apart or touching | [`collide`] | [`Collider`], [`PairFilter`], [`Separation`], [`BroadPhase`] |
//! | contact along a motion in time | `contact` | [`first_contact`], [`ContactSearch`], [`ContactOptions`], [`contact_windows`] |
//! | the contest's questions and the route analyses | [`solve`] | one module per question |
//! | one-dimensional root finding | [`roots`] | [`roots::brent_root`], [`roots::golden_max`] |
//!
//! Only [`collide`], [`solve`] and [`roots`] are public namespaces; everything else is
//! reached from the crate root.
//!
//! # Examples
//!
//! Question 1: the contest dragon coiling in, and its head's front handle at t = 300 s.
//!
//! ```
//! use dragon_core::CoilIn;
//!
//! let motion = CoilIn::CONTEST.motion();
//! let formation = motion.formation_at(300.0)?;
//! let head = formation.handles()[0].position;
//! println!("head at ({:.6}, {:.6}) m", head.x, head.y); // (4.420274, 2.320429), as published
//! assert!((head.x - 4.420274).abs() < 5e-7 && (head.y - 2.320429).abs() < 5e-7);
//! # Ok::<(), dragon_core::PlaceError>(())
//! ```
//!
//! Two benches that touch have a separation of zero; a gap is positive, an overlap negative.
//!
//! ```
//! use dragon_core::{DVec2, Rect, collide::signed_distance_m};
//!
//! let bench = |x: f64| Rect {
//!     centre: DVec2::new(x, 0.0),
//!     axis: DVec2::X,
//!     half_length_m: 1.1,
//!     half_width_m: 0.15,
//! };
//! assert!((signed_distance_m(&bench(0.0), &bench(2.5)) - 0.3).abs() < 1e-12);
//! assert!(signed_distance_m(&bench(0.0), &bench(2.0)) < 0.0);
//! ```
//!
//! Question 3: the smallest pitch at which the dragon reaches the turnaround circle
//! untouched (a coarse, quick search here; the published value is 0.450 m).
//!
//! ```no_run
//! use dragon_core::solve::min_pitch::{PitchProblem, SearchOptions, min_pitch};
//!
//! let problem = PitchProblem::CONTEST;
//! let found = min_pitch(&problem, &SearchOptions::default_for(&problem))?;
//! println!("minimum pitch {:.6} m", found.pitch_m);
//! # Ok::<(), dragon_core::InputError>(())
//! ```

mod cancel;
mod chain;
pub mod collide;
mod contact;
mod error;
mod geometry;
pub mod roots;
mod route;
pub mod solve;

#[cfg(test)]
pub(crate) mod testutil;

pub use cancel::{Cancel, Cancelled, Stop};
pub use chain::{
    CurvatureOverride, Dragon, DragonError, Formation, Handle, JUMP_GRIP, JUMP_MARGIN_M,
    JUMP_SCAN_STEP_M, Jump, Motion, PlaceError, RatioPeak, RatioScan, StateTable, first_jump_on,
    ratio_slopes, time_grid,
};
pub use collide::{BroadPhase, Collider, PairFilter, Separation};
pub use contact::{
    BenchMotion, Contact, ContactError, ContactOptions, ContactSearch, ContactWindow, Extreme,
    MAX_WINDOWS, MERGE_GAP_S, TracePoint, VALLEY_SPAN_S, VALLEY_TRIGGER_M, closing_rate_bound,
    contact_windows, first_contact, min_sampled_separation, min_separation, separation_trace,
};
pub use error::{InputError, Quantity, Role, Subject};
pub use geometry::{Arc, Rect, Spiral};
pub use glam::DVec2;
pub use route::{
    Anchor, ArcSegment, Bend, DescribedSegment, Flatness, Framed, LineSegment, Placement, Reach,
    Route, RouteDescription, RouteError, RoutePoint, Segment, SegmentChord, SegmentCurvature,
    SegmentCurve, SegmentShape, SpiralSegment, TurnGeometry, TurnSense,
};
pub use solve::coil::{CoilIn, coil_table};
