//! Question 1: every handle's position and speed along the coil-in spiral, from t = 0 every
//! `coil.step_s` to `coil.duration_s`, with the paper's summary of seven handles at six times.

use dragon_core::{CoilIn, Dragon, StateTable, coil_table};
use dragon_io::Config;
use serde::{Serialize, Serializer};

use crate::problem::Problem;
use crate::question::{Progress, Question};
use crate::report::{Form, Report};
use crate::summary::{SummaryHandle, spread_columns, summary, summary_table};

/// Times the summary shows, spread evenly over the table.
const SUMMARY_TIMES: usize = 6;

/// Question 1.
#[derive(Clone, Copy, Debug, Default)]
pub struct CoilQuestion;

/// Question 1's answer: the whole table.
#[derive(Clone, Debug)]
pub struct CoilAnswer {
    /// The coil-in that was followed.
    pub setup: CoilIn,
    /// Every handle at every time of the table.
    pub table: StateTable,
    /// The table's columns the summary shows.
    pub columns: Vec<usize>,
}

impl Question for CoilQuestion {
    type Answer = CoilAnswer;
    const NAME: &'static str = "coil";

    fn solve(&self, config: &Config, _: &dyn Progress) -> Result<CoilAnswer, Problem> {
        let setup = config.coil_in()?;
        let table = coil_table(&setup, config.coil.duration_s, config.coil.step_s)?;
        // Its workbook takes far more memory than the table itself: refused as `dragon coil`
        // refuses it, once the table is known to exist.
        config.check_coil_table_memory()?;
        let columns = spread_columns(table.times_s.len(), SUMMARY_TIMES);
        Ok(CoilAnswer {
            setup,
            table,
            columns,
        })
    }
}

impl CoilAnswer {
    /// The dragon that coils.
    pub fn dragon(&self) -> &Dragon {
        &self.setup.dragon
    }

    /// The official workbook `result1.xlsx`.
    pub fn workbook(&self) -> Result<Vec<u8>, Problem> {
        dragon_io::xlsx::state_table_workbook(&self.table, self.dragon())
            .map_err(|e| Problem::failure(e.to_string()))
    }
}

#[derive(Serialize)]
struct CoilDocument {
    question: u8,
    times: usize,
    handles: usize,
    summary: Vec<SummaryHandle>,
}

impl Serialize for CoilAnswer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        CoilDocument {
            question: 1,
            times: self.table.times_s.len(),
            handles: self.dragon().handles(),
            summary: summary(&self.table, self.dragon(), &self.columns),
        }
        .serialize(s)
    }
}

impl Report for CoilAnswer {
    fn title(&self) -> String {
        "Question 1: coiling in".into()
    }

    fn headline(&self) -> String {
        format!(
            "{} handles at {} times",
            self.dragon().handles(),
            self.table.times_s.len()
        )
    }

    fn report(&self, form: Form) -> String {
        let dragon = self.dragon();
        let table = summary_table(
            &self.table,
            dragon,
            &self.columns,
            &dragon.summary_handles(),
            form,
        );
        match form {
            Form::Markdown => table,
            Form::Text => format!(
                "Question 1: {} handles at {} times, pitch {} m, head speed {} m/s\n\n{table}",
                dragon.handles(),
                self.table.times_s.len(),
                self.setup.pitch_m,
                self.setup.head_speed_m_s
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::question::{Quiet, document};

    #[test]
    fn the_contest_coil_has_the_paper_summary() {
        let answer = CoilQuestion.solve(&Config::default(), &Quiet).unwrap();
        let doc = document(&answer).unwrap();
        assert_eq!(doc["times"], 301);
        assert_eq!(doc["handles"], 224);
        assert_eq!(doc["summary"].as_array().unwrap().len(), 7);
        let text = answer.report(Form::Text);
        assert!(text.starts_with("Question 1: 224 handles at 301 times"));
        assert!(answer.report(Form::Markdown).starts_with("| handle |"));
    }
}
