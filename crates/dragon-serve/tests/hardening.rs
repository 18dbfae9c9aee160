//! The server under the requests an attacker or a careless client sends, on loopback against
//! a server in this process: a huge declared body, bodies and heads that never finish,
//! thousands of idle connections, a crowd asking one question, an answer past its deadline,
//! duplicate keys and foreign `Host` names. Each test stops by itself within seconds.

mod support;

use std::io::Write;
use std::net::TcpStream;
use std::time::{Duration, Instant};

use dragon_serve::Limits;
use serde_json::json;
use support::client::Client;
use support::{body_json, raw_exchange, serve};

const SECOND: Duration = Duration::from_secs(1);

fn post_raw(host: &str, path: &str, body: &str) -> Vec<u8> {
    format!(
        "POST {path} HTTP/1.1\r\nHost: {host}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )
    .into_bytes()
}

#[test]
fn a_huge_declared_body_is_refused_at_once_and_the_server_goes_on() {
    let running = serve(Limits::default());
    let a = running.local_addr();
    let raw = format!(
        "POST /api/formation HTTP/1.1\r\nHost: {a}\r\nContent-Length: 1000000000000\r\n\r\n{{}}"
    );
    let (status, text) = raw_exchange(a, raw.as_bytes(), 5 * SECOND);
    assert_eq!(status, 413, "{text}");
    assert_eq!(
        body_json(&text)["error"],
        json!("request body: larger than the limit of 4194304 bytes")
    );
    // A body over the limit without a declared length is stopped while it is read.
    let chunked = format!(
        "POST /api/formation HTTP/1.1\r\nHost: {a}\r\nTransfer-Encoding: chunked\r\n\r\n100000\r\n{}\r\n100000\r\n{}\r\n100000\r\n{}\r\n100000\r\n{}\r\n100000\r\n{}\r\n0\r\n\r\n",
        " ".repeat(0x100000),
        " ".repeat(0x100000),
        " ".repeat(0x100000),
        " ".repeat(0x100000),
        " ".repeat(0x100000)
    );
    let (status, text) = raw_exchange(a, chunked.as_bytes(), 5 * SECOND);
    assert_eq!(status, 413, "{}", &text[..text.len().min(300)]);
    let r = Client::new(a).request("GET", "/", None).unwrap();
    assert_eq!(r.status, 200);
}

#[test]
fn slow_bodies_and_slow_heads_hold_up_nothing_and_time_out() {
    let limits = Limits {
        body_timeout: Duration::from_secs(3),
        header_timeout: Duration::from_secs(3),
        ..Limits::default()
    };
    let running = serve(limits);
    let a = running.local_addr();
    let mut slow: Vec<TcpStream> = (0..64)
        .map(|_| {
            let mut s = TcpStream::connect(a).unwrap();
            s.write_all(
                format!(
                    "POST /api/formation HTTP/1.1\r\nHost: {a}\r\nContent-Length: 1000\r\n\r\n{{\"times"
                )
                .as_bytes(),
            )
            .unwrap();
            s
        })
        .collect();
    for _ in 0..16 {
        let mut s = TcpStream::connect(a).unwrap();
        s.write_all(b"GET / HTTP/1.1\r\nHost: ").unwrap();
        slow.push(s);
    }
    std::thread::sleep(Duration::from_millis(200));
    let mut client = Client::new(a);
    let mut worst = Duration::ZERO;
    for k in 0..20 {
        let start = Instant::now();
        assert_eq!(client.request("GET", "/", None).unwrap().status, 200);
        let r = client
            .post_json("/api/formation", &json!({ "times_s": [k as f64] }))
            .unwrap();
        assert_eq!(r.status, 200);
        worst = worst.max(start.elapsed());
    }
    println!("GET / and /api/formation with 80 slow sockets open: worst pair {worst:?}");
    // Both answered well before any slow socket was let go.
    assert!(worst < Duration::from_secs(2), "{worst:?}");
    // The slow body is answered 408 when its time is up; the slow head is closed.
    let (status, text) = raw_exchange(
        a,
        format!("POST /api/formation HTTP/1.1\r\nHost: {a}\r\nContent-Length: 10\r\n\r\n{{")
            .as_bytes(),
        10 * SECOND,
    );
    assert_eq!(status, 408, "{text}");
    assert!(
        body_json(&text)["error"]
            .as_str()
            .unwrap()
            .starts_with("request body: not received within 3 s")
    );
    let started = Instant::now();
    let (_, text) = raw_exchange(a, b"GET / HTTP/1.1\r\n", 10 * SECOND);
    assert!(!text.contains("200 OK"), "{text}");
    assert!(started.elapsed() < 8 * SECOND);
}

/// Raise the soft limit on open files to the hard one; the limit then in force.
fn raise_open_files() -> u64 {
    use nix::sys::resource::{Resource, getrlimit, setrlimit};
    let (soft, hard) = getrlimit(Resource::RLIMIT_NOFILE).unwrap();
    if soft < hard && setrlimit(Resource::RLIMIT_NOFILE, hard, hard).is_ok() {
        return hard;
    }
    soft
}

#[test]
fn thousands_of_idle_connections_then_a_request_is_answered() {
    // Both ends are in this process: two descriptors per connection.
    let files = raise_open_files();
    let n = 5_000usize.min((files.saturating_sub(400) / 2) as usize);
    println!("{n} idle connections (open-file limit {files})");
    let running = serve(Limits {
        header_timeout: Duration::from_secs(30),
        ..Limits::default()
    });
    let a = running.local_addr();
    let t0 = Instant::now();
    let idle: Vec<TcpStream> = (0..n).map(|_| TcpStream::connect(a).unwrap()).collect();
    println!("connected in {:?}", t0.elapsed());
    std::thread::sleep(Duration::from_millis(300));
    let start = Instant::now();
    let r = Client::new(a)
        .post_json("/api/formation", &json!({ "times_s": [1.0] }))
        .unwrap();
    assert_eq!(r.status, 200);
    println!(
        "answered in {:?} with {} idle connections open",
        start.elapsed(),
        idle.len()
    );
    drop(idle);
    // Past the connection limit, the oldest idle connection makes room for a new one.
    let tight = serve(Limits {
        max_connections: 50,
        header_timeout: Duration::from_secs(30),
        ..Limits::default()
    });
    let b = tight.local_addr();
    let idle: Vec<TcpStream> = (0..200).map(|_| TcpStream::connect(b).unwrap()).collect();
    std::thread::sleep(Duration::from_millis(300));
    let r = Client::new(b)
        .post_json("/api/formation", &json!({ "times_s": [1.0] }))
        .unwrap();
    assert_eq!(r.status, 200);
    drop(idle);
}

#[test]
fn a_hundred_identical_questions_at_once_are_computed_once() {
    let running = serve(Limits::default());
    let a = running.local_addr();
    let barrier = std::sync::Arc::new(std::sync::Barrier::new(100));
    let body = json!({ "config": { "coil": { "pitch_m": 0.6 } } });
    let threads: Vec<_> = (0..100)
        .map(|_| {
            let (barrier, body) = (barrier.clone(), body.clone());
            std::thread::spawn(move || {
                let mut client = Client::new(a);
                barrier.wait();
                let r = client.post_json("/api/collide", &body).unwrap();
                (r.status, r.body)
            })
        })
        .collect();
    let answers: Vec<_> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert!(answers.iter().all(|(s, _)| *s == 200));
    assert!(answers.iter().all(|(_, b)| *b == answers[0].1));
    assert_eq!(running.slow_computations(), 1);
}

#[test]
fn an_answer_past_its_deadline_is_stopped_and_refused_while_others_are_answered() {
    let running = serve(Limits {
        slow_at_once: 1,
        slow_deadline: Duration::from_millis(300),
        ..Limits::default()
    });
    let a = running.local_addr();
    let long = std::thread::spawn(move || {
        let started = Instant::now();
        let r = Client::new(a)
            .post_json(
                "/api/perform",
                &json!({ "config": { "dragon": { "benches": 1000 } } }),
            )
            .unwrap();
        (r, started.elapsed())
    });
    std::thread::sleep(Duration::from_millis(100));
    let r = Client::new(a)
        .post_json("/api/formation", &json!({ "times_s": [3.0] }))
        .unwrap();
    assert_eq!(r.status, 200);
    let (r, took) = long.join().unwrap();
    assert_eq!(r.status, 503, "{}", String::from_utf8_lossy(&r.body));
    let message = r.json()["error"].as_str().unwrap().to_string();
    assert!(
        message.starts_with("/api/perform: took longer than 0.3 s; "),
        "{message}"
    );
    println!("perform past a 0.3 s deadline answered 503 after {took:?}");
    assert!(took < 3 * SECOND, "{took:?}");
    // The computation was stopped: the one slow slot is free again for the next question.
    let started = Instant::now();
    let r = Client::new(a)
        .post_json(
            "/api/collide",
            &json!({ "config": { "dragon": { "benches": 50 } } }),
        )
        .unwrap();
    assert!(r.status == 200 || r.status == 503, "{}", r.status);
    println!(
        "the next question, on the one slow slot, answered {} after {:?}",
        r.status,
        started.elapsed()
    );
    assert!(started.elapsed() < 3 * SECOND, "{:?}", started.elapsed());
    // A refusal for time is not kept: asking again computes again.
    let before = running.slow_computations();
    let _ = Client::new(a)
        .post_json(
            "/api/perform",
            &json!({ "config": { "dragon": { "benches": 1000 } } }),
        )
        .unwrap();
    assert_eq!(running.slow_computations(), before + 1);
}

#[test]
fn an_answer_whose_client_went_away_stops_and_frees_its_slot() {
    // One slow slot and a deadline far away: only the client's leaving can free the slot
    // before the performance of 1,000 benches is done (well over 10 s in the test build).
    let running = serve(Limits {
        slow_at_once: 1,
        slow_queue: 4,
        slow_deadline: Duration::from_secs(600),
        ..Limits::default()
    });
    let a = running.local_addr();
    let body = json!({ "config": { "dragon": { "benches": 1000 } } }).to_string();
    let mut gone = TcpStream::connect(a).unwrap();
    gone.write_all(&post_raw(&a.to_string(), "/api/perform", &body))
        .unwrap();
    let started = Instant::now();
    while running.slow_computations() == 0 {
        assert!(
            started.elapsed() < 10 * SECOND,
            "the performance never started"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    std::thread::sleep(Duration::from_millis(300));
    drop(gone);
    let started = Instant::now();
    let r = Client::new(a)
        .post_json(
            "/api/collide",
            &json!({ "config": { "dragon": { "benches": 50 } } }),
        )
        .unwrap();
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    println!(
        "the next question, on the one slow slot, answered after {:?}",
        started.elapsed()
    );
    assert!(started.elapsed() < 5 * SECOND, "{:?}", started.elapsed());
    assert_eq!(running.slow_computations(), 2);
}

#[test]
fn duplicate_keys_are_refused_naming_the_key() {
    let running = serve(Limits::default());
    let a = running.local_addr();
    let host = a.to_string();
    for (body, key) in [
        (r#"{"times_s":[0],"times_s":[1]}"#, "times_s"),
        (
            r#"{"config":{"coil":{"pitch_m":0.55,"pitch_m":0.6}},"times_s":[0]}"#,
            "config.coil.pitch_m",
        ),
    ] {
        let (status, text) = raw_exchange(a, &post_raw(&host, "/api/formation", body), 5 * SECOND);
        assert_eq!(status, 400, "{text}");
        let v = body_json(&text);
        assert_eq!(v["key"], json!(key), "{text}");
        assert!(
            v["error"]
                .as_str()
                .unwrap()
                .starts_with(&format!("{key}: "))
        );
    }
}

#[test]
fn a_missing_malformed_or_foreign_host_is_refused() {
    let running = serve(Limits::default());
    let a = running.local_addr();
    let port = a.port();
    let get = |host: Option<&str>| {
        let head = match host {
            Some(h) => format!("GET / HTTP/1.1\r\nHost: {h}\r\nConnection: close\r\n\r\n"),
            None => "GET / HTTP/1.1\r\nConnection: close\r\n\r\n".to_string(),
        };
        raw_exchange(a, head.as_bytes(), 5 * SECOND).0
    };
    assert_eq!(get(None), 400);
    assert_eq!(get(Some("localhost:80@evil")), 400);
    assert_eq!(get(Some(&format!("localhost:{port}@evil"))), 400);
    assert_eq!(get(Some(&format!("rebind.example:{port}"))), 403);
    assert_eq!(get(Some("localhost:1")), 421);
    assert_eq!(get(Some(&format!("localhost:{port}"))), 200);
    assert_eq!(get(Some(&format!("127.0.0.1:{port}"))), 200);
}

#[test]
fn a_full_slow_class_refuses_more_questions_while_formations_are_answered() {
    let running = serve(Limits {
        slow_at_once: 1,
        slow_queue: 0,
        slow_deadline: Duration::from_secs(2),
        ..Limits::default()
    });
    let a = running.local_addr();
    let long = std::thread::spawn(move || {
        Client::new(a)
            .post_json(
                "/api/perform",
                &json!({ "config": { "dragon": { "benches": 1000 } } }),
            )
            .unwrap()
            .status
    });
    std::thread::sleep(Duration::from_millis(300));
    let r = Client::new(a)
        .post_json(
            "/api/collide",
            &json!({ "config": { "dragon": { "benches": 60 } } }),
        )
        .unwrap();
    assert_eq!(r.status, 503);
    assert_eq!(
        r.json()["error"],
        json!("/api/collide: the server is busy with 0 answers; try again in 5 s")
    );
    let r = Client::new(a)
        .post_json("/api/formation", &json!({ "times_s": [3.0] }))
        .unwrap();
    assert_eq!(r.status, 200);
    assert_eq!(long.join().unwrap(), 503);
}

/// `n` clients, each on a connection of its own, sending `body` to `path` at the same moment;
/// every answer's status and `Retry-After`, and the error of each refused one.
fn crowd(
    address: std::net::SocketAddr,
    n: usize,
    path: &'static str,
    body: &serde_json::Value,
) -> Vec<(u16, Option<String>, String)> {
    let barrier = std::sync::Arc::new(std::sync::Barrier::new(n));
    let threads: Vec<_> = (0..n)
        .map(|_| {
            let (barrier, body) = (barrier.clone(), body.clone());
            std::thread::spawn(move || {
                let mut client = Client::new(address).with_timeout(Duration::from_secs(120));
                barrier.wait();
                let r = client.post_json(path, &body).unwrap();
                let error = if r.status == 200 {
                    String::new()
                } else {
                    r.json()["error"].as_str().unwrap_or_default().to_string()
                };
                (r.status, r.header("retry-after").map(str::to_string), error)
            })
        })
        .collect();
    threads.into_iter().map(|t| t.join().unwrap()).collect()
}

#[test]
fn the_load_a_class_holds_is_never_shed_and_past_it_busy_says_when_to_retry() {
    raise_open_files();
    // 16 formations computing and 256 waiting: a crowd of that many is always answered,
    // however slowly its first answers come.
    let limits = Limits::default();
    let held = limits.fast_at_once + limits.fast_queue;
    assert_eq!(held, 272, "docs/cli.md gives this number");
    let running = serve(limits);
    let body = json!({ "config": { "dragon": { "benches": 500 } }, "times_s": [10.0, 20.0, 30.0] });
    let started = Instant::now();
    let answers = crowd(running.local_addr(), held, "/api/formation", &body);
    let refused: Vec<_> = answers.iter().filter(|(s, ..)| *s != 200).collect();
    assert!(
        refused.is_empty(),
        "{} refused: {:?}",
        refused.len(),
        refused[0]
    );
    println!(
        "{held} formations of 501 handles at once: every one answered in {:?}",
        started.elapsed()
    );

    // A class full: one computing, two waiting, and a crowd of long formations. The ones past
    // the three are refused at once with 503, and told when to ask again.
    let tight = serve(Limits {
        fast_at_once: 1,
        fast_queue: 2,
        ..Limits::default()
    });
    let times: Vec<f64> = (0..200).map(f64::from).collect();
    let long = json!({ "config": { "dragon": { "benches": 2000 } }, "times_s": times });
    let answers = crowd(tight.local_addr(), 24, "/api/formation", &long);
    let busy: Vec<_> = answers.iter().filter(|(s, ..)| *s == 503).collect();
    assert!(
        !busy.is_empty(),
        "24 long formations at once fit in 3 places"
    );
    assert!(answers.iter().all(|(s, ..)| *s == 200 || *s == 503));
    for (_, retry, error) in &busy {
        assert_eq!(retry.as_deref(), Some("1"), "{error}");
        assert!(
            error.starts_with("/api/formation: the server is busy")
                && error.ends_with("try again in 1 s"),
            "{error}"
        );
    }
    // An answer that is not a busy one carries no Retry-After.
    assert!(
        answers
            .iter()
            .filter(|(s, ..)| *s == 200)
            .all(|(_, r, _)| r.is_none())
    );
    let r = Client::new(tight.local_addr())
        .post_json("/api/formation", &json!({ "times_s": "soon" }))
        .unwrap();
    assert_eq!(r.status, 400);
    assert_eq!(r.header("retry-after"), None);
}

/// How many of 2,000 formations sent at once are shed: it depends on how fast the first
/// answers come (anything past 272 in the server at once is refused), so it is measured,
/// not asserted. `cargo test -p dragon-serve --test hardening -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement for docs/cli.md; run by hand"]
fn measure_how_many_of_two_thousand_formations_at_once_are_shed() {
    let files = raise_open_files();
    let n = 2000usize.min((files.saturating_sub(400) / 2) as usize);
    let running = serve(Limits::default());
    for run in 1..=3 {
        let started = Instant::now();
        let answers = crowd(
            running.local_addr(),
            n,
            "/api/formation",
            &json!({ "times_s": [10.0] }),
        );
        let busy = answers.iter().filter(|(s, ..)| *s == 503).count();
        println!(
            "run {run}: {n} formations at once, {busy} answered 503 busy, the rest 200, in {:?}",
            started.elapsed()
        );
    }
}
