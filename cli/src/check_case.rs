//! `flightgen check-case`: a scenario's run (or a candidate CSV) against the
//! range the NESC simulators' CSVs span, column by column.

use std::fmt::Write;

use flightgen::nesc::{self, AirEffect, ColumnCheck, Table};
use flightgen::simulate::{Options, Scenario};

use crate::numbers::significant;
use crate::{CheckCaseArgs, Failure};

/// The table: per column, times checked, the worst excursion outside the
/// simulators' range, the margin there, and the verdict.
fn report(results: &[ColumnCheck], candidate: &str, references: &[Table]) -> String {
    let mut text = format!(
        "{candidate} against {} simulator file(s); outside = distance outside their range, pass when ≤ margin\n",
        references.len()
    );
    let _ = writeln!(
        text,
        "  {:<34} {:>5} {:>9} {:>13} {:>13}  verdict",
        "column", "times", "worst t s", "outside", "margin"
    );
    for result in results {
        let line = match &result.worst {
            None => format!(
                "  {:<34} {:>5} {:>9} {:>13} {:>13}  not published",
                result.name, 0, "", "", ""
            ),
            Some(worst) => format!(
                "  {:<34} {:>5} {:>9} {:>13} {:>13}  {}",
                result.name,
                result.checked,
                significant(worst.t),
                significant(worst.outside),
                significant(worst.margin),
                if worst.passes() { "pass" } else { "FAIL" }
            ),
        };
        let _ = writeln!(text, "{}", line.trim_end());
    }
    text
}

/// Runs `flightgen check-case`.
pub fn run(args: &CheckCaseArgs) -> Result<String, Failure> {
    let scenario =
        Scenario::load(&args.scenario).map_err(|error| Failure::Input(error.to_string()))?;
    let references = Table::read_directory(&args.reference_dir).map_err(|e| {
        Failure::Input(format!(
            "{e}. Fix: name a directory of the simulators' Atmos_NN_sim_MM.csv files"
        ))
    })?;
    let run = crate::earth_run::simulation(&scenario, &Options::default())?;
    let (candidate, label) = match &args.candidate {
        Some(path) => (
            Table::read(path).map_err(|e| {
                Failure::Input(format!(
                    "{e}. Fix: give a CSV with a `time` column and NESC column names"
                ))
            })?,
            path.display().to_string(),
        ),
        None => (nesc::table_of(&run, &scenario.file), scenario.file.clone()),
    };
    // The margins' air-force share comes from the scenario's own run.
    let along = AirEffect::along(&run);
    let results = nesc::check(&candidate, &references, |t| nesc::air_effect_at(&along, t));
    let text = report(&results, &label, &references);
    let failing = results.iter().filter(|c| !c.passes()).count();
    let checked = results.iter().filter(|c| c.checked > 0).count();
    if checked == 0 {
        // The verdict below is the exit status, whatever the write did.
        crate::output::print_stdout(&text);
        return Err(Failure::Analysis(format!(
            "no column of {label} was checked: no NESC column names in common with {}, or no rows at common times (within {} s)",
            args.reference_dir.display(),
            nesc::TIME_MATCH_S
        )));
    }
    if failing > 0 {
        crate::output::print_stdout(&text);
        return Err(Failure::Analysis(format!(
            "{failing} of {checked} columns lie outside the simulators' range plus margin"
        )));
    }
    Ok(text)
}
