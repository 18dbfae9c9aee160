//! Question 4: the dragon coils in along the pitch-1.7 m spiral, turns around through the
//! S-curve of [`TurnGeometry`] and coils out along the mirrored spiral.
//!
//! The clock is the contest's: t = 0 when the head's front handle starts the turn, so the head
//! sits at route arc length σ = v·t (σ = 0 at the entry point, the turn covers
//! σ ∈ [0, L]). Followers lie behind it on the coil-in spiral or on the arcs.
//!
//! Besides the state table this module answers "can the arcs be changed to shorten the turn?"
//! with a table of lengths over the radius ratio k (they are all equal, see [`TurnGeometry`]).
//!
//! # The shortest passable turn
//!
//! Moving the tangent points in to a circle R′ < R shortens the turn but tightens both arcs.
//! What stops it first, for the contest dragon, is not a contact but the chain itself: the head
//! bench (2.86 m between its handles) cannot follow an arc much narrower than that across
//! ([`first_jump`]: its rear handle's chord root folds, its speed grows without bound, and
//! beyond that it would have to leap). Contacts are still searched along the whole passage
//! ([`passage_obstacle`]) and would stop the search if they came first, as they do for wider
//! benches or other dragons. With k = 2 the tighter arc is r₂ = (R′/cos ψ)/3; equal arcs
//! (k = 1) make the tighter arc as wide as the sum of radii allows and let the tangent
//! points move much further in.

use crate::chain::Dragon;
use crate::chain::{Formation, Motion};
pub use crate::chain::{
    JUMP_GRIP, JUMP_MARGIN_M, JUMP_SCAN_STEP_M, Jump, first_jump_on, jump_seen_on, jumps_on,
};
use crate::chain::{StateTable, time_grid};
use crate::contact::{Contact, ContactOptions, ContactSearch};
use crate::error::{InputError, Quantity, Role, Subject, positive};
use crate::roots::brent_root;
use crate::route::TurnGeometry;

/// The turnaround setting of questions 4 and 5.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turnaround {
    /// The dragon.
    pub dragon: Dragon,
    /// Pitch of the coil-in spiral.
    pub pitch_m: f64,
    /// Radius of the circle that holds the turn's tangent points.
    pub radius_m: f64,
    /// Radius of the first arc over that of the second.
    pub ratio: f64,
    /// Head speed along the route.
    pub head_speed_m_s: f64,
}

impl Turnaround {
    /// The contest setting: pitch 1.7 m, circle of radius 4.5 m, ratio 2, 1 m/s.
    pub const CONTEST: Turnaround = Turnaround {
        dragon: Dragon::CONTEST,
        pitch_m: 1.7,
        radius_m: 4.5,
        ratio: 2.0,
        head_speed_m_s: 1.0,
    };

    /// Check the numbers, naming the configuration key at fault.
    pub fn validate(&self) -> Result<(), InputError> {
        self.geometry()?;
        positive(
            Quantity::new(Subject::Turnaround, Role::HeadSpeed),
            self.head_speed_m_s,
        )?;
        Ok(())
    }

    /// The S-curve.
    pub fn geometry(&self) -> Result<TurnGeometry, InputError> {
        TurnGeometry::new(self.pitch_m, self.radius_m, self.ratio)
    }

    /// The same setting with the tangent points on another circle.
    pub fn with_radius(&self, radius_m: f64) -> Self {
        Self { radius_m, ..*self }
    }

    /// The same setting with another arc-radius ratio.
    pub fn with_ratio(&self, ratio: f64) -> Self {
        Self { ratio, ..*self }
    }

    /// The motion on the question-4 clock: head at σ = v·t, t = 0 at the start of the turn.
    pub fn motion(&self) -> Result<Motion, InputError> {
        self.validate()?;
        Ok(Motion {
            route: self.geometry()?.route(),
            dragon: self.dragon,
            head_sigma_at_zero_m: 0.0,
            head_speed_m_s: self.head_speed_m_s,
        })
    }

    /// The head positions (route σ) over which some handle is on the turn: from the head
    /// entering it (σ = 0) until the tail's rear handle leaves it (that handle at σ = L).
    /// Outside this span every handle rides one of the two spirals.
    pub fn passage_sigma_m(&self) -> Result<(f64, f64), InputError> {
        let motion = self.motion()?;
        let length = self.geometry()?.length_m();
        let tail = self.dragon.benches();
        let mut formation = Formation::new(&self.dragon);
        let mut lag = |head_sigma: f64| -> f64 {
            match formation.place(&motion.route, &motion.dragon, head_sigma) {
                Ok(()) => motion.route.sigma_m(formation.handles()[tail].at) - length,
                Err(_) => f64::NAN,
            }
        };
        // Arc length between handles is at least the chord, so the tail trails the head by at
        // least the sum of spacings; widen the bracket until the tail is past the end.
        let total: f64 = (0..self.dragon.benches())
            .map(|b| self.dragon.spacing_m(b))
            .sum();
        let lo = length + total;
        let mut hi = lo + 0.25 * total + 1.0;
        let mut tries = 0;
        while lag(hi).partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            hi += 0.5 * total + 1.0;
            tries += 1;
            if tries > 60 {
                return Err(InputError::new(
                    Quantity::new(Subject::Turnaround, Role::Radius),
                    "the tail's rear handle never leaves the turn",
                ));
            }
        }
        let end = brent_root(&mut lag, lo.min(hi), hi, 1e-12).ok_or_else(|| {
            InputError::new(
                Quantity::new(Subject::Turnaround, Role::Radius),
                "could not find when the tail leaves the turn",
            )
        })?;
        Ok((0.0, end))
    }
}

/// The question-4 table: every handle at t = `from_s`, `from_s` + `step_s`, …, `to_s`.
pub fn turn_table(
    setup: &Turnaround,
    from_s: f64,
    to_s: f64,
    step_s: f64,
) -> Result<StateTable, InputError> {
    let motion = setup.motion()?;
    if !from_s.is_finite() {
        return Err(InputError::new(
            Quantity::new(Subject::Turnaround, Role::From),
            format!("must be a finite time, got {from_s}"),
        ));
    }
    if !(to_s.is_finite() && to_s >= from_s) {
        return Err(InputError::new(
            Quantity::new(Subject::Turnaround, Role::To),
            format!("must be a finite time no earlier than turn.from_s ({from_s}), got {to_s}"),
        ));
    }
    positive(Quantity::new(Subject::Turnaround, Role::Step), step_s)?;
    let times = time_grid(from_s, to_s, step_s);
    StateTable::compute(&motion, &times).map_err(|e| {
        InputError::new(
            Quantity::new(Subject::Turnaround, Role::From),
            e.to_string(),
        )
    })
}

/// The radius ratios of the question-4 "can the turn be shortened?" table.
pub const RATIO_TABLE: [f64; 5] = [1.0, 1.5, 2.0, 3.0, 5.0];

/// One row of the ratio table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RatioRow {
    /// k = r₁ / r₂.
    pub ratio: f64,
    /// The turn for this k.
    pub geometry: TurnGeometry,
}

/// The lengths of the turn over several radius ratios, with the conclusion they support.
#[derive(Clone, Debug, PartialEq)]
pub struct RatioStudy {
    /// One row per ratio, in the order asked.
    pub rows: Vec<RatioRow>,
    /// Largest length minus smallest, in metres.
    pub spread_m: f64,
}

impl RatioStudy {
    /// The turn for each of `ratios` with the tangent points of `setup`.
    pub fn compute(setup: &Turnaround, ratios: &[f64]) -> Result<Self, InputError> {
        let base = setup.geometry()?;
        let rows = ratios
            .iter()
            .map(|&k| {
                Ok(RatioRow {
                    ratio: k,
                    geometry: base.with_ratio(k)?,
                })
            })
            .collect::<Result<Vec<_>, InputError>>()?;
        let lengths = rows.iter().map(|r| r.geometry.length_m());
        let max = lengths.clone().fold(f64::NEG_INFINITY, f64::max);
        let min = lengths.fold(f64::INFINITY, f64::min);
        Ok(Self {
            rows,
            spread_m: if max >= min { max - min } else { 0.0 },
        })
    }

    /// Whether every ratio gives the same length, to rounding (1e-9 relative).
    pub fn length_is_independent_of_ratio(&self) -> bool {
        let scale = self.rows.first().map_or(1.0, |r| r.geometry.length_m());
        self.spread_m <= 1e-9 * scale.max(1.0)
    }

    /// The answer in one sentence.
    pub fn conclusion(&self) -> String {
        if self.length_is_independent_of_ratio() {
            format!(
                "No: with the tangent points fixed, r1 + r2 and each arc's turning angle are fixed, \
                 so every ratio gives the same length (spread {:.1e} m). Only moving the tangent \
                 points inwards shortens the turn.",
                self.spread_m
            )
        } else {
            format!(
                "The lengths differ by {:.6} m across the ratios, against the closed-form \
                 argument; the geometry is inconsistent.",
                self.spread_m
            )
        }
    }
}

/// The first jump of the chain on `setup`'s route, if any (see [`Jump`]): over the
/// passage of one bench of each spacing through the turn.
pub fn first_jump(setup: &Turnaround) -> Result<Option<Jump>, InputError> {
    let geometry = setup.geometry()?;
    let route = geometry.route();
    let reach = 4.0 * setup.dragon.max_spacing_m();
    Ok(first_jump_on(
        &route,
        &setup.dragon,
        0.0,
        geometry.length_m() + reach,
    ))
}

/// Whether the chain jumps on `setup`'s route: exactly when [`first_jump`] finds a jump, at a
/// fraction of its cost where it does ([`jumps_on`]).
pub fn jumps(setup: &Turnaround) -> Result<bool, InputError> {
    let geometry = setup.geometry()?;
    let route = geometry.route();
    let reach = 4.0 * setup.dragon.max_spacing_m();
    Ok(jumps_on(
        &route,
        &setup.dragon,
        0.0,
        geometry.length_m() + reach,
    ))
}

/// [`jumps`], with a guess of where: `near` is a (spacing, front σ past the turn's end) where
/// a similar turn jumped, and the answer says the same of this turn when it jumps
/// ([`jump_seen_on`]). The answer's yes or no is [`jumps`]' whatever the guess.
fn jump_seen(
    setup: &Turnaround,
    near: Option<(f64, f64)>,
) -> Result<Option<(f64, f64)>, InputError> {
    let geometry = setup.geometry()?;
    let route = geometry.route();
    let reach = 4.0 * setup.dragon.max_spacing_m();
    let end_m = geometry.length_m();
    Ok(jump_seen_on(
        &route,
        &setup.dragon,
        0.0,
        end_m + reach,
        near.map(|(spacing_m, past_end_m)| (spacing_m, end_m + past_end_m)),
    )
    .map(|(spacing_m, sigma_m)| (spacing_m, sigma_m - end_m)))
}

/// What stops a turn from being passable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Obstacle {
    /// Two benches touch.
    Contact {
        /// The first contact of the passage (times on the question-4 clock).
        contact: Contact,
        /// The head's route σ at that moment.
        head_sigma_m: f64,
    },
    /// The chain cannot follow the route continuously.
    Jump(Jump),
    /// From `time_s` on, bench `bench` (0-based) spans a stretch tighter than half its
    /// spacing, where the contact search cannot prove the passage free of contact
    /// ([`ContactError::Unfollowable`](crate::ContactError::Unfollowable)): not certified
    /// passable.
    Uncertified {
        /// When the search stopped (question-4 clock).
        time_s: f64,
        /// The bench, 0-based.
        bench: usize,
    },
}

impl std::fmt::Display for Obstacle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Contact { contact, .. } => write!(
                f,
                "benches {} and {} touch at t = {:.6} s",
                contact.benches.0 + 1,
                contact.benches.1 + 1,
                contact.time_s
            ),
            Self::Jump(j) => write!(
                f,
                "the rear handle of bench {} (spacing {:.3} m) cannot follow the route: {} with \
                 its front handle at route position {:.6} m",
                j.bench + 1,
                j.spacing_m,
                if j.margin_m <= JUMP_MARGIN_M {
                    "a nearer point of the route comes within reach, so it would leap"
                } else {
                    "the bench is too long for the curve there, so the rear handle would have to move \
                     infinitely fast"
                },
                j.front_sigma_m
            ),
            Self::Uncertified { time_s, bench } => write!(
                f,
                "from t = {time_s:.6} s bench {} spans a stretch tighter than half its spacing, \
                 where the contact search cannot prove the passage free of contact",
                bench + 1
            ),
        }
    }
}

/// What the passage of the whole dragon through `setup`'s turn meets first, if anything:
/// from the head entering the turn until the tail's rear handle has left it.
///
/// A jump of the chain is checked first, because contact detection assumes continuous motion.
pub fn passage_obstacle(
    setup: &Turnaround,
    search: &mut ContactSearch,
) -> Result<Option<Obstacle>, InputError> {
    if let Some(j) = first_jump(setup)? {
        return Ok(Some(Obstacle::Jump(j)));
    }
    let motion = setup.motion()?;
    let (from, to) = setup.passage_sigma_m()?;
    let v = setup.head_speed_m_s;
    let found = match search.first_contact(&motion, from / v, to / v, &ContactOptions::default()) {
        Err(crate::ContactError::Unfollowable { time_s, bench }) => {
            return Ok(Some(Obstacle::Uncertified { time_s, bench }));
        }
        other => other,
    };
    let found = found.map_err(|e| {
        InputError::new(
            Quantity::new(Subject::Turnaround, Role::Radius),
            e.to_string(),
        )
    })?;
    Ok(found.map(|contact| Obstacle::Contact {
        contact,
        head_sigma_m: motion.head_sigma_m(contact.time_s),
    }))
}

/// How [`shortest_turn`] searches the radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShortestOptions {
    /// The scan reaches at least this fraction of the configured radius, and goes on below
    /// it while the turns there are still free of jumps.
    pub lowest_fraction: f64,
    /// Scan step in metres.
    pub scan_step_m: f64,
    /// Width of the final bracket in metres.
    pub tol_m: f64,
}

impl Default for ShortestOptions {
    fn default() -> Self {
        Self {
            lowest_fraction: 0.5,
            scan_step_m: 0.05,
            tol_m: 1e-7,
        }
    }
}

/// The shortest passable turn with the same tangencies and ratio.
#[derive(Clone, Debug, PartialEq)]
pub struct ShortestTurn {
    /// The smallest passable radius R′ of the tangent-point circle.
    pub radius_m: f64,
    /// The turn there.
    pub geometry: TurnGeometry,
    /// How much shorter it is than the configured turn.
    pub saving_m: f64,
    /// A radius just below R′ (by at most the tolerance) that is not passable. Where the
    /// obstacle is a fold, "not passable" means a grip at most [`JUMP_GRIP`]; the true fold
    /// (grip 0, where the rear handle starts to leap) lies within about 1e-5 m below.
    pub blocked_radius_m: f64,
    /// What blocks the turn at `blocked_radius_m`.
    pub obstacle: Obstacle,
    /// The jump scan: (radius, whether the chain follows the turn continuously), from the
    /// configured radius downwards.
    pub scan: Vec<(f64, bool)>,
    /// Passages checked for contact in all.
    pub contact_checks: usize,
}

/// The smallest radius R′ ≤ R of the tangent-point circle for which the whole dragon passes
/// the turn (same tangencies, same ratio) with no contact and no jump of the chain, from the
/// head entering the turn until the tail's rear handle has left it.
///
/// Passability need not be monotone in R′, so the search does not assume it:
///
/// 1. The cheap jump test ([`first_jump`], milliseconds) is scanned over the whole range
///    from R down to `lowest_fraction`·R every `scan_step_m`, and on below it until a jump
///    appears (on a wide circle the turns may still pass far below half its radius). This
///    splits the range into runs of consecutive jump-free radii.
/// 2. Starting with the lowest run, its lower end is refined by bisection on the jump test
///    inside the one-step bracket below it, to `tol_m`.
/// 3. The contact search (conservative advancement over the passage, a fraction of a second)
///    runs at that candidate. If the passage is contact-free, it is the answer. Otherwise the
///    run's grid radii are checked upwards until one is contact-free, and the bracket between
///    it and the contacting radius below is bisected on the full test (jump and contact).
///    A run without any contact-free radius passes the search on to the next run up.
///
/// What is not sought: a passable window narrower than one scan step lying between two
/// impassable grid radii. The result carries the scan so that this can be judged.
pub fn shortest_turn(
    setup: &Turnaround,
    options: &ShortestOptions,
) -> Result<ShortestTurn, InputError> {
    setup.validate()?;
    positive(
        Quantity::new(Subject::ShortestTurn, Role::Step),
        options.scan_step_m,
    )?;
    positive(
        Quantity::new(Subject::ShortestTurn, Role::Tolerance),
        options.tol_m,
    )?;
    positive(
        Quantity::new(Subject::ShortestTurn, Role::LowestFraction),
        options.lowest_fraction,
    )?;
    let base = setup.geometry()?;
    let mut search = ContactSearch::new(&setup.dragon);
    let mut contact_checks = 0usize;
    let jump_at = |r: f64| first_jump(&setup.with_radius(r));
    // The scan and the bisections ask only whether a turn jumps; the jump itself is described
    // once, at the radius that ends up blocking. Where the last turn jumped, measured from
    // the turn's end, is tried first on the next: neighbouring radii jump at nearly the same
    // place, and the answer is the same wherever the test looks first.
    let last_jump = std::cell::Cell::new(None);
    let jumps_at = |r: f64| {
        let seen = jump_seen(&setup.with_radius(r), last_jump.get())?;
        if seen.is_some() {
            last_jump.set(seen);
        }
        Ok::<_, InputError>(seen.is_some())
    };
    // 1. The jump scan.
    let lowest = options.lowest_fraction * setup.radius_m;
    let mut scan: Vec<(f64, bool)> = Vec::new();
    let mut k = 0usize;
    loop {
        let r = setup.radius_m - k as f64 * options.scan_step_m;
        let below_lowest = r < lowest;
        if r <= 0.0 || (below_lowest && scan.last().is_some_and(|&(_, free)| !free)) {
            break;
        }
        // Below the required range a radius the geometry cannot take ends the scan.
        let free = match jumps_at(r) {
            Ok(jumped) => !jumped,
            Err(_) if below_lowest => break,
            Err(e) => return Err(e),
        };
        scan.push((r, free));
        k += 1;
        crate::Cancel::current().check().map_err(|e| {
            InputError::new(
                Quantity::new(Subject::ShortestTurn, Role::Step),
                e.to_string(),
            )
        })?;
    }
    if !scan[0].1 {
        let j = jump_at(setup.radius_m)?.map(Obstacle::Jump);
        return Err(InputError::new(
            Quantity::new(Subject::Turnaround, Role::Radius),
            format!(
                "the configured turn itself is not passable: {}",
                j.map_or_else(String::new, |o| o.to_string())
            ),
        ));
    }
    // Runs of jump-free grid indices, lowest radius first: (top index, bottom index).
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut i = 0;
    while i < scan.len() {
        if scan[i].1 {
            let top = i;
            while i + 1 < scan.len() && scan[i + 1].1 {
                i += 1;
            }
            runs.push((top, i));
        }
        i += 1;
    }
    runs.reverse();
    for &(top, bottom) in &runs {
        if bottom + 1 >= scan.len() {
            return Err(InputError::new(
                Quantity::new(Subject::Turnaround, Role::Radius),
                format!(
                    "turns stay free of jumps down to {:.3} m, as small as this turn geometry goes",
                    scan[bottom].0
                ),
            ));
        }
        // 2. Refine the lower end of the run on the jump test.
        let (mut lo, mut hi) = (scan[bottom + 1].0, scan[bottom].0);
        while hi - lo > options.tol_m {
            let mid = 0.5 * (lo + hi);
            if jumps_at(mid)? {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let obstacle = jump_at(lo)?.map(Obstacle::Jump);
        // 3. Contact at the candidate, then upwards through the run if needed.
        contact_checks += 1;
        let at_candidate = passage_obstacle(&setup.with_radius(hi), &mut search)?;
        let (answer, blocked, obstacle) = match at_candidate {
            None => (hi, lo, obstacle),
            Some(first) => {
                let mut below = (hi, first);
                let mut free = None;
                for idx in (top..=bottom).rev() {
                    let r = scan[idx].0;
                    if r <= hi {
                        continue;
                    }
                    contact_checks += 1;
                    match passage_obstacle(&setup.with_radius(r), &mut search)? {
                        None => {
                            free = Some(r);
                            break;
                        }
                        Some(o) => below = (r, o),
                    }
                }
                let Some(mut up) = free else { continue };
                let (mut down, mut why) = below;
                while up - down > options.tol_m {
                    let mid = 0.5 * (up + down);
                    contact_checks += 1;
                    match passage_obstacle(&setup.with_radius(mid), &mut search)? {
                        None => up = mid,
                        Some(o) => {
                            down = mid;
                            why = o;
                        }
                    }
                }
                (up, down, Some(why))
            }
        };
        let Some(obstacle) = obstacle else {
            return Err(InputError::new(
                Quantity::new(Subject::Turnaround, Role::Radius),
                "the search lost its blocking obstacle",
            ));
        };
        let geometry = base.with_radius(answer)?;
        return Ok(ShortestTurn {
            radius_m: answer,
            geometry,
            saving_m: base.length_m() - geometry.length_m(),
            blocked_radius_m: blocked,
            obstacle,
            scan,
            contact_checks,
        });
    }
    Err(InputError::new(
        Quantity::new(Subject::Turnaround, Role::Radius),
        "no passable turn found at or below the configured radius",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_close;

    fn round6(v: f64) -> f64 {
        (v * 1e6).round() / 1e6
    }

    #[test]
    fn published_question_four_values_to_six_decimals() {
        let table = turn_table(&Turnaround::CONTEST, -100.0, 100.0, 1.0).unwrap();
        assert_eq!(table.times_s.len(), 201);
        let at = |t: f64| table.time_index(t).unwrap();
        let head0 = table.position(at(0.0), 0);
        assert_close(round6(head0.x), -2.711856, 1e-9);
        assert_close(round6(head0.y), -3.591078, 1e-9);
        let head = table.position(at(-100.0), 0);
        assert_close(round6(head.x), 7.778034, 1e-9);
        assert_close(round6(head.y), 3.717164, 1e-9);
        let body1 = table.position(at(-100.0), 1);
        assert_close(round6(body1.x), 6.209273, 1e-9);
        assert_close(round6(body1.y), 6.108521, 1e-9);
        assert_close(round6(table.speed_m_s(at(-100.0), 1)), 0.999904, 1e-9);
    }

    #[test]
    fn ratio_table_lengths_agree_and_conclude_no() {
        let study = RatioStudy::compute(&Turnaround::CONTEST, &RATIO_TABLE).unwrap();
        assert_eq!(study.rows.len(), 5);
        assert!(study.length_is_independent_of_ratio());
        assert!(study.conclusion().starts_with("No"));
        assert_close(study.rows[2].geometry.length_m(), 13.621245, 5e-7);
    }

    #[test]
    fn passage_ends_when_the_tail_leaves_the_turn() {
        let setup = Turnaround::CONTEST;
        let (lo, hi) = setup.passage_sigma_m().unwrap();
        assert_eq!(lo, 0.0);
        let motion = setup.motion().unwrap();
        let f = motion.formation_at(hi).unwrap();
        let tail = f.handles()[setup.dragon.benches()];
        let length = setup.geometry().unwrap().length_m();
        assert_close(motion.route.sigma_m(tail.at), length, 1e-9);
        // The whole dragon's arc length lies between the chord sum and a little more.
        assert!(hi > length + 2.86 + 222.0 * 1.65);
        assert!(hi < length + 1.05 * (2.86 + 222.0 * 1.65));
    }

    #[test]
    fn bad_table_ranges_name_their_key() {
        let s = Turnaround::CONTEST;
        assert_eq!(
            turn_table(&s, 10.0, 0.0, 1.0).unwrap_err().quantity,
            Quantity::new(Subject::Turnaround, Role::To)
        );
        assert_eq!(
            turn_table(&s, f64::NAN, 0.0, 1.0).unwrap_err().quantity,
            Quantity::new(Subject::Turnaround, Role::From)
        );
        assert_eq!(
            turn_table(&s, 0.0, 1.0, 0.0).unwrap_err().quantity,
            Quantity::new(Subject::Turnaround, Role::Step)
        );
        let slow = Turnaround {
            head_speed_m_s: -1.0,
            ..s
        };
        assert_eq!(
            turn_table(&slow, 0.0, 1.0, 1.0).unwrap_err().quantity,
            Quantity::new(Subject::Turnaround, Role::HeadSpeed)
        );
        // The turnaround's S-turn refuses a circle of radius 0.
        assert_eq!(
            turn_table(&s.with_radius(0.0), 0.0, 1.0, 1.0)
                .unwrap_err()
                .quantity,
            Quantity::new(Subject::STurn, Role::Radius)
        );
    }
}
