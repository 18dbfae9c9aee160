//! [`plan_tempo`] on small routes built here: the closed form on a straight, both limits at
//! every station of a curved route, the lookups by station and by time, and the refusals of
//! unusable limits. The contest route's plan is tested in dragon-io's `tests/tempo_plan.rs`.

use super::*;
use crate::chain::Formation;
use crate::route::{RouteDescription, SegmentShape, TurnSense};
use glam::DVec2;

/// A dragon of `benches` contest benches performing the route of `segments`.
pub(super) fn performance(benches: usize, segments: Vec<SegmentShape>) -> Performance {
    let route = RouteDescription {
        start_m: DVec2::ZERO,
        heading_deg: 0.0,
        segments,
    }
    .build()
    .expect("the route builds");
    Performance {
        route,
        dragon: Dragon::new(benches, 3.41, 2.2, 0.30, 0.275).expect("the dragon"),
        head_speed_m_s: 1.0,
        clock_segment: 0,
        max_handle_speed_m_s: 2.0,
        span_s: None,
    }
}

pub(super) fn straight() -> Performance {
    performance(12, vec![SegmentShape::Line { length_m: 120.0 }])
}

pub(super) fn bend() -> Performance {
    performance(
        12,
        vec![
            SegmentShape::Line { length_m: 20.0 },
            SegmentShape::Arc {
                radius_m: 6.0,
                angle_deg: 120.0,
                turn: TurnSense::Left,
            },
            SegmentShape::Line { length_m: 20.0 },
        ],
    )
}

pub(super) fn limits(v: f64, a: f64) -> TempoLimits {
    TempoLimits {
        max_handle_speed_m_s: v,
        max_handle_accel_m_s2: a,
        ..TempoLimits::default()
    }
}

/// On a straight every handle moves with the head: accelerate at A to V, cruise, brake at A;
/// or, where the span is too short to reach V, a triangle.
#[test]
fn a_straight_gives_the_trapezoid_and_the_triangle() {
    let p = straight();
    for (v, a) in [(2.0, 0.5), (2.0, 0.005)] {
        let t = plan_tempo(&p, &limits(v, a), 0.05).expect("a plan");
        let length = t.span_m.1 - t.span_m.0;
        let expected = if length >= v * v / a {
            length / v + v / a
        } else {
            2.0 * (length / a).sqrt()
        };
        let rel = (t.time_s - expected).abs() / expected;
        assert!(
            rel < 5e-6,
            "v {v}, a {a}: {} s against {expected} s",
            t.time_s
        );
        assert_eq!(t.stations[0].binding, Binding::Rest);
        assert_eq!(t.stations.last().expect("stations").binding, Binding::Rest);
        assert_eq!(t.kink_stations, 0);
    }
}

/// On a bend the plan keeps every handle's speed at every station, takes longer than the
/// envelope (as does question 5's constant speed), and binds on both limits.
#[test]
fn a_bend_keeps_both_limits_at_its_stations() {
    let p = bend();
    let (v, a) = (2.0, 0.5);
    let t = plan_tempo(&p, &limits(v, a), STATION_STEP_M).expect("a plan");
    assert!(
        t.envelope_time_s < t.time_s && t.envelope_time_s < t.constant_time_s,
        "plan {} s, envelope {} s, constant {} s",
        t.time_s,
        t.envelope_time_s,
        t.constant_time_s
    );
    assert!(t.kink_stations > 0, "handles cross the joins");
    let binds = |name: &str| t.stations.iter().any(|s| s.binding.limit_name() == name);
    assert!(binds("handle_speed") && binds("handle_accel"));
    let mut f = Formation::new(&p.dragon);
    for s in t.stations.iter().step_by(7) {
        f.place(&p.route, &p.dragon, s.station_m).expect("placed");
        let fastest = f
            .handles()
            .iter()
            .map(|h| h.speed_ratio.abs())
            .fold(0.0, f64::max);
        assert!(
            fastest * s.head_speed_m_s <= v * (1.0 + 1e-9),
            "{} m/s at {} m",
            fastest * s.head_speed_m_s,
            s.station_m
        );
        assert!(s.head_speed_m_s <= s.envelope_m_s * (1.0 + 1e-9));
    }
    let rising = t
        .stations
        .windows(2)
        .all(|w| w[1].station_m > w[0].station_m && w[1].time_s >= w[0].time_s);
    assert!(rising, "stations and times increase");
    assert_eq!(t.head_accel_m_s2.len() + 1, t.stations.len());
}

/// [`TempoPlan::at_station`] and [`TempoPlan::at_time`] are each other's inverses, and agree
/// with the stations themselves.
#[test]
fn lookups_by_station_and_by_time_agree() {
    let p = bend();
    let t = plan_tempo(&p, &limits(2.0, 0.5), 0.05).expect("a plan");
    for s in t.stations.iter().step_by(97) {
        let (time_s, speed) = t.at_station(s.station_m);
        assert!((time_s - s.time_s).abs() <= 1e-9 * (1.0 + s.time_s));
        assert!((speed - s.head_speed_m_s).abs() <= 1e-9);
    }
    let (s0, s1) = t.span_m;
    for j in 1..40 {
        let station = s0 + (s1 - s0) * j as f64 / 40.0;
        let (time_s, speed) = t.at_station(station);
        let (back, speed_back, _) = t.at_time(time_s);
        assert!(
            (back - station).abs() < 1e-6,
            "{station} m: back at {back} m"
        );
        assert!((speed - speed_back).abs() < 1e-6);
    }
    assert!((t.at_time(-1.0).0 - s0).abs() < 1e-9);
    assert!((t.at_time(t.time_s + 1.0).0 - s1).abs() < 1e-9);
}

/// A head cap below what the handles allow binds the plan on the straight's cruise.
#[test]
fn a_head_cap_binds() {
    let p = straight();
    let capped = TempoLimits {
        max_head_speed_m_s: Some(1.0),
        ..limits(2.0, 0.5)
    };
    let t = plan_tempo(&p, &capped, 0.05).expect("a plan");
    assert!(t.stations.iter().any(|s| s.binding == Binding::HeadSpeed));
    assert!(t.stations.iter().all(|s| s.head_speed_m_s <= 1.0 + 1e-9));
    assert!((t.constant_head_speed_m_s - 1.0).abs() < 1e-12);
}

#[test]
fn bad_limits_name_their_quantity() {
    let cases = [
        (limits(2.0, 0.0), Role::HandleAccelLimit),
        (limits(2.0, f64::NAN), Role::HandleAccelLimit),
        (limits(f64::NAN, 0.5), Role::HandleSpeedLimit),
        (
            TempoLimits {
                max_head_speed_m_s: Some(2.5),
                ..TempoLimits::default()
            },
            Role::HeadSpeedLimit,
        ),
    ];
    for (limits, role) in cases {
        match check_limits(&limits, STATION_STEP_M) {
            Err(TempoError::Limit(e)) => {
                assert_eq!(e.quantity, Quantity::new(Subject::Tempo, role));
                assert!(!e.reason.contains("tempo."), "{}", e.reason);
            }
            other => panic!("{limits:?}: {other:?}"),
        }
    }
    let step = |step_m: f64| match plan_tempo(&straight(), &TempoLimits::default(), step_m) {
        Err(TempoError::Limit(e)) => e.quantity.role,
        other => panic!("step {step_m}: {other:?}"),
    };
    assert_eq!(step(0.0), Role::StationStep);
    assert_eq!(step(1e-6), Role::StationStep, "too many stations");
}
