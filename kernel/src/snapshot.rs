//! Checkpoints: the state an analysis needs to go on, in a versioned binary file.
//!
//! Every component with history writes it through [`StateWriter`] and reads it back through
//! [`StateReader`] (the `save_state` / `restore_state` methods of [`crate::UniaxialMaterial`],
//! [`crate::Section`], [`crate::Element`] and [`crate::Integrator`]). Their defaults refuse
//! with [`StateError::Unsupported`] naming the component, so a checkpoint never silently loses
//! the history of a component that does not say how to keep it. The values are serialized
//! with serde ([`postcard`]: `f64` as its 8 little-endian bytes), so a restored state is
//! bit for bit the saved one and the analysis goes on exactly as if it had never stopped.
//!
//! Nonlinear algorithms and convergence tests keep nothing from one step to the next (their
//! work vectors are rebuilt at each step), so they have no state to save; a factorization an
//! analysis reuses across steps is saved as the matrix it factored and factored again on
//! restore ([`crate::analysis::AnalysisState`]).
//!
//! A file is a [`Header`] (magic, format version, seisfe version, model fingerprint) and a
//! body; [`encode`] / [`decode`] check the header, [`write_atomic`] writes a temporary file
//! in the target's folder, syncs it and renames it over the target.
//!
//! ```
//! use seisfe_kernel::snapshot::{decode, encode, SnapshotError};
//! let bytes = encode(42, &vec![1.0_f64, 2.0])?;
//! let body: Vec<f64> = decode(&bytes, 42)?;
//! assert_eq!(body, [1.0, 2.0]);
//! // a snapshot of another model is refused
//! assert!(matches!(decode::<Vec<f64>>(&bytes, 7), Err(SnapshotError::OtherModel { .. })));
//! # Ok::<(), SnapshotError>(())
//! ```

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::Path;
use thiserror::Error;

/// The first bytes of every snapshot file.
pub const MAGIC: [u8; 8] = *b"SEISFECK";
/// Version of the layout of snapshot files; a file of another version is refused.
pub const FORMAT_VERSION: u32 = 2;
/// The seisfe version that writes snapshots (a file of another version is refused: the
/// history variables of a component may change between versions).
pub const SEISFE_VERSION: &str = env!("CARGO_PKG_VERSION");

/// Error of saving or restoring one component's state.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum StateError {
    /// The component cannot save (or restore) its history.
    #[error("{component}: checkpoints are not supported (it does not save its history)")]
    Unsupported {
        /// Type name of the component.
        component: String,
    },
    /// The saved bytes do not decode as the component's state.
    #[error("{component}: saved state does not decode: {reason}")]
    Decode {
        /// Type name of the component (or the object being restored).
        component: String,
        /// What went wrong.
        reason: String,
    },
    /// The saved state belongs to a different object than the one restored.
    #[error("{object}: saved state is of {found}, the model has {expected}")]
    Mismatch {
        /// The object restored (e.g. `element 3`).
        object: String,
        /// What the model has.
        expected: String,
        /// What the snapshot holds.
        found: String,
    },
}

/// Error of reading or writing a snapshot file.
#[derive(Debug, Error)]
pub enum SnapshotError {
    /// The file does not start with [`MAGIC`].
    #[error("not a seisfe checkpoint (bad magic)")]
    NotASnapshot,
    /// The file has another [`FORMAT_VERSION`].
    #[error("checkpoint format version {found}, this seisfe reads version {expected}")]
    FormatVersion {
        /// Version in the file.
        found: u32,
        /// Version this build reads.
        expected: u32,
    },
    /// The file was written by another seisfe version.
    #[error("checkpoint written by seisfe {found}, this is seisfe {expected}")]
    OtherVersion {
        /// Version in the file.
        found: String,
        /// This build's version.
        expected: String,
    },
    /// The file is of another model (its fingerprint differs).
    #[error("checkpoint of another model (fingerprint {found:016x}, this model {expected:016x})")]
    OtherModel {
        /// Fingerprint in the file.
        found: u64,
        /// Fingerprint of the model being restored.
        expected: u64,
    },
    /// The file is truncated or corrupt.
    #[error("corrupt checkpoint: {0}")]
    Corrupt(String),
    /// A component's state.
    #[error(transparent)]
    State(#[from] StateError),
    /// Reading or writing the file.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The system's error.
        source: std::io::Error,
    },
}

/// Appends one component's history variables (serde values) to a byte buffer.
#[derive(Debug, Default)]
pub struct StateWriter {
    buf: Vec<u8>,
}

impl StateWriter {
    /// An empty writer.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends `value`.
    pub fn put<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), StateError> {
        let buf = std::mem::take(&mut self.buf);
        self.buf = postcard::to_extend(value, buf).map_err(|e| StateError::Decode {
            component: std::any::type_name::<T>().into(),
            reason: e.to_string(),
        })?;
        Ok(())
    }

    /// The bytes written.
    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }
}

/// Reads back what a [`StateWriter`] wrote, in the same order.
#[derive(Debug)]
pub struct StateReader<'a> {
    buf: &'a [u8],
    component: &'a str,
}

impl<'a> StateReader<'a> {
    /// A reader of `bytes`, the state of `component` (named in errors).
    pub fn new(bytes: &'a [u8], component: &'a str) -> Self {
        Self {
            buf: bytes,
            component,
        }
    }

    fn error(&self, reason: impl ToString) -> StateError {
        StateError::Decode {
            component: self.component.into(),
            reason: reason.to_string(),
        }
    }

    /// The next value.
    pub fn get<T: DeserializeOwned>(&mut self) -> Result<T, StateError> {
        let (value, rest) = postcard::take_from_bytes(self.buf).map_err(|e| self.error(e))?;
        self.buf = rest;
        Ok(value)
    }

    /// The next value, a sequence of `out.len()` numbers (written with `put(&slice[..])`),
    /// copied into `out`.
    pub fn get_into(&mut self, out: &mut [f64]) -> Result<(), StateError> {
        let v: Vec<f64> = self.get()?;
        if v.len() != out.len() {
            return Err(self.error(format!("{} values saved, {} expected", v.len(), out.len())));
        }
        out.copy_from_slice(&v);
        Ok(())
    }

    /// Checks that everything was read.
    pub fn finish(&self) -> Result<(), StateError> {
        if self.buf.is_empty() {
            Ok(())
        } else {
            Err(self.error(format!("{} bytes left over", self.buf.len())))
        }
    }
}

/// The refusal of a component that does not implement checkpoints.
pub fn unsupported(component: &str) -> StateError {
    StateError::Unsupported {
        component: component.into(),
    }
}

/// `save_state` and `restore_state` of a component whose history is the listed fields
/// (each a serde value), written and read in that order. Used inside the trait impl:
/// `seisfe_kernel::serde_state!(trial, committed);`.
#[macro_export]
macro_rules! serde_state {
    ($($field:ident),+ $(,)?) => {
        fn save_state(
            &self,
            w: &mut $crate::snapshot::StateWriter,
        ) -> ::std::result::Result<(), $crate::snapshot::StateError> {
            $( w.put(&self.$field)?; )+
            Ok(())
        }
        fn restore_state(
            &mut self,
            r: &mut $crate::snapshot::StateReader<'_>,
        ) -> ::std::result::Result<(), $crate::snapshot::StateError> {
            $( self.$field = r.get()?; )+
            Ok(())
        }
    };
}

/// `save_state` and `restore_state` of a component without history (its response depends
/// on the trial input alone).
#[macro_export]
macro_rules! no_state {
    () => {
        fn save_state(
            &self,
            _w: &mut $crate::snapshot::StateWriter,
        ) -> ::std::result::Result<(), $crate::snapshot::StateError> {
            Ok(())
        }
        fn restore_state(
            &mut self,
            _r: &mut $crate::snapshot::StateReader<'_>,
        ) -> ::std::result::Result<(), $crate::snapshot::StateError> {
            Ok(())
        }
    };
}

/// One component's saved state: its tag (0 where it has none), its type name and its bytes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComponentState {
    /// User tag.
    pub tag: u32,
    /// Type name (checked on restore).
    pub kind: String,
    /// What its `save_state` wrote.
    pub bytes: Vec<u8>,
}

impl ComponentState {
    /// Checks that the saved state is of `object`, with `tag` and type `kind`, and returns
    /// its reader.
    pub fn reader<'a>(
        &'a self,
        object: &str,
        tag: u32,
        kind: &'a str,
    ) -> Result<StateReader<'a>, StateError> {
        if self.tag != tag || self.kind != kind {
            return Err(StateError::Mismatch {
                object: object.into(),
                expected: format!("{kind} {tag}"),
                found: format!("{} {}", self.kind, self.tag),
            });
        }
        Ok(StateReader::new(&self.bytes, kind))
    }
}

/// A 64-bit FNV-1a hash, stable across builds and platforms (model fingerprints).
#[derive(Clone, Copy, Debug)]
pub struct Fingerprint(u64);

impl Default for Fingerprint {
    fn default() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
}

impl Fingerprint {
    /// Adds bytes.
    pub fn bytes(&mut self, bytes: &[u8]) -> &mut Self {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
        self
    }
    /// Adds a number.
    pub fn u64(&mut self, v: u64) -> &mut Self {
        self.bytes(&v.to_le_bytes())
    }
    /// Adds a string (with its length, so that concatenations differ).
    pub fn str(&mut self, s: &str) -> &mut Self {
        self.u64(s.len() as u64).bytes(s.as_bytes())
    }
    /// The hash.
    pub fn finish(&self) -> u64 {
        self.0
    }
}

/// The header of a snapshot file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// [`MAGIC`].
    pub magic: [u8; 8],
    /// [`FORMAT_VERSION`].
    pub format_version: u32,
    /// [`SEISFE_VERSION`].
    pub seisfe_version: String,
    /// The model's fingerprint (e.g. [`crate::Domain::fingerprint`]).
    pub fingerprint: u64,
}

/// A snapshot file's bytes: the header for a model with `fingerprint`, then `body`.
pub fn encode<B: Serialize>(fingerprint: u64, body: &B) -> Result<Vec<u8>, SnapshotError> {
    let header = Header {
        magic: MAGIC,
        format_version: FORMAT_VERSION,
        seisfe_version: SEISFE_VERSION.into(),
        fingerprint,
    };
    let corrupt = |e: postcard::Error| SnapshotError::Corrupt(e.to_string());
    let bytes = postcard::to_stdvec(&header).map_err(corrupt)?;
    postcard::to_extend(body, bytes).map_err(corrupt)
}

/// The header of a snapshot file's bytes, checked for magic, format and seisfe version,
/// and the bytes after it.
pub fn read_header(bytes: &[u8]) -> Result<(Header, &[u8]), SnapshotError> {
    if bytes.len() < MAGIC.len() || bytes[..MAGIC.len()] != MAGIC {
        return Err(SnapshotError::NotASnapshot);
    }
    let (header, rest): (Header, _) =
        postcard::take_from_bytes(bytes).map_err(|e| SnapshotError::Corrupt(e.to_string()))?;
    if header.format_version != FORMAT_VERSION {
        return Err(SnapshotError::FormatVersion {
            found: header.format_version,
            expected: FORMAT_VERSION,
        });
    }
    if header.seisfe_version != SEISFE_VERSION {
        return Err(SnapshotError::OtherVersion {
            found: header.seisfe_version,
            expected: SEISFE_VERSION.into(),
        });
    }
    Ok((header, rest))
}

/// The body of a snapshot file's bytes, after checking its header against this seisfe and
/// the model with `fingerprint`.
pub fn decode<B: DeserializeOwned>(bytes: &[u8], fingerprint: u64) -> Result<B, SnapshotError> {
    let (header, body) = decode_any(bytes)?;
    check_model(&header, fingerprint)?;
    Ok(body)
}

/// Refuses a snapshot whose header is of a model with another fingerprint.
pub fn check_model(header: &Header, fingerprint: u64) -> Result<(), SnapshotError> {
    if header.fingerprint == fingerprint {
        Ok(())
    } else {
        Err(SnapshotError::OtherModel {
            found: header.fingerprint,
            expected: fingerprint,
        })
    }
}

/// The header and body of a snapshot file's bytes, the header checked for magic, format
/// and seisfe version but not for the model: for a front end that needs the body before
/// the model is built (and then calls [`check_model`]).
pub fn decode_any<B: DeserializeOwned>(bytes: &[u8]) -> Result<(Header, B), SnapshotError> {
    let (header, rest) = read_header(bytes)?;
    let (body, rest) =
        postcard::take_from_bytes(rest).map_err(|e| SnapshotError::Corrupt(e.to_string()))?;
    if !rest.is_empty() {
        return Err(SnapshotError::Corrupt(format!(
            "{} bytes after the body",
            rest.len()
        )));
    }
    Ok((header, body))
}

/// Writes `bytes` to `path` atomically: a temporary file in the same folder, written and
/// synced, renamed over `path`, and the folder synced, so that `path` always holds a whole
/// snapshot (the old or the new one) whenever the process is killed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), SnapshotError> {
    let io = |source| SnapshotError::Io {
        path: path.display().to_string(),
        source,
    };
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tmp.{}", std::process::id()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        drop(f);
        std::fs::rename(&tmp, path)?;
        // the rename itself survives a crash once the folder is synced
        if let Ok(d) = std::fs::File::open(dir) {
            let _ = d.sync_all();
        }
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(io)
}

/// Reads a snapshot file.
pub fn read(path: &Path) -> Result<Vec<u8>, SnapshotError> {
    std::fs::read(path).map_err(|source| SnapshotError::Io {
        path: path.display().to_string(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_checks_refuse_other_files() {
        let bytes = encode(1, &3.5_f64).unwrap();
        assert_eq!(decode::<f64>(&bytes, 1).unwrap(), 3.5);
        assert!(matches!(
            decode::<f64>(b"hello world", 1),
            Err(SnapshotError::NotASnapshot)
        ));
        assert!(matches!(
            decode::<f64>(&bytes[..bytes.len() - 2], 1),
            Err(SnapshotError::Corrupt(_))
        ));
        // another seisfe version: a header with another version string
        let other = Header {
            magic: MAGIC,
            format_version: FORMAT_VERSION,
            seisfe_version: "0.0.0-other".into(),
            fingerprint: 1,
        };
        let bytes = postcard::to_extend(&3.5_f64, postcard::to_stdvec(&other).unwrap()).unwrap();
        let e = decode::<f64>(&bytes, 1).unwrap_err();
        assert!(e.to_string().contains("seisfe 0.0.0-other"), "{e}");
    }

    #[test]
    fn reader_reads_back_in_order_and_checks_lengths() {
        let mut w = StateWriter::new();
        w.put(&1.5_f64).unwrap();
        w.put(&[1.0, 2.0, 3.0][..]).unwrap();
        w.put(&Some(true)).unwrap();
        let bytes = w.into_bytes();
        let mut r = StateReader::new(&bytes, "test");
        assert_eq!(r.get::<f64>().unwrap().to_bits(), 1.5_f64.to_bits());
        let mut out = [0.0; 2];
        assert!(r.get_into(&mut out).is_err());
        let mut r = StateReader::new(&bytes, "test");
        r.get::<f64>().unwrap();
        let mut out = [0.0; 3];
        r.get_into(&mut out).unwrap();
        assert_eq!(out, [1.0, 2.0, 3.0]);
        assert!(r.finish().is_err());
        assert_eq!(r.get::<Option<bool>>().unwrap(), Some(true));
        r.finish().unwrap();
    }

    #[test]
    fn atomic_write_replaces_the_file() {
        let dir = std::env::temp_dir().join(format!("seisfe-snap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("a.ck");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(read(&p).unwrap(), b"two");
        // no temporary file left behind
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
