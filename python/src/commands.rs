//! The command line's subcommands, run in this process: the Python half
//! asks for `--json` and `--csv` files, so the numbers and keys are the
//! CLI's own.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::errors::to_py;

/// Runs `flightgen ARGS…` (without the program name) with the GIL
/// released: what it prints. A usage error is a `ValueError` with clap's
/// message; the subcommand's failures are those of [`to_py`]. A run that
/// stops early still writes its files, then raises its `AnalysisError`.
#[pyfunction]
pub fn execute(py: Python<'_>, args: Vec<String>) -> PyResult<String> {
    let argv = std::iter::once("flightgen".to_owned()).chain(args);
    match py.detach(|| flightgen_cli::execute(argv)) {
        Ok(result) => result.map_err(to_py),
        Err(usage) => Err(PyValueError::new_err(usage.render().to_string())),
    }
}

/// A scenario given as a dict, as the text of a TOML file: tables,
/// arrays, strings, integers, floats and booleans, as a scenario file
/// holds them. Anything else (`None`, an object) is a `ValueError` naming
/// where it is.
#[pyfunction]
pub fn toml_text(table: &Bound<'_, PyAny>) -> PyResult<String> {
    let value: toml::Table = pythonize::depythonize(table)
        .map_err(|error| PyValueError::new_err(format!("scenario dict: {error}")))?;
    toml::to_string(&value)
        .map_err(|error| PyValueError::new_err(format!("scenario dict: {error}")))
}
