//! The answers' figure data (found in the answers layer) in the figures' own types: the
//! separation trace up to the termination, the pitch scan around the exact minimum pitch, and
//! the speed ratio along the turn. `dragon solve` asks for each as soon as its answer is
//! found; `dragon plot` finds the answers first.

use dragon_answers::figure_data as data;
use dragon_core::solve::max_speed::{MaxSpeed, ProfilePoint};
use dragon_core::solve::terminate::{Outcome, Termination};
use dragon_plot::{PitchScan, SeparationTrace};

use crate::common::{Context, Problem};

pub use dragon_answers::figure_data::{SPEED_STEP_S, turn_motion};

/// The question-3 scan around the exact minimum pitch `min_pitch_m`, for its figure: see
/// [`data::pitch_scan`]. The minimum pitch itself is the core solver's exact answer, and the
/// shaded run above it starts there.
pub fn pitch_scan(ctx: &Context, min_pitch_m: f64) -> Result<PitchScan, Problem> {
    data::pitch_scan(&ctx.config, min_pitch_m)
}

/// Question 2 as the figures draw it: the termination with the separation trace up to it,
/// or `None` when the head reaches the centre first.
pub type ContactData = Option<(Box<Termination>, SeparationTrace)>;

/// The figures' data for question 2's `outcome`.
pub fn contact_data(ctx: &Context, outcome: Outcome) -> Result<ContactData, Problem> {
    match outcome {
        Outcome::Contact(t) => {
            let t_end_s = t.contact.time_s;
            let points = data::contact_trace(&ctx.config, t_end_s)?;
            Ok(Some((t, SeparationTrace::from_points(&points, t_end_s))))
        }
        Outcome::ReachesCentre { time_s, .. } => {
            crate::common::emit_err(&format!(
                "dragon: no contact before the head reaches the centre at {time_s:.3} s: \
                 no contact figures"
            ));
            Ok(None)
        }
    }
}

/// Question 5 as the figures draw it: the answer and the speed ratio along the turn, on the
/// 1 m/s clock where time equals the head's route position.
pub type RatioData = (MaxSpeed, Vec<ProfilePoint>);

/// The figures' data for question 5's answer `fastest`.
pub fn ratio_data(ctx: &Context, fastest: MaxSpeed) -> Result<RatioData, Problem> {
    Ok((fastest, data::speed_ratio_profile(&ctx.config)?))
}
