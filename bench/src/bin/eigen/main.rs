//! `eigen`: the 4×4 eigenvalue problems and mode shapes of the analysis path
//! (issue 28, items 2–3), timed on their own.
//!
//! `cargo run --release -p flightgen-bench --bin eigen [-- --quick]`
//!
//! The samples are the 747's stability-axis longitudinal and lateral blocks at
//! 16 level-flight conditions around the analysis bench's (236 m/s, 12,192 m),
//! cycled so that one matrix's branch pattern is not learnt. Timed,
//! interleaved on the same samples (`harness::measure`):
//!
//! - nalgebra's Schur decomposition, `Matrix4::complex_eigenvalues`, the
//!   general-purpose solver, as a fixed reference across commits;
//! - `flightgen::modes::eigenvalues`, what `longitudinal_modes` and
//!   `lateral_modes` call;
//! - the five mode shapes (`flightgen::modes::mode_shape`);
//! - `longitudinal_modes` + `lateral_modes`, the whole modes step;
//! - trim + linearization + modes at the analysis bench's condition, the
//!   figure of issue 13's "≥ 100× CasADi from Python" target.
//!
//! Before anything is timed, flightgen's eigenvalues are checked against the
//! Schur decomposition's (matched as sets, to 1e-12 of the largest |λ|).

// `once` of the harness is not used here.
#[allow(dead_code)]
#[path = "../../harness.rs"]
mod harness;
mod previous;

use flightgen::aircraft::{shipped, Aircraft};
use flightgen::linearize::{linearize, Axes};
use flightgen::modes::{eigenvalues, lateral_modes, longitudinal_modes, mode_shape};
use flightgen::trim::{trim, TrimRequest};
use harness::{measure, Candidate, Plan};
use nalgebra::{Complex, Matrix4};
use std::hint::black_box;

/// One condition's two blocks and the eigenvalues whose shapes are taken.
struct Sample {
    longitudinal: Matrix4<f64>,
    lateral: Matrix4<f64>,
    /// Short period, phugoid (Im > 0), roll, spiral, dutch roll (Im > 0).
    shape_roots: Vec<(bool, Complex<f64>)>,
}

fn samples() -> Vec<Sample> {
    let aircraft = Aircraft::from_toml_str(shipped::B747, "b747").expect("the 747 loads");
    let mut samples = Vec::new();
    for k in 0..16 {
        let request = TrimRequest {
            speed: 220.0 + 8.0 * (k % 4) as f64,
            altitude: 11_000.0 + 600.0 * (k / 4) as f64,
            gamma: 0.0,
        };
        let point = trim(&aircraft, &request).expect("the 747 trims near cruise");
        let model = linearize(&aircraft, &point, Axes::Stability);
        let (longitudinal, lateral) = (model.longitudinal().a, model.lateral().a);
        let mut shape_roots = Vec::new();
        for (is_longitudinal, a) in [(true, &longitudinal), (false, &lateral)] {
            for root in eigenvalues(a) {
                if root.im >= 0.0 {
                    shape_roots.push((is_longitudinal, root));
                }
            }
        }
        assert_eq!(shape_roots.len(), 5, "two pairs, a pair and two reals");
        samples.push(Sample {
            longitudinal,
            lateral,
            shape_roots,
        });
    }
    samples
}

/// flightgen's eigenvalues match the Schur decomposition's as sets.
fn check(samples: &[Sample]) {
    for a in samples.iter().flat_map(|s| [&s.longitudinal, &s.lateral]) {
        let schur = a.complex_eigenvalues();
        let scale = schur.iter().map(|z| z.norm()).fold(0.0, f64::max);
        let mut unused = [true; 4];
        for ours in eigenvalues(a) {
            let nearest = (0..4)
                .filter(|&j| unused[j])
                .min_by(|&i, &j| {
                    (schur[i] - ours)
                        .norm()
                        .total_cmp(&(schur[j] - ours).norm())
                })
                .expect("four roots each");
            assert!((schur[nearest] - ours).norm() <= 1e-12 * scale, "{a}");
            unused[nearest] = false;
        }
    }
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find(|line| line.starts_with("model name"))
                .and_then(|line| line.split(':').nth(1))
                .map(|name| name.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown".to_owned())
}

fn simd_features() -> String {
    #[cfg(target_arch = "x86_64")]
    {
        let detected = [
            ("sse2", is_x86_feature_detected!("sse2")),
            ("avx", is_x86_feature_detected!("avx")),
            ("avx2", is_x86_feature_detected!("avx2")),
            ("fma", is_x86_feature_detected!("fma")),
            ("avx512f", is_x86_feature_detected!("avx512f")),
        ];
        let names: Vec<_> = detected.iter().filter(|f| f.1).map(|f| f.0).collect();
        names.join(" ")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        "not x86_64".to_owned()
    }
}

/// The analysis bench's figure (`bench/src/analysis.rs`,
/// `trim_linearize_modes`): trim, stability-axis linearization and both sets
/// of modes at the bench condition.
fn analysis(aircraft: &Aircraft) -> bool {
    let request = TrimRequest {
        speed: 236.0,
        altitude: 12_192.0,
        gamma: 0.0,
    };
    let Ok(point) = trim(aircraft, black_box(&request)) else {
        return false;
    };
    let model = linearize(aircraft, &point, Axes::Stability);
    let longitudinal = longitudinal_modes(&model.longitudinal().a);
    let lateral = lateral_modes(&model.lateral().a);
    longitudinal.is_ok() && lateral.is_ok()
}

/// A candidate that runs `f` on the samples in turn, `calls` times.
fn candidate<'a>(
    label: &'static str,
    samples: &'a [Sample],
    f: impl Fn(&Sample) + 'a,
) -> Candidate<'a> {
    Candidate {
        label,
        run: Box::new(move |calls| {
            for k in 0..calls {
                f(black_box(&samples[k % samples.len()]));
            }
        }),
    }
}

fn main() {
    let quick = std::env::args().any(|arg| arg == "--quick");
    let samples = samples();
    let aircraft = Aircraft::from_toml_str(shipped::B747, "b747").expect("the 747 loads");
    check(&samples);
    println!("CPU: {}; SIMD: {}", cpu_model(), simd_features());
    let mut candidates = [
        candidate("nalgebra Schur eigenvalues, both blocks", &samples, |s| {
            black_box(s.longitudinal.complex_eigenvalues());
            black_box(s.lateral.complex_eigenvalues());
        }),
        candidate("f78bb5a's eigenvalues, both blocks", &samples, |s| {
            black_box(previous::eigenvalues(&s.longitudinal));
            black_box(previous::eigenvalues(&s.lateral));
        }),
        candidate("modes::eigenvalues, both blocks", &samples, |s| {
            black_box(eigenvalues(&s.longitudinal));
            black_box(eigenvalues(&s.lateral));
        }),
        candidate("f78bb5a's mode_shape, the five modes", &samples, |s| {
            for &(is_longitudinal, root) in &s.shape_roots {
                let a = if is_longitudinal {
                    &s.longitudinal
                } else {
                    &s.lateral
                };
                black_box(previous::mode_shape(a, root));
            }
        }),
        candidate("modes::mode_shape, the five modes", &samples, |s| {
            for &(is_longitudinal, root) in &s.shape_roots {
                let a = if is_longitudinal {
                    &s.longitudinal
                } else {
                    &s.lateral
                };
                black_box(mode_shape(a, root));
            }
        }),
        candidate("longitudinal_modes + lateral_modes", &samples, |s| {
            black_box(longitudinal_modes(&s.longitudinal).is_ok());
            black_box(lateral_modes(&s.lateral).is_ok());
        }),
        candidate(
            "trim + linearization + modes at 236 m/s, 12,192 m",
            &samples,
            |_| {
                black_box(analysis(&aircraft));
            },
        ),
    ];
    let ns = measure(Plan::new(quick), &mut candidates);
    println!("| work, per flight condition | ns (median of interleaved rounds) |");
    println!("|---|---:|");
    for (candidate, ns) in candidates.iter().zip(ns) {
        println!("| {} | {ns:.1} |", candidate.label);
    }
}
