//! The kernels, timed side by side: the generated Rust, CasADi's own C, the
//! hand-written reference and the floor, interleaved on the same perturbed
//! samples after every implementation has been checked to agree.

#[cfg(casadi_c)]
use crate::casadi_c;
use crate::cases::{self, Buffer, Family, Kernel, Sample, KERNELS};
use crate::harness::{self, Candidate, Plan};
use flightgen_tests::{f16_reference, nesc_f16_reference};
use std::hint::black_box;

/// Agreement tolerance between implementations: |a − b| ≤ TOL·max(1, |b|).
pub const TOL: f64 = 1e-12;
/// Samples per kernel.
const SAMPLES: usize = 64;
/// F-16 points checked for agreement beyond the timed samples: anywhere in
/// the tables and beyond every edge of them (`f16_reference::random_point`),
/// so that CasADi's extrapolation is checked against the project's.
const F16_WIDE_CHECKS: usize = 1000;
/// The same for the NESC F-16, beyond every clamped edge of its tables
/// ([`nesc_f16_wide_point`]).
const NESC_F16_WIDE_CHECKS: usize = 1000;

/// Every family's timed samples, and the extra points checked (not timed).
pub struct Samples {
    pub rigid_body: Vec<Sample>,
    pub aircraft: Vec<Sample>,
    pub f16: Vec<Sample>,
    pub f16_wide: Vec<Sample>,
    pub nesc_f16: Vec<Sample>,
    pub nesc_f16_wide: Vec<Sample>,
}

impl Samples {
    /// Draws every family's samples, the rigid body's and the 747's from
    /// `rng` (the 747's parameters are `params`), each F-16's from a seed of
    /// its own.
    pub fn draw(params: &[f64; 44], rng: &mut fastrand::Rng) -> Self {
        let mut f16_rng = fastrand::Rng::with_seed(1_616);
        let mut nesc_rng = fastrand::Rng::with_seed(2_015);
        Samples {
            rigid_body: samples(Family::RigidBody, params, rng),
            aircraft: samples(Family::Aircraft, params, rng),
            f16: samples(Family::F16, params, &mut f16_rng),
            f16_wide: (0..F16_WIDE_CHECKS)
                .map(|_| {
                    let (x, u, xcg) = f16_reference::random_point(&mut f16_rng);
                    Sample {
                        x: x.to_vec(),
                        u: u.to_vec(),
                        p: f16_reference::kernel_parameters(xcg).to_vec(),
                    }
                })
                .collect(),
            nesc_f16: samples(Family::NescF16, params, &mut nesc_rng),
            nesc_f16_wide: (0..NESC_F16_WIDE_CHECKS)
                .map(|_| nesc_f16_wide_point(&mut nesc_rng))
                .collect(),
        }
    }

    /// The timed samples of `family`.
    pub fn of(&self, family: Family) -> &[Sample] {
        match family {
            Family::RigidBody => &self.rigid_body,
            Family::Aircraft => &self.aircraft,
            Family::F16 => &self.f16,
            Family::NescF16 => &self.nesc_f16,
        }
    }

    /// Points of `family` checked for agreement besides the timed ones.
    pub fn extra_checks(&self, family: Family) -> &[Sample] {
        match family {
            Family::F16 => &self.f16_wide,
            Family::NescF16 => &self.nesc_f16_wide,
            Family::RigidBody | Family::Aircraft => &[],
        }
    }
}

/// Perturbed states, not trim: rigid body anywhere in a wide envelope; the
/// aircraft around the 747's cruise (236 m/s, 12,192 m: the isothermal
/// layer), every state perturbed; the F-16 over its flight envelope (the
/// book's aircraft, `f16_reference::kernel_parameters`, at xcg 0.25–0.40).
fn samples(family: Family, params: &[f64; 44], rng: &mut fastrand::Rng) -> Vec<Sample> {
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    (0..SAMPLES)
        .map(|_| match family {
            Family::RigidBody => Sample {
                x: vec![
                    range(100.0, 250.0),
                    range(-20.0, 20.0),
                    range(-30.0, 30.0),
                    range(-1.0, 1.0),
                    range(-1.0, 1.0),
                    range(-1.0, 1.0),
                    range(-1.2, 1.2),
                    range(-1.0, 1.0),
                    range(-3.1, 3.1),
                    range(-1e4, 1e4),
                    range(-1e4, 1e4),
                    range(-1.2e4, -100.0),
                ],
                u: vec![
                    range(-2e5, 2e5),
                    range(-5e4, 5e4),
                    range(-3e6, 0.0),
                    range(-1e6, 1e6),
                    range(-1e6, 1e6),
                    range(-1e6, 1e6),
                ],
                p: vec![288_773.0, 9.80665, 2.4676e7, 4.4878e7, 6.7384e7, 1.3151e6],
            },
            Family::Aircraft => {
                let speed = range(200.0, 260.0);
                let (alpha, beta) = (range(0.0, 0.12), range(-0.05, 0.05));
                Sample {
                    x: vec![
                        speed * alpha.cos() * beta.cos(),
                        speed * beta.sin(),
                        speed * alpha.sin() * beta.cos(),
                        range(-0.1, 0.1),
                        range(-0.05, 0.05),
                        range(-0.05, 0.05),
                        range(-0.4, 0.4),
                        alpha + range(-0.1, 0.1),
                        range(-3.1, 3.1),
                        range(-1e4, 1e4),
                        range(-1e4, 1e4),
                        -range(11_300.0, 13_000.0),
                    ],
                    u: vec![
                        range(-0.1, 0.05),
                        range(-0.05, 0.05),
                        range(-0.05, 0.05),
                        range(0.2, 0.8),
                    ],
                    p: params.to_vec(),
                }
            }
            Family::F16 => f16_sample(&mut range),
            Family::NescF16 => nesc_f16_sample(&mut range),
        })
        .collect()
}

/// One NESC F-16 point, the same envelope as [`f16_sample`] (inside every
/// table: α −5…30° of the −10…45° grid, β ±10° of ±30°, surfaces within
/// their travel, altitude 0–12 km of the thrust tables' 0–50,000 ft, so on
/// both sides of the tropopause, Mach 0.3–0.85), throttle 0.1–0.95 (both
/// thrust regimes, either side of military power's 50 % PLA), centre of
/// mass 20–40 % MAC, F16_inertia.dml's mass.
fn nesc_f16_sample(range: &mut impl FnMut(f64, f64) -> f64) -> Sample {
    let speed = range(100.0, 250.0);
    let (alpha, beta) = (
        range(-5.0, 30.0).to_radians(),
        range(-10.0, 10.0).to_radians(),
    );
    Sample {
        x: vec![
            speed * alpha.cos() * beta.cos(),
            speed * beta.sin(),
            speed * alpha.sin() * beta.cos(),
            range(-0.5, 0.5),
            range(-0.5, 0.5),
            range(-0.5, 0.5),
            range(-0.8, 0.8),
            alpha + range(-0.2, 0.2),
            range(-3.1, 3.1),
            range(-1e4, 1e4),
            range(-1e4, 1e4),
            -range(0.0, 12_000.0),
        ],
        u: vec![
            range(0.1, 0.95),
            range(-20.0, 20.0).to_radians(),
            range(-15.0, 15.0).to_radians(),
            range(-20.0, 20.0).to_radians(),
        ],
        p: vec![range(20.0, 40.0), nesc_f16_reference::mass_kg(), 9.80665],
    }
}

/// A NESC F-16 point anywhere in its tables and beyond every edge of them
/// (α −30…80°, β ±50°, surfaces to ±45°, throttle −0.1…1.1, Mach to 1.5,
/// altitude −1…20 km), for the agreement check of the clamped edges only.
fn nesc_f16_wide_point(rng: &mut fastrand::Rng) -> Sample {
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    let speed = range(30.0, 450.0);
    let (alpha, beta) = (
        range(-30.0, 80.0).to_radians(),
        range(-50.0, 50.0).to_radians(),
    );
    Sample {
        x: vec![
            speed * alpha.cos() * beta.cos(),
            speed * beta.sin(),
            speed * alpha.sin() * beta.cos(),
            range(-2.0, 2.0),
            range(-2.0, 2.0),
            range(-2.0, 2.0),
            range(-1.5, 1.5),
            range(-1.5, 1.5),
            range(-3.1, 3.1),
            range(-1e4, 1e4),
            range(-1e4, 1e4),
            -range(-1_000.0, 20_000.0),
        ],
        u: vec![
            range(-0.1, 1.1),
            range(-45.0, 45.0).to_radians(),
            range(-45.0, 45.0).to_radians(),
            range(-45.0, 45.0).to_radians(),
        ],
        p: vec![range(10.0, 50.0), nesc_f16_reference::mass_kg(), 9.80665],
    }
}

/// One F-16 point: 100–250 m/s, α −5…30° (beyond the tables' 45° never, below
/// their −10° never: the timed points stay inside the grids), β ±10°, rates
/// to 0.5 rad/s, φ ±46°, θ = α ± 11°, any heading, sea level to 12 km (both
/// sides of the ADC's 35,000 ft), power 10–90 % and throttle 0.1–0.95 (both
/// engine regimes), surfaces within their travel.
fn f16_sample(range: &mut impl FnMut(f64, f64) -> f64) -> Sample {
    let speed = range(100.0, 250.0);
    let (alpha, beta) = (
        range(-5.0, 30.0).to_radians(),
        range(-10.0, 10.0).to_radians(),
    );
    Sample {
        x: vec![
            speed * alpha.cos() * beta.cos(),
            speed * beta.sin(),
            speed * alpha.sin() * beta.cos(),
            range(-0.5, 0.5),
            range(-0.5, 0.5),
            range(-0.5, 0.5),
            range(-0.8, 0.8),
            alpha + range(-0.2, 0.2),
            range(-3.1, 3.1),
            range(-1e4, 1e4),
            range(-1e4, 1e4),
            -range(0.0, 12_000.0),
            range(10.0, 90.0),
        ],
        u: vec![
            range(0.1, 0.95),
            range(-20.0, 20.0).to_radians(),
            range(-15.0, 15.0).to_radians(),
            range(-20.0, 20.0).to_radians(),
        ],
        p: f16_reference::kernel_parameters(range(0.25, 0.40)).to_vec(),
    }
}

pub fn worst_error(expected: &[f64], actual: &[f64]) -> f64 {
    expected
        .iter()
        .zip(actual)
        .map(|(b, a)| {
            if a.to_bits() == b.to_bits() {
                0.0
            } else {
                (a - b).abs() / b.abs().max(1.0)
            }
        })
        .fold(0.0, f64::max)
}

pub fn agree(what: &str, kernel: &Kernel, expected: &[Vec<f64>], actual: &[Vec<f64>]) -> f64 {
    let worst = expected
        .iter()
        .zip(actual)
        .map(|(e, a)| worst_error(e, a))
        .fold(0.0, f64::max);
    assert!(
        worst <= TOL,
        "{}: {what} disagrees with the generated kernel: relative error {worst:e} > {TOL:e}",
        kernel.name
    );
    worst
}

#[derive(Default)]
pub struct KernelRow {
    pub generated: f64,
    pub casadi_c: Option<f64>,
    pub reference: Option<f64>,
    pub python: Option<f64>,
    pub floor: f64,
    pub floor_all_layers: f64,
    pub error_c: Option<f64>,
    pub error_reference: Option<f64>,
    pub error_python: Option<f64>,
}

/// Every kernel of [`KERNELS`], timed on the samples of its family; also
/// returns each kernel's generated outputs, for the comparison with Python.
pub fn time_all(plan: Plan, samples: &Samples) -> (Vec<KernelRow>, Vec<Vec<Vec<f64>>>) {
    let mut rows = Vec::new();
    let mut generated_outputs = Vec::new();
    for kernel in KERNELS {
        let mut row = KernelRow::default();
        generated_outputs.push(bench_kernel(
            kernel,
            samples.of(kernel.family),
            samples.extra_checks(kernel.family),
            plan,
            &mut row,
        ));
        rows.push(row);
        eprintln!("  timed {}", kernel.name);
    }
    (rows, generated_outputs)
}

/// Checks every implementation against the generated kernel on `samples`
/// and `checks`, then times them on `samples`; returns the generated
/// outputs on `samples`.
fn bench_kernel(
    kernel: &Kernel,
    samples: &[Sample],
    checks: &[Sample],
    plan: Plan,
    row: &mut KernelRow,
) -> Vec<Vec<f64>> {
    let n = kernel.total_outputs();
    let evaluate = |f: &dyn Fn(&Sample, &mut Buffer)| -> Vec<Vec<f64>> {
        samples
            .iter()
            .chain(checks)
            .map(|s| {
                let mut b = [f64::NAN; 128];
                f(s, &mut b);
                b[..n].to_vec()
            })
            .collect()
    };
    let mut generated = evaluate(&|s, b| cases::generated(kernel, s, b));
    if cases::reference(kernel, &samples[0], &mut [0.0; 128]) {
        let reference = evaluate(&|s, b| {
            cases::reference(kernel, s, b);
        });
        row.error_reference = Some(agree("the reference", kernel, &generated, &reference));
    }
    #[cfg(casadi_c)]
    let c_function = {
        let function =
            casadi_c::lookup(kernel.name).expect("C generated for every benchmarked kernel");
        let mut workspace = casadi_c::Workspace::new();
        match kernel.family {
            Family::RigidBody | Family::Aircraft => {
                function.check(3, kernel.outputs.len(), &workspace)
            }
            Family::F16 | Family::NescF16 => {
                function.check_slots::<{ casadi_c::WIDE_ARGS }>(3, kernel.outputs.len(), &workspace)
            }
        }
        let c = evaluate(&|s, b| call_c(&function, kernel, s, b, &mut casadi_c::Workspace::new()));
        row.error_c = Some(agree("CasADi's C", kernel, &generated, &c));
        black_box(&mut workspace);
        function
    };
    generated.truncate(samples.len());

    let cycle = |calls: usize, f: &mut dyn FnMut(&Sample)| {
        for k in 0..calls {
            f(black_box(&samples[k % samples.len()]));
        }
    };
    let mut buffer = [0.0; 128];
    let mut reference_buffer = [0.0; 128];
    #[cfg(casadi_c)]
    let mut c_buffer = [0.0; 128];
    #[cfg(casadi_c)]
    let mut workspace = casadi_c::Workspace::new();
    let mut candidates = vec![
        Candidate {
            label: "generated",
            run: Box::new(|calls| {
                cycle(calls, &mut |s| {
                    cases::generated(kernel, s, &mut buffer);
                    black_box(&mut buffer);
                })
            }),
        },
        Candidate {
            label: "floor",
            run: Box::new(|calls| {
                cycle(calls, &mut |s| {
                    black_box(cases::floor(kernel, s, false));
                })
            }),
        },
        Candidate {
            label: "floor_all_layers",
            run: Box::new(|calls| {
                cycle(calls, &mut |s| {
                    black_box(cases::floor(kernel, s, true));
                })
            }),
        },
    ];
    if row.error_reference.is_some() {
        candidates.push(Candidate {
            label: "reference",
            run: Box::new(|calls| {
                cycle(calls, &mut |s| {
                    cases::reference(kernel, s, &mut reference_buffer);
                    black_box(&mut reference_buffer);
                })
            }),
        });
    }
    #[cfg(casadi_c)]
    candidates.push(Candidate {
        label: "casadi_c",
        run: Box::new(|calls| {
            cycle(calls, &mut |s| {
                call_c(&c_function, kernel, s, &mut c_buffer, &mut workspace);
                black_box(&mut c_buffer);
            })
        }),
    });
    let labels: Vec<&str> = candidates.iter().map(|c| c.label).collect();
    let figures = harness::measure(plan, &mut candidates);
    for (label, ns) in labels.into_iter().zip(figures) {
        match label {
            "generated" => row.generated = ns,
            "floor" => row.floor = ns,
            "floor_all_layers" => row.floor_all_layers = ns,
            "reference" => row.reference = Some(ns),
            "casadi_c" => row.casadi_c = Some(ns),
            _ => unreachable!(),
        }
    }
    generated
}

#[cfg(casadi_c)]
#[inline(always)]
fn call_c(
    function: &casadi_c::CFunction,
    kernel: &Kernel,
    s: &Sample,
    b: &mut Buffer,
    w: &mut casadi_c::Workspace,
) {
    // Eight slots for the kernels that call nothing, as before the F-16s.
    match kernel.family {
        Family::RigidBody | Family::Aircraft => call_c_with::<8>(function, kernel, s, b, w),
        Family::F16 | Family::NescF16 => {
            call_c_with::<{ casadi_c::WIDE_ARGS }>(function, kernel, s, b, w)
        }
    }
}

#[cfg(casadi_c)]
#[inline(always)]
fn call_c_with<const A: usize>(
    function: &casadi_c::CFunction,
    kernel: &Kernel,
    s: &Sample,
    b: &mut Buffer,
    w: &mut casadi_c::Workspace,
) {
    let (first, rest) = b.split_at_mut(kernel.outputs[0]);
    if kernel.outputs.len() == 1 {
        function.call_with::<A>(&[&s.x, &s.u, &s.p], &mut [first], w);
    } else {
        let (second, rest) = rest.split_at_mut(kernel.outputs[1]);
        function.call_with::<A>(
            &[&s.x, &s.u, &s.p],
            &mut [first, second, &mut rest[..kernel.outputs[2]]],
            w,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(samples: &Samples, family: Family) -> Vec<Sample> {
        samples
            .of(family)
            .iter()
            .chain(samples.extra_checks(family))
            .cloned()
            .collect()
    }

    /// The generated ẋ of `name` against its hand-written reference at every
    /// timed and checked point of its family.
    fn agrees_with_the_reference(name: &str, family: Family) {
        let samples = Samples::draw(&[0.0; 44], &mut fastrand::Rng::with_seed(7));
        let kernel = KERNELS.iter().find(|k| k.name == name).unwrap();
        let n = kernel.total_outputs();
        let points = points(&samples, family);
        assert!(points.len() > 1000);
        let outputs = |f: &dyn Fn(&Sample, &mut Buffer)| -> Vec<Vec<f64>> {
            points
                .iter()
                .map(|s| {
                    let mut b = [f64::NAN; 128];
                    f(s, &mut b);
                    b[..n].to_vec()
                })
                .collect()
        };
        let generated = outputs(&|s, b| cases::generated(kernel, s, b));
        let reference = outputs(&|s, b| {
            assert!(cases::reference(kernel, s, b));
        });
        assert!(agree("the reference", kernel, &generated, &reference) <= TOL);
    }

    #[test]
    fn the_f16_kernel_agrees_with_the_reference_on_every_checked_point() {
        agrees_with_the_reference("f16_xdot", Family::F16);
    }

    #[test]
    fn the_nesc_f16_kernel_agrees_with_the_reference_on_every_checked_point() {
        agrees_with_the_reference("nesc_f16_xdot", Family::NescF16);
    }

    #[test]
    fn the_nesc_f16_points_reach_beyond_every_clamped_edge() {
        let samples = Samples::draw(&[0.0; 44], &mut fastrand::Rng::with_seed(7));
        let alpha_deg = |s: &Sample| s.x[2].atan2(s.x[0]).to_degrees();
        let timed = samples.of(Family::NescF16);
        assert!(timed.iter().all(|s| (-10.0..=45.0).contains(&alpha_deg(s))));
        assert!(
            timed.iter().any(|s| -s.x[11] < 11_000.0) && timed.iter().any(|s| -s.x[11] > 11_000.0)
        );
        assert!(timed.iter().any(|s| s.u[0] < 0.5) && timed.iter().any(|s| s.u[0] > 0.5));
        let wide = samples.extra_checks(Family::NescF16);
        assert!(wide.iter().any(|s| alpha_deg(s) < -10.0));
        assert!(wide.iter().any(|s| alpha_deg(s) > 45.0));
        // Beyond the thrust tables' 50,000 ft and 0 ft, and PLA 0–100 %.
        assert!(wide.iter().any(|s| -s.x[11] > 50_000.0 * 0.3048));
        assert!(wide.iter().any(|s| -s.x[11] < 0.0));
        assert!(wide.iter().any(|s| s.u[0] < 0.0) && wide.iter().any(|s| s.u[0] > 1.0));
    }

    #[test]
    fn the_f16_points_cover_both_engine_regimes_the_adc_and_the_table_edges() {
        let samples = Samples::draw(&[0.0; 44], &mut fastrand::Rng::with_seed(7));
        let timed = samples.of(Family::F16);
        let power = |s: &Sample| s.x[12];
        let altitude_ft = |s: &Sample| -s.x[11] / 0.3048;
        assert!(timed.iter().any(|s| power(s) < 50.0) && timed.iter().any(|s| power(s) > 50.0));
        assert!(timed.iter().any(|s| altitude_ft(s) < 35_000.0));
        assert!(timed.iter().any(|s| altitude_ft(s) > 35_000.0));
        // The wide points reach beyond the α grid's −10° and 45° on both sides.
        let alpha_deg = |s: &Sample| s.x[2].atan2(s.x[0]).to_degrees();
        let wide = samples.extra_checks(Family::F16);
        assert!(wide.iter().any(|s| alpha_deg(s) < -10.0));
        assert!(wide.iter().any(|s| alpha_deg(s) > 45.0));
        assert!(samples.extra_checks(Family::Aircraft).is_empty());
    }

    #[test]
    fn the_error_is_relative_above_one_and_absolute_below() {
        // |a − b| / max(1, |b|): relative to 1e6, absolute at 0.25.
        let relative = worst_error(&[1e6, 0.5], &[1e6 + 1.0, 0.5]);
        assert!((relative - 1e-6).abs() < 1e-15, "{relative}");
        let absolute = worst_error(&[0.0, 0.25], &[0.0, 0.25 + 1e-10]);
        assert!((absolute - 1e-10).abs() < 1e-16, "{absolute}");
        // The same NaN bits are no difference; different finite values are.
        assert_eq!(worst_error(&[f64::NAN], &[f64::NAN]), 0.0);
        assert!(worst_error(&[1.0], &[1.0 + 1e-12]) > 0.0);
    }

    #[test]
    #[should_panic(expected = "disagrees with the generated kernel")]
    fn a_disagreement_beyond_the_tolerance_stops_the_bench() {
        let kernel = &KERNELS[0];
        agree(
            "a test",
            kernel,
            &[vec![1.0, 2.0]],
            &[vec![1.0, 2.0 + 4.0 * TOL]],
        );
    }
}
