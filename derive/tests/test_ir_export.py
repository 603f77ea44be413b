"""The exporter: IR semantics, constants, rejection, deterministic text."""

from __future__ import annotations

import json
import math
import random
import struct
import unittest
from typing import Any

import casadi as ca

from flightgen_derive.ir_export import (
    ArgumentInfo, ExportError, OP_NAMES, SUPPORTED_OPS, bits_to_float, constant_value,
    float_to_bits, function_to_ir, ir_to_json,
)
from flightgen_derive.kernels import FUNCTION_OPTIONS, KERNELS, Kernel

from . import ir_interpreter
from .points import random_inputs

POINTS = 20


def export(kernel: Kernel) -> tuple[ca.Function, dict[str, Any]]:
    function = kernel.build()
    ir = function_to_ir(function, name=kernel.name, doc=kernel.doc, source=kernel.source,
                        inputs=kernel.inputs, outputs=kernel.outputs)
    return function, ir


def single_output(name: str, symbol: ca.SX, expression: ca.SX, **options: Any) -> ca.Function:
    return ca.Function(name, [symbol], [expression], ["x"], ["y"], {**FUNCTION_OPTIONS, **options})


def export_single(function: ca.Function) -> dict[str, Any]:
    return function_to_ir(function, name=function.name(), doc="test", source="test",
                          inputs=[ArgumentInfo("x", "x")], outputs=[ArgumentInfo("y", "y")])


class InterpreterTest(unittest.TestCase):
    def test_interpreted_ir_equals_casadi_for_every_kernel(self) -> None:
        rng = random.Random(10)
        for kernel in KERNELS:
            function, ir = export(kernel)
            # Through the JSON text, as codegen reads it.
            ir = json.loads(ir_to_json(ir))
            for _ in range(POINTS):
                arguments = random_inputs(kernel, rng)
                expected = [[float(v) for v in ca.DM(r).nonzeros()] for r in function.call([ca.DM(a) for a in arguments])]
                actual = ir_interpreter.run(ir, arguments)
                for index, (a, e) in enumerate(zip(actual, expected, strict=True)):
                    for k, (av, ev) in enumerate(zip(a, e, strict=True)):
                        self.assertEqual(av, ev,
                                             f"{kernel.name} output {index} nz {k}: {av} vs {ev}")


class ConstantTest(unittest.TestCase):
    SPECIAL = (math.inf, -math.inf, math.nan, -0.0, 0.0, 5e-324, 1.7976931348623157e308, 0.1, -1.5)

    def test_bits_round_trip_bit_exactly(self) -> None:
        payload_nan = struct.unpack(">d", bytes.fromhex("7ff8000000000abc"))[0]
        for value in (*self.SPECIAL, payload_nan):
            bits = float_to_bits(value)
            self.assertRegex(bits, r"^0x[0-9a-f]{16}$")
            self.assertEqual(struct.pack(">d", bits_to_float(bits)), struct.pack(">d", value))
        self.assertEqual(float_to_bits(-0.0), "0x8000000000000000")
        self.assertEqual(float_to_bits(1.5), "0x3ff8000000000000")

    def test_constant_instruction_round_trips_through_json(self) -> None:
        for value in self.SPECIAL:
            instruction = {"op": "const", "bits": float_to_bits(value), "value": repr(value), "out": 0}
            decoded = constant_value(json.loads(json.dumps(instruction)))
            self.assertEqual(struct.pack(">d", decoded), struct.pack(">d", value))

    def test_exported_constants_keep_inf_and_nan(self) -> None:
        x = ca.SX.sym("x")
        values = [math.inf, -math.inf, math.nan, 0.25]
        ir = json.loads(ir_to_json(export_single(single_output(
            "constants", x, ca.vertcat(*[x * 0 + ca.SX(v) for v in values]) + x))))
        exported = [constant_value(i) for i in ir["instructions"] if i["op"] == "const"]
        for value in values:
            self.assertTrue(any(struct.pack(">d", e) == struct.pack(">d", value) for e in exported), value)
        result = ir_interpreter.run(ir, [[2.0]])[0]
        self.assertEqual(result[:2], [math.inf, -math.inf])
        self.assertTrue(math.isnan(result[2]))
        self.assertEqual(result[3], 2.25)

    def test_value_disagreeing_with_bits_is_rejected(self) -> None:
        with self.assertRaises(ValueError):
            constant_value({"op": "const", "bits": float_to_bits(1.0), "value": "2.0", "out": 0})


class RejectionTest(unittest.TestCase):
    def test_free_parameter_is_rejected_naming_the_instruction(self) -> None:
        x, free = ca.SX.sym("x"), ca.SX.sym("free")
        function = single_output("with_free", x, x * free, allow_free=True)
        with self.assertRaisesRegex(ExportError, r"with_free: instruction \d+ \(parameter\)"):
            export_single(function)

    def test_call_is_rejected_naming_the_instruction(self) -> None:
        x = ca.SX.sym("x")
        inner = ca.Function("inner", [x], [ca.sin(x)], {"never_inline": True})
        function = single_output("with_call", x, 2 * inner(x))
        with self.assertRaisesRegex(ExportError, r"with_call: instruction \d+ \(call\)"):
            export_single(function)

    def test_unsupported_op_is_rejected(self) -> None:
        x = ca.SX.sym("x")
        with self.assertRaisesRegex(ExportError, r"with_erf: instruction \d+ \(erf\).*not supported"):
            export_single(single_output("with_erf", x, ca.erf(x)))

    def test_op_names_come_from_casadi_constants(self) -> None:
        self.assertEqual(OP_NAMES[ca.OP_IF_ELSE_ZERO], "if_else_zero")
        self.assertEqual(OP_NAMES[ca.OP_CONSTPOW], "constpow")
        self.assertTrue(SUPPORTED_OPS <= set(OP_NAMES.values()))


class FormatTest(unittest.TestCase):
    def test_text_is_deterministic_and_line_per_instruction(self) -> None:
        kernel = KERNELS[0]
        first, second = ir_to_json(export(kernel)[1]), ir_to_json(export(kernel)[1])
        self.assertEqual(first, second)
        self.assertTrue(first.endswith("}\n") and not first.endswith("\n\n"))
        ir = json.loads(first)
        self.assertEqual(list(ir), ["format", "format_version", "name", "doc", "casadi_version", "source",
                                    "inputs", "outputs", "n_slots", "tables", "instructions"])
        self.assertEqual(ir["casadi_version"], ca.__version__)
        lines = first.splitlines()
        instruction_lines = [line for line in lines if line.startswith('    {"op": ')]
        self.assertEqual(len(instruction_lines), len(ir["instructions"]))
        for line in lines:
            self.assertEqual(line, line.rstrip())

    def test_ccs_and_slots_are_consistent(self) -> None:
        for kernel in KERNELS:
            _, ir = export(kernel)
            for argument in ir["inputs"] + ir["outputs"]:
                colind, row = argument["colind"], argument["row"]
                self.assertEqual(len(colind), argument["ncol"] + 1)
                self.assertEqual((colind[0], colind[-1]), (0, len(row)))
                for column in range(argument["ncol"]):
                    rows = row[colind[column]:colind[column + 1]]
                    self.assertEqual(rows, sorted(set(rows)))
                    self.assertTrue(all(0 <= r < argument["nrow"] for r in rows))
                for field, size in (("row_labels", "nrow"), ("row_units", "nrow"), ("col_labels", "ncol")):
                    self.assertIn(len(argument[field]), (0, argument[size]), f"{kernel.name} {argument['name']} {field}")
            outs = [i["out"] for i in ir["instructions"] if "out" in i]
            self.assertEqual(len(outs), len(set(outs)), f"{kernel.name}: one slot per value")
            self.assertLess(max(outs), ir["n_slots"])


if __name__ == "__main__":
    unittest.main()
