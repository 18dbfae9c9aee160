//! Latency of `POST /api/formation` (one contest formation with its closest pair) on
//! loopback, idle and under each attack the server is hardened against, against a server
//! started in this process:
//!
//! ```sh
//! cargo run --release -p dragon-serve --example attacks
//! ```
//!
//! For each case, 2,000 sequential requests on one keep-alive connection (p50, p99, max)
//! while the attack runs: 5,000 sockets that never finish their head (slowloris), 64
//! bodies that never finish, a stream of 1e12-byte declared bodies, the slow class kept full
//! by distinct minimum-pitch questions (the rest refused 503), and a crowd of 100 clients
//! asking one question at once.

#[allow(dead_code)]
#[path = "../tests/support/client.rs"]
mod client;

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use client::Client;
use dragon_serve::{Limits, Server};
use serde_json::json;

fn raise_open_files() {
    use nix::sys::resource::{Resource, getrlimit, setrlimit};
    if let Ok((soft, hard)) = getrlimit(Resource::RLIMIT_NOFILE)
        && soft < hard
    {
        let _ = setrlimit(Resource::RLIMIT_NOFILE, hard, hard);
    }
}

fn measure(label: &str, address: SocketAddr) {
    let body = |k: usize| json!({ "motion": "coil", "times_s": [(k % 400) as f64] });
    let mut client = Client::new(address);
    for k in 0..100 {
        client
            .post_json("/api/formation", &body(k))
            .expect("warm-up");
    }
    let n = 2_000;
    let mut micros = Vec::with_capacity(n);
    for k in 0..n {
        let start = Instant::now();
        let r = client
            .post_json("/api/formation", &body(k))
            .expect("a reply");
        micros.push(start.elapsed().as_secs_f64() * 1e6);
        assert_eq!(r.status, 200, "{label}");
    }
    micros.sort_by(f64::total_cmp);
    let q = |p: f64| micros[((n as f64 - 1.0) * p).round() as usize] / 1e3;
    println!(
        "| {label} | {:.2} | {:.2} | {:.1} |",
        q(0.5),
        q(0.99),
        micros[n - 1] / 1e3
    );
}

/// Run `attack` on its own threads until `measure` is done.
fn under(label: &str, address: SocketAddr, attack: impl FnOnce(SocketAddr, Arc<AtomicBool>)) {
    let stop = Arc::new(AtomicBool::new(false));
    attack(address, Arc::clone(&stop));
    std::thread::sleep(Duration::from_millis(500));
    measure(label, address);
    stop.store(true, Ordering::Relaxed);
    std::thread::sleep(Duration::from_millis(300));
}

fn main() {
    raise_open_files();
    let limits = Limits {
        slow_deadline: Duration::from_secs(20),
        ..Limits::default()
    };
    let running = Server::bind_with(
        "127.0.0.1:0",
        limits,
        dragon_serve::server::default_workers(),
    )
    .expect("a free port")
    .spawn();
    let a = running.local_addr();
    println!("| case | p50 ms | p99 ms | max ms |\n| --- | --- | --- | --- |");
    measure("idle", a);

    under(
        "5,000 slowloris sockets (head never finished)",
        a,
        |a, stop| {
            std::thread::spawn(move || {
                let socks: Vec<TcpStream> = (0..5_000)
                    .filter_map(|_| {
                        let mut s = TcpStream::connect(a).ok()?;
                        s.write_all(b"GET / HTTP/1.1\r\nHost: ").ok()?;
                        Some(s)
                    })
                    .collect();
                while !stop.load(Ordering::Relaxed) {
                    std::thread::sleep(Duration::from_millis(50));
                }
                drop(socks);
            });
            std::thread::sleep(Duration::from_secs(2));
        },
    );

    under("64 slow bodies (never finished)", a, |a, stop| {
        std::thread::spawn(move || {
            let socks: Vec<TcpStream> = (0..64)
                .filter_map(|_| {
                    let mut s = TcpStream::connect(a).ok()?;
                    let head = format!(
                        "POST /api/formation HTTP/1.1\r\nHost: {a}\r\nContent-Length: 100000\r\n\r\n{{"
                    );
                    s.write_all(head.as_bytes()).ok()?;
                    Some(s)
                })
                .collect();
            while !stop.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(50));
            }
            drop(socks);
        });
    });

    under(
        "1e12-byte declared bodies, one after another",
        a,
        |a, stop| {
            std::thread::spawn(move || {
                while !stop.load(Ordering::Relaxed) {
                    if let Ok(mut s) = TcpStream::connect(a) {
                        let head = format!(
                            "POST /api/formation HTTP/1.1\r\nHost: {a}\r\nContent-Length: 1000000000000\r\n\r\n{{}}"
                        );
                        let _ = s.write_all(head.as_bytes());
                        let mut sink = Vec::new();
                        let _ = s.read_to_end(&mut sink);
                    }
                }
            });
        },
    );

    let refused = Arc::new(AtomicUsize::new(0));
    let refused_count = Arc::clone(&refused);
    under(
        "both slow slots busy (8 clients asking distinct min-pitch questions)",
        a,
        move |a, stop| {
            for c in 0..8 {
                let (stop, refused) = (Arc::clone(&stop), Arc::clone(&refused_count));
                std::thread::spawn(move || {
                    let mut client = Client::new(a);
                    let mut k = 0;
                    while !stop.load(Ordering::Relaxed) {
                        k += 1;
                        let config = json!({ "dragon": { "benches": 100 + 8 * k + c } });
                        if let Ok(r) =
                            client.post_json("/api/min-pitch", &json!({ "config": config }))
                            && r.status == 503
                        {
                            refused.fetch_add(1, Ordering::Relaxed);
                        }
                    }
                });
            }
        },
    );

    under(
        "100 clients asking one question at once, repeatedly",
        a,
        |a, stop| {
            for _ in 0..100 {
                let stop = Arc::clone(&stop);
                std::thread::spawn(move || {
                    let mut client = Client::new(a);
                    let mut k = 0;
                    while !stop.load(Ordering::Relaxed) {
                        k += 1;
                        let config = json!({ "coil": { "pitch_m": 0.5 + 0.01 * (k % 20) as f64 } });
                        let _ = client.post_json("/api/collide", &json!({ "config": config }));
                    }
                });
            }
        },
    );
    println!(
        "\nslow answers computed: {}; min-pitch questions refused 503 while the class was full: {}",
        running.slow_computations(),
        refused.load(Ordering::Relaxed)
    );
    std::thread::sleep(Duration::from_secs(1));
    std::process::exit(0);
}
