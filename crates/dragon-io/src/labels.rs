//! The label strings of the official result templates, for any number of benches.
//!
//! Mind the spaces: speed rows of body sections and the tail have two spaces before
//! "(m/s)", the head and the tail's rear handle one.

use dragon_core::Dragon;

/// Column header for a time: "12 s", "-100 s", "0.5 s".
pub fn time_header(time_s: f64) -> String {
    // Strip rounding noise from grids like 0.1·3 and never print "-0".
    let t = (time_s * 1e9).round() / 1e9;
    let t = if t == 0.0 { 0.0 } else { t };
    format!("{t} s")
}

/// Row labels of the 位置 sheet: "龙头x (m)", "龙头y (m)", … "龙尾（后）y (m)".
pub fn position_labels(dragon: &Dragon) -> Vec<String> {
    (0..dragon.handles())
        .flat_map(|h| {
            let name = dragon.handle_name(h);
            [format!("{name}x (m)"), format!("{name}y (m)")]
        })
        .collect()
}

/// Row label of the 速度 sheet for `handle`.
pub fn speed_label(dragon: &Dragon, handle: usize) -> String {
    let gap = if handle == 0 || handle == dragon.benches() {
        " "
    } else {
        "  "
    };
    format!("{}{gap}(m/s)", dragon.handle_name(handle))
}

/// Row labels of the 速度 sheet.
pub fn speed_labels(dragon: &Dragon) -> Vec<String> {
    (0..dragon.handles())
        .map(|h| speed_label(dragon, h))
        .collect()
}

/// Column headers of result2.xlsx, from B1.
pub const SNAPSHOT_HEADERS: [&str; 3] = ["横坐标x (m)", "纵坐标y (m)", "速度 (m/s)"];

/// Row labels of result2.xlsx, from A2: "龙头", "第1节龙身", … "龙尾", "龙尾（后）".
pub fn snapshot_labels(dragon: &Dragon) -> Vec<String> {
    (0..dragon.handles())
        .map(|h| dragon.handle_name(h))
        .collect()
}

/// A value rounded to 6 decimals, as the result files carry it (never −0).
pub fn round6(v: f64) -> f64 {
    let r = (v * 1e6).round() / 1e6;
    if r == 0.0 { 0.0 } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_read_like_the_template() {
        assert_eq!(time_header(0.0), "0 s");
        assert_eq!(time_header(-100.0), "-100 s");
        assert_eq!(time_header(0.1 * 3.0), "0.3 s");
        assert_eq!(time_header(-0.0), "0 s");
    }

    #[test]
    fn speed_labels_have_the_template_spacing() {
        let d = Dragon::CONTEST;
        assert_eq!(speed_label(&d, 0), "龙头 (m/s)");
        assert_eq!(speed_label(&d, 1), "第1节龙身  (m/s)");
        assert_eq!(speed_label(&d, 222), "龙尾  (m/s)");
        assert_eq!(speed_label(&d, 223), "龙尾（后） (m/s)");
        assert_eq!(position_labels(&d).len(), 448);
    }

    #[test]
    fn rounding_drops_negative_zero() {
        assert_eq!(round6(-1e-9).to_bits(), 0.0f64.to_bits());
        assert_eq!(round6(1.2345675), 1.234568);
    }
}
