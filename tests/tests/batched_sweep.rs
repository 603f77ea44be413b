//! `flightgen::sweep` (the batched trim, linearization and modes) against the
//! scalar `trim`, `linearize` and `longitudinal_modes` / `lateral_modes`,
//! point by point, on grids that include points that do not trim (too slow
//! for the lift, too fast or too high for the thrust, beyond the atmosphere)
//! mixed into the same batches as points that do.

use flightgen::aircraft::Aircraft;
use flightgen::linearize::{linearize, Axes};
use flightgen::modes::{lateral_modes, longitudinal_modes, Mode};
use flightgen::sweep::{sweep, sweep_batch, LANES};
use flightgen::trim::batch::{file_limits, trim_lanes};
use flightgen::trim::{trim, TrimRequest};
use flightgen_tests::repo_root;

/// Relative agreement required of every number (the batched lanes compute
/// the scalar kernels' bits, so in practice they agree exactly).
const RELATIVE: f64 = 1e-12;

fn b747() -> Aircraft {
    Aircraft::load(repo_root().join("core/aircraft/b747.toml")).expect("b747.toml loads")
}

fn close(what: &str, batched: f64, scalar: f64) {
    let scale = batched.abs().max(scalar.abs());
    assert!(
        (batched - scalar).abs() <= RELATIVE * scale || (batched.is_nan() && scalar.is_nan()),
        "{what}: batched {batched:e} against scalar {scalar:e}"
    );
}

fn close_modes(what: &str, batched: &[Mode], scalar: &[Mode]) {
    assert_eq!(batched.len(), scalar.len(), "{what}: number of modes");
    for (b, s) in batched.iter().zip(scalar) {
        assert_eq!(b.kind, s.kind, "{what}");
        close(what, b.eigenvalue.re, s.eigenvalue.re);
        close(what, b.eigenvalue.im, s.eigenvalue.im);
        close(what, b.natural_frequency, s.natural_frequency);
        close(what, b.damping_ratio, s.damping_ratio);
    }
}

/// Every result of a batched sweep against the scalar path at that point.
fn check_against_scalar(aircraft: &Aircraft, requests: &[TrimRequest], axes: Axes) -> usize {
    let results = sweep(aircraft, requests, axes);
    assert_eq!(results.len(), requests.len());
    let mut failed = 0;
    for (request, result) in requests.iter().zip(&results) {
        let at = format!("V = {} m/s, h = {} m", request.speed, request.altitude);
        let scalar = trim(aircraft, request);
        let point = match (result, scalar) {
            (Err(batched), Err(scalar)) => {
                assert_eq!(batched.to_string(), scalar.to_string(), "{at}");
                failed += 1;
                continue;
            }
            (Ok(point), Ok(scalar)) => {
                for (name, b, s) in [
                    ("alpha", point.trim.alpha, scalar.alpha),
                    ("theta", point.trim.theta, scalar.theta),
                    ("elevator", point.trim.elevator, scalar.elevator),
                    ("throttle", point.trim.throttle, scalar.throttle),
                    ("residual", point.trim.residual, scalar.residual),
                ] {
                    close(&format!("{at}: {name}"), b, s);
                }
                assert_eq!(point.trim.iterations, scalar.iterations, "{at}");
                for i in 0..12 {
                    close(
                        &format!("{at}: state {i}"),
                        point.trim.state[i],
                        scalar.state[i],
                    );
                }
                (point, scalar)
            }
            (batched, scalar) => panic!("{at}: batched {batched:?} but scalar {scalar:?}"),
        };
        let (point, scalar_trim) = point;
        let model = linearize(aircraft, &scalar_trim, axes);
        for (b, s) in point.model.a.iter().zip(model.a.iter()) {
            close(&format!("{at}: A"), *b, *s);
        }
        for (b, s) in point.model.b.iter().zip(model.b.iter()) {
            close(&format!("{at}: B"), *b, *s);
        }
        match (
            &point.longitudinal,
            longitudinal_modes(&model.longitudinal().a),
        ) {
            (Ok(b), Ok(s)) => {
                close_modes(&at, b.short_period.modes(), s.short_period.modes());
                close_modes(&at, b.phugoid.modes(), s.phugoid.modes());
            }
            (Err(b), Err(s)) => assert_eq!(b.to_string(), s.to_string(), "{at}"),
            (b, s) => panic!("{at}: batched {b:?} but scalar {s:?}"),
        }
        match (&point.lateral, lateral_modes(&model.lateral().a)) {
            (Ok(b), Ok(s)) => {
                close_modes(
                    &at,
                    &[b.roll_subsidence, b.spiral],
                    &[s.roll_subsidence, s.spiral],
                );
                close_modes(&at, b.dutch_roll.modes(), s.dutch_roll.modes());
            }
            (Err(b), Err(s)) => assert_eq!(b.to_string(), s.to_string(), "{at}"),
            (b, s) => panic!("{at}: batched {b:?} but scalar {s:?}"),
        }
    }
    failed
}

fn grid(speeds: &[f64], altitudes: &[f64], gamma: f64) -> Vec<TrimRequest> {
    altitudes
        .iter()
        .flat_map(|&altitude| {
            speeds.iter().map(move |&speed| TrimRequest {
                speed,
                altitude,
                gamma,
            })
        })
        .collect()
}

#[test]
fn a_sweep_with_points_that_do_not_trim_equals_the_scalar_path_point_by_point() {
    let aircraft = b747();
    // 60 m/s is below stall at every altitude here; 330 m/s at 2 km and
    // 170 m/s at 14 km need more thrust than the engines give; 34 km is
    // beyond the atmosphere model (an invalid request). Odd counts make the
    // last batch partial.
    let speeds = [60.0, 90.0, 140.0, 170.0, 200.0, 236.0, 260.0, 290.0, 330.0];
    let altitudes = [2_000.0, 7_000.0, 12_192.0, 14_000.0, 34_000.0];
    let requests = grid(&speeds, &altitudes, 0.0);
    assert_ne!(requests.len() % LANES, 0);
    for axes in [Axes::Stability, Axes::Body] {
        let failed = check_against_scalar(&aircraft, &requests, axes);
        // The grid must exercise both outcomes, in mixed batches.
        assert!(
            failed >= 10 && failed <= requests.len() - 10,
            "{failed} failed"
        );
    }
}

#[test]
fn climbs_and_descents_equal_the_scalar_path() {
    let aircraft = b747();
    for gamma_deg in [-6.0_f64, -2.0, 3.0, 8.0] {
        let requests = grid(
            &[150.0, 200.0, 250.0],
            &[3_000.0, 9_000.0],
            gamma_deg.to_radians(),
        );
        check_against_scalar(&aircraft, &requests, Axes::Stability);
    }
}

#[test]
fn a_failing_lane_does_not_change_the_others() {
    // The same good condition in lanes 1..LANES, beside a lane that fails
    // three different ways (NaN, stall, beyond the atmosphere) in lane 0.
    let aircraft = b747();
    let params = [aircraft.params(); LANES];
    let limits = file_limits(&aircraft);
    let good = TrimRequest {
        speed: 236.0,
        altitude: 12_192.0,
        gamma: 0.0,
    };
    let alone = trim(&aircraft, &good).expect("the good condition trims");
    for bad in [
        TrimRequest {
            speed: f64::NAN,
            ..good
        },
        TrimRequest {
            speed: 50.0,
            ..good
        },
        TrimRequest {
            altitude: 40_000.0,
            ..good
        },
    ] {
        let mut batch = [good; LANES];
        batch[0] = bad;
        let results = trim_lanes(&params, &limits, &batch);
        assert_eq!(
            results[0].as_ref().unwrap_err().to_string(),
            trim(&aircraft, &bad).unwrap_err().to_string()
        );
        for result in &results[1..] {
            assert_eq!(result.as_ref().expect("good lanes trim"), &alone);
        }
    }
}

#[test]
fn an_empty_or_partial_batch_gives_one_result_per_request() {
    let aircraft = b747();
    assert!(sweep_batch(&aircraft, &[], Axes::Body).is_empty());
    let one = TrimRequest {
        speed: 200.0,
        altitude: 8_000.0,
        gamma: 0.0,
    };
    let results = sweep_batch(&aircraft, &[one], Axes::Body);
    assert_eq!(results.len(), 1);
    assert_eq!(
        results[0].as_ref().unwrap().trim,
        trim(&aircraft, &one).unwrap()
    );
}
