//! The server when the process runs out of open files: accepting fails for a while, the
//! server makes room and retries, and it answers again once files are free. In a test binary
//! of its own, since it lowers the limit on open files for the whole process.

mod support;

use std::net::TcpStream;
use std::time::Duration;

use dragon_serve::Limits;
use nix::sys::resource::{Resource, getrlimit, setrlimit};
use serde_json::json;
use support::client::Client;
use support::serve;

#[test]
fn out_of_open_files_the_server_keeps_serving() {
    let running = serve(Limits::default());
    let a = running.local_addr();
    // The server is up (and has set its own connection limit) before the limit is lowered.
    assert_eq!(
        Client::new(a).request("GET", "/", None).unwrap().status,
        200
    );
    let (soft, hard) = getrlimit(Resource::RLIMIT_NOFILE).unwrap();
    setrlimit(Resource::RLIMIT_NOFILE, 256, hard).unwrap();
    let mut held = Vec::new();
    let mut refused = None;
    while held.len() < 2_000 {
        match TcpStream::connect(a) {
            Ok(s) => held.push(s),
            Err(e) => {
                refused = Some(e);
                break;
            }
        }
    }
    std::thread::sleep(Duration::from_millis(500));
    println!(
        "{} connections held when the process ran out of files ({refused:?})",
        held.len()
    );
    assert!(
        refused.is_some(),
        "the limit of 256 files was never reached"
    );
    drop(held);
    setrlimit(Resource::RLIMIT_NOFILE, soft, hard).unwrap();
    let r = Client::new(a)
        .post_json("/api/formation", &json!({ "times_s": [2.0] }))
        .unwrap();
    assert_eq!(r.status, 200);
}
