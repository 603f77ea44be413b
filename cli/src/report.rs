//! Each subcommand's output, as a table for people or JSON for programs.

use std::fmt::Write;

use flightgen::derivatives::StateSpace;
use flightgen::layout::{CONTROL_NAMES, STATE_NAMES};
use flightgen::linearize::Axes;
use flightgen::modes::{
    lateral_modes, longitudinal_modes, AmplitudeTime, Mode, ModeKind, LATERAL_STATE_NAMES,
    LONGITUDINAL_STATE_NAMES,
};
use serde_json::{json, Value};

use crate::analysis::{coefficient_aircraft, linearized, subsystems, trimmed};
use crate::{AxesArg, ConditionArgs, Failure};

fn json_text(value: &Value) -> String {
    format!("{value:#}\n")
}

/// `flightgen trim`.
pub fn trim(args: &ConditionArgs) -> Result<String, Failure> {
    let aircraft = coefficient_aircraft(args)?;
    let t = trimmed(&aircraft, args)?;
    if args.json {
        return Ok(json_text(&json!({
            "aircraft": aircraft.name,
            "speed_m_s": t.request.speed,
            "altitude_m": t.request.altitude,
            "gamma_rad": t.request.gamma,
            "alpha_rad": t.alpha,
            "theta_rad": t.theta,
            "elevator_rad": t.elevator,
            "throttle": t.throttle,
            "residual": t.residual,
            "iterations": t.iterations,
        })));
    }
    let mut text = format!("Trim of {} ({})\n", aircraft.name, args.aircraft.display());
    let rows = [
        ("airspeed V", format!("{:.3} m/s", t.request.speed)),
        ("altitude h", format!("{:.1} m", t.request.altitude)),
        (
            "flight path γ",
            format!("{:.3}°", t.request.gamma.to_degrees()),
        ),
        ("angle of attack α", format!("{:.4}°", t.alpha.to_degrees())),
        ("pitch θ", format!("{:.4}°", t.theta.to_degrees())),
        ("elevator δe", format!("{:.4}°", t.elevator.to_degrees())),
        ("throttle δT", format!("{:.4}", t.throttle)),
        ("residual", format!("{:.2e}", t.residual)),
        ("iterations", t.iterations.to_string()),
    ];
    for (name, value) in rows {
        let _ = writeln!(text, "  {name:<20} {value}");
    }
    Ok(text)
}

fn matrix_rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Vec<Vec<f64>> {
    (0..R)
        .map(|i| (0..C).map(|j| m[(i, j)]).collect())
        .collect()
}

fn matrix_table<const R: usize, const C: usize>(
    title: &str,
    m: &nalgebra::SMatrix<f64, R, C>,
    rows: &[&str],
    cols: &[&str],
) -> String {
    let mut text = format!("{title}\n{:>8}", "");
    for col in cols {
        let _ = write!(text, "{col:>12}");
    }
    text.push('\n');
    for (i, row) in rows.iter().enumerate() {
        let _ = write!(text, "{:>8}", format!("{row}dot"));
        for j in 0..C {
            let _ = write!(text, "{:>12.4e}", m[(i, j)]);
        }
        text.push('\n');
    }
    text
}

/// `flightgen linearize`.
pub fn linearize(args: &ConditionArgs, axes: AxesArg) -> Result<String, Failure> {
    let aircraft = coefficient_aircraft(args)?;
    let axes = match axes {
        AxesArg::Body => Axes::Body,
        AxesArg::Stability => Axes::Stability,
    };
    let (_, model) = linearized(&aircraft, args, axes)?;
    let axes_name = match axes {
        Axes::Body => "body",
        Axes::Stability => "stability",
    };
    if args.json {
        return Ok(json_text(&json!({
            "aircraft": aircraft.name,
            "axes": axes_name,
            "states": STATE_NAMES,
            "inputs": CONTROL_NAMES,
            "A": matrix_rows(&model.a),
            "B": matrix_rows(&model.b),
        })));
    }
    Ok(format!(
        "Linear model of {} at trim, {axes_name} axes (SI units, rad)\n\n{}\n{}",
        aircraft.name,
        matrix_table("A = ∂ẋ/∂x", &model.a, &STATE_NAMES, &STATE_NAMES),
        matrix_table("B = ∂ẋ/∂u", &model.b, &STATE_NAMES, &CONTROL_NAMES),
    ))
}

pub(crate) fn mode_name(kind: ModeKind) -> &'static str {
    match kind {
        ModeKind::ShortPeriod => "short_period",
        ModeKind::Phugoid => "phugoid",
        ModeKind::RollSubsidence => "roll",
        ModeKind::Spiral => "spiral",
        ModeKind::DutchRoll => "dutch_roll",
    }
}

pub(crate) fn all_modes(
    longitudinal: &StateSpace,
    lateral: Option<&StateSpace>,
) -> Result<Vec<(Mode, [&'static str; 4])>, Failure> {
    let analysis = |e: flightgen::modes::ModesError| Failure::Analysis(e.to_string());
    let long = longitudinal_modes(&longitudinal.a).map_err(analysis)?;
    let mut modes: Vec<(Mode, [&str; 4])> = long
        .short_period
        .modes()
        .iter()
        .chain(long.phugoid.modes())
        .map(|m| (*m, LONGITUDINAL_STATE_NAMES))
        .collect();
    if let Some(lateral) = lateral {
        let lat = lateral_modes(&lateral.a).map_err(analysis)?;
        modes.extend(
            [lat.roll_subsidence, lat.spiral]
                .iter()
                .chain(lat.dutch_roll.modes())
                .map(|m| (*m, LATERAL_STATE_NAMES)),
        );
    }
    Ok(modes)
}

/// `flightgen modes`.
pub fn modes(args: &ConditionArgs) -> Result<String, Failure> {
    let (longitudinal, lateral) = subsystems(args)?;
    let modes = all_modes(&longitudinal, lateral.as_ref())?;
    if args.json {
        let list: Vec<Value> = modes
            .iter()
            .map(|(m, states)| {
                let (half, double) = match m.amplitude_time {
                    AmplitudeTime::Half(t) => (Some(t), None),
                    AmplitudeTime::Double(t) => (None, Some(t)),
                    AmplitudeTime::Neutral => (None, None),
                };
                json!({
                    "name": mode_name(m.kind),
                    "re": m.eigenvalue.re,
                    "im": m.eigenvalue.im.abs(),
                    "wn": m.natural_frequency,
                    "zeta": m.damping_ratio,
                    "period": m.period,
                    "time_to_half": half,
                    "time_to_double": double,
                    "shape": {
                        "states": states,
                        "magnitude": m.shape.magnitude,
                        "phase_deg": m.shape.phase_deg,
                    },
                })
            })
            .collect();
        return Ok(json_text(&json!({ "modes": list })));
    }
    let mut text = format!("Modes of {}\n", args.aircraft.display());
    let _ = writeln!(
        text,
        "  {:<13} {:>24} {:>10} {:>8} {:>9} {:>16}",
        "mode", "eigenvalue (1/s)", "ωn (rad/s)", "ζ", "period (s)", "t½ or t2 (s)"
    );
    for (m, _) in &modes {
        let eigenvalue = format!("{:.5} {:+.5}i", m.eigenvalue.re, m.eigenvalue.im.abs());
        let period = m.period.map_or("–".to_string(), |p| format!("{p:.2}"));
        let amplitude = match m.amplitude_time {
            AmplitudeTime::Half(t) => format!("half in {t:.2}"),
            AmplitudeTime::Double(t) => format!("double in {t:.2}"),
            AmplitudeTime::Neutral => "neutral".to_string(),
        };
        let _ = writeln!(
            text,
            "  {:<13} {:>24} {:>10.5} {:>8.4} {:>9} {:>16}",
            mode_name(m.kind),
            eigenvalue,
            m.natural_frequency,
            m.damping_ratio,
            period,
            amplitude
        );
    }
    Ok(text)
}
