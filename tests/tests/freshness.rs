//! The checked-in kernels are what codegen makes of the checked-in IR, byte
//! for byte: nobody edited `core/src/generated/` by hand, and nobody changed
//! `ir/` or codegen without regenerating.

use std::collections::BTreeSet;
use std::fs;

use flightgen_codegen::{generate_all, GeneratedFile, Options};
use flightgen_tests::repo_root;

const GENERATED_DIR: &str = "core/src/generated";

fn fresh_kernels() -> Vec<GeneratedFile> {
    let ir_dir = repo_root().join("ir");
    generate_all(&ir_dir, &Options::default())
        .unwrap_or_else(|error| panic!("codegen failed on {}: {error}", ir_dir.display()))
}

/// The first line where `checked_in` and `fresh` differ, for the report.
fn first_difference(checked_in: &str, fresh: &str) -> String {
    let mut checked_in_lines = checked_in.lines();
    let mut fresh_lines = fresh.lines();
    for line in 1.. {
        match (checked_in_lines.next(), fresh_lines.next()) {
            (Some(a), Some(b)) if a == b => continue,
            (None, None) => break,
            (a, b) => {
                return format!(
                    "first difference at line {line}:\n    checked in: {}\n    codegen:    {}",
                    a.unwrap_or("<end of file>"),
                    b.unwrap_or("<end of file>")
                )
            }
        }
    }
    "the files differ only in their final newline".to_owned()
}

#[test]
fn checked_in_kernels_are_what_codegen_makes_of_the_checked_in_ir() {
    let dir = repo_root().join(GENERATED_DIR);
    let fresh = fresh_kernels();
    let mut problems = Vec::new();

    for file in &fresh {
        let path = dir.join(&file.file_name);
        match fs::read_to_string(&path) {
            Ok(checked_in) if checked_in == file.contents => {}
            Ok(checked_in) => problems.push(format!(
                "{GENERATED_DIR}/{} is stale: {}",
                file.file_name,
                first_difference(&checked_in, &file.contents)
            )),
            Err(error) => problems.push(format!(
                "{GENERATED_DIR}/{} is missing ({error})",
                file.file_name
            )),
        }
    }

    let expected: BTreeSet<&str> = fresh.iter().map(|f| f.file_name.as_str()).collect();
    for entry in fs::read_dir(&dir).expect("core/src/generated/ is readable") {
        let name = entry.expect("directory entry").file_name();
        let name = name.to_string_lossy();
        if name.ends_with(".rs") && !expected.contains(name.as_ref()) {
            problems.push(format!(
                "{GENERATED_DIR}/{name} is not produced from any IR file (left over?)"
            ));
        }
    }

    assert!(
        problems.is_empty(),
        "{}\nrun `scripts/regen` and commit the result",
        problems.join("\n")
    );
}

/// Guards the test above against passing on an empty `ir/`.
#[test]
fn codegen_produces_the_rigid_body_kernels_and_a_module_file() {
    let names: BTreeSet<String> = fresh_kernels().into_iter().map(|f| f.file_name).collect();
    for kernel in [
        "mod.rs",
        "rigid_body_xdot.rs",
        "rigid_body_dxdot_dx.rs",
        "rigid_body_dxdot_du.rs",
        "rigid_body_fused.rs",
        "rigid_body_full_tensor_xdot.rs",
        "rigid_body_full_tensor_fused.rs",
    ] {
        assert!(
            names.contains(kernel),
            "codegen did not produce {kernel}: {names:?}"
        );
    }
}
