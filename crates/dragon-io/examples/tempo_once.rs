//! Plans one tempo, for instruction counting under `valgrind --tool=callgrind` or
//! `perf stat` (load-independent, unlike wall time) and for grid-convergence runs:
//! `tempo_once [contest|parade] [A m/s² or inf] [station step m] [sections K or auto]`. It also prints a digest of
//! every station of the plan (its place, time, speeds and binding, bit for bit), so that two
//! builds can be shown to plan alike.

use dragon_core::solve::tempo::{
    STATION_STEP_M, SectionCount, TempoLimits, plan_sections, plan_tempo,
};
use dragon_io::config::Config;

/// The 400-bench, 1 km parade of the tempo bench.
const PARADE_400: &str = include_str!("../benches/parade-400.toml");

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let route = args.get(1).map_or("contest", String::as_str);
    let accel: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0.5);
    let step: f64 = args
        .get(3)
        .and_then(|s| s.parse().ok())
        .unwrap_or(STATION_STEP_M);
    let config = match route {
        "parade" => Config::from_toml(PARADE_400, "parade").expect("the parade parses"),
        _ => Config::default(),
    };
    let p = config.performance().expect("the route performs");
    let limits = TempoLimits {
        max_handle_accel_m_s2: accel,
        ..TempoLimits::default()
    };
    let sections = args.get(4).map(|s| match s.as_str() {
        "auto" => SectionCount::Auto,
        k => SectionCount::AtMost(k.parse().expect("sections: a count or auto")),
    });
    let started = std::time::Instant::now();
    let plan = match sections {
        None => plan_tempo(&p, &limits, step).expect("a plan"),
        Some(count) => {
            let (exact, sectioned) = plan_sections(&p, &limits, step, count).expect("a plan");
            println!(
                "exact {:.9} s; {} sections",
                exact.time_s,
                sectioned.sections.len()
            );
            sectioned.plan
        }
    };
    println!(
        "{route}, A = {accel}, step {step} m: time {:.9} s, envelope {:.9} s, {} stations, {} refinements, {:.3} s",
        plan.time_s,
        plan.envelope_time_s,
        plan.stations.len(),
        plan.refinements,
        started.elapsed().as_secs_f64()
    );
    // FNV-1a over the stations' bits and bindings.
    let mut digest = 0xcbf2_9ce4_8422_2325_u64;
    let mut eat = |v: u64| {
        for byte in v.to_le_bytes() {
            digest = (digest ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
        }
    };
    for st in &plan.stations {
        for v in [st.station_m, st.time_s, st.head_speed_m_s, st.envelope_m_s] {
            eat(v.to_bits());
        }
        for byte in st.binding.limit_name().bytes() {
            eat(u64::from(byte));
        }
        eat(st.binding.handle() as u64);
    }
    println!(
        "profile digest {digest:016x} over {} stations",
        plan.stations.len()
    );
    // `TEMPO_DUMP=FILE`: every station's place, time and head speed, to compare two builds
    // that do not plan bit for bit alike.
    if let Some(path) = std::env::var_os("TEMPO_DUMP") {
        let rows: String = plan
            .stations
            .iter()
            .map(|st| {
                format!(
                    "{:e} {:e} {:e}\n",
                    st.station_m, st.time_s, st.head_speed_m_s
                )
            })
            .collect();
        std::fs::write(path, rows).expect("the dump is written");
    }
}
