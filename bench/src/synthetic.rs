//! Codegen scaling: synthetic IR of a given size, through the whole of
//! flightgen-codegen (decode, SSA, passes, emit, syn, prettyplease).

use std::fmt::Write;

/// A valid IR program of about `n` instructions over 64 inputs: a random
/// mix of arithmetic, transcendental functions, constants and conditionals,
/// each instruction reading the one before it (so almost everything is
/// live) and one earlier value. Deterministic in `seed`.
pub fn ir(n: usize, seed: u64) -> String {
    let mut rng = fastrand::Rng::with_seed(seed);
    let inputs = 64;
    let outputs = 16;
    let mut instructions = String::with_capacity(n * 48);
    for k in 0..inputs {
        writeln!(
            instructions,
            r#"    {{"op": "input", "arg": 0, "nz": {k}, "out": {k}}},"#
        )
        .unwrap();
    }
    let mut slot = inputs;
    while slot < n.max(inputs + outputs + 1) - outputs {
        let previous = slot - 1;
        let other = rng.usize(0..slot);
        let line = match rng.u32(0..100) {
            0..=29 => format!(r#"{{"op": "mul", "in": [{previous}, {other}], "out": {slot}}}"#),
            30..=49 => format!(r#"{{"op": "add", "in": [{previous}, {other}], "out": {slot}}}"#),
            50..=64 => format!(r#"{{"op": "sub", "in": [{other}, {previous}], "out": {slot}}}"#),
            65..=69 => format!(r#"{{"op": "div", "in": [{previous}, {other}], "out": {slot}}}"#),
            70..=74 => format!(r#"{{"op": "sin", "in": [{previous}], "out": {slot}}}"#),
            75..=79 => format!(r#"{{"op": "cos", "in": [{previous}], "out": {slot}}}"#),
            80..=84 => format!(r#"{{"op": "sq", "in": [{previous}], "out": {slot}}}"#),
            85..=89 => {
                let value = 0.5 + f64::from(rng.u32(0..1000)) / 64.0;
                format!(
                    r#"{{"op": "const", "bits": "0x{:016x}", "value": "{value:?}", "out": {slot}}}"#,
                    value.to_bits()
                )
            }
            90..=94 => format!(r#"{{"op": "lt", "in": [{other}, {previous}], "out": {slot}}}"#),
            _ => format!(r#"{{"op": "if_else_zero", "in": [{other}, {previous}], "out": {slot}}}"#),
        };
        writeln!(instructions, "    {line},").unwrap();
        slot += 1;
    }
    for k in 0..outputs {
        let value = slot - 1 - k;
        let comma = if k + 1 == outputs { "" } else { "," };
        writeln!(
            instructions,
            r#"    {{"op": "output", "in": [{value}], "res": 0, "nz": {k}}}{comma}"#
        )
        .unwrap();
    }
    let rows = |count: usize| {
        (0..count)
            .map(|k| k.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        r#"{{
  "format": "flightgen-ir",
  "format_version": 2,
  "name": "synthetic",
  "doc": "Synthetic program for the codegen scaling benchmark.",
  "casadi_version": "3.8.2",
  "source": "bench/src/synthetic.rs",
  "inputs": [{{"name": "x", "doc": "inputs", "nrow": {inputs}, "ncol": 1, "colind": [0, {inputs}], "row": [{}], "row_labels": [], "row_units": [], "col_labels": []}}],
  "outputs": [{{"name": "y", "doc": "outputs", "nrow": {outputs}, "ncol": 1, "colind": [0, {outputs}], "row": [{}], "row_labels": [], "row_units": [], "col_labels": []}}],
  "n_slots": {slot},
  "instructions": [
{instructions}  ]
}}
"#,
        rows(inputs),
        rows(outputs),
    )
}

/// The number of instructions of an IR text (its lines that hold one).
pub fn instruction_count(text: &str) -> usize {
    text.lines()
        .filter(|line| line.trim_start().starts_with(r#"{"op""#))
        .count()
}
