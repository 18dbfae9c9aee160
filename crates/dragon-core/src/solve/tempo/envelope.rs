//! The constraint lines of an end pruned to their envelopes: of the hundreds of lines an end
//! has (two a handle), only those that are the least upper line or the greatest lower one
//! somewhere over the x its speed cap leaves. The passes evaluate only those.

use super::constraints::Line;

/// Keep only the lines on the lower envelope (`max = false`: α ≤ min of lines) or upper
/// envelope (`max = true`: α ≥ max of lines) over x ∈ [0, reach], in the order they take
/// over as x grows.
///
/// The envelope is walked from x = 0: from each line on it, the next is the line of smaller
/// slope that passes below it first. An envelope has a few lines among hundreds, so the walk
/// is a few sweeps, cheaper than sorting the lines by slope for a hull (1.6 times fewer
/// instructions on the contest route's envelopes).
pub(super) fn envelope(mut lines: Vec<Line>, reach: f64, max: bool) -> Vec<Line> {
    if lines.len() <= 1 {
        lines.shrink_to_fit();
        return lines;
    }
    let reach = if reach.is_finite() { reach } else { 1e12 };
    // Work on a min-envelope; negate for a max.
    let sign = if max { -1.0 } else { 1.0 };
    for l in &mut lines {
        l.alpha *= sign;
        l.beta *= sign;
    }
    // A line on the envelope touches it at some x* and so is, at one end at least, no higher
    // than the envelope's largest value, which no line's larger end value can exceed.
    let ceiling = lines
        .iter()
        .map(|l| l.alpha.max(l.at(reach)))
        .fold(f64::INFINITY, f64::min);
    lines.retain(|l| l.alpha.min(l.at(reach)) <= ceiling);
    // Of two lines through one point, the one of smaller slope is the lower after it; of two
    // equal ones, +0 before −0 and then the first, as a sort by slope would leave them.
    let lower_after = |l: &Line, than: &Line| {
        l.beta < than.beta || (l.beta == than.beta && l.beta.total_cmp(&than.beta).is_gt())
    };
    // The least line at x = 0.
    let first = (1..lines.len()).fold(0, |best, j| {
        let (l, b) = (&lines[j], &lines[best]);
        if l.alpha < b.alpha || (l.alpha == b.alpha && lower_after(l, b)) {
            j
        } else {
            best
        }
    });
    let mut hull = vec![lines[first]];
    let mut current = first;
    loop {
        let c = lines[current];
        // The line of smaller slope that passes below `c` first, before the reach; of lines
        // passing there together, the one lower after it (the others meet the envelope at a
        // point only).
        let mut next: Option<(usize, f64)> = None;
        for (j, l) in lines.iter().enumerate() {
            if l.beta >= c.beta {
                continue;
            }
            let cross = (l.alpha - c.alpha) / (c.beta - l.beta);
            let better = match next {
                None => cross < reach,
                Some((n, at)) => cross < at || (cross == at && lower_after(l, &lines[n])),
            };
            if better {
                next = Some((j, cross));
            }
        }
        // Each step takes a smaller slope, so the walk ends.
        let Some((j, _)) = next else { break };
        hull.push(lines[j]);
        current = j;
    }
    for l in &mut hull {
        l.alpha *= sign;
        l.beta *= sign;
    }
    // Every interval keeps its envelopes for the whole plan: hold only the lines.
    hull.shrink_to_fit();
    hull
}

#[cfg(test)]
mod tests {
    use super::super::constraints::EndLimits;
    use super::*;

    #[test]
    fn envelope_keeps_only_the_lines_that_bind() {
        let lines = vec![
            Line {
                alpha: 1.0,
                beta: 0.0,
                handle: 0,
            },
            Line {
                alpha: 3.0,
                beta: -1.0,
                handle: 1,
            },
            // Above the others everywhere on [0, 10].
            Line {
                alpha: 5.0,
                beta: 0.1,
                handle: 2,
            },
            Line {
                alpha: 10.0,
                beta: -2.0,
                handle: 3,
            },
        ];
        let kept = envelope(lines.clone(), 10.0, false);
        let names: Vec<u32> = kept.iter().map(|l| l.handle).collect();
        assert_eq!(names, vec![0, 1, 3]);
        for x in [0.0, 1.0, 2.5, 4.0, 7.0, 10.0] {
            let full = lines.iter().map(|l| l.at(x)).fold(f64::INFINITY, f64::min);
            let end = EndLimits {
                upper: kept.clone(),
                ..EndLimits::default()
            };
            assert_eq!(end.upper_at(x, 1.0).0, full, "at x = {x}");
        }
        let kept = envelope(lines.clone(), 10.0, true);
        for x in [0.0, 1.0, 2.5, 4.0, 7.0, 10.0] {
            let full = lines
                .iter()
                .map(|l| l.at(x))
                .fold(f64::NEG_INFINITY, f64::max);
            let end = EndLimits {
                lower: kept.clone(),
                ..EndLimits::default()
            };
            assert_eq!(end.lower_at(x, 1.0).0, full, "at x = {x}");
        }
    }

    /// The envelope as the hull of the lines sorted by slope, an independent reference to
    /// hold the walk to, on every line.
    fn sorted_hull(lines: Vec<Line>, reach: f64, max: bool) -> Vec<Line> {
        let reach = if reach.is_finite() { reach } else { 1e12 };
        // A min-envelope of the lines, negated for a max.
        let sign = if max { -1.0 } else { 1.0 };
        let mut lines: Vec<Line> = lines
            .into_iter()
            .map(|l| Line {
                alpha: sign * l.alpha,
                beta: sign * l.beta,
                ..l
            })
            .collect();
        // Over increasing x the minimal line's slope falls: sort by slope, steepest first.
        lines.sort_by(|a, b| b.beta.total_cmp(&a.beta).then(a.alpha.total_cmp(&b.alpha)));
        lines.dedup_by(|next, kept| next.beta == kept.beta);
        let cross = |a: &Line, b: &Line| (b.alpha - a.alpha) / (a.beta - b.beta);
        let mut hull: Vec<Line> = Vec::with_capacity(lines.len());
        for l in lines {
            while let Some(last) = hull.last() {
                // The newcomer (smaller slope) is below `last` from x = cross onwards.
                let x = cross(last, &l);
                if x <= 0.0 {
                    hull.pop();
                    continue;
                }
                if hull.len() >= 2 && x <= cross(&hull[hull.len() - 2], last) {
                    hull.pop();
                    continue;
                }
                break;
            }
            if hull.is_empty() || cross(hull.last().expect("non-empty"), &l) < reach {
                hull.push(l);
            }
        }
        hull.into_iter()
            .map(|l| Line {
                alpha: sign * l.alpha,
                beta: sign * l.beta,
                ..l
            })
            .collect()
    }

    /// The walked envelope is the sorted hull's, line for line, on spread-out lines, on a
    /// crowd of nearly equal ones (the whole dragon on one coil) and on exact repeats (a
    /// straight, where every handle has the same ratio).
    #[test]
    fn the_walked_envelope_is_the_sorted_hull() {
        let mut uniform = crate::testutil::uniform(0x2545_f491_4f6c_dd1d_u64);
        for trial in 0..400 {
            let spread = [1.0, 1e-3, 1e-7, 0.0][trial % 4];
            let count = [2, 3, 7, 224][trial / 4 % 4];
            let lines: Vec<Line> = (0..count)
                .map(|i| {
                    let repeat = trial % 8 >= 4 && i % 3 == 1;
                    let (a, b) = if repeat {
                        (0.5, 0.0)
                    } else {
                        (0.5 * (1.0 + spread * uniform()), spread * (uniform() - 0.5))
                    };
                    Line {
                        alpha: a,
                        beta: b,
                        handle: i,
                    }
                })
                .collect();
            for max in [false, true] {
                for reach in [0.5, 8.0, f64::INFINITY] {
                    assert_eq!(
                        envelope(lines.clone(), reach, max),
                        sorted_hull(lines.clone(), reach, max),
                        "trial {trial}, reach {reach}, max {max}"
                    );
                }
            }
        }
    }
}
