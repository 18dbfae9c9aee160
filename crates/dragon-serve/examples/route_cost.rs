//! The cost of one `POST /api/route` answer computed in this process, without HTTP: the
//! contest route or a 50-segment slalom, answered `N` times, for `perf stat` (CPU time per
//! answer, which the machine's load does not inflate) or callgrind (instructions):
//!
//! ```sh
//! cargo run --release -p dragon-serve --example route_cost -- contest 500
//! perf stat -e task-clock target/release/examples/route_cost slalom 500
//! ```

use dragon_serve::Limits;
use dragon_serve::api::Api;
use serde_json::json;

fn main() {
    let mut args = std::env::args().skip(1);
    let which = args.next().unwrap_or_else(|| "contest".into());
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(100);
    let body = match which.as_str() {
        "contest" => json!({}),
        "slalom" => {
            let segment: Vec<_> = (0..50)
                .map(|k| match k % 3 {
                    0 => json!({ "kind": "line", "length_m": 4.0 + (k % 5) as f64 }),
                    1 => json!({ "kind": "arc", "radius_m": 6.0, "angle_deg": 120.0, "turn": "left" }),
                    _ => json!({ "kind": "arc", "radius_m": 6.0, "angle_deg": 120.0, "turn": "right" }),
                })
                .collect();
            json!({ "route": { "segment": segment } })
        }
        other => panic!("{other}: contest or slalom"),
    }
    .to_string();
    let api = Api::new(Limits::default(), json!({}));
    let mut bytes = 0;
    let start = std::time::Instant::now();
    for _ in 0..n {
        bytes = api
            .post("route", body.as_bytes())
            .expect("an answer")
            .body
            .len();
    }
    let each = start.elapsed().as_secs_f64() / n as f64;
    eprintln!(
        "{which}: {n} answers of {bytes} bytes, {:.3} ms each (wall)",
        each * 1e3
    );
}
