//! Compressed-column sparsity and scattering kernel outputs into dense nalgebra matrices.
//!
//! A generated Jacobian kernel writes only the structural nonzeros of its
//! output, in compressed-column (CCS) order, and its module exports the
//! pattern as `<NAME>_NROW`, `<NAME>_NCOL`, `<NAME>_COLIND` and `<NAME>_ROW`.
//! [`Sparsity`] is a view of such a pattern; [`scatter_ccs`] places the
//! nonzeros into a dense, stack-allocated [`SMatrix`].

use nalgebra::{SMatrix, Scalar};
use num_traits::Zero;

/// The compressed-column pattern of one kernel argument.
///
/// Column `j` holds the nonzeros `colind[j]..colind[j + 1]`; nonzero `k` sits
/// in row `row[k]`. The pattern is checked once, when it is built, so that
/// [`scatter_ccs`] can trust it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sparsity {
    nrow: usize,
    ncol: usize,
    colind: &'static [usize],
    row: &'static [usize],
}

impl Sparsity {
    /// Builds the view of a CCS pattern, typically from a generated module's
    /// constants.
    ///
    /// # Panics
    ///
    /// If the pattern is not a valid CCS pattern: `colind` must have
    /// `ncol + 1` entries, start at 0, never decrease and end at `row.len()`,
    /// and within each column the rows must be strictly increasing and below
    /// `nrow`. Being a `const fn`, a bad pattern in a `const` item is a
    /// compile-time error.
    pub const fn new(
        nrow: usize,
        ncol: usize,
        colind: &'static [usize],
        row: &'static [usize],
    ) -> Self {
        assert!(
            colind.len() == ncol + 1,
            "colind must have ncol + 1 entries"
        );
        assert!(colind[0] == 0, "colind must start at 0");
        assert!(colind[ncol] == row.len(), "colind must end at nnz");
        let mut col = 0;
        while col < ncol {
            let (start, end) = (colind[col], colind[col + 1]);
            assert!(start <= end, "colind must not decrease");
            let mut k = start;
            while k < end {
                assert!(row[k] < nrow, "row index out of range");
                assert!(
                    k == start || row[k - 1] < row[k],
                    "rows must increase within a column"
                );
                k += 1;
            }
            col += 1;
        }
        Self {
            nrow,
            ncol,
            colind,
            row,
        }
    }

    /// The number of rows of the dense matrix.
    pub const fn nrow(&self) -> usize {
        self.nrow
    }

    /// The number of columns of the dense matrix.
    pub const fn ncol(&self) -> usize {
        self.ncol
    }

    /// The number of structural nonzeros.
    pub const fn nnz(&self) -> usize {
        self.row.len()
    }

    /// Column pointers: column `j` holds nonzeros `colind[j]..colind[j + 1]`.
    pub const fn colind(&self) -> &'static [usize] {
        self.colind
    }

    /// The row of each nonzero, in CCS order.
    pub const fn row(&self) -> &'static [usize] {
        self.row
    }

    /// `(row, column)` of each nonzero, in CCS order (the order the kernels
    /// exchange nonzeros in).
    pub fn positions(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.ncol).flat_map(move |col| {
            self.row[self.colind[col]..self.colind[col + 1]]
                .iter()
                .map(move |&row| (row, col))
        })
    }

    /// Whether `(row, col)` is a structural nonzero.
    pub fn contains(&self, row: usize, col: usize) -> bool {
        col < self.ncol
            && self.row[self.colind[col]..self.colind[col + 1]]
                .binary_search(&row)
                .is_ok()
    }
}

/// Writes the CCS `nonzeros` of `sparsity` into `dense`, and zero everywhere
/// else. Nothing is allocated: `dense` lives wherever the caller put it.
///
/// # Panics
///
/// If `dense` is not `nrow × ncol` or `nonzeros` does not hold exactly `nnz`
/// values: either is a mix-up of kernels, not a runtime condition.
pub fn scatter_ccs<T, const R: usize, const C: usize>(
    sparsity: &Sparsity,
    nonzeros: &[T],
    dense: &mut SMatrix<T, R, C>,
) where
    T: Scalar + Zero,
{
    assert_eq!(
        (sparsity.nrow, sparsity.ncol),
        (R, C),
        "pattern and matrix shapes differ"
    );
    assert_eq!(
        nonzeros.len(),
        sparsity.nnz(),
        "nonzero count differs from the pattern"
    );
    // Column by column on the column-major storage: nalgebra's `fill`, a
    // flat_map over `positions()` and 2-D indexing cost several times the
    // stores.
    let out = dense.as_mut_slice();
    out.fill(T::zero());
    for (col, bounds) in sparsity.colind.windows(2).enumerate() {
        let (start, end) = (bounds[0], bounds[1]);
        let column = &mut out[col * R..(col + 1) * R];
        for (&row, value) in sparsity.row[start..end].iter().zip(&nonzeros[start..end]) {
            column[row] = value.clone();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // | 1 0 4 |
    // | 0 3 0 |
    // | 2 0 5 |
    const PATTERN: Sparsity = Sparsity::new(3, 3, &[0, 2, 3, 5], &[0, 2, 1, 0, 2]);

    #[test]
    fn scatter_places_each_nonzero_and_zeroes_the_rest() {
        let mut dense = SMatrix::<f64, 3, 3>::repeat(f64::NAN);
        scatter_ccs(&PATTERN, &[1.0, 2.0, 3.0, 4.0, 5.0], &mut dense);
        let expected = SMatrix::<f64, 3, 3>::new(1.0, 0.0, 4.0, 0.0, 3.0, 0.0, 2.0, 0.0, 5.0);
        assert_eq!(dense, expected);
    }

    #[test]
    fn positions_and_contains_follow_the_pattern() {
        let positions: Vec<_> = PATTERN.positions().collect();
        assert_eq!(positions, [(0, 0), (2, 0), (1, 1), (0, 2), (2, 2)]);
        assert!(PATTERN.contains(2, 0));
        assert!(!PATTERN.contains(1, 0));
        assert!(!PATTERN.contains(0, 3));
        assert_eq!(PATTERN.nnz(), 5);
    }

    #[test]
    fn empty_columns_are_allowed() {
        const EMPTY_MIDDLE: Sparsity = Sparsity::new(2, 3, &[0, 1, 1, 2], &[1, 0]);
        let mut dense = SMatrix::<f64, 2, 3>::zeros();
        scatter_ccs(&EMPTY_MIDDLE, &[7.0, 8.0], &mut dense);
        assert_eq!(
            dense,
            SMatrix::<f64, 2, 3>::new(0.0, 0.0, 8.0, 7.0, 0.0, 0.0)
        );
    }

    #[test]
    #[should_panic(expected = "rows must increase")]
    fn unsorted_rows_are_rejected() {
        Sparsity::new(3, 1, &[0, 2], &[2, 0]);
    }

    #[test]
    #[should_panic(expected = "colind must end at nnz")]
    fn colind_must_cover_all_nonzeros() {
        Sparsity::new(3, 1, &[0, 1], &[0, 1]);
    }

    #[test]
    #[should_panic(expected = "pattern and matrix shapes differ")]
    fn wrong_matrix_shape_is_rejected() {
        let mut dense = SMatrix::<f64, 2, 3>::zeros();
        scatter_ccs(&PATTERN, &[1.0, 2.0, 3.0, 4.0, 5.0], &mut dense);
    }
}
