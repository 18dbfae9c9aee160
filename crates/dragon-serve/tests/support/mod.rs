//! What the serve crate's integration tests share: the test HTTP client, a server started in
//! this process, and raw sockets for the requests no well-behaved client sends.

#![allow(dead_code)]

pub mod client;

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::Duration;

use dragon_serve::{Limits, Running, Server};

/// A server on a free loopback port with these limits.
pub fn serve(limits: Limits) -> Running {
    Server::bind_with("127.0.0.1:0", limits, 4)
        .expect("a free loopback port")
        .spawn()
}

/// Send `raw` on a new connection and read until the server closes it or `timeout` passes;
/// the status code of the first response line, with the whole text.
pub fn raw_exchange(address: SocketAddr, raw: &[u8], timeout: Duration) -> (u16, String) {
    let mut s = TcpStream::connect(address).expect("connects");
    s.set_read_timeout(Some(timeout)).unwrap();
    s.write_all(raw).expect("sent");
    let mut bytes = Vec::new();
    let mut buf = [0u8; 4096];
    loop {
        match s.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(n) => {
                bytes.extend_from_slice(&buf[..n]);
                // One response is enough once its body (by Content-Length) is in.
                if let Some(done) = complete(&bytes) {
                    bytes.truncate(done);
                    break;
                }
            }
        }
    }
    let text = String::from_utf8_lossy(&bytes).to_string();
    let status = text
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    (status, text)
}

/// The length of the first complete response in `bytes`, if it is complete.
fn complete(bytes: &[u8]) -> Option<usize> {
    let text = String::from_utf8_lossy(bytes);
    let end = text.find("\r\n\r\n")? + 4;
    let length: usize = text[..end]
        .lines()
        .find_map(|l| {
            let (k, v) = l.split_once(':')?;
            k.eq_ignore_ascii_case("content-length")
                .then(|| v.trim().parse().ok())
                .flatten()
        })
        .unwrap_or(0);
    (bytes.len() >= end + length).then_some(end + length)
}

/// The JSON body of a raw response's text.
pub fn body_json(text: &str) -> serde_json::Value {
    text.split_once("\r\n\r\n")
        .and_then(|(_, b)| serde_json::from_str(b).ok())
        .unwrap_or(serde_json::Value::Null)
}
