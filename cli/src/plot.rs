//! PNG plots with plotters: a grid of panels, each a few named lines against
//! a shared x axis. Text uses DejaVu Sans, embedded in the binary
//! (`cli/assets/`, license alongside), so no system fonts are needed.

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const FONT_NAME: &str = "sans-serif";

fn register_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // The font is compiled in and known good; failure would be a build bug.
        plotters::style::register_font(FONT_NAME, FontStyle::Normal, FONT)
            .unwrap_or_else(|_| panic!("the embedded DejaVu Sans font does not parse"));
    });
}

/// Line colours, distinguishable and printable.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// How a line is drawn.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    Solid,
    Dashed,
    /// Markers only (no line), for scattered points.
    Points,
}

/// One line of a panel.
pub struct Line {
    pub label: String,
    pub colour: RGBColor,
    pub stroke: Stroke,
    pub points: Vec<(f64, f64)>,
}

/// One panel: a title, axis labels and its lines.
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub lines: Vec<Line>,
}

/// A range that shows every finite point, padded by 5%, never empty.
fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        low = low.min(v);
        high = high.max(v);
    }
    if !low.is_finite() {
        return (-1.0, 1.0);
    }
    let span = high - low;
    // A flat line (a state that does not move) gets a visible band around it.
    let pad = if span <= 1e-9 * low.abs().max(high.abs()).max(1e-12) {
        0.5 * low.abs().max(1e-3)
    } else {
        0.05 * span
    };
    (low - pad, high + pad)
}

fn draw_panel(area: &DrawingArea<BitMapBackend<'_>, Shift>, panel: &Panel) -> Result<(), String> {
    let error = |e: &dyn std::fmt::Display| e.to_string();
    let points = || panel.lines.iter().flat_map(|l| l.points.iter());
    let x = padded_range(points().map(|p| p.0));
    let x = if panel.lines.iter().all(|l| l.stroke != Stroke::Points) {
        // Time axes start and end on the data.
        let (low, high) = (
            points().map(|p| p.0).fold(f64::INFINITY, f64::min),
            points().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max),
        );
        if low.is_finite() && high > low {
            (low, high)
        } else {
            x
        }
    } else {
        x
    };
    let y = padded_range(points().map(|p| p.1));
    let labelled = panel.lines.iter().filter(|l| !l.label.is_empty()).count();
    // Room above the data for the legend, so it hides nothing.
    let y = if labelled > 0 {
        (y.0, y.1 + (y.1 - y.0) * 0.12 * labelled as f64)
    } else {
        y
    };
    let y_span = y.1 - y.0;
    let x_span = x.1 - x.0;
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FONT_NAME, 20))
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(|e| error(&e))?;
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .label_style((FONT_NAME, 14))
        .axis_desc_style((FONT_NAME, 15))
        .max_light_lines(0)
        .bold_line_style(RGBColor(225, 225, 225))
        .x_labels(8)
        .y_labels(6)
        .y_label_formatter(&|v| format_tick(*v, y_span))
        .x_label_formatter(&|v| format_tick(*v, x_span))
        .draw()
        .map_err(|e| error(&e))?;
    for line in &panel.lines {
        let colour = line.colour;
        let style = colour.stroke_width(2);
        // Non-finite points are gaps: each finite run is its own stroke.
        let runs: Vec<Vec<(f64, f64)>> = line
            .points
            .split(|(a, b)| !(a.is_finite() && b.is_finite()))
            .filter(|run| !run.is_empty())
            .map(<[(f64, f64)]>::to_vec)
            .collect();
        for (k, run) in runs.into_iter().enumerate() {
            let series = match line.stroke {
                Stroke::Solid => chart
                    .draw_series(LineSeries::new(run, style))
                    .map_err(|e| error(&e))?,
                Stroke::Dashed => chart
                    .draw_series(DashedLineSeries::new(run, 8, 5, style))
                    .map_err(|e| error(&e))?,
                Stroke::Points => chart
                    .draw_series(run.into_iter().map(|p| Circle::new(p, 3, colour.filled())))
                    .map_err(|e| error(&e))?,
            };
            if k == 0 && !line.label.is_empty() {
                let stroke = line.stroke;
                series
                    .label(&line.label)
                    .legend(move |(x, y)| match stroke {
                        Stroke::Points => Circle::new((x + 10, y), 3, colour.filled()).into_dyn(),
                        _ => PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                            .into_dyn(),
                    });
            }
        }
    }
    if labelled > 0 {
        chart
            .configure_series_labels()
            .label_font((FONT_NAME, 14))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(190, 190, 190))
            // Scatter plots (pole maps) crowd the right, near the imaginary axis.
            .position(if panel.lines.iter().all(|l| l.stroke == Stroke::Points) {
                SeriesLabelPosition::UpperLeft
            } else {
                SeriesLabelPosition::UpperRight
            })
            .draw()
            .map_err(|e| error(&e))?;
    }
    Ok(())
}

/// Tick labels: short, no floating-point noise (a tick within 1e-9 of the
/// axis span from zero is zero).
fn format_tick(value: f64, span: f64) -> String {
    let value = if value.abs() <= 1e-9 * span {
        0.0
    } else {
        value
    };
    let magnitude = value.abs();
    if magnitude != 0.0 && !(1e-3..1e5).contains(&magnitude) {
        format!("{value:.1e}")
    } else {
        let text = format!("{value:.4}");
        let text = text.trim_end_matches('0').trim_end_matches('.');
        if text == "-0" {
            "0".to_owned()
        } else {
            text.to_owned()
        }
    }
}

/// Draws `panels` in a grid of `columns` columns under `title`, into a PNG
/// at `path`. A panel may span the whole last row (`wide_last`).
pub fn draw_grid(
    path: &Path,
    title: &str,
    panels: &[Panel],
    columns: usize,
    panel_size: (u32, u32),
    wide_last: bool,
) -> Result<(), String> {
    register_font();
    let error = |e: &dyn std::fmt::Display| e.to_string();
    let grid_panels = if wide_last {
        panels.len() - 1
    } else {
        panels.len()
    };
    let rows = grid_panels.div_ceil(columns) + usize::from(wide_last);
    let header = 44;
    let size = (
        panel_size.0 * columns as u32,
        panel_size.1 * rows as u32 + header,
    );
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| error(&e))?;
    let (top, body) = root.split_vertically(header);
    top.titled(title, (FONT_NAME, 24)).map_err(|e| error(&e))?;
    let row_areas = body.split_evenly((rows, 1));
    for (i, panel) in panels.iter().enumerate().take(grid_panels) {
        let row = &row_areas[i / columns];
        let cells = row.split_evenly((1, columns));
        draw_panel(&cells[i % columns], panel)?;
    }
    if wide_last {
        draw_panel(&row_areas[rows - 1], &panels[panels.len() - 1])?;
    }
    root.present().map_err(|e| error(&e))?;
    Ok(())
}
