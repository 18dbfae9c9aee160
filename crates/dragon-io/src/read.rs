//! The one way input files are read: a regular file only, at most a given number of bytes, as
//! UTF-8 text. Anything else is refused before it is opened: a pipe with no writer would block
//! `open` for ever, and a device such as `/dev/zero` never ends. A file far larger than any
//! input this program writes is refused once the cap is passed, instead of being read until
//! memory runs out.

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
    /// It is not a regular file but this (`a pipe`, `a device`, `a directory`).
    NotRegular(&'static str),
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Io(e) => write!(f, "{e}"),
            Self::TooLarge(cap) => write!(f, "larger than {}", bytes_in_words(*cap)),
            Self::NotText => write!(f, "not UTF-8 text"),
            Self::NotRegular(kind) => write!(f, "{kind}, not a regular file"),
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
/// Anything but a regular file (after symbolic links) is refused unread.
pub fn read_text_capped(path: &Path, cap_bytes: u64) -> Result<String, ReadError> {
    // Looked at before it is opened: opening a pipe that has no writer blocks.
    regular(&std::fs::metadata(path).map_err(ReadError::Io)?)?;
    let file = open_without_blocking(path).map_err(ReadError::Io)?;
    // And again once open, in case the path was replaced in between.
    regular(&file.metadata().map_err(ReadError::Io)?)?;
    let mut bytes = Vec::new();
    file.take(cap_bytes + 1)
        .read_to_end(&mut bytes)
        .map_err(ReadError::Io)?;
    if bytes.len() as u64 > cap_bytes {
        return Err(ReadError::TooLarge(cap_bytes));
    }
    String::from_utf8(bytes).map_err(|_| ReadError::NotText)
}

/// `Ok` for a regular file, else what it is.
fn regular(meta: &std::fs::Metadata) -> Result<(), ReadError> {
    if meta.is_file() {
        Ok(())
    } else {
        Err(ReadError::NotRegular(crate::atomic::kind_of(
            &meta.file_type(),
        )))
    }
}

/// Open for reading; on Unix without blocking, so that a pipe put in place of the file after
/// it was looked at cannot hang the open (a regular file reads the same either way).
fn open_without_blocking(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt as _;
        options.custom_flags(libc::O_NONBLOCK);
    }
    options.open(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_endless_device_is_refused_unread() {
        match read_text_capped(Path::new("/dev/zero"), 4096) {
            Err(ReadError::NotRegular("a device")) => {}
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_directory_is_refused_unread() {
        let dir = tempfile::tempdir().unwrap();
        match read_text_capped(dir.path(), 4096) {
            Err(e @ ReadError::NotRegular("a directory")) => {
                assert_eq!(e.to_string(), "a directory, not a regular file");
            }
            other => panic!("{other:?}"),
        }
    }

    #[cfg(unix)]
    #[test]
    fn a_pipe_without_a_writer_is_refused_at_once() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("fifo");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .expect("mkfifo runs");
        assert!(made.success());
        // Through a symbolic link too: it is what the link names that counts.
        let link = dir.path().join("link.toml");
        std::os::unix::fs::symlink(&fifo, &link).unwrap();
        for path in [&fifo, &link] {
            match read_text_capped(path, 4096) {
                Err(ReadError::NotRegular("a pipe")) => {}
                other => panic!("{other:?}"),
            }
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
