//! A cap on the head's own speed that steps along the route: speed vₖ on the k-th stretch
//! between consecutive bounds. The sectioned plan is the reachability plan under such a cap
//! (see `sections`). A bound is a station of the plan's grid, and at a bound the two stretches
//! meet: the interval ending there is capped by the stretch before, the interval starting
//! there by the stretch after, so the head passes the bound at the lower of the two speeds.

/// Head speeds held on consecutive stretches of the route.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct HeadSteps {
    /// The stretches' bounds, increasing: one more than `speeds_m_s`.
    pub(super) bounds_m: Vec<f64>,
    /// The cap on each stretch, m/s.
    pub(super) speeds_m_s: Vec<f64>,
}

impl HeadSteps {
    /// The stretches from `bounds_m` (increasing, at least two) at `speeds_m_s` (one fewer).
    pub(super) fn new(bounds_m: Vec<f64>, speeds_m_s: Vec<f64>) -> Self {
        debug_assert_eq!(bounds_m.len(), speeds_m_s.len() + 1);
        debug_assert!(bounds_m.windows(2).all(|w| w[0] < w[1]));
        Self {
            bounds_m,
            speeds_m_s,
        }
    }

    /// The cap just before and just after station `sigma`, m/s: the same but at an inner
    /// bound. Outside the bounds, the first or the last stretch's.
    pub(super) fn around(&self, sigma: f64) -> [f64; 2] {
        let inner = &self.bounds_m[1..self.bounds_m.len() - 1];
        // The stretch that holds σ when σ is not a bound: how many inner bounds are ≤ σ.
        let k = inner.partition_point(|&b| b <= sigma);
        if k > 0 && inner[k - 1] == sigma {
            [self.speeds_m_s[k - 1], self.speeds_m_s[k]]
        } else {
            [self.speeds_m_s[k]; 2]
        }
    }

    /// The inner bounds, where one stretch gives way to the next.
    pub(super) fn inner_bounds(&self) -> &[f64] {
        &self.bounds_m[1..self.bounds_m.len() - 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bound_has_the_cap_of_each_side() {
        let steps = HeadSteps::new(vec![0.0, 10.0, 25.0, 40.0], vec![1.0, 1.5, 1.2]);
        assert_eq!(steps.around(-1.0), [1.0, 1.0]);
        assert_eq!(steps.around(0.0), [1.0, 1.0]);
        assert_eq!(steps.around(9.999), [1.0, 1.0]);
        assert_eq!(steps.around(10.0), [1.0, 1.5]);
        assert_eq!(steps.around(10.001), [1.5, 1.5]);
        assert_eq!(steps.around(25.0), [1.5, 1.2]);
        assert_eq!(steps.around(40.0), [1.2, 1.2]);
        assert_eq!(steps.around(41.0), [1.2, 1.2]);
        assert_eq!(steps.inner_bounds(), &[10.0, 25.0]);
    }
}
