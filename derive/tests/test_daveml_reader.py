"""The DAVE-ML reader: each error class (one small bad file each, under
daveml_bad/, its expected message in its second line), the MathML operators
against Python's math, the edge rules, and the writer's round trip."""

from __future__ import annotations

import math
import re
import tempfile
import unittest
from pathlib import Path

import casadi as ca

from flightgen_derive import daveml
from flightgen_derive.daveml import mathml, write
from flightgen_derive.daveml.manifest import Manifest, ModelFile, read
from flightgen_derive.daveml.parse import parse_text

BAD = Path(__file__).resolve().parent / "daveml_bad"
EXPECT = re.compile(r"<!-- expect: (.*) -->")
MATHML = 'xmlns="http://www.w3.org/1998/Math/MathML"'


def load_text(text: str, directory: Path, name: str = "model.dml") -> daveml.Model:
    path = directory / name
    path.write_text(text, encoding="utf-8")
    return daveml.load(path)


def one_variable_model(calculation: str, inputs: tuple[str, ...] = ("x",)) -> str:
    variables = "".join(f'<variableDef name="{i}" varID="{i}" units="nd"><isInput/></variableDef>\n' for i in inputs)
    return (f'<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">\n{variables}'
            f'<variableDef name="y" varID="y" units="nd"><calculation><math {MATHML}>{calculation}'
            f'</math></calculation><isOutput/></variableDef>\n</DAVEfunc>\n')


def evaluate(model: daveml.Model, **inputs: float) -> float:
    symbols = {v.var_id: ca.SX.sym(v.var_id) for v in model.inputs}
    values = model.evaluate(symbols)
    f = ca.Function("f", list(symbols.values()), [values["y"]])
    return float(f(*[inputs[k] for k in symbols]))


class BadFileTest(unittest.TestCase):
    def test_every_bad_file_is_an_error_naming_its_file_line_and_element(self) -> None:
        files = sorted(BAD.glob("*.dml"))
        self.assertGreaterEqual(len(files), 20)
        for path in files:
            expected = EXPECT.search(path.read_text(encoding="utf-8")).group(1)
            with self.subTest(path.name), self.assertRaises(daveml.DavemlError) as caught:
                model = daveml.load(path)
                read(Manifest("bad", "bad", "bad", BAD, (ModelFile(path, ()),)))
                self.fail(f"{path.name} loaded: {model}")
            message = str(caught.exception)
            self.assertTrue(message.startswith(f"{path}:"), message)
            self.assertIn(expected, message)

    def test_a_missing_file_is_an_error_naming_it(self) -> None:
        with self.assertRaises(daveml.DavemlError) as caught:
            daveml.load(BAD / "nonexistent.dml")
        self.assertIn("nonexistent.dml:0: <file>: cannot be read", str(caught.exception))

    def test_lines_are_those_of_the_elements(self) -> None:
        root = parse_text(b'<?xml version="1.0"?>\n<DAVEfunc>\n\n  <a/>\n  <b>\n<c/></b>\n</DAVEfunc>', "f")
        self.assertEqual([(e.tag, e.line) for e in root.children], [("a", 4), ("b", 5)])
        self.assertEqual(root.children[1].children[0].line, 6)


class MathmlTest(unittest.TestCase):
    """Each supported operator against Python's math at a few points."""

    CASES: list[tuple[str, object]] = [
        ("<apply><plus/><ci>x</ci><cn>2</cn><cn>3</cn></apply>", lambda x: x + 5),
        ("<apply><minus/><ci>x</ci></apply>", lambda x: -x),
        ("<apply><minus/><ci>x</ci><cn>2</cn></apply>", lambda x: x - 2),
        ("<apply><times/><ci>x</ci><cn>2</cn><cn>3</cn></apply>", lambda x: 6 * x),
        ("<apply><divide/><cn>1</cn><ci>x</ci></apply>", lambda x: 1 / x),
        ("<apply><power/><ci>x</ci><cn>3</cn></apply>", lambda x: x ** 3),
        ("<apply><abs/><ci>x</ci></apply>", abs),
        ("<apply><sin/><ci>x</ci></apply>", math.sin),
        ("<apply><cos/><ci>x</ci></apply>", math.cos),
        ("<apply><tan/><ci>x</ci></apply>", math.tan),
        ("<apply><arcsin/><apply><divide/><ci>x</ci><cn>4</cn></apply></apply>", lambda x: math.asin(x / 4)),
        ("<apply><arccos/><apply><divide/><ci>x</ci><cn>4</cn></apply></apply>", lambda x: math.acos(x / 4)),
        ("<apply><arctan/><ci>x</ci></apply>", math.atan),
        ('<apply><csymbol definitionURL="http://daveml.org/function_spaces.html#atan2">atan2</csymbol>'
         "<ci>x</ci><cn>-1</cn></apply>", lambda x: math.atan2(x, -1)),
        ("<apply><root/><apply><abs/><ci>x</ci></apply></apply>", lambda x: math.sqrt(abs(x))),
        ("<apply><root/><degree><cn>3</cn></degree><apply><abs/><ci>x</ci></apply></apply>",
         lambda x: abs(x) ** (1 / 3)),
        ("<apply><exp/><ci>x</ci></apply>", math.exp),
        ("<apply><sinh/><ci>x</ci></apply>", math.sinh),
        ("<apply><cosh/><ci>x</ci></apply>", math.cosh),
        ("<apply><tanh/><ci>x</ci></apply>", math.tanh),
        ("<apply><ln/><apply><abs/><ci>x</ci></apply></apply>", lambda x: math.log(abs(x))),
        ("<apply><log/><apply><abs/><ci>x</ci></apply></apply>", lambda x: math.log10(abs(x))),
        ("<apply><log/><logbase><cn>2</cn></logbase><apply><abs/><ci>x</ci></apply></apply>",
         lambda x: math.log2(abs(x))),
        ("<apply><floor/><ci>x</ci></apply>", math.floor),
        ("<apply><ceiling/><ci>x</ci></apply>", math.ceil),
        ("<apply><min/><ci>x</ci><cn>1</cn><cn>0.5</cn></apply>", lambda x: min(x, 0.5)),
        ("<apply><max/><ci>x</ci><cn>1</cn></apply>", lambda x: max(x, 1)),
        ("<apply><lt/><ci>x</ci><cn>1</cn></apply>", lambda x: float(x < 1)),
        ("<apply><leq/><ci>x</ci><cn>1</cn></apply>", lambda x: float(x <= 1)),
        ("<apply><gt/><ci>x</ci><cn>1</cn></apply>", lambda x: float(x > 1)),
        ("<apply><geq/><ci>x</ci><cn>1</cn></apply>", lambda x: float(x >= 1)),
        ("<apply><eq/><ci>x</ci><cn>1</cn></apply>", lambda x: float(x == 1)),
        ("<apply><neq/><ci>x</ci><cn>1</cn></apply>", lambda x: float(x != 1)),
        ("<apply><lt/><cn>-1</cn><ci>x</ci><cn>1</cn></apply>", lambda x: float(-1 < x < 1)),
        ("<apply><and/><apply><gt/><ci>x</ci><cn>0</cn></apply><apply><lt/><ci>x</ci><cn>2</cn></apply></apply>",
         lambda x: float(0 < x < 2)),
        ("<apply><or/><apply><lt/><ci>x</ci><cn>0</cn></apply><apply><gt/><ci>x</ci><cn>2</cn></apply></apply>",
         lambda x: float(x < 0 or x > 2)),
        ("<apply><not/><apply><lt/><ci>x</ci><cn>0</cn></apply></apply>", lambda x: float(not x < 0)),
        ("<apply><times/><pi/><exponentiale/><true/></apply>", lambda x: math.pi * math.e),
        ("<piecewise><piece><cn>-1</cn><apply><lt/><ci>x</ci><cn>0</cn></apply></piece>"
         "<piece><cn>1</cn><apply><eq/><ci>x</ci><cn>1</cn></apply></piece><otherwise><ci>x</ci></otherwise></piecewise>",
         lambda x: -1.0 if x < 0 else 1.0 if x == 1 else x),
        ("<apply><piecewise><piece><cn>2</cn><apply><gt/><ci>x</ci><cn>0</cn></apply></piece></piecewise></apply>",
         lambda x: 2.0 if x > 0 else math.nan),
    ]

    def test_every_operator_equals_python(self) -> None:
        with tempfile.TemporaryDirectory() as scratch:
            for k, (text, reference) in enumerate(self.CASES):
                model = load_text(one_variable_model(text), Path(scratch), f"m{k}.dml")
                for x in (-2.5, -0.3, 0.5, 1.0, 1.7, 3.2):
                    expected = reference(x)  # type: ignore[operator]
                    actual = evaluate(model, x=x)
                    with self.subTest(text=text, x=x):
                        if math.isnan(expected):
                            self.assertTrue(math.isnan(actual))
                        else:
                            self.assertAlmostEqual(actual, expected, delta=1e-14 * max(1.0, abs(expected)))

    def test_an_odd_form_in_abs_keeps_its_slope_at_zero(self) -> None:
        # x < 0 ? −(2|x|) : 2|x| is 2x: slope 2 on both sides and at 0, where
        # fabs's AD (sign(0) = 0) would give 0 (docs/daveml.md, `abs`).
        odd = ("<piecewise><piece><apply><minus/><apply><times/><cn>2</cn><apply><abs/><ci>x</ci></apply></apply></apply>"
               "<apply><lt/><ci>x</ci><cn>0</cn></apply></piece>"
               "<otherwise><apply><times/><cn>2</cn><apply><abs/><ci>x</ci></apply></apply></otherwise></piecewise>")
        with tempfile.TemporaryDirectory() as scratch:
            model = load_text(one_variable_model(odd), Path(scratch))
        x = ca.SX.sym("x")
        y = model.evaluate({"x": x})["y"]
        slope = ca.Function("slope", [x], [ca.jacobian(y, x)])
        for point in (-1.0, -1e-300, 0.0, -0.0, 1e-300, 1.0):
            with self.subTest(x=point):
                self.assertEqual(float(slope(point)), 2.0)

    def test_every_operator_is_covered(self) -> None:
        used = {op for text, _ in self.CASES for op in re.findall(r"<(\w+)/>", text)} | {"atan2"}
        self.assertLessEqual(set(mathml.OPERATORS), used)


TABLE_MODEL = """<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
<variableDef name="x" varID="x" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="XB" units="nd"><bpVals>0, 1, 3</bpVals></breakpointDef>
<function name="f"><independentVarRef varID="x" {attributes}/><dependentVarRef varID="y"/>
<functionDefn><griddedTableDef gtID="T{k}"><breakpointRefs><bpRef bpID="XB"/></breakpointRefs>
<dataTable>1, 3, 7</dataTable></griddedTableDef></functionDefn></function>
</DAVEfunc>
"""


class EdgeRuleTest(unittest.TestCase):
    # Table 1, 3, 7 at 0, 1, 3: slope 2 inside [0, 1], 2 inside [1, 3].
    CASES = [
        ('extrapolate="neither"', {-1.0: 1.0, 0.5: 2.0, 2.0: 5.0, 4.0: 7.0}),
        ("", {-1.0: 1.0, 4.0: 7.0}),                                    # the default: neither
        ('extrapolate="min"', {-1.0: -1.0, 4.0: 7.0}),
        ('extrapolate="max"', {-1.0: 1.0, 4.0: 9.0}),
        ('extrapolate="both"', {-1.0: -1.0, 4.0: 9.0}),
        ('extrapolate="both" min="-0.5" max="3.5"', {-1.0: 0.0, 4.0: 8.0}),
        ('extrapolate="neither" min="0.5" max="2"', {0.0: 2.0, 3.0: 5.0, 1.5: 4.0}),
    ]

    def test_each_edge_rule(self) -> None:
        with tempfile.TemporaryDirectory() as scratch:
            for k, (attributes, expected) in enumerate(self.CASES):
                model = load_text(TABLE_MODEL.format(attributes=attributes, k=k), Path(scratch), f"t{k}.dml")
                for x, y in expected.items():
                    with self.subTest(attributes=attributes, x=x):
                        self.assertAlmostEqual(evaluate(model, x=x), y, delta=1e-14)

    def test_two_dimensional_tables_run_the_last_breakpoint_set_fastest(self) -> None:
        text = """<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
<variableDef name="a" varID="a" units="nd"><isInput/></variableDef>
<variableDef name="b" varID="b" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="A" units="nd"><bpVals>0, 1</bpVals></breakpointDef>
<breakpointDef bpID="B" units="nd"><bpVals>0, 10, 20</bpVals></breakpointDef>
<function name="f"><independentVarRef varID="a"/><independentVarRef varID="b"/><dependentVarRef varID="y"/>
<functionDefn><griddedTableDef gtID="T2"><breakpointRefs><bpRef bpID="A"/><bpRef bpID="B"/></breakpointRefs>
<dataTable>1, 2, 3,  10, 20, 30</dataTable></griddedTableDef></functionDefn></function></DAVEfunc>"""
        with tempfile.TemporaryDirectory() as scratch:
            model = load_text(text, Path(scratch))
            symbols = {v.var_id: ca.SX.sym(v.var_id) for v in model.inputs}
            f = ca.Function("f", list(symbols.values()), [model.evaluate(symbols)["y"]])
            self.assertEqual(float(f(0, 10)), 2.0)
            self.assertEqual(float(f(1, 20)), 30.0)
            self.assertAlmostEqual(float(f(0.5, 5)), (1 + 2 + 10 + 20) / 4, delta=1e-14)

    def test_min_and_max_value_hold_a_variable(self) -> None:
        text = one_variable_model("<apply><times/><cn>2</cn><ci>x</ci></apply>").replace(
            'varID="x" units="nd"', 'varID="x" units="nd" minValue="-1" maxValue="1"')
        with tempfile.TemporaryDirectory() as scratch:
            model = load_text(text, Path(scratch))
            self.assertEqual([evaluate(model, x=x) for x in (-3.0, 0.5, 3.0)], [-2.0, 1.0, 2.0])
            self.assertTrue(math.isnan(evaluate(model, x=math.nan)))


class WriterTest(unittest.TestCase):
    def test_written_files_read_back_to_the_same_values(self) -> None:
        with tempfile.TemporaryDirectory() as scratch:
            for k, (text, _) in enumerate(MathmlTest.CASES):
                model = load_text(one_variable_model(text), Path(scratch), f"m{k}.dml")
                again = load_text(write.write(model, write.Header("t", "d", "s")), Path(scratch), f"w{k}.dml")
                for x in (-2.5, 0.0, 1.0, 3.2):
                    a, b = evaluate(model, x=x), evaluate(again, x=x)
                    self.assertTrue(a == b or (math.isnan(a) and math.isnan(b)), f"{text} at {x}: {a} vs {b}")


if __name__ == "__main__":
    unittest.main()
