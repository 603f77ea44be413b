"""flightgen_derive.project, the user's tool: a small vehicle's kernels, the
trainer reproduced by the same code, the description errors, the command
line (--check, stale files, exit codes), the registry text, any SX function
as a kernel, the template's model (it exports and it trims) and the package
(its pins agree; its public API runs without the repository's files)."""

from __future__ import annotations

import contextlib
import io
import math
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
import types
import unittest
from pathlib import Path
from unittest import mock

import casadi as ca
import numpy as np

from flightgen_derive import CASADI_VERSION, daveml_aircraft, project, rigid_body
from flightgen_derive.ir_export import function_to_ir, ir_to_json
from flightgen_derive.kernels import KERNELS_BY_NAME

DERIVE = Path(__file__).resolve().parent.parent
REPOSITORY = DERIVE.parent
TEMPLATE = REPOSITORY / "cli" / "template" / "derive" / "model.py"
SUFFIXES = ("xdot", "fused", "trim_steady", "force_moment", "force_moment_jacobian", "wgs84_trim", "earth_parameters")


def force_moment(air: project.Air, u: ca.SX, p) -> tuple[ca.SX, ca.SX]:
    """A flat plate with controls: enough to fly, nothing to believe."""
    qs = air.dynamic_pressure * 2.0
    lift = qs * (0.2 + 4.0 * air.alpha + 0.3 * u[0])
    drag = qs * (p["CD0"] + 0.05 * (0.2 + 4.0 * air.alpha) ** 2)
    force = ca.vertcat(u[3] * 40.0 - drag + lift * air.alpha, -qs * air.beta, -lift)
    moment = qs * ca.vertcat(-0.1 * u[1] - 0.3 * air.rates[0], -0.5 * air.alpha - 0.6 * u[0] - 2.0 * air.rates[1],
                             0.05 * air.beta - 0.05 * u[2] - 0.2 * air.rates[2])
    return force, moment


def mass_inertia(p) -> tuple[ca.SX, rigid_body.InertiaTensor]:
    return p["mass"], project.InertiaTensor.symmetric(0.2, 0.3, 0.45, 0.01)


CONTROLS = (project.Control("de", "rad", "elevator"), project.Control("da", "rad", "aileron"),
            project.Control("dr", "rad", "rudder"), project.Control("dt", "–", "throttle"))
PARAMETERS = (project.Parameter("CD0", "–", 0.03, "a guess"), project.Parameter("mass", "kg", 1.5, "scales"),
              project.Parameter("g", "m/s²", 9.80665, "standard gravity g0"))


def small(**changes) -> project.Vehicle:
    fields = dict(kind="small-plane", what="a small plane", source="derive/model.py", controls=CONTROLS,
                  parameters=PARAMETERS, force_moment=force_moment, mass_inertia=mass_inertia)
    return project.Vehicle(**{**fields, **changes})


def form(kernel: project.Kernel) -> list[tuple]:
    """What the Rust side reads of a kernel: its arguments' names, labels, units."""
    return [(a.name, a.row_labels, a.row_units, a.col_labels) for a in (*kernel.inputs, *kernel.outputs)]


def run(*argv: str, vehicles=(), kernels=()) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = project.run(vehicles, kernels, list(argv), script="derive/model.py")
    return code, out.getvalue(), err.getvalue()


class TemporaryDirectory(unittest.TestCase):
    def setUp(self) -> None:
        self.directory = Path(tempfile.mkdtemp())
        self.addCleanup(shutil.rmtree, self.directory)

    def argv(self, *extra: str) -> tuple[str, ...]:
        return ("--out", str(self.directory / "ir"), "--registry", str(self.directory / "src" / "registry.rs"), *extra)


class VehicleKernelsTest(unittest.TestCase):
    def test_a_small_vehicle_has_the_kernels_in_the_trainers_form(self) -> None:
        """The same arguments, labels and units as the trainer's kernels, but
        for the names of the controls (the parameters are the same three)."""
        kernels = project.vehicle_kernels(small())
        self.assertEqual([k.name for k in kernels], [f"small_plane_{s}" for s in SUFFIXES])
        as_trainer = {"de": "elevatorDeflection", "da": "aileronDeflection", "dr": "rudderDeflection",
                      "dt": "throttle"}
        for kernel, suffix in zip(kernels, SUFFIXES):
            with self.subTest(kernel=kernel.name):
                ours = [(name, *(tuple(as_trainer.get(s, s) for s in labels) for labels in rest))
                        for name, *rest in form(kernel)]
                self.assertEqual(ours, form(KERNELS_BY_NAME[f"trainer_{suffix}"]))

    def test_the_kernels_export_and_evaluate(self) -> None:
        for kernel in project.vehicle_kernels(small()):
            with self.subTest(kernel=kernel.name):
                function = kernel.build()
                ir = function_to_ir(function, name=kernel.name, doc=kernel.doc, source=kernel.source,
                                    inputs=kernel.inputs, outputs=kernel.outputs)
                self.assertEqual(ir["source"], "derive/model.py")
                self.assertIsNone(kernel.cargo_feature)  # a user's crate declares no features
        xdot = project.vehicle_kernels(small())[0].build()
        x = [15.0, 0.0, 1.0, 0, 0, 0, 0, 0.05, 0, 0, 0, -100.0]
        value = np.array(xdot(x, [0.0, 0, 0, 0.5], [0.03, 1.5, 9.80665])).ravel()
        self.assertTrue(np.all(np.isfinite(value)))

    def test_the_parameters_force_and_moment_read_are_those_before_mass_and_g(self) -> None:
        kernels = {k.name: k for k in project.vehicle_kernels(small())}
        self.assertEqual(kernels["small_plane_force_moment"].inputs[2].row_labels, ("CD0",))
        self.assertEqual(kernels["small_plane_fused"].inputs[2].row_labels, ("CD0", "mass", "g"))
        self.assertEqual(kernels["small_plane_wgs84_trim"].inputs[0].row_labels, ("theta", "dt", "de"))

    def test_a_function_reading_what_it_is_not_given_is_named(self) -> None:
        def greedy(air, u, p):
            return ca.vertcat(p["mass"], 0, 0), ca.SX.zeros(3)
        with self.assertRaisesRegex(project.DescriptionError, r"`force_moment` reads the parameter 'mass'"):
            project.vehicle_kernels(small(force_moment=greedy))[0].build()

    def test_a_force_of_the_wrong_shape_is_named(self) -> None:
        with self.assertRaisesRegex(project.DescriptionError, r"returned a force \(X, Y, Z N\) of shape 2 × 1"):
            project.vehicle_kernels(small(force_moment=lambda air, u, p: (ca.SX.zeros(2), ca.SX.zeros(3))))[0].build()
        with self.assertRaisesRegex(project.DescriptionError, r"`mass_inertia` must return \(mass, InertiaTensor\)"):
            project.vehicle_kernels(small(mass_inertia=lambda p: p["mass"]))[0].build()


class TrainerTest(unittest.TestCase):
    """The trainer is a Vehicle too: vehicle_kernels of its description are
    its kernels of ir/, byte for byte, once given the cargo feature the
    registry places them behind (features.py)."""

    def test_its_vehicle_kernels_are_its_ir(self) -> None:
        a = next(a for a in daveml_aircraft.aircraft() if a.kind == "trainer")
        kernels = project.vehicle_kernels(a.vehicle(), a.naming())
        self.assertEqual([k.name for k in kernels], [f"trainer_{s}" for s in SUFFIXES])
        for kernel in kernels:
            with self.subTest(kernel=kernel.name):
                ir = function_to_ir(kernel.build(), name=kernel.name, doc=kernel.doc, source=kernel.source,
                                    inputs=kernel.inputs, outputs=kernel.outputs,
                                    cargo_feature=KERNELS_BY_NAME[kernel.name].cargo_feature)
                expected = (REPOSITORY / "ir" / f"{kernel.name}.json").read_text(encoding="utf-8")
                self.assertEqual(ir_to_json(ir), expected)

    def test_its_default_naming_changes_the_words_only(self) -> None:
        a = next(a for a in daveml_aircraft.aircraft() if a.kind == "trainer")
        for plain, own in zip(project.vehicle_kernels(a.vehicle()), project.vehicle_kernels(a.vehicle(), a.naming())):
            self.assertEqual((plain.name, form(plain)), (own.name, form(own)))

    def test_its_description(self) -> None:
        v = next(a for a in daveml_aircraft.aircraft() if a.kind == "trainer").vehicle()
        self.assertEqual(v.roles, {"elevator": "elevatorDeflection", "aileron": "aileronDeflection",
                                   "rudder": "rudderDeflection", "throttle": "throttle"})
        self.assertEqual(v.parameter_names, ("CD0", "mass", "g"))
        self.assertEqual([q.source for q in v.parameters][-1], "standard gravity g0")


class DescriptionErrorTest(unittest.TestCase):
    def assert_error(self, pattern: str, **changes) -> None:
        with self.assertRaisesRegex(project.DescriptionError, pattern):
            small(**changes)

    def test_mass_and_g_are_required_last_in_their_units(self) -> None:
        cd0, mass, g = PARAMETERS
        self.assert_error(r"Vehicle 'small-plane': `parameters` has no 'mass' \(kg\)", parameters=(cd0, g))
        self.assert_error(r"`parameters` has no 'g' \(m/s²\)", parameters=(cd0, mass))
        self.assert_error(r"parameter 'mass' must be in 'kg', not 'g'",
                          parameters=(cd0, project.Parameter("mass", "g", 1500.0, "scales"), g))
        self.assert_error(r"must end with 'mass' then 'g' \(they are in the order mass, CD0, g\)",
                          parameters=(mass, cd0, g))
        self.assert_error(r"parameter 'mass': `default` must be positive",
                          parameters=(cd0, project.Parameter("mass", "kg", 0.0, "x"), g))

    def test_every_role_is_played_by_exactly_one_control(self) -> None:
        de, da, dr, dt = CONTROLS
        self.assert_error(r"no control plays the role 'rudder'", controls=(de, da, project.Control("dr", "rad"), dt))
        self.assert_error(r"the role 'elevator' is played by 'de' and 'canard'",
                          controls=(de, project.Control("canard", "rad", "elevator"), da, dr, dt))
        self.assert_error(r"`controls`: 'de' given more than once", controls=(de, de, da, dr, dt))
        with self.assertRaisesRegex(project.DescriptionError, r"Control 'flap': `role` 'flap' is not one of"):
            project.Control("flap", "rad", "flap")

    def test_a_bad_kind_is_named(self) -> None:
        for kind in ("Glider", "my_glider", "-glider", "glider-", "my--glider", "2glider", ""):
            with self.subTest(kind=kind):
                self.assert_error(rf"Vehicle {re.escape(repr(kind))}: `kind` must be lower case", kind=kind)
        self.assertEqual(small(kind="my-glider2").prefix, "my_glider2")

    def test_other_fields(self) -> None:
        self.assert_error(r"`what` must be one line", what="two\nlines")
        self.assert_error(r"`force_moment` must be a function", force_moment=None)
        with self.assertRaisesRegex(project.DescriptionError, r"Parameter 'x': `default` must be a finite number"):
            project.Parameter("x", "–", math.nan, "nowhere")
        with self.assertRaisesRegex(project.DescriptionError, r"`name` 'two words' is not a label"):
            project.Parameter("two words", "–", 1.0, "nowhere")


class FunctionKernelTest(TemporaryDirectory):
    def function(self) -> ca.Function:
        x = ca.SX.sym("x", 2)
        y = ca.vertcat(x[0] * x[1], ca.sin(x[0]))
        return ca.Function("f", [x], [y, ca.jacobian(y, x)], ["x"], ["y", "dy_dx"])

    def test_any_sx_function_exports(self) -> None:
        kernel = project.function_kernel(
            "my_kernel", "A product and a sine.", self.function(),
            inputs=[("x", ("a", "b"), ("m", "s"))],
            outputs=[("y", ("ab", "sin_a"), ("m·s", "–"), "the outputs"),
                     project.Argument("dy_dx", ("ab", "sin_a"), col_labels=("a", "b"))])
        code, out, _ = run("--out", str(self.directory), kernels=(kernel,))
        self.assertEqual(code, 0, out)
        text = (self.directory / "my_kernel.json").read_text(encoding="utf-8")
        self.assertIn('"row_units": ["m·s", "–"]', text)
        self.assertIn('"doc": "the outputs"', text)

    def test_an_mx_function_is_expanded(self) -> None:
        x = ca.MX.sym("x", 2)
        f = ca.Function("g", [x], [2 * x], ["x"], ["y"])
        kernel = project.function_kernel("doubled", "Twice x.", f, [("x", ("a", "b"), ("m", "m"))],
                                         [("y", ("a2", "b2"), ("m", "m"))])
        self.assertTrue(kernel.build().is_a("SXFunction"))

    def test_descriptions_that_do_not_fit_the_function_are_named(self) -> None:
        f = self.function()
        jacobian = project.Argument("dy_dx", ("ab", "sin_a"))
        cases = (
            (r"inputs described as \['u'\], the function's are \['x'\]", [("u", ("a", "b"), ("m", "s"))],
             [("y", ("p", "q"), ("m", "m")), jacobian]),
            (r"argument 'x' \(2 × 1\): 1 labels, expected one per row \(2\)", [("x", ("a",), ("m",))],
             [("y", ("p", "q"), ("m", "m")), jacobian]),
            (r"argument 'y' \(2 × 1\): 0 units, expected one per row \(2\)", [("x", ("a", "b"), ("m", "s"))],
             [("y", ("p", "q"), ()), jacobian]),
        )
        for pattern, inputs, outputs in cases:
            with self.subTest(pattern=pattern), self.assertRaisesRegex(project.DescriptionError, pattern):
                project.function_kernel("k", "doc", f, inputs, outputs)
        with self.assertRaisesRegex(project.DescriptionError, r"kernel 'My-kernel': the name must be lower case"):
            project.function_kernel("My-kernel", "doc", f, [], [])


class MainTest(TemporaryDirectory):
    def test_write_then_check_is_clean(self) -> None:
        code, out, err = run(*self.argv(), vehicles=(small(),))
        self.assertEqual(code, 0, err)
        self.assertEqual(sorted(p.name for p in (self.directory / "ir").iterdir()),
                         sorted(f"small_plane_{s}.json" for s in SUFFIXES))
        self.assertTrue((self.directory / "src" / "registry.rs").is_file())
        self.assertEqual(run(*self.argv("--check"), vehicles=(small(),))[0], 0)

    def test_check_names_each_file_that_would_change_and_writes_nothing(self) -> None:
        run(*self.argv(), vehicles=(small(),))
        target = self.directory / "ir" / "small_plane_xdot.json"
        registry = self.directory / "src" / "registry.rs"
        target.write_text("{}\n", encoding="utf-8")
        registry.write_text("// edited\n", encoding="utf-8")
        code, out, _ = run(*self.argv("--check"), vehicles=(small(),))
        self.assertEqual(code, 1)
        self.assertIn(f"out of date: {target}", out)
        self.assertIn(f"out of date: {registry}", out)
        self.assertEqual(target.read_text(encoding="utf-8"), "{}\n")
        self.assertEqual(registry.read_text(encoding="utf-8"), "// edited\n")

    def test_a_changed_vehicle_is_out_of_date(self) -> None:
        run(*self.argv(), vehicles=(small(),))
        changed = small(what="a smaller plane")
        code, out, _ = run(*self.argv("--check"), vehicles=(changed,))
        self.assertEqual(code, 1)
        self.assertIn(f"out of date: {self.directory / 'ir' / 'small_plane_xdot.json'}", out)
        self.assertIn(f"out of date: {self.directory / 'src' / 'registry.rs'}", out)

    def test_stale_files_are_reported_then_removed(self) -> None:
        run(*self.argv(), vehicles=(small(),))
        stale = self.directory / "ir" / "retired_kernel.json"
        stale.write_text("{}\n", encoding="utf-8")
        code, out, _ = run(*self.argv("--check"), vehicles=(small(),))
        self.assertEqual(code, 1)
        self.assertIn(f"no kernel produces: {stale}", out)
        self.assertTrue(stale.exists())
        self.assertEqual(run(*self.argv(), vehicles=(small(),))[0], 0)
        self.assertFalse(stale.exists())

    def test_usage_errors_exit_2_with_one_line(self) -> None:
        for argv in ((), ("--out", str(self.directory)), ("--bogus",)):
            code, _, err = run(*argv, vehicles=(small(),))
            self.assertEqual(code, 2, argv)
            self.assertEqual(len(err.strip().splitlines()), 1, err)
        code, _, err = run(*self.argv(), vehicles=(small(), small()))
        self.assertEqual(code, 2)
        self.assertIn("more than one kernel is named 'small_plane_earth_parameters'", err)

    def test_wrong_casadi_version_exits_2(self) -> None:
        with mock.patch.object(project, "CASADI_VERSION", "0.0.1"):
            code, _, err = run(*self.argv(), vehicles=(small(),))
        self.assertEqual(code, 2)
        self.assertIn(f"casadi {ca.__version__} found, 0.0.1 required", err)

    def test_a_failed_export_writes_nothing(self) -> None:
        broken = small(force_moment=lambda air, u, p: (ca.SX.zeros(3), ca.SX.zeros(2)))
        code, _, err = run(*self.argv(), vehicles=(broken,))
        self.assertEqual(code, 1)
        self.assertIn("building kernel 'small_plane_xdot' (derive/model.py) raised DescriptionError", err)
        self.assertFalse((self.directory / "ir").exists())
        self.assertFalse((self.directory / "src").exists())

    def test_main_exits_with_the_code(self) -> None:
        with contextlib.redirect_stdout(io.StringIO()), self.assertRaises(SystemExit) as stop:
            project.main(vehicles=(small(),), argv=list(self.argv("--list")))
        self.assertEqual(stop.exception.code, 0)


def rust_string_value(literal: str) -> str:
    """The text of a Rust string literal (the escapes rust_string writes)."""
    assert literal.startswith('"') and literal.endswith('"'), literal
    return re.sub(r'\\(u\{([0-9a-f]+)\}|.)', lambda m: chr(int(m.group(2), 16)) if m.group(2) else
                  {"n": "\n", "r": "\r", "t": "\t", "0": "\0"}.get(m.group(1), m.group(1)), literal[1:-1])


def parse_registry(text: str) -> list[dict]:
    """The blocks of a registry file, each field as its text."""
    blocks = []
    for match in re.finditer(r"    /// ([^\n]*)\n    (\w+) \{\n(.*?)\n    \}\n", text, re.S):
        doc, variant, body = match.groups()
        block = {"doc": doc, "variant": variant}
        kernels = re.search(r"        kernels: \{\n(.*?)\n        \},", body, re.S)
        block["kernels"] = dict(re.findall(r"            (\w+): (\w+),", kernels.group(1)))
        for key, value in re.findall(r"^        (\w+): (.*),$", body.replace(kernels.group(0), ""), re.M):
            block[key] = value
        blocks.append(block)
    return blocks


def rust_list(value: str) -> list[str]:
    assert value.startswith("[") and value.endswith("]"), value
    return re.findall(r'"(?:[^"\\]|\\.)*"|[^,\s][^,]*', value[1:-1])


class RegistryTextTest(unittest.TestCase):
    def test_the_blocks_say_what_the_vehicles_are(self) -> None:
        other = small(kind="my-glider", what='a "quoted" \\ glider', source="derive/other.py",
                      parameters=(project.Parameter("mass", "kg", 0.1 + 0.2, "a sum"), PARAMETERS[2]))
        text = project.registry_text((small(), other), "derive/model.py")
        lines = text.splitlines()
        self.assertEqual(lines[0],
                         "// @generated by flightgen-derive from derive/model.py (scripts/regen) — do not edit.")
        self.assertEqual(lines[1], "//! The vehicle kinds of this crate (derive/model.py): what")
        self.assertIn("flightgen::registry! {", lines)
        self.assertEqual(lines[-1], "}")
        first, second = parse_registry(text)
        self.assertEqual(first["variant"], "SmallPlane")
        self.assertEqual(first["doc"], '`kind = "small-plane"`: a small plane.')
        self.assertEqual((first["vehicle"], first["model"]), ("SmallPlaneVehicle", "SmallPlaneModel"))
        self.assertEqual(rust_string_value(first["kind"]), "small-plane")
        self.assertEqual(rust_string_value(first["source"]), "derive/model.py")
        self.assertEqual(first["kernels"], {s: f"small_plane_{s}" for s in SUFFIXES})
        self.assertEqual([rust_string_value(r) for r in rust_list(first["roles"])], ["de", "da", "dr", "dt"])
        self.assertEqual([float(d) for d in rust_list(first["defaults"])], [q.default for q in PARAMETERS])
        self.assertEqual([rust_string_value(s) for s in rust_list(first["default_sources"])],
                         [q.source for q in PARAMETERS])
        self.assertEqual(second["variant"], "MyGlider")
        self.assertEqual(rust_string_value(second["what"]), 'a "quoted" \\ glider')
        self.assertEqual(float(rust_list(second["defaults"])[0]), 0.1 + 0.2)  # repr round-trips
        self.assertEqual(second["kernels"]["xdot"], "my_glider_xdot")

    def test_rust_strings_escape_what_rust_would_read_otherwise(self) -> None:
        for text in ('plain', 'q"uote', 'back\\slash', 'new\nline', 'tab\t', 'bell\a', 'm/s² ·'):
            with self.subTest(text=text):
                literal = project.rust_string(text)
                self.assertNotIn("\n", literal)
                self.assertEqual(rust_string_value(literal), text)

    def test_the_script_path_falls_back_to_the_vehicles_source(self) -> None:
        # Under unittest, __main__ is a module run with -m: no script.
        self.assertEqual(project.script_path((small(source="derive/elsewhere.py"),)), "derive/elsewhere.py")


def template_module(kind: str = "glider") -> types.ModuleType:
    """cli/template/derive/model.py as `flightgen new` writes it."""
    module = types.ModuleType("model")
    exec(compile(TEMPLATE.read_text(encoding="utf-8").replace("__KIND__", kind), str(TEMPLATE), "exec"),
         module.__dict__)
    return module


def newton(function: ca.Function, z: list[float], *rest: list[float]) -> tuple[np.ndarray, list]:
    """The root of the first output over z, by Newton on its Jacobian (the second output)."""
    z = np.array(z, dtype=float)
    for _ in range(30):
        r, jacobian, *_ = function(z, *rest)
        step = np.linalg.solve(np.array(jacobian), -np.array(r).ravel())
        z = z + step
        if np.linalg.norm(step) < 1e-13:
            break
    return z, function(z, *rest)


class TemplateTest(TemporaryDirectory):
    def test_the_kind_comes_from_one_constant(self) -> None:
        text = TEMPLATE.read_text(encoding="utf-8")
        self.assertEqual(text.count("__KIND__"), 1)
        self.assertIn('\nKIND = "__KIND__"\n', text)
        self.assertTrue(text.rstrip().endswith("project.main(vehicles=(VEHICLE,))"))
        self.assertEqual(template_module("my-plane").VEHICLE.prefix, "my_plane")

    def test_it_exports(self) -> None:
        model = template_module()
        code, out, err = run(*self.argv(), vehicles=(model.VEHICLE,))
        self.assertEqual(code, 0, err)
        self.assertEqual(len(list((self.directory / "ir").glob("glider_*.json"))), len(SUFFIXES))
        (block,) = parse_registry((self.directory / "src" / "registry.rs").read_text(encoding="utf-8"))
        self.assertEqual(block["variant"], "Glider")
        self.assertEqual([rust_string_value(r) for r in rust_list(block["roles"])],
                         ["elevator", "aileron", "rudder", "throttle"])

    def test_it_trims_in_level_flight_with_stable_modes(self) -> None:
        model = template_module()
        kernels = {k.name: k for k in project.vehicle_kernels(model.VEHICLE)}
        p = [q.default for q in model.PARAMETERS]
        z, (r, _, x) = newton(kernels["glider_trim_steady"].build(), [0.05, 0, 0, 0, 0, 0.2],
                              [30.0, 1000.0, 0.0, 0.0, 0.0], p)
        self.assertLess(np.linalg.norm(np.array(r)), 1e-9)
        alpha, elevator, throttle = math.degrees(z[0]), math.degrees(z[2]), z[5]
        self.assertLess(abs(alpha), 10.0)
        self.assertTrue(0.0 <= throttle <= 1.0, throttle)
        self.assertLess(abs(elevator), 10.0)
        _, a, _ = kernels["glider_fused"].build()(np.array(x).ravel(), z[2:], p)
        # u v w p q r φ θ: every mode decays (ψ and the position are neutral).
        eigenvalues = np.linalg.eigvals(np.array(a)[:8, :8])
        self.assertTrue(np.all(eigenvalues.real < 0.0), eigenvalues)

    def test_it_trims_over_wgs84(self) -> None:
        model = template_module()
        trim = {k.name: k for k in project.vehicle_kernels(model.VEHICLE)}["glider_wgs84_trim"].build()
        c = [0.8, 0.1, 1000.0, 30.0, 0.0, 0.0, 0.0]
        z, (r, _, _) = newton(trim, [0.08, 0.2, 0.0], c, [q.default for q in model.PARAMETERS])
        self.assertLess(np.linalg.norm(np.array(r)), 1e-9)
        self.assertTrue(0.0 <= z[1] <= 1.0, z)


class PackageTest(TemporaryDirectory):
    def test_the_casadi_pins_agree(self) -> None:
        with (DERIVE / "pyproject.toml").open("rb") as f:
            pyproject = tomllib.load(f)
        self.assertEqual(pyproject["project"]["dependencies"], [f"casadi=={CASADI_VERSION}"])
        from flightgen_derive import __main__ as cli
        self.assertEqual(cli.required_casadi_version(), CASADI_VERSION)

    def test_every_package_is_distributed(self) -> None:
        with (DERIVE / "pyproject.toml").open("rb") as f:
            packages = tomllib.load(f)["tool"]["setuptools"]["packages"]
        found = sorted(".".join(p.parent.relative_to(DERIVE).parts) for p in (DERIVE / "flightgen_derive").rglob(
            "__init__.py"))
        self.assertEqual(sorted(packages), found)

    def test_the_public_api_needs_no_file_of_the_repository(self) -> None:
        """The package alone, as pip installs it: the template exports."""
        shutil.copytree(DERIVE / "flightgen_derive", self.directory / "site" / "flightgen_derive",
                        ignore=shutil.ignore_patterns("__pycache__"))
        model = self.directory / "project" / "derive" / "model.py"
        model.parent.mkdir(parents=True)
        model.write_text(TEMPLATE.read_text(encoding="utf-8").replace("__KIND__", "glider"), encoding="utf-8")
        child = subprocess.run(
            [sys.executable, "-I", "-c", "import runpy, sys; sys.path.insert(0, sys.argv[1]); "
             "sys.argv = sys.argv[2:]; runpy.run_path(sys.argv[0], run_name='__main__')",
             str(self.directory / "site"), str(model), "--out", "ir", "--registry", "src/registry.rs"],
            cwd=self.directory / "project", capture_output=True, text=True)
        self.assertEqual(child.returncode, 0, child.stderr)
        self.assertEqual(len(list((self.directory / "project" / "ir").glob("glider_*.json"))), len(SUFFIXES))
        self.assertTrue((self.directory / "project" / "src" / "registry.rs").is_file())


if __name__ == "__main__":
    unittest.main()
