//! Every way codegen rejects a table, one test each: the valid fixture
//! `codegen/tests/fixtures/tables/small_table.json` (a 3 × 2 table `t` with linear
//! edges at `(x0, x1)`, a 3-point clamped table `u` at `x1`, value and slopes
//! of both) with one thing broken. Each test asserts the whole error text,
//! which names the table.

use flightgen_codegen::{generate_kernel, ErrorKind, Options};
use serde_json::{json, Value};

const FIXTURE: &str = include_str!("fixtures/tables/small_table.json");
const FILE: &str = "small_table.json";
const NAN: &str = "0x7ff8000000000000";
const INFINITY: &str = "0x7ff0000000000000";

fn bits(value: f64) -> String {
    format!("0x{:016x}", value.to_bits())
}

fn assert_rejected(change: impl FnOnce(&mut Value), expected: &str) {
    let mut ir: Value = serde_json::from_str(FIXTURE).unwrap();
    change(&mut ir);
    let text = serde_json::to_string_pretty(&ir).unwrap();
    let error =
        generate_kernel(&text, FILE, &Options::default()).expect_err("accepted an invalid IR");
    assert_eq!(error.kind(), ErrorKind::InvalidInput, "{error}");
    assert_eq!(
        error.to_string(),
        format!("ir/small_table.json: {expected}")
    );
}

#[test]
fn the_fixture_generates_one_lookup_per_table() {
    let kernel = generate_kernel(FIXTURE, FILE, &Options::default()).unwrap();
    // Value and both slopes of `t` come from one call, as do those of `u`:
    // one in the scalar kernel (from the cells it found), one in the
    // batched body (per lane).
    for table in ["t", "u"] {
        let calls = |name: &str| {
            kernel
                .source
                .matches(&format!("tables::{table}::{name}("))
                .count()
        };
        assert_eq!(calls("lookup_at"), 1, "{table}");
        assert_eq!(calls("lookup"), 1, "{table}");
    }
    assert_eq!(kernel.source.matches("const VALUES").count(), 2);
    assert_eq!(kernel.stats.op_counts.get("table"), Some(&2));
}

#[test]
fn unsorted_breakpoints() {
    assert_rejected(
        |ir| ir["tables"][0]["axes"][0]["breakpoints"][2] = json!(bits(0.5)),
        "tables[0].axes[0].breakpoints: table \"t\": breakpoints of axis 0 are not strictly increasing: entry 1 is 1, entry 2 is 0.5",
    );
    assert_rejected(
        |ir| ir["tables"][1]["axes"][0]["breakpoints"][1] = json!(bits(0.0)),
        "tables[1].axes[0].breakpoints: table \"u\": breakpoints of axis 0 are not strictly increasing: entry 0 is 0, entry 1 is 0",
    );
}

#[test]
fn sizes_that_do_not_match() {
    assert_rejected(
        |ir| {
            ir["tables"][0]["values"]
                .as_array_mut()
                .unwrap()
                .truncate(5)
        },
        "tables[0].values: table \"t\": has 5 values, but its axes (3 × 2) need 6",
    );
    assert_rejected(
        |ir| ir["tables"][1]["axes"][0]["breakpoints"].as_array_mut().unwrap().truncate(1),
        "tables[1].axes[0].breakpoints: table \"u\": axis 0 has 1 breakpoints, at least 2 are needed",
    );
}

#[test]
fn non_finite_numbers() {
    assert_rejected(
        |ir| ir["tables"][0]["values"][3] = json!(NAN),
        "tables[0].values: table \"t\": entry 3 is NaN; every number of a table must be finite",
    );
    assert_rejected(
        |ir| ir["tables"][1]["axes"][0]["breakpoints"][2] = json!(INFINITY),
        "tables[1].axes[0].breakpoints: table \"u\": entry 2 is inf; every number of a table must be finite",
    );
    assert_rejected(
        |ir| ir["tables"][0]["values"][0] = json!("0x3ff"),
        "tables[0].values: table \"t\": entry 0 is not \"0x\" followed by 16 hex digits",
    );
}

#[test]
fn unknown_edge_rule() {
    assert_rejected(
        |ir| ir["tables"][1]["edge"] = json!("nearest"),
        "tables[1].edge: table \"u\": unknown edge rule \"nearest\" (expected \"linear\" or \"clamp\")",
    );
}

#[test]
fn lookup_of_an_undeclared_table() {
    assert_rejected(
        |ir| ir["instructions"][5]["table"] = json!("v"),
        "instruction 5 (table): looks up table \"v\", which \"tables\" does not declare",
    );
    assert_rejected(
        |ir| ir["tables"].as_array_mut().unwrap().truncate(1),
        "instruction 5 (table): looks up table \"u\", which \"tables\" does not declare",
    );
}

#[test]
fn wrong_arguments_or_axis() {
    assert_rejected(
        |ir| ir["instructions"][2]["in"] = json!([0]),
        "instruction 2 (table): table \"t\" has 2 axes, but \"in\" lists 1 slots",
    );
    assert_rejected(
        |ir| ir["instructions"][4]["axis"] = json!(2),
        "instruction 4 (table_slope): axis 2 is out of range: table \"t\" has 2 axes",
    );
    assert_rejected(
        |ir| ir["instructions"][2]["in"] = json!([0, 9]),
        "instruction 2 (table): reads slot 9, but n_slots is 7",
    );
}

#[test]
fn declarations() {
    assert_rejected(
        |ir| ir["tables"][1]["name"] = json!("t"),
        "tables[1].name: table \"t\" is declared twice",
    );
    assert_rejected(
        |ir| ir["tables"][0]["name"] = json!("fn"),
        "tables[0].name: table name \"fn\" is not a Rust identifier",
    );
    assert_rejected(
        |ir| {
            let axis = ir["tables"][1]["axes"][0].clone();
            ir["tables"][1]["axes"] = json!([axis.clone(), axis.clone(), axis.clone(), axis]);
        },
        "tables[1].axes: table \"u\": has 4 axes, expected 1 to 3",
    );
}
