//! `flightgen sweep`: trim, linearize (stability axes) and find the modes at
//! every point of a speed × altitude grid, in parallel.

use std::fmt::Write;
use std::io::IsTerminal;
use std::path::Path;

use flightgen::aircraft::Aircraft;
use flightgen::linearize::{linearize, Axes};
use flightgen::modes::AmplitudeTime;
use flightgen::trim::{trim, TrimRequest};
use rayon::prelude::*;
use serde_json::{json, Value};

use crate::output::{write_atomically, write_png_atomically};
use crate::plot::{draw_grid, Line, Panel, Stroke, PALETTE};
use crate::report::{all_modes, mode_name};
use crate::{Failure, SweepArgs};

/// Most points along one axis of the grid.
pub const MAX_POINTS_PER_AXIS: usize = 10_000;
/// Most points in the grid.
pub const MAX_GRID_POINTS: usize = 1_000_000;

/// `A:B:N`: N evenly spaced values from A to B inclusive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub first: f64,
    pub last: f64,
    pub count: usize,
}

impl Range {
    pub fn values(&self) -> Vec<f64> {
        if self.count == 1 {
            return vec![self.first];
        }
        (0..self.count)
            .map(|i| {
                if i + 1 == self.count {
                    self.last
                } else {
                    self.first + (self.last - self.first) * i as f64 / (self.count - 1) as f64
                }
            })
            .collect()
    }
}

/// Parses `A:B:N` for clap; the message says what is wrong and the form.
pub fn parse_range(text: &str) -> Result<Range, String> {
    let form = "write FIRST:LAST:COUNT, e.g. 150:250:11 for 11 values from 150 to 250";
    let parts: Vec<&str> = text.split(':').collect();
    let [first, last, count] = parts[..] else {
        return Err(format!("`{text}` is not a range; {form}"));
    };
    let number = |part: &str, what: &str| {
        part.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("{what} `{part}` in `{text}` is not a finite number; {form}"))
    };
    let (first, last) = (number(first, "FIRST")?, number(last, "LAST")?);
    let count: usize = count
        .trim()
        .parse()
        .map_err(|_| format!("COUNT `{count}` in `{text}` is not a whole number; {form}"))?;
    if count == 0 || count > MAX_POINTS_PER_AXIS {
        return Err(format!(
            "COUNT in `{text}` must be from 1 to {MAX_POINTS_PER_AXIS}; {form}"
        ));
    }
    if last < first {
        return Err(format!("LAST is below FIRST in `{text}`; {form}"));
    }
    if count == 1 && last != first {
        return Err(format!(
            "COUNT 1 gives one value, but FIRST and LAST differ in `{text}`; write {first}:{first}:1, or a COUNT of 2 or more"
        ));
    }
    Ok(Range { first, last, count })
}

/// One mode at one point, or a point without modes (and why).
#[derive(Clone, Debug)]
pub struct Row {
    pub speed: f64,
    pub altitude: f64,
    pub mode: Option<&'static str>,
    pub re: f64,
    pub im: f64,
    pub wn: f64,
    pub zeta: f64,
    pub period: Option<f64>,
    pub time_to_half: Option<f64>,
    pub time_to_double: Option<f64>,
    /// `ok`, `no_trim` or `no_modes`.
    pub status: &'static str,
    pub reason: String,
}

fn point(aircraft: &Aircraft, speed: f64, altitude: f64, gamma: f64) -> Vec<Row> {
    let failed = |status, reason: String| {
        vec![Row {
            speed,
            altitude,
            mode: None,
            re: f64::NAN,
            im: f64::NAN,
            wn: f64::NAN,
            zeta: f64::NAN,
            period: None,
            time_to_half: None,
            time_to_double: None,
            status,
            reason,
        }]
    };
    let request = TrimRequest {
        speed,
        altitude,
        gamma,
    };
    let point = match trim(aircraft, &request) {
        Ok(point) => point,
        Err(error) => return failed("no_trim", error.to_string()),
    };
    let model = linearize(aircraft, &point, Axes::Stability);
    let modes = match all_modes(&model.longitudinal(), Some(&model.lateral())) {
        Ok(modes) => modes,
        Err(Failure::Analysis(reason) | Failure::Input(reason)) => {
            return failed("no_modes", reason)
        }
    };
    modes
        .iter()
        .map(|(m, _)| {
            let (half, double) = match m.amplitude_time {
                AmplitudeTime::Half(t) => (Some(t), None),
                AmplitudeTime::Double(t) => (None, Some(t)),
                AmplitudeTime::Neutral => (None, None),
            };
            Row {
                speed,
                altitude,
                mode: Some(mode_name(m.kind)),
                re: m.eigenvalue.re,
                im: m.eigenvalue.im.abs(),
                wn: m.natural_frequency,
                zeta: m.damping_ratio,
                period: m.period,
                time_to_half: half,
                time_to_double: double,
                status: "ok",
                reason: String::new(),
            }
        })
        .collect()
}

/// A CSV field, quoted when it holds a comma, quote or line break.
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}

fn optional(value: Option<f64>) -> String {
    value.map_or(String::new(), |v| format!("{v}"))
}

fn finite_or_empty(value: f64) -> String {
    if value.is_finite() {
        format!("{value}")
    } else {
        String::new()
    }
}

/// The CSV header of a sweep.
pub const CSV_HEADER: &str =
    "speed,altitude,mode,re,im,wn,zeta,period,time_to_half,time_to_double,status,reason";

pub fn csv(rows: &[Row]) -> String {
    let mut text = format!("{CSV_HEADER}\n");
    for r in rows {
        let _ = writeln!(
            text,
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            r.speed,
            r.altitude,
            r.mode.unwrap_or(""),
            finite_or_empty(r.re),
            finite_or_empty(r.im),
            finite_or_empty(r.wn),
            finite_or_empty(r.zeta),
            optional(r.period),
            optional(r.time_to_half),
            optional(r.time_to_double),
            r.status,
            field(&r.reason)
        );
    }
    text
}

fn json_number(value: f64) -> Value {
    if value.is_finite() {
        json!(value)
    } else {
        Value::Null
    }
}

/// Runs `flightgen sweep`.
pub fn run(args: &SweepArgs) -> Result<String, Failure> {
    if let Some(plot) = &args.plot {
        if plot.extension().and_then(|e| e.to_str()) != Some("png") {
            return Err(Failure::Input(format!(
                "--plot {} must name a .png file",
                plot.display()
            )));
        }
    }
    if args.speed.first <= 0.0 {
        return Err(Failure::Input(format!(
            "--speed starts at {} m/s; airspeeds must be positive",
            args.speed.first
        )));
    }
    let points = args.speed.count * args.altitude.count;
    if points > MAX_GRID_POINTS {
        return Err(Failure::Input(format!(
            "the grid has {points} points, more than the {MAX_GRID_POINTS} allowed; use fewer"
        )));
    }
    let aircraft = match flightgen::aircraft::ModelFile::load(&args.aircraft) {
        Ok(flightgen::aircraft::ModelFile::Coefficients(aircraft)) => aircraft,
        Ok(flightgen::aircraft::ModelFile::Derivatives(_)) => {
            return Err(Failure::Input(format!(
                "{} is a derivative table, valid only at its own flight condition; a sweep needs a coefficient-form aircraft (kind = \"coefficients\")",
                args.aircraft.display()
            )))
        }
        Err(error) => return Err(Failure::Input(error.to_string())),
    };
    let gamma = args
        .gamma
        .map_or(aircraft.flight_condition.gamma, f64::to_radians);
    let grid: Vec<(f64, f64)> = args
        .altitude
        .values()
        .into_iter()
        .flat_map(|h| args.speed.values().into_iter().map(move |v| (v, h)))
        .collect();

    let progress = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(grid.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let rows: Vec<Row> = grid
        .par_iter()
        .map(|&(speed, altitude)| {
            let rows = point(&aircraft, speed, altitude, gamma);
            progress.inc(1);
            rows
        })
        .collect::<Vec<_>>()
        .into_iter()
        .flatten()
        .collect();
    progress.finish_and_clear();

    let trimmed = rows.iter().filter(|r| r.status == "ok").count();
    if trimmed == 0 {
        let first = rows.first().map(|r| r.reason.as_str()).unwrap_or("");
        return Err(Failure::Analysis(format!(
            "no point of the grid trimmed (first reason: {first})"
        )));
    }
    if let Some(path) = &args.csv {
        write_atomically(path, csv(&rows).as_bytes())?;
    }
    if let Some(path) = &args.plot {
        write_png_atomically(path, |temporary| {
            plot(temporary, &aircraft.name, gamma, args, &rows)
        })?;
    }
    if args.json {
        let list: Vec<Value> = rows
            .iter()
            .map(|r| {
                json!({
                    "speed": r.speed, "altitude": r.altitude, "mode": r.mode,
                    "re": json_number(r.re), "im": json_number(r.im),
                    "wn": json_number(r.wn), "zeta": json_number(r.zeta),
                    "period": r.period, "time_to_half": r.time_to_half,
                    "time_to_double": r.time_to_double,
                    "status": r.status, "reason": r.reason,
                })
            })
            .collect();
        return Ok(format!(
            "{:#}\n",
            json!({"aircraft": aircraft.name, "gamma_rad": gamma, "points": grid.len(), "rows": list})
        ));
    }
    let mut text = format!(
        "Sweep of {} ({}): {} points, {} trimmed\n",
        aircraft.name,
        args.aircraft.display(),
        grid.len(),
        grid.len() - rows.iter().filter(|r| r.status != "ok").count()
    );
    let _ = writeln!(
        text,
        "  {:>9} {:>9} {:<13} {:>10} {:>8} {:>9}  status",
        "V (m/s)", "h (m)", "mode", "ωn (rad/s)", "ζ", "period (s)"
    );
    for r in &rows {
        let _ = writeln!(
            text,
            "  {:>9.2} {:>9.1} {:<13} {:>10.5} {:>8.4} {:>9}  {}{}",
            r.speed,
            r.altitude,
            r.mode.unwrap_or("–"),
            r.wn,
            r.zeta,
            r.period.map_or("–".to_owned(), |p| format!("{p:.2}")),
            r.status,
            if r.reason.is_empty() {
                String::new()
            } else {
                format!(": {}", r.reason)
            }
        );
    }
    for (what, path) in [("CSV", &args.csv), ("plot", &args.plot)] {
        if let Some(path) = path {
            let _ = writeln!(text, "  {what}: {}", path.display());
        }
    }
    Ok(text)
}

const MODES: [(&str, &str); 5] = [
    ("short_period", "short period"),
    ("phugoid", "phugoid"),
    ("roll", "roll"),
    ("spiral", "spiral"),
    ("dutch_roll", "dutch roll"),
];

/// ωn and ζ of each mode against speed, one line per altitude, and the pole
/// map of every point.
fn plot(path: &Path, name: &str, gamma: f64, args: &SweepArgs, rows: &[Row]) -> Result<(), String> {
    let altitudes = args.altitude.values();
    let mut panels = Vec::new();
    type Quantity = (&'static str, &'static str, fn(&Row) -> f64);
    // Oscillatory modes: ωn and ζ. Real modes (ζ = ±1 says nothing): the
    // signed eigenvalue (stability at a glance) and the time constant.
    let oscillatory: [Quantity; 2] = [
        ("natural frequency", "ωn (rad/s)", |r| r.wn),
        ("damping ratio", "ζ", |r| r.zeta),
    ];
    let real: [Quantity; 2] = [
        ("eigenvalue", "λ (1/s)", |r| r.re),
        ("time constant", "1/|λ| (s)", |r| 1.0 / r.re.abs()),
    ];
    for (key, title) in MODES {
        let quantities = if matches!(key, "roll" | "spiral") {
            real
        } else {
            oscillatory
        };
        for (quantity, label, value) in quantities {
            let first = panels.is_empty();
            let lines = altitudes
                .iter()
                .enumerate()
                .map(|(i, &h)| Line {
                    // One legend, in the first panel, for the whole figure.
                    label: if first {
                        format!("h = {h:.0} m")
                    } else {
                        String::new()
                    },
                    colour: PALETTE[i % PALETTE.len()],
                    stroke: if args.speed.count == 1 {
                        Stroke::Points
                    } else {
                        Stroke::Solid
                    },
                    // A point without this mode is a gap in the line.
                    points: args
                        .speed
                        .values()
                        .iter()
                        .map(|&v| {
                            let found = rows
                                .iter()
                                .find(|r| r.speed == v && r.altitude == h && r.mode == Some(key));
                            (v, found.map_or(f64::NAN, value))
                        })
                        .collect(),
                })
                .collect();
            panels.push(Panel {
                title: format!("{title}: {quantity}"),
                x_label: "true airspeed V (m/s)".to_owned(),
                y_label: label.to_owned(),
                lines,
            });
        }
    }
    let pole_map = |keys: &[&str], title: &str| {
        let lines = MODES
            .iter()
            .enumerate()
            .filter(|(_, (key, _))| keys.contains(key))
            .map(|(i, (key, title))| Line {
                label: title.to_string(),
                colour: PALETTE[i % PALETTE.len()],
                stroke: Stroke::Points,
                points: rows
                    .iter()
                    .filter(|r| r.mode == Some(key))
                    .flat_map(|r| {
                        if r.im > 0.0 {
                            vec![(r.re, r.im), (r.re, -r.im)]
                        } else {
                            vec![(r.re, 0.0)]
                        }
                    })
                    .collect(),
            })
            .collect();
        Panel {
            title: title.to_owned(),
            x_label: "real part (1/s)".to_owned(),
            y_label: "imaginary part (rad/s)".to_owned(),
            lines,
        }
    };
    panels.push(pole_map(
        &["short_period", "phugoid", "roll", "spiral", "dutch_roll"],
        "Pole map, every grid point",
    ));
    panels.push(pole_map(
        &["phugoid", "spiral"],
        "Pole map near the origin: phugoid, spiral",
    ));
    draw_grid(
        path,
        &format!(
            "{name}: modes over the flight envelope (γ = {:.1}°)",
            gamma.to_degrees()
        ),
        &panels,
        2,
        (620, 270),
        false,
    )
}
