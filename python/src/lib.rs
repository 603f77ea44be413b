//! `flightgen._native`: the native half of the `flightgen` Python package.
//!
//! The Python half (`python/flightgen/`) holds the API users read, with its
//! docstrings and stubs; this module is what it stands on:
//!
//! - [`vehicle`]: a loaded model file of any kind, its trim, linear model
//!   and modes, through the one vehicle interface and the command line's
//!   own JSON builders, so the keys are the CLI's;
//! - [`kernels`]: every generated kernel on numpy arrays, batched over a
//!   leading axis on the kernels' batched twins;
//! - [`commands`]: the command line's subcommands run in the process
//!   (`simulate`, `sweep`, `montecarlo`), with the GIL released;
//! - [`montecarlo`]: Monte Carlo in shards for a Dask cluster, put
//!   together into the command line's outputs.
//!
//! Errors are the CLI's messages: bad input is `ValueError` (a missing file
//! `FileNotFoundError`), a failed analysis `flightgen.AnalysisError`.

use pyo3::prelude::*;

mod commands;
mod errors;
mod kernels;
mod montecarlo;
mod vehicle;

#[pymodule]
fn _native(module: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = module.py();
    module.add("AnalysisError", py.get_type::<errors::AnalysisError>())?;
    module.add_class::<vehicle::Aircraft>()?;
    module.add_class::<vehicle::Trim>()?;
    module.add_class::<montecarlo::MonteCarloPlan>()?;
    module.add_function(wrap_pyfunction!(commands::execute, module)?)?;
    module.add_function(wrap_pyfunction!(commands::toml_text, module)?)?;
    module.add_function(wrap_pyfunction!(kernels::kernel_names, module)?)?;
    module.add_function(wrap_pyfunction!(kernels::kernel_info, module)?)?;
    module.add_function(wrap_pyfunction!(kernels::call_kernel, module)?)?;
    module.add("BATCH_LANES", kernels::LANES)?;
    Ok(())
}
