//! CasADi's own evaluation of the table kernels at points inside every grid,
//! beyond every edge, on every breakpoint and one ulp either side of it:
//! `tests/data/tables/<kernel>.txt`, written by
//! `derive/flightgen_derive/table_samples.py` through `scripts/regen` (and
//! checked for staleness by `scripts/regen --check`), so the comparison
//! needs no Python.

use std::fs;

use crate::repo_root;

/// Points and CasADi's results of one kernel: each row holds the input
/// nonzeros, then the output nonzeros.
pub struct Samples {
    /// Input nonzeros per row.
    pub inputs: usize,
    /// The rows.
    pub rows: Vec<Vec<f64>>,
}

/// The samples of `kernel`. Panics naming the file if it is missing or
/// malformed (run `scripts/regen`).
pub fn load(kernel: &str) -> Samples {
    let path = repo_root().join(format!("tests/data/tables/{kernel}.txt"));
    let text = fs::read_to_string(&path)
        .unwrap_or_else(|error| panic!("{}: {error} (run scripts/regen)", path.display()));
    let mut lines = text.lines().filter(|line| !line.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("a header line").split(' ').collect();
    let (inputs, outputs): (usize, usize) = match header.as_slice() {
        ["inputs", n, "outputs", m] => (n.parse().unwrap(), m.parse().unwrap()),
        _ => panic!("{}: bad header {header:?}", path.display()),
    };
    let rows = lines
        .map(|line| {
            let row: Vec<f64> = line
                .split(' ')
                .map(|word| f64::from_bits(u64::from_str_radix(word, 16).unwrap()))
                .collect();
            assert_eq!(row.len(), inputs + outputs, "{}: {line}", path.display());
            row
        })
        .collect();
    Samples { inputs, rows }
}

/// One disagreement: the point, the output index, the kernel's value,
/// CasADi's, and the error `|a − b| / max(1, |b|)`.
pub type Disagreement = (Vec<f64>, usize, f64, f64, f64);

/// Runs `kernel` at every sample point of `name`; returns the number of
/// points and the worst disagreement with CasADi (NaN counts as infinite).
pub fn compare<const N: usize, const M: usize>(
    name: &str,
    kernel: impl Fn(&[f64; N], &mut [f64; M]),
) -> (usize, Option<Disagreement>) {
    let samples = load(name);
    assert_eq!(samples.inputs, N, "{name}: inputs");
    let mut worst: Option<Disagreement> = None;
    for row in &samples.rows {
        let x: [f64; N] = row[..N].try_into().expect("N inputs");
        let mut y = [f64::NAN; M];
        kernel(&x, &mut y);
        for (k, (&actual, &expected)) in y.iter().zip(&row[N..]).enumerate() {
            let error = (actual - expected).abs() / expected.abs().max(1.0);
            let error = if error.is_nan() { f64::INFINITY } else { error };
            if worst.as_ref().map_or(true, |w| error > w.4) {
                worst = Some((x.to_vec(), k, actual, expected, error));
            }
        }
    }
    (samples.rows.len(), worst)
}
