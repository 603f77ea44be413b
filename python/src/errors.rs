//! The command line's failures as Python exceptions.

use flightgen_cli::Failure;
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

create_exception!(
    flightgen,
    AnalysisError,
    PyValueError,
    "The analysis found no answer for the input (no trim at the request, modes that cannot be labelled, a run that stopped): the command line's exit code 1. A ValueError, as bad input is."
);

/// Bad input is a `ValueError` (the CLI's exit code 2), a failed analysis
/// an [`AnalysisError`] (exit code 1), with the CLI's message. (A missing
/// file is a `FileNotFoundError`, raised by the Python half before the
/// native call.)
pub fn to_py(failure: Failure) -> PyErr {
    match failure {
        Failure::Input(message) => PyValueError::new_err(message),
        Failure::Analysis(message) => AnalysisError::new_err(message),
    }
}
