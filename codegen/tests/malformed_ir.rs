//! Every way codegen rejects an IR file, one test each.
//!
//! Each malformed input is the valid fixture `codegen/tests/fixtures/ir/small_kernel.json`
//! with one thing broken, and each test asserts the whole error text: the file,
//! the instruction (index and op) or field, and the problem. The fixture is:
//!
//! ```text
//!  0 input a[0] -> 0    4 sin 0 -> 4        8 add 6 7 -> 8     12 output 9 -> y[1]
//!  1 input a[1] -> 1    5 cos 0 -> 5        9 mul 5 2 -> 9     13 add 1 2 -> 11
//!  2 input b[0] -> 2    6 mul 4 3 -> 6     10 sub 8 1 -> 10    14 output 11 -> y[2]
//!  3 const 1.5 -> 3     7 mul 3 4 -> 7     11 output 10 -> y[0]
//! ```
//!
//! with `y` 3×2, colind `[0, 2, 3]`, row `[0, 2, 1]`, and `n_slots` 12.

use flightgen_codegen::{generate_kernel, ErrorKind, Options};
use serde_json::{json, Value};

const FIXTURE: &str = include_str!("fixtures/ir/small_kernel.json");
const FILE: &str = "small_kernel.json";

fn fixture() -> Value {
    serde_json::from_str(FIXTURE).expect("the fixture is valid JSON")
}

/// The error for the IR text `text`, which must be rejected.
fn rejection(text: &str) -> String {
    match generate_kernel(text, FILE, &Options::default()) {
        Ok(_) => panic!("accepted an invalid IR"),
        Err(error) => {
            assert_eq!(error.kind(), ErrorKind::InvalidInput, "{error}");
            assert_eq!(error.file(), "ir/small_kernel.json");
            error.to_string()
        }
    }
}

/// The error for the fixture after `change`.
fn rejection_after(change: impl FnOnce(&mut Value)) -> String {
    let mut ir = fixture();
    change(&mut ir);
    rejection(&serde_json::to_string_pretty(&ir).unwrap())
}

/// Asserts that the fixture after `change` is rejected with `expected`,
/// which is written without the `ir/small_kernel.json: ` prefix.
fn assert_rejected(change: impl FnOnce(&mut Value), expected: &str) {
    assert_eq!(
        rejection_after(change),
        format!("ir/small_kernel.json: {expected}")
    );
}

fn accepted_after(change: impl FnOnce(&mut Value)) {
    let mut ir = fixture();
    change(&mut ir);
    let text = serde_json::to_string_pretty(&ir).unwrap();
    if let Err(error) = generate_kernel(&text, FILE, &Options::default()) {
        panic!("rejected a valid IR: {error}");
    }
}

fn remove(value: &mut Value, key: &str) {
    value.as_object_mut().unwrap().remove(key);
}

#[test]
fn the_fixture_itself_is_valid() {
    accepted_after(|_| {});
}

// --- ops ---------------------------------------------------------------------

#[test]
fn unknown_op() {
    assert_rejected(
        |ir| ir["instructions"][4]["op"] = json!("frobnicate"),
        r#"instruction 4: unknown op "frobnicate""#,
    );
}

#[test]
fn op_names_are_case_sensitive() {
    assert_rejected(
        |ir| ir["instructions"][4]["op"] = json!("SIN"),
        r#"instruction 4: unknown op "SIN""#,
    );
}

#[test]
fn call_is_known_to_casadi_but_not_supported() {
    assert_rejected(
        |ir| ir["instructions"][4]["op"] = json!("call"),
        "instruction 4 (call): op is known to CasADi but not supported by the flightgen IR",
    );
}

#[test]
fn parameter_is_known_to_casadi_but_not_supported() {
    assert_rejected(
        |ir| ir["instructions"][0] = json!({"op": "parameter", "out": 0}),
        "instruction 0 (parameter): op is known to CasADi but not supported by the flightgen IR",
    );
}

#[test]
fn erf_is_known_to_casadi_but_not_supported() {
    assert_rejected(
        |ir| ir["instructions"][4]["op"] = json!("erf"),
        "instruction 4 (erf): op is known to CasADi but not supported by the flightgen IR",
    );
}

#[test]
fn unary_op_with_two_operands() {
    assert_rejected(
        |ir| ir["instructions"][4]["in"] = json!([0, 1]),
        r#"instruction 4 (sin): expects 1 slot in "in", found 2"#,
    );
}

#[test]
fn binary_op_with_one_operand() {
    assert_rejected(
        |ir| ir["instructions"][6]["in"] = json!([4]),
        r#"instruction 6 (mul): expects 2 slots in "in", found 1"#,
    );
}

#[test]
fn output_with_two_operands() {
    assert_rejected(
        |ir| ir["instructions"][11]["in"] = json!([10, 9]),
        r#"instruction 11 (output): expects 1 slot in "in", found 2"#,
    );
}

#[test]
fn input_with_operands() {
    assert_rejected(
        |ir| ir["instructions"][0]["in"] = json!([0]),
        r#"instruction 0 (input): expects no slots in "in", found 1"#,
    );
}

#[test]
fn op_without_operands() {
    assert_rejected(
        |ir| remove(&mut ir["instructions"][9], "in"),
        r#"instruction 9 (mul): missing field "in""#,
    );
}

// --- slots -------------------------------------------------------------------

#[test]
fn read_slot_beyond_n_slots() {
    assert_rejected(
        |ir| ir["instructions"][6]["in"] = json!([4, 99]),
        "instruction 6 (mul): reads slot 99, but n_slots is 12",
    );
}

#[test]
fn written_slot_beyond_n_slots() {
    assert_rejected(
        |ir| ir["instructions"][13]["out"] = json!(12),
        "instruction 13 (add): writes slot 12, but n_slots is 12",
    );
}

#[test]
fn n_slots_too_small() {
    assert_rejected(
        |ir| ir["n_slots"] = json!(5),
        "instruction 5 (cos): writes slot 5, but n_slots is 5",
    );
}

#[test]
fn output_reads_slot_beyond_n_slots() {
    assert_rejected(
        |ir| ir["instructions"][11]["in"] = json!([12]),
        "instruction 11 (output): reads slot 12, but n_slots is 12",
    );
}

#[test]
fn slot_read_before_it_is_written() {
    // Slot 7 is written by instruction 7, one too late.
    assert_rejected(
        |ir| ir["instructions"][6]["in"] = json!([4, 7]),
        "instruction 6 (mul): reads slot 7 before it is written",
    );
}

#[test]
fn output_of_a_slot_never_written() {
    assert_rejected(
        |ir| ir["instructions"][11]["in"] = json!([11]),
        "instruction 11 (output): reads slot 11 before it is written",
    );
}

#[test]
fn reused_slots_are_accepted() {
    // Live-variable style: instruction 7 overwrites slot 4, whose sine is
    // still read by instruction 6 before that (and by nothing after).
    accepted_after(|ir| {
        ir["instructions"][7] = json!({"op": "mul", "in": [3, 4], "out": 4});
        ir["instructions"][8] = json!({"op": "add", "in": [6, 4], "out": 8});
    });
}

// --- input and output indices -----------------------------------------------

#[test]
fn input_arg_out_of_range() {
    assert_rejected(
        |ir| ir["instructions"][2]["arg"] = json!(2),
        "instruction 2 (input): arg 2 is out of range: the kernel has 2 inputs",
    );
}

#[test]
fn input_nz_out_of_range() {
    assert_rejected(
        |ir| ir["instructions"][2]["nz"] = json!(1),
        "instruction 2 (input): nz 1 is out of range: input 1 (b) has 1 nonzeros",
    );
}

#[test]
fn output_res_out_of_range() {
    assert_rejected(
        |ir| ir["instructions"][12]["res"] = json!(1),
        "instruction 12 (output): res 1 is out of range: the kernel has 1 outputs",
    );
}

#[test]
fn output_nz_out_of_range() {
    assert_rejected(
        |ir| ir["instructions"][12]["nz"] = json!(3),
        "instruction 12 (output): nz 3 is out of range: output 0 (y) has 3 nonzeros",
    );
}

#[test]
fn output_nonzero_written_twice() {
    assert_rejected(
        |ir| ir["instructions"][12]["nz"] = json!(0),
        "instruction 12 (output): writes nonzero 0 of output 0 (y) a second time \
         (first by instruction 11)",
    );
}

#[test]
fn output_nonzero_never_written() {
    assert_rejected(
        |ir| {
            ir["instructions"].as_array_mut().unwrap().pop();
        },
        "outputs[0]: nonzero 2 (row 1, column 1) of y is never written",
    );
}

// --- format and version ------------------------------------------------------

#[test]
fn unsupported_format() {
    assert_rejected(
        |ir| ir["format"] = json!("casadi-json"),
        r#"format: expected "flightgen-ir", found "casadi-json""#,
    );
}

#[test]
fn missing_format() {
    assert_rejected(|ir| remove(ir, "format"), "format: missing field");
}

#[test]
fn unsupported_format_version() {
    assert_rejected(
        |ir| ir["format_version"] = json!(1),
        "format_version: unsupported version 1: this flightgen-codegen reads version 2",
    );
}

#[test]
fn format_version_as_string() {
    assert_rejected(
        |ir| ir["format_version"] = json!("1"),
        r#"format_version: invalid type: string "1", expected u64"#,
    );
}

#[test]
fn format_version_as_float() {
    assert_rejected(
        |ir| ir["format_version"] = json!(1.5),
        "format_version: invalid type: floating point `1.5`, expected u64",
    );
}

// --- sparsity ----------------------------------------------------------------

#[test]
fn colind_of_wrong_length() {
    assert_rejected(
        |ir| ir["outputs"][0]["colind"] = json!([0, 3]),
        "outputs[0].colind: has 2 entries, expected ncol + 1 = 3",
    );
}

#[test]
fn colind_decreasing() {
    assert_rejected(
        |ir| ir["outputs"][0]["colind"] = json!([0, 2, 1]),
        "outputs[0].colind: decreases from 2 to 1 at entry 2",
    );
}

#[test]
fn colind_not_starting_at_zero() {
    assert_rejected(
        |ir| ir["inputs"][0]["colind"] = json!([1, 2]),
        "inputs[0].colind: must start at 0, starts at 1",
    );
}

#[test]
fn colind_not_ending_at_nnz() {
    assert_rejected(
        |ir| ir["outputs"][0]["colind"] = json!([0, 2, 2]),
        "outputs[0]: colind ends at 2 (nnz), but row has 3 entries",
    );
}

#[test]
fn row_length_not_nnz() {
    assert_rejected(
        |ir| ir["outputs"][0]["row"] = json!([0, 2]),
        "outputs[0]: colind ends at 3 (nnz), but row has 2 entries",
    );
}

#[test]
fn row_not_below_nrow() {
    assert_rejected(
        |ir| ir["outputs"][0]["row"] = json!([0, 3, 1]),
        "outputs[0].row: entry 1 is 3, not below nrow = 3",
    );
}

#[test]
fn rows_not_strictly_increasing_within_a_column() {
    assert_rejected(
        |ir| ir["outputs"][0]["row"] = json!([2, 0, 1]),
        "outputs[0].row: rows of column 0 are not strictly increasing: entry 1 is 0 after 2",
    );
}

#[test]
fn repeated_row_within_a_column() {
    assert_rejected(
        |ir| ir["outputs"][0]["row"] = json!([2, 2, 1]),
        "outputs[0].row: rows of column 0 are not strictly increasing: entry 1 is 2 after 2",
    );
}

#[test]
fn rows_may_decrease_across_columns() {
    // Column 0 ends with row 2, column 1 starts with row 1: valid CCS.
    accepted_after(|ir| assert_eq!(ir["outputs"][0]["row"], json!([0, 2, 1])));
}

#[test]
fn row_labels_of_wrong_length() {
    assert_rejected(
        |ir| ir["inputs"][0]["row_labels"] = json!(["alpha"]),
        "inputs[0].row_labels: has 1 entries, expected 0 or nrow = 2",
    );
}

#[test]
fn row_units_of_wrong_length() {
    assert_rejected(
        |ir| ir["inputs"][1]["row_units"] = json!(["1", "2"]),
        "inputs[1].row_units: has 2 entries, expected 0 or nrow = 1",
    );
}

#[test]
fn col_labels_of_wrong_length() {
    assert_rejected(
        |ir| ir["outputs"][0]["col_labels"] = json!(["left", "right", "extra"]),
        "outputs[0].col_labels: has 3 entries, expected 0 or ncol = 2",
    );
}

#[test]
fn labels_may_be_empty() {
    accepted_after(|ir| {
        ir["inputs"][0]["row_labels"] = json!([]);
        ir["inputs"][0]["row_units"] = json!([]);
        ir["outputs"][0]["col_labels"] = json!([]);
    });
}

// --- constants ---------------------------------------------------------------

#[test]
fn const_value_disagrees_with_bits() {
    assert_rejected(
        |ir| ir["instructions"][3]["value"] = json!("1.25"),
        r#"instruction 3 (const): value "1.25" disagrees with bits 0x3ff8000000000000 (1.5)"#,
    );
}

#[test]
fn const_value_not_a_number() {
    assert_rejected(
        |ir| ir["instructions"][3]["value"] = json!("one and a half"),
        r#"instruction 3 (const): value "one and a half" disagrees with bits 0x3ff8000000000000 (1.5)"#,
    );
}

#[test]
fn const_minus_zero_is_not_zero() {
    assert_rejected(
        |ir| {
            ir["instructions"][3]["bits"] = json!("0x8000000000000000");
            ir["instructions"][3]["value"] = json!("0.0");
        },
        r#"instruction 3 (const): value "0.0" disagrees with bits 0x8000000000000000 (-0.0)"#,
    );
}

#[test]
fn const_nan_matches_any_nan() {
    accepted_after(|ir| {
        ir["instructions"][3]["bits"] = json!("0x7ff800000000beef");
        ir["instructions"][3]["value"] = json!("nan");
    });
}

#[test]
fn const_nan_value_with_number_bits() {
    assert_rejected(
        |ir| ir["instructions"][3]["value"] = json!("nan"),
        r#"instruction 3 (const): value "nan" disagrees with bits 0x3ff8000000000000 (1.5)"#,
    );
}

#[test]
fn const_python_reprs_are_accepted() {
    for (bits, value) in [
        ("0x3ee4f8b588e368f1", "1e-05"),
        ("0x7e37e43c8800759c", "1e+300"),
        ("0x8000000000000000", "-0.0"),
        ("0xfff0000000000000", "-inf"),
    ] {
        accepted_after(|ir| {
            ir["instructions"][3]["bits"] = json!(bits);
            ir["instructions"][3]["value"] = json!(value);
        });
    }
}

#[test]
fn const_bits_too_short() {
    assert_rejected(
        |ir| ir["instructions"][3]["bits"] = json!("0x3ff8"),
        r#"instruction 3 (const): bits "0x3ff8" is not "0x" followed by 16 hex digits"#,
    );
}

#[test]
fn const_bits_without_prefix() {
    assert_rejected(
        |ir| ir["instructions"][3]["bits"] = json!("3ff8000000000000"),
        r#"instruction 3 (const): bits "3ff8000000000000" is not "0x" followed by 16 hex digits"#,
    );
}

#[test]
fn const_bits_not_hex() {
    assert_rejected(
        |ir| ir["instructions"][3]["bits"] = json!("0x3ff800000000000z"),
        r#"instruction 3 (const): bits "0x3ff800000000000z" is not "0x" followed by 16 hex digits"#,
    );
}

#[test]
fn const_bits_as_number() {
    assert_rejected(
        |ir| ir["instructions"][3]["bits"] = json!(1.5),
        r#"instruction 3 (const): field "bits": invalid type: floating point `1.5`, expected a string"#,
    );
}

#[test]
fn const_without_value() {
    assert_rejected(
        |ir| remove(&mut ir["instructions"][3], "value"),
        r#"instruction 3 (const): missing field "value""#,
    );
}

// --- names -------------------------------------------------------------------

#[test]
fn kernel_name_not_an_identifier() {
    assert_rejected(
        |ir| ir["name"] = json!("small-kernel"),
        r#"name: "small-kernel" is not a Rust identifier"#,
    );
}

#[test]
fn kernel_name_is_a_keyword() {
    assert_rejected(
        |ir| ir["name"] = json!("fn"),
        r#"name: "fn" is not a Rust identifier"#,
    );
}

#[test]
fn argument_name_not_an_identifier() {
    assert_rejected(
        |ir| ir["inputs"][1]["name"] = json!("2b"),
        r#"inputs[1].name: "2b" is not a Rust identifier"#,
    );
}

#[test]
fn output_name_empty() {
    assert_rejected(
        |ir| ir["outputs"][0]["name"] = json!(""),
        r#"outputs[0].name: "" is not a Rust identifier"#,
    );
}

#[test]
fn argument_names_repeated() {
    assert_rejected(
        |ir| ir["outputs"][0]["name"] = json!("a"),
        r#"outputs[0].name: "a" is already the name of inputs[0]"#,
    );
}

#[test]
fn argument_names_equal_after_upper_casing() {
    assert_rejected(
        |ir| ir["inputs"][1]["name"] = json!("A"),
        r#"inputs[1].name: "A" and "a" (inputs[0]) give the same constant names (A_NROW, ...)"#,
    );
}

#[test]
fn argument_named_like_a_generated_constant() {
    assert_rejected(
        |ir| ir["inputs"][1]["name"] = json!("A_NROW"),
        r#"inputs[1].name: "A_NROW" is the name of a generated constant"#,
    );
}

// --- JSON syntax and types ---------------------------------------------------

#[test]
fn json_syntax_error_names_line_and_column() {
    let text = FIXTURE.replacen(r#""n_slots": 12,"#, r#""n_slots": 12,,"#, 1);
    let line = FIXTURE
        .lines()
        .position(|line| line.contains(r#""n_slots""#))
        .unwrap()
        + 1;
    assert_eq!(
        rejection(&text),
        format!(
            "ir/small_kernel.json: invalid JSON: key must be a string at line {line} column 17"
        )
    );
}

#[test]
fn truncated_json() {
    let text = &FIXTURE[..FIXTURE.len() / 2];
    let line = text.lines().count();
    let error = rejection(text);
    assert!(
        error.starts_with("ir/small_kernel.json: invalid JSON: EOF while parsing")
            && error.contains(&format!("at line {line} column ")),
        "{error}"
    );
}

#[test]
fn empty_file() {
    assert_eq!(
        rejection(""),
        "ir/small_kernel.json: invalid JSON: EOF while parsing a value at line 1 column 0"
    );
}

#[test]
fn top_level_not_an_object() {
    assert_eq!(
        rejection("[1, 2, 3]"),
        "ir/small_kernel.json: expected a JSON object at the top level, found an array"
    );
}

#[test]
fn deeply_nested_json() {
    let text = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    assert_eq!(
        rejection(&text),
        "ir/small_kernel.json: invalid JSON: recursion limit exceeded at line 1 column 128"
    );
}

#[test]
fn nrow_as_string() {
    assert_rejected(
        |ir| ir["inputs"][0]["nrow"] = json!("2"),
        r#"inputs[0].nrow: invalid type: string "2", expected u64"#,
    );
}

#[test]
fn negative_ncol() {
    assert_rejected(
        |ir| ir["inputs"][0]["ncol"] = json!(-1),
        "inputs[0].ncol: invalid value: integer `-1`, expected u64",
    );
}

#[test]
fn row_entry_as_string() {
    assert_rejected(
        |ir| ir["outputs"][0]["row"] = json!([0, "2", 1]),
        r#"outputs[0].row: invalid type: string "2", expected u64"#,
    );
}

#[test]
fn labels_not_strings() {
    assert_rejected(
        |ir| ir["inputs"][0]["row_labels"] = json!(["alpha", 2]),
        "inputs[0].row_labels: invalid type: integer `2`, expected a string",
    );
}

#[test]
fn missing_nrow() {
    assert_rejected(
        |ir| remove(&mut ir["inputs"][0], "nrow"),
        "inputs[0].nrow: missing field",
    );
}

#[test]
fn inputs_not_an_array() {
    assert_rejected(
        |ir| ir["inputs"] = json!({"a": 1}),
        "inputs: expected an array, found an object",
    );
}

#[test]
fn argument_not_an_object() {
    assert_rejected(
        |ir| ir["outputs"][0] = json!("y"),
        "outputs[0]: expected a JSON object, found a string",
    );
}

#[test]
fn instructions_missing() {
    assert_rejected(
        |ir| remove(ir, "instructions"),
        "instructions: missing field",
    );
}

#[test]
fn instruction_not_an_object() {
    assert_rejected(
        |ir| ir["instructions"][5] = json!([0, 5]),
        "instruction 5: expected a JSON object, found an array",
    );
}

#[test]
fn instruction_without_op() {
    assert_rejected(
        |ir| remove(&mut ir["instructions"][5], "op"),
        r#"instruction 5: missing field "op""#,
    );
}

#[test]
fn op_not_a_string() {
    assert_rejected(
        |ir| ir["instructions"][5]["op"] = json!(7),
        r#"instruction 5: field "op": invalid type: integer `7`, expected a string"#,
    );
}

#[test]
fn slot_as_string() {
    assert_rejected(
        |ir| ir["instructions"][5]["out"] = json!("5"),
        r#"instruction 5 (cos): field "out": invalid type: string "5", expected u64"#,
    );
}

#[test]
fn negative_slot() {
    assert_rejected(
        |ir| ir["instructions"][6]["in"] = json!([4, -3]),
        r#"instruction 6 (mul): field "in": invalid value: integer `-3`, expected u64"#,
    );
}

#[test]
fn input_without_nz() {
    assert_rejected(
        |ir| remove(&mut ir["instructions"][1], "nz"),
        r#"instruction 1 (input): missing field "nz""#,
    );
}

#[test]
fn n_slots_beyond_u64() {
    assert_rejected(
        |ir| ir["n_slots"] = json!(1e20),
        "n_slots: invalid type: floating point `1e+20`, expected u64",
    );
}

// --- absurd sizes: no huge allocation, no panic --------------------------------

#[test]
fn huge_n_slots_is_harmless() {
    accepted_after(|ir| ir["n_slots"] = json!(u64::MAX));
}

#[test]
fn huge_slot_indices_are_harmless() {
    accepted_after(|ir| {
        ir["n_slots"] = json!(u64::MAX);
        ir["instructions"][13]["out"] = json!(u64::MAX - 1);
        ir["instructions"][14]["in"] = json!([u64::MAX - 1]);
    });
}

#[test]
fn huge_nrow_is_harmless() {
    accepted_after(|ir| {
        ir["outputs"][0]["nrow"] = json!(1_000_000_000_000_000_000u64);
        ir["outputs"][0]["row_labels"] = json!([]);
    });
}

#[test]
fn huge_nrow_with_labels_is_rejected_cheaply() {
    assert_rejected(
        |ir| ir["outputs"][0]["nrow"] = json!(u64::MAX),
        &format!(
            "outputs[0].row_labels: has 3 entries, expected 0 or nrow = {}",
            u64::MAX
        ),
    );
}

#[test]
fn huge_ncol_is_rejected_cheaply() {
    assert_rejected(
        |ir| ir["outputs"][0]["ncol"] = json!(u64::MAX),
        &format!(
            "outputs[0].colind: has 3 entries, expected ncol + 1 = {}",
            u128::from(u64::MAX) + 1
        ),
    );
}

#[test]
fn huge_colind_entries_are_rejected_cheaply() {
    assert_rejected(
        |ir| ir["outputs"][0]["colind"] = json!([0, 2, u64::MAX]),
        &format!(
            "outputs[0]: colind ends at {} (nnz), but row has 3 entries",
            u64::MAX
        ),
    );
}

#[test]
fn huge_indices_are_out_of_range() {
    assert_rejected(
        |ir| ir["instructions"][0]["arg"] = json!(u64::MAX),
        &format!(
            "instruction 0 (input): arg {} is out of range: the kernel has 2 inputs",
            u64::MAX
        ),
    );
    assert_rejected(
        |ir| ir["instructions"][14]["nz"] = json!(u64::MAX),
        &format!(
            "instruction 14 (output): nz {} is out of range: output 0 (y) has 3 nonzeros",
            u64::MAX
        ),
    );
}

// --- never panic ---------------------------------------------------------------

/// Every prefix of the fixture, and the fixture with every single byte
/// replaced by a few troublemakers, is either accepted or rejected: never a
/// panic.
#[test]
fn no_panic_on_corrupted_text() {
    let options = Options::default();
    for end in 0..FIXTURE.len() {
        if FIXTURE.is_char_boundary(end) {
            let _ = generate_kernel(&FIXTURE[..end], FILE, &options);
        }
    }
    let bytes = FIXTURE.as_bytes();
    for position in 0..bytes.len() {
        for replacement in [b'9', b'-', b'"', b'[', b'}', b'e'] {
            let mut corrupted = bytes.to_vec();
            corrupted[position] = replacement;
            if let Ok(text) = std::str::from_utf8(&corrupted) {
                let _ = generate_kernel(text, FILE, &options);
            }
        }
    }
}

/// Every field of every instruction and argument set to each of a few
/// hostile values is either accepted or rejected: never a panic.
#[test]
fn no_panic_on_hostile_field_values() {
    let hostile = [
        json!(null),
        json!(-1),
        json!(0),
        json!(1),
        json!(3),
        json!(u64::MAX),
        json!(1.5),
        json!("x"),
        json!([]),
        json!([0]),
        json!([u64::MAX, 0]),
        json!({}),
    ];
    let options = Options::default();
    let check = |ir: &Value| {
        let _ = generate_kernel(&ir.to_string(), FILE, &options);
    };
    let base = fixture();
    for section in ["instructions", "inputs", "outputs"] {
        for index in 0..base[section].as_array().unwrap().len() {
            let keys: Vec<String> = base[section][index]
                .as_object()
                .unwrap()
                .keys()
                .cloned()
                .chain(["in".to_owned(), "out".to_owned()])
                .collect();
            for key in keys {
                for value in &hostile {
                    let mut ir = base.clone();
                    ir[section][index][key.as_str()] = value.clone();
                    check(&ir);
                }
            }
        }
    }
    for key in ["n_slots", "name", "format_version", "inputs", "outputs"] {
        for value in &hostile {
            let mut ir = base.clone();
            ir[key] = value.clone();
            check(&ir);
        }
    }
}
