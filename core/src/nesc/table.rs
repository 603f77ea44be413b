//! CSV tables of NESC columns: the simulators' reference files (the
//! checked-in extracts of `tests/data/nesc/` or NASA's full files alike) and
//! a candidate trajectory.

use std::path::Path;

/// One CSV file: a header of column names and rows of numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The file, for messages.
    pub file: String,
    /// Column names, as in the header.
    pub names: Vec<String>,
    /// Rows; an empty or unreadable field is NaN (not checked).
    pub rows: Vec<Vec<f64>>,
    /// The index of the `time` column.
    time: usize,
}

/// Rows of two tables whose times agree within this (s): the files write
/// 1.0000000000000007 for 1 s.
pub const TIME_MATCH_S: f64 = 1e-3;

impl Table {
    /// A table from CSV text; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Self, String> {
        let mut lines = text.lines().filter(|line| !line.trim().is_empty());
        let header = lines.next().ok_or_else(|| format!("{file}: empty file"))?;
        let names: Vec<String> = header.split(',').map(|n| n.trim().to_owned()).collect();
        let time = names
            .iter()
            .position(|n| n == "time")
            .ok_or_else(|| format!("{file}: no `time` column in the header"))?;
        let rows = lines
            .map(|line| {
                line.split(',')
                    .map(|field| field.trim().parse().unwrap_or(f64::NAN))
                    .collect::<Vec<f64>>()
            })
            .collect::<Vec<_>>();
        if let Some(k) = rows.iter().position(|r| r.len() != names.len()) {
            return Err(format!(
                "{file}: row {} has {} fields, the header {}",
                k + 2,
                rows[k].len(),
                names.len()
            ));
        }
        Ok(Table {
            file: file.to_owned(),
            names,
            rows,
            time,
        })
    }

    /// Reads a CSV file.
    pub fn read(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|error| format!("{}: cannot read: {error}", path.display()))?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Every `*.csv` file in `directory`, in name order.
    pub fn read_directory(directory: &Path) -> Result<Vec<Self>, String> {
        let entries = std::fs::read_dir(directory).map_err(|error| {
            format!(
                "{}: cannot read the directory: {error}",
                directory.display()
            )
        })?;
        let mut paths: Vec<_> = entries
            .filter_map(Result::ok)
            .map(|entry| entry.path())
            .filter(|path| path.extension().is_some_and(|e| e == "csv"))
            .collect();
        paths.sort();
        if paths.is_empty() {
            return Err(format!("{}: no .csv files", directory.display()));
        }
        paths.iter().map(|path| Self::read(path)).collect()
    }

    /// The index of column `name`.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The row at time `t` (within [`TIME_MATCH_S`]).
    pub fn row_at(&self, t: f64) -> Option<&[f64]> {
        let k = self
            .rows
            .partition_point(|row| row[self.time] < t - TIME_MATCH_S);
        self.rows
            .get(k)
            .filter(|row| (row[self.time] - t).abs() <= TIME_MATCH_S)
            .map(Vec::as_slice)
    }

    /// The times of the rows.
    pub fn times(&self) -> impl Iterator<Item = f64> + '_ {
        self.rows.iter().map(|row| row[self.time])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_found_by_time_within_a_millisecond() {
        let table = Table::parse("time,a\n0.0,1\n1.0000000000000007,2\n2.0,x\n", "t.csv").unwrap();
        assert_eq!(table.row_at(1.0), Some(&[1.0000000000000007, 2.0][..]));
        assert_eq!(table.row_at(0.5), None);
        assert!(table.row_at(2.0).unwrap()[1].is_nan());
        assert!(Table::parse("a,b\n1,2\n", "t.csv")
            .unwrap_err()
            .contains("no `time`"));
        assert!(Table::parse("time,b\n1\n", "t.csv")
            .unwrap_err()
            .contains("row 2"));
    }
}
