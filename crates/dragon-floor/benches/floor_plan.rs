//! The contest route's whole floor plan (budget 1 s): the analysis it needs (footprint,
//! speeds), the stakes and cues, the SVG sheet, its PDF and both CSVs; and the parts alone.

use criterion::{Criterion, criterion_group, criterion_main};
use dragon_core::Dragon;
use dragon_core::RouteDescription;
use dragon_core::solve::perform::{Performance, perform};
use dragon_floor::{FloorPlan, PlanOptions, cues_csv, sheet_svg, stakes_csv, svg_to_pdf};
use dragon_plot::{Lang, Theme};

fn contest() -> Performance {
    Performance {
        route: RouteDescription::contest().build().expect("contest route"),
        dragon: Dragon::CONTEST,
        head_speed_m_s: 1.0,
        clock_segment: 1,
        max_handle_speed_m_s: 2.0,
        span_s: None,
    }
}

fn floor_plan(c: &mut Criterion) {
    let theme = Theme::new(Lang::En).expect("DejaVu Sans");
    let family = theme.font.family.clone();
    let p = contest();
    let mut group = c.benchmark_group("floor_plan");
    group.sample_size(10);
    group.bench_function("contest plan: analysis, SVG, PDF, CSVs", |b| {
        b.iter(|| {
            let report = perform(&p, &mut |_, _| {}).expect("analysis");
            let plan = FloorPlan::new(&p, &report, PlanOptions::default()).expect("plan");
            let svg = sheet_svg(&plan, Lang::En, theme.font);
            let pdf = svg_to_pdf(&svg, &family, theme.font.data).expect("pdf");
            (
                svg.len(),
                pdf.len(),
                stakes_csv(&plan).len(),
                cues_csv(&plan).len(),
            )
        })
    });
    let report = perform(&p, &mut |_, _| {}).expect("analysis");
    group.bench_function("analysis (perform)", |b| {
        b.iter(|| perform(&p, &mut |_, _| {}).expect("analysis"))
    });
    group.bench_function("stakes, cues, fastest handles", |b| {
        b.iter(|| FloorPlan::new(&p, &report, PlanOptions::default()).expect("plan"))
    });
    let plan = FloorPlan::new(&p, &report, PlanOptions::default()).expect("plan");
    group.bench_function("SVG sheet", |b| {
        b.iter(|| sheet_svg(&plan, Lang::En, theme.font))
    });
    let svg = sheet_svg(&plan, Lang::En, theme.font);
    group.bench_function("PDF from the SVG", |b| {
        b.iter(|| svg_to_pdf(&svg, &family, theme.font.data).expect("pdf"))
    });
    group.finish();
}

criterion_group!(benches, floor_plan);
criterion_main!(benches);
