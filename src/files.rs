//! Save files: a small header (magic, format version, what made it, a checksum of the
//! body), then a postcard body; written atomically (temporary file in the same folder,
//! fsync, rename), read back with clear errors for foreign, truncated, corrupted,
//! older or newer files.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::Serialize;
use serde::de::DeserializeOwned;

/// The first bytes of every file this project writes in binary.
const PREFIX: &[u8; 4] = b"MPCA";

/// What went wrong with a save file; every message names the file.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// The OS error is part of the message, not a separate cause, so that it prints once.
    #[error("{path}: {error}")]
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    #[error("{path}: not a {what} file (it does not start with the {what} header)")]
    Foreign { path: PathBuf, what: &'static str },
    #[error(
        "{path}: {what} format version {found} is newer than this program reads (up to {supported}); update mario-pca"
    )]
    Newer {
        path: PathBuf,
        what: &'static str,
        found: u16,
        supported: u16,
    },
    #[error(
        "{path}: {what} format version {found} is older than this program reads ({supported} or later); \
         it was written by {made_by}: make it again with this one"
    )]
    Older {
        path: PathBuf,
        what: &'static str,
        found: u16,
        supported: u16,
        made_by: String,
    },
    #[error("{path}: the file is truncated ({detail})")]
    Truncated { path: PathBuf, detail: String },
    #[error("{path}: the file is corrupted ({detail})")]
    Corrupted { path: PathBuf, detail: String },
    #[error("{path}: cannot encode the {what}: {detail}")]
    Encode {
        path: PathBuf,
        what: &'static str,
        detail: String,
    },
}

/// A kind of save file: its four-byte tag, the newest version this program writes and
/// reads, and a name for messages.
#[derive(Copy, Clone, Debug)]
pub struct Kind {
    pub tag: [u8; 4],
    pub version: u16,
    pub name: &'static str,
}

/// Who wrote a file, kept in its header.
fn made_by() -> String {
    format!("mario-pca {}", env!("CARGO_PKG_VERSION"))
}

/// 64-bit FNV-1a: a save file's checksum, to tell a damaged file from a good one, and
/// the hash of every file's contents and of configurations elsewhere.
pub fn content_hash(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// A file written in pieces, put in place atomically by [`AtomicFile::commit`]: a
/// reader sees the old file or the new one, never half of one. Dropped without a commit,
/// it leaves nothing behind.
pub struct AtomicFile {
    path: PathBuf,
    out: std::io::BufWriter<tempfile::NamedTempFile>,
}

impl AtomicFile {
    /// Start writing `path` (its folder is created if missing).
    pub fn create(path: &Path) -> Result<AtomicFile, FileError> {
        let io = |error| FileError::Io {
            path: path.to_path_buf(),
            error,
        };
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        fs::create_dir_all(dir).map_err(io)?;
        let tmp = tempfile::NamedTempFile::new_in(dir).map_err(io)?;
        readable_by_all(tmp.as_file()).map_err(io)?;
        Ok(AtomicFile {
            path: path.to_path_buf(),
            out: std::io::BufWriter::with_capacity(1 << 16, tmp),
        })
    }

    pub fn write(&mut self, bytes: &[u8]) -> Result<(), FileError> {
        self.out.write_all(bytes).map_err(|error| FileError::Io {
            path: self.path.clone(),
            error,
        })
    }

    /// Flush, sync and rename into place.
    pub fn commit(self) -> Result<(), FileError> {
        self.put_in_place(true).map(drop)
    }

    /// Like [`AtomicFile::commit`], but leaves a file already at the path alone (another
    /// process's): whether this one was put there.
    pub fn commit_new(self) -> Result<bool, FileError> {
        self.put_in_place(false)
    }

    fn put_in_place(self, replace: bool) -> Result<bool, FileError> {
        let path = self.path;
        let io = |error| FileError::Io {
            path: path.clone(),
            error,
        };
        let tmp = self.out.into_inner().map_err(|e| io(e.into_error()))?;
        tmp.as_file().sync_all().map_err(io)?;
        if replace {
            tmp.persist(&path).map_err(|e| io(e.error))?;
        } else {
            match tmp.persist_noclobber(&path) {
                Err(e) if e.error.kind() == std::io::ErrorKind::AlreadyExists => return Ok(false),
                result => result.map_err(|e| io(e.error))?,
            };
        }
        // Make the rename itself durable where the platform allows it.
        if let Some(dir) = path.parent()
            && let Ok(d) = fs::File::open(if dir.as_os_str().is_empty() {
                Path::new(".")
            } else {
                dir
            })
        {
            let _ = d.sync_all();
        }
        Ok(true)
    }
}

/// Write `bytes` to `path` atomically (see [`AtomicFile`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), FileError> {
    let mut f = AtomicFile::create(path)?;
    f.write(bytes)?;
    f.commit()
}

/// Temporary files are private (0600); a save should be as readable as any file the
/// user makes, e.g. for a group sharing a cluster's results folder.
#[cfg(unix)]
fn readable_by_all(f: &fs::File) -> std::io::Result<()> {
    use std::os::unix::fs::PermissionsExt;
    f.set_permissions(fs::Permissions::from_mode(0o644))
}

#[cfg(not(unix))]
fn readable_by_all(_: &fs::File) -> std::io::Result<()> {
    Ok(())
}

/// Encode `body` behind a header of `kind`.
pub fn encode<T: Serialize>(kind: Kind, body: &T, path: &Path) -> Result<Vec<u8>, FileError> {
    let body = postcard::to_allocvec(body).map_err(|e| FileError::Encode {
        path: path.to_path_buf(),
        what: kind.name,
        detail: e.to_string(),
    })?;
    let made_by = made_by();
    let mut out = Vec::with_capacity(body.len() + 64);
    out.extend_from_slice(PREFIX);
    out.extend_from_slice(&kind.tag);
    out.extend_from_slice(&kind.version.to_le_bytes());
    out.extend_from_slice(&(made_by.len() as u16).to_le_bytes());
    out.extend_from_slice(made_by.as_bytes());
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    out.extend_from_slice(&content_hash(&body).to_le_bytes());
    out.extend_from_slice(&body);
    Ok(out)
}

/// Save `body` to `path` as a file of `kind`, atomically.
pub fn save<T: Serialize>(path: &Path, kind: Kind, body: &T) -> Result<(), FileError> {
    let bytes = encode(kind, body, path)?;
    write_atomic(path, &bytes)
}

/// What a file's header says.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Header {
    pub version: u16,
    pub made_by: String,
}

/// Decode a file of `kind` from its bytes; `path` is for messages.
pub fn decode<T: DeserializeOwned>(
    kind: Kind,
    bytes: &[u8],
    path: &Path,
) -> Result<(Header, T), FileError> {
    decode_versions(kind, kind.version, bytes, path, |_, body| {
        postcard::from_bytes(body)
    })
}

/// [`decode`] for a kind whose formats from `oldest` on are still read: `read` decodes
/// a body of the version the header names.
pub fn decode_versions<T>(
    kind: Kind,
    oldest: u16,
    bytes: &[u8],
    path: &Path,
    read: impl FnOnce(u16, &[u8]) -> Result<T, postcard::Error>,
) -> Result<(Header, T), FileError> {
    let path_buf = || path.to_path_buf();
    let truncated = |detail: &str| FileError::Truncated {
        path: path_buf(),
        detail: detail.to_string(),
    };
    if bytes.len() < 8 || &bytes[..4] != PREFIX || bytes[4..8] != kind.tag {
        return Err(FileError::Foreign {
            path: path_buf(),
            what: kind.name,
        });
    }
    let mut at = 8;
    let mut take = |n: usize, what: &str| -> Result<&[u8], FileError> {
        let piece = bytes
            .get(at..at + n)
            .ok_or_else(|| truncated(&format!("it ends inside the header's {what}")))?;
        at += n;
        Ok(piece)
    };
    let version = u16::from_le_bytes(take(2, "version")?.try_into().unwrap());
    if version > kind.version {
        return Err(FileError::Newer {
            path: path_buf(),
            what: kind.name,
            found: version,
            supported: kind.version,
        });
    }
    let made_by_len = u16::from_le_bytes(take(2, "writer")?.try_into().unwrap()) as usize;
    let made_by = String::from_utf8_lossy(take(made_by_len, "writer")?).into_owned();
    // Older bodies than `oldest` would not decode.
    if version < oldest {
        return Err(FileError::Older {
            path: path_buf(),
            what: kind.name,
            found: version,
            supported: oldest,
            made_by,
        });
    }
    let body_len = u64::from_le_bytes(take(8, "length")?.try_into().unwrap());
    let sum = u64::from_le_bytes(take(8, "checksum")?.try_into().unwrap());
    let body = &bytes[at..];
    if (body.len() as u64) < body_len {
        return Err(truncated(&format!(
            "{} of {body_len} body bytes present",
            body.len()
        )));
    }
    if body.len() as u64 > body_len || content_hash(body) != sum {
        return Err(FileError::Corrupted {
            path: path_buf(),
            detail: "its checksum does not match".into(),
        });
    }
    let value = read(version, body).map_err(|e| FileError::Corrupted {
        path: path_buf(),
        detail: format!("the body does not decode: {e}"),
    })?;
    Ok((Header { version, made_by }, value))
}

/// Load a file of `kind` from `path`.
pub fn load<T: DeserializeOwned>(path: &Path, kind: Kind) -> Result<(Header, T), FileError> {
    decode(kind, &read(path)?, path)
}

/// Load a file of `kind` from `path`, reading its formats from `oldest` on
/// ([`decode_versions`]).
pub fn load_versions<T>(
    path: &Path,
    kind: Kind,
    oldest: u16,
    read_body: impl FnOnce(u16, &[u8]) -> Result<T, postcard::Error>,
) -> Result<(Header, T), FileError> {
    decode_versions(kind, oldest, &read(path)?, path, read_body)
}

fn read(path: &Path) -> Result<Vec<u8>, FileError> {
    fs::read(path).map_err(|error| FileError::Io {
        path: path.to_path_buf(),
        error,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const KIND: Kind = Kind {
        tag: *b"TEST",
        version: 2,
        name: "test",
    };

    #[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    struct Body {
        numbers: Vec<u32>,
        name: String,
    }

    fn body() -> Body {
        Body {
            numbers: (0..100).collect(),
            name: "hello".into(),
        }
    }

    #[test]
    fn a_saved_file_loads_back() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub").join("x.bin");
        save(&path, KIND, &body()).unwrap();
        let (header, back): (Header, Body) = load(&path, KIND).unwrap();
        assert_eq!(back, body());
        assert_eq!(header.version, 2);
        assert!(header.made_by.starts_with("mario-pca "));
        // Overwriting leaves no temporary files behind.
        save(&path, KIND, &body()).unwrap();
        assert_eq!(fs::read_dir(path.parent().unwrap()).unwrap().count(), 1);
    }

    #[test]
    fn damaged_foreign_older_and_newer_files_are_told_apart() {
        let p = Path::new("saves/x.bin");
        let good = encode(KIND, &body(), p).unwrap();
        let err = |bytes: &[u8]| decode::<Body>(KIND, bytes, p).unwrap_err().to_string();

        assert!(
            err(b"hello world").contains("not a test file"),
            "{}",
            err(b"hello")
        );
        let other = Kind {
            tag: *b"OTHR",
            ..KIND
        };
        assert!(err(&encode(other, &body(), p).unwrap()).contains("not a test file"));
        for cut in [10, 20, good.len() - 1] {
            assert!(
                err(&good[..cut]).contains("truncated"),
                "{}",
                err(&good[..cut])
            );
        }
        let mut flipped = good.clone();
        *flipped.last_mut().unwrap() ^= 0xff;
        assert!(err(&flipped).contains("corrupted"));
        let mut longer = good.clone();
        longer.push(0);
        assert!(err(&longer).contains("corrupted"));
        let newer = Kind { version: 3, ..KIND };
        let e = err(&encode(newer, &body(), p).unwrap());
        assert!(e.contains("version 3 is newer"), "{e}");
        assert!(e.starts_with("saves/x.bin: "), "names the file: {e}");
        let older = Kind { version: 1, ..KIND };
        let e = err(&encode(older, &body(), p).unwrap());
        assert!(
            e.contains("version 1 is older than this program reads (2 or later)"),
            "{e}"
        );
        assert!(e.contains("written by mario-pca "), "{e}");
    }

    #[test]
    fn a_missing_file_names_the_path() {
        let e = load::<Body>(Path::new("/nonexistent/agent.bin"), KIND).unwrap_err();
        assert!(e.to_string().starts_with("/nonexistent/agent.bin: "));
    }
}
