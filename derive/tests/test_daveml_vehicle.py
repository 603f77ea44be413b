"""The composition of an imported DAVE-ML model into a force and moment
(daveml_vehicle.py): every error it raises names the variable, the file
and the line; a small model with a control, body-axis forces and a centre
of mass off the moment reference centre against the equations by hand; and
the importer's starter vehicle file."""

from __future__ import annotations

import math
import tempfile
import unittest
from pathlib import Path

import casadi as ca

from flightgen_derive import daveml_vehicle as dv
from flightgen_derive.daveml.errors import DavemlError
from flightgen_derive.daveml.manifest import Manifest, ModelFile, VehicleSpec
from flightgen_derive.daveml_vehicle_file import vehicle_file_text

HEAD = '<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">\n'


def variable(name: str, units: str, value: float | None = None, output: bool = False,
             is_input: bool = False) -> str:
    initial = f' initialValue="{value}"' if value is not None else ""
    flags = ("<isInput/>" if is_input else "") + ("<isOutput/>" if output else "")
    return f'<variableDef name="{name}" varID="{name}" units="{units}"{initial}>{flags}</variableDef>\n'


AERO_OK = (variable("trueAirspeed", "m_s", is_input=True) + variable("elevator", "deg", is_input=True)
           + variable("referenceWingArea", "m2", 2.0, output=True)
           + variable("referenceWingChord", "m", 0.5, output=True)
           + variable("aeroBodyForceCoefficient_X", "nd", -0.05, output=True)
           + variable("aeroBodyForceCoefficient_Z", "nd", -0.3, output=True)
           + '<variableDef name="aeroBodyMomentCoefficient_Pitch" varID="Cm" units="nd"><calculation>'
             '<math xmlns="http://www.w3.org/1998/Math/MathML"><apply><times/><cn>-0.01</cn><ci>elevator</ci>'
             '</apply></math></calculation><isOutput/></variableDef>\n')
INERTIA_OK = (variable("totalMass", "kg", 10.0, output=True)
              + "".join(variable(f"bodyMomentOfInertia_{a}", "kgm2", 3.0, output=True)
                        for a in ("Roll", "Pitch", "Yaw"))
              + variable("bodyPositionOfCmWrtMrc_X", "m", 0.1, output=True))


def compose(directory: Path, aero: str, inertia: str, parameters: tuple[str, ...] = ()) -> dv.Composition:
    (directory / "aero.dml").write_text(HEAD + aero + "</DAVEfunc>\n", encoding="utf-8")
    (directory / "inertia.dml").write_text(HEAD + inertia + "</DAVEfunc>\n", encoding="utf-8")
    files = (ModelFile(directory / "aero.dml", ()), ModelFile(directory / "inertia.dml", ()))
    spec = VehicleSpec(files[0].path, files[1].path, parameters, directory / "model.toml")
    composition = dv.composition(Manifest("toy", "a toy", "the test", directory, files, spec))
    assert composition is not None
    return composition


class CompositionTest(unittest.TestCase):
    def setUp(self) -> None:
        self.directory = Path(tempfile.mkdtemp())

    def error(self, aero: str, inertia: str = INERTIA_OK, parameters: tuple[str, ...] = ()) -> str:
        with self.assertRaises(DavemlError) as caught:
            compose(self.directory, aero, inertia, parameters)
        return str(caught.exception)

    def test_body_axis_forces_a_control_and_the_centre_of_mass_by_hand(self) -> None:
        c = compose(self.directory, AERO_OK, INERTIA_OK)
        self.assertEqual([v.name for v in c.controls], ["elevator"])
        x, u = ca.SX.sym("x", 9), ca.SX.sym("u", 1)
        f = ca.Function("f", [x, u], [dv.force_moment(c, x, u, ca.SX(0, 1))])
        air = [60.0, 3.0, 8.0, 0.1, 0.2, 0.3, 1000.0, 1.1, 330.0]
        elevator = 0.05                                       # rad
        y = [float(v) for v in ca.DM(f(air, [elevator])).full().ravel()]
        qbar_s = 0.5 * 1.1 * (60.0 ** 2 + 3.0 ** 2 + 8.0 ** 2) * 2.0
        force = [qbar_s * -0.05, 0.0, qbar_s * -0.3]
        cm = -0.01 * math.degrees(elevator)                   # the file's unit is deg
        # M_cm = M_mrc − r × F with r = (0.1, 0, 0): (r × F)_y = −0.1 F_z.
        expected = force + [0.0, qbar_s * 0.5 * cm + 0.1 * force[2], 0.0]
        for got, want in zip(y, expected):
            self.assertAlmostEqual(got, want, delta=1e-12 * max(1.0, abs(want)))
        self.assertEqual(dv.mass_properties(c), (10.0, 3.0, 3.0, 3.0, 0.0, 0.0, 0.0))

    def test_an_unmapped_output_names_it_its_file_and_line(self) -> None:
        message = self.error(AERO_OK + variable("hingeMoment", "nd", 0.0, output=True))
        self.assertRegex(message, r"aero\.dml:\d+: <variableDef>: the output 'hingeMoment'")

    def test_inertia_inputs_are_refused(self) -> None:
        message = self.error(AERO_OK, INERTIA_OK + variable("cg", "pct", is_input=True))
        self.assertRegex(message, r"inertia\.dml:\d+: <variableDef>: .*depend on the input 'cg'")

    def test_body_and_wind_axes_together_are_refused(self) -> None:
        message = self.error(AERO_OK + variable("totalCoefficientOfDrag", "nd", 0.1, output=True))
        self.assertIn("beside 'totalCoefficientOfDrag'", message)

    def test_a_standard_input_in_the_wrong_unit_is_refused(self) -> None:
        message = self.error(AERO_OK + variable("angleOfAttack", "ft", is_input=True))
        self.assertRegex(message, r"aero\.dml:\d+: <variableDef>: 'angleOfAttack' .* needs rad")

    def test_a_moment_without_its_length_is_refused(self) -> None:
        message = self.error(AERO_OK + variable("aeroBodyMomentCoefficient_Roll", "nd", 0.2, output=True))
        self.assertIn("needs the output 'referenceWingSpan'", message)

    def test_a_coefficient_without_an_area_is_refused(self) -> None:
        message = self.error(AERO_OK.replace(variable("referenceWingArea", "m2", 2.0, output=True), ""))
        self.assertIn("no 'referenceWingArea' output", message)

    def test_the_inertia_file_needs_the_mass(self) -> None:
        message = self.error(AERO_OK, INERTIA_OK.replace(variable("totalMass", "kg", 10.0, output=True), ""))
        self.assertIn("no output 'totalMass'", message)

    def test_a_parameter_must_be_a_constant(self) -> None:
        self.assertIn("which is an input, not a constant", self.error(AERO_OK, parameters=("elevator",)))
        self.assertIn("'nope' names no variable", self.error(AERO_OK, parameters=("nope",)))

    def test_the_starter_vehicle_file_lists_the_control_and_reads_as_toml(self) -> None:
        import tomllib
        c = compose(self.directory, AERO_OK, INERTIA_OK, ("referenceWingChord",))
        data = tomllib.loads(vehicle_file_text(c, "a toy", "the test"))
        self.assertEqual(data["kind"], "daveml")
        self.assertEqual(data["model"], "toy")
        self.assertEqual(data["controls"], {"elevator": 0.0})
        self.assertEqual(data["parameters"], {"referenceWingChord": 0.5})


if __name__ == "__main__":
    unittest.main()
