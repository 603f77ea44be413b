"""The JSBSim import against JSBSim itself (jsbsim==1.3.3, the oracle):
aerodynamic force and moment at random states, mass properties after load,
the steady flight controls, the vehicles' kernels' Jacobians, the errors,
the data files in derive/jsbsim/. Skipped, saying so, without jsbsim."""

from __future__ import annotations

import shutil
import tempfile
import unittest
from pathlib import Path

import casadi as ca
import numpy as np

try:
    import jsbsim  # noqa: F401
    HAVE_JSBSIM = True
except ImportError:
    HAVE_JSBSIM = False

from flightgen_derive import project
from flightgen_derive.jsbsim import aircraft, data, oracle, reader, vehicle
from flightgen_derive.jsbsim.errors import JsbsimError
from flightgen_derive.jsbsim.importer import import_model
from flightgen_derive.jsbsim.oracle import quiet

SKIP = "jsbsim is not installed (pip install -r derive/requirements.txt): the JSBSim import's oracle is missing"
# Speed range (ft/s) of each aircraft's random states.
AIRCRAFT = {"SGS": (50.0, 150.0), "737": (250.0, 800.0), "c172p": (80.0, 200.0), "pa28": (80.0, 200.0),
            "f15": (300.0, 1500.0)}
STATES = 1000
TOLERANCE = 1e-9


_MODELS: dict[str, dict] = {}


def model_of(name: str) -> dict:
    if name not in _MODELS:
        _MODELS[name] = import_model(name, None, "1.3.3")
    return _MODELS[name]


@unittest.skipUnless(HAVE_JSBSIM, SKIP)
class AerodynamicsAgainstJsbsim(unittest.TestCase):
    """The force and moment JSBSim computed, at 1000 random states per aircraft."""

    def test_force_and_moment(self) -> None:
        for seed, (name, speed) in enumerate(AIRCRAFT.items()):
            with self.subTest(aircraft=name):
                model = model_of(name)
                aero = aircraft.aerodynamics(model)
                with quiet():
                    fdm = oracle.new_fdm(name)
                    samples = oracle.sample(fdm, aero, oracle.random_states(np.random.default_rng(seed), STATES, speed))
                errors = oracle.relative_errors(model, samples, oracle.evaluate(aero, samples))
                self.assertLess(errors.max(), TOLERANCE, f"{name}: worst relative error per axis {errors.max(axis=0)}")
                # The states cover ground effect (h/b from ~0) and its absence.
                self.assertGreater(np.ptp(samples["air"][:, 13]), 1.0)

    def test_a_wrong_model_is_seen(self) -> None:
        """The comparison is sharp: one coefficient changed by 1e-6 shows."""
        model = model_of("SGS")
        changed = {**model, "aerodynamics": {**model["aerodynamics"], "functions": [
            {**f, "expression": {"op": "product", "args": [f["expression"], {"value": 1 + 1e-6}]}}
            if f["name"] == "aero/coefficient/CLwbh" else f for f in model["aerodynamics"]["functions"]]}}
        aero = aircraft.aerodynamics(changed)
        with quiet():
            samples = oracle.sample(oracle.new_fdm("SGS"), aero,
                                    oracle.random_states(np.random.default_rng(9), 20, AIRCRAFT["SGS"]))
        self.assertGreater(oracle.relative_errors(changed, samples, oracle.evaluate(aero, samples)).max(), 1e-8)


@unittest.skipUnless(HAVE_JSBSIM, SKIP)
class MassAndControlsAgainstJsbsim(unittest.TestCase):
    def test_mass_properties_after_load(self) -> None:
        for name in AIRCRAFT:
            with self.subTest(aircraft=name), quiet():
                fdm = oracle.new_fdm(name)
                fdm.run_ic()
                for prop, value in model_of(name)["mass"]["inertia"].items():
                    expected = fdm[f"inertia/{prop}"]
                    self.assertLessEqual(abs(value - expected), 1e-12 * max(1.0, abs(expected)), prop)

    def test_steady_flight_controls(self) -> None:
        """Surface positions from the commands (no kinematic: run_ic does not move them)."""
        from flightgen_derive.jsbsim.steady_fcs import SteadyFcs
        for name in ("SGS", "737", "c172p", "pa28"):
            with self.subTest(aircraft=name):
                model = model_of(name)
                commands = {c: ca.SX.sym(c) for c in oracle.COMMANDS}
                fcs = SteadyFcs(model, commands, {}, lambda tree: self.fail(tree))
                air = ca.SX.sym("air", len(aircraft.AIR))
                fcs.props = aircraft.Properties(model, air, fcs.resolve)
                names = ["fcs/elevator-pos-rad", "fcs/left-aileron-pos-rad", "fcs/rudder-pos-rad"]
                f = ca.Function("fcs", [air, ca.vertcat(*commands.values())],
                                [ca.vertcat(*[fcs.resolve({"property": n, "at": "test:0"}) for n in names])])
                rng = np.random.default_rng(3)
                with quiet():
                    fdm = oracle.new_fdm(name)
                    for state in oracle.random_states(rng, 50, AIRCRAFT[name]):
                        state.update({c: rng.uniform(-1.3, 1.3) for c in oracle.COMMANDS})
                        for key, value in state.items():
                            fdm[key] = value
                        fdm.run_ic()
                        x = [fdm[p] * s for p, s in zip(oracle.AIR_PROPERTIES, oracle.AIR_SCALE)]
                        ours = np.array(f(x, [state[c] for c in oracle.COMMANDS])).ravel()
                        np.testing.assert_allclose(ours, [fdm[n] for n in names], rtol=1e-12, atol=1e-15)


def _central_differences(f: ca.Function, x: np.ndarray, u: np.ndarray, p: np.ndarray, which: int) -> np.ndarray:
    base = [x, u, p]
    columns = []
    for k in range(len(base[which])):
        step = 1e-6 * max(1.0, abs(base[which][k]))
        plus, minus = [b.copy() for b in base], [b.copy() for b in base]
        plus[which][k] += step
        minus[which][k] -= step
        columns.append((np.array(f(*plus)).ravel() - np.array(f(*minus)).ravel()) / (2 * step))
    return np.column_stack(columns)


@unittest.skipUnless(HAVE_JSBSIM, SKIP)
class VehicleKernels(unittest.TestCase):
    """The kernels of project.vehicle_kernels, and their exact Jacobians."""

    def test_jacobians_against_central_differences(self) -> None:
        rng = np.random.default_rng(5)
        for name, (low, high) in AIRCRAFT.items():
            with self.subTest(aircraft=name):
                v = vehicle.vehicle_of(model_of(name))
                kernels = {k.name: k for k in project.vehicle_kernels(v)}
                self.assertEqual(len(kernels), len(project.REGISTRY_KERNELS))
                xdot = kernels[f"{v.prefix}_xdot"].build()
                fused = kernels[f"{v.prefix}_fused"].build()
                p = np.array([q.default for q in v.parameters])
                for _ in range(3):
                    speed = rng.uniform(low, high) * 0.3048
                    x = np.array([speed, rng.uniform(-3, 3), rng.uniform(-3, 8), *rng.uniform(-0.3, 0.3, 3),
                                  *rng.uniform(-0.5, 0.5, 3), 0.0, 0.0, -rng.uniform(300, 3000)])
                    u = np.array([*rng.uniform(-0.1, 0.1, 3), rng.uniform(0, 1)])
                    _, dx, du = fused(x, u, p)
                    scale = 1e-5 * (1 + np.abs(np.array(dx)).max())
                    np.testing.assert_allclose(np.array(dx), _central_differences(xdot, x, u, p, 0), atol=scale)
                    np.testing.assert_allclose(np.array(du), _central_differences(xdot, x, u, p, 1), atol=scale)

    def test_controls_and_parameters(self) -> None:
        v = vehicle.vehicle_of(model_of("737"))
        self.assertEqual(v.kind, "jsbsim-737")
        self.assertEqual(v.roles, {"elevator": "elevator", "aileron": "aileron", "rudder": "rudder",
                                   "throttle": "throttle"})
        self.assertEqual(v.parameter_names, ("thrust_max_0", "thrust_max_1", "mass", "g"))
        self.assertAlmostEqual(v.parameters[0].default, 20000 * 4.4482216152605, places=6)  # CFM56 milthrust
        # JSBSim's mass is weight / 32.174049 slug (not the exact g0/ft), in kg.
        self.assertAlmostEqual(v.parameters[2].default, 107000 / 32.174049 * 14.593902937206364, places=6)


@unittest.skipUnless(HAVE_JSBSIM, SKIP)
class DataFiles(unittest.TestCase):
    def test_checked_in_files_are_a_fresh_import(self) -> None:
        for name in AIRCRAFT:
            with self.subTest(aircraft=name):
                self.assertEqual(data.path(name).read_text(encoding="utf-8"), data.text(model_of(name)),
                                 f"derive/jsbsim/{data.slug(name)}.json is stale: scripts/import-jsbsim {name}")

    def test_vehicle_from_the_file(self) -> None:
        self.assertEqual(vehicle.vehicle("737").parameter_names, vehicle.vehicle_of(model_of("737")).parameter_names)


@unittest.skipUnless(HAVE_JSBSIM, SKIP)
class Errors(unittest.TestCase):
    """Each error names the file, the line and the element."""

    def setUp(self) -> None:
        self.root = Path(tempfile.mkdtemp())
        self.addCleanup(shutil.rmtree, self.root)
        source = reader.find_root("SGS", None) / "aircraft" / "SGS" / "SGS.xml"
        (self.root / "aircraft" / "SGS").mkdir(parents=True)
        self.text = source.read_text(encoding="utf-8")

    def refused(self, old: str, new: str, closing: tuple[str, str] | None = None) -> JsbsimError:
        self.assertIn(old, self.text)
        text = self.text.replace(old, new, 1)
        if closing is not None:
            text = text.replace(*closing, 1)
        (self.root / "aircraft" / "SGS" / "SGS.xml").write_text(text, encoding="utf-8")
        with self.assertRaises(JsbsimError) as caught:
            import_model("SGS", self.root, "1.3.3")
        return caught.exception

    def test_unsupported_element(self) -> None:
        e = self.refused("<product>", "<fancy_product>", ("</product>", "</fancy_product>"))
        self.assertEqual((e.element, e.file), ("fancy_product", "aircraft/SGS/SGS.xml"))
        self.assertEqual(e.line, self.text[:self.text.index("<product>")].count("\n") + 1)

    def test_unknown_property(self) -> None:
        e = self.refused("<property>aero/beta-rad</property>", "<property>aero/no-such-thing</property>")
        self.assertEqual(e.element, "property")
        self.assertIn("aero/no-such-thing", str(e))

    def test_malformed_table(self) -> None:
        e = self.refused("0.0000	1.2030", "0.5000	1.2030")
        self.assertEqual(e.element, "tableData")
        self.assertIn("not increasing", str(e))

    def test_missing_included_file(self) -> None:
        e = self.refused("<aerodynamics>", '<aerodynamics file="nowhere">')
        self.assertEqual(e.element, "aerodynamics")
        self.assertIn("nowhere", str(e))


if __name__ == "__main__":
    unittest.main()


class Registration(unittest.TestCase):
    """An imported aircraft as a vehicle kind (registration.py): the rules
    of its aircraft file, and the checked-in files fresh."""

    def test_an_aircraft_file_is_a_model_file_of_its_kind(self) -> None:
        import tomllib
        from flightgen_derive.jsbsim import registration
        model = data.load("737")
        text = registration.aircraft_file(model)
        parsed = tomllib.loads(text)
        self.assertEqual(parsed["kind"], "jsbsim-737")
        self.assertEqual((parsed["limits"]["elevator_min"], parsed["limits"]["elevator_max"]), (-0.3, 0.3))
        self.assertEqual(parsed["flight_condition"]["altitude"], registration.DEFAULT_CONDITIONS["turbine_engine"][0])
        self.assertLess(parsed["limits"]["alpha_min"], 0.0)
        self.assertGreater(parsed["limits"]["alpha_max"], 0.2)
        for item in model["left_out"]:
            self.assertIn(f"#   left out: {item}", text)
        self.assertIn('jsbsim = "737"', registration.kind_entry(model))

    def test_the_travel_is_the_components_range_times_its_gain(self) -> None:
        from flightgen_derive.jsbsim import registration
        # c172p.xml's elevator: range −28 … 23, gain 0.01745 (degrees to radians).
        low, high = registration.travel(data.load("c172p"), "fcs/elevator-pos-rad")
        self.assertAlmostEqual(low, -28 * 0.01745, places=12)
        self.assertAlmostEqual(high, 23 * 0.01745, places=12)
        # 737.xml's: range ±0.3 rad, gain 1.
        self.assertEqual(registration.travel(data.load("737"), "fcs/elevator-pos-rad"), (-0.3, 0.3))

    def test_an_aircraft_without_thrust_is_no_kind_and_says_why(self) -> None:
        from flightgen_derive.jsbsim import registration
        self.assertIn("no engine", registration.why_not_a_kind(data.load("sgs")))
        self.assertIn("no thrust", registration.why_not_a_kind(data.load("pa28")))
        self.assertIsNone(registration.why_not_a_kind(data.load("737")))
