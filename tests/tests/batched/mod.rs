//! The batched kernels against the scalar ones, lane by lane.
//!
//! Each batched op computes the scalar op's bits in each lane (codegen/src/emit/batch.rs:
//! IEEE arithmetic and `sqrt` in vector registers, flightgen's own `atan2` and
//! `asin` the same code in both, the other functions per lane),
//! so each lane must equal the scalar kernel at that point bit for bit (any
//! NaN equals any NaN: packed and scalar instructions may propagate
//! different NaN payloads). Checked for every kernel of the generated
//! registry (`flightgen::generated::KERNELS`, called through
//! `flightgen::for_each_kernel!`, so no kernel can be left out), in f64 × 4
//! lanes and f32 × 8 lanes, at 10,000 random points each, in both copies:
//! `k_batch` (on this machine's AVX registers, `F64x4` and `F32x8`, when it
//! has AVX2) and `k_batch_portable` (arrays, as on a CPU without). Lanes are
//! drawn independently, so a batch mixes atmosphere layers (every aircraft
//! kernel has their branches; the test asserts such mixed batches occur),
//! table cells and the regions beyond both table edges; one batch in five
//! has a NaN in one input of one lane, and the other lanes must still equal
//! their scalar values.
//!
//! Each kernel is monomorphized once per float type and lane count, behind
//! a function pointer that takes its arrays as slices; one driver,
//! [`check`], runs every kernel. Each float type is a test binary of its
//! own (`batched_f64.rs`, `batched_f32.rs`), so that the two sets of
//! copies compile side by side.

use core::array::from_fn;

use flightgen::aircraft::Aircraft;
use flightgen::generated::{ArgumentInfo, KernelInfo, KERNELS};
use flightgen::layout::{
    state_index, AIRCRAFT_PARAM_LEN, AIRCRAFT_PARAM_NAMES, CONTROL_NAMES, STATE_NAMES,
};
use flightgen::Real;
use flightgen_tests::repo_root;
use flightgen_tests::sample::{aircraft_point, perturbed_aircraft};

/// Points per kernel and float type.
const POINTS: usize = 10_000;

/// Every input of one point, in argument order.
type Point = Vec<Vec<f64>>;

/// A scalar kernel with its arrays as slices (each of its array's length).
type Scalar<T> = fn(&[&[T]], &mut [&mut [T]]);
/// A batched kernel with its arrays as slices.
type Batched<T, const N: usize> = fn(&[&[[T; N]]], &mut [&mut [[T; N]]]);

/// One kernel and its two batched copies.
struct Twins<T, const N: usize> {
    name: &'static str,
    scalar: Scalar<T>,
    batch: Batched<T, N>,
    portable: Batched<T, N>,
}

/// `twins::<T, N>()`: every kernel of `for_each_kernel!`, in its order.
macro_rules! twins {
    ($($kernel:ident, $batch:ident, $portable:ident, ($($input:ident),*), ($($output:ident),*);)*) => {
        fn twins<T: Real, const N: usize>() -> Vec<Twins<T, N>> {
            vec![$(Twins {
                name: stringify!($kernel),
                scalar: |inputs, outputs| {
                    let [$($input),*] = inputs else { panic!("{} inputs", inputs.len()) };
                    let [$($output),*] = outputs else { panic!("{} outputs", outputs.len()) };
                    flightgen::generated::$kernel::$kernel(
                        $((*$input).try_into().expect("input length")),*,
                        $((&mut **$output).try_into().expect("output length")),*
                    );
                },
                batch: |inputs, outputs| {
                    let [$($input),*] = inputs else { panic!("{} inputs", inputs.len()) };
                    let [$($output),*] = outputs else { panic!("{} outputs", outputs.len()) };
                    flightgen::generated::$kernel::$batch(
                        $((*$input).try_into().expect("input length")),*,
                        $((&mut **$output).try_into().expect("output length")),*
                    );
                },
                portable: |inputs, outputs| {
                    let [$($input),*] = inputs else { panic!("{} inputs", inputs.len()) };
                    let [$($output),*] = outputs else { panic!("{} outputs", outputs.len()) };
                    flightgen::generated::$kernel::$portable(
                        $((*$input).try_into().expect("input length")),*,
                        $((&mut **$output).try_into().expect("output length")),*
                    );
                },
            }),*]
        }
    };
}

flightgen::for_each_kernel!(twins);

fn b747() -> [f64; AIRCRAFT_PARAM_LEN] {
    Aircraft::load(repo_root().join("core/aircraft/b747.toml"))
        .expect("b747.toml loads")
        .params()
}

/// An aircraft (x, u, p): anywhere in the envelope, every atmosphere layer.
fn aircraft(rng: &mut fastrand::Rng, base: &[f64; AIRCRAFT_PARAM_LEN]) -> Point {
    let (x, u) = aircraft_point(rng);
    vec![
        x.to_vec(),
        u.to_vec(),
        perturbed_aircraft(rng, base).to_vec(),
    ]
}

/// A trim (z, c, p): α, δe, δT and V, h (−500 m … 30 km), γ.
fn trim(rng: &mut fastrand::Rng, base: &[f64; AIRCRAFT_PARAM_LEN]) -> Point {
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    let z = vec![
        range(-0.2, 0.4),
        range(-0.2, 0.2),
        range(-0.4, 0.4),
        range(-0.3, 0.3),
        range(-0.3, 0.3),
        range(0.0, 1.0),
    ];
    let c = vec![
        range(60.0, 320.0),
        range(-500.0, 30_000.0),
        range(-0.2, 0.2),
        range(-0.1, 0.1),
        range(-0.05, 0.05),
    ];
    vec![z, c, perturbed_aircraft(rng, base).to_vec()]
}

/// Any other kernel: each input nonzero spread over a few orders of
/// magnitude and both signs, or, one time in four, a small integer (table
/// breakpoints are often integers: points exactly on a breakpoint). Values
/// are not physical; the property checked does not need them to be.
fn generic(rng: &mut fastrand::Rng, inputs: &[ArgumentInfo]) -> Point {
    inputs
        .iter()
        .map(|input| {
            (0..input.nnz())
                .map(|_| {
                    if rng.u8(0..4) == 0 {
                        f64::from(rng.i32(-40..=60))
                    } else {
                        (rng.f64() * 2.0 - 1.0) * 10f64.powf(rng.f64() * 7.0 - 3.0)
                    }
                })
                .collect()
        })
        .collect()
}

/// Whether a scalar and a lane agree: the same bits, or both NaN.
fn same<T: Real>(lane: T, scalar: T) -> bool {
    (lane.is_nan() && scalar.is_nan())
        || lane.to_f64() == scalar.to_f64() && lane.is_sign_negative() == scalar.is_sign_negative()
}

/// The layer of the standard atmosphere at geopotential-ish height `h` (m).
fn layer(h: f64) -> u8 {
    if h < 11_000.0 {
        0
    } else if h < 20_000.0 {
        1
    } else {
        2
    }
}

/// Whether `kernel`'s inputs are exactly `inputs`: names and row labels.
fn inputs_are(kernel: &KernelInfo, inputs: &[(&str, &[&str])]) -> bool {
    kernel.inputs.len() == inputs.len()
        && kernel
            .inputs
            .iter()
            .zip(inputs)
            .all(|(input, (name, labels))| input.name == *name && input.row_labels == *labels)
}

/// Which generator a kernel's points come from, chosen by its inputs'
/// names and labels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Generator {
    /// [`aircraft`]: inputs `x`, `u`, `p` labelled as the aircraft's state,
    /// controls and parameters.
    Aircraft,
    /// [`trim`]: inputs `z` = (α, β, δe, δa, δr, δT), `c` = (V, h, γ, ψ̇,
    /// q_pull), and the aircraft's `p`.
    Trim,
    /// [`generic`]: every other kernel.
    Generic,
}

fn generator(kernel: &KernelInfo) -> Generator {
    let aircraft_params = &AIRCRAFT_PARAM_NAMES[..];
    if inputs_are(
        kernel,
        &[
            ("x", &STATE_NAMES),
            ("u", &CONTROL_NAMES),
            ("p", aircraft_params),
        ],
    ) {
        Generator::Aircraft
    } else if inputs_are(
        kernel,
        &[
            ("z", &["alpha", "beta", "de", "da", "dr", "dt"]),
            ("c", &["V", "h", "gamma", "psi_dot", "q_pull"]),
            ("p", aircraft_params),
        ],
    ) {
        Generator::Trim
    } else {
        Generator::Generic
    }
}

/// Checks `twins` (the kernel `info`) at [`POINTS`] points from `sample`;
/// returns the number of batches whose lanes took different atmosphere
/// layers (per `layer_of`, a function of a point).
fn check<T: Real, const N: usize>(
    twins: &Twins<T, N>,
    info: &KernelInfo,
    sample: &dyn Fn(&mut fastrand::Rng) -> Point,
    layer_of: &dyn Fn(&Point) -> Option<u8>,
) -> usize {
    let name = twins.name;
    let what = format!("{name} ({}×{N})", core::any::type_name::<T>());
    let mut rng = fastrand::Rng::with_seed(0xBA7C4 ^ name.len() as u64);
    let mut mixed = 0;
    let zero_lanes = |outputs: &[ArgumentInfo]| -> Vec<Vec<[T; N]>> {
        outputs
            .iter()
            .map(|output| vec![[T::zero(); N]; output.nnz()])
            .collect()
    };
    let (mut batched, mut portable) = (zero_lanes(info.outputs), zero_lanes(info.outputs));
    let mut scalar: Vec<Vec<T>> = info
        .outputs
        .iter()
        .map(|output| vec![T::zero(); output.nnz()])
        .collect();
    for batch in 0..POINTS / N {
        let mut points: [Point; N] = from_fn(|_| sample(&mut rng));
        let layers: Vec<Option<u8>> = points.iter().map(layer_of).collect();
        if layers[0].is_some() && layers.iter().any(|l| *l != layers[0]) {
            mixed += 1;
        }
        if batch % 5 == 4 {
            let lane = rng.usize(0..N);
            let arg = rng.usize(0..points[lane].len());
            if !points[lane][arg].is_empty() {
                let nz = rng.usize(0..points[lane][arg].len());
                points[lane][arg][nz] = f64::NAN;
            }
        }
        let inputs: Vec<Vec<[T; N]>> = (0..info.inputs.len())
            .map(|a| {
                (0..info.inputs[a].nnz())
                    .map(|i| from_fn(|lane| T::literal(points[lane][a][i])))
                    .collect()
            })
            .collect();
        let input_slices: Vec<&[[T; N]]> = inputs.iter().map(Vec::as_slice).collect();
        for (outputs, kernel) in [(&mut batched, twins.batch), (&mut portable, twins.portable)] {
            let mut output_slices: Vec<&mut [[T; N]]> =
                outputs.iter_mut().map(Vec::as_mut_slice).collect();
            kernel(&input_slices, &mut output_slices);
        }
        for lane in 0..N {
            let lane_inputs: Vec<Vec<T>> = inputs
                .iter()
                .map(|input| input.iter().map(|lanes| lanes[lane]).collect())
                .collect();
            let lane_slices: Vec<&[T]> = lane_inputs.iter().map(Vec::as_slice).collect();
            let mut output_slices: Vec<&mut [T]> =
                scalar.iter_mut().map(Vec::as_mut_slice).collect();
            (twins.scalar)(&lane_slices, &mut output_slices);
            for (o, ((lanes, portable), values)) in
                batched.iter().zip(&portable).zip(&scalar).enumerate()
            {
                let output = info.outputs[o].name;
                for (i, ((lanes, portable), &value)) in
                    lanes.iter().zip(portable).zip(values).enumerate()
                {
                    assert!(
                        same(lanes[lane], portable[lane]),
                        "{what}: {output}[{i}] lane {lane}: dispatched {:e}, portable {:e}, point {:?}",
                        lanes[lane].to_f64().unwrap_or(f64::NAN),
                        portable[lane].to_f64().unwrap_or(f64::NAN),
                        points[lane]
                    );
                    assert!(
                        same(lanes[lane], value),
                        "{what}: {output}[{i}] lane {lane}: batched {:e}, scalar {:e}, point {:?}",
                        lanes[lane].to_f64().unwrap_or(f64::NAN),
                        value.to_f64().unwrap_or(f64::NAN),
                        points[lane]
                    );
                }
            }
        }
    }
    mixed
}

/// Stack for the thread [`every_kernel`] checks on (bytes). This package is
/// compiled at opt-level 0 (the workspace's Cargo.toml), where the batched
/// `aircraft_rk4_step_jacobians` overflows the 2 MiB of a test thread; it
/// runs in 4 MiB, and this leaves it four times that.
const STACK: usize = 16 << 20;

/// Every kernel in one float type and lane count; returns the number of
/// batches of aircraft kernels that mixed atmosphere layers, and the
/// kernels checked with each generator.
pub fn every_kernel<T: Real, const N: usize>() -> (usize, Vec<(&'static str, Generator)>) {
    std::thread::scope(|scope| {
        let checking = std::thread::Builder::new()
            .stack_size(STACK)
            .spawn_scoped(scope, every_kernel_here::<T, N>)
            .expect("a thread to check on");
        checking
            .join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
    })
}

fn every_kernel_here<T: Real, const N: usize>() -> (usize, Vec<(&'static str, Generator)>) {
    let twins = twins::<T, N>();
    let names: Vec<&str> = twins.iter().map(|twins| twins.name).collect();
    let registry: Vec<&str> = KERNELS.iter().map(|kernel| kernel.name).collect();
    assert_eq!(
        names, registry,
        "for_each_kernel! and KERNELS list different kernels"
    );
    let base = b747();
    let mut mixed = 0;
    let mut checked = Vec::new();
    for (twins, info) in twins.iter().zip(KERNELS) {
        let generator = generator(info);
        mixed += match generator {
            Generator::Aircraft => check(twins, info, &|rng| aircraft(rng, &base), &|p| {
                Some(layer(-p[0][state_index::Z_D]))
            }),
            Generator::Trim => check(twins, info, &|rng| trim(rng, &base), &|p| {
                Some(layer(p[1][1]))
            }),
            Generator::Generic => check(twins, info, &|rng| generic(rng, info.inputs), &|_| None),
        };
        checked.push((info.name, generator));
    }
    (mixed, checked)
}

/// The aircraft generators are used where the hand list used them before
/// (the five aircraft kernels and the trim), and every kernel is checked.
pub fn assert_coverage(checked: &[(&str, Generator)]) {
    assert_eq!(checked.len(), KERNELS.len());
    let with = |generator| -> Vec<&str> {
        checked
            .iter()
            .filter(|(_, g)| *g == generator)
            .map(|(name, _)| *name)
            .collect()
    };
    assert_eq!(
        with(Generator::Aircraft),
        [
            "aircraft_air_data",
            "aircraft_dxdot_du",
            "aircraft_dxdot_dx",
            "aircraft_fused",
            "aircraft_xdot"
        ]
    );
    assert_eq!(with(Generator::Trim), ["aircraft_trim_steady"]);
    println!(
        "{} kernels checked against their batched twins ({} at aircraft points, {} at trim points, {} at generic points)",
        checked.len(),
        with(Generator::Aircraft).len(),
        with(Generator::Trim).len(),
        with(Generator::Generic).len()
    );
}
