//! The `Host` check, a defence against DNS rebinding: a page elsewhere whose name comes to
//! resolve to this server's address must not be able to read the API. A request is answered
//! only if its `Host` names the server as it was bound: a loopback name (`localhost`,
//! `127.x.y.z`, `[::1]`) for a loopback address; the bound address or the name it was bound
//! by otherwise (any address of the machine, and the loopback names, for an unspecified
//! address such as `0.0.0.0`), refused with 403 otherwise. A port, if given, must be the
//! bound one (421 otherwise). A missing or
//! malformed `Host` (`localhost:80@evil`) is refused as bad input.

use std::net::{IpAddr, SocketAddr};

use crate::error::ApiError;

/// The names and port the server answers to.
#[derive(Clone, Debug)]
pub struct HostPolicy {
    bound: SocketAddr,
    /// The host as given to bind (a name or an address), lower case.
    name: String,
}

/// A `Host` value taken apart: the name or address, and the port if one is given.
#[derive(Debug, PartialEq, Eq)]
pub struct HostHeader {
    /// A DNS name (lower case) or an address.
    pub name: HostName,
    /// The port, if given.
    pub port: Option<u16>,
}

/// The host part of a `Host` value.
#[derive(Debug, PartialEq, Eq)]
pub enum HostName {
    /// An IPv4 address or a bracketed IPv6 one.
    Ip(IpAddr),
    /// A DNS name, lower case.
    Name(String),
}

/// Parse `Host` strictly: `name[:port]`, `a.b.c.d[:port]` or `[v6][:port]`, nothing else
/// (no user part, path, space or empty port).
pub fn parse_host(value: &str) -> Option<HostHeader> {
    let (host, port) = if let Some(rest) = value.strip_prefix('[') {
        let (inner, after) = rest.split_once(']')?;
        let ip: std::net::Ipv6Addr = inner.parse().ok()?;
        (HostName::Ip(IpAddr::V6(ip)), after)
    } else {
        let end = value.find(':').unwrap_or(value.len());
        let (name, after) = value.split_at(end);
        let valid = !name.is_empty()
            && name.len() <= 253
            && name
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'.');
        if !valid {
            return None;
        }
        match name.parse::<std::net::Ipv4Addr>() {
            Ok(ip) => (HostName::Ip(IpAddr::V4(ip)), after),
            Err(_) => (HostName::Name(name.to_ascii_lowercase()), after),
        }
    };
    let port = match port {
        "" => None,
        p => {
            let digits = p.strip_prefix(':')?;
            if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
                return None;
            }
            Some(digits.parse().ok()?)
        }
    };
    Some(HostHeader { name: host, port })
}

impl HostName {
    fn is_loopback(&self) -> bool {
        match self {
            Self::Ip(ip) => ip.is_loopback(),
            Self::Name(n) => n == "localhost",
        }
    }
}

impl HostPolicy {
    /// The policy of a server bound to `bound`, asked for by `name` (as given to bind).
    pub fn new(bound: SocketAddr, name: &str) -> Self {
        let name = name.trim_start_matches('[').trim_end_matches(']');
        Self {
            bound,
            name: name.to_ascii_lowercase(),
        }
    }

    /// Whether a request with this `Host` header (if any) is answered; the refusal says why.
    pub fn check(&self, host: Option<&str>) -> Result<(), ApiError> {
        let Some(value) = host else {
            return Err(ApiError::input(
                "Host: missing; every request must name the server it is for",
            ));
        };
        let Some(parsed) = parse_host(value) else {
            return Err(ApiError::input(format!(
                "Host: {value:?} is not a host name or address with an optional port"
            )));
        };
        let ip = self.bound.ip();
        let ours = if ip.is_loopback() {
            parsed.name.is_loopback()
        } else if ip.is_unspecified() {
            match &parsed.name {
                HostName::Ip(_) => true,
                HostName::Name(n) => n == "localhost" || *n == self.name,
            }
        } else {
            match &parsed.name {
                HostName::Ip(h) => *h == ip,
                HostName::Name(n) => *n == self.name,
            }
        };
        if ours {
            match parsed.port {
                Some(p) if p != self.bound.port() => Err(ApiError::new(
                    421,
                    format!(
                        "Host: {value} names another port; this server listens on port {}",
                        self.bound.port()
                    ),
                )),
                _ => Ok(()),
            }
        } else if ip.is_loopback() {
            Err(ApiError::new(
                403,
                format!(
                    "Host: {value} is not a name of this machine's loopback; open http://127.0.0.1 or http://localhost"
                ),
            ))
        } else {
            Err(ApiError::new(
                403,
                format!(
                    "Host: {value} is not a name of this server; open http://{}",
                    self.bound
                ),
            ))
        }
    }
}

/// Whether a `Host` header names the loopback: `localhost`, `127.x.y.z` or `[::1]`, any port.
pub fn is_loopback_host(host: &str) -> bool {
    parse_host(host).is_some_and(|h| h.name.is_loopback())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loopback_hosts() {
        for h in [
            "localhost",
            "localhost:8080",
            "127.0.0.1:9",
            "127.1.2.3",
            "[::1]:8080",
        ] {
            assert!(is_loopback_host(h), "{h}");
        }
        for h in [
            "evil.example:8080",
            "10.0.0.1",
            "[2001:db8::1]",
            "localhost.evil",
            "localhost:80@evil",
            "localhost:",
            "local host",
        ] {
            assert!(!is_loopback_host(h), "{h}");
        }
    }

    #[test]
    fn a_loopback_server_answers_loopback_names_on_its_port_only() {
        let p = HostPolicy::new("127.0.0.1:8080".parse().unwrap(), "127.0.0.1");
        for ok in [
            "127.0.0.1:8080",
            "localhost:8080",
            "LOCALHOST",
            "[::1]:8080",
        ] {
            assert!(p.check(Some(ok)).is_ok(), "{ok}");
        }
        assert_eq!(p.check(None).unwrap_err().status, 400);
        assert_eq!(p.check(Some("localhost:80@evil")).unwrap_err().status, 400);
        assert_eq!(p.check(Some("localhost:9999")).unwrap_err().status, 421);
        assert_eq!(p.check(Some("evil.example:8080")).unwrap_err().status, 403);
    }

    #[test]
    fn a_lan_server_answers_its_address_and_name() {
        let p = HostPolicy::new("192.168.1.5:80".parse().unwrap(), "dragon.lan");
        for ok in [
            "192.168.1.5",
            "192.168.1.5:80",
            "dragon.lan",
            "DRAGON.lan:80",
        ] {
            assert!(p.check(Some(ok)).is_ok(), "{ok}");
        }
        for bad in ["evil.example", "127.0.0.1", "10.0.0.1:80"] {
            assert_eq!(p.check(Some(bad)).unwrap_err().status, 403, "{bad}");
        }
        let any = HostPolicy::new("0.0.0.0:80".parse().unwrap(), "0.0.0.0");
        assert!(any.check(Some("10.1.2.3")).is_ok());
        assert!(any.check(Some("localhost")).is_ok());
        assert!(any.check(Some("evil.example")).is_err());
    }
}
