//! Output files, written atomically: into a temporary file in the target's
//! directory, then renamed over it. A failed run leaves an existing file as
//! it was, and a reader never sees half a file.

use std::io::Write;
use std::path::Path;

use crate::Failure;

fn directory_of(path: &Path) -> &Path {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    }
}

/// The error names the destination the user gave, never the temporary file
/// (whose name tempfile's errors carry): the kind of failure, in words, or
/// the missing directory.
fn write_failure(path: &Path, error: &std::io::Error) -> Failure {
    let directory = directory_of(path);
    if path.is_dir() {
        return Failure::Input(format!(
            "cannot write {}: it is a directory. Fix: name a file, e.g. {}",
            path.display(),
            path.join("out").display()
        ));
    }
    if !directory.is_dir() {
        return Failure::Input(format!(
            "cannot write {}: the directory {} does not exist. Fix: create it, or give a path in an existing directory",
            path.display(),
            directory.display()
        ));
    }
    Failure::Input(format!(
        "cannot write {}: {}. Fix: check that {} is writable",
        path.display(),
        std::io::Error::from(error.kind()),
        directory.display()
    ))
}

/// Writes `contents` to `path` atomically.
pub fn write_atomically(path: &Path, contents: &[u8]) -> Result<(), Failure> {
    let mut file =
        tempfile::NamedTempFile::new_in(directory_of(path)).map_err(|e| write_failure(path, &e))?;
    file.write_all(contents)
        .and_then(|()| file.flush())
        .map_err(|e| write_failure(path, &e))?;
    readable(file.as_file());
    file.persist(path)
        .map_err(|e| write_failure(path, &e.error))?;
    Ok(())
}

/// Temporary files are created private (0600); an output file is for
/// reading, like any file the user's tools write (0644).
fn readable(file: &std::fs::File) {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // Best effort: a file system without Unix permissions keeps its own.
        let _ = file.set_permissions(std::fs::Permissions::from_mode(0o644));
    }
    #[cfg(not(unix))]
    let _ = file;
}

/// Renders a PNG with `draw` (which gets a temporary `.png` path in the
/// target's directory, so the encoder picks PNG), then renames it to `path`.
pub fn write_png_atomically(
    path: &Path,
    draw: impl FnOnce(&Path) -> Result<(), String>,
) -> Result<(), Failure> {
    let file = tempfile::Builder::new()
        .prefix(".flightgen-plot-")
        .suffix(".png")
        .tempfile_in(directory_of(path))
        .map_err(|e| write_failure(path, &e))?;
    draw(file.path()).map_err(|e| Failure::Analysis(format!("cannot draw the plot: {e}")))?;
    readable(file.as_file());
    file.persist(path)
        .map_err(|e| write_failure(path, &e.error))?;
    Ok(())
}

/// Writes the report to standard output; false when that failed. A reader
/// that stops early (`| head`) closes the pipe: that ends the output, not
/// the run, so it is no failure.
pub fn print_stdout(text: &str) -> bool {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => true,
        Err(error) if error.kind() == std::io::ErrorKind::BrokenPipe => true,
        Err(error) => {
            eprintln!("error: cannot write to standard output: {error}");
            false
        }
    }
}
