//! Latency and throughput of `POST /api/formation` for one contest formation with its
//! closest pair, on loopback, against a server started in this process:
//!
//! ```sh
//! cargo run --release -p dragon-serve --example measure
//! ```
//!
//! 10,000 sequential requests on one keep-alive connection (p50, p99, max), then 8 clients
//! with 1,000 requests each at once (requests per second).

use std::time::Instant;

use dragon_serve::Server;
#[allow(dead_code)]
#[path = "../tests/support/client.rs"]
mod client;

use client::Client;
use serde_json::json;

fn main() {
    let running = Server::bind("127.0.0.1:0").expect("a free port").spawn();
    let address = running.local_addr();
    let body = |k: usize| json!({ "motion": "coil", "times_s": [(k % 400) as f64] });

    let mut client = Client::new(address);
    for k in 0..200 {
        client
            .post_json("/api/formation", &body(k))
            .expect("warm-up");
    }
    let n = 10_000;
    let mut micros = Vec::with_capacity(n);
    for k in 0..n {
        let start = Instant::now();
        let r = client
            .post_json("/api/formation", &body(k))
            .expect("a reply");
        micros.push(start.elapsed().as_secs_f64() * 1e6);
        assert_eq!(r.status, 200);
    }
    micros.sort_by(f64::total_cmp);
    let q = |p: f64| micros[((n as f64 - 1.0) * p).round() as usize];
    println!(
        "sequential: {n} requests, p50 {:.0} µs, p99 {:.0} µs, max {:.0} µs (reply {} bytes)",
        q(0.5),
        q(0.99),
        micros[n - 1],
        client
            .post_json("/api/formation", &body(0))
            .map(|r| r.body.len())
            .unwrap_or(0)
    );

    let clients = 8;
    let each = 1_000;
    let start = Instant::now();
    let threads: Vec<_> = (0..clients)
        .map(|c| {
            std::thread::spawn(move || {
                let mut client = Client::new(address);
                for k in 0..each {
                    let r = client
                        .post_json("/api/formation", &body(c * each + k))
                        .expect("a reply");
                    assert_eq!(r.status, 200);
                }
            })
        })
        .collect();
    for t in threads {
        t.join().expect("a client");
    }
    let seconds = start.elapsed().as_secs_f64();
    println!(
        "concurrent: {clients} clients × {each} requests in {seconds:.2} s, {:.0} requests/s",
        (clients * each) as f64 / seconds
    );
    running.stop();
}
