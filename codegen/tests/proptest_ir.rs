//! Property tests: valid IR files mutated at random never make codegen panic.
//!
//! Each case takes one valid IR file (`codegen/tests/fixtures/ir/small_kernel.json`
//! or one of the smaller files of `ir/`), applies a few random mutations and
//! runs `generate_kernel` on the result. The property is the contract of
//! `codegen/README.md` ("Robustness"): codegen returns either
//!
//! - `Ok`, and then the generated source parses with `syn` as a Rust file, or
//! - an `InvalidInput` error that names the file and says something (never
//!   an `Internal` error, never a panic).
//!
//! Mutations: truncation of the text at any byte, table declarations and
//! lookups (`mutated_tables_never_panic`), byte-level corruption,
//! swapped and unknown op names, out-of-range and negative indices, values of
//! the wrong JSON type anywhere in the tree, huge sizes (`n_slots`, `nrow`,
//! `ncol` up to `u64::MAX` and beyond), deleted and duplicated fields and
//! instructions, swapped instructions, and deeply nested JSON (up to 200,000
//! levels: serde_json's recursion limit must turn that into an error, not a
//! stack overflow).
//!
//! The default is 256 cases per property (proptest's default), a few seconds
//! in all. For a long run:
//!
//! ```sh
//! PROPTEST_CASES=10000 cargo test --release -p flightgen-codegen --test proptest_ir
//! ```
//!
//! A failing case is shrunk and printed by proptest; no regression file is
//! written (the workspace keeps none), so copy the printed case into a test in
//! `codegen/tests/malformed_ir.rs` when one is found.

use flightgen_codegen::{generate_kernel, ErrorKind, Options};
use proptest::prelude::*;
use proptest::test_runner::Config;
use serde_json::{json, Value};

/// The valid IR files mutations start from: the hand-written fixture and the
/// smaller repository files (the largest ones only make each case slower,
/// they exercise no other code).
const SEEDS: &[(&str, &str)] = &[
    (
        "small_kernel.json",
        include_str!("fixtures/ir/small_kernel.json"),
    ),
    (
        "rigid_body_dxdot_du.json",
        include_str!("../../ir/rigid_body_dxdot_du.json"),
    ),
    (
        "rigid_body_xdot.json",
        include_str!("../../ir/rigid_body_xdot.json"),
    ),
    (
        "rigid_body_full_tensor_xdot.json",
        include_str!("../../ir/rigid_body_full_tensor_xdot.json"),
    ),
    (
        "aircraft_air_data.json",
        include_str!("../../ir/aircraft_air_data.json"),
    ),
    (
        "small_table.json",
        include_str!("fixtures/tables/small_table.json"),
    ),
    (
        "table_thrust.json",
        include_str!("../../ir/table_thrust.json"),
    ),
];

/// The seeds with tables, for [`TableMutation`]s.
const TABLE_SEEDS: &[usize] = &[5, 6];

/// Op names a mutation may put in place of another: every supported op, and
/// a few that are not (wrong case, empty, CasADi ops codegen does not know).
const OP_NAMES: &[&str] = &[
    "input",
    "output",
    "const",
    "assign",
    "add",
    "sub",
    "mul",
    "div",
    "neg",
    "twice",
    "sq",
    "inv",
    "sqrt",
    "exp",
    "log",
    "log1p",
    "expm1",
    "pow",
    "constpow",
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "atan2",
    "sinh",
    "cosh",
    "tanh",
    "asinh",
    "acosh",
    "atanh",
    "fabs",
    "floor",
    "ceil",
    "sign",
    "copysign",
    "fmin",
    "fmax",
    "fmod",
    "hypot",
    "lt",
    "le",
    "eq",
    "ne",
    "not",
    "and",
    "or",
    "if_else_zero",
    "MUL",
    "",
    "call",
    "erf",
    "sin_cos",
];

/// Integers that probe the edges: zero, small, the last valid-looking
/// values, and the limits of every integer type serde might use.
fn edge_integer() -> impl Strategy<Value = Value> {
    prop_oneof![
        (0u64..64).prop_map(|n| json!(n)),
        Just(json!(-1)),
        Just(json!(i64::MIN)),
        Just(json!(u32::MAX)),
        Just(json!(u64::from(u32::MAX) + 1)),
        Just(json!(1u64 << 53)),
        Just(json!(usize::MAX as u64)),
        Just(json!(u64::MAX)),
        Just(json!(1.5)),
        Just(json!(1e300)),
        any::<u64>().prop_map(|n| json!(n)),
        any::<i64>().prop_map(|n| json!(n)),
    ]
}

/// Any JSON value, shallow: the "wrong type" replacement.
fn any_value() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        edge_integer(),
        any::<f64>()
            .prop_map(|x| serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)),
        "[a-z_0-9]{0,12}".prop_map(Value::String),
        Just(json!("0x7ff8000000000000")),
        Just(json!("0x3ff")),
        Just(json!("nan")),
        Just(json!([])),
        Just(json!([0, 1, 2])),
        Just(json!({})),
        Just(json!({"op": "add", "in": [0, 0], "out": 0})),
    ]
}

/// One mutation. Selectors pick a node, instruction or byte modulo the
/// number there is, so every mutation applies to every file.
#[derive(Clone, Debug)]
enum Mutation {
    /// Replace any node of the tree by `value`.
    Replace { node: usize, value: Value },
    /// Remove a field of an object, or an element of an array.
    Remove { node: usize },
    /// Duplicate an element of an array (or add an unknown field to an object).
    Duplicate { node: usize },
    /// Set an instruction's op.
    SetOp {
        instruction: usize,
        op: &'static str,
    },
    /// Set an index-like field (`in`, `out`, `arg`, `nz`, `res`) of an
    /// instruction.
    SetIndex {
        instruction: usize,
        field: usize,
        value: Value,
    },
    /// Swap two instructions.
    Swap { first: usize, second: usize },
    /// Set a size (`n_slots`, or an argument's `nrow`/`ncol`) to a huge or
    /// odd value.
    SetSize { which: usize, value: Value },
    /// Replace a field by JSON nested `depth` levels deep.
    Nest {
        node: usize,
        depth: usize,
        objects: bool,
    },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let selector = any::<usize>();
    // Mostly around serde_json's limit of 128, sometimes far beyond it.
    let depth = prop_oneof![3 => 1usize..160, 1 => 160usize..200_000];
    prop_oneof![
        (selector, any_value()).prop_map(|(node, value)| Mutation::Replace { node, value }),
        selector.prop_map(|node| Mutation::Remove { node }),
        selector.prop_map(|node| Mutation::Duplicate { node }),
        (selector, proptest::sample::select(OP_NAMES))
            .prop_map(|(instruction, op)| Mutation::SetOp { instruction, op }),
        (selector, selector, edge_integer()).prop_map(|(instruction, field, value)| {
            Mutation::SetIndex {
                instruction,
                field,
                value,
            }
        }),
        (selector, selector).prop_map(|(first, second)| Mutation::Swap { first, second }),
        (selector, edge_integer()).prop_map(|(which, value)| Mutation::SetSize { which, value }),
        (selector, depth, any::<bool>()).prop_map(|(node, depth, objects)| {
            Mutation::Nest {
                node,
                depth,
                objects,
            }
        }),
    ]
}

/// Paths (object keys and array indices) of every node below the root.
fn node_paths(value: &Value) -> Vec<Vec<PathStep>> {
    fn walk(value: &Value, path: &mut Vec<PathStep>, out: &mut Vec<Vec<PathStep>>) {
        match value {
            Value::Object(map) => {
                for (key, child) in map {
                    path.push(PathStep::Key(key.clone()));
                    out.push(path.clone());
                    walk(child, path, out);
                    path.pop();
                }
            }
            Value::Array(items) => {
                for (index, child) in items.iter().enumerate() {
                    path.push(PathStep::Index(index));
                    out.push(path.clone());
                    walk(child, path, out);
                    path.pop();
                }
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    walk(value, &mut Vec::new(), &mut out);
    out
}

#[derive(Clone, Debug)]
enum PathStep {
    Key(String),
    Index(usize),
}

fn at_mut<'a>(value: &'a mut Value, path: &[PathStep]) -> &'a mut Value {
    path.iter().fold(value, |node, step| match step {
        PathStep::Key(key) => &mut node[key.as_str()],
        PathStep::Index(index) => &mut node[*index],
    })
}

/// Sets `key` of `target` if it is an object (mutations may have turned it
/// into something else).
fn set_field(target: &mut Value, key: &str, value: Value) {
    if let Value::Object(map) = target {
        map.insert(key.to_owned(), value);
    }
}

/// Instruction `selector % count` (`count > 0`, `instructions` an array).
fn instruction_mut(ir: &mut Value, selector: usize) -> &mut Value {
    let items = ir["instructions"].as_array_mut().unwrap();
    let n = items.len();
    &mut items[selector % n]
}

/// The placeholder a `Nest` mutation leaves in the tree; replaced in the
/// text, because building (and dropping) a 200,000-deep `Value` would itself
/// overflow the stack.
const NEST_MARK: &str = "\"@@nested@@\"";

/// Applies `mutations` to the parsed `ir` and returns the text to feed codegen.
fn mutate(ir: &Value, mutations: &[Mutation]) -> String {
    let mut ir = ir.clone();
    let mut nest = None;
    for mutation in mutations {
        let paths = node_paths(&ir);
        let pick = |selector: usize| -> Option<Vec<PathStep>> {
            (!paths.is_empty()).then(|| paths[selector % paths.len()].clone())
        };
        let count = ir["instructions"].as_array().map_or(0, Vec::len);
        match mutation {
            Mutation::Replace { node, value } => {
                if let Some(path) = pick(*node) {
                    *at_mut(&mut ir, &path) = value.clone();
                }
            }
            Mutation::Remove { node } => {
                if let Some(path) = pick(*node) {
                    let (last, parent) = path.split_last().unwrap();
                    match (at_mut(&mut ir, parent), last) {
                        (Value::Object(map), PathStep::Key(key)) => {
                            map.remove(key);
                        }
                        (Value::Array(items), PathStep::Index(index)) => {
                            items.remove(*index);
                        }
                        _ => {}
                    }
                }
            }
            Mutation::Duplicate { node } => {
                if let Some(path) = pick(*node) {
                    let (last, parent) = path.split_last().unwrap();
                    match (at_mut(&mut ir, parent), last) {
                        (Value::Object(map), PathStep::Key(_)) => {
                            map.insert("unexpected_field".to_owned(), json!(1));
                        }
                        (Value::Array(items), PathStep::Index(index)) => {
                            let copy = items[*index].clone();
                            items.insert(*index, copy);
                        }
                        _ => {}
                    }
                }
            }
            Mutation::SetOp { instruction, op } if count > 0 => {
                set_field(instruction_mut(&mut ir, *instruction), "op", json!(op));
            }
            Mutation::SetIndex {
                instruction,
                field,
                value,
            } if count > 0 => {
                let target = instruction_mut(&mut ir, *instruction);
                let (key, value) = match field % 6 {
                    0 => ("in", json!([value])),
                    1 => ("in", json!([0, value])),
                    2 => ("out", value.clone()),
                    3 => ("arg", value.clone()),
                    4 => ("nz", value.clone()),
                    _ => ("res", value.clone()),
                };
                set_field(target, key, value);
            }
            Mutation::Swap { first, second } if count > 0 => {
                if let Some(Value::Array(items)) = ir.get_mut("instructions") {
                    items.swap(first % count, second % count);
                }
            }
            Mutation::SetSize { which, value } => match which % 5 {
                0 => set_field(&mut ir, "n_slots", value.clone()),
                k => {
                    let list = ["inputs", "outputs"][(k - 1) / 2];
                    let field = ["nrow", "ncol"][(k - 1) % 2];
                    if let Some(Value::Array(arguments)) = ir.get_mut(list) {
                        if !arguments.is_empty() {
                            let n = arguments.len();
                            set_field(&mut arguments[which % n], field, value.clone());
                        }
                    }
                }
            },
            Mutation::Nest {
                node,
                depth,
                objects,
            } => {
                if let Some(path) = pick(*node) {
                    *at_mut(&mut ir, &path) = serde_json::from_str(NEST_MARK).unwrap();
                    nest = Some((*depth, *objects));
                }
            }
            _ => {}
        }
    }
    let text = serde_json::to_string_pretty(&ir).unwrap();
    match nest {
        Some((depth, objects)) if text.contains(NEST_MARK) => {
            let (open, close) = if objects {
                ("{\"a\":", "}")
            } else {
                ("[", "]")
            };
            let nested = format!("{}0{}", open.repeat(depth), close.repeat(depth));
            text.replacen(NEST_MARK, &nested, 1)
        }
        _ => text,
    }
}

/// The property: `Ok` with Rust that parses, or a specific input error.
fn check_outcome(text: &str, file_name: &str) -> Result<(), TestCaseError> {
    match generate_kernel(text, file_name, &Options::default()) {
        Ok(kernel) => {
            if let Err(error) = syn::parse_file(&kernel.source) {
                return Err(TestCaseError::fail(format!(
                    "generated source does not parse: {error}\n{}",
                    kernel.source
                )));
            }
            let signature = format!("pub fn {}", kernel.module_name);
            prop_assert!(kernel.source.contains(&signature), "no {}", signature);
        }
        Err(error) => {
            prop_assert_eq!(error.kind(), ErrorKind::InvalidInput, "{}", error);
            let shown = format!("ir/{file_name}");
            prop_assert_eq!(error.file(), shown.as_str());
            prop_assert!(
                !error.message().trim().is_empty(),
                "empty message: {:?}",
                error
            );
            let prefix = format!("{shown}: ");
            prop_assert!(error.to_string().starts_with(&prefix), "{}", error);
        }
    }
    Ok(())
}

fn seed(index: usize) -> (&'static str, Value) {
    let (name, text) = SEEDS[index % SEEDS.len()];
    (name, serde_json::from_str(text).unwrap())
}

/// proptest's default of 256 cases unless `PROPTEST_CASES` says otherwise.
fn config() -> Config {
    Config {
        // The workspace keeps no regression files; failures are printed.
        failure_persistence: None,
        ..Config::default()
    }
}

#[test]
fn every_seed_is_valid_and_generates_parsable_rust() {
    // Without this the properties could pass on seeds that are already
    // rejected, never reaching the emitter.
    for (name, text) in SEEDS {
        let kernel = generate_kernel(text, name, &Options::default())
            .unwrap_or_else(|error| panic!("{name}: {error}"));
        syn::parse_file(&kernel.source).unwrap_or_else(|error| panic!("{name}: {error}"));
    }
}

#[test]
fn the_mutations_reach_both_outcomes() {
    // A swapped commutative op keeps the program valid; an out-of-range slot
    // does not. Both branches of the property are exercised.
    let (name, ir) = seed(0);
    let add_for_mul = mutate(
        &ir,
        &[Mutation::SetOp {
            instruction: 6,
            op: "add",
        }],
    );
    assert!(generate_kernel(&add_for_mul, name, &Options::default()).is_ok());
    let bad_slot = mutate(
        &ir,
        &[Mutation::SetIndex {
            instruction: 6,
            field: 0,
            value: json!(u64::MAX),
        }],
    );
    let error = generate_kernel(&bad_slot, name, &Options::default()).unwrap_err();
    assert_eq!(error.kind(), ErrorKind::InvalidInput);
    assert!(error.to_string().contains("instruction 6"), "{error}");
}

#[test]
fn json_nested_far_beyond_the_recursion_limit_is_an_error() {
    // serde_json stops at 128 levels; 1,000,000 must not overflow the stack.
    let (name, ir) = seed(0);
    for objects in [false, true] {
        let text = mutate(
            &ir,
            &[Mutation::Nest {
                node: 0,
                depth: 1_000_000,
                objects,
            }],
        );
        let error = generate_kernel(&text, name, &Options::default()).unwrap_err();
        assert!(
            error.to_string().contains("recursion limit exceeded"),
            "{error}"
        );
    }
}

/// A mutation of a table declaration or of a lookup.
#[derive(Clone, Debug)]
enum TableMutation {
    /// Swap two breakpoints of an axis (unsorted, or equal when the same).
    SwapBreakpoints {
        axis: usize,
        first: usize,
        second: usize,
    },
    /// Keep only the first `keep` values or breakpoints.
    Truncate { axis: Option<usize>, keep: usize },
    /// Set one number (a value, or a breakpoint of an axis) to these bits.
    SetNumber {
        axis: Option<usize>,
        index: usize,
        bits: u64,
    },
    /// Repeat an axis `times` times (huge sizes: the product of the axes
    /// then overflows or needs far more values than there are).
    RepeatAxis { axis: usize, times: usize },
    /// A breakpoint list of `len` copies of increasing numbers.
    LongAxis { axis: usize, len: usize },
    /// Set the edge rule.
    Edge(&'static str),
    /// Point a lookup at another table name, or change its axis.
    Lookup {
        instruction: usize,
        table: &'static str,
        axis: u64,
    },
}

fn table_mutation() -> impl Strategy<Value = TableMutation> {
    let bits = prop_oneof![
        Just(f64::NAN.to_bits()),
        Just(f64::INFINITY.to_bits()),
        Just(f64::NEG_INFINITY.to_bits()),
        Just(f64::MAX.to_bits()),
        Just((-0.0f64).to_bits()),
        Just(1u64),
        any::<u64>(),
    ];
    let selector = any::<usize>();
    prop_oneof![
        (selector, selector, selector).prop_map(|(axis, first, second)| {
            TableMutation::SwapBreakpoints {
                axis,
                first,
                second,
            }
        }),
        (proptest::option::of(selector), 0usize..8)
            .prop_map(|(axis, keep)| TableMutation::Truncate { axis, keep }),
        (proptest::option::of(selector), selector, bits)
            .prop_map(|(axis, index, bits)| TableMutation::SetNumber { axis, index, bits }),
        (selector, 2usize..80).prop_map(|(axis, times)| TableMutation::RepeatAxis { axis, times }),
        (selector, 0usize..5_000).prop_map(|(axis, len)| TableMutation::LongAxis { axis, len }),
        proptest::sample::select(&["linear", "clamp", "nearest", "", "Linear"][..])
            .prop_map(TableMutation::Edge),
        (
            selector,
            proptest::sample::select(&["t", "u", "thrust", "nope", "fn", ""][..]),
            0u64..5
        )
            .prop_map(|(instruction, table, axis)| TableMutation::Lookup {
                instruction,
                table,
                axis
            }),
    ]
}

/// The values of `table`, or the breakpoints of one of its `n_axes` axes.
fn numbers(table: &mut Value, axis: Option<usize>, n_axes: usize) -> Option<&mut Vec<Value>> {
    match axis {
        Some(axis) => table["axes"][axis % n_axes]["breakpoints"].as_array_mut(),
        None => table["values"].as_array_mut(),
    }
}

/// Applies table mutations to the first table (and the lookups) of `ir`.
fn mutate_tables(ir: &Value, mutations: &[TableMutation]) -> String {
    let mut ir = ir.clone();
    for mutation in mutations {
        let table = &mut ir["tables"][0];
        let n_axes = table["axes"].as_array().map_or(0, Vec::len).max(1);
        match *mutation {
            TableMutation::SwapBreakpoints {
                axis,
                first,
                second,
            } => {
                if let Some(points) = numbers(table, Some(axis), n_axes) {
                    let n = points.len();
                    if n > 0 {
                        points.swap(first % n, second % n);
                    }
                }
            }
            TableMutation::Truncate { axis, keep } => {
                if let Some(list) = numbers(table, axis, n_axes) {
                    list.truncate(keep);
                }
            }
            TableMutation::SetNumber { axis, index, bits } => {
                if let Some(list) = numbers(table, axis, n_axes) {
                    if !list.is_empty() {
                        let n = list.len();
                        list[index % n] = json!(format!("0x{bits:016x}"));
                    }
                }
            }
            TableMutation::RepeatAxis { axis, times } => {
                if let Some(axes) = table["axes"].as_array_mut() {
                    let copy = axes[axis % n_axes].clone();
                    axes.extend(std::iter::repeat(copy).take(times));
                }
            }
            TableMutation::LongAxis { axis, len } => {
                let points: Vec<Value> = (0..len)
                    .map(|i| json!(format!("0x{:016x}", (i as f64).to_bits())))
                    .collect();
                table["axes"][axis % n_axes]["breakpoints"] = Value::Array(points);
            }
            TableMutation::Edge(edge) => table["edge"] = json!(edge),
            TableMutation::Lookup {
                instruction,
                table: name,
                axis,
            } => {
                let instructions = ir["instructions"].as_array_mut().unwrap();
                let lookups: Vec<usize> = (0..instructions.len())
                    .filter(|&k| {
                        instructions[k]["op"]
                            .as_str()
                            .is_some_and(|op| op.starts_with("table"))
                    })
                    .collect();
                if !lookups.is_empty() {
                    let target = &mut instructions[lookups[instruction % lookups.len()]];
                    target["table"] = json!(name);
                    if target["op"] == "table_slope" {
                        target["axis"] = json!(axis);
                    }
                }
            }
        }
    }
    serde_json::to_string_pretty(&ir).unwrap()
}

proptest! {
    #![proptest_config(config())]

    /// Table IR mutated (unsorted or repeated breakpoints, truncated values
    /// or axes, NaN, infinities and arbitrary bits, huge sizes, unknown edge
    /// rules, lookups of other tables or axes): valid Rust or an error, and
    /// an error about a table names it or the instruction.
    #[test]
    fn mutated_tables_never_panic(
        which in 0..TABLE_SEEDS.len(),
        mutations in proptest::collection::vec(table_mutation(), 1..4),
    ) {
        let (name, ir) = seed(TABLE_SEEDS[which]);
        let text = mutate_tables(&ir, &mutations);
        check_outcome(&text, name)?;
        if let Err(error) = generate_kernel(&text, name, &Options::default()) {
            let message = error.to_string();
            prop_assert!(
                message.contains("table") || message.contains("instruction"),
                "{}", message
            );
        }
    }

    #[test]
    fn mutated_ir_never_panics(
        seed_index in 0..SEEDS.len(),
        mutations in proptest::collection::vec(mutation(), 1..4),
    ) {
        let (name, ir) = seed(seed_index);
        check_outcome(&mutate(&ir, &mutations), name)?;
    }

    #[test]
    fn truncated_ir_never_panics(seed_index in 0..SEEDS.len(), cut in any::<usize>()) {
        let (name, text) = SEEDS[seed_index];
        let mut end = cut % (text.len() + 1);
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        check_outcome(&text[..end], name)?;
    }

    #[test]
    fn corrupted_bytes_never_panic(
        seed_index in 0..SEEDS.len(),
        edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..8),
    ) {
        let (name, text) = SEEDS[seed_index];
        let mut bytes = text.as_bytes().to_vec();
        for (position, byte) in edits {
            let i = position % bytes.len();
            bytes[i] = byte;
        }
        // codegen takes text; invalid UTF-8 is rejected before it (and is
        // covered by generate_kernels' own test), so keep what is valid.
        let text = String::from_utf8_lossy(&bytes);
        check_outcome(&text, name)?;
    }
}
