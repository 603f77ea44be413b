//! The source of every generated kernel, as codegen makes it from `ir/`, kept
//! as an insta snapshot: a change to the model, the IR or codegen shows up in
//! review as a diff of the emitted Rust.
//!
//! Accept a reviewed change with `INSTA_UPDATE=always cargo test -p
//! flightgen-tests --test kernel_snapshots` (or `cargo insta review`).

use std::collections::BTreeSet;
use std::fs;

use flightgen_codegen::{generate_all, Options};
use flightgen_tests::repo_root;

/// The snapshot name of a generated file: its name without `.rs`.
fn snapshot_name(file_name: &str) -> &str {
    file_name.strip_suffix(".rs").unwrap_or(file_name)
}

#[test]
fn generated_kernel_sources() {
    let files = generate_all(&repo_root().join("ir"), &Options::default())
        .unwrap_or_else(|error| panic!("codegen failed on ir/: {error}"));
    assert!(!files.is_empty(), "codegen produced nothing");

    for file in &files {
        insta::assert_snapshot!(snapshot_name(&file.file_name), file.contents);
    }

    // A kernel that was removed must take its snapshot with it.
    let expected: BTreeSet<String> = files
        .iter()
        .map(|file| format!("kernel_snapshots__{}.snap", snapshot_name(&file.file_name)))
        .collect();
    let snapshots = repo_root().join("tests/tests/snapshots");
    let stored: BTreeSet<String> = fs::read_dir(&snapshots)
        .expect("tests/tests/snapshots/ is readable")
        .map(|entry| {
            entry
                .expect("directory entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .filter(|name| name.starts_with("kernel_snapshots__") && name.ends_with(".snap"))
        .collect();
    let orphans: Vec<_> = stored.difference(&expected).collect();
    assert!(
        orphans.is_empty(),
        "snapshots of kernels that no longer exist: {orphans:?}"
    );
}
