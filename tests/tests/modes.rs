//! Flight modes: eigenvalues, labels, frequency and damping, mode shapes; on
//! the Etkin & Reid 747 example, on the closed-form 747 model, and on
//! constructed degenerate cases.

use flightgen::aircraft::shipped;
use flightgen::aircraft::Aircraft;
use flightgen::derivatives::DerivativeTable;
use flightgen::modes::{
    eigenvalues, lateral_modes, longitudinal_modes, AmplitudeTime, Mode, ModeKind, ModePair,
    ModesError,
};
use flightgen_tests::reference::stability_derivatives::{stability_derivatives, TrimPoint};
use nalgebra::{Complex, Matrix4};
use std::f64::consts::{LN_2, PI};

fn etkin_si() -> DerivativeTable {
    DerivativeTable::from_toml_str(shipped::B747_ETKIN_M08_40KFT, "b747-etkin-m08-40kft.toml")
        .unwrap()
}

/// Coefficients c0..c3 of det(sI − A) = s⁴ + c3 s³ + c2 s² + c1 s + c0, by
/// Faddeev–LeVerrier: independent of the Schur decomposition the library uses.
fn characteristic_polynomial(a: &Matrix4<f64>) -> [f64; 4] {
    let mut m = Matrix4::<f64>::zeros();
    let mut coefficients = [0.0; 5];
    coefficients[4] = 1.0;
    for k in 1..=4 {
        m = a * m + Matrix4::identity() * coefficients[5 - k];
        coefficients[4 - k] = -(a * m).trace() / k as f64;
    }
    [
        coefficients[0],
        coefficients[1],
        coefficients[2],
        coefficients[3],
    ]
}

/// Roots of the monic quartic by Durand–Kerner iteration, polished by Newton.
fn quartic_roots(c: [f64; 4]) -> [Complex<f64>; 4] {
    let p = |s: Complex<f64>| (((s + c[3]) * s + c[2]) * s + c[1]) * s + c[0];
    let dp = |s: Complex<f64>| ((s * 4.0 + 3.0 * c[3]) * s + 2.0 * c[2]) * s + c[1];
    let seed = Complex::new(0.4, 0.9);
    let mut roots: [Complex<f64>; 4] = core::array::from_fn(|i| seed.powu(i as u32));
    for _ in 0..500 {
        for i in 0..4 {
            let mut denominator = Complex::new(1.0, 0.0);
            for j in 0..4 {
                if i != j {
                    denominator *= roots[i] - roots[j];
                }
            }
            roots[i] -= p(roots[i]) / denominator;
        }
    }
    roots.map(|mut s| {
        for _ in 0..3 {
            s -= p(s) / dp(s);
        }
        s
    })
}

/// Every eigenvalue of the library matches one root of the characteristic
/// polynomial.
fn assert_matches_characteristic_polynomial(a: &Matrix4<f64>) {
    let roots = quartic_roots(characteristic_polynomial(a));
    for lambda in eigenvalues(a) {
        let nearest = roots
            .iter()
            .map(|r| (r - lambda).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest <= 1e-9 * lambda.norm().max(1e-3),
            "eigenvalue {lambda} has no matching root in {roots:?}"
        );
    }
}

/// A v = λ v, ωn, ζ, period, time to half/double and the normalisation are
/// consistent with λ.
fn assert_mode_properties(a: &Matrix4<f64>, mode: &Mode) {
    let lambda = mode.eigenvalue;
    let v = mode.shape.vector;
    let a_complex = a.map(|x| Complex::new(x, 0.0));
    let residual = (a_complex * v - v * lambda).norm();
    let scale = a.norm().max(1.0);
    assert!(
        residual <= 1e-9 * scale,
        "{:?}: |A v − λ v| = {residual:e}",
        mode.kind
    );
    assert!((mode.natural_frequency - lambda.norm()).abs() <= 1e-15 * lambda.norm().max(1.0));
    assert!((mode.damping_ratio + lambda.re / lambda.norm()).abs() <= 1e-15);
    match mode.period {
        Some(period) => {
            assert!(lambda.im > 0.0);
            assert!((period - 2.0 * PI / lambda.im).abs() <= 1e-12 * period);
            // ωn² = (ζ ωn)² + ωd².
            let damped = 2.0 * PI / period;
            let omega_n = mode.natural_frequency;
            let zeta = mode.damping_ratio;
            assert!(
                (omega_n * omega_n * (1.0 - zeta * zeta) - damped * damped).abs()
                    <= 1e-12 * omega_n * omega_n
            );
        }
        None => {
            assert_eq!(lambda.im, 0.0);
            assert!((mode.damping_ratio.abs() - 1.0).abs() < 1e-15 || lambda.re == 0.0);
        }
    }
    match mode.amplitude_time {
        AmplitudeTime::Half(t) => {
            assert!(lambda.re < 0.0 && (t - LN_2 / -lambda.re).abs() <= 1e-12 * t)
        }
        AmplitudeTime::Double(t) => {
            assert!(lambda.re > 0.0 && (t - LN_2 / lambda.re).abs() <= 1e-12 * t)
        }
        AmplitudeTime::Neutral => assert_eq!(lambda.re, 0.0),
    }
    // Largest component has magnitude 1 and phase 0; none is larger.
    let largest = (0..4)
        .find(|&i| (mode.shape.magnitude[i] - 1.0).abs() < 1e-15)
        .expect("a unit component");
    assert_eq!(mode.shape.phase_deg[largest], 0.0);
    assert!((v[largest] - Complex::new(1.0, 0.0)).norm() < 1e-15);
    for i in 0..4 {
        assert!(mode.shape.magnitude[i] <= 1.0 + 1e-15);
        assert!((mode.shape.magnitude[i] - v[i].norm()).abs() < 1e-15);
        assert!(mode.shape.phase_deg[i] > -180.0 - 1e-12 && mode.shape.phase_deg[i] <= 180.0);
    }
}

fn pair_modes(pair: &ModePair) -> Vec<Mode> {
    pair.modes().to_vec()
}

#[test]
fn etkin_747_longitudinal_modes() {
    let a = etkin_si().longitudinal_model().a;
    assert_matches_characteristic_polynomial(&a);
    let modes = longitudinal_modes(&a).unwrap();
    let short_period = *modes
        .short_period
        .oscillatory()
        .expect("an oscillatory short period");
    let phugoid = *modes.phugoid.oscillatory().expect("an oscillatory phugoid");
    for mode in [short_period, phugoid] {
        assert_mode_properties(&a, &mode);
        println!(
            "{:?}: λ = {:.5} ± {:.5}i, ωn = {:.4} rad/s, ζ = {:.4}, period = {:.2} s, {:?}",
            mode.kind,
            mode.eigenvalue.re,
            mode.eigenvalue.im,
            mode.natural_frequency,
            mode.damping_ratio,
            mode.period.unwrap(),
            mode.amplitude_time
        );
        println!(
            "  shape |·| {:.4?}  phase° {:.1?}",
            mode.shape.magnitude, mode.shape.phase_deg
        );
    }
    assert_eq!(short_period.kind, ModeKind::ShortPeriod);
    assert_eq!(phugoid.kind, ModeKind::Phugoid);
    assert!(
        (0.3..=0.4).contains(&short_period.damping_ratio),
        "ζ_sp = {}",
        short_period.damping_ratio
    );
    let sp_period = short_period.period.unwrap();
    assert!(
        (5.0..=10.0).contains(&sp_period),
        "short-period period {sp_period} s"
    );
    let ph_period = phugoid.period.unwrap();
    assert!(
        (80.0..=100.0).contains(&ph_period),
        "phugoid period {ph_period} s"
    );

    // Etkin & Reid's worked 747 example (3rd ed., sec. 6.2) quotes the roots
    // λ = −0.3717 ± 0.8869i (short period, period 7.08 s) and
    // λ = −0.0033 ± 0.0672i (phugoid, period 93.4 s). These were quoted from
    // the book, not copied from a file in this repository; the tolerances allow
    // for the source's rounding and for its positive Zẇ, which this table keeps.
    let close = |x: f64, y: f64, tolerance: f64| (x - y).abs() <= tolerance;
    assert!(
        close(short_period.eigenvalue.re, -0.3717, 0.005),
        "{}",
        short_period.eigenvalue
    );
    assert!(
        close(short_period.eigenvalue.im, 0.8869, 0.005),
        "{}",
        short_period.eigenvalue
    );
    assert!(close(sp_period, 7.08, 0.05));
    assert!(
        close(phugoid.eigenvalue.re, -0.0033, 0.0003),
        "{}",
        phugoid.eigenvalue
    );
    assert!(
        close(phugoid.eigenvalue.im, 0.0672, 0.0005),
        "{}",
        phugoid.eigenvalue
    );
    assert!(close(ph_period, 93.4, 0.7));

    // The phugoid is mostly speed and pitch attitude; the short period mostly
    // w and q (state units m/s and rad, as the model).
    assert_eq!(phugoid.shape.magnitude[0], 1.0, "phugoid led by Δu");
    assert!(short_period.shape.magnitude[1] > short_period.shape.magnitude[0]);
}

#[test]
fn english_and_si_etkin_tables_give_the_same_longitudinal_roots() {
    let si = etkin_si().longitudinal_model().a;
    let english = DerivativeTable::from_toml_str(shipped::B747_ETKIN_M08_40KFT_ENGLISH, "english")
        .unwrap()
        .longitudinal_model()
        .a;
    let (si, english) = (
        longitudinal_modes(&si).unwrap(),
        longitudinal_modes(&english).unwrap(),
    );
    for (a, b) in [
        (
            si.short_period.oscillatory().unwrap(),
            english.short_period.oscillatory().unwrap(),
        ),
        (
            si.phugoid.oscillatory().unwrap(),
            english.phugoid.oscillatory().unwrap(),
        ),
    ] {
        let relative = (a.eigenvalue - b.eigenvalue).norm() / a.eigenvalue.norm();
        println!(
            "{:?}: SI {} vs English {} (relative {relative:.1e})",
            a.kind, a.eigenvalue, b.eigenvalue
        );
        assert!(relative < 5e-3);
    }
}

#[test]
fn etkin_747_lateral_modes() {
    let a = etkin_si().lateral_model().unwrap().a;
    assert_matches_characteristic_polynomial(&a);
    let modes = lateral_modes(&a).unwrap();
    let dutch_roll = *modes
        .dutch_roll
        .oscillatory()
        .expect("an oscillatory dutch roll");
    for mode in [modes.roll_subsidence, modes.spiral, dutch_roll] {
        assert_mode_properties(&a, &mode);
        println!(
            "{:?}: λ = {:.5} + {:.5}i, ωn = {:.4}, ζ = {:.4}, period = {:?}, {:?}",
            mode.kind,
            mode.eigenvalue.re,
            mode.eigenvalue.im,
            mode.natural_frequency,
            mode.damping_ratio,
            mode.period,
            mode.amplitude_time
        );
        println!(
            "  shape |·| {:.4?}  phase° {:.1?}",
            mode.shape.magnitude, mode.shape.phase_deg
        );
    }
    assert_eq!(modes.roll_subsidence.kind, ModeKind::RollSubsidence);
    assert_eq!(modes.spiral.kind, ModeKind::Spiral);
    assert_eq!(dutch_roll.kind, ModeKind::DutchRoll);
    assert!(modes.roll_subsidence.eigenvalue.norm() > modes.spiral.eigenvalue.norm());

    // Etkin & Reid's worked 747 example (3rd ed., sec. 6.8) quotes the lateral
    // roots λ = −0.5625 (roll), −0.007279 (spiral) and −0.03313 ± 0.9456i
    // (dutch roll, period 6.64 s); quoted from the book, loose tolerances.
    let close = |x: f64, y: f64, tolerance: f64| (x - y).abs() <= tolerance;
    assert!(
        close(modes.roll_subsidence.eigenvalue.re, -0.5625, 0.005),
        "{}",
        modes.roll_subsidence.eigenvalue
    );
    assert!(
        close(modes.spiral.eigenvalue.re, -0.00728, 0.0005),
        "{}",
        modes.spiral.eigenvalue
    );
    assert!(
        close(dutch_roll.eigenvalue.re, -0.0331, 0.002),
        "{}",
        dutch_roll.eigenvalue
    );
    assert!(
        close(dutch_roll.eigenvalue.im, 0.9456, 0.005),
        "{}",
        dutch_roll.eigenvalue
    );
    assert!(close(dutch_roll.period.unwrap(), 6.64, 0.05));
}

#[test]
fn closed_form_747_modes_are_classical() {
    // The coefficient-form 747 linearised in closed form at its default
    // condition (α = 4.6°, level, the elevator and throttle here only matter
    // through the coefficients at the point) has the classical modes too.
    let aircraft = Aircraft::from_toml_str(shipped::B747, "b747.toml").unwrap();
    let c = aircraft.flight_condition;
    let point = TrimPoint {
        speed: c.true_airspeed(),
        alpha: 4.6f64.to_radians(),
        theta: 4.6f64.to_radians(),
        elevator: 0.0,
        throttle: 0.57,
        altitude: c.altitude,
    };
    let table = stability_derivatives(&aircraft.params(), &point);
    let lon_a = table.longitudinal_model().a;
    let lat_a = table.lateral_model().unwrap().a;
    let lon = longitudinal_modes(&lon_a).unwrap();
    let lat = lateral_modes(&lat_a).unwrap();
    for mode in pair_modes(&lon.short_period)
        .into_iter()
        .chain(pair_modes(&lon.phugoid))
        .chain([lat.roll_subsidence, lat.spiral])
        .chain(pair_modes(&lat.dutch_roll))
    {
        let a = if matches!(mode.kind, ModeKind::ShortPeriod | ModeKind::Phugoid) {
            &lon_a
        } else {
            &lat_a
        };
        assert_mode_properties(a, &mode);
        println!(
            "{:?}: λ = {}, ζ = {:.3}, period {:?}",
            mode.kind, mode.eigenvalue, mode.damping_ratio, mode.period
        );
    }
    let sp = lon.short_period.oscillatory().unwrap();
    assert!((0.3..=0.45).contains(&sp.damping_ratio));
    assert!((80.0..=110.0).contains(&lon.phugoid.oscillatory().unwrap().period.unwrap()));
}

/// Block-diagonal matrix with real 2×2 blocks, each either a complex pair
/// σ ± ωi ([[σ, ω], [−ω, σ]]) or two real roots (diagonal).
fn blocks(first: [[f64; 2]; 2], second: [[f64; 2]; 2]) -> Matrix4<f64> {
    let mut a = Matrix4::zeros();
    for (offset, block) in [(0, first), (2, second)] {
        for i in 0..2 {
            for j in 0..2 {
                a[(offset + i, offset + j)] = block[i][j];
            }
        }
    }
    // A similarity transform so that the eigenvectors are not coordinate axes.
    let t = Matrix4::new(
        1.0, 0.2, 0.0, 0.1, 0.0, 1.0, 0.3, 0.0, 0.1, 0.0, 1.0, 0.2, 0.0, 0.4, 0.0, 1.0,
    );
    t * a * t.try_inverse().unwrap()
}

fn pair(sigma: f64, omega: f64) -> [[f64; 2]; 2] {
    [[sigma, omega], [-omega, sigma]]
}

fn reals(a: f64, b: f64) -> [[f64; 2]; 2] {
    [[a, 0.0], [0.0, b]]
}

#[test]
fn a_split_short_period_is_reported_as_two_real_short_period_roots() {
    let a = blocks(reals(-3.0, -1.5), pair(-0.01, 0.07));
    let modes = longitudinal_modes(&a).unwrap();
    match modes.short_period {
        ModePair::Aperiodic([fast, slow]) => {
            assert_eq!(fast.kind, ModeKind::ShortPeriod);
            assert_eq!(slow.kind, ModeKind::ShortPeriod);
            assert!(
                (fast.eigenvalue.re + 3.0).abs() < 1e-12
                    && (slow.eigenvalue.re + 1.5).abs() < 1e-12
            );
            assert_mode_properties(&a, &fast);
            assert_mode_properties(&a, &slow);
            assert_eq!(fast.damping_ratio, 1.0);
        }
        ModePair::Oscillatory(_) => panic!("expected a split short period"),
    }
    assert!(modes.phugoid.oscillatory().is_some());
}

#[test]
fn a_split_phugoid_is_reported_as_two_real_phugoid_roots() {
    // One root unstable: time to double.
    let a = blocks(pair(-0.5, 1.0), reals(0.02, -0.05));
    let modes = longitudinal_modes(&a).unwrap();
    let ModePair::Aperiodic([faster, slower]) = modes.phugoid else {
        panic!("expected a split phugoid")
    };
    assert_eq!(faster.kind, ModeKind::Phugoid);
    assert!((faster.eigenvalue.re + 0.05).abs() < 1e-12);
    assert!(
        matches!(slower.amplitude_time, AmplitudeTime::Double(t) if (t - LN_2 / 0.02).abs() < 1e-9)
    );
    assert_eq!(slower.damping_ratio, -1.0);
    assert_mode_properties(&a, &slower);
}

#[test]
fn four_real_longitudinal_roots_split_by_size() {
    let a = blocks(reals(-4.0, -2.0), reals(-0.1, -0.02));
    let modes = longitudinal_modes(&a).unwrap();
    assert!(matches!(modes.short_period, ModePair::Aperiodic(_)));
    assert!(matches!(modes.phugoid, ModePair::Aperiodic(_)));
    let sp: Vec<f64> = modes
        .short_period
        .modes()
        .iter()
        .map(|m| m.eigenvalue.re)
        .collect();
    assert!((sp[0] + 4.0).abs() < 1e-12 && (sp[1] + 2.0).abs() < 1e-12);
}

#[test]
fn a_complex_pair_between_real_roots_is_ambiguous() {
    let a = blocks(reals(-3.0, -0.01), pair(-0.2, 0.5));
    assert!(matches!(
        longitudinal_modes(&a),
        Err(ModesError::AmbiguousLongitudinal { .. })
    ));
}

/// Static instability splits the short period into two real roots, one
/// divergent, which may straddle the phugoid pair in magnitude (the F-16 at
/// xcg = 0.35, 502 ft/s: about −1.91 and +0.098 around −0.15 ± 0.12i).
#[test]
fn a_divergent_real_root_makes_the_real_roots_the_short_period() {
    let a = blocks(reals(-1.9, 0.1), pair(-0.15, 0.12));
    let modes = longitudinal_modes(&a).unwrap();
    let sp: Vec<f64> = modes
        .short_period
        .modes()
        .iter()
        .map(|m| m.eigenvalue.re)
        .collect();
    assert!(
        (sp[0] + 1.9).abs() < 1e-12 && (sp[1] - 0.1).abs() < 1e-12,
        "{sp:?}"
    );
    let phugoid = modes
        .phugoid
        .oscillatory()
        .expect("the phugoid stays a pair");
    assert!((phugoid.eigenvalue.re + 0.15).abs() < 1e-12);
}

#[test]
fn a_split_dutch_roll_takes_the_middle_real_roots() {
    let a = blocks(reals(-1.2, -0.4), reals(-0.3, -0.005));
    let modes = lateral_modes(&a).unwrap();
    assert!((modes.roll_subsidence.eigenvalue.re + 1.2).abs() < 1e-12);
    assert!((modes.spiral.eigenvalue.re + 0.005).abs() < 1e-12);
    let ModePair::Aperiodic([first, second]) = modes.dutch_roll else {
        panic!("expected a split dutch roll")
    };
    assert_eq!(first.kind, ModeKind::DutchRoll);
    assert!(
        (first.eigenvalue.re + 0.4).abs() < 1e-12 && (second.eigenvalue.re + 0.3).abs() < 1e-12
    );
}

#[test]
fn coupled_roll_and_spiral_is_an_error() {
    let a = blocks(pair(-0.05, 1.0), pair(-0.2, 0.1));
    let error = lateral_modes(&a).unwrap_err();
    assert!(matches!(error, ModesError::CoupledRollSpiral { .. }));
    assert!(error.to_string().contains("roll and spiral"));
}

#[test]
fn a_neutral_spiral_has_no_time_to_half() {
    // A zero root (the spiral of a model with Lr = Nr·Lv/Nv, neutrally stable).
    let a = blocks(pair(-0.03, 0.9), reals(-0.6, 0.0));
    let modes = lateral_modes(&a).unwrap();
    assert_eq!(
        modes.spiral.eigenvalue,
        Complex::new(modes.spiral.eigenvalue.re, 0.0)
    );
    assert!(modes.spiral.eigenvalue.re.abs() < 1e-12);
}

#[test]
fn non_finite_matrices_are_rejected() {
    let mut a = Matrix4::identity();
    a[(1, 2)] = f64::NAN;
    assert_eq!(longitudinal_modes(&a).unwrap_err(), ModesError::NotFinite);
    assert_eq!(lateral_modes(&a).unwrap_err(), ModesError::NotFinite);
}
