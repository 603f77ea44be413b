//! Whole-bench repeats (`--repeat N`): every figure of the report becomes the
//! median over the runs, and a mirror of the report, `"spread"`, holds the
//! `[min, max]` of each figure over the runs.
//!
//! The reports of the runs have the same shape (the same code wrote them), so
//! they are combined leaf by leaf: numbers by median and range; anything else
//! (names, flags, `null` where a column was not measured) is the first run's.

use serde_json::{Map, Value};

/// The median of `values` (the middle one for an odd count, the mean of the
/// two middle ones for an even count); `None` when there are none.
pub fn median(values: &[f64]) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(sorted[n / 2]),
        _ => Some(0.5 * (sorted[n / 2 - 1] + sorted[n / 2])),
    }
}

/// The reports of several runs combined: (medians, spread). `runs` must not
/// be empty.
pub fn combine(runs: &[Value]) -> (Value, Value) {
    assert!(!runs.is_empty(), "at least one run to combine");
    (median_tree(runs), spread_tree(runs))
}

fn numbers(runs: &[Value]) -> Vec<f64> {
    runs.iter().filter_map(Value::as_f64).collect()
}

fn median_tree(runs: &[Value]) -> Value {
    match &runs[0] {
        Value::Object(first) => Value::Object(
            first
                .keys()
                .map(|key| (key.clone(), median_tree(&field(runs, key))))
                .collect::<Map<_, _>>(),
        ),
        Value::Array(first) => Value::Array(
            (0..first.len())
                .map(|i| median_tree(&element(runs, i)))
                .collect(),
        ),
        _ => {
            let values = numbers(runs);
            // Counts that are the same in every run stay as they are
            // (integers stay integers); the median of an odd count is one of
            // the runs' own figures.
            if values.is_empty() || values.iter().all(|v| *v == values[0]) {
                return runs[0].clone();
            }
            median(&values).map_or(Value::Null, Value::from)
        }
    }
}

fn spread_tree(runs: &[Value]) -> Value {
    match &runs[0] {
        Value::Object(first) => Value::Object(
            first
                .keys()
                .map(|key| (key.clone(), spread_tree(&field(runs, key))))
                .collect::<Map<_, _>>(),
        ),
        Value::Array(first) => Value::Array(
            (0..first.len())
                .map(|i| spread_tree(&element(runs, i)))
                .collect(),
        ),
        _ => {
            let values = numbers(runs);
            if values.is_empty() {
                return Value::Null;
            }
            let min = values.iter().copied().fold(f64::INFINITY, f64::min);
            let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            Value::from(vec![min, max])
        }
    }
}

fn field(runs: &[Value], key: &str) -> Vec<Value> {
    runs.iter()
        .map(|run| run.get(key).cloned().unwrap_or(Value::Null))
        .collect()
}

fn element(runs: &[Value], i: usize) -> Vec<Value> {
    runs.iter()
        .map(|run| run.get(i).cloned().unwrap_or(Value::Null))
        .collect()
}

/// `value` with `digits` decimals, followed by its spread ` (min–max)` when
/// `spread` is a `[min, max]` of a figure that moved; "n/a" for no figure.
pub fn with_spread(value: &Value, spread: &Value, digits: usize) -> String {
    let Some(v) = value.as_f64() else {
        return "n/a".to_owned();
    };
    match spread.as_array().map(|range| {
        (
            range.first().and_then(Value::as_f64),
            range.get(1).and_then(Value::as_f64),
        )
    }) {
        Some((Some(min), Some(max))) if min != max => {
            format!("{v:.digits$} ({min:.digits$}–{max:.digits$})")
        }
        _ => format!("{v:.digits$}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&[7.5]), Some(7.5));
        assert_eq!(median(&[]), None);
    }

    #[test]
    fn combines_every_figure_by_median_and_range() {
        let runs = [
            json!({"kernels": [{"name": "k", "ns": {"generated": 10.0, "casadi_c": null}}], "threads": 2}),
            json!({"kernels": [{"name": "k", "ns": {"generated": 30.0, "casadi_c": null}}], "threads": 2}),
            json!({"kernels": [{"name": "k", "ns": {"generated": 12.0, "casadi_c": null}}], "threads": 2}),
        ];
        let (median, spread) = combine(&runs);
        assert_eq!(
            median,
            json!({"kernels": [{"name": "k", "ns": {"generated": 12.0, "casadi_c": null}}], "threads": 2})
        );
        assert_eq!(spread["kernels"][0]["ns"]["generated"], json!([10.0, 30.0]));
        assert_eq!(spread["kernels"][0]["ns"]["casadi_c"], Value::Null);
        assert_eq!(spread["kernels"][0]["name"], Value::Null);
        assert_eq!(spread["threads"], json!([2.0, 2.0]));
        // Integers the same in every run stay integers.
        assert!(median["threads"].is_u64());
    }

    #[test]
    fn one_run_is_its_own_median_with_an_empty_spread() {
        let run = json!({"a": 1.5, "b": [2.0, "x"]});
        let (median, spread) = combine(std::slice::from_ref(&run));
        assert_eq!(median, run);
        assert_eq!(spread, json!({"a": [1.5, 1.5], "b": [[2.0, 2.0], null]}));
    }

    #[test]
    fn prints_the_spread_only_when_the_figure_moved() {
        assert_eq!(
            with_spread(&json!(12.04), &json!([11.0, 13.5]), 1),
            "12.0 (11.0–13.5)"
        );
        assert_eq!(
            with_spread(&json!(12.04), &json!([12.04, 12.04]), 1),
            "12.0"
        );
        assert_eq!(with_spread(&json!(12.04), &Value::Null, 2), "12.04");
        assert_eq!(with_spread(&Value::Null, &json!([1.0, 2.0]), 1), "n/a");
    }
}
