//! Compressed-column (CCS) sparsity patterns and their validation.

/// A CCS pattern: column `j` holds the nonzeros `colind[j]..colind[j + 1]`,
/// whose rows are `row[colind[j]..colind[j + 1]]`.
///
/// `nrow` and `ncol` are kept as `u64`: they are only compared and printed,
/// never used to size an allocation, so an absurd `nrow` costs nothing.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Sparsity {
    pub nrow: u64,
    pub ncol: u64,
    pub colind: Vec<u64>,
    pub row: Vec<u64>,
}

/// A pattern problem: the field it is in and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct SparsityError {
    /// `"colind"` or `"row"`, or `None` when the two disagree with each other.
    pub field: Option<&'static str>,
    pub message: String,
}

impl Sparsity {
    /// The number of nonzeros, which is also the length of the kernel's array.
    pub(crate) fn nnz(&self) -> usize {
        self.row.len()
    }

    /// Whether every entry is structurally nonzero.
    pub(crate) fn is_dense(&self) -> bool {
        u128::from(self.nrow) * u128::from(self.ncol) == self.nnz() as u128
    }

    /// Checks the CCS invariants (ARCHITECTURE.md): `colind` has `ncol + 1`
    /// entries, starts at 0, never decreases and ends at `nnz = row.len()`;
    /// every row is below `nrow` and rows strictly increase within a column.
    pub(crate) fn validate(&self) -> Result<(), SparsityError> {
        let colind_error = |message: String| SparsityError {
            field: Some("colind"),
            message,
        };
        let row_error = |message: String| SparsityError {
            field: Some("row"),
            message,
        };

        if self.ncol.checked_add(1) != Some(self.colind.len() as u64) {
            return Err(colind_error(format!(
                "has {} entries, expected ncol + 1 = {}",
                self.colind.len(),
                u128::from(self.ncol) + 1
            )));
        }
        if let Some(&first) = self.colind.first() {
            if first != 0 {
                return Err(colind_error(format!("must start at 0, starts at {first}")));
            }
        }
        for (j, pair) in self.colind.windows(2).enumerate() {
            if pair[1] < pair[0] {
                return Err(colind_error(format!(
                    "decreases from {} to {} at entry {}",
                    pair[0],
                    pair[1],
                    j + 1
                )));
            }
        }
        let end = self.colind.last().copied().unwrap_or(0);
        if end != self.row.len() as u64 {
            return Err(SparsityError {
                field: None,
                message: format!(
                    "colind ends at {end} (nnz), but row has {} entries",
                    self.row.len()
                ),
            });
        }
        for (k, &row) in self.row.iter().enumerate() {
            if row >= self.nrow {
                return Err(row_error(format!(
                    "entry {k} is {row}, not below nrow = {}",
                    self.nrow
                )));
            }
        }
        for (column, pair) in self.colind.windows(2).enumerate() {
            // In range: colind is non-decreasing and ends at row.len().
            let rows = &self.row[pair[0] as usize..pair[1] as usize];
            for (offset, rows) in rows.windows(2).enumerate() {
                if rows[1] <= rows[0] {
                    return Err(row_error(format!(
                        "rows of column {column} are not strictly increasing: entry {} is {} after {}",
                        pair[0] as usize + offset + 1,
                        rows[1],
                        rows[0]
                    )));
                }
            }
        }
        Ok(())
    }

    /// The (row, column) of every nonzero, in CCS order.
    pub(crate) fn entries(&self) -> impl Iterator<Item = (u64, u64)> + '_ {
        self.colind
            .windows(2)
            .enumerate()
            .flat_map(move |(column, pair)| {
                self.row[pair[0] as usize..pair[1] as usize]
                    .iter()
                    .map(move |&row| (row, column as u64))
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pattern(nrow: u64, ncol: u64, colind: &[u64], row: &[u64]) -> Sparsity {
        Sparsity {
            nrow,
            ncol,
            colind: colind.to_vec(),
            row: row.to_vec(),
        }
    }

    fn error(sparsity: Sparsity) -> (Option<&'static str>, String) {
        let error = sparsity.validate().unwrap_err();
        (error.field, error.message)
    }

    #[test]
    fn accepts_valid_patterns() {
        pattern(3, 2, &[0, 2, 3], &[0, 2, 1]).validate().unwrap();
        pattern(3, 1, &[0, 0], &[]).validate().unwrap();
        pattern(0, 0, &[0], &[]).validate().unwrap();
        assert!(pattern(2, 1, &[0, 2], &[0, 1]).is_dense());
        assert!(!pattern(3, 2, &[0, 2, 3], &[0, 2, 1]).is_dense());
        assert!(!pattern(u64::MAX, u64::MAX, &[0], &[]).is_dense());
    }

    #[test]
    fn entries_in_ccs_order() {
        let entries: Vec<_> = pattern(3, 2, &[0, 2, 3], &[0, 2, 1]).entries().collect();
        assert_eq!(entries, [(0, 0), (2, 0), (1, 1)]);
    }

    #[test]
    fn refuses_broken_patterns() {
        assert_eq!(
            error(pattern(3, 2, &[0, 3], &[0, 1, 2])).1,
            "has 2 entries, expected ncol + 1 = 3"
        );
        assert_eq!(
            error(pattern(3, u64::MAX, &[0], &[])).1,
            format!(
                "has 1 entries, expected ncol + 1 = {}",
                u128::from(u64::MAX) + 1
            )
        );
        assert_eq!(
            error(pattern(3, 1, &[1, 1], &[0])).1,
            "must start at 0, starts at 1"
        );
        assert_eq!(
            error(pattern(3, 2, &[0, 2, 1], &[0, 1])).1,
            "decreases from 2 to 1 at entry 2"
        );
        assert_eq!(
            error(pattern(3, 1, &[0, 2], &[0])),
            (None, "colind ends at 2 (nnz), but row has 1 entries".into())
        );
        assert_eq!(
            error(pattern(3, 1, &[0, 1], &[3])),
            (Some("row"), "entry 0 is 3, not below nrow = 3".into())
        );
        assert_eq!(
            error(pattern(3, 1, &[0, 2], &[1, 1])).1,
            "rows of column 0 are not strictly increasing: entry 1 is 1 after 1"
        );
        assert_eq!(
            error(pattern(3, 2, &[0, 1, 3], &[0, 2, 1])).1,
            "rows of column 1 are not strictly increasing: entry 2 is 1 after 2"
        );
    }
}
