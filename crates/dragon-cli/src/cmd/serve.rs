//! `dragon serve`: the live explorer. Binds 127.0.0.1 unless `--host` says otherwise, prints
//! the URL, serves the embedded page and its JSON API until Ctrl-C.

use clap::Args;
use dragon_serve::Server;

use crate::common::{Context, Problem};
use crate::flags::Sources;

/// Flags of `dragon serve`.
#[derive(Args, Clone, Debug)]
pub struct ServeArgs {
    /// Address to listen on. Anything but a loopback address exposes the explorer to the
    /// network (a warning is printed).
    #[arg(long, default_value = "127.0.0.1")]
    pub host: String,
    /// Port to listen on (0 picks a free one).
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// Open the page in the default browser.
    #[arg(long)]
    pub open: bool,
}

/// Run `dragon serve`. The page starts from the tables of `--config` with every table of
/// `--route` laid over them, as every subcommand reads them (`ctx` has checked them).
pub fn run(args: &ServeArgs, _ctx: Context, sources: &Sources) -> Result<(), Problem> {
    let initial = sources.layers()?.json()?;
    let host = args.host.trim_start_matches('[').trim_end_matches(']');
    let address = if host.contains(':') {
        format!("[{host}]:{}", args.port)
    } else {
        format!("{host}:{}", args.port)
    };
    let server = Server::bind(&address)
        .map_err(|e| Problem::bad_input_unkeyed(e.to_string()))?
        .with_initial_config(initial);
    if !server.local_addr().ip().is_loopback() {
        eprintln!(
            "dragon: warning: listening on {}, reachable from other machines; the explorer has no authentication",
            server.local_addr()
        );
    }
    crate::common::tell_what_the_route_gave();
    let url = server.url();
    println!("dragon serve: the explorer is at {url} (Ctrl-C stops it)");
    if args.open {
        open_browser(&url);
    }
    let stop = crate::common::stop_gracefully();
    server.run(stop);
    eprintln!("dragon serve: stopped");
    Ok(())
}

/// Best effort: the platform's opener; a failure is only a warning.
fn open_browser(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else if cfg!(windows) {
        "explorer"
    } else {
        "xdg-open"
    };
    if let Err(e) = std::process::Command::new(opener)
        .arg(url)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
    {
        eprintln!("dragon: warning: --open: cannot start {opener}: {e}; open {url} by hand");
    }
}
