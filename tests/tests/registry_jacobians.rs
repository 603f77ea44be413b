//! Every Jacobian output of every generated kernel against central finite
//! differences, driven by the registry (`flightgen::generated::KERNELS`,
//! called through `flightgen::for_each_kernel!`), so a new kernel with a
//! Jacobian cannot go unchecked.
//!
//! An output named `d<f>_d<x>`, where `x` is an input of the kernel, is the
//! Jacobian ∂f/∂x (ARCHITECTURE.md). `f` is the kernel's own output of that
//! name (the fused and trim kernels), or else the output of that name of the
//! kernel whose inputs are the same (names, lengths and labels) and whose
//! `f` has the Jacobian's rows (`aircraft_dxdot_dx` → `aircraft_xdot`,
//! `brick_aero_jacobian` → `brick_aero`). A Jacobian output with no such
//! `f` fails the test unless it is in [`EXCLUDED`], and every entry there
//! must be such an output.
//!
//! The points: the generators of the other tests for the vehicles that
//! have one (the aircraft's `aircraft_point`, the F-16's `random_point`, the
//! rigid body's and the round Earth's samplers, with a wind of up to 40 m/s
//! for its outputs), the 747's and the F-16's
//! parameter arrays, and otherwise each input from a range chosen by its
//! row label and unit ([`RANGES`]); an input whose label has no range fails
//! the test, naming it.
//!
//! The comparison (stated norm, relative): with `s_j = max(1, |x_j|)` the
//! scale of variable j (10⁴ m for a round Earth's ECEF position, [`scale`])
//! and the step `h_j = ε^(1/3)·s_j`, each entry must satisfy
//! `|J_ij − D_ij|·s_j ≤ TOLERANCE·R_i`, where `D` is the central difference
//! and `R_i = max(|f_i|, max_j |J_ij|·s_j)` the size of output i and of its
//! change over the scale of each variable. For a smooth f the central
//! difference errs by O(ε^(2/3)) ≈ 4e-11 of that size (truncation and
//! rounding balanced by the step); [`TOLERANCE`] = 1e-6 is the tolerance of
//! every other finite-difference test of tests/, and leaves room (the
//! truncation error grows with the square) for an f that changes on scales
//! up to ~150 times shorter than `s_j`. The worst seen is 3.2e-8 of `R_i`
//! (`earth_wgs84_output_jacobians`' dy_dx: the atmosphere over 10⁴ m of
//! position), the others' below 3.1e-9 (printed for each output with
//! `--nocapture`).
//!
//! An angle output's change (unit rad) is taken modulo 2π: α, the Euler
//! angles and the longitude wrap at ±π, where no derivative jumps.
//!
//! Kinks (table breakpoints, atmosphere layers, clamps, engine thresholds):
//! a central difference across one is neither one-sided slope. A point is
//! redrawn when, along some variable, the kernel's own Jacobian jumps within
//! the stencil: `|J(x + h e_j) − 2 J(x) + J(x − h e_j)|·s_j > KINK·R_i`
//! (smooth, that second difference is O(ε^(2/3)) of `R_i`; a kink puts its
//! whole slope change there, and a kink below the threshold moves the
//! central difference by at most half of it, `KINK/2`, within
//! [`TOLERANCE`]). At most [`MAX_REDRAWN`] of the draws may be redrawn.

use std::f64::consts::PI;

use flightgen::aircraft::Aircraft;
use flightgen::generated::{ArgumentInfo, KernelInfo, KERNELS};
use flightgen::layout::{
    AIRCRAFT_PARAM_LEN, AIRCRAFT_PARAM_NAMES, CONTROL_NAMES, F16_CONTROL_NAMES, F16_PARAM_NAMES,
    F16_STATE_NAMES, FORCE_MOMENT_NAMES, FULL_INERTIA_PARAM_NAMES, RIGID_BODY_PARAM_NAMES,
    STATE_NAMES,
};
use flightgen_tests::earth_reference::{sample as earth_sample, WGS84};
use flightgen_tests::f16_reference;
use flightgen_tests::repo_root;
use flightgen_tests::sample::{aircraft_point, perturbed_aircraft, Sampler};

/// `|J_ij − D_ij|·s_j ≤ TOLERANCE·R_i` (module docs).
const TOLERANCE: f64 = 1e-6;
/// The jump of the kernel's Jacobian within a stencil, relative to `R_i`,
/// above which the point is redrawn (module docs).
const KINK: f64 = 1e-7;
/// Points checked per Jacobian output.
const POINTS: usize = 200;
/// The largest fraction of draws that may be redrawn for a kink or a
/// non-finite value.
const MAX_REDRAWN: f64 = 0.1;

/// Jacobian outputs the registry cannot pair with their function, each with
/// why and where it is checked instead.
const EXCLUDED: &[(&str, &str, &str)] = &[(
    "table_example_gradient",
    "dcroll_dx",
    "no kernel outputs `croll` (it is table_example's y[c_roll]); tests/tests/tables.rs \
     checks this gradient against CasADi's own evaluation at 500 points",
)];

/// Ranges of the inputs without a generator of their own, by row label and
/// unit: physical values, inside the tables where the models have them.
const RANGES: &[(&str, &str, f64, f64)] = &[
    // Trim unknowns and conditions.
    ("alpha", "rad", -0.15, 0.5),
    ("beta", "rad", -0.3, 0.3),
    ("de", "rad", -0.3, 0.3),
    ("da", "rad", -0.3, 0.3),
    ("dr", "rad", -0.3, 0.3),
    ("dt", "0…1", 0.05, 0.95),
    ("throttle", "0…1", 0.05, 0.95),
    ("elevator", "rad", -0.35, 0.35),
    ("aileron", "rad", -0.3, 0.3),
    ("rudder", "rad", -0.4, 0.4),
    ("power", "%", 5.0, 95.0),
    ("theta", "rad", -0.2, 0.3),
    ("V", "m/s", 80.0, 280.0),
    ("h", "m", -300.0, 15_000.0),
    ("gamma", "rad", -0.15, 0.15),
    ("psi_dot", "rad/s", -0.1, 0.1),
    ("q_pull", "rad/s", -0.05, 0.05),
    ("lat", "rad", -1.4, 1.4),
    ("lon", "rad", -3.1, 3.1),
    ("v_n", "m/s", 100.0, 250.0),
    ("v_e", "m/s", -50.0, 50.0),
    ("v_d", "m/s", -20.0, 20.0),
    ("psi", "rad", -3.1, 3.1),
    // The step of the RK4-step kernels (derive/flightgen_derive/solver.py).
    ("h", "s", 0.01, 0.1),
    // The imported JSBSim aircraft's thrust per engine (derive/jsbsim/):
    // from a light aircraft's to a transport's.
    ("thrust_max_0", "N", 1_000.0, 120_000.0),
    ("thrust_max_1", "N", 1_000.0, 120_000.0),
    // The NESC F-16's parameters.
    ("cg", "% MAC", 20.0, 40.0),
    ("mass", "kg", 7_000.0, 12_000.0),
    ("g", "m/s²", 9.7, 9.9),
    // Air data (the DAVE-ML vehicles' force and moment).
    ("u_a", "m/s", 60.0, 300.0),
    ("v_a", "m/s", -30.0, 30.0),
    ("w_a", "m/s", -40.0, 60.0),
    ("p", "rad/s", -1.0, 1.0),
    ("q", "rad/s", -1.0, 1.0),
    ("r", "rad/s", -1.0, 1.0),
    ("density", "kg/m³", 0.3, 1.3),
    ("speed_of_sound", "m/s", 290.0, 340.0),
    // The round-Earth force and moment's s (earth_vehicle.py): a free air
    // acceleration of about g, inertial rates.
    ("a_u", "m/s²", -15.0, 15.0),
    ("a_v", "m/s²", -15.0, 15.0),
    ("a_w", "m/s²", -15.0, 15.0),
    ("p_i", "rad/s", -1.0, 1.0),
    ("q_i", "rad/s", -1.0, 1.0),
    ("r_i", "rad/s", -1.0, 1.0),
    ("CD", "–", 0.2, 2.0),
    ("CLP_DAMPING", "1/rad", -1.0, 1.0),
    ("CMQ_DAMPING", "1/rad", -1.0, 1.0),
    ("CNR_DAMPING", "1/rad", -1.0, 1.0),
    ("VRW.minValue", "m/s", 0.1, 1.0),
    // The DAVE-ML models' own inputs.
    ("trueAirspeed", "m/s", 5.0, 300.0),
    ("bodyAngularRate_Roll", "rad/s", -1.0, 1.0),
    ("bodyAngularRate_Pitch", "rad/s", -1.0, 1.0),
    ("bodyAngularRate_Yaw", "rad/s", -1.0, 1.0),
    ("angleOfAttack", "rad", -0.17, 0.7),
    ("angleOfSideslip", "rad", -0.5, 0.5),
    ("elevatorDeflection", "rad", -0.4, 0.4),
    ("aileronDeflection", "rad", -0.37, 0.37),
    ("rudderDeflection", "rad", -0.5, 0.5),
    ("powerLeverAngle", "%", 5.0, 95.0),
    ("throttle", "–", 0.05, 0.95),
    ("airDensity", "kg/m³", 0.3, 1.3),
    ("CD0", "–", 0.01, 0.1),
    ("altitudeMSL", "m", 0.0, 15_000.0),
    ("mach", "–", 0.1, 0.9),
    ("vrsPositionOfCM", "%", 20.0, 40.0),
    // The NESC F-16's control laws (derive/daveml/nesc-f16-autopilot/), near
    // their design point of 10,013 ft and 287.8 KEAS, the flags on.
    ("pilotControl_throttle", "–", 0.0, 0.3),
    ("pilotControl_long", "–", -0.1, 0.1),
    ("pilotControl_lat", "–", -0.1, 0.1),
    ("pilotControl_yaw", "–", -0.1, 0.1),
    ("stabilityAugmentationOn_disc", "–", 0.6, 1.0),
    ("autopilotOn_disc", "–", 0.6, 1.0),
    ("selectCircumnavigator_disc", "–", 0.6, 1.0),
    ("equivalentAirspeedCommand", "m/s", 145.0, 151.0),
    ("equivalentAirspeed", "m/s", 145.0, 151.0),
    ("altitudeMslCommand", "m", 3040.0, 3060.0),
    ("altitudeMsl", "m", 3040.0, 3060.0),
    ("lateralDeviationError", "m", -10.0, 10.0),
    ("trueBaseCourseCommand", "rad", 0.7, 0.9),
    ("eulerAngle_Roll", "rad", -0.5, 0.5),
    ("eulerAngle_Pitch", "rad", -0.2, 0.3),
    ("eulerAngle_Yaw", "rad", -3.0, 3.0),
    ("geLatitude", "rad", -1.5, 1.5),
    ("geLongitude", "rad", -3.1, 3.1),
    ("trimmedPilotControl_throttle", "–", 0.1, 0.2),
    ("trimmedPilotControl_long", "–", 0.1, 0.15),
    // The pitch-attitude hold (derive/daveml/pitch-hold/).
    ("pitchAngle", "rad", -0.2, 0.3),
    ("pitchRate", "rad/s", -0.1, 0.1),
    ("pitchAngleCommand", "rad", -0.2, 0.3),
    ("elevatorTrim", "rad", -0.1, 0.1),
    // The bank-angle hold written in CasADi (derive/laws/bank_hold.py):
    // inside the travel, |aileron| ≤ 0.05 + 4 · 0.05 + 3 · 0.02 = 0.31
    // < 0.35 rad and |rudder| ≤ 0.05 + 0.5 · 0.05 < 0.52 rad, so that no
    // difference straddles a stop.
    ("bankAngle", "rad", -0.025, 0.025),
    ("rollRate", "rad/s", -0.02, 0.02),
    ("yawRate", "rad/s", -0.05, 0.05),
    ("bankAngleCommand", "rad", -0.025, 0.025),
    ("aileronTrim", "rad", -0.05, 0.05),
    ("rudderTrim", "rad", -0.05, 0.05),
];

/// A scalar f64 kernel with its arrays as slices.
type Scalar = fn(&[&[f64]], &mut [&mut [f64]]);

/// `scalars()`: every kernel of `for_each_kernel!` in f64, in its order.
macro_rules! scalars {
    ($($kernel:ident, $batch:ident, $portable:ident, ($($input:ident),*), ($($output:ident),*);)*) => {
        fn scalars() -> Vec<(&'static str, Scalar)> {
            vec![$((stringify!($kernel), |inputs: &[&[f64]], outputs: &mut [&mut [f64]]| {
                let [$($input),*] = inputs else { panic!("{} inputs", inputs.len()) };
                let [$($output),*] = outputs else { panic!("{} outputs", outputs.len()) };
                flightgen::generated::$kernel::$kernel(
                    $((*$input).try_into().expect("input length")),*,
                    $((&mut **$output).try_into().expect("output length")),*
                );
            })),*]
        }
    };
}

flightgen::for_each_kernel!(scalars);

/// Every input of one point, in argument order.
type Point = Vec<Vec<f64>>;

/// Evaluates `kernel` at `inputs`: every output.
fn evaluate(kernel: &KernelInfo, f: Scalar, inputs: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut outputs: Vec<Vec<f64>> = kernel
        .outputs
        .iter()
        .map(|output| vec![f64::NAN; output.nnz()])
        .collect();
    let input_slices: Vec<&[f64]> = inputs.iter().map(Vec::as_slice).collect();
    let mut output_slices: Vec<&mut [f64]> = outputs.iter_mut().map(Vec::as_mut_slice).collect();
    f(&input_slices, &mut output_slices);
    outputs
}

/// The Jacobian output `output` of a kernel as a dense row-major matrix.
fn dense(output: &ArgumentInfo, nonzeros: &[f64]) -> Vec<Vec<f64>> {
    let mut matrix = vec![vec![0.0; output.ncol]; output.nrow];
    for (col, range) in output.colind.windows(2).enumerate() {
        for k in range[0]..range[1] {
            matrix[output.row[k]][col] = nonzeros[k];
        }
    }
    matrix
}

/// One Jacobian output and the function it differentiates.
struct Pairing {
    /// The kernel with the Jacobian output, and that output's index.
    jacobian: (usize, usize),
    /// The input it is taken with respect to.
    wrt: usize,
    /// The kernel with the function, and the function's output index.
    function: (usize, usize),
}

/// `Some((f, input))` when `output` is named `d<f>_d<x>` for an input `x`.
fn jacobian_of(kernel: &KernelInfo, output: &ArgumentInfo) -> Option<(String, usize)> {
    let rest = output.name.strip_prefix('d')?;
    kernel.inputs.iter().enumerate().find_map(|(i, input)| {
        let f = rest.strip_suffix(&format!("_d{}", input.name))?;
        (!f.is_empty()).then(|| (f.to_owned(), i))
    })
}

fn same_inputs(a: &KernelInfo, b: &KernelInfo) -> bool {
    a.inputs.len() == b.inputs.len()
        && a.inputs
            .iter()
            .zip(b.inputs)
            .all(|(a, b)| a.name == b.name && a.nnz() == b.nnz() && a.row_labels == b.row_labels)
}

/// The function of Jacobian output `o` of kernel `k`: its own output, or a
/// kernel with the same inputs.
fn pair(k: usize, o: usize, f: &str, wrt: usize) -> Option<Pairing> {
    let jacobian = &KERNELS[k].outputs[o];
    let fits = |candidate: &ArgumentInfo| {
        candidate.name == f
            && candidate.ncol == 1
            && candidate.nnz() == candidate.nrow
            && candidate.nrow == jacobian.nrow
            && (jacobian.row_labels.is_empty() || candidate.row_labels == jacobian.row_labels)
    };
    let own = KERNELS[k].outputs.iter().position(fits).map(|fo| (k, fo));
    // Of the kernels with the same inputs, the one whose name shares the
    // longest start with this one's (`earth_sphere_outputs` for
    // `earth_sphere_output_jacobians`, not another Earth's), then the one
    // with the fewest outputs: the function itself (`aircraft_xdot`) rather
    // than a fused kernel.
    let shared = |name: &str| {
        (name.bytes().zip(KERNELS[k].name.bytes()))
            .take_while(|(a, b)| a == b)
            .count()
    };
    let sibling = || {
        KERNELS
            .iter()
            .enumerate()
            .filter(|&(s, kernel)| s != k && same_inputs(kernel, &KERNELS[k]))
            .filter_map(|(s, kernel)| kernel.outputs.iter().position(fits).map(|fo| (s, fo)))
            .min_by_key(|&(s, _)| {
                (
                    usize::MAX - shared(KERNELS[s].name),
                    KERNELS[s].outputs.len(),
                )
            })
    };
    own.or_else(sibling).map(|function| Pairing {
        jacobian: (k, o),
        wrt,
        function,
    })
}

/// Draws the inputs of `kernel`.
struct Generators {
    b747: [f64; AIRCRAFT_PARAM_LEN],
}

fn labels_are(input: &ArgumentInfo, name: &str, labels: &[&str]) -> bool {
    input.name == name && input.row_labels == labels
}

impl Generators {
    fn point(&self, kernel: &KernelInfo, rng: &mut fastrand::Rng) -> Point {
        let inputs = kernel.inputs;
        let is = |names: [(&str, &[&str]); 3]| {
            inputs.len() == 3
                && inputs
                    .iter()
                    .zip(names)
                    .all(|(input, (name, labels))| labels_are(input, name, labels))
        };
        let full_inertia = is([
            ("x", &STATE_NAMES),
            ("u", &FORCE_MOMENT_NAMES),
            ("p", &FULL_INERTIA_PARAM_NAMES),
        ]);
        if is([
            ("x", &STATE_NAMES),
            ("u", &CONTROL_NAMES),
            ("p", &AIRCRAFT_PARAM_NAMES),
        ]) {
            let (x, u) = aircraft_point(rng);
            vec![
                x.to_vec(),
                u.to_vec(),
                perturbed_aircraft(rng, &self.b747).to_vec(),
            ]
        } else if is([
            ("x", &F16_STATE_NAMES),
            ("u", &F16_CONTROL_NAMES),
            ("p", &F16_PARAM_NAMES),
        ]) {
            let (x, u, xcg) = f16_reference::random_point(rng);
            vec![
                x.to_vec(),
                u.to_vec(),
                f16_reference::kernel_parameters(xcg).to_vec(),
            ]
        } else if full_inertia
            || is([
                ("x", &STATE_NAMES),
                ("u", &FORCE_MOMENT_NAMES),
                ("p", &RIGID_BODY_PARAM_NAMES),
            ])
        {
            let mut s = Sampler::new(|| rng.f64());
            let x = s.state();
            let (p, largest) = if full_inertia {
                let p = s.full_tensor_params();
                (p.to_vec(), p[2].max(p[3]).max(p[4]))
            } else {
                let p = s.symmetric_params();
                (p.to_vec(), p[2].max(p[3]).max(p[4]))
            };
            let u = s.input(p[0], p[1], largest);
            vec![x.to_vec(), u.to_vec(), p]
        } else if inputs.len() == 3
            && is_round_earth_state(&inputs[0])
            && inputs[1].row_labels == FORCE_MOMENT_NAMES
        {
            let mut s = Sampler::new(|| rng.f64());
            let x = earth_sample::state(&mut s, &WGS84);
            let p = earth_sample::parameters(&mut s);
            let u = earth_sample::input(&mut s, &p);
            vec![x.to_vec(), u.to_vec(), p.to_vec()]
        } else if inputs.len() == 2 && is_round_earth_state(&inputs[0]) && inputs[1].name == "w" {
            let mut s = Sampler::new(|| rng.f64());
            let x = earth_sample::state(&mut s, &WGS84);
            let w = [
                s.range(-40.0, 40.0),
                s.range(-40.0, 40.0),
                s.range(-10.0, 10.0),
            ];
            vec![x.to_vec(), w.to_vec()]
        } else {
            inputs
                .iter()
                .map(|input| self.by_labels(kernel, input, rng))
                .collect()
        }
    }

    /// One input: a whole parameter or state array the test knows, or each
    /// entry from [`RANGES`].
    fn by_labels(
        &self,
        kernel: &KernelInfo,
        input: &ArgumentInfo,
        rng: &mut fastrand::Rng,
    ) -> Vec<f64> {
        if input.row_labels == AIRCRAFT_PARAM_NAMES {
            return perturbed_aircraft(rng, &self.b747).to_vec();
        }
        if input.row_labels == F16_PARAM_NAMES {
            return f16_reference::kernel_parameters(0.2 + 0.3 * rng.f64()).to_vec();
        }
        if input.row_labels == STATE_NAMES {
            return aircraft_point(rng).0.to_vec();
        }
        assert_eq!(
            input.row_labels.len(),
            input.nnz(),
            "{}: input {} needs a label per entry to be drawn",
            kernel.name,
            input.name
        );
        input
            .row_labels
            .iter()
            .zip(input.row_units)
            .map(|(label, unit)| {
                let &(_, _, low, high) = RANGES
                    .iter()
                    .find(|(l, u, _, _)| l == label && u == unit)
                    .unwrap_or_else(|| {
                        panic!(
                            "{}: no range for input {}'s {label} ({unit}): add one to RANGES",
                            kernel.name, input.name
                        )
                    });
                low + (high - low) * rng.f64()
            })
            .collect()
    }
}

/// The scale of entry `j` of `input` at `value` (module docs): max(1,
/// |value|), but 10⁴ m for a round-Earth state's ECEF position, whose
/// magnitude (6·10⁶ m) says nothing of the lengths its functions change
/// over: the atmosphere's pressure and density change on its scale height
/// of 8 km, 800 times shorter.
fn scale(input: &ArgumentInfo, j: usize, value: f64) -> f64 {
    if is_round_earth_state(input) && j < 3 {
        1e4
    } else {
        value.abs().max(1.0)
    }
}

/// Whether `input` is a round Earth's 13-state (ECEF position first).
fn is_round_earth_state(input: &ArgumentInfo) -> bool {
    input.name == "x" && input.row_labels.len() == 13 && input.row_labels[6] == "q0"
}

/// What checking one pairing found.
struct Outcome {
    checked: usize,
    redrawn: usize,
    /// The largest `|J_ij − D_ij|·s_j / R_i`.
    worst: f64,
}

/// What a point that passes no judgement on the Jacobian, or fails it, gave.
#[derive(Debug, PartialEq)]
enum Verdict {
    /// Redrawn: the kernel's Jacobian jumps within the stencil of this variable.
    Kink(usize),
    /// Redrawn: a value or a slope is not finite.
    NotFinite,
    /// Failed: the entry, both values and the point.
    Mismatch(String),
}

/// One Jacobian output and its function, ready to evaluate.
struct Check<'a> {
    pairing: &'a Pairing,
    scalars: &'a [(&'static str, Scalar)],
    /// Multiplies the kernel's Jacobian (1 but in the test of the test).
    jacobian_scale: f64,
}

impl Check<'_> {
    fn kernels(&self) -> (&'static KernelInfo, &'static KernelInfo) {
        (
            &KERNELS[self.pairing.jacobian.0],
            &KERNELS[self.pairing.function.0],
        )
    }

    fn what(&self) -> String {
        let (jacobian, function) = self.kernels();
        format!(
            "{}'s {} against central differences of {}'s {}",
            jacobian.name,
            jacobian.outputs[self.pairing.jacobian.1].name,
            function.name,
            function.outputs[self.pairing.function.1].name
        )
    }

    fn f(&self, point: &[Vec<f64>]) -> Vec<f64> {
        let (k, o) = self.pairing.function;
        evaluate(&KERNELS[k], self.scalars[k].1, point).swap_remove(o)
    }

    /// A change `d` of output `i` of the function: modulo 2π for an angle
    /// (rad), which wraps at ±π (α, Euler angles, longitude), as no
    /// derivative does.
    fn change(&self, i: usize, d: f64) -> f64 {
        let (k, o) = self.pairing.function;
        match KERNELS[k].outputs[o].row_units.get(i) {
            Some(&"rad") => (d + PI).rem_euclid(2.0 * PI) - PI,
            _ => d,
        }
    }

    fn jacobian(&self, point: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let (k, o) = self.pairing.jacobian;
        let mut matrix = dense(
            &KERNELS[k].outputs[o],
            &evaluate(&KERNELS[k], self.scalars[k].1, point)[o],
        );
        matrix
            .iter_mut()
            .flatten()
            .for_each(|v| *v *= self.jacobian_scale);
        matrix
    }

    /// Compares the Jacobian with central differences at `point`: the
    /// largest `|J_ij − D_ij|·s_j / R_i`, or the first entry that differs by
    /// more than [`TOLERANCE`].
    fn at(&self, point: &[Vec<f64>]) -> Result<f64, Verdict> {
        let (jacobian_kernel, _) = self.kernels();
        let output = &jacobian_kernel.outputs[self.pairing.jacobian.1];
        let wrt = self.pairing.wrt;
        let n = jacobian_kernel.inputs[wrt].nnz();
        assert_eq!(
            output.ncol, n,
            "{}: {} has a column per entry of {}",
            jacobian_kernel.name, output.name, jacobian_kernel.inputs[wrt].name
        );
        let (f0, j0) = (self.f(point), self.jacobian(point));
        if f0.iter().chain(j0.iter().flatten()).any(|v| !v.is_finite()) {
            return Err(Verdict::NotFinite);
        }
        let input = &jacobian_kernel.inputs[wrt];
        let scales: Vec<f64> = (point[wrt].iter().enumerate())
            .map(|(j, &x)| scale(input, j, x))
            .collect();
        let size: Vec<f64> = (0..output.nrow)
            .map(|i| {
                (0..n)
                    .map(|j| j0[i][j].abs() * scales[j])
                    .fold(f0[i].abs(), f64::max)
                    .max(f64::MIN_POSITIVE)
            })
            .collect();
        let mut differences = vec![vec![0.0; n]; output.nrow];
        for j in 0..n {
            let h = f64::EPSILON.cbrt() * scales[j];
            let (mut plus, mut minus) = (point.to_vec(), point.to_vec());
            plus[wrt][j] += h;
            minus[wrt][j] -= h;
            let width = plus[wrt][j] - minus[wrt][j];
            let (j_plus, j_minus) = (self.jacobian(&plus), self.jacobian(&minus));
            let (f_plus, f_minus) = (self.f(&plus), self.f(&minus));
            for i in 0..output.nrow {
                let second = (j_plus[i][j] - 2.0 * j0[i][j] + j_minus[i][j]) * scales[j];
                if !(f_plus[i] - f_minus[i]).is_finite() || !second.is_finite() {
                    return Err(Verdict::NotFinite);
                }
                if second.abs() > KINK * size[i] {
                    return Err(Verdict::Kink(j));
                }
                differences[i][j] = self.change(i, f_plus[i] - f_minus[i]) / width;
            }
        }
        let mut worst: f64 = 0.0;
        for i in 0..output.nrow {
            for j in 0..n {
                let error = (j0[i][j] - differences[i][j]).abs() * scales[j];
                let row = output.row_labels.get(i).copied().unwrap_or("?");
                let col = output.col_labels.get(j).copied().unwrap_or("?");
                if error.is_nan() || error > TOLERANCE * size[i] {
                    return Err(Verdict::Mismatch(format!(
                        "{}: [{row}, {col}] is {:e}, central difference {:e}; \
                         |J − D|·s = {error:e} > {TOLERANCE:e}·{:e} at {point:?}",
                        self.what(),
                        j0[i][j],
                        differences[i][j],
                        size[i]
                    )));
                }
                worst = worst.max(error / size[i]);
            }
        }
        Ok(worst)
    }

    /// Checks at [`POINTS`] points.
    fn run(&self, generators: &Generators) -> Outcome {
        let (jacobian_kernel, _) = self.kernels();
        let seed = jacobian_kernel
            .name
            .bytes()
            .fold(0xFD_u64 + self.pairing.jacobian.1 as u64, |seed, byte| {
                seed.wrapping_mul(31) + u64::from(byte)
            });
        let mut rng = fastrand::Rng::with_seed(seed);
        let mut outcome = Outcome {
            checked: 0,
            redrawn: 0,
            worst: 0.0,
        };
        while outcome.checked < POINTS {
            match self.at(&generators.point(jacobian_kernel, &mut rng)) {
                Ok(worst) => {
                    outcome.checked += 1;
                    outcome.worst = outcome.worst.max(worst);
                }
                Err(Verdict::Mismatch(message)) => panic!("{message}"),
                Err(Verdict::Kink(_) | Verdict::NotFinite) => outcome.redrawn += 1,
            }
        }
        let draws = outcome.checked + outcome.redrawn;
        assert!(
            outcome.redrawn as f64 <= MAX_REDRAWN * draws as f64,
            "{}: {} of {draws} draws redrawn (near a kink or not finite)",
            self.what(),
            outcome.redrawn
        );
        outcome
    }
}

/// Every Jacobian output the registry can pair with its function, and the
/// ones it cannot.
fn pairings() -> (Vec<Pairing>, Vec<(&'static str, &'static str)>) {
    let (mut pairings, mut unpaired) = (Vec::new(), Vec::new());
    for (k, kernel) in KERNELS.iter().enumerate() {
        for (o, output) in kernel.outputs.iter().enumerate() {
            if let Some((f, wrt)) = jacobian_of(kernel, output) {
                match pair(k, o, &f, wrt) {
                    Some(pairing) => pairings.push(pairing),
                    None => unpaired.push((kernel.name, output.name)),
                }
            }
        }
    }
    (pairings, unpaired)
}

fn find(pairings: &[Pairing], kernel: &str, output: &str) -> usize {
    pairings
        .iter()
        .position(|p| {
            let (k, o) = p.jacobian;
            KERNELS[k].name == kernel && KERNELS[k].outputs[o].name == output
        })
        .unwrap_or_else(|| panic!("{kernel}'s {output} is not among the pairings"))
}

/// The test of the test: a point on a table breakpoint is seen as a kink,
/// and a Jacobian off by 1e-4 of itself fails.
#[test]
fn a_breakpoint_is_a_kink_and_a_wrong_jacobian_fails() {
    let scalars = scalars();
    let (pairings, _) = pairings();
    let pairing = &pairings[find(&pairings, "table_example_jacobian", "dy_dx")];
    let check = Check {
        pairing,
        scalars: &scalars,
        jacobian_scale: 1.0,
    };
    // α = 0 is a breakpoint of cz0 (every 5° from −10°); the other inputs
    // inside cells.
    let smooth = vec![vec![0.0123, 0.0456, 0.0789, 1234.5, 0.4321, 43.21]];
    assert!(check.at(&smooth).is_ok());
    let mut on_a_breakpoint = smooth.clone();
    on_a_breakpoint[0][0] = 0.0;
    assert_eq!(check.at(&on_a_breakpoint), Err(Verdict::Kink(0)));
    let wrong = Check {
        jacobian_scale: 1.0 + 1e-4,
        ..check
    };
    assert!(
        matches!(wrong.at(&smooth), Err(Verdict::Mismatch(_))),
        "a Jacobian 1e-4 off passed"
    );
}

#[test]
fn every_jacobian_output_equals_central_differences() {
    let scalars = scalars();
    let names: Vec<&str> = scalars.iter().map(|(name, _)| *name).collect();
    let registry: Vec<&str> = KERNELS.iter().map(|kernel| kernel.name).collect();
    assert_eq!(
        names, registry,
        "for_each_kernel! and KERNELS list different kernels"
    );
    let generators = Generators {
        b747: Aircraft::load(repo_root().join("core/aircraft/b747.toml"))
            .expect("b747.toml loads")
            .params(),
    };
    let (pairings, unpaired) = pairings();
    let excluded: Vec<(&str, &str)> = EXCLUDED.iter().map(|(k, o, _)| (*k, *o)).collect();
    assert_eq!(
        unpaired, excluded,
        "the Jacobian outputs whose function the registry cannot find must be exactly EXCLUDED"
    );
    let mut kernels_checked: Vec<&str> = Vec::new();
    for pairing in &pairings {
        let outcome = Check {
            pairing,
            scalars: &scalars,
            jacobian_scale: 1.0,
        }
        .run(&generators);
        let (jk, jo) = pairing.jacobian;
        let (fk, fo) = pairing.function;
        println!(
            "{:>34} {:<9} = ∂{}.{}: {} points, {} redrawn, worst |J − D|·s/R {:.1e}",
            KERNELS[jk].name,
            KERNELS[jk].outputs[jo].name,
            KERNELS[fk].name,
            KERNELS[fk].outputs[fo].name,
            outcome.checked,
            outcome.redrawn,
            outcome.worst
        );
        if kernels_checked.last() != Some(&KERNELS[jk].name) {
            kernels_checked.push(KERNELS[jk].name);
        }
    }
    for (kernel, output, reason) in EXCLUDED {
        println!("excluded: {kernel}'s {output}: {reason}");
    }
    println!(
        "{} Jacobian outputs of {} kernels checked against central differences; {} excluded",
        pairings.len(),
        kernels_checked.len(),
        EXCLUDED.len()
    );
    // The names are not the only sign of a Jacobian: an output whose columns
    // carry an input's row labels is one, and must have been found by name.
    for (k, kernel) in KERNELS.iter().enumerate() {
        for (o, output) in kernel.outputs.iter().enumerate() {
            let labelled_as_jacobian = !output.col_labels.is_empty()
                && kernel
                    .inputs
                    .iter()
                    .any(|input| input.row_labels == output.col_labels);
            let found = pairings.iter().any(|p| p.jacobian == (k, o))
                || excluded.contains(&(kernel.name, output.name));
            assert!(
                !labelled_as_jacobian || found,
                "{}'s {} has an input's labels as columns but is not named d<f>_d<x>",
                kernel.name,
                output.name
            );
        }
    }
}
