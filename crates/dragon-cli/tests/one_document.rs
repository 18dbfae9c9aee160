//! Every question's JSON document is made by one function of the answers layer, so the
//! command line's `--json` (without `files`), the explorer's `/api/<question>` and the layer
//! itself give the same bytes for the same configuration. Python's `document_json` is held to
//! the API's bytes in the package's own tests (`test_one_document.py`).

mod serve_support;

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::process::Command;
use std::time::Duration;

use dragon_answers::Asked;
use dragon_io::Config;
use serde_json::{Value, json};
use serve_support::Served;

/// `dragon <question> --json` with `files` removed, as compact JSON text.
fn cli_text(question: &str, config_toml: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("config.toml");
    std::fs::write(&config, config_toml).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_dragon"))
        .args([question, "--json", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(dir.path().join("out"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{question}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    // Only the questions that write files list them.
    doc.as_object_mut().unwrap().remove("files");
    // Parsing and writing again keeps every number's bits: the shortest text that reads back
    // as the same f64 is unique.
    doc.to_string()
}

/// The body of `POST /api/<question>` with `{ "config": config }`.
fn api_text(address: SocketAddr, question: &str, config: &Value) -> String {
    let body = json!({ "config": config }).to_string();
    let mut stream = TcpStream::connect(address).unwrap();
    stream
        .set_read_timeout(Some(Duration::from_secs(120)))
        .unwrap();
    write!(
        stream,
        "POST /api/{question} HTTP/1.1\r\nHost: {address}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )
    .unwrap();
    let mut reply = Vec::new();
    stream.read_to_end(&mut reply).unwrap();
    let reply = String::from_utf8(reply).unwrap();
    let (head, body) = reply.split_once("\r\n\r\n").unwrap();
    assert!(
        head.starts_with("HTTP/1.1 200"),
        "/api/{question}: {head}\n{body}"
    );
    if head
        .to_ascii_lowercase()
        .contains("transfer-encoding: chunked")
    {
        dechunk(body)
    } else {
        body.to_string()
    }
}

fn dechunk(mut body: &str) -> String {
    let mut out = String::new();
    loop {
        let (size, rest) = body.split_once("\r\n").unwrap();
        let size = usize::from_str_radix(size.trim(), 16).unwrap();
        if size == 0 {
            return out;
        }
        out.push_str(&rest[..size]);
        body = &rest[size + 2..];
    }
}

#[test]
fn the_cli_the_api_and_the_answers_layer_give_the_same_bytes() {
    let served = Served::start(&[]);
    let changed_toml =
        "[dragon]\nbenches = 120\n[coil]\npitch_m = 0.6\n[turn]\nratio = 1.5\nradius_m = 4.2\n";
    let changed = json!({ "dragon": { "benches": 120 }, "coil": { "pitch_m": 0.6 },
                          "turn": { "ratio": 1.5, "radius_m": 4.2 } });
    // With a `[route]`, the route questions (and question 5) are asked of that route.
    let route_toml = "[dragon]\nbenches = 120\n[route]\nhead_speed_m_s = 1.0\n\
        [[route.segment]]\nkind = \"line\"\nlength_m = 20.0\n\
        [[route.segment]]\nkind = \"arc\"\nradius_m = 9.0\nangle_deg = 270.0\nturn = \"left\"\n\
        [[route.segment]]\nkind = \"line\"\nlength_m = 20.0\n";
    let route = json!({ "dragon": { "benches": 120 }, "route": { "head_speed_m_s": 1.0, "segment": [
        { "kind": "line", "length_m": 20.0 },
        { "kind": "arc", "radius_m": 9.0, "angle_deg": 270.0, "turn": "left" },
        { "kind": "line", "length_m": 20.0 },
    ] } });
    for (toml, config) in [
        ("", Value::Null),
        (changed_toml, changed),
        (route_toml, route),
    ] {
        let in_process = Config::from_json(&config).unwrap();
        for asked in Asked::ALL {
            let name = asked.name();
            let layer = asked.document(&in_process).unwrap().to_string();
            assert_eq!(
                cli_text(name, toml),
                layer,
                "dragon {name} --json with {config}"
            );
            assert_eq!(
                api_text(served.address, name, &config),
                layer,
                "/api/{name} with {config}"
            );
        }
    }
}
