//! The drivers of the contest's questions and of the route analyses, one module each, built
//! from the core's parts: [`coil`] (question 1), [`terminate`] (2), [`min_pitch`] (3),
//! [`turnaround`] (4: the question asked of the S-turn geometry [`TurnGeometry`](crate::TurnGeometry)),
//! [`max_speed`] (5), and on any route [`perform`] (contacts, jumps, speeds), [`footprint`]
//! (the plaza it needs), [`venue`] (the performance checked against its hall), [`hall_placement`]
//! (where in the hall it stands, with [`sampled_outlines`] its quick bounds) and [`tempo`]
//! (the fastest head-speed schedule); [`work`] estimates what each costs before it starts.

pub mod coil;
pub mod footprint;
pub mod hall_placement;
pub mod max_speed;
pub mod min_pitch;
pub mod perform;
pub mod sampled_outlines;
pub mod tempo;
pub mod terminate;
pub mod turnaround;
pub mod venue;
pub mod work;
