//! `flightgen::simulate::montecarlo`: undispersed runs against `simulate`
//! with RK4, seed and thread-count reproducibility, percentile bands against
//! a direct sort, the sampled values against their declared distributions,
//! runs that do not trim, control saturation, the steady wind, and the
//! `[dispersions]` reader's errors.

use std::path::{Path, PathBuf};

use flightgen::layout::{control_index, state_index, CONTROL_LEN};
use flightgen::simulate::montecarlo::{
    Distribution, MonteCarlo, Outcome, Run, CHANNEL_LEN, PERCENTILES,
};
use flightgen::simulate::{clamp_controls, simulate, Method, Options, Scenario};
use flightgen_tests::bad_scenario_files::{DISPERSED, DISPERSION_CASES};
use flightgen_tests::repo_root;

fn scenarios() -> PathBuf {
    repo_root().join("core/scenarios")
}

fn from_text(text: &str) -> MonteCarlo {
    MonteCarlo::from_toml_str(text, "test.toml", &scenarios()).expect("the scenario loads")
}

fn no_progress(_: usize) {}

/// Every run of `mc` is `simulate` of `scenario` with RK4, bit for bit: the
/// state and the air data at every output time.
fn assert_runs_equal_simulate(mc: &MonteCarlo, scenario: &Scenario, runs: u64) {
    let options = Options {
        method: Some(Method::Rk4),
        ..Options::default()
    };
    let reference = simulate(scenario, &options).expect("the nominal scenario flies");
    let ensemble = mc.fly(11, runs, true, &no_progress);
    assert_eq!(ensemble.runs.len() as u64, runs);
    assert_eq!(
        ensemble.times,
        reference.samples.iter().map(|s| s.t).collect::<Vec<_>>()
    );
    for run in &ensemble.runs {
        assert_eq!(run.outcome, Outcome::Completed, "run {}", run.index);
        assert_eq!(run.saturated, [false; CONTROL_LEN]);
        assert_eq!(run.samples.len(), reference.samples.len());
        for (got, want) in run.samples.iter().zip(&reference.samples) {
            let air = want.air_data.expect("an aircraft has air data");
            let expected: Vec<f64> = want.state.iter().chain(air.iter()).copied().collect();
            assert_eq!(
                got.to_vec(),
                expected,
                "run {} at t = {}",
                run.index,
                want.t
            );
        }
    }
}

#[test]
fn without_dispersions_every_run_is_the_rk4_simulation_bit_for_bit() {
    let path = scenarios().join("b747-elevator-doublet.toml");
    let mc = MonteCarlo::load(&path).unwrap();
    assert!(mc.dispersions.entries.is_empty());
    // Six runs: a full batch and a partial one.
    assert_runs_equal_simulate(&mc, &Scenario::load(&path).unwrap(), 6);
}

#[test]
fn zero_width_dispersions_leave_every_run_the_rk4_simulation_bit_for_bit() {
    let path = scenarios().join("b747-elevator-doublet-dispersed.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    // Every σ to 0 and every uniform range to [0, 0]: each dispersion then
    // adds 0 or scales by 1 + 0.
    let mut zero = String::new();
    for line in text.lines() {
        let mut line = line.to_owned();
        for key in ["sigma", "min", "max"] {
            if let Some(start) = line.find(&format!("{key} = ")) {
                let value_start = start + key.len() + 3;
                let end = line[value_start..]
                    .find([',', ' '])
                    .map_or(line.len(), |e| value_start + e);
                line.replace_range(value_start..end, "0.0");
            }
        }
        zero.push_str(&line);
        zero.push('\n');
    }
    assert!(zero.contains("sigma = 0.0") && zero.contains("min = 0.0, max = 0.0"));
    let mc = MonteCarlo::from_toml_str(&zero, "zero.toml", &scenarios()).unwrap();
    assert_eq!(mc.dispersions.entries.len(), 10);
    let scenario = Scenario::load(scenarios().join("b747-elevator-doublet.toml")).unwrap();
    assert_runs_equal_simulate(&mc, &scenario, 5);
}

#[test]
fn the_same_seed_gives_the_same_runs_on_any_number_of_threads_and_in_any_batch() {
    let mc = from_text(DISPERSED);
    let fly = |threads: usize, seed: u64| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| mc.fly(seed, 10, true, &no_progress))
    };
    let one = fly(1, 5);
    assert_eq!(one, fly(2, 5));
    assert_eq!(one, fly(3, 5));
    assert_ne!(one.runs[0].values, fly(1, 6).runs[0].values);
    // The runs differ from each other.
    assert_ne!(one.runs[0].values, one.runs[1].values);
    assert_ne!(one.runs[0].samples, one.runs[1].samples);
    // A run flown alone (another batch, another lane) is the same run.
    for index in [0_u64, 3, 6, 9] {
        let alone = mc.fly_batch(5, index, 1);
        assert_eq!(alone[0], one.runs[index as usize], "run {index}");
    }
}

/// The p-quantile of sorted values, linear between closest ranks.
fn sorted_quantile(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let below = h.floor() as usize;
    let above = h.ceil() as usize;
    sorted[below] + (h - below as f64) * (sorted[above] - sorted[below])
}

#[test]
fn percentile_bands_equal_those_of_a_direct_sort() {
    let mc = from_text(DISPERSED);
    // An odd count, so no percentile falls on a rank by accident.
    let ensemble = mc.fly(21, 37, true, &no_progress);
    assert_eq!(ensemble.bands.len(), ensemble.times.len());
    for (sample, bands) in ensemble.bands.iter().enumerate() {
        assert_eq!(ensemble.counts[sample], 37);
        for (c, band) in bands.iter().enumerate().take(CHANNEL_LEN) {
            let mut column: Vec<f64> = ensemble.runs.iter().map(|r| r.samples[sample][c]).collect();
            column.sort_by(f64::total_cmp);
            for (j, p) in PERCENTILES.iter().enumerate() {
                let expected = sorted_quantile(&column, *p);
                let scale = expected.abs().max(1e-300);
                assert!(
                    (band[j] - expected).abs() <= 1e-15 * scale,
                    "sample {sample}, channel {c}, p {p}: {} against {expected}",
                    band[j]
                );
            }
        }
    }
}

#[test]
fn sampled_values_follow_their_declared_distributions() {
    let mc = from_text(DISPERSED);
    let n = 40_000_u64;
    let samples: Vec<Vec<f64>> = (0..n).map(|run| mc.dispersions.sample(99, run)).collect();
    let nf = n as f64;
    // Five standard errors: with a fixed seed the test is deterministic,
    // and a correct sampler lands outside with probability about 6e-7 per
    // check.
    const Z: f64 = 5.0;
    for (i, entry) in mc.dispersions.entries.iter().enumerate() {
        let values: Vec<f64> = samples.iter().map(|s| s[i]).collect();
        let mean = values.iter().sum::<f64>() / nf;
        let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (nf - 1.0);
        let (mu, sigma) = (entry.distribution.mean(), entry.distribution.std_dev());
        assert!(
            (mean - mu).abs() <= Z * sigma / nf.sqrt(),
            "{}: mean {mean}",
            entry.path
        );
        match entry.distribution {
            Distribution::Gaussian { .. } => {
                // Var(s²) = 2σ⁴/(n − 1) for a normal sample.
                let se = 2.0_f64.sqrt() * sigma.powi(2) / (nf - 1.0).sqrt();
                assert!(
                    (var - sigma.powi(2)).abs() <= Z * se,
                    "{}: var {var}",
                    entry.path
                );
                let inside = values.iter().filter(|v| (*v - mu).abs() <= sigma).count() as f64 / nf;
                let p = 0.682_689_492_137_085_9; // P(|Z| ≤ 1)
                let se = (p * (1.0 - p) / nf).sqrt();
                assert!(
                    (inside - p).abs() <= Z * se,
                    "{}: within 1σ {inside}",
                    entry.path
                );
            }
            Distribution::Uniform { min, max } => {
                assert!(
                    values.iter().all(|v| (min..=max).contains(v)),
                    "{}",
                    entry.path
                );
                // Var(s²) ≈ (μ₄ − σ⁴)/n with μ₄ = (b − a)⁴/80.
                let width = max - min;
                let se = (width.powi(4) / 80.0 - sigma.powi(4)).sqrt() / nf.sqrt();
                assert!(
                    (var - sigma.powi(2)).abs() <= Z * se,
                    "{}: var {var}",
                    entry.path
                );
                let low = values.iter().filter(|v| **v < min + 0.25 * width).count() as f64 / nf;
                let se = (0.25 * 0.75 / nf).sqrt();
                assert!(
                    (low - 0.25).abs() <= Z * se,
                    "{}: lowest quarter {low}",
                    entry.path
                );
            }
        }
    }
    // Different dispersions of one run are uncorrelated.
    let column = |i: usize| samples.iter().map(|s| s[i]).collect::<Vec<f64>>();
    let (a, b) = (column(0), column(2));
    let (ma, mb) = (a.iter().sum::<f64>() / nf, b.iter().sum::<f64>() / nf);
    let cov: f64 = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - ma) * (y - mb))
        .sum::<f64>()
        / nf;
    let sd = |v: &[f64], m: f64| (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / nf).sqrt();
    let r = cov / (sd(&a, ma) * sd(&b, mb));
    assert!(r.abs() <= Z / nf.sqrt(), "correlation {r}");
}

#[test]
fn runs_that_do_not_trim_are_reported_and_leave_the_others_alone() {
    // Up to four times the mass: at M 0.8 and 40,000 ft the heaviest runs
    // need more lift than the model gives within its α range.
    let text = DISPERSED.replace(
        "mass = { distribution = \"gaussian\", mean = 0.0, sigma = 0.02, relative = true }",
        "mass = { distribution = \"uniform\", min = -0.2, max = 3.0, relative = true }",
    );
    let mc = from_text(&text);
    let ensemble = mc.fly(3, 24, true, &no_progress);
    let (failed, flown): (Vec<&Run>, Vec<&Run>) = ensemble
        .runs
        .iter()
        .partition(|r| matches!(r.outcome, Outcome::NoTrim(_)));
    assert!(
        !failed.is_empty() && !flown.is_empty(),
        "{} failed",
        failed.len()
    );
    for run in &failed {
        assert!(run.samples.is_empty());
        assert!(run.figures.min_altitude.is_nan());
        assert!(
            run.outcome.reason().contains("no trim"),
            "{}",
            run.outcome.reason()
        );
    }
    for run in &flown {
        assert_eq!(run.outcome, Outcome::Completed);
        assert_eq!(mc.fly_batch(3, run.index, 1)[0], **run, "run {}", run.index);
    }
    // Fewer runs than samples on the time axis: bands count only the runs
    // that flew.
    assert!(ensemble.counts.iter().all(|&c| c == flown.len()));
}

#[test]
fn an_elevator_command_beyond_its_travel_is_clamped_and_reported() {
    let aircraft =
        flightgen::aircraft::Aircraft::from_toml_str(flightgen::aircraft::shipped::B747, "b747")
            .unwrap();
    let limits = &aircraft.limits;
    let mut controls = [0.0; CONTROL_LEN];
    controls[control_index::ELEVATOR] = limits.elevator_max + 0.1;
    controls[control_index::THROTTLE] = limits.throttle_min - 0.5;
    controls[control_index::RUDDER] = 0.5 * limits.rudder_max;
    let clamped = clamp_controls(&aircraft, &mut controls);
    assert_eq!(controls[control_index::ELEVATOR], limits.elevator_max);
    assert_eq!(controls[control_index::THROTTLE], limits.throttle_min);
    assert_eq!(controls[control_index::RUDDER], 0.5 * limits.rudder_max);
    assert!(clamped[control_index::ELEVATOR] && clamped[control_index::THROTTLE]);
    assert!(!clamped[control_index::RUDDER] && !clamped[control_index::AILERON]);

    // A 30° doublet on a ±25° elevator saturates every run; the 0.57° one
    // of the base file none.
    let big = from_text(&DISPERSED.replace("amplitude = 0.01", "amplitude = 0.5236"));
    for run in big.fly(1, 5, false, &no_progress).runs {
        let expected: [bool; CONTROL_LEN] = core::array::from_fn(|j| j == control_index::ELEVATOR);
        assert_eq!(run.saturated, expected, "run {}", run.index);
    }
    for run in from_text(DISPERSED).fly(1, 5, false, &no_progress).runs {
        assert_eq!(run.saturated, [false; CONTROL_LEN]);
    }
}

#[test]
fn a_steady_horizontal_wind_moves_the_ground_track_and_nothing_else() {
    // No dispersion but a fixed 7 m/s north and −3 m/s east wind.
    let calm_text = DISPERSED
        .split("[dispersions.initial]")
        .next()
        .unwrap()
        .to_owned();
    let windy_text = format!(
        "{calm_text}[dispersions.wind]\nnorth = {{ distribution = \"uniform\", min = 7.0, max = 7.0 }}\n\
         east = {{ distribution = \"gaussian\", mean = -3.0, sigma = 0.0 }}\n"
    );
    let calm = from_text(&calm_text).fly(0, 1, true, &no_progress);
    let windy = from_text(&windy_text).fly(0, 1, true, &no_progress);
    let (calm, windy) = (&calm.runs[0], &windy.runs[0]);
    for ((t, a), b) in from_text(&calm_text)
        .times()
        .iter()
        .zip(&calm.samples)
        .zip(&windy.samples)
    {
        for c in 0..CHANNEL_LEN {
            match c {
                state_index::X_N => {
                    assert!(
                        (b[c] - a[c] - 7.0 * t).abs() <= 1e-9 * a[c].abs().max(1.0),
                        "t = {t}"
                    )
                }
                state_index::Y_E => assert!((b[c] - a[c] + 3.0 * t).abs() <= 1e-9, "t = {t}"),
                // The air-relative motion, attitude, altitude and air data
                // do not depend on the horizontal position.
                _ => assert_eq!(a[c], b[c], "channel {c} at t = {t}"),
            }
        }
    }
}

#[test]
fn each_bad_dispersion_names_its_field_line_and_reason() {
    assert!(from_text(DISPERSED).dispersions.entries.len() == 4);
    for &(from, to, field, reason, line) in DISPERSION_CASES {
        assert!(DISPERSED.contains(from), "{from}");
        let text = DISPERSED.replacen(from, to, 1);
        // `simulate` flies the nominal scenario: its reader ignores the section.
        Scenario::from_toml_str(&text, "test.toml", &scenarios())
            .unwrap_or_else(|e| panic!("{to}: the scenario itself is refused: {e}"));
        let error = MonteCarlo::from_toml_str(&text, "test.toml", &scenarios())
            .err()
            .unwrap_or_else(|| panic!("{to}: accepted"));
        assert_eq!(error.field.as_deref(), Some(field), "{to}: {error}");
        assert_eq!(error.reason, reason, "{to}: {error}");
        assert_eq!(error.line, line, "{to}: {error}");
        assert_eq!(error.file, "test.toml");
        assert!(!error.fix.is_empty(), "{to}");
    }
}

#[test]
fn montecarlo_refuses_what_it_cannot_fly_and_names_the_field() {
    let body = flightgen_tests::bad_scenario_files::BODY;
    let error = MonteCarlo::from_toml_str(body, "body.toml", Path::new(".")).unwrap_err();
    assert_eq!(error.field.as_deref(), Some("vehicle"));
    let with_dispersions = format!(
        "{body}\n[dispersions.initial]\nq = {{ distribution = \"gaussian\", mean = 0.0, sigma = 1.0 }}\n"
    );
    let error =
        MonteCarlo::from_toml_str(&with_dispersions, "body.toml", Path::new(".")).unwrap_err();
    assert_eq!(error.field.as_deref(), Some("dispersions"));
    // A dopri5 file without an RK4 step: montecarlo needs the step.
    let text = DISPERSED.replace(
        "method = \"rk4\"\nstep = 0.05",
        "method = \"dopri5\"\nrtol = 1e-9\natol = 1e-9",
    );
    let error = MonteCarlo::from_toml_str(&text, "test.toml", &scenarios()).unwrap_err();
    assert_eq!(error.field.as_deref(), Some("integrator.step"));
    // An aircraft with a rate limit: `simulate` would ramp that control,
    // montecarlo cannot yet, so it refuses rather than fly it differently.
    let directory = std::env::temp_dir().join(format!("flightgen-mc-rate-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    let aircraft = flightgen::aircraft::shipped::B747
        .replace("[limits]\n", "[limits]\nelevator_rate_max = 1.0\n");
    assert_ne!(aircraft, flightgen::aircraft::shipped::B747);
    std::fs::write(directory.join("rated.toml"), aircraft).unwrap();
    let text = DISPERSED.replace("aircraft = \"b747\"", "aircraft = \"rated.toml\"");
    let error = MonteCarlo::from_toml_str(&text, "test.toml", &directory).unwrap_err();
    std::fs::remove_dir_all(&directory).unwrap();
    assert_eq!(error.field.as_deref(), Some("vehicle.aircraft"));
    assert!(error.to_string().contains("`de` a rate limit"), "{error}");
}
