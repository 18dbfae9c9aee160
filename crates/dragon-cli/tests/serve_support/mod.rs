//! What the explorer's tests share: the real `dragon serve` started on a free port, and a
//! small WebDriver client for Debian's chromium + chromedriver, over the explorer's own test
//! HTTP client (kept with the serve crate's tests, outside its public API).

#![allow(dead_code)]

#[path = "../../../dragon-serve/tests/support/client.rs"]
pub mod client;
pub mod designer;
pub mod webdriver;

use std::io::{BufRead, BufReader};
use std::net::SocketAddr;
use std::process::{Child, Command, Stdio};

/// `dragon serve --port 0` running as a child process; stopped with SIGINT on drop.
pub struct Served {
    child: Child,
    /// The address it listens on.
    pub address: SocketAddr,
    /// The page's URL.
    pub url: String,
}

impl Served {
    /// Start the real binary with these extra arguments and wait for its URL.
    pub fn start(args: &[&str]) -> Served {
        let mut child = Command::new(env!("CARGO_BIN_EXE_dragon"))
            .arg("serve")
            .args(["--port", "0"])
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("dragon serve starts");
        let stdout = child.stdout.take().expect("stdout is piped");
        let mut line = String::new();
        BufReader::new(stdout)
            .read_line(&mut line)
            .expect("dragon serve prints its URL");
        let url = line
            .split_whitespace()
            .find(|w| w.starts_with("http://"))
            .unwrap_or_else(|| panic!("no URL in {line:?}"))
            .to_string();
        let address: SocketAddr = url
            .trim_start_matches("http://")
            .trim_end_matches('/')
            .parse()
            .expect("URL holds an address");
        Served {
            child,
            address,
            url,
        }
    }

    /// Send SIGINT (Ctrl-C) and return the exit status.
    pub fn interrupt(mut self) -> std::process::ExitStatus {
        self.signal_and_wait()
    }

    fn signal_and_wait(&mut self) -> std::process::ExitStatus {
        let _ = Command::new("kill")
            .args(["-INT", &self.child.id().to_string()])
            .status();
        for _ in 0..100 {
            if let Ok(Some(status)) = self.child.try_wait() {
                return status;
            }
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        let _ = self.child.kill();
        self.child.wait().expect("the server exits")
    }
}

impl Drop for Served {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            self.signal_and_wait();
        }
    }
}

/// A fontconfig file that lets chromium see DejaVu only: no CJK system font at all.
pub fn latin_only_fontconfig(dir: &std::path::Path) -> std::path::PathBuf {
    let path = dir.join("fonts.conf");
    std::fs::write(
        &path,
        format!(
            r#"<?xml version="1.0"?>
<!DOCTYPE fontconfig SYSTEM "fonts.dtd">
<fontconfig>
  <dir>/usr/share/fonts/truetype/dejavu</dir>
  <cachedir>{}</cachedir>
</fontconfig>
"#,
            dir.join("cache").display()
        ),
    )
    .expect("fonts.conf written");
    path
}
