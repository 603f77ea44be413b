//! The checked-in kernels are what codegen makes of the checked-in IR, byte
//! for byte: nobody edited `core/src/generated/` by hand, and nobody changed
//! `ir/` or codegen without regenerating.
//!
//! The checked-in file is the one reviewed copy of each kernel (`git diff`
//! shows a regenerated kernel's change). When one is stale, this test prints
//! the unified diff from the checked-in file to what codegen makes now, and
//! names the fix, `scripts/regen`, as rust-analyzer's sourcegen tests do.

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

/// The unified diff from the checked-in `path` to what codegen makes.
fn unified_diff(path: &str, checked_in: &str, fresh: &str) -> String {
    similar::TextDiff::from_lines(checked_in, fresh)
        .unified_diff()
        .context_radius(3)
        .header(
            &format!("{path} (checked in)"),
            &format!("{path} (codegen)"),
        )
        .to_string()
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
            Ok(checked_in) => {
                let path = format!("{GENERATED_DIR}/{}", file.file_name);
                let diff = unified_diff(&path, &checked_in, &file.contents);
                problems.push(format!("{path} is stale:\n{diff}"));
            }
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
        "{}\nFix: run `scripts/regen` and commit the result",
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

#[test]
fn a_stale_file_shows_as_a_unified_diff() {
    let diff = unified_diff("k.rs", "a\nb\nc\n", "a\nB\nc\n");
    assert_eq!(
        diff,
        "--- k.rs (checked in)\n+++ k.rs (codegen)\n@@ -1,3 +1,3 @@\n a\n-b\n+B\n c\n"
    );
}

/// The features of `core/Cargo.toml`, by name, with what each turns on.
fn crate_features() -> toml::Table {
    let path = repo_root().join("core/Cargo.toml");
    let text = fs::read_to_string(&path).expect("core/Cargo.toml is readable");
    let manifest: toml::Table = text.parse().expect("core/Cargo.toml is TOML");
    manifest["features"].as_table().expect("[features]").clone()
}

fn feature_list(features: &toml::Table, name: &str) -> BTreeSet<String> {
    features[name]
        .as_array()
        .unwrap_or_else(|| panic!("core/Cargo.toml: feature {name} is not a list"))
        .iter()
        .map(|f| f.as_str().expect("a feature name").to_owned())
        .collect()
}

/// Every cargo feature a kernel's IR puts it behind, and the batched twins',
/// is a feature of the crate, declared as a family of `all-kernels`; and
/// `all-kernels` lists nothing else, so that `std` (which turns it on)
/// compiles every kernel the library's registry names.
#[test]
fn the_crate_declares_every_kernel_feature_and_all_kernels_lists_exactly_them() {
    let kernels = flightgen_codegen::generate_kernels(&repo_root().join("ir"), &Options::default())
        .expect("codegen of ir/");
    let mut named: BTreeSet<String> = kernels
        .iter()
        .map(|k| {
            let feature = k.cargo_feature.clone();
            feature.unwrap_or_else(|| panic!("ir/{}.json names no cargo_feature", k.module_name))
        })
        .collect();
    named.insert(flightgen_codegen::BATCHED_FEATURE.to_owned());
    let features = crate_features();
    for feature in &named {
        assert!(
            features.contains_key(feature),
            "core/Cargo.toml: no feature {feature:?}, which ir/ names (derive/flightgen_derive/features.py)"
        );
    }
    assert_eq!(
        feature_list(&features, "all-kernels"),
        named,
        "core/Cargo.toml: all-kernels"
    );
    assert!(
        feature_list(&features, "std").contains("all-kernels"),
        "core/Cargo.toml: std turns on all-kernels"
    );
}
