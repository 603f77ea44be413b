//! A trajectory against the range the NESC simulators span.

use super::columns::ANGLE_COLUMNS;
use super::margins::{margin, AirEffect};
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

/// Every column of `candidate` that has a margin, at every time at which at
/// least one reference has a row, against the references' range there;
/// `air(t)` is the air effect accumulated by time t.
pub fn check(
    candidate: &Table,
    references: &[Table],
    air: impl Fn(f64) -> AirEffect,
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
    for t in candidate.times() {
        let rows: Vec<(&Table, &[f64])> = references
            .iter()
            .filter_map(|table| table.row_at(t).map(|row| (table, row)))
            .collect();
        if rows.is_empty() {
            continue;
        }
        let Some(own) = candidate.row_at(t) else {
            continue;
        };
        let effect = air(t);
        for result in &mut results {
            let value = own[candidate.column(&result.name).unwrap_or_default()];
            let mut published: Vec<f64> = rows
                .iter()
                .filter_map(|(table, row)| table.column(&result.name).map(|i| row[i]))
                .filter(|v| v.is_finite())
                .collect();
            if published.is_empty() {
                continue;
            }
            if ANGLE_COLUMNS.contains(&result.name.as_str()) {
                for angle in &mut published {
                    *angle = value + (*angle - value + 180.0).rem_euclid(360.0) - 180.0;
                }
            }
            let Some(margin) = margin(&result.name, &published, &effect) else {
                continue;
            };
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
