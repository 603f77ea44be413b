//! The NASA NESC atmospheric check cases (NASA/TM-2015-218675): their column
//! names and units, their reference files, and a trajectory checked against
//! the range their simulators span widened by stated margins
//! (`flightgen simulate --format nesc`, `flightgen check-case`).

mod check;
mod columns;
mod kin;
mod margins;
mod table;
pub mod units;

pub use check::{check, flown_spread, start_spread, ColumnCheck, Flight, Worst};
pub use columns::{row, ANGLE_COLUMNS, COLUMNS};
pub use kin::kin_value;
pub use margins::{margin, margin_of, AirEffect, Effect, Margin, AIR_DATA_RELATIVE, MARGINS};
pub use table::{Table, TIME_MATCH_S};

use crate::simulate::EarthSimulation;

/// A run's samples as a table of [`COLUMNS`].
pub fn table_of(run: &EarthSimulation, file: &str) -> Table {
    let text = csv(run);
    Table::parse(&text, file).unwrap_or_else(|_| unreachable!("our own CSV parses"))
}

/// A run as NESC CSV text: the header of [`COLUMNS`], one row per sample.
pub fn csv(run: &EarthSimulation) -> String {
    let mut text = COLUMNS.join(",");
    text.push('\n');
    for sample in &run.samples {
        let row: Vec<String> = row(sample).iter().map(|v| format!("{v:e}")).collect();
        text.push_str(&row.join(","));
        text.push('\n');
    }
    text
}

/// The air effect at time `t` of a run's [`AirEffect::along`].
pub fn air_effect_at(along: &[(f64, AirEffect)], t: f64) -> AirEffect {
    let k = along.partition_point(|(s, _)| *s <= t + TIME_MATCH_S);
    along[k.saturating_sub(1)].1
}

/// How `run` was flown: with a control law in the loop or not.
pub fn flight_of(run: &EarthSimulation) -> Flight {
    if run.controlled {
        Flight::ClosedLoop
    } else {
        Flight::OpenLoop
    }
}

/// A run checked against the reference tables.
pub fn check_run(run: &EarthSimulation, references: &[Table]) -> Vec<ColumnCheck> {
    let along = AirEffect::along(run);
    check(
        &table_of(run, "run"),
        references,
        |t| air_effect_at(&along, t),
        flight_of(run),
    )
}
