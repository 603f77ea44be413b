//! Bringing an output directory in line with freshly generated files.
//!
//! [`plan`] compares what is on disk with what was generated, without
//! touching anything; [`apply`] carries the plan out. The binary's `--check`
//! mode is `plan` alone.
//!
//! Only files whose contents change are written, so unchanged files keep
//! their modification times (and cargo does not rebuild for nothing). Each
//! write goes to a temporary file in the same directory which is then renamed
//! over the target, so a reader never sees a half-written file. A `.rs` file
//! that starts with [`GENERATED_MARKER`] but is no longer generated (its IR
//! file is gone) is removed; files without the marker are never touched.

use std::fs;
use std::io::Write;
use std::path::Path;

use crate::{CodegenError, GeneratedFile, GENERATED_MARKER};

/// One difference between the output directory and the generated files.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Change {
    /// The file does not exist yet.
    Create(GeneratedFile),
    /// The file exists with other contents.
    Update(GeneratedFile),
    /// A generated file (by its marker) that nothing generates any more.
    Remove(String),
}

impl Change {
    /// The file name the change is about.
    pub fn file_name(&self) -> &str {
        match self {
            Change::Create(file) | Change::Update(file) => &file.file_name,
            Change::Remove(name) => name,
        }
    }

    /// `missing`, `stale` or `extra`: what the change means for `--check`.
    pub fn problem(&self) -> &'static str {
        match self {
            Change::Create(_) => "missing",
            Change::Update(_) => "stale",
            Change::Remove(_) => "extra (its IR file is gone)",
        }
    }
}

/// What it takes to make `out_dir` hold exactly `files` (plus any files that
/// are not generated). Changes are sorted by file name.
pub fn plan(out_dir: &Path, files: &[GeneratedFile]) -> Result<Vec<Change>, CodegenError> {
    let shown = |name: &str| out_dir.join(name).display().to_string();
    let mut changes = Vec::new();
    for file in files {
        let path = out_dir.join(&file.file_name);
        match fs::read(&path) {
            Ok(existing) if existing == file.contents.as_bytes() => {}
            Ok(_) => changes.push(Change::Update(file.clone())),
            Err(error) if error.kind() == std::io::ErrorKind::NotFound => {
                changes.push(Change::Create(file.clone()))
            }
            Err(error) => return Err(CodegenError::io(&shown(&file.file_name), "read", &error)),
        }
    }
    let entries = match fs::read_dir(out_dir) {
        Ok(entries) => entries,
        Err(error) if error.kind() == std::io::ErrorKind::NotFound => return Ok(changes),
        Err(error) => {
            return Err(CodegenError::io(
                &out_dir.display().to_string(),
                "read the output directory",
                &error,
            ))
        }
    };
    for entry in entries {
        let entry = entry.map_err(|error| {
            CodegenError::io(
                &out_dir.display().to_string(),
                "read the output directory",
                &error,
            )
        })?;
        let Some(name) = entry.file_name().to_str().map(str::to_owned) else {
            continue;
        };
        if !name.ends_with(".rs")
            || files.iter().any(|file| file.file_name == name)
            || !entry.path().is_file()
        {
            continue;
        }
        let contents = fs::read(entry.path())
            .map_err(|error| CodegenError::io(&shown(&name), "read", &error))?;
        if contents.starts_with(GENERATED_MARKER.as_bytes()) {
            changes.push(Change::Remove(name));
        }
    }
    changes.sort_by(|a, b| a.file_name().cmp(b.file_name()));
    Ok(changes)
}

/// Carries out `changes` in `out_dir`, creating the directory if needed.
pub fn apply(out_dir: &Path, changes: &[Change]) -> Result<(), CodegenError> {
    let shown = |name: &str| out_dir.join(name).display().to_string();
    if !changes.is_empty() {
        fs::create_dir_all(out_dir).map_err(|error| {
            CodegenError::io(
                &out_dir.display().to_string(),
                "create the output directory",
                &error,
            )
        })?;
    }
    for change in changes {
        match change {
            Change::Create(file) | Change::Update(file) => write_atomically(out_dir, file)
                .map_err(|error| CodegenError::io(&shown(&file.file_name), "write", &error))?,
            Change::Remove(name) => fs::remove_file(out_dir.join(name))
                .map_err(|error| CodegenError::io(&shown(name), "remove", &error))?,
        }
    }
    Ok(())
}

/// Writes `file` into `dir` through a temporary file and a rename.
fn write_atomically(dir: &Path, file: &GeneratedFile) -> std::io::Result<()> {
    let target = dir.join(&file.file_name);
    let mut temporary = tempfile::Builder::new()
        .prefix(".flightgen-codegen-")
        .suffix(".tmp")
        .tempfile_in(dir)?;
    temporary.write_all(file.contents.as_bytes())?;
    // Temporary files are private (0600); a generated file should look like
    // any other source file, or keep the permissions it had.
    let permissions = match fs::metadata(&target) {
        Ok(metadata) => metadata.permissions(),
        Err(_) => default_permissions(temporary.as_file().metadata()?.permissions()),
    };
    temporary.as_file().set_permissions(permissions)?;
    temporary.as_file().sync_all()?;
    temporary.persist(&target).map_err(|error| error.error)?;
    Ok(())
}

#[cfg(unix)]
fn default_permissions(_: fs::Permissions) -> fs::Permissions {
    use std::os::unix::fs::PermissionsExt;
    fs::Permissions::from_mode(0o644)
}

#[cfg(not(unix))]
fn default_permissions(permissions: fs::Permissions) -> fs::Permissions {
    permissions
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str, contents: &str) -> GeneratedFile {
        GeneratedFile {
            file_name: name.to_owned(),
            contents: contents.to_owned(),
        }
    }

    #[test]
    fn plans_and_applies_changes() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path();
        fs::write(path.join("same.rs"), "same").unwrap();
        fs::write(path.join("old.rs"), "old").unwrap();
        fs::write(
            path.join("gone.rs"),
            format!("{GENERATED_MARKER} from ir/gone.json\n"),
        )
        .unwrap();
        fs::write(path.join("hand_written.rs"), "// mine\n").unwrap();
        fs::write(path.join("notes.txt"), format!("{GENERATED_MARKER}\n")).unwrap();
        let files = [
            file("new.rs", "new"),
            file("old.rs", "updated"),
            file("same.rs", "same"),
        ];

        let changes = plan(path, &files).unwrap();
        let summary: Vec<(&str, &str)> = changes
            .iter()
            .map(|c| (c.file_name(), c.problem()))
            .collect();
        assert_eq!(
            summary,
            [
                ("gone.rs", "extra (its IR file is gone)"),
                ("new.rs", "missing"),
                ("old.rs", "stale")
            ]
        );

        let before = fs::metadata(path.join("same.rs"))
            .unwrap()
            .modified()
            .unwrap();
        apply(path, &changes).unwrap();
        assert_eq!(fs::read_to_string(path.join("new.rs")).unwrap(), "new");
        assert_eq!(fs::read_to_string(path.join("old.rs")).unwrap(), "updated");
        assert!(!path.join("gone.rs").exists());
        assert!(path.join("hand_written.rs").exists());
        assert!(path.join("notes.txt").exists());
        assert_eq!(
            fs::metadata(path.join("same.rs"))
                .unwrap()
                .modified()
                .unwrap(),
            before
        );
        assert_eq!(plan(path, &files).unwrap(), []);
        let leftovers: Vec<_> = fs::read_dir(path)
            .unwrap()
            .filter_map(|entry| entry.ok()?.file_name().into_string().ok())
            .filter(|name| name.ends_with(".tmp"))
            .collect();
        assert!(leftovers.is_empty(), "{leftovers:?}");
    }

    #[cfg(unix)]
    #[test]
    fn new_files_are_world_readable() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        apply(dir.path(), &[Change::Create(file("a.rs", "a"))]).unwrap();
        let mode = fs::metadata(dir.path().join("a.rs"))
            .unwrap()
            .permissions()
            .mode();
        assert_eq!(mode & 0o777, 0o644);
    }

    #[test]
    fn missing_directory_means_everything_is_missing() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("not/yet");
        let changes = plan(&out, &[file("a.rs", "a")]).unwrap();
        assert_eq!(changes, [Change::Create(file("a.rs", "a"))]);
        apply(&out, &changes).unwrap();
        assert_eq!(fs::read_to_string(out.join("a.rs")).unwrap(), "a");
    }
}
