//! The cargo-fuzz harness of `fuzz/` on the stable toolchain: every file of
//! the committed seed corpus (`fuzz/seeds/ir_parser/`), of any crash
//! reproducers kept in `fuzz/regressions/ir_parser/`, of a local working
//! corpus (`fuzz/corpus/ir_parser/`, if fuzzing has been run here), and every
//! IR file of the repository goes through the same `check_ir_bytes` the fuzz
//! target calls. See `fuzz/README.md`.

#[path = "../../fuzz/src/harness.rs"]
mod harness;

use harness::{check_ir_bytes, Outcome};
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The regular files of `dir`, sorted; none if it does not exist.
fn files(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut paths: Vec<PathBuf> = entries
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.is_file())
        .collect();
    paths.sort();
    paths
}

#[test]
fn seed_corpus_runs_through_the_fuzz_harness() {
    let seeds = files(&repo().join("fuzz/seeds/ir_parser"));
    assert!(seeds.len() >= 4, "seed corpus missing: {seeds:?}");
    let mut outcomes = Vec::new();
    for path in &seeds {
        let outcome = check_ir_bytes(&std::fs::read(path).unwrap());
        outcomes.push((path.file_name().unwrap().to_owned(), outcome));
    }
    // The seeds hold both kinds of input, so both branches are exercised.
    assert!(
        outcomes.iter().any(|(_, o)| *o == Outcome::Generated),
        "{outcomes:?}"
    );
    assert!(
        outcomes.iter().any(|(_, o)| *o == Outcome::Rejected),
        "{outcomes:?}"
    );
}

#[test]
fn repository_ir_and_fixtures_run_through_the_fuzz_harness() {
    let mut paths = files(&repo().join("ir"));
    paths.extend(files(&repo().join("codegen/tests/fixtures/ir")));
    assert!(paths.len() >= 10, "{paths:?}");
    for path in paths {
        let outcome = check_ir_bytes(&std::fs::read(&path).unwrap());
        assert_eq!(outcome, Outcome::Generated, "{}", path.display());
    }
}

#[test]
fn regressions_and_local_corpus_run_through_the_fuzz_harness() {
    // Empty unless someone has fuzzed on this machine or committed a
    // reproducer; every file found must pass the harness.
    for dir in ["fuzz/regressions/ir_parser", "fuzz/corpus/ir_parser"] {
        for path in files(&repo().join(dir)) {
            check_ir_bytes(&std::fs::read(&path).unwrap());
        }
    }
}

#[test]
fn the_harness_rejects_non_utf8_without_parsing() {
    assert_eq!(check_ir_bytes(&[0xff, 0xfe, b'{']), Outcome::NotText);
    assert_eq!(check_ir_bytes(b"{"), Outcome::Rejected);
}
