//! Reading and writing the user's files safely, and naming them in messages.
//!
//! Reads refuse FIFOs, devices and directories before opening them (a FIFO would block
//! for ever, `/dev/zero` never ends) and read at most a cap. Writes go to a temporary
//! file beside the target, renamed over it only once complete, so a failed write never
//! leaves a truncated file; they never overwrite an input, replace an existing file
//! only when forced, and never write through a symbolic link.
//!
//! [`Spec::load`](crate::Spec::load) reads through [`read_capped`] and
//! [`Builder`](crate::build::Builder) writes through [`write_file`]; the `bt-synth`
//! command reads its tree files and writes its outputs through them too.

use std::fs::{self, File, OpenOptions};
use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};

use crate::error::{Error, ErrorKind, Location, Result};

/// The name messages show for `path`: relative to the current directory when it lies
/// under it, else as given.
#[must_use]
pub fn display_name(path: &Path) -> String {
    if path.is_relative() {
        return path.display().to_string();
    }
    let normal = normalize(path);
    if let Ok(cwd) = std::env::current_dir() {
        let canonical = cwd.canonicalize().ok();
        for base in std::iter::once(&cwd).chain(canonical.as_ref()) {
            if let Ok(rel) = normal.strip_prefix(normalize(base)) {
                if !rel.as_os_str().is_empty() {
                    return rel.display().to_string();
                }
            }
        }
    }
    path.display().to_string()
}

/// `path` with `.` and `..` resolved lexically, so that `cwd/../x` does not count as
/// inside `cwd`. (Symlinks may make this differ from the filesystem's view; it only
/// chooses a display name.)
fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    out
}

/// What a file that is not a regular file is, for messages.
fn kind_of(meta: &fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a directory";
    }
    if t.is_symlink() {
        return "a symbolic link";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_socket() {
            return "a socket";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
    }
    "not a regular file"
}

/// The error for a file over its size cap, located at its start.
fn too_big(name: &str, what: &str, size: Option<u64>, cap: u64) -> Error {
    let size = size.map_or_else(|| "more than that".to_string(), |s| format!("{s} bytes"));
    Error::new(
        ErrorKind::Limit,
        format!("the {what} `{name}` is {size}; at most {cap} bytes are read"),
    )
    .at(Location {
        file: name.to_string(),
        line: 1,
        column: 1,
        snippet: String::new(),
    })
}

/// The contents of the regular file at `path` (named `name` in messages, a `what` such
/// as "spec"), at most `cap` bytes. FIFOs, devices and directories are refused without
/// being opened, a file over `cap` without being read.
pub fn read_capped(path: &Path, name: &str, what: &str, cap: u64) -> Result<Vec<u8>> {
    let io =
        |e: std::io::Error| Error::new(ErrorKind::Io, format!("cannot read {what} `{name}`: {e}"));
    let check = |meta: &fs::Metadata| {
        if !meta.is_file() {
            return Err(Error::new(
                ErrorKind::Io,
                format!("cannot read {what} `{name}`: it is {}", kind_of(meta)),
            )
            .with_help(format!("give the {what} as a regular file")));
        }
        if meta.len() > cap {
            return Err(too_big(name, what, Some(meta.len()), cap));
        }
        Ok(())
    };
    check(&fs::metadata(path).map_err(io)?)?;
    let file = File::open(path).map_err(io)?;
    // The path may have been swapped between the two looks; the open file is what counts.
    check(&file.metadata().map_err(io)?)?;
    let mut bytes = Vec::new();
    file.take(cap + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > cap {
        return Err(too_big(name, what, None, cap));
    }
    Ok(bytes)
}

/// Whether `a` and `b` name the same existing file.
fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(x), Ok(y)) = (fs::metadata(a), fs::metadata(b)) {
            return x.dev() == y.dev() && x.ino() == y.ino();
        }
    }
    matches!((a.canonicalize(), b.canonicalize()), (Ok(x), Ok(y)) if x == y)
}

/// Write `bytes` to `target` through a temporary file beside it, renamed over it once
/// complete. Refuses a target that is one of `inputs` (even when `force`d), that is not
/// a regular file, or that exists (a regular file or a symbolic link) unless `force`;
/// a forced symbolic link is replaced, never written through.
pub fn write_file(target: &Path, bytes: &[u8], force: bool, inputs: &[&Path]) -> Result<()> {
    let name = display_name(target);
    let refuse = |why: String, help: &str| {
        let e = Error::new(ErrorKind::Io, format!("refusing to write `{name}`: {why}"));
        if help.is_empty() {
            e
        } else {
            e.with_help(help.to_string())
        }
    };
    let io = |e: std::io::Error| Error::new(ErrorKind::Io, format!("cannot write `{name}`: {e}"));
    if let Some(input) = inputs.iter().find(|i| same_file(target, i)) {
        return Err(refuse(
            format!("it is the input `{}`", display_name(input)),
            "choose another output file",
        ));
    }
    let mut permissions = None;
    match fs::symlink_metadata(target) {
        Ok(meta) if meta.file_type().is_symlink() => {
            if !force {
                return Err(refuse(
                    "it is a symbolic link".to_string(),
                    "give --force to replace the link itself (its target is left alone)",
                ));
            }
        }
        Ok(meta) if !meta.is_file() => {
            return Err(refuse(format!("it is {}", kind_of(&meta)), ""));
        }
        Ok(meta) => {
            if !force {
                return Err(refuse(
                    "the file exists".to_string(),
                    "give --force to replace it",
                ));
            }
            permissions = Some(meta.permissions());
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(io(e)),
    }
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let file_name = target
        .file_name()
        .ok_or_else(|| refuse("it names no file".to_string(), ""))?
        .to_string_lossy()
        .into_owned();
    let (temp, mut file) = temp_file(&dir, &file_name).map_err(io)?;
    let written = (|| {
        file.write_all(bytes)?;
        if let Some(p) = permissions {
            file.set_permissions(p)?;
        }
        file.sync_all()?;
        drop(file);
        fs::rename(&temp, target)
    })();
    if let Err(e) = written {
        let _ = fs::remove_file(&temp);
        return Err(io(e));
    }
    Ok(())
}

/// A new file in `dir` named after `file_name`, created exclusively (never an existing
/// file or link).
fn temp_file(dir: &Path, file_name: &str) -> std::io::Result<(PathBuf, File)> {
    let mut n = 0u32;
    loop {
        let temp = dir.join(format!(".{file_name}.{}.{n}.tmp", std::process::id()));
        match OpenOptions::new().write(true).create_new(true).open(&temp) {
            Ok(f) => return Ok((temp, f)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && n < 100 => n += 1,
            Err(e) => return Err(e),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("bt-files-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn display_names_are_relative_under_the_cwd_else_as_given() {
        assert_eq!(display_name(Path::new("specs/a.toml")), "specs/a.toml");
        let cwd = std::env::current_dir().unwrap();
        assert_eq!(display_name(&cwd.join("x/b.toml")), "x/b.toml");
        assert_eq!(display_name(&cwd.join("./x/./e.toml")), "x/e.toml");
        assert_eq!(
            display_name(Path::new("/nowhere/else/c.toml")),
            "/nowhere/else/c.toml"
        );
    }

    #[test]
    fn reads_refuse_directories_and_oversized_files() {
        let dir = scratch("read");
        let e = read_capped(&dir, "d", "spec", 10).unwrap_err();
        assert!(e.message.contains("it is a directory"), "{e}");
        let f = dir.join("big");
        fs::write(&f, [b'x'; 11]).unwrap();
        let e = read_capped(&f, "big", "spec", 10).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Limit);
        assert_eq!(e.position().as_deref(), Some("big:1:1"));
        assert!(e.message.contains("11 bytes; at most 10"), "{e}");
        assert_eq!(read_capped(&f, "big", "spec", 11).unwrap().len(), 11);
    }

    #[cfg(unix)]
    #[test]
    fn reads_refuse_devices_without_reading() {
        let e = read_capped(Path::new("/dev/zero"), "/dev/zero", "spec", 10).unwrap_err();
        assert!(e.message.contains("it is a device"), "{e}");
    }

    #[test]
    fn writes_refuse_inputs_and_existing_files_unless_forced() {
        let dir = scratch("write");
        let input = dir.join("spec.toml");
        fs::write(&input, "old").unwrap();
        let e = write_file(&input, b"new", true, &[&input]).unwrap_err();
        assert!(e.message.contains("it is the input"), "{e}");
        let out = dir.join("out.pml");
        write_file(&out, b"one", false, &[&input]).unwrap();
        let e = write_file(&out, b"two", false, &[&input]).unwrap_err();
        assert!(e.message.contains("exists"), "{e}");
        write_file(&out, b"two", true, &[&input]).unwrap();
        assert_eq!(fs::read(&out).unwrap(), b"two");
        assert_eq!(fs::read(&input).unwrap(), b"old");
        // Nothing is left beside the target.
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
    }

    #[cfg(unix)]
    #[test]
    fn writes_never_go_through_a_symbolic_link() {
        let dir = scratch("link");
        let victim = dir.join("victim");
        fs::write(&victim, "keep").unwrap();
        let link = dir.join("link");
        std::os::unix::fs::symlink(&victim, &link).unwrap();
        let e = write_file(&link, b"x", false, &[]).unwrap_err();
        assert!(e.message.contains("symbolic link"), "{e}");
        write_file(&link, b"x", true, &[]).unwrap();
        assert_eq!(fs::read(&victim).unwrap(), b"keep");
        assert_eq!(fs::read(&link).unwrap(), b"x");
        assert!(!fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        // A link to an input is the input.
        std::os::unix::fs::symlink(&victim, dir.join("l2")).unwrap();
        let e = write_file(&dir.join("l2"), b"x", true, &[&victim]).unwrap_err();
        assert!(e.message.contains("it is the input"), "{e}");
    }

    #[test]
    fn a_failed_write_leaves_the_old_file() {
        let dir = scratch("fail");
        let out = dir.join("missing-dir").join("out");
        assert!(write_file(&out, b"x", true, &[]).is_err());
        assert!(!out.exists());
    }
}
