"""The imported DAVE-ML models (derive/daveml/): every check-data shot of every
file through the kernel's own SX function (SI in and out) to the file's
tolerance, the internal values of the NESC F-16 shots, the import workflow
(scripts/import-daveml) on the brick and the cannonball, and — where NASA's
original files are present (FLIGHTGEN_NESC_DML_DIR) — the project's files
against them at every check-data point."""

from __future__ import annotations

import contextlib
import io
import os
import shutil
import tempfile
import unittest
from pathlib import Path

import casadi as ca

from flightgen_derive import daveml
from flightgen_derive.daveml import importer
from flightgen_derive.daveml.check import run_shots
from flightgen_derive.daveml.manifest import MODEL_DIRECTORY, kernel_specs, manifests, parse_manifest, read
from flightgen_derive.kernels import KERNELS_BY_NAME

NESC_DIRECTORY_VARIABLE = "FLIGHTGEN_NESC_DML_DIR"
# The project's file → NASA's, as named in nasa/simupy-flight (70754e6) NESC_data/All_models/.
ORIGINALS = {
    "nesc-f16/aero.dml": "F16_aero.dml", "nesc-f16/prop.dml": "F16_prop.dml",
    "nesc-f16/inertia.dml": "F16_inertia.dml", "brick/aero.dml": "brick_aero.dml",
    "brick/inertia.dml": "brick_inertia.dml", "cannonball/aero.dml": "cannonball_aero.dml",
    "cannonball/inertia.dml": "cannonball_inertia.dml",
    "nesc-f16-autopilot/control.dml": "F16_control.dml", "nesc-f16-autopilot/gnc.dml": "F16_gnc.dml",
}


def run_importer(*arguments: str) -> tuple[int, str]:
    stream = io.StringIO()
    with contextlib.redirect_stdout(stream), contextlib.redirect_stderr(stream):
        try:
            code = importer.main(list(arguments))
        except SystemExit as exit:
            code = int(exit.code or 0)
    return code, stream.getvalue()


class CheckDataTest(unittest.TestCase):
    def test_every_shot_of_every_imported_model_is_within_the_files_tolerance(self) -> None:
        counts = {}
        for manifest in manifests():
            for item in read(manifest):
                results = run_shots(item)
                for result in results:
                    self.assertTrue(result.passed, result.describe(str(item.model.path)))
                counts[item.kernel] = (len(item.model.shots), len(results))
        # The NESC files' own check data: 16 shots in aero, 9 in prop (f16-stevens-lewis.md §6).
        self.assertEqual(counts["nesc_f16_aero"][0], 16)
        self.assertEqual(counts["nesc_f16_prop"][0], 9)
        self.assertEqual(counts["nesc_f16_aero"][1], 16 * 9)
        for kernel, (shots, checked) in counts.items():
            self.assertGreater(shots, 0, f"{kernel} has no check data")
            self.assertGreater(checked, 0, kernel)

    def test_the_nesc_f16_internal_values_agree_to_the_shots_tolerance(self) -> None:
        model = daveml.load(MODEL_DIRECTORY / "nesc-f16" / "aero.dml")
        symbols = {v.var_id: ca.SX.sym(v.var_id) for v in model.inputs}
        values = model.evaluate(symbols)
        keys = list(values)
        f = ca.Function("f", [ca.vertcat(*symbols.values())], [ca.vertcat(*[values[k] for k in keys])])
        checked = 0
        for shot in model.shots:
            tolerance = min(e.tolerance for e in shot.outputs)
            y = [float(v) for v in ca.DM(f(ca.DM([shot.inputs[k] for k in symbols]))).nonzeros()]
            for var_id, expected in shot.internal.items():
                self.assertLessEqual(abs(y[keys.index(var_id)] - expected), tolerance, f"{shot.name}: {var_id}")
                checked += 1
        self.assertEqual(checked, 16 * 50)

    def test_a_wrong_value_fails_its_shot(self) -> None:
        item = read(parse_manifest(MODEL_DIRECTORY / "nesc-f16" / "model.toml"))[1]
        shot = item.model.shots[0]
        broken = shot.outputs[0].__class__(shot.outputs[0].var_id, shot.outputs[0].value + 1e-3,
                                           shot.outputs[0].tolerance, 0)
        item.model.shots[0] = shot.__class__(shot.name, shot.line, shot.inputs, (broken, *shot.outputs[1:]), {})
        self.assertFalse(run_shots(item)[0].passed)

    def test_every_kernel_is_registered_with_its_jacobian(self) -> None:
        for manifest in manifests():
            for spec in kernel_specs(manifest):
                self.assertIn(spec.name, KERNELS_BY_NAME)
        for name in ("nesc_f16_aero", "nesc_f16_aero_jacobian", "nesc_f16_prop", "nesc_f16_prop_jacobian",
                     "nesc_f16_inertia", "brick_aero", "brick_inertia", "cannonball_aero", "cannonball_inertia"):
            self.assertIn(name, KERNELS_BY_NAME)


class ImportWorkflowTest(unittest.TestCase):
    """scripts/import-daveml on the brick and the cannonball, into a scratch
    models directory, then their kernels from what it wrote."""

    def test_the_brick_and_the_cannonball_import_and_pass_their_check_data(self) -> None:
        with tempfile.TemporaryDirectory() as scratch:
            models = Path(scratch) / "models"
            for name in ("brick", "cannonball"):
                files = [str(MODEL_DIRECTORY / name / f) for f in ("aero.dml", "inertia.dml")]
                code, output = run_importer(f"{name}-copy", *files, "--models-dir", str(models), "--no-regen",
                                            "--parameters", "CD")
                self.assertEqual(code, 0, output)
                self.assertIn("check-data shots pass", output)
                manifest = parse_manifest(models / f"{name}-copy" / "model.toml")
                self.assertEqual(manifest.name, f"{name}_copy")
                # Composable: a [vehicle] and a starter vehicle file beside the scratch models.
                self.assertEqual(manifest.vehicle.parameters, ("CD",))
                starter = Path(scratch) / "vehicles" / f"{name}-copy.toml"
                self.assertIn(f'model = "{name}_copy"', starter.read_text(encoding="utf-8"))
                specs = {s.name: s for s in kernel_specs(manifest)}
                self.assertIn(f"{name}_copy_aero", specs)
                for item in read(manifest):
                    self.assertTrue(all(r.passed for r in run_shots(item)))
            # The kernels of the copy compute what the project's own kernels compute.
            spec = {s.name: s for s in kernel_specs(parse_manifest(models / "brick-copy" / "model.toml"))}
            x, outputs = spec["brick_copy_aero"].build()
            copy = ca.Function("c", [x], [outputs["y"]])
            original = KERNELS_BY_NAME["brick_aero"].build()
            point = ca.DM([40.0, 1.0, -0.5, 0.25])
            self.assertEqual(ca.DM(copy(point)).nonzeros(), ca.DM(original(point)).nonzeros())

    def test_a_propulsion_file_is_composed_with_the_aero_and_inertia(self) -> None:
        from flightgen_derive import daveml_vehicle
        with tempfile.TemporaryDirectory() as scratch:
            models = Path(scratch) / "models"
            files = [str(MODEL_DIRECTORY / "trainer" / f) for f in ("aero.dml", "prop.dml", "inertia.dml")]
            code, output = run_importer("trainer-copy", *files, "--models-dir", str(models), "--no-regen")
            self.assertEqual(code, 0, output)
            manifest = parse_manifest(models / "trainer-copy" / "model.toml")
            self.assertEqual(manifest.vehicle.propulsion.name, "prop.dml")
            composition = daveml_vehicle.composition(manifest)
            # The controls: the aero file's, then the propulsion file's.
            self.assertEqual([v.name for v in composition.controls],
                             ["elevatorDeflection", "aileronDeflection", "rudderDeflection", "throttle"])
            # Full throttle in sea-level air at rest adds the file's 3000 N of thrust along x.
            x, u, p = ca.SX.sym("x", 9), ca.SX.sym("u", 4), ca.SX.sym("p", 0)
            f = ca.Function("f", [x, u, p], [daveml_vehicle.force_moment(composition, x, u, p)])
            air = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.225, 340.0]
            with_thrust = ca.DM(f(air, [0.0, 0.0, 0.0, 1.0], [])).nonzeros()
            without = ca.DM(f(air, [0.0, 0.0, 0.0, 0.0], [])).nonzeros()
            self.assertAlmostEqual(with_thrust[0] - without[0], 3000.0, places=6)
            self.assertEqual(with_thrust[1:], without[1:])

    def test_outputs_can_be_chosen(self) -> None:
        with tempfile.TemporaryDirectory() as scratch:
            models = Path(scratch)
            code, output = run_importer("b", str(MODEL_DIRECTORY / "brick" / "aero.dml"), "--outputs", "Cl,Cm",
                                        "--models-dir", str(models), "--no-regen")
            self.assertEqual(code, 0, output)
            (item,) = read(parse_manifest(models / "b" / "model.toml"))
            self.assertEqual([v.var_id for v in item.outputs], ["Cl", "Cm"])

    def test_failures_write_nothing(self) -> None:
        with tempfile.TemporaryDirectory() as scratch:
            models = Path(scratch) / "models"
            bad = Path(__file__).resolve().parent / "daveml_bad" / "arity.dml"
            code, output = run_importer("x", str(bad), "--models-dir", str(models), "--no-regen")
            self.assertEqual(code, 2)
            self.assertIn("arity.dml:7: <apply>: <divide> takes 2 arguments, found 3; nothing written", output)
            # A check-data shot that fails: exit 1, nothing written.
            wrong = Path(scratch) / "wrong.dml"
            text = (MODEL_DIRECTORY / "brick" / "aero.dml").read_text(encoding="utf-8")
            wrong.write_text(text.replace("<signalValue>-0.0033333</signalValue>",
                                          "<signalValue>-0.0033334</signalValue>"), encoding="utf-8")
            code, output = run_importer("w", str(wrong), "--models-dir", str(models), "--no-regen")
            self.assertEqual(code, 1, output)
            self.assertIn("Cl = -0.0033333", output)
            self.assertIn("the file says -0.0033334", output)
            # A file without check data: refused, as regen's tests would refuse it.
            unchecked = Path(scratch) / "unchecked.dml"
            start, end = text.index("<checkData>"), text.index("</checkData>") + len("</checkData>")
            unchecked.write_text(text[:start] + text[end:], encoding="utf-8")
            code, output = run_importer("u", str(unchecked), "--models-dir", str(models), "--no-regen")
            self.assertEqual(code, 2, output)
            self.assertIn("unchecked.dml: no <checkData> static shots", output)
            self.assertIn("nothing written", output)
            # A name that is taken, an output that does not exist, a bad name.
            code, output = run_importer("brick", str(MODEL_DIRECTORY / "brick" / "aero.dml"), "--no-regen")
            self.assertEqual(code, 2)
            self.assertIn("exists: an imported model has that name (pass --replace to replace it)", output)
            code, output = run_importer("n", str(MODEL_DIRECTORY / "brick" / "aero.dml"), "--outputs", "nope",
                                        "--models-dir", str(models), "--no-regen")
            self.assertEqual(code, 2)
            self.assertIn("'nope' names no variable (by varID or name)", output)
            code, output = run_importer("Bad Name", str(wrong), "--models-dir", str(models), "--no-regen")
            self.assertEqual(code, 2)
            self.assertIn("must start with a lower-case letter", output)
            self.assertFalse(models.exists() and any(p for p in models.iterdir() if not p.name.startswith(".")))
            self.assertFalse(models.exists() and any(models.iterdir()))


@unittest.skipUnless(os.environ.get(NESC_DIRECTORY_VARIABLE),
                     f"{NESC_DIRECTORY_VARIABLE} is not set: NASA's original NESC DAVE-ML files are not here "
                     "(set it to a directory holding F16_aero.dml, F16_prop.dml, F16_inertia.dml, F16_control.dml, "
                     "F16_gnc.dml, brick_*.dml and cannonball_*.dml from nasa/simupy-flight NESC_data/All_models/ to run this test)")
class NescOriginalsTest(unittest.TestCase):
    def test_the_projects_files_give_nasas_values_at_every_check_data_point(self) -> None:
        directory = Path(os.environ[NESC_DIRECTORY_VARIABLE])
        points = 0
        for ours_name, theirs_name in ORIGINALS.items():
            with self.subTest(ours_name):
                ours = daveml.load(MODEL_DIRECTORY / ours_name)
                theirs = daveml.load(directory / theirs_name)
                self.assertEqual([v.var_id for v in ours.inputs], [v.var_id for v in theirs.inputs])
                outputs = [v.var_id for v in theirs.outputs()]
                self.assertEqual([v.var_id for v in ours.outputs()], outputs)
                shots = theirs.shots or ours.shots
                if theirs.shots:
                    self.assertEqual([s.inputs for s in ours.shots], [s.inputs for s in theirs.shots])
                    def expected(model: daveml.Model) -> list[list[tuple[str, float, float]]]:
                        return [[(e.var_id, e.value, e.tolerance) for e in s.outputs] for s in model.shots]
                    self.assertEqual(expected(ours), expected(theirs))
                functions = []
                for model in (ours, theirs):
                    symbols = {v.var_id: ca.SX.sym(v.var_id) for v in model.inputs}
                    values = model.evaluate(symbols)
                    functions.append(ca.Function("f", [ca.vertcat(*symbols.values())],
                                                 [ca.vertcat(*[values[k] for k in outputs])]))
                for shot in shots:
                    x = ca.DM([shot.inputs[v.var_id] for v in theirs.inputs])
                    a, b = (ca.DM(f(x)).nonzeros() for f in functions)
                    self.assertEqual(a, b, f"{ours_name}: shot {shot.name!r}")
                    points += 1
        self.assertEqual(points, 16 + 9 + 8 + 7 + 4)
        print(f"\n{NESC_DIRECTORY_VARIABLE}: the project's files equal NASA's bit for bit at {points} check-data points")


if __name__ == "__main__":
    unittest.main()
