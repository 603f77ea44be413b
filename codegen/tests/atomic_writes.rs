//! A codegen run that dies or fails while writing leaves every previous
//! generated file intact (`sync::apply` writes a temporary file in the same
//! directory and renames it over the target).
//!
//! The real binary runs under a file-size limit (`ulimit -f`, RLIMIT_FSIZE,
//! which binds root too) smaller than the kernel it writes:
//!
//! - with SIGXFSZ at its default action the kernel kills the process in the
//!   middle of the write (a real kill mid-run, no cleanup code runs);
//! - with SIGXFSZ ignored the write fails with EFBIG, the way a full disk
//!   fails, and codegen must report it and exit 1.
//!
//! In both cases the old kernel file must be byte-identical afterwards (and
//! `mod.rs`, small enough to be written before the limit bites, must be the
//! whole new version, never a part).
#![cfg(unix)]

use std::fs;
use std::path::Path;
use std::process::{Command, Output};

const FIXTURE: &str = include_str!("fixtures/ir/small_kernel.json");

/// The file-size limit, KiB: above `mod.rs` (4.1 KB with the kernel
/// registry) and below the kernel (7.8 KB).
const LIMIT_KIB: u32 = 6;

/// An IR dir with the fixture and an out dir generated from it; then the
/// fixture's doc is changed so the next run must rewrite the kernel file.
fn setup(dir: &Path) -> (String, String) {
    fs::create_dir(dir.join("ir")).unwrap();
    fs::write(dir.join("ir/small_kernel.json"), FIXTURE).unwrap();
    let first = codegen(dir, None, false);
    assert!(first.status.success(), "{}", stderr(&first));
    let old_kernel = fs::read_to_string(dir.join("out/small_kernel.rs")).unwrap();
    let old_index = fs::read_to_string(dir.join("out/mod.rs")).unwrap();
    let limit = LIMIT_KIB as usize * 1024;
    assert!(old_kernel.len() > limit, "the kernel must exceed the limit");
    assert!(old_index.len() < limit, "mod.rs must be under the limit");
    let changed = FIXTURE.replace("A small hand-written kernel", "A changed kernel");
    assert_ne!(changed, FIXTURE);
    fs::write(dir.join("ir/small_kernel.json"), changed).unwrap();
    (old_kernel, old_index)
}

/// Runs flightgen-codegen in `dir`, optionally under `ulimit -f` (KiB).
fn codegen(dir: &Path, limit_kib: Option<u32>, ignore_sigxfsz: bool) -> Output {
    let binary = env!("CARGO_BIN_EXE_flightgen-codegen");
    let trap = if ignore_sigxfsz { "trap '' XFSZ; " } else { "" };
    let limit = limit_kib.map_or(String::new(), |kib| format!("ulimit -f {kib}; "));
    Command::new("bash")
        .arg("-c")
        .arg(format!(
            "{trap}{limit}exec \"$0\" --ir-dir ir --out-dir out"
        ))
        .arg(binary)
        .current_dir(dir)
        .output()
        .expect("bash runs")
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|entry| entry.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    names
}

#[test]
fn killed_mid_write_leaves_the_previous_file_intact() {
    use std::os::unix::process::ExitStatusExt;
    let dir = tempfile::tempdir().unwrap();
    let (old_kernel, old_index) = setup(dir.path());

    let killed = codegen(dir.path(), Some(LIMIT_KIB), false);
    assert_eq!(
        killed.status.signal(),
        Some(25), // SIGXFSZ on Linux
        "expected a kill by SIGXFSZ: {:?} {}",
        killed.status,
        stderr(&killed)
    );
    let out = dir.path().join("out");
    assert_eq!(
        fs::read_to_string(out.join("small_kernel.rs")).unwrap(),
        old_kernel
    );
    // mod.rs (under the limit, written first) is whole: the new version.
    assert_eq!(
        fs::read_to_string(out.join("mod.rs")).unwrap(),
        old_index.replace("A small hand-written kernel", "A changed kernel")
    );
    // A killed process cannot remove its temporary file; it is a dot-file
    // that never ends in .rs, so neither cargo nor the next run reads it.
    for name in files_in(&out) {
        assert!(
            name == "mod.rs"
                || name == "small_kernel.rs"
                || (name.starts_with(".flightgen-codegen-") && name.ends_with(".tmp")),
            "unexpected {name}"
        );
    }

    // The next run, without the limit, completes the job.
    let again = codegen(dir.path(), None, false);
    assert!(again.status.success(), "{}", stderr(&again));
    let new_kernel = fs::read_to_string(out.join("small_kernel.rs")).unwrap();
    assert!(new_kernel.contains("A changed kernel"));
}

#[test]
fn a_failing_write_is_reported_and_leaves_the_previous_file_intact() {
    let dir = tempfile::tempdir().unwrap();
    let (old_kernel, old_index) = setup(dir.path());

    let failed = codegen(dir.path(), Some(LIMIT_KIB), true);
    let message = stderr(&failed);
    assert_eq!(failed.status.code(), Some(1), "{message}");
    assert!(
        message.starts_with("flightgen-codegen: out/small_kernel.rs: cannot write: File too large"),
        "{message}"
    );
    let out = dir.path().join("out");
    assert_eq!(
        fs::read_to_string(out.join("small_kernel.rs")).unwrap(),
        old_kernel
    );
    // mod.rs (under the limit, written first) is whole: the new version.
    assert_eq!(
        fs::read_to_string(out.join("mod.rs")).unwrap(),
        old_index.replace("A small hand-written kernel", "A changed kernel")
    );
    // The temporary file was removed on the error path.
    assert_eq!(files_in(&out), ["mod.rs", "small_kernel.rs"]);
}
