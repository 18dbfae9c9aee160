//! The least of any run of a fixed list of numbers, in constant time after an n log n
//! table (a sparse table): what the choice of sections asks of the ceiling and of the last
//! level's times at every candidate stretch.

/// Least values over runs of a list.
#[derive(Clone, Debug)]
pub(super) struct RangeMin {
    /// `levels[k][i]`: the least of the 2ᵏ values from i on.
    levels: Vec<Vec<f64>>,
}

impl RangeMin {
    /// The table of `values`.
    pub(super) fn new(values: &[f64]) -> Self {
        let mut levels = vec![values.to_vec()];
        let mut width = 1;
        while 2 * width <= values.len() {
            let last = levels.last().expect("one level at least");
            let next: Vec<f64> = (0..=values.len() - 2 * width)
                .map(|i| last[i].min(last[i + width]))
                .collect();
            levels.push(next);
            width *= 2;
        }
        Self { levels }
    }

    /// The least value with index in `from..to` (not empty).
    #[inline]
    pub(super) fn least(&self, from: usize, to: usize) -> f64 {
        debug_assert!(from < to, "an empty run has no least value");
        let k = (usize::BITS - 1 - (to - from).leading_zeros()) as usize;
        let level = &self.levels[k];
        level[from].min(level[to - (1 << k)])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_run_has_its_least_value() {
        let values: Vec<f64> = (0..37)
            .map(|i| ((i * 7919) % 23) as f64 - 0.5 * i as f64)
            .collect();
        let table = RangeMin::new(&values);
        for from in 0..values.len() {
            for to in from + 1..=values.len() {
                let direct = values[from..to]
                    .iter()
                    .copied()
                    .fold(f64::INFINITY, f64::min);
                assert_eq!(table.least(from, to), direct, "{from}..{to}");
            }
        }
        assert_eq!(RangeMin::new(&[3.0]).least(0, 1), 3.0);
    }
}
