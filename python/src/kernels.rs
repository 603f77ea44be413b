//! Every generated kernel on numpy arrays: inputs `(batch, nnz)` for each
//! argument, outputs dense `(batch, nrow, ncol)`. Batches of [`LANES`] go
//! through the kernel's batched twin (the SIMD code the sweeps use, bit for
//! bit the scalar kernel's results); the remainder through the scalar one.
//! The table comes from `flightgen::for_each_kernel!`, so a kernel that
//! derive adds is here with no edit.

use std::sync::OnceLock;

use flightgen::generated::{ArgumentInfo, KernelInfo, KERNELS};
use numpy::ndarray::{Array3, ArrayView2};
use numpy::{IntoPyArray, PyArray3, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Points per call of a batched twin: the lanes the sweeps use (f64 × 4,
/// the batched kernels' own register shape on AVX2).
pub const LANES: usize = flightgen::sweep::LANES;

/// A kernel on slices of its arguments; `None` when a length is wrong.
type Scalar = fn(&[&[f64]], &mut [&mut [f64]]) -> Option<()>;
/// Its batched twin on [`LANES`] points at once.
type Batched = fn(&[&[[f64; LANES]]], &mut [&mut [[f64; LANES]]]) -> Option<()>;

struct Entry {
    info: &'static KernelInfo,
    scalar: Scalar,
    batched: Batched,
}

macro_rules! entries {
    ($($kernel:ident, $batch:ident, $portable:ident, ($($input:ident),*), ($($output:ident),*);)*) => {
        /// `(scalar, batched)` of every kernel, in `KERNELS` order.
        fn functions() -> Vec<(Scalar, Batched)> {
            vec![$((
                |inputs, outputs| {
                    let [$($input),*] = inputs else { return None };
                    let [$($output),*] = outputs else { return None };
                    flightgen::generated::$kernel::$kernel(
                        $((*$input).try_into().ok()?),*,
                        $((&mut **$output).try_into().ok()?),*
                    );
                    Some(())
                },
                |inputs, outputs| {
                    let [$($input),*] = inputs else { return None };
                    let [$($output),*] = outputs else { return None };
                    flightgen::generated::$kernel::$batch(
                        $((*$input).try_into().ok()?),*,
                        $((&mut **$output).try_into().ok()?),*
                    );
                    Some(())
                },
            )),*]
        }
    };
}

flightgen::for_each_kernel!(entries);

fn table() -> &'static [Entry] {
    static TABLE: OnceLock<Vec<Entry>> = OnceLock::new();
    TABLE.get_or_init(|| {
        KERNELS
            .iter()
            .zip(functions())
            .map(|(info, (scalar, batched))| Entry {
                info,
                scalar,
                batched,
            })
            .collect()
    })
}

fn entry(name: &str) -> PyResult<&'static Entry> {
    table()
        .iter()
        .find(|entry| entry.info.name == name)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "`{name}` is not a generated kernel; flightgen.kernels.names() lists them"
            ))
        })
}

/// The names of every generated kernel.
#[pyfunction]
pub fn kernel_names() -> Vec<&'static str> {
    KERNELS.iter().map(|kernel| kernel.name).collect()
}

/// One argument's description: name, shape, the row labels and units.
type ArgumentDescription = (
    &'static str,
    (usize, usize),
    usize,
    Vec<&'static str>,
    Vec<&'static str>,
);

fn describe(argument: &ArgumentInfo) -> ArgumentDescription {
    (
        argument.name,
        (argument.nrow, argument.ncol),
        argument.nnz(),
        argument.row_labels.to_vec(),
        argument.row_units.to_vec(),
    )
}

/// `(inputs, outputs)` of kernel `name`, each argument
/// `(name, (nrow, ncol), nnz, row labels, row units)`.
#[pyfunction]
pub fn kernel_info(name: &str) -> PyResult<(Vec<ArgumentDescription>, Vec<ArgumentDescription>)> {
    let info = entry(name)?.info;
    Ok((
        info.inputs.iter().map(describe).collect(),
        info.outputs.iter().map(describe).collect(),
    ))
}

/// Kernel `name` at every row of its inputs (each `(batch, nnz)`, C order):
/// its outputs, each dense `(batch, nrow, ncol)`. The GIL is released
/// while the kernels run.
#[pyfunction]
pub fn call_kernel<'py>(
    py: Python<'py>,
    name: &str,
    inputs: Vec<PyReadonlyArray2<'py, f64>>,
) -> PyResult<Vec<Bound<'py, PyArray3<f64>>>> {
    let entry = entry(name)?;
    let views: Vec<ArrayView2<f64>> = inputs.iter().map(|input| input.as_array()).collect();
    let batch = check_inputs(entry.info, &views)?;
    let slices = views
        .iter()
        .map(|view| {
            view.as_slice().ok_or_else(|| {
                PyValueError::new_err(format!("{name}: inputs must be C-contiguous"))
            })
        })
        .collect::<PyResult<Vec<&[f64]>>>()?;
    let mut outputs: Vec<Array3<f64>> = entry
        .info
        .outputs
        .iter()
        .map(|argument| Array3::zeros((batch, argument.nrow, argument.ncol)))
        .collect();
    let mut dense: Vec<&mut [f64]> = outputs
        .iter_mut()
        .map(|output| output.as_slice_mut().unwrap_or_default())
        .collect();
    py.detach(|| evaluate(entry, &slices, batch, &mut dense));
    Ok(outputs
        .into_iter()
        .map(|output| output.into_pyarray(py))
        .collect())
}

/// The batch size, or what is wrong with the inputs.
fn check_inputs(info: &KernelInfo, views: &[ArrayView2<f64>]) -> PyResult<usize> {
    if views.len() != info.inputs.len() {
        return Err(PyValueError::new_err(format!(
            "{} takes {} inputs ({}), and {} were given",
            info.name,
            info.inputs.len(),
            info.inputs
                .iter()
                .map(|a| a.name)
                .collect::<Vec<_>>()
                .join(", "),
            views.len()
        )));
    }
    let batch = views.first().map_or(1, |v| v.nrows());
    for (argument, view) in info.inputs.iter().zip(views) {
        if view.ncols() != argument.nnz() || view.nrows() != batch {
            return Err(PyValueError::new_err(format!(
                "{} input `{}`: expected {} values per point ({batch} points, as the first input has), got shape {:?}",
                info.name,
                argument.name,
                argument.nnz(),
                view.shape()
            )));
        }
    }
    Ok(batch)
}

/// Where each stored value of `argument` goes in its dense row-major
/// `nrow × ncol` block (structural zeros stay 0).
fn dense_positions(argument: &ArgumentInfo) -> Vec<usize> {
    (0..argument.ncol)
        .flat_map(|column| {
            (argument.colind[column]..argument.colind[column + 1])
                .map(move |k| argument.row[k] * argument.ncol + column)
        })
        .collect()
}

/// The kernel at each of `batch` points of `inputs` (point after point,
/// each argument's values together), into the dense `outputs`: groups of
/// [`LANES`] points through the batched twin, the remainder one by one.
fn evaluate(entry: &Entry, inputs: &[&[f64]], batch: usize, outputs: &mut [&mut [f64]]) {
    let info = entry.info;
    let in_len: Vec<usize> = info.inputs.iter().map(ArgumentInfo::nnz).collect();
    let positions: Vec<Vec<usize>> = info.outputs.iter().map(dense_positions).collect();
    let block: Vec<usize> = info.outputs.iter().map(|a| a.nrow * a.ncol).collect();
    // One set of lane buffers, refilled for each group of LANES points.
    let mut lanes_in: Vec<Vec<[f64; LANES]>> =
        in_len.iter().map(|&n| vec![[0.0; LANES]; n]).collect();
    let mut lanes_out: Vec<Vec<[f64; LANES]>> = positions
        .iter()
        .map(|p| vec![[0.0; LANES]; p.len()])
        .collect();
    let whole = batch / LANES * LANES;
    for first in (0..whole).step_by(LANES) {
        for (a, lanes) in lanes_in.iter_mut().enumerate() {
            to_lanes(inputs[a], lanes, first);
        }
        let ins: Vec<&[[f64; LANES]]> = lanes_in.iter().map(Vec::as_slice).collect();
        let mut outs: Vec<&mut [[f64; LANES]]> =
            lanes_out.iter_mut().map(Vec::as_mut_slice).collect();
        // The lengths were checked against the kernel's own: this is Some.
        let _ = (entry.batched)(&ins, &mut outs);
        for (o, lanes) in lanes_out.iter().enumerate() {
            for (lane_values, &at) in lanes.iter().zip(&positions[o]) {
                for (lane, value) in lane_values.iter().enumerate() {
                    outputs[o][(first + lane) * block[o] + at] = *value;
                }
            }
        }
    }
    let mut scratch: Vec<Vec<f64>> = positions.iter().map(|p| vec![0.0; p.len()]).collect();
    for point in whole..batch {
        let ins: Vec<&[f64]> = (0..inputs.len())
            .map(|a| &inputs[a][point * in_len[a]..(point + 1) * in_len[a]])
            .collect();
        let mut outs: Vec<&mut [f64]> = scratch.iter_mut().map(Vec::as_mut_slice).collect();
        let _ = (entry.scalar)(&ins, &mut outs);
        for (o, values) in scratch.iter().enumerate() {
            for (value, &at) in values.iter().zip(&positions[o]) {
                outputs[o][point * block[o] + at] = *value;
            }
        }
    }
}

/// Points `first..first + LANES` of an argument (`lanes.len()` values per
/// point) into `lanes`, one lane array per value.
fn to_lanes(values: &[f64], lanes: &mut [[f64; LANES]], first: usize) {
    let len = lanes.len();
    for (i, lane_values) in lanes.iter_mut().enumerate() {
        for (lane, value) in lane_values.iter_mut().enumerate() {
            *value = values[(first + lane) * len + i];
        }
    }
}
