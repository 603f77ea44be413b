//! A trajectory against the range the NESC simulators span.

use super::columns::ANGLE_COLUMNS;
use super::kin::kin_value;
use super::margins::{margin, margin_of, AirEffect, Margin};
use super::table::Table;

/// The worst point of one column.
#[derive(Clone, Debug, PartialEq)]
pub struct Worst {
    /// Time, s.
    pub t: f64,
    /// The candidate's value.
    pub value: f64,
    /// The simulators' range there.
    pub low: f64,
    /// The simulators' range there.
    pub high: f64,
    /// How far outside the range the value is (0 inside), the column's unit.
    pub outside: f64,
    /// The margin there, the column's unit.
    pub margin: f64,
}

impl Worst {
    /// Whether the value lies in the range widened by the margin.
    pub fn passes(&self) -> bool {
        self.outside <= self.margin
    }
}

/// One column's result.
#[derive(Clone, Debug, PartialEq)]
pub struct ColumnCheck {
    /// The column's name.
    pub name: String,
    /// Times at which the candidate and at least one simulator give it.
    pub checked: usize,
    /// The time at which outside/margin is largest (`None` when unchecked).
    pub worst: Option<Worst>,
}

impl ColumnCheck {
    /// Inside the widened range at every checked time.
    pub fn passes(&self) -> bool {
        self.worst.as_ref().map_or(true, Worst::passes)
    }
}

/// The column compared to decide which references start as the candidate
/// does: a trim's bank angle (the NESC F-16 cases' simulators trim wings
/// level, all but one: sim_02 trims with φ = −0.17°).
const START_ATTITUDE: &str = "eulerAngle_deg_Roll";

/// The published values of `name` at time `t`, angles unwrapped to lie
/// within 180° of the candidate's `value`.
fn published_at<'a>(
    references: impl IntoIterator<Item = &'a Table>,
    name: &str,
    t: f64,
    value: f64,
) -> Vec<f64> {
    let mut published: Vec<f64> = references
        .into_iter()
        .filter_map(|table| Some(table.row_at(t)?[table.column(name)?]))
        .filter(|v| v.is_finite())
        .collect();
    if ANGLE_COLUMNS.contains(&name) {
        for angle in &mut published {
            *angle = value + (*angle - value + 180.0).rem_euclid(360.0) - 180.0;
        }
    }
    published
}

/// How far apart the references that start as the candidate does (the same
/// bank angle within its margin, or no bank angle published) are at the
/// first time, in column `name`: their own disagreement about the start,
/// which the motion carries on (a stable mode keeps an initial difference
/// of that size while it decays, a neutral one keeps it). Zero where every
/// simulator starts from the same given state (cases 1–10); in the trimmed
/// F-16 cases, what the trims themselves differ by (their initial inertial
/// rates: sim_04 leaves out part of the transport rate sim_05 includes).
pub fn start_spread(candidate: &Table, references: &[Table], name: &str) -> f64 {
    let Some(t0) = candidate.times().next() else {
        return 0.0;
    };
    let Some(value) = candidate
        .row_at(t0)
        .and_then(|row| Some(row[candidate.column(name)?]))
    else {
        return 0.0;
    };
    let alike: Vec<&Table> = references
        .iter()
        .filter(|r| starts_alike(candidate, r))
        .collect();
    spread(&published_at(alike, name, t0, value))
}

/// Whether `reference` starts as `candidate` does: the same bank angle at
/// the first time within its margin, or no bank angle published.
fn starts_alike(candidate: &Table, reference: &Table) -> bool {
    let Some(t0) = candidate.times().next() else {
        return true;
    };
    let bank_margin = match margin_of(START_ATTITUDE) {
        Some(Margin::Absolute(fixed, _)) => fixed,
        _ => 0.0,
    };
    let own = candidate
        .row_at(t0)
        .and_then(|row| Some(row[candidate.column(START_ATTITUDE)?]));
    match (own, reference.column(START_ATTITUDE)) {
        (Some(bank), Some(i)) => reference
            .row_at(t0)
            .is_some_and(|row| (row[i] - bank).abs() <= bank_margin),
        _ => true,
    }
}

/// How the candidate was flown, which sets what its margins include.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flight {
    /// From its start with given or held controls (cases 1–12).
    OpenLoop,
    /// With a control law in the loop (cases 13.1–13.4, 15, 16). The cases
    /// leave to each simulator how its law is sampled and when a command's
    /// step takes effect, and the law's limits (±5° of pitch command, ±30°
    /// of bank command, the stick's ±1) turn those timings into differences
    /// of the motion as large as the simulators' own: every margin is
    /// widened, at each time, by the references' spread there
    /// ([`flown_spread`]).
    ClosedLoop,
}

/// How far apart, at time `t`, the references are in column `name`: the
/// simulators' own spread in flight, the NESC report's measure of agreement.
/// A reference without the column counts by its [`kin_value`].
pub fn flown_spread(references: &[Table], name: &str, t: f64, value: f64) -> f64 {
    let (direct, kin): (Vec<&Table>, Vec<&Table>) =
        references.iter().partition(|r| r.column(name).is_some());
    let mut values = published_at(direct, name, t, value);
    values.extend(kin.into_iter().filter_map(|r| kin_value(r, name, t)));
    spread(&values)
}

fn spread(values: &[f64]) -> f64 {
    let low = values.iter().copied().fold(f64::INFINITY, f64::min);
    let high = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if values.is_empty() {
        0.0
    } else {
        high - low
    }
}

/// Every column of `candidate` that has a margin, at every time at which at
/// least one reference has a row, against the references' range there;
/// `air(t)` is the air effect accumulated by time t. An absolute margin is
/// widened by the column's [`start_spread`]; every margin of a
/// [`Flight::ClosedLoop`] candidate by the [`flown_spread`] at that time.
pub fn check(
    candidate: &Table,
    references: &[Table],
    air: impl Fn(f64) -> AirEffect,
    flight: Flight,
) -> Vec<ColumnCheck> {
    let mut results: Vec<ColumnCheck> = candidate
        .names
        .iter()
        .filter(|name| *name != "time" && super::margins::margin_of(name).is_some())
        .map(|name| ColumnCheck {
            name: name.clone(),
            checked: 0,
            worst: None,
        })
        .collect();
    let spreads: Vec<f64> = results
        .iter()
        .map(|r| start_spread(candidate, references, &r.name))
        .collect();
    for t in candidate.times() {
        if !references.iter().any(|table| table.row_at(t).is_some()) {
            continue;
        }
        let Some(own) = candidate.row_at(t) else {
            continue;
        };
        let effect = air(t);
        for (result, spread) in results.iter_mut().zip(&spreads) {
            let value = own[candidate.column(&result.name).unwrap_or_default()];
            let published = published_at(references, &result.name, t, value);
            if published.is_empty() {
                continue;
            }
            let Some(mut margin) = margin(&result.name, &published, &effect) else {
                continue;
            };
            if let Some(Margin::Absolute(..)) = margin_of(&result.name) {
                margin += spread;
            }
            if flight == Flight::ClosedLoop {
                margin += flown_spread(references, &result.name, t, value);
            }
            let low = published.iter().copied().fold(f64::INFINITY, f64::min);
            let high = published.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            // A non-finite candidate value is as far outside as can be.
            let outside = if value.is_finite() {
                (low - value).max(value - high).max(0.0)
            } else {
                f64::INFINITY
            };
            result.checked += 1;
            let ratio = |w: &Worst| {
                if w.margin > 0.0 {
                    w.outside / w.margin
                } else {
                    w.outside
                }
            };
            let here = Worst {
                t,
                value,
                low,
                high,
                outside,
                margin,
            };
            if result
                .worst
                .as_ref()
                .map_or(true, |w| ratio(&here) > ratio(w))
            {
                result.worst = Some(here);
            }
        }
    }
    results
}
