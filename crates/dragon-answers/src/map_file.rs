//! The files of a design map: `map.csv` and its `map.json` sidecar.
//!
//! The CSV is plain: the header is its first line, then one row per point (the axes, the
//! answer, `status`, `reason`), so that any CSV reader takes it as it is. What the rows belong
//! to lives beside it in the sidecar (the same name with `.json`): the answer and the axes,
//! the shard, the counts, and how the file was made (the command, the whole configuration, the
//! version, wall and CPU time). `--merge` and `--resume` read both and refuse parts of another
//! map or of another configuration. A CSV of the earlier layout, whose first line was a
//! `# dragon map z=… x=… y=…` comment, is still read, without a configuration to compare.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::sweep::{Answer, Axis, MapRow, MapSpec, PointOutcome, Status, SweepError};

/// What a map is, in the sidecar: the answer and the axes as on the command line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapDescription {
    /// The answer, `--z`.
    pub answer: String,
    /// The first axis, `KEY=FROM:TO:STEP`.
    pub x: String,
    /// The second axis, if any.
    pub y: Option<String>,
    /// Points in the whole map (all shards).
    pub points: usize,
}

/// How a file of a map was made.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MapRun {
    /// The command line, program first.
    pub command: Vec<String>,
    /// The version of `dragon` that wrote the file.
    pub version: String,
    /// Points computed by this run.
    pub computed: usize,
    /// Points taken over from `--resume` or `--merge`.
    pub resumed: usize,
    /// Wall time of this run, seconds.
    pub elapsed_s: f64,
    /// CPU time of this run's process (every thread, user and system), seconds.
    pub cpu_time_s: f64,
    /// CPU time of every run that contributed rows to the file: this one, the files it
    /// resumed or merged, and theirs. The cost of the map as it stands.
    pub total_cpu_time_s: f64,
}

/// The `map.json` sidecar of a `map.csv`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapSidecar {
    /// What map the rows belong to.
    pub map: MapDescription,
    /// The CSV it describes (a file name beside it).
    pub csv: String,
    /// The CSV's columns.
    pub columns: Vec<String>,
    /// `[K, N]` for the K-th of N shards.
    pub shard: Option<[usize; 2]>,
    /// Rows in the CSV.
    pub rows: usize,
    /// Rows per status (`ok`, `no-answer`, `invalid`, `failed`).
    pub counts: BTreeMap<String, usize>,
    /// The configuration every point starts from (before the axis keys are set), as the
    /// TOML file's tables.
    pub configuration: serde_json::Value,
    /// How the file was made.
    pub run: MapRun,
}

/// The document of a map run (`dragon map --json`): the map, every point with its outcome,
/// the counts, how the run went, the files written and the figure's layout.
#[derive(Clone, Copy, Debug)]
pub struct MapReport<'a> {
    /// The map.
    pub spec: &'a MapSpec,
    /// Its points so far, with their outcomes.
    pub rows: &'a [MapRow],
    /// Points computed by this run.
    pub computed: usize,
    /// Points taken over from `--resume` or `--merge`.
    pub resumed: usize,
    /// Wall time of the run, seconds.
    pub elapsed_s: f64,
    /// Threads the points ran on.
    pub threads: usize,
    /// `(K, N)` for the K-th of N shards.
    pub shard: Option<(usize, usize)>,
    /// The files written.
    pub files: &'a [PathBuf],
    /// The figure's layout (`png_scale`, `panels`), when one was drawn.
    pub figure: Option<&'a serde_json::Value>,
}

#[derive(Serialize)]
struct AxisDocument<'a> {
    key: &'a str,
    from: f64,
    to: f64,
    step: f64,
    values: &'a [f64],
}

impl<'a> From<&'a Axis> for AxisDocument<'a> {
    fn from(a: &'a Axis) -> Self {
        Self {
            key: &a.key,
            from: a.from,
            to: a.to,
            step: a.step,
            values: &a.values,
        }
    }
}

#[derive(Serialize)]
struct PointDocument<'a> {
    x: f64,
    y: Option<f64>,
    value: Option<f64>,
    status: &'static str,
    reason: &'a str,
}

#[derive(Serialize)]
struct MapReportDocument<'a> {
    answer: &'static str,
    x: AxisDocument<'a>,
    y: Option<AxisDocument<'a>>,
    points: Vec<PointDocument<'a>>,
    counts: BTreeMap<String, usize>,
    computed: usize,
    resumed: usize,
    elapsed_s: f64,
    points_per_s: f64,
    threads: usize,
    shard: Option<[usize; 2]>,
    files: &'a [PathBuf],
    figure: Option<&'a serde_json::Value>,
}

impl Serialize for MapReport<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        MapReportDocument {
            answer: self.spec.answer.name(),
            x: (&self.spec.x).into(),
            y: self.spec.y.as_ref().map(Into::into),
            points: self
                .rows
                .iter()
                .map(|p| PointDocument {
                    x: p.x,
                    y: p.y,
                    value: p.outcome.value,
                    status: p.outcome.status.name(),
                    reason: &p.outcome.reason,
                })
                .collect(),
            counts: counts(self.rows),
            computed: self.computed,
            resumed: self.resumed,
            elapsed_s: self.elapsed_s,
            points_per_s: self.computed as f64 / self.elapsed_s.max(1e-9),
            threads: self.threads,
            shard: self.shard.map(|(k, n)| [k, n]),
            files: self.files,
            figure: self.figure,
        }
        .serialize(s)
    }
}

/// A map file read back.
#[derive(Clone, Debug)]
pub struct MapFile {
    /// What map it is.
    pub spec: MapSpec,
    /// Its rows, each matched to its grid point.
    pub rows: Vec<MapRow>,
    /// The sidecar; `None` for a CSV of the earlier layout.
    pub sidecar: Option<MapSidecar>,
}

/// The sidecar's path for a map CSV: the same name with `.json`.
pub fn sidecar_path(csv: &Path) -> PathBuf {
    csv.with_extension("json")
}

/// Rows per status, every status present.
pub fn counts(rows: &[MapRow]) -> BTreeMap<String, usize> {
    let mut c: BTreeMap<String, usize> = Status::ALL
        .iter()
        .map(|s| (s.name().to_string(), 0))
        .collect();
    for r in rows {
        *c.entry(r.outcome.status.name().to_string()).or_default() += 1;
    }
    c
}

impl MapSpec {
    /// The map in one line, `z=… x=… y=…`, for messages.
    pub fn description(&self) -> String {
        let mut s = format!("z={} x={}", self.answer.name(), self.x.spec());
        if let Some(y) = &self.y {
            let _ = write!(s, " y={}", y.spec());
        }
        s
    }

    /// The sidecar's description of this map.
    pub fn describe(&self) -> MapDescription {
        MapDescription {
            answer: self.answer.name().to_string(),
            x: self.x.spec(),
            y: self.y.as_ref().map(Axis::spec),
            points: self.len(),
        }
    }

    /// The map a sidecar describes.
    pub fn from_description(d: &MapDescription) -> Result<Self, SweepError> {
        let spec = Self::new(
            Axis::parse("--x", &d.x)?,
            d.y.as_deref().map(|y| Axis::parse("--y", y)).transpose()?,
            Answer::parse(&d.answer)?,
        )?;
        if spec.len() != d.points {
            return Err(SweepError(format!(
                "map.points: {} points, but its axes give {}",
                d.points,
                spec.len()
            )));
        }
        Ok(spec)
    }

    /// The map of an earlier-layout CSV's first line, `# dragon map z=… x=… y=…`.
    fn from_comment_line(line: &str) -> Result<Self, SweepError> {
        let rest = line.trim().strip_prefix("# dragon map ").ok_or_else(|| {
            SweepError("no map.json beside it, and no \"# dragon map\" first line".into())
        })?;
        let (mut x, mut y, mut z) = (None, None, None);
        for word in rest.split_whitespace() {
            match word.split_once('=') {
                Some(("z", v)) => z = Some(Answer::parse(v)?),
                Some(("x", v)) => x = Some(Axis::parse("--x", v)?),
                Some(("y", v)) => y = Some(Axis::parse("--y", v)?),
                _ => return Err(SweepError(format!("unreadable map description {word:?}"))),
            }
        }
        match (x, z) {
            (Some(x), Some(z)) => Self::new(x, y, z),
            _ => Err(SweepError("the map description lacks x= or z=".into())),
        }
    }

    /// The CSV's columns.
    pub fn columns(&self) -> Vec<String> {
        let mut c = vec![self.x.key.clone()];
        if let Some(y) = &self.y {
            c.push(y.key.clone());
        }
        c.extend([self.answer.name().into(), "status".into(), "reason".into()]);
        c
    }

    /// The CSV header row.
    pub fn header(&self) -> String {
        self.columns().join(",")
    }

    /// The CSV of `rows` (in index order): the header, then one line per row.
    pub fn csv(&self, rows: &[MapRow]) -> String {
        let mut s = self.header();
        s.push('\n');
        use dragon_io::limits::round_trip;
        for r in rows {
            s.push_str(&round_trip(r.x));
            if let Some(y) = r.y {
                let _ = write!(s, ",{}", round_trip(y));
            }
            s.push(',');
            if let Some(v) = r.outcome.value {
                s.push_str(&round_trip(v));
            }
            let _ = writeln!(
                s,
                ",{},{}",
                r.outcome.status.name(),
                dragon_io::csv::csv_field(&r.outcome.reason)
            );
        }
        s
    }

    /// The sidecar of `rows` written as `csv_name`.
    pub fn sidecar(
        &self,
        csv_name: &str,
        rows: &[MapRow],
        shard: Option<(usize, usize)>,
        configuration: serde_json::Value,
        run: MapRun,
    ) -> MapSidecar {
        MapSidecar {
            map: self.describe(),
            csv: csv_name.to_string(),
            columns: self.columns(),
            shard: shard.map(|(k, n)| [k, n]),
            rows: rows.len(),
            counts: counts(rows),
            configuration,
            run,
        }
    }

    /// Read the rows of a map CSV of this map. `origin` names the file in errors. The header
    /// is the first line, or the second after an earlier layout's comment line.
    pub fn read_rows(&self, text: &str, origin: &str) -> Result<Vec<MapRow>, SweepError> {
        let bad = |line: usize, why: &str| SweepError(format!("{origin} line {line}: {why}"));
        let mut lines = text.lines().enumerate().peekable();
        if lines
            .peek()
            .is_some_and(|(_, l)| l.starts_with("# dragon map "))
        {
            lines.next();
        }
        let header = self.header();
        match lines.next() {
            Some((_, l)) if l.trim() == header => {}
            other => {
                let n = other.map_or(1, |(n, _)| n + 1);
                return Err(bad(n, &format!("expected the header {header:?}")));
            }
        }
        let mut index_of = std::collections::HashMap::new();
        for i in 0..self.len() {
            let (x, y) = self.point(i);
            index_of.insert((x.to_bits(), y.map(f64::to_bits)), i);
        }
        let axes = 1 + usize::from(self.y.is_some());
        let mut rows = Vec::new();
        for (n, line) in lines {
            let n = n + 1;
            if line.trim().is_empty() {
                continue;
            }
            let fields = split_csv(line).ok_or_else(|| bad(n, "unbalanced quotes"))?;
            if fields.len() != axes + 3 {
                return Err(bad(n, &format!("expected {} fields", axes + 3)));
            }
            // A map's values and axes are finite: NaN or inf in a row was not written by a
            // map, and would come back as `null` with status ok.
            let num = |s: &str| {
                s.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| bad(n, &format!("{s:?} is not a finite number")))
            };
            let x = num(&fields[0])?;
            let y = if axes == 2 {
                Some(num(&fields[1])?)
            } else {
                None
            };
            let index = *index_of
                .get(&(x.to_bits(), y.map(f64::to_bits)))
                .ok_or_else(|| bad(n, "this point is not on the map's grid"))?;
            let value = match fields[axes].as_str() {
                "" => None,
                s => Some(num(s)?),
            };
            let status = Status::parse(&fields[axes + 1])
                .ok_or_else(|| bad(n, &format!("unknown status {:?}", fields[axes + 1])))?;
            rows.push(MapRow {
                index,
                x,
                y,
                outcome: PointOutcome {
                    value,
                    status,
                    reason: fields[axes + 2].clone(),
                },
            });
        }
        Ok(rows)
    }
}

/// Read a map CSV and its sidecar (or, without one, an earlier-layout CSV's comment line).
pub fn read_map(csv: &Path) -> Result<MapFile, SweepError> {
    let origin = csv.display().to_string();
    use dragon_io::limits::{MAX_MAP_CSV_BYTES, MAX_MAP_SIDECAR_BYTES};
    use dragon_io::{ReadError, read_text_capped};
    let text = read_text_capped(csv, MAX_MAP_CSV_BYTES)
        .map_err(|e| SweepError(format!("cannot read {origin}: {e}")))?;
    let json_path = sidecar_path(csv);
    let (spec, sidecar) = match read_text_capped(&json_path, MAX_MAP_SIDECAR_BYTES) {
        Ok(json) => {
            let at = json_path.display();
            let sidecar: MapSidecar = serde_json::from_str(&json)
                .map_err(|e| SweepError(format!("{at}: not a map sidecar: {e}")))?;
            let spec = MapSpec::from_description(&sidecar.map)
                .map_err(|e| SweepError(format!("{at}: {e}")))?;
            (spec, Some(sidecar))
        }
        Err(ReadError::Io(e)) if e.kind() == std::io::ErrorKind::NotFound => {
            let spec = MapSpec::from_comment_line(text.lines().next().unwrap_or(""))
                .map_err(|e| SweepError(format!("{origin}: {e}")))?;
            (spec, None)
        }
        Err(e) => {
            return Err(SweepError(format!(
                "cannot read {}: {e}",
                json_path.display()
            )));
        }
    };
    let rows = spec.read_rows(&text, &origin)?;
    Ok(MapFile {
        spec,
        rows,
        sidecar,
    })
}

/// The first dotted key at which two configurations differ, `None` when they are equal.
pub fn first_difference(a: &serde_json::Value, b: &serde_json::Value) -> Option<String> {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
            keys.into_iter().find_map(|k| {
                let (u, v) = (
                    x.get(k).unwrap_or(&Value::Null),
                    y.get(k).unwrap_or(&Value::Null),
                );
                first_difference(u, v).map(|rest| {
                    if rest.is_empty() {
                        k.clone()
                    } else if rest.starts_with('[') {
                        format!("{k}{rest}")
                    } else {
                        format!("{k}.{rest}")
                    }
                })
            })
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => {
            x.iter().zip(y).enumerate().find_map(|(i, (u, v))| {
                first_difference(u, v).map(|rest| match rest.as_str() {
                    "" => format!("[{}]", i + 1),
                    r if r.starts_with('[') => format!("[{}]{r}", i + 1),
                    r => format!("[{}].{r}", i + 1),
                })
            })
        }
        _ => (a != b).then(String::new),
    }
}

/// Split one CSV line into fields, undoing [`dragon_io::csv::csv_field`]; `None` on unbalanced quotes.
fn split_csv(line: &str) -> Option<Vec<String>> {
    let mut fields = vec![String::new()];
    let mut chars = line.chars().peekable();
    let mut quoted = false;
    while let Some(c) = chars.next() {
        let field = fields.last_mut()?;
        match (c, quoted) {
            ('"', false) if field.is_empty() => quoted = true,
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            ('"', true) => quoted = false,
            (',', false) => fields.push(String::new()),
            (c, _) => field.push(c),
        }
    }
    (!quoted).then_some(fields)
}

#[cfg(test)]
mod tests {
    use super::*;
    use dragon_io::Config;

    fn spec() -> MapSpec {
        MapSpec::new(
            Axis::parse("--x", "turn.ratio=1:2:0.5").unwrap(),
            Some(Axis::parse("--y", "turn.radius_m=4:4.5:0.5").unwrap()),
            Answer::TurnLength,
        )
        .unwrap()
    }

    #[test]
    fn csv_opens_with_its_header_and_round_trips() {
        let spec = spec();
        let mut rows: Vec<MapRow> = (0..spec.len())
            .map(|i| spec.evaluate(&Config::default(), i))
            .collect();
        rows[1].outcome = PointOutcome::none(Status::NoAnswer, "a, \"quoted\" reason");
        let text = spec.csv(&rows);
        assert_eq!(
            text.lines().next(),
            Some("turn.ratio,turn.radius_m,turn.length_m,status,reason")
        );
        assert_eq!(spec.read_rows(&text, "test").unwrap(), rows);
    }

    #[test]
    fn sidecar_describes_the_map_it_came_from() {
        let spec = spec();
        let back = MapSpec::from_description(&spec.describe()).unwrap();
        assert_eq!(back, spec);
        let mut d = spec.describe();
        d.points += 1;
        assert!(MapSpec::from_description(&d).is_err());
    }

    #[test]
    fn an_earlier_layout_csv_is_still_read() {
        let spec = spec();
        let rows: Vec<MapRow> = (0..spec.len())
            .map(|i| spec.evaluate(&Config::default(), i))
            .collect();
        let old = format!("# dragon map {}\n{}", spec.description(), spec.csv(&rows));
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("map.csv");
        std::fs::write(&path, old).unwrap();
        let file = read_map(&path).unwrap();
        assert_eq!(file.spec, spec);
        assert_eq!(file.rows, rows);
        assert!(file.sidecar.is_none());
    }

    #[test]
    fn first_difference_names_the_dotted_key() {
        let a =
            serde_json::json!({"dragon": {"width_m": 0.3}, "route": {"segment": [{"ratio": 2}]}});
        let mut b = a.clone();
        assert_eq!(first_difference(&a, &b), None);
        b["route"]["segment"][0]["ratio"] = 3.into();
        assert_eq!(
            first_difference(&a, &b).as_deref(),
            Some("route.segment[1].ratio")
        );
        b["dragon"]["width_m"] = 0.35.into();
        assert_eq!(first_difference(&a, &b).as_deref(), Some("dragon.width_m"));
    }
}
