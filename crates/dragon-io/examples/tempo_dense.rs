//! scratch
use dragon_core::Formation;
use dragon_core::solve::tempo::{STATION_STEP_M, TempoLimits, plan_tempo};
use dragon_io::config::Config;
fn main() {
    let p = Config::default().performance().unwrap();
    let limits = TempoLimits { max_handle_accel_m_s2: f64::INFINITY, ..TempoLimits::default() };
    let t = plan_tempo(&p, &limits, STATION_STEP_M).unwrap();
    let mut f = Formation::new(&p.dragon);
    let count = (t.time_s / 0.01) as usize;
    let mut worst: Vec<(f64, f64, usize, f64)> = Vec::new();
    for k in 0..=count {
        let (station, v, _) = t.at_time(k as f64 * 0.01);
        f.place(&p.route, &p.dragon, station).unwrap();
        for (i, h) in f.handles().iter().enumerate() {
            let e = h.speed_ratio.abs() * v / 2.0 - 1.0;
            if e > 5e-10 { worst.push((e, station, i, v)); }
        }
    }
    worst.sort_by(|a, b| b.0.total_cmp(&a.0));
    for w in worst.iter().take(30) {
        let s = &t.stations;
        let j = s.partition_point(|x| x.station_m <= w.1) - 1;
        println!("{:.3e} at {:.6} handle {} v {:.9} interval [{:.6}, {:.6}] len {:.5} bind {:?}/{:?} env {:.9} {:.9}", w.0, w.1, w.2, w.3, s[j].station_m, s[j+1].station_m, s[j+1].station_m - s[j].station_m, s[j].binding, s[j+1].binding, s[j].envelope_m_s, s[j+1].envelope_m_s);
    }
    println!("{} above 5e-10", worst.len());
}
