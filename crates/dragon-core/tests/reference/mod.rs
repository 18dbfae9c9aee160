//! The brute-force reference of the contact search and the comparison with it, shared by
//! the tests in contact_truth.rs, the fuzz target's body (fuzz/body/contact_truth.rs) and its
//! stable property test (contact_truth_fuzz.rs). The motion is sampled densely, every
//! non-neighbouring pair tested for overlap by its own separating-axis test, and each change
//! of "some pair overlaps" refined by bisection. Not a test binary of its own: a directory
//! under tests/ is only compiled where a test says `mod reference;`.
#![allow(dead_code)] // Each includer uses its own part.

use dragon_core::{
    ContactError, ContactOptions, ContactWindow, DVec2, Dragon, Formation, Motion, Rect,
    RouteDescription, SegmentShape, TurnSense, contact_windows,
    solve::perform::{Performance, head_sigma_with_handle_at},
};

// ---------------------------------------------------------------------------------------
// The reference

/// How deep two rectangles overlap, from their corners alone: the smallest overlap of their
/// projections on the four edge normals (positive when they overlap).
pub fn overlap_depth_m(a: &Rect, b: &Rect) -> f64 {
    let (ca, cb) = (a.corners(), b.corners());
    let mut depth = f64::INFINITY;
    for n in [a.axis, a.axis.perp(), b.axis, b.axis.perp()] {
        let span = |c: &[DVec2; 4]| {
            c.iter()
                .map(|p| p.dot(n))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                    (lo.min(x), hi.max(x))
                })
        };
        let ((a0, a1), (b0, b1)) = (span(&ca), span(&cb));
        depth = depth.min(a1.min(b1) - a0.max(b0));
    }
    depth
}

/// Samples a motion for the reference.
pub struct Reference<'a> {
    motion: &'a Motion,
    formation: Formation,
    rects: Vec<Rect>,
    order: Vec<usize>,
}

impl<'a> Reference<'a> {
    pub fn new(motion: &'a Motion) -> Self {
        Self {
            motion,
            formation: Formation::new(&motion.dragon),
            rects: Vec::new(),
            order: Vec::new(),
        }
    }

    /// The deepest overlap of any non-neighbouring pair at `t` (negative: all apart, but
    /// only meaningful as a sign), or `None` where the dragon cannot be placed.
    pub fn deepest_m(&mut self, t: f64) -> Option<f64> {
        self.motion.place(&mut self.formation, t).ok()?;
        let d = &self.motion.dragon;
        self.rects.clear();
        self.rects
            .extend((0..d.benches()).map(|k| self.formation.outline(d, k)));
        // Sort and sweep on the centres' x: a pair further apart in x than the two
        // circumradii cannot overlap.
        let reach = |r: &Rect| r.half_length_m.hypot(r.half_width_m);
        let widest = self.rects.iter().map(reach).fold(0.0, f64::max);
        self.order.clear();
        self.order.extend(0..self.rects.len());
        let rects = &self.rects;
        self.order
            .sort_by(|&a, &b| rects[a].centre.x.total_cmp(&rects[b].centre.x));
        let mut deepest = f64::NEG_INFINITY;
        for (k, &i) in self.order.iter().enumerate() {
            for &j in &self.order[k + 1..] {
                let (a, b) = (&rects[i], &rects[j]);
                if b.centre.x - a.centre.x > 2.0 * widest {
                    break;
                }
                if i.abs_diff(j) < 2 || (a.centre - b.centre).length() > reach(a) + reach(b) {
                    continue;
                }
                deepest = deepest.max(overlap_depth_m(a, b));
            }
        }
        Some(deepest)
    }

    pub fn overlapping(&mut self, t: f64) -> bool {
        self.deepest_m(t).is_some_and(|d| d > 0.0)
    }

    /// Where "some pair overlaps" changes between `lo` (state `was`) and `hi`, by bisection.
    pub fn change(&mut self, mut lo: f64, mut hi: f64, was: bool) -> f64 {
        while hi - lo > 1e-11 * (1.0 + hi.abs()) {
            let mid = 0.5 * (lo + hi);
            if self.overlapping(mid) == was {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// The overlap windows seen at `step_s` over `[t0, t1]`, refined, and the sample times
    /// that overlap.
    pub fn windows(&mut self, t0: f64, t1: f64, step_s: f64) -> (Vec<(f64, f64)>, Vec<f64>) {
        let n = ((t1 - t0) / step_s).ceil() as usize;
        let mut windows: Vec<(f64, f64)> = Vec::new();
        let mut hits = Vec::new();
        let mut last = (t0, self.overlapping(t0));
        if last.1 {
            windows.push((t0, t1));
            hits.push(t0);
        }
        for k in 1..=n {
            let t = (t0 + k as f64 * step_s).min(t1);
            let now = self.overlapping(t);
            if now {
                hits.push(t);
            }
            if now != last.1 {
                let at = self.change(last.0, t, last.1);
                if now {
                    windows.push((at, t1));
                } else if let Some(w) = windows.last_mut() {
                    w.1 = at;
                }
            }
            last = (t, now);
        }
        (windows, hits)
    }
}

// ---------------------------------------------------------------------------------------
// The comparison

/// A case: a route, a dragon, a head speed and the span.
pub struct Case {
    pub name: String,
    pub motion: Motion,
    pub t0: f64,
    pub t1: f64,
}

impl Case {
    pub fn new(
        name: &str,
        desc: RouteDescription,
        benches: usize,
        speed: f64,
        from_s: Option<f64>,
    ) -> Option<Self> {
        let route = desc.build().ok()?;
        let dragon = Dragon::new(benches, 3.41, 2.20, 0.30, 0.275).ok()?;
        let p = Performance {
            route: route.clone(),
            dragon,
            head_speed_m_s: speed,
            clock_segment: 0,
            max_handle_speed_m_s: 2.0,
            span_s: None,
        };
        let (mut t0, mut t1) = p.span_s().ok()?;
        if let Some(f) = from_s {
            t0 = f;
        }
        let tail = dragon.handles() - 1;
        if head_sigma_with_handle_at(&route, &dragon, tail, route.sigma_end_m()).is_none() {
            t1 = t1.min(t0 + 60.0);
        }
        // Long spans of long dragons cost the reference n² per sample: keep them short.
        let cap = if benches > 60 { 15.0 } else { 90.0 };
        t1 = t1.min(t0 + cap * speed.max(1.0));
        (t1 > t0).then(|| Self {
            name: name.to_string(),
            motion: p.motion(),
            t0,
            t1,
        })
    }
}

/// What the search says of a case, up to where it can certify.
pub fn search(case: &Case) -> (Vec<ContactWindow>, f64) {
    let opts = ContactOptions::default();
    match contact_windows(&case.motion, case.t0, case.t1, &opts) {
        Ok(w) => (w, case.t1),
        Err(ContactError::Unfollowable { time_s, .. }) => {
            let until = time_s - 1e-6;
            if until <= case.t0 {
                return (Vec::new(), case.t0);
            }
            let w = contact_windows(&case.motion, case.t0, until, &opts)
                .unwrap_or_else(|e| panic!("{}: {e}", case.name));
            (w, until)
        }
        // A dragon that cannot stand on the route is bad input, not a contact question.
        Err(ContactError::Place(_)) => (Vec::new(), case.t0),
        Err(e) => panic!("{}: {e}", case.name),
    }
}

/// Reference windows separated by less than the search's merge gap are one window.
pub fn merged(windows: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for w in windows {
        match out.last_mut() {
            Some(last) if w.0 <= last.1 + dragon_core::MERGE_GAP_S => last.1 = w.1,
            _ => out.push(w),
        }
    }
    out
}

/// Compare the search with the reference on one case; returns the reference's windows.
pub fn compare(case: &Case, tol_s: f64) -> Vec<(f64, f64)> {
    let clock = std::time::Instant::now();
    let (found, until) = search(case);
    let searched = clock.elapsed();
    if until <= case.t0 {
        return Vec::new();
    }
    let v = case.motion.head_speed_m_s;
    let step = (0.05 / v).min((until - case.t0) / 50.0);
    let mut reference = Reference::new(&case.motion);
    let (windows, hits) = reference.windows(case.t0, until, step);
    let windows = merged(windows);
    if std::env::var_os("CONTACT_TRUTH_TIMES").is_some() {
        eprintln!(
            "{:>8.1} ms search {:>8.1} ms reference, {} windows, {:.1} s: {}",
            searched.as_secs_f64() * 1e3,
            (clock.elapsed() - searched).as_secs_f64() * 1e3,
            found.len(),
            until - case.t0,
            &case.name[..60.min(case.name.len())]
        );
    }
    let name = &case.name;
    let show = |found: &[ContactWindow]| {
        found
            .iter()
            .map(|w| format!("[{:.9}, {:.9}]", w.contact.time_s, w.to_s))
            .collect::<Vec<_>>()
            .join(" ")
    };
    // Every overlap the reference saw lies in a reported window.
    for &t in &hits {
        assert!(
            found
                .iter()
                .any(|w| w.contact.time_s - tol_s <= t && t <= w.to_s + tol_s),
            "{name}: overlap at t = {t} outside every reported window: {}; reference {windows:?}",
            show(&found)
        );
    }
    // Every reported window holds an overlap (or a touch, for one of no length).
    for w in &found {
        let mid = 0.5 * (w.contact.time_s + w.to_s);
        let depth = reference.deepest_m(mid).unwrap();
        assert!(
            depth > -1e-9,
            "{name}: window [{}, {}] has no overlap at its middle ({depth} m)",
            w.contact.time_s,
            w.to_s
        );
    }
    // The windows the reference resolved open and close where the search says.
    for &(open, close) in &windows {
        if close - open < 2.0 * step {
            continue;
        }
        let w = found
            .iter()
            .find(|w| w.contact.time_s <= close && open <= w.to_s)
            .unwrap_or_else(|| panic!("{name}: no window for [{open}, {close}]"));
        assert!(
            (w.contact.time_s - open).abs() <= tol_s,
            "{name}: opens at {} against the reference's {open}",
            w.contact.time_s
        );
        assert!(
            (w.to_s - close).abs() <= tol_s,
            "{name}: closes at {} against the reference's {close}",
            w.to_s
        );
    }
    windows
}

// ---------------------------------------------------------------------------------------
// Route shorthands

pub fn line(length_m: f64) -> SegmentShape {
    SegmentShape::Line { length_m }
}

pub fn arc(radius_m: f64, angle_deg: f64, turn: TurnSense) -> SegmentShape {
    SegmentShape::Arc {
        radius_m,
        angle_deg,
        turn,
    }
}

pub fn from(start: (f64, f64), heading_deg: f64, segments: Vec<SegmentShape>) -> RouteDescription {
    RouteDescription {
        start_m: DVec2::new(start.0, start.1),
        heading_deg,
        segments,
    }
}
