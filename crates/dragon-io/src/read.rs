//! The one way input files are read: at most a given number of bytes, as UTF-8 text. A device
//! such as `/dev/zero` or a file far larger than any input this program writes is refused
//! once the cap is passed, instead of being read until memory runs out.

use std::io::Read as _;
use std::path::Path;

/// Why a capped read gave no text.
#[derive(Debug)]
pub enum ReadError {
    /// The file could not be opened or read.
    Io(std::io::Error),
    /// It holds more than the cap, in bytes.
    TooLarge(u64),
    /// It is not UTF-8 text.
    NotText,
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Io(e) => write!(f, "{e}"),
            Self::TooLarge(cap) => write!(f, "larger than {}", bytes_in_words(*cap)),
            Self::NotText => write!(f, "not UTF-8 text"),
        }
    }
}

impl std::error::Error for ReadError {}

/// `bytes` as people write sizes: `1 MiB`, `256 MiB`, `4 KiB`.
pub fn bytes_in_words(bytes: u64) -> String {
    match bytes {
        b if b >= 1 << 30 && b % (1 << 30) == 0 => format!("{} GiB", b >> 30),
        b if b >= 1 << 20 && b % (1 << 20) == 0 => format!("{} MiB", b >> 20),
        b if b >= 1 << 10 && b % (1 << 10) == 0 => format!("{} KiB", b >> 10),
        b => format!("{b} bytes"),
    }
}

/// The text of `path`, read only up to `cap_bytes` (one byte more tells that it is larger).
pub fn read_text_capped(path: &Path, cap_bytes: u64) -> Result<String, ReadError> {
    let file = std::fs::File::open(path).map_err(ReadError::Io)?;
    let mut bytes = Vec::new();
    file.take(cap_bytes + 1)
        .read_to_end(&mut bytes)
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > cap_bytes {
        return Err(ReadError::TooLarge(cap_bytes));
    }
    String::from_utf8(bytes).map_err(|_| ReadError::NotText)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_endless_device_is_refused_at_the_cap() {
        match read_text_capped(Path::new("/dev/zero"), 4096) {
            Err(ReadError::TooLarge(4096)) => {}
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_small_file_is_read_whole() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.toml");
        std::fs::write(&path, "x = 1\n").unwrap();
        assert_eq!(read_text_capped(&path, 6).unwrap(), "x = 1\n");
        assert!(matches!(
            read_text_capped(&path, 5),
            Err(ReadError::TooLarge(5))
        ));
        std::fs::write(&path, [0xff, 0xfe]).unwrap();
        assert!(matches!(
            read_text_capped(&path, 6),
            Err(ReadError::NotText)
        ));
        assert_eq!(bytes_in_words(1 << 20), "1 MiB");
    }
}
