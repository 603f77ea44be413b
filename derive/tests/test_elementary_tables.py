"""The tables of flightgen's exp and ln (elementary_tables.py), checked by
other arithmetic than the one that computed them."""

from __future__ import annotations

import math
import unittest
from fractions import Fraction

from flightgen_derive import elementary_tables as tables


class ExpTable(unittest.TestCase):
    def test_each_cell_is_two_to_the_j_over_the_cells_to_the_last_bit_of_lo(self) -> None:
        cells = tables.EXP_CELLS
        self.assertEqual(cells & (cells - 1), 0)
        for j, (hi, lo) in enumerate(tables.exp_rows()):
            # (hi + lo)^cells = 2^j to ~2^-100 relative: exact rational arithmetic.
            value = Fraction(hi) + Fraction(lo)
            error = abs(value ** cells / 2 ** j - 1)
            self.assertLess(error, Fraction(cells, 2 ** 100), f"cell {j}")
            self.assertLessEqual(abs(lo), math.ulp(hi) / 2, f"cell {j}: lo is not the rest")


class LnTable(unittest.TestCase):
    def test_each_cell_holds_the_nearest_inverse_its_exact_error_and_its_log(self) -> None:
        rows = tables.ln_rows()
        self.assertEqual(len(rows), tables.LN_SCALE + 1)
        for i, (c, eps, hi, lo) in enumerate(rows):
            cell = 1 + Fraction(i, tables.LN_SCALE)
            self.assertLessEqual(abs(Fraction(c) - 1 / cell), Fraction(math.ulp(c)) / 2, f"cell {i}")
            self.assertEqual(Fraction(eps), cell * Fraction(c) - 1, f"cell {i}")
            # −ln c against math.log to a few ulp of it; lo below half an ulp of hi.
            self.assertLessEqual(abs(hi + lo + math.log(c)), 4 * math.ulp(max(abs(hi), 1e-300)), f"cell {i}")
            if cell != 2:
                self.assertLessEqual(abs(lo), math.ulp(hi) / 2 if hi else 0.0, f"cell {i}")

    def test_the_cells_of_one_and_two_are_exact(self) -> None:
        rows = tables.ln_rows()
        self.assertEqual(rows[0], (1.0, 0.0, 0.0, 0.0))
        # F = 2: −ln ½ = ln 2 as the exponent's own split, so e = −1 cancels it.
        self.assertEqual(rows[-1], (0.5, 0.0, tables.LN2_HI, tables.LN2_LO))
        self.assertLess(abs(Fraction(tables.LN2_HI) + Fraction(tables.LN2_LO) - Fraction(math.log(2))),
                        Fraction(math.ulp(math.log(2))))

    def test_the_generated_rows_are_padded_to_a_power_of_two(self) -> None:
        text = tables.tables_text()
        self.assertIn(f"LN_INV: [f64; {tables.LN_ROWS}]", text)
        self.assertEqual(tables.LN_ROWS & (tables.LN_ROWS - 1), 0)


if __name__ == "__main__":
    unittest.main()
