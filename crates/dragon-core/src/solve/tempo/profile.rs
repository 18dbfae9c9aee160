//! The finished profile, TOPP-RA's parametrizer: from the stations and the head's x = v² and
//! acceleration α at both ends of every interval, the times. Between its ends an interval's
//! α is linear in σ, so x is quadratic, x_b = x_a + Δ(α_a + α_b), and the time to cross it,
//! ∫ dσ/√x, is a short Gauss–Legendre sum. A plan is read back the same way, by station or by
//! time.

use super::constraints::Interval;
use super::passes::Passes;
use super::{TempoPlan, TempoStation};

/// The plan's stations, the head's accelerations at each interval's ends, and the duration.
pub(super) struct Profile {
    pub(super) stations: Vec<TempoStation>,
    pub(super) head_accel_m_s2: Vec<[f64; 2]>,
    pub(super) time_s: f64,
}

impl Profile {
    /// The profile of `plan` over `intervals`, whose last ends at `end_m`.
    pub(super) fn of(intervals: &[Interval], plan: &Passes, end_m: f64) -> Self {
        let mut stations = Vec::with_capacity(intervals.len() + 1);
        let mut head_accel_m_s2 = Vec::with_capacity(intervals.len());
        let mut time_s = 0.0;
        for (k, iv) in intervals.iter().enumerate() {
            let start = &iv.ends[0];
            stations.push(TempoStation {
                station_m: start.sigma,
                time_s,
                head_speed_m_s: plan.x[k].sqrt(),
                envelope_m_s: start.cap.sqrt(),
                binding: plan.binding[k],
            });
            let (aa, ab, d) = (plan.alpha_a[k], plan.alpha_b[k], iv.delta());
            head_accel_m_s2.push([aa, ab]);
            time_s += crossing_time_s(plan.x[k], aa, ab, d, d);
        }
        let last = intervals.len();
        stations.push(TempoStation {
            station_m: end_m,
            time_s,
            head_speed_m_s: plan.x[last].sqrt(),
            envelope_m_s: intervals[last - 1].ends[1].cap.sqrt(),
            binding: plan.binding[last],
        });
        Self {
            stations,
            head_accel_m_s2,
            time_s,
        }
    }
}

impl TempoPlan {
    /// 1 − time / constant time: the share of the constant-speed duration the plan saves.
    pub fn saving(&self) -> f64 {
        1.0 - self.time_s / self.constant_time_s
    }

    /// The interval that holds `key` (a station or a time, by `of`).
    fn interval_at(&self, key: f64, of: impl Fn(&TempoStation) -> f64) -> Span {
        let s = &self.stations;
        let k = s.partition_point(|p| of(p) <= key).clamp(1, s.len() - 1) - 1;
        let (a, b) = (&s[k], &s[k + 1]);
        let [aa, ab] = self.head_accel_m_s2[k];
        Span {
            station_m: a.station_m,
            xa: a.head_speed_m_s * a.head_speed_m_s,
            aa,
            ab,
            d: b.station_m - a.station_m,
            times_s: (a.time_s, b.time_s),
        }
    }

    /// When the head passes `station_m` (clamped to the span), s after the span's start, and
    /// its speed there.
    pub fn at_station(&self, station_m: f64) -> (f64, f64) {
        let span = self.interval_at(station_m, |p| p.station_m);
        let u = (station_m - span.station_m).clamp(0.0, span.d);
        (span.times_s.0 + span.time_to(u), span.speed_at(u))
    }

    /// The head's station, speed and acceleration at `time_s` after the span's start
    /// (clamped to the plan).
    pub fn at_time(&self, time_s: f64) -> (f64, f64, f64) {
        let span = self.interval_at(time_s, |p| p.time_s);
        let (from, d) = (span.station_m, span.d);
        let tau = (time_s - span.times_s.0).clamp(0.0, span.times_s.1 - span.times_s.0);
        // The time to reach u is increasing in u: bisect for the u reached at τ.
        let (mut lo, mut hi) = (0.0, d);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if span.time_to(mid) <= tau {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-15 * (1.0 + from.abs()) {
                break;
            }
        }
        let u = 0.5 * (lo + hi);
        (
            from + u,
            span.speed_at(u),
            span.aa + (span.ab - span.aa) * u / d,
        )
    }
}

/// One interval of a plan, as [`TempoPlan::interval_at`] finds it: its start station, x at
/// its start, the accelerations at its ends, its length and its start and end times.
struct Span {
    station_m: f64,
    xa: f64,
    aa: f64,
    ab: f64,
    d: f64,
    times_s: (f64, f64),
}

impl Span {
    /// The time from its start to `u` metres in.
    fn time_to(&self, u: f64) -> f64 {
        crossing_time_s(self.xa, self.aa, self.ab, self.d, u)
    }

    /// The head's speed `u` metres in.
    fn speed_at(&self, u: f64) -> f64 {
        x_within(self.xa, self.aa, self.ab, self.d, u / self.d).sqrt()
    }
}

/// x at fraction λ of an interval of length `d`, from its start state.
#[inline]
pub(super) fn x_within(xa: f64, aa: f64, ab: f64, d: f64, lambda: f64) -> f64 {
    let u = lambda * d;
    (xa + 2.0 * aa * u + (ab - aa) * u * u / d.max(f64::MIN_POSITIVE)).max(0.0)
}

/// The time to cross an interval up to `upto` metres in: ∫ dσ/√x with x quadratic, by
/// Gauss–Legendre on each half after u = s² from the nearer end, which removes the 1/√u of a
/// start or stop at rest.
fn crossing_time_s(xa: f64, aa: f64, ab: f64, d: f64, upto: f64) -> f64 {
    const NODES: [(f64, f64); 8] = [
        (0.183_434_642_495_650, 0.362_683_783_378_362),
        (-0.183_434_642_495_650, 0.362_683_783_378_362),
        (0.525_532_409_916_329, 0.313_706_645_877_887),
        (-0.525_532_409_916_329, 0.313_706_645_877_887),
        (0.796_666_477_413_627, 0.222_381_034_453_374),
        (-0.796_666_477_413_627, 0.222_381_034_453_374),
        (0.960_289_856_497_536, 0.101_228_536_290_376),
        (-0.960_289_856_497_536, 0.101_228_536_290_376),
    ];
    let upto = upto.clamp(0.0, d);
    if upto <= 0.0 {
        return 0.0;
    }
    if (ab - aa).abs() <= 1e-14 * (aa.abs() + ab.abs()) {
        // Constant acceleration: x is linear and the time is closed-form.
        let xb = x_within(xa, aa, ab, d, upto / d);
        let sum = xa.sqrt() + xb.sqrt();
        return if sum > 0.0 { 2.0 * upto / sum } else { 0.0 };
    }
    let x = |u: f64| x_within(xa, aa, ab, d, u / d);
    // From the start: u = h s², s ∈ [0, 1], du = 2 h s ds.
    let half = (0.5 * d).min(upto);
    let mut t = 0.0;
    for (z, w) in NODES {
        let s = 0.5 * (z + 1.0);
        let xv = x(half * s * s);
        if xv > 0.0 {
            t += 0.5 * w * 2.0 * half * s / xv.sqrt();
        }
    }
    if upto > 0.5 * d {
        // From the end backwards over [d/2, upto]: u = d − g s², s ∈ [s₀, 1].
        let g = 0.5 * d;
        let s0 = ((d - upto) / g).sqrt();
        for (z, w) in NODES {
            let s = s0 + (1.0 - s0) * 0.5 * (z + 1.0);
            let xv = x(d - g * s * s);
            if xv > 0.0 {
                t += (1.0 - s0) * 0.5 * w * 2.0 * g * s / xv.sqrt();
            }
        }
    }
    t
}
