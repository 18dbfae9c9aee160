//! The result workbooks read back with calamine: labels identical to the official templates
//! cell for cell, and values equal to the library's, rounded to 6 decimals.

use std::io::Cursor;
use std::path::PathBuf;

use calamine::{Data, Reader, Xlsx, open_workbook};
use dragon_core::{CoilIn, Dragon, Formation, StateTable, time_grid};
use dragon_io::labels::round6;
use dragon_io::xlsx::{snapshot_workbook, state_table_workbook};

fn template(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/templates")
        .join(name)
}

type Sheets = Vec<(String, calamine::Range<Data>)>;

fn sheets_of_template(name: &str) -> Sheets {
    let mut wb: Xlsx<_> = open_workbook(template(name)).expect("template opens");
    let names = wb.sheet_names().to_vec();
    names
        .into_iter()
        .map(|n| (n.clone(), wb.worksheet_range(&n).expect("sheet reads")))
        .collect()
}

fn sheets_of_bytes(bytes: Vec<u8>) -> Sheets {
    let mut wb = Xlsx::new(Cursor::new(bytes)).expect("produced workbook opens");
    let names = wb.sheet_names().to_vec();
    names
        .into_iter()
        .map(|n| (n.clone(), wb.worksheet_range(&n).expect("sheet reads")))
        .collect()
}

/// Every string cell of the template is in the produced sheet at the same place, and the
/// produced sheet has no string cell the template lacks; A1 is empty in both.
fn assert_same_labels(template: &Sheets, produced: &Sheets) {
    let names = |s: &Sheets| s.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    assert_eq!(names(template), names(produced), "sheet names");
    for ((name, t), (_, p)) in template.iter().zip(produced) {
        let strings = |r: &calamine::Range<Data>| {
            let (r0, c0) = r.start().unwrap_or((0, 0));
            r.cells()
                .filter_map(|(i, j, d)| match d {
                    Data::String(s) => Some(((i as u32 + r0, j as u32 + c0), s.clone())),
                    _ => None,
                })
                .collect::<Vec<_>>()
        };
        let (ts, ps) = (strings(t), strings(p));
        assert!(!ts.is_empty());
        assert_eq!(ts.len(), ps.len(), "{name}: number of labels");
        for (a, b) in ts.iter().zip(&ps) {
            assert_eq!(a, b, "{name}: label at (row, col) {:?}", a.0);
        }
        assert!(
            matches!(p.get_value((0, 0)), None | Some(Data::Empty)),
            "{name}: A1 must be empty"
        );
    }
}

fn number(range: &calamine::Range<Data>, row: u32, col: u32) -> f64 {
    match range.get_value((row, col)) {
        Some(Data::Float(v)) => *v,
        Some(Data::Int(v)) => *v as f64,
        other => panic!("expected a number at ({row}, {col}), found {other:?}"),
    }
}

#[test]
fn result1_matches_the_template_and_the_library() {
    let setup = CoilIn::CONTEST;
    let table = dragon_core::coil_table(&setup, 300.0, 1.0).unwrap();
    let produced = sheets_of_bytes(state_table_workbook(&table, &setup.dragon).unwrap());
    assert_same_labels(&sheets_of_template("result1.xlsx"), &produced);
    let (pos, speed) = (&produced[0].1, &produced[1].1);
    for t in 0..table.times_s.len() {
        for h in 0..table.handles {
            let p = table.position(t, h);
            assert_eq!(number(pos, 1 + 2 * h as u32, 1 + t as u32), round6(p.x));
            assert_eq!(number(pos, 2 + 2 * h as u32, 1 + t as u32), round6(p.y));
            assert_eq!(
                number(speed, 1 + h as u32, 1 + t as u32),
                round6(table.speed_m_s(t, h))
            );
        }
    }
}

#[test]
fn result4_layout_matches_the_template() {
    // The labels depend only on the dragon and the times; any motion fills the values.
    let motion = CoilIn::CONTEST.motion();
    let table = StateTable::compute(&motion, &time_grid(-100.0, 100.0, 1.0)).unwrap();
    let produced = sheets_of_bytes(state_table_workbook(&table, &Dragon::CONTEST).unwrap());
    assert_same_labels(&sheets_of_template("result4.xlsx"), &produced);
}

#[test]
fn result2_layout_matches_the_template() {
    let motion = CoilIn::CONTEST.motion();
    let mut f = Formation::new(&motion.dragon);
    motion.place(&mut f, 400.0).unwrap();
    let positions: Vec<_> = f.handles().iter().map(|h| h.position).collect();
    let speeds: Vec<_> = f.handles().iter().map(|h| h.speed_ratio).collect();
    let produced = sheets_of_bytes(snapshot_workbook(&motion.dragon, &positions, &speeds).unwrap());
    assert_same_labels(&sheets_of_template("result2.xlsx"), &produced);
    let sheet = &produced[0].1;
    for (h, p) in positions.iter().enumerate() {
        assert_eq!(number(sheet, 1 + h as u32, 1), round6(p.x));
        assert_eq!(number(sheet, 1 + h as u32, 3), round6(speeds[h]));
    }
}

#[test]
fn labels_follow_the_pattern_for_a_small_dragon() {
    let dragon = Dragon::new(4, 3.41, 2.2, 0.3, 0.275).unwrap();
    let labels = dragon_io::labels::speed_labels(&dragon);
    assert_eq!(
        labels,
        [
            "龙头 (m/s)",
            "第1节龙身  (m/s)",
            "第2节龙身  (m/s)",
            "龙尾  (m/s)",
            "龙尾（后） (m/s)"
        ]
    );
}
