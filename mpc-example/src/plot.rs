//! The closed-loop response as a PNG (plotters, the CLI's embedded DejaVu
//! Sans, `cli/assets/`) and as CSV.

use std::fmt::Write as _;
use std::path::Path;

use plotters::prelude::*;

use crate::closed_loop::Sample;

static FONT: &[u8] = include_bytes!("../../cli/assets/DejaVuSans.ttf");

/// The CSV text: one row per control period.
pub fn csv(samples: &[Sample]) -> String {
    let mut text = String::from("t_s,theta_deg,theta_ref_deg,q_deg_s,speed_m_s,altitude_m,elevator_deg,throttle,iterations,converged\n");
    for s in samples {
        // Writing to a String cannot fail.
        let _ = writeln!(
            text,
            "{},{},{},{},{},{},{},{},{},{}",
            s.t_s,
            s.theta_rad.to_degrees(),
            s.theta_ref_rad.to_degrees(),
            s.q_rad_s.to_degrees(),
            s.speed_m_s,
            s.altitude_m,
            s.elevator_rad.to_degrees(),
            s.throttle,
            s.iterations,
            s.converged
        );
    }
    text
}

type Series = (&'static str, RGBColor, fn(&Sample) -> f64);

const PANELS: [(&str, &[Series]); 3] = [
    (
        "pitch attitude (deg)",
        &[
            ("θ", BLUE, |s| s.theta_rad.to_degrees()),
            ("θ command", RED, |s| s.theta_ref_rad.to_degrees()),
        ],
    ),
    (
        "elevator (deg)",
        &[("δe", BLUE, |s| s.elevator_rad.to_degrees())],
    ),
    ("throttle (–)", &[("δT", BLUE, |s| s.throttle)]),
];

/// Writes the PNG: θ and its command, elevator and throttle against time.
pub fn png(samples: &[Sample], path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    plotters::style::register_font("sans-serif", FontStyle::Normal, FONT)
        .map_err(|_| "the embedded font does not parse")?;
    let root = BitMapBackend::new(path, (900, 750)).into_drawing_area();
    root.fill(&WHITE)?;
    let t_end = samples.last().map_or(1.0, |s| s.t_s);
    for (area, (title, series)) in root.split_evenly((3, 1)).iter().zip(PANELS) {
        let values = || {
            samples
                .iter()
                .flat_map(|s| series.iter().map(move |(_, _, f)| f(s)))
        };
        let (low, high) = values().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
        let pad = ((high - low) * 0.1).max(1e-3);
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, (low - pad)..(high + pad))?;
        chart
            .configure_mesh()
            .light_line_style(WHITE)
            .x_desc("t (s)")
            .label_style(("sans-serif", 14))
            .draw()?;
        for &(label, colour, f) in series {
            chart
                .draw_series(LineSeries::new(
                    samples.iter().map(|s| (s.t_s, f(s))),
                    colour.stroke_width(2),
                ))?
                .label(label)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()?;
    }
    root.present()?;
    Ok(())
}
