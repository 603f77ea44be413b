//! Names of the locals in a kernel body.
//!
//! Input loads are named after what they hold, `<input>_<row label>` (for a
//! matrix, `<input>_<row label>_<column label>`), lower-cased and reduced to
//! `[a-z0-9_]`: `let x_theta = x[7];`. When a label is missing, sanitizes to
//! nothing, or two loads would get the same name, they fall back to
//! `<input>_<nz>`. Computed values are `w0`, `w1`, ... in the order they are
//! defined. No local may shadow an argument or the kernel itself; a clash
//! (only possible with odd argument names such as `w3`) is resolved by a
//! numeric suffix.

use std::collections::{BTreeMap, BTreeSet};

use crate::graph::{Graph, Node, ValueId};
use crate::ir::Ir;

/// The local name of each value that has one, indexed by value.
pub(crate) struct LocalNames {
    names: Vec<Option<String>>,
}

impl LocalNames {
    /// Names the values in `order` (loads first, then computed values, as
    /// they will be emitted). Constants and `sin_cos` pairs get no name.
    pub(crate) fn assign(ir: &Ir, graph: &Graph, order: &[ValueId]) -> Self {
        let mut taken: BTreeSet<String> = ir
            .inputs
            .iter()
            .chain(&ir.outputs)
            .map(|argument| argument.name.clone())
            .collect();
        taken.insert(ir.name.clone());
        let mut names = vec![None; graph.len()];

        let loads: Vec<(ValueId, usize, usize)> = order
            .iter()
            .filter_map(|&value| match *graph.node(value) {
                Node::Input { arg, nz } => Some((value, arg, nz)),
                _ => None,
            })
            .collect();
        let labelled: Vec<Option<String>> = loads
            .iter()
            .map(|&(_, arg, nz)| label_name(ir, arg, nz))
            .collect();
        let mut uses: BTreeMap<&str, usize> = BTreeMap::new();
        for name in labelled.iter().flatten() {
            *uses.entry(name).or_default() += 1;
        }
        for (&(value, arg, nz), labelled) in loads.iter().zip(&labelled) {
            let name = match labelled {
                Some(name) if uses[name.as_str()] == 1 && !taken.contains(name) => name.clone(),
                _ => format!("{}_{nz}", ir.inputs[arg].name.to_ascii_lowercase()),
            };
            names[value.0] = Some(claim(&mut taken, name));
        }

        let mut next = 0;
        for &value in order {
            if matches!(
                graph.node(value),
                Node::Unary(..) | Node::Binary(..) | Node::SinCosPart(..) | Node::TablePart(..)
            ) {
                names[value.0] = Some(claim(&mut taken, format!("w{next}")));
                next += 1;
            }
        }
        LocalNames { names }
    }

    /// The name of `value`, if it has one.
    pub(crate) fn get(&self, value: ValueId) -> Option<&str> {
        self.names.get(value.0).and_then(|name| name.as_deref())
    }
}

/// Takes `name`, or `name_2`, `name_3`, ... if it is taken.
fn claim(taken: &mut BTreeSet<String>, name: String) -> String {
    let name = if taken.contains(&name) {
        (2..)
            .map(|suffix| format!("{name}_{suffix}"))
            .find(|candidate| !taken.contains(candidate))
            .unwrap_or(name)
    } else {
        name
    };
    taken.insert(name.clone());
    name
}

/// `<input>_<row label>[_<column label>]`, if the labels give one.
fn label_name(ir: &Ir, arg: usize, nz: usize) -> Option<String> {
    let input = &ir.inputs[arg];
    let (row, column) = input.sparsity.entries().nth(nz)?;
    let row_label = sanitize(input.row_labels.get(usize::try_from(row).ok()?)?)?;
    let label = if input.sparsity.ncol == 1 {
        row_label
    } else {
        let column_label = sanitize(input.col_labels.get(usize::try_from(column).ok()?)?)?;
        format!("{row_label}_{column_label}")
    };
    Some(format!("{}_{label}", input.name.to_ascii_lowercase()))
}

/// `label` lower-cased, with every run of characters other than ASCII
/// letters and digits turned into one `_`, trimmed; `None` if nothing is left.
fn sanitize(label: &str) -> Option<String> {
    let mut name = String::with_capacity(label.len());
    for c in label.chars() {
        if c.is_ascii_alphanumeric() {
            name.push(c.to_ascii_lowercase());
        } else if !name.ends_with('_') {
            name.push('_');
        }
    }
    let name = name.trim_matches('_');
    (!name.is_empty()).then(|| name.to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sanitizes_labels() {
        assert_eq!(sanitize("theta").as_deref(), Some("theta"));
        assert_eq!(sanitize("x_n").as_deref(), Some("x_n"));
        assert_eq!(sanitize("Ixz").as_deref(), Some("ixz"));
        assert_eq!(sanitize(" d/dt (u) ").as_deref(), Some("d_dt_u"));
        assert_eq!(sanitize("φ"), None);
        assert_eq!(sanitize("__"), None);
        assert_eq!(sanitize(""), None);
    }

    #[test]
    fn claims_unique_names() {
        let mut taken = BTreeSet::from(["w3".to_owned()]);
        assert_eq!(claim(&mut taken, "w3".into()), "w3_2");
        assert_eq!(claim(&mut taken, "w3".into()), "w3_3");
        assert_eq!(claim(&mut taken, "w4".into()), "w4");
    }

    fn names_for(inputs: &str) -> Vec<String> {
        let json = format!(
            r#"{{"format": "flightgen-ir", "format_version": 2, "name": "k", "doc": "",
            "inputs": [{inputs}], "outputs": [], "n_slots": 0, "instructions": []}}"#
        );
        let ir = crate::ir::decode(&json, "k.json").unwrap();
        let mut graph = Graph::default();
        let mut order = Vec::new();
        for (arg, input) in ir.inputs.iter().enumerate() {
            for nz in 0..input.sparsity.nnz() {
                order.push(graph.push(Node::Input { arg, nz }));
            }
        }
        let names = LocalNames::assign(&ir, &graph, &order);
        order
            .iter()
            .map(|&value| names.get(value).unwrap().to_owned())
            .collect()
    }

    #[test]
    fn loads_are_named_after_labels() {
        let names = names_for(
            r#"{"name": "x", "nrow": 3, "ncol": 1, "colind": [0, 3], "row": [0, 1, 2],
                "row_labels": ["u", "Theta", "φ"]},
               {"name": "P", "nrow": 2, "ncol": 1, "colind": [0, 2], "row": [0, 1]}"#,
        );
        assert_eq!(names, ["x_u", "x_theta", "x_2", "p_0", "p_1"]);
    }

    #[test]
    fn colliding_labels_fall_back_to_indices() {
        let names = names_for(
            r#"{"name": "x", "nrow": 3, "ncol": 1, "colind": [0, 3], "row": [0, 1, 2],
                "row_labels": ["a b", "a-b", "c"]},
               {"name": "x_c", "nrow": 1, "ncol": 1, "colind": [0, 1], "row": [0]}"#,
        );
        // "x_c" is an argument, so the third load cannot take that name.
        assert_eq!(names, ["x_0", "x_1", "x_2", "x_c_0"]);
    }

    #[test]
    fn matrix_loads_use_row_and_column_labels() {
        let names = names_for(
            r#"{"name": "m", "nrow": 2, "ncol": 2, "colind": [0, 2, 3], "row": [0, 1, 1],
                "row_labels": ["a", "b"], "col_labels": ["c", "d"]},
               {"name": "n", "nrow": 2, "ncol": 2, "colind": [0, 1, 2], "row": [0, 1],
                "row_labels": ["a", "b"]}"#,
        );
        assert_eq!(names, ["m_a_c", "m_b_c", "m_b_d", "n_0", "n_1"]);
    }
}
