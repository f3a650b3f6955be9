//! Why an FMU or a description file could not be written: the library to
//! pack is not built (build it, then try again), or the file system or the
//! zip writer refused (a path or a disk to look at). The Display texts are
//! the messages `package` has always printed.

use std::error::Error;
use std::fmt;
use std::io;
use std::path::PathBuf;

#[derive(Debug)]
pub enum PackError {
    /// The library to pack does not exist; `build` is the command that
    /// makes it (e.g. `cargo build --release`).
    NotBuilt { library: PathBuf, build: String },
    /// A file could not be read (the library to pack).
    Read { path: PathBuf, source: io::Error },
    /// A file or folder could not be created.
    Create { path: PathBuf, source: io::Error },
    /// A folder could not be listed, a file not written or removed.
    Write { path: PathBuf, source: io::Error },
    /// The zip writer failed on the archive `path`.
    Zip {
        path: PathBuf,
        source: zip::result::ZipError,
    },
}

impl fmt::Display for PackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PackError::NotBuilt { library, build } => {
                write!(f, "{} not found: run `{build}` first", library.display())
            }
            PackError::Read { path, source } => {
                write!(f, "cannot read {}: {source}", path.display())
            }
            PackError::Create { path, source } => {
                write!(f, "cannot create {}: {source}", path.display())
            }
            PackError::Write { path, source } => write!(f, "{}: {source}", path.display()),
            PackError::Zip { path, source } => write!(f, "{}: {source}", path.display()),
        }
    }
}

impl Error for PackError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            PackError::NotBuilt { .. } => None,
            PackError::Read { source, .. }
            | PackError::Create { source, .. }
            | PackError::Write { source, .. } => Some(source),
            PackError::Zip { source, .. } => Some(source),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_file_and_what_to_do() {
        let e = PackError::NotBuilt {
            library: "target/release/libm.so".into(),
            build: "cargo build --release".into(),
        };
        assert_eq!(
            e.to_string(),
            "target/release/libm.so not found: run `cargo build --release` first"
        );
        let e = PackError::Read {
            path: "lib.so".into(),
            source: io::Error::new(io::ErrorKind::NotFound, "gone"),
        };
        assert_eq!(e.to_string(), "cannot read lib.so: gone");
        assert!(e.source().is_some());
    }
}
