//! The footprint of a performance: the box every bench outline stays inside over a span, each
//! side found to [`FOOTPRINT_TOL_M`] together with the corner and the moment that attain it.
//!
//! A side of the box is the largest value of one coordinate (x, −x, y or −y; call it v) over
//! every corner of every bench and every head position σ in the span. With the handles'
//! exact velocities (the rigid-bench identity) every point of bench k moves, per metre of head
//! travel, at u_k + ω_k (x − c_k)⊥, so its coordinate v changes no faster than the directional
//! rate r_k = |d·u_k| + |ω_k| R_k (d the side's direction, R_k the outline's circumradius). On
//! an interval [a, b] of width w in which the rate stays below L, a corner's v is below both
//! v(a) + L (σ − a) and v(b) + L (b − σ), so below (v(a) + v(b) + L w) / 2. As in the contact
//! search, L is the larger of the rates at the two ends times the safety factor κ
//! ([`ContactOptions::safety`]): rates are continuous in σ (only curvature jumps at joins), and
//! the coarse intervals are short ([`FOOTPRINT_STEP_M`] of head travel) against the route's
//! segments.
//!
//! That bound exceeds the true largest value by about κLw/2 near a smooth extreme, so it
//! alone would split intervals down to micrometres there. The refinement also takes a second
//! order bound. Each corner c of bench k is P_f + α b + β b⊥, with b = P_f − P_r the bench's
//! handle vector (of fixed length) and α, β fixed, so its first two derivatives per metre of
//! head travel follow exactly from the handles': P′ = rτ and P″ = r′τ + r²κn, with the
//! ratios' exact slopes r′ ([`ratio_slopes`]). With each corner's value v and slope v′ at
//! both ends, and its curvature v″ within κ times the larger of the ends', v stays below both
//! parabolas v(a) + v′(a)(σ − a) + M(σ − a)²/2 and v(b) + v′(b)(σ − b) + M(σ − b)²/2; they
//! cross once, and the larger of the ends and the crossing bounds v. Its excess falls as w²,
//! so an interval near the extreme closes at a few centimetres. A join crossed by any handle
//! up to a bench's rear makes that bench's v″ jump, and the ends see at most the two pieces
//! either side of one jump: the second order bound is used only where at most one join is
//! crossed, and the first order one elsewhere.
//!
//! The search is branch and bound. Formations every [`FOOTPRINT_STEP_M`] give a first best
//! value B and, per interval, a bound from the largest corner value and rate at its ends.
//! Intervals whose bound is within [`FOOTPRINT_TOL_M`] of B are done; the others are split at
//! their midpoints, bench by bench, deepest on the side of the larger value first, and every
//! new formation may raise B. When none is left, B is a value some corner attains and no corner
//! goes more than the tolerance beyond it: the side is exact to 1e-6 m. Directional rates make
//! straight stretches cheap: a bench moving along a street does not move across it, so its
//! rate across is zero and its intervals close at once. Near a chain jump the rates grow
//! without bound; intervals narrower than [`MIN_WIDTH_M`], and all that remain after
//! [`MAX_FORMATIONS`] formations, are closed with their bound added to the box instead, and
//! [`FootprintSide::overshoot_m`] says by how much the side may exceed the attained value.

use glam::DVec2;

use crate::cancel::{Cancel, Cancelled};
use crate::chain::{Formation, Motion, PlaceError, ratio_slopes};
use crate::contact::{BenchMotion, ContactOptions};

/// Head travel between the first formations of the footprint search, in metres.
pub const FOOTPRINT_STEP_M: f64 = 0.1;

/// How far beyond the attained extreme a side may lie when the search ends, in metres.
pub const FOOTPRINT_TOL_M: f64 = 1e-6;

/// Intervals of head travel narrower than this are not split again (near a chain jump).
pub const MIN_WIDTH_M: f64 = 1e-9;

/// Formations one side's search may place beyond the first ones.
pub const MAX_FORMATIONS: usize = 200_000;

/// Formations placed between two questions to the thread's [`Cancel`] token.
pub const CHECK_EVERY: usize = 64;

/// The box every bench outline stays inside, in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Footprint {
    /// Smallest x.
    pub min_x_m: f64,
    /// Largest x.
    pub max_x_m: f64,
    /// Smallest y.
    pub min_y_m: f64,
    /// Largest y.
    pub max_y_m: f64,
}

impl Footprint {
    /// Width (x extent) and height (y extent).
    pub fn size_m(&self) -> (f64, f64) {
        (self.max_x_m - self.min_x_m, self.max_y_m - self.min_y_m)
    }
}

/// Which side of the box.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize),
    serde(rename_all = "snake_case")
)]
pub enum Side {
    /// Smallest x.
    MinX,
    /// Largest x.
    MaxX,
    /// Smallest y.
    MinY,
    /// Largest y.
    MaxY,
}

impl Side {
    /// The four sides, in the order of [`Footprint`]'s fields.
    pub const ALL: [Side; 4] = [Self::MinX, Self::MaxX, Self::MinY, Self::MaxY];

    /// The outward direction: the side is the largest value of `direction · corner`.
    pub fn direction(self) -> DVec2 {
        match self {
            Self::MinX => DVec2::NEG_X,
            Self::MaxX => DVec2::X,
            Self::MinY => DVec2::NEG_Y,
            Self::MaxY => DVec2::Y,
        }
    }
}

/// One side of the footprint and what attains it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootprintSide {
    /// Which side.
    pub side: Side,
    /// The coordinate of the side (x or y, not negated), metres.
    pub value_m: f64,
    /// The head's route position when a corner reaches it.
    pub head_sigma_m: f64,
    /// The bench (0-based, 0 = head) whose corner reaches it.
    pub bench: usize,
    /// Which corner of that bench's outline ([`crate::geometry::Rect::corners`]'s order).
    pub corner: usize,
    /// How much farther out than `value_m` the side may lie: [`FOOTPRINT_TOL_M`] when the
    /// search closed every interval, more where it had to stop (near a chain jump); the box
    /// of [`footprint`] is then widened by that bound.
    pub overshoot_m: f64,
    /// Formations placed for this side after the first ones.
    pub formations: usize,
}

/// Why the footprint search found no box.
#[derive(Clone, Debug, PartialEq)]
pub enum FootprintError {
    /// The dragon cannot be placed on the route at some head position.
    Place(PlaceError),
    /// The search was stopped by its [`Cancel`] token.
    Stopped(Cancelled),
}

impl std::fmt::Display for FootprintError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Place(e) => e.fmt(f),
            Self::Stopped(e) => write!(f, "the footprint search was stopped: {e}"),
        }
    }
}

impl std::error::Error for FootprintError {}

impl From<PlaceError> for FootprintError {
    fn from(e: PlaceError) -> Self {
        Self::Place(e)
    }
}

/// The footprint and its four sides.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootprintFound {
    /// The box: each side's value, widened only where the search had to stop.
    pub footprint: Footprint,
    /// The sides, in [`Side::ALL`]'s order.
    pub sides: [FootprintSide; 4],
}

/// Per bench at one head position, for one side: the largest corner value, which corner, the
/// bench's directional rate, and every corner's value with its first two derivatives.
#[derive(Clone, Copy, Debug)]
struct BenchSide {
    value_m: f64,
    corner: usize,
    rate: f64,
    corners: [Jet; 4],
}

/// A corner's coordinate along the side's direction and its first two derivatives per metre
/// of head travel.
#[derive(Clone, Copy, Debug, Default)]
struct Jet {
    value_m: f64,
    slope: f64,
    curvature_per_m: f64,
}

/// One formation seen along one side.
#[derive(Clone, Debug)]
struct Probe {
    sigma_m: f64,
    benches: Vec<BenchSide>,
    /// Each handle's route segment.
    segments: Vec<usize>,
}

impl Probe {
    fn best(&self) -> (f64, usize, usize) {
        self.benches
            .iter()
            .enumerate()
            .map(|(k, b)| (b.value_m, k, b.corner))
            .fold(
                (f64::NEG_INFINITY, 0, 0),
                |a, b| if b.0 > a.0 { b } else { a },
            )
    }
}

/// Per-side summaries of one formation: the largest corner value and the largest rate.
fn summarise(f: &Formation, motion: &Motion, out: &mut [(f64, f64); 4]) {
    let dragon = &motion.dragon;
    let h = f.handles();
    *out = [(f64::NEG_INFINITY, 0.0); 4];
    for bench in 0..dragon.benches() {
        let outline = f.outline(dragon, bench);
        let m = BenchMotion::of(&h[bench], &h[bench + 1], &outline, 1.0);
        let corners = outline.corners();
        for (slot, side) in out.iter_mut().zip(Side::ALL) {
            let d = side.direction();
            let v = corners
                .iter()
                .map(|c| d.dot(*c))
                .fold(f64::NEG_INFINITY, f64::max);
            let rate = d.dot(m.velocity).abs() + m.omega_rad_s.abs() * m.reach_m;
            slot.0 = slot.0.max(v);
            slot.1 = slot.1.max(rate);
        }
    }
}

/// Reusable storage of [`probe`].
#[derive(Default)]
struct Scratch {
    slopes: Vec<f64>,
    accelerations: Vec<DVec2>,
}

fn probe(
    f: &mut Formation,
    scratch: &mut Scratch,
    motion: &Motion,
    side: Side,
    sigma_m: f64,
) -> Result<Probe, PlaceError> {
    let dragon = &motion.dragon;
    let route = &motion.route;
    f.place(route, dragon, sigma_m)?;
    let h = f.handles();
    // Each handle's acceleration per metre of head travel squared: P″ = r′τ + r²κn, with
    // the exact slopes r′ of the ratios.
    scratch.slopes.resize(h.len(), 0.0);
    ratio_slopes(route, h, None, &mut scratch.slopes);
    scratch.accelerations.clear();
    scratch
        .accelerations
        .extend(h.iter().zip(&scratch.slopes).map(|(handle, &slope)| {
            let kappa = route.curvature_per_m(handle.at);
            handle.tangent * slope
                + handle.tangent.perp() * (handle.speed_ratio * handle.speed_ratio * kappa)
        }));
    let d = side.direction();
    let benches = (0..dragon.benches())
        .map(|bench| {
            let (front, rear) = (&h[bench], &h[bench + 1]);
            let outline = f.outline(dragon, bench);
            let m = BenchMotion::of(front, rear, &outline, 1.0);
            // A corner is P_f + α·b + β·b⊥ with b = P_f − P_r of fixed length, α and β
            // fixed: its derivatives follow from the handles' alone.
            let b = front.position - rear.position;
            let b1 = front.tangent * front.speed_ratio - rear.tangent * rear.speed_ratio;
            let f2 = scratch.accelerations[bench];
            let b2 = f2 - scratch.accelerations[bench + 1];
            let f1 = front.tangent * front.speed_ratio;
            let bb = b.length_squared();
            let corners = outline.corners().map(|c| {
                let rel = c - front.position;
                let (alpha, beta) = (rel.dot(b) / bb, rel.dot(b.perp()) / bb);
                Jet {
                    value_m: d.dot(c),
                    slope: d.dot(f1 + alpha * b1 + beta * b1.perp()),
                    curvature_per_m: d.dot(f2 + alpha * b2 + beta * b2.perp()),
                }
            });
            let (corner, value_m) = corners
                .iter()
                .map(|j| j.value_m)
                .enumerate()
                .fold((0, f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a });
            BenchSide {
                value_m,
                corner,
                rate: d.dot(m.velocity).abs() + m.omega_rad_s.abs() * m.reach_m,
                corners,
            }
        })
        .collect();
    Ok(Probe {
        sigma_m,
        benches,
        segments: h.iter().map(|handle| handle.at.segment).collect(),
    })
}

/// The bound of [`footprint`]'s module doc on an interval: no corner's value exceeds it.
///
/// Per bench it is the smaller of two. The first order one holds wherever the rates are
/// continuous. The second order one takes each corner's value and slope at both ends and a
/// curvature no larger than κ times the larger of its ends'; it is used only where the
/// handles up to the bench's rear cross at most one join between the ends, since every
/// join a handle crosses makes the curvature of every corner behind it jump, and the two
/// ends see no more than the pieces either side of one jump.
fn interval_bound(a: &Probe, b: &Probe, safety: f64) -> f64 {
    let w = b.sigma_m - a.sigma_m;
    let mut crossed = a.segments[0].abs_diff(b.segments[0]);
    let mut bound = f64::NEG_INFINITY;
    for (k, (p, q)) in a.benches.iter().zip(&b.benches).enumerate() {
        crossed += a.segments[k + 1].abs_diff(b.segments[k + 1]);
        let first = 0.5 * (p.value_m + q.value_m + safety * p.rate.max(q.rate) * w);
        let bench = if crossed <= 1 && first > bound {
            let second = p
                .corners
                .iter()
                .zip(&q.corners)
                .map(|(ja, jb)| second_order_bound(ja, jb, w, safety))
                .fold(f64::NEG_INFINITY, f64::max);
            first.min(second)
        } else {
            first
        };
        bound = bound.max(bench);
    }
    bound
}

/// The largest value of a coordinate on an interval of width `w` with these ends, if its
/// curvature stays within `safety` times the larger of the ends': below both parabolas
/// through the ends with their slopes, which cross once.
fn second_order_bound(a: &Jet, b: &Jet, w: f64, safety: f64) -> f64 {
    let (ka, kb) = (a.curvature_per_m.abs(), b.curvature_per_m.abs());
    if !(ka.is_finite() && kb.is_finite()) {
        return f64::INFINITY;
    }
    let m = safety * ka.max(kb);
    let ends = a.value_m.max(b.value_m);
    // q_a(t) − q_b(t) = c0 + c1·t, t from the start.
    let c0 = a.value_m - b.value_m + b.slope * w - 0.5 * m * w * w;
    let c1 = a.slope - b.slope + m * w;
    if !(c0.is_finite() && c1.is_finite()) {
        // A slope or curvature past all bounds (near a chain jump): no bound from them.
        return f64::INFINITY;
    }
    if c1 == 0.0 {
        // One parabola lies below the other throughout; convex, it peaks at an end.
        return ends;
    }
    let t = -c0 / c1;
    if t > 0.0 && t < w {
        ends.max(a.value_m + a.slope * t + 0.5 * m * t * t)
    } else {
        ends
    }
}

/// The best attained so far on one side.
#[derive(Clone, Copy, Debug)]
struct Best {
    value_m: f64,
    sigma_m: f64,
    bench: usize,
    corner: usize,
}

impl Best {
    fn offer(&mut self, p: &Probe) {
        let (v, bench, corner) = p.best();
        if v > self.value_m {
            *self = Best {
                value_m: v,
                sigma_m: p.sigma_m,
                bench,
                corner,
            };
        }
    }
}

/// The box of every bench outline with the head between route σ `s0` and `s1`, each side
/// exact to [`FOOTPRINT_TOL_M`] (see the module doc).
///
/// The search asks the thread's [`Cancel`] token every [`CHECK_EVERY`] formations and stops
/// with [`FootprintError::Stopped`] once it says so.
pub fn footprint(motion: &Motion, s0: f64, s1: f64) -> Result<FootprintFound, FootprintError> {
    let safety = ContactOptions::default().safety;
    let cancel = Cancel::current();
    let ask = |placed: usize| {
        if placed.is_multiple_of(CHECK_EVERY) {
            cancel.check().map_err(FootprintError::Stopped)
        } else {
            Ok(())
        }
    };
    let n = ((s1 - s0) / FOOTPRINT_STEP_M).ceil().max(1.0) as usize;
    let step = (s1 - s0) / n as f64;
    let sigma = |k: usize| if k == n { s1 } else { s0 + step * k as f64 };
    // First pass: per formation and side, the largest corner value and the largest rate.
    let mut f = Formation::new(&motion.dragon);
    let mut coarse = Vec::with_capacity(n + 1);
    for k in 0..=n {
        ask(k)?;
        f.place(&motion.route, &motion.dragon, sigma(k))?;
        let mut s = [(0.0, 0.0); 4];
        summarise(&f, motion, &mut s);
        coarse.push(s);
    }
    let mut scratch = Scratch::default();
    let mut sides = [None; 4];
    for (i, side) in Side::ALL.into_iter().enumerate() {
        let value = |k: usize| coarse[k][i].0;
        let first = (0..=n)
            .max_by(|&a, &b| value(a).total_cmp(&value(b)))
            .unwrap_or(0);
        let mut best = {
            let p = probe(&mut f, &mut scratch, motion, side, sigma(first))?;
            let (value_m, bench, corner) = p.best();
            Best {
                value_m,
                sigma_m: p.sigma_m,
                bench,
                corner,
            }
        };
        // The coarse intervals a summary cannot close, nearest the best formation first, so
        // that the best value rises early and closes the others.
        let mut open: Vec<usize> = (0..n)
            .filter(|&k| {
                let w = sigma(k + 1) - sigma(k);
                let rate = coarse[k][i].1.max(coarse[k + 1][i].1);
                0.5 * (value(k) + value(k + 1) + safety * rate * w) > best.value_m + FOOTPRINT_TOL_M
            })
            .collect();
        open.sort_by_key(|&k| k.abs_diff(first));
        let mut formations = 0;
        let mut capped_m = 0.0_f64;
        for k in open {
            let a = probe(&mut f, &mut scratch, motion, side, sigma(k))?;
            let b = probe(&mut f, &mut scratch, motion, side, sigma(k + 1))?;
            best.offer(&a);
            best.offer(&b);
            let mut stack = vec![(a, b)];
            while let Some((a, b)) = stack.pop() {
                let bound = interval_bound(&a, &b, safety);
                if bound <= best.value_m + FOOTPRINT_TOL_M {
                    continue;
                }
                if b.sigma_m - a.sigma_m < MIN_WIDTH_M || formations >= MAX_FORMATIONS {
                    capped_m = capped_m.max(bound - best.value_m);
                    continue;
                }
                let m = probe(
                    &mut f,
                    &mut scratch,
                    motion,
                    side,
                    0.5 * (a.sigma_m + b.sigma_m),
                )?;
                formations += 1;
                ask(formations)?;
                best.offer(&m);
                // The half with the larger end value is searched first (pushed last).
                let left_first = a.best().0 > b.best().0;
                let (left, right) = ((a, m.clone()), (m, b));
                if left_first {
                    stack.push(right);
                    stack.push(left);
                } else {
                    stack.push(left);
                    stack.push(right);
                }
            }
        }
        // Intervals closed without a cap are within the tolerance of the best at the time,
        // and the best only rose since; the capped ones add their own bound.
        let sign = side.direction().x + side.direction().y;
        sides[i] = Some((
            FootprintSide {
                side,
                value_m: sign * best.value_m,
                head_sigma_m: best.sigma_m,
                bench: best.bench,
                corner: best.corner,
                overshoot_m: FOOTPRINT_TOL_M.max(capped_m),
                formations,
            },
            sign * (best.value_m + capped_m),
        ));
    }
    let sides = sides.map(|s| s.expect("every side searched"));
    Ok(FootprintFound {
        footprint: Footprint {
            min_x_m: sides[0].1,
            max_x_m: sides[1].1,
            min_y_m: sides[2].1,
            max_y_m: sides[3].1,
        },
        sides: sides.map(|s| s.0),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn jet(v: impl Fn(f64) -> f64, dv: impl Fn(f64) -> f64, ddv: f64, t: f64) -> Jet {
        Jet {
            value_m: v(t),
            slope: dv(t),
            curvature_per_m: ddv,
        }
    }

    #[test]
    fn the_second_order_bound_holds_a_parabola_and_its_excess_falls_as_the_square() {
        // v(t) = 1 − 2(t − c)², its top 1 inside each interval [0, w], off its middle.
        for w in [1.0, 0.1, 0.01] {
            let c = 0.3 * w;
            let v = |t: f64| 1.0 - 2.0 * (t - c) * (t - c);
            let dv = |t: f64| -4.0 * (t - c);
            let (a, b) = (jet(v, dv, -4.0, 0.0), jet(v, dv, -4.0, w));
            let bound = second_order_bound(&a, &b, w, 1.1);
            assert!(bound >= 1.0, "{w}: {bound}");
            // The excess is at most the curvature bound times w²: a hundredth for a tenth of w.
            assert!(bound - 1.0 <= 1.1 * 4.0 * w * w, "{w}: {bound}");
        }
        // Rising all the way: the end is the top.
        let up = |t: f64| t;
        let one = |_: f64| 1.0;
        let (a, b) = (jet(up, one, 0.0, 0.0), jet(up, one, 0.0, 1.0));
        assert_eq!(second_order_bound(&a, &b, 1.0, 1.1), 1.0);
    }

    #[test]
    fn a_non_finite_slope_or_curvature_gives_no_bound() {
        let good = Jet {
            value_m: 0.0,
            slope: 0.0,
            curvature_per_m: 1.0,
        };
        for bad in [
            Jet {
                slope: f64::INFINITY,
                ..good
            },
            Jet {
                curvature_per_m: f64::NAN,
                ..good
            },
        ] {
            assert_eq!(second_order_bound(&good, &bad, 0.1, 1.1), f64::INFINITY);
            assert_eq!(second_order_bound(&bad, &good, 0.1, 1.1), f64::INFINITY);
        }
    }
}
