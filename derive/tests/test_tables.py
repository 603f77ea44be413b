"""Tables: data files, declaration checks, the odd extension, the exporter's
table instructions, and the IR interpreter against CasADi at every kind of point."""

from __future__ import annotations

import json
import math
import random
import unittest

import casadi as ca

from flightgen_derive import atmosphere, table_samples, tables
from flightgen_derive.ir_export import ExportError, bits_to_float, function_to_ir, ir_to_json
from flightgen_derive.kernels import KERNELS_BY_NAME
from flightgen_derive.tables import Axis, Registry, Table, TableError

from . import ir_interpreter
from .test_ir_export import export, export_single, single_output

GOOD = """
name = "t"
doc = "test"
source = "test"
unit = "–"
edge = "linear"
values = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]
[[axes]]
name = "a"
unit = "deg"
breakpoints = [0.0, 1.0, 3.0]
[[axes]]
name = "b"
unit = "deg"
breakpoints = [-1.0, 1.0]
"""


def close(a: float, b: float, tol: float) -> bool:
    return abs(a - b) <= tol * max(1.0, abs(b))


class DataFileTest(unittest.TestCase):
    def test_values_nest_last_axis_outermost(self) -> None:
        table = tables.parse(GOOD, "t.toml")
        self.assertEqual(table.shape, (3, 2))
        # CasADi order: first axis fastest.
        self.assertEqual(table.values, (1.0, 2.0, 3.0, 4.0, 5.0, 6.0))
        function = tables.interpolant(table)
        self.assertEqual(float(function([3.0, 1.0])), 6.0)
        self.assertEqual(float(function([1.0, -1.0])), 2.0)

    def test_each_bad_declaration_has_its_own_error(self) -> None:
        cases = {
            "breakpoints = [0.0, 1.0, 3.0]": ("breakpoints = [0.0, 3.0, 1.0]", "breakpoints 1 and 2 .* not strictly increasing"),
            "values = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]": ("values = [[1.0, 2.0], [4.0, 5.0]]", r"values\[0\]: expected a list of 3 numbers, got 2"),
            'edge = "linear"': ('edge = "nearest"', "edge 'nearest' is not one of linear, clamp"),
            "[4.0, 5.0, 6.0]]": ("[4.0, 5.0, nan]]", "value 5 is nan; every value must be finite"),
            'unit = "–"': ('unit = "–"\ncolour = "red"', "unknown field 'colour'"),
        }
        for old, (new, message) in cases.items():
            with self.subTest(new=new), self.assertRaisesRegex(TableError, f"^t.toml: .*{message}"):
                tables.parse(GOOD.replace(old, new, 1), "t.toml")

    def test_redeclaring_a_name_with_other_data_is_rejected(self) -> None:
        registry = Registry()
        table = tables.parse(GOOD, "t.toml")
        registry.register(table)
        registry.register(table)
        other = Table(table.name, table.doc, table.source, table.unit, "clamp", table.axes, table.values)
        with self.assertRaisesRegex(TableError, "'t' is declared twice with different data"):
            registry.register(other)

    def test_shipped_tables_load_and_name_their_source(self) -> None:
        for name in ("cz0", "dlda", "cl", "temperature", "thrust"):
            table = tables.load(name)
            self.assertTrue(table.source, name)
        self.assertEqual(tables.load("dlda").shape, (12, 7))

    def test_temperature_table_is_the_standard_atmosphere(self) -> None:
        table, rng = tables.load("temperature"), random.Random(3)
        function = tables.interpolant(table)
        for _ in range(200):
            h = rng.uniform(-2_000.0, 40_000.0)
            layer = max((lay for lay in atmosphere.LAYERS if lay.base_altitude <= h), key=lambda lay: lay.base_altitude,
                        default=atmosphere.LAYERS[0])
            self.assertTrue(close(float(function(h)), layer.temperature_at(h), 1e-12), h)

    def test_thrust_table_is_the_books_power_blend(self) -> None:
        # Book THRUST: T = TIDL + (TMIL − TIDL)·POW·0.02 below 50 %, else TMIL + (TMAX − TMIL)(POW − 50)·0.02.
        function, rng = tables.interpolant(tables.load("thrust")), random.Random(4)
        for _ in range(200):
            h, m, p = rng.uniform(0, 50_000), rng.uniform(0, 1), rng.uniform(0, 100)
            idle, mil, full = (float(function([h, m, level])) for level in (0.0, 50.0, 100.0))
            book = idle + (mil - idle) * p * 0.02 if p < 50 else mil + (full - mil) * (p - 50) * 0.02
            self.assertTrue(close(float(function([h, m, p])), book, 1e-12))


class OddExtensionTest(unittest.TestCase):
    def test_odd_extension_equals_sign_times_table_and_keeps_the_slope_at_zero(self) -> None:
        cl = tables.load("cl")
        half_axes = (cl.axes[0], Axis("beta", "deg", tuple(b for b in cl.axes[1].breakpoints if b >= 0)))
        n_alpha = len(cl.axes[0].breakpoints)
        half = Table("cl_half", "", "", "–", "linear", half_axes, cl.values[6 * n_alpha:])
        half_function = tables.interpolant(half)
        alpha, beta = ca.SX.sym("alpha"), ca.SX.sym("beta")
        book = ca.sign(beta) * half_function(ca.vertcat(alpha, ca.fabs(beta)))
        odd = cl(alpha, beta)
        f = ca.Function("f", [alpha, beta], [book, odd, ca.jacobian(book, beta), ca.jacobian(odd, beta)])
        rng = random.Random(5)
        for _ in range(300):
            a, b = rng.uniform(-15, 50), rng.uniform(-35, 35)
            values = [float(v) for v in f(a, b)]
            self.assertTrue(close(values[1], values[0], 1e-15), (a, b))
        # The trap: AD of sign(β)·T(|β|) is exactly 0 at β = 0; the odd table has the true slope.
        _, _, book_slope, odd_slope = (float(v) for v in f(2.0, 0.0))
        self.assertEqual(book_slope, 0.0)
        secant = (float(f(2.0, 5.0)[1]) - float(f(2.0, -5.0)[1])) / 10.0
        self.assertNotEqual(odd_slope, 0.0)
        self.assertTrue(close(odd_slope, secant, 1e-14))

    def test_odd_extension_needs_zero_at_zero(self) -> None:
        text = GOOD.replace("breakpoints = [-1.0, 1.0]", 'breakpoints = [0.0, 1.0]\nextend = "odd"')
        with self.assertRaisesRegex(TableError, "every value at b = 0 must be 0"):
            tables.parse(text, "t.toml")


class ExporterTest(unittest.TestCase):
    def test_each_table_is_stored_once_bit_exactly(self) -> None:
        _, ir = export(KERNELS_BY_NAME["table_example_jacobian"])
        names = [t["name"] for t in ir["tables"]]
        self.assertEqual(sorted(names), sorted(set(names)))
        self.assertEqual(set(names), {"cz0", "dlda", "cl", "temperature", "thrust"})
        for stored in ir["tables"]:
            table = tables.load(stored["name"])
            self.assertEqual(tuple(bits_to_float(b) for b in stored["values"]), table.values)
            for axis, stored_axis in zip(table.axes, stored["axes"], strict=True):
                self.assertEqual(tuple(bits_to_float(b) for b in stored_axis["breakpoints"]), axis.breakpoints)
        ops = {i["op"] for i in ir["instructions"]}
        self.assertIn("table_slope", ops)
        self.assertNotIn("call", ops)

    def test_unregistered_interpolant_is_rejected_naming_callee_and_index(self) -> None:
        x = ca.SX.sym("x")
        stranger = ca.interpolant("stranger", "linear", [[0.0, 1.0]], [0.0, 2.0])
        with self.assertRaisesRegex(ExportError, r"with_stranger: instruction 1 \(call\): calls 'stranger' \(LinearInterpolant\)"):
            export_single(single_output("with_stranger", x, stranger(x)))
        with self.assertRaisesRegex(ExportError, r"instruction \d+ \(call\): calls 'fwd1_wrap_stranger'"):
            export_single(single_output("with_stranger_slope", x, ca.jacobian(stranger(x), x)))

    def test_other_function_named_like_a_table_is_rejected(self) -> None:
        x = ca.SX.sym("x")
        tables.load("cz0")(x)  # registers cz0
        impostor = ca.Function("cz0", [x], [ca.sin(x)], {"never_inline": True})
        with self.assertRaisesRegex(ExportError, r"calls 'cz0' \(SXFunction\)"):
            export_single(single_output("with_impostor", x, impostor(x)))


class InterpreterTest(unittest.TestCase):
    """The IR interpreter's table semantics (ARCHITECTURE.md) equal CasADi's own
    evaluation bit for bit, on every breakpoint, one ulp either side, inside and beyond."""

    def check(self, kernel_name: str, points: list[list[float]]) -> None:
        kernel = KERNELS_BY_NAME[kernel_name]
        function = kernel.build()
        ir = json.loads(ir_to_json(function_to_ir(function, name=kernel.name, doc=kernel.doc, source=kernel.source,
                                                  inputs=kernel.inputs, outputs=kernel.outputs)))
        for point in points:
            expected = [float(v) for v in ca.DM(function(ca.DM(point))).nonzeros()]
            actual = ir_interpreter.run(ir, [point])[0]
            self.assertEqual(actual, expected, f"{kernel_name} at {point}")

    def test_table_kernels(self) -> None:
        rng = random.Random(6)
        for name in ("cz0", "dlda", "cl", "temperature", "thrust"):
            self.check(f"table_{name}", table_samples.table_points(tables.load(name), 400, rng))

    def test_example_kernels(self) -> None:
        points = table_samples.example_points(200, random.Random(7))
        for name in ("table_example", "table_example_jacobian", "table_example_gradient"):
            self.check(name, points)

    def test_slope_at_a_breakpoint_is_the_right_hand_segment(self) -> None:
        cz0 = tables.load("cz0")
        _, ir = export(KERNELS_BY_NAME["table_cz0"])
        value, slope = ir_interpreter.run(ir, [[5.0]])[0]
        self.assertEqual(value, cz0.values[3])
        self.assertEqual(slope, (cz0.values[4] - cz0.values[3]) / 5.0)

    def test_nan_gives_nan_value_and_slopes(self) -> None:
        _, ir = export(KERNELS_BY_NAME["table_thrust"])
        self.assertTrue(all(math.isnan(v) for v in ir_interpreter.run(ir, [[math.nan, 0.5, 50.0]])[0][:2]))


if __name__ == "__main__":
    unittest.main()
