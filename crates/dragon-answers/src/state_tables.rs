//! Every handle's state over a span of time, as a table: question 1's coil-in, question 4's
//! turnaround and the whole performance on the route in force (`dragon perform --table`).
//! Each is bounded here, once, by the limits the command line has always applied, so that
//! Python's tables and the explorer's workbooks are refused where `dragon` refuses them.

use dragon_core::solve::perform::Performance;
use dragon_core::solve::turnaround::turn_table;
use dragon_core::{Dragon, StateTable, time_grid};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::perform::perform_problem;
use crate::problem::Problem;
use crate::question::{Progress, Question};

/// Question 4's table, from `turn.from_s` to `turn.to_s` every `turn.step_s`, refused before
/// any handle is placed when its workbook would not fit in memory (naming `turn.step_s`).
pub fn turn_state_table(config: &Config) -> Result<StateTable, Problem> {
    config.check_turn_table_memory()?;
    let t = &config.turn;
    Ok(turn_table(
        &config.turnaround()?,
        t.from_s,
        t.to_s,
        t.step_s,
    )?)
}

/// The times of the route table (`dragon perform --table`): the span analysed, every
/// `route.step_s`, refused past what a result workbook holds (naming `route.step_s`) before
/// any long work.
pub fn route_table_times(config: &Config) -> Result<(Performance, Vec<f64>), Problem> {
    let p = config.performance()?;
    let step = config.route_config().step_s;
    let (from, to) = p.span_s().map_err(perform_problem)?;
    dragon_io::config::table_columns("route.step_s", from, to, step, p.dragon.handles() as f64)?;
    Ok((p, time_grid(from, to, step)))
}

/// Every handle of `p` at `times`: the route table.
pub fn route_state_table(p: &Performance, times: &[f64]) -> Result<StateTable, Problem> {
    StateTable::compute(&p.motion(), times).map_err(|e| Problem::bad_input("route", e.to_string()))
}

/// The route table of the configuration: every handle over the span `dragon perform`
/// analyses (`route.from_s` … `route.to_s`, by default from the head at the route's start
/// until the tail's rear handle reaches its end), every `route.step_s`.
#[derive(Clone, Copy, Debug, Default)]
pub struct RouteTableQuestion;

/// The route table with the dragon it places.
#[derive(Clone, Debug)]
pub struct RouteTable {
    /// The dragon.
    pub dragon: Dragon,
    /// Every handle at every time.
    pub table: StateTable,
}

impl Question for RouteTableQuestion {
    type Answer = RouteTable;
    const NAME: &'static str = "route-table";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<RouteTable, Problem> {
        let (p, times) = route_table_times(config)?;
        let table = route_state_table(&p, &times)?;
        Ok(RouteTable {
            dragon: p.dragon,
            table,
        })
    }
}

#[derive(Serialize)]
struct TableDocument {
    times: usize,
    handles: usize,
    from_s: Option<f64>,
    to_s: Option<f64>,
}

/// The table's shape: `times`, `handles`, `from_s`, `to_s`.
impl Serialize for RouteTable {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let t = &self.table.times_s;
        TableDocument {
            times: t.len(),
            handles: self.table.handles,
            from_s: t.first().copied(),
            to_s: t.last().copied(),
        }
        .serialize(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::question::{Quiet, document};

    #[test]
    fn the_route_table_is_bounded_as_the_workbook_is() {
        let mut config = Config::default();
        let table = RouteTableQuestion.solve(&config, &Quiet).unwrap();
        let doc = document(&table).unwrap();
        assert_eq!(doc["handles"], 224);
        assert_eq!(
            doc["times"].as_u64().unwrap() as usize,
            table.table.times_s.len()
        );
        // Without a [route] the contest route is tabulated every turn.step_s.
        config.turn.step_s = 1e-3;
        let e = RouteTableQuestion.solve(&config, &Quiet).unwrap_err();
        assert_eq!(e.key.as_deref(), Some("route.step_s"), "{e}");
    }

    #[test]
    fn the_turn_table_is_refused_when_its_workbook_would_not_fit() {
        let mut config = Config::default();
        config.turn.from_s = -500.0;
        config.turn.to_s = 500.0;
        config.turn.step_s = 0.1;
        let e = turn_state_table(&config).unwrap_err();
        assert_eq!(e.key.as_deref(), Some("turn.step_s"), "{e}");
    }
}
