//! What a plan must never hide: the moments the dragon touches itself (contact windows) and
//! where its chain cannot follow the route (a chain jump), each placed on the route as a
//! station so a team can find it between the stakes.
//!
//! A contact is placed where its two benches stand when the window opens: the station of
//! each bench's middle (the mean of its two handles' stations), and the point midway between
//! the two boards' centres, which lies between the boards that touch. A jump is placed at
//! the front handle of the bench that cannot follow.

use dragon_core::solve::perform::PerformReport;
use dragon_core::{DVec2, Motion, PlaceError};

/// A contact window as the plan shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactMark {
    /// When the window opens.
    pub from_s: f64,
    /// When it closes (the span's end if still open then).
    pub to_s: f64,
    /// Still open at the span's end.
    pub open_at_end: bool,
    /// The pair that touches when it opens, 0-based, first < second.
    pub benches: (usize, usize),
    /// Each bench's station when the window opens: metres along the route from its start
    /// (negative on the run-up).
    pub stations_m: (f64, f64),
    /// Each bench's middle on the ground then.
    pub bench_positions_m: (DVec2, DVec2),
    /// Midway between the two boards' centres.
    pub position_m: DVec2,
}

/// A chain jump as the plan shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JumpMark {
    /// When.
    pub time_s: f64,
    /// The handle (0-based) that cannot follow.
    pub handle: usize,
    /// The station of the front handle of its bench.
    pub station_m: f64,
    /// Where that is on the ground.
    pub position_m: DVec2,
}

/// The contact windows and the chain jump of `report`, placed on the route of `motion`.
pub fn hazards(
    motion: &Motion,
    report: &PerformReport,
) -> Result<(Vec<ContactMark>, Vec<JumpMark>), PlaceError> {
    let route = &motion.route;
    let start = route.sigma_start_m();
    let mut contacts = Vec::with_capacity(report.windows.len());
    for w in &report.windows {
        let f = motion.formation_at(w.contact.time_s)?;
        let h = f.handles();
        let (a, b) = w.contact.benches;
        let station = |bench: usize| {
            0.5 * (route.sigma_m(h[bench].at) + route.sigma_m(h[bench + 1].at)) - start
        };
        let middle = |bench: usize| 0.5 * (h[bench].position + h[bench + 1].position);
        let (ca, cb) = (
            f.outline(&motion.dragon, a).centre,
            f.outline(&motion.dragon, b).centre,
        );
        contacts.push(ContactMark {
            from_s: w.contact.time_s,
            to_s: w.to_s,
            open_at_end: w.open_at_end,
            benches: (a, b),
            stations_m: (station(a), station(b)),
            bench_positions_m: (middle(a), middle(b)),
            position_m: 0.5 * (ca + cb),
        });
    }
    let jumps = report
        .chain_jump
        .iter()
        .filter_map(|j| {
            let at = route.locate(j.jump.front_sigma_m)?;
            Some(JumpMark {
                time_s: j.time_s,
                handle: j.handle,
                station_m: j.jump.front_sigma_m - start,
                position_m: route.point(at),
            })
        })
        .collect();
    Ok((contacts, jumps))
}
