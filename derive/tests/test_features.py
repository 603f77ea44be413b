"""The cargo feature each kernel of the registry sits behind (features.py):
every kernel has one, by its family (a user's own kernels have none:
test_project.py)."""

import unittest

import casadi as ca

from flightgen_derive import control_laws, features, kernels
from flightgen_derive.ir_export import ArgumentInfo, function_to_ir
from flightgen_derive.kernel import FUNCTION_OPTIONS


class Families(unittest.TestCase):
    def test_every_registry_kernel_is_in_the_family_of_its_derivation(self):
        by_name = {k.name: k.cargo_feature for k in kernels.KERNELS}
        self.assertEqual(by_name["rigid_body_fused"], "rigid-body")
        self.assertEqual(by_name["aircraft_rk4_step_jacobians"], "aircraft")
        self.assertEqual(by_name["f16_wgs84_trim"], "f16")
        self.assertEqual(by_name["earth_wgs84_output_jacobians"], "earth")
        self.assertEqual(by_name["table_dlda"], "tables")
        self.assertEqual(by_name["nesc_f16_fused"], "daveml")
        self.assertEqual(by_name["trainer_wgs84_trim"], "daveml")
        self.assertNotIn(None, by_name.values())

    def test_the_control_laws_and_their_jacobians_are_one_family(self):
        laws = control_laws.names()
        self.assertTrue(laws)
        by_name = {k.name: k.cargo_feature for k in kernels.KERNELS}
        for law in laws:
            self.assertEqual((by_name[law], by_name[f"{law}_jacobian"]), ("control-laws", "control-laws"), law)

    def test_a_prefix_is_a_prefix_of_whole_words_only(self):
        # nesc_f16_* ends in f16_ but is a DAVE-ML model, not the Stevens & Lewis F-16.
        self.assertEqual(features.feature_of("nesc_f16_xdot", frozenset()), "daveml")
        self.assertEqual(features.feature_of("f16_xdot", frozenset()), "f16")


class Written(unittest.TestCase):
    def test_the_ir_names_the_feature_after_the_source_and_only_when_there_is_one(self):
        x = ca.SX.sym("x")
        function = ca.Function("k", [x], [2 * x], ["x"], ["y"], FUNCTION_OPTIONS)
        arguments = dict(name="k", doc="d", source="s", inputs=[ArgumentInfo("x", "x")],
                         outputs=[ArgumentInfo("y", "y")])
        with_feature = function_to_ir(function, cargo_feature="wings", **arguments)
        keys = list(with_feature)
        self.assertEqual(keys[keys.index("source") + 1], "cargo_feature")
        self.assertEqual(with_feature["cargo_feature"], "wings")
        self.assertNotIn("cargo_feature", function_to_ir(function, **arguments))


if __name__ == "__main__":
    unittest.main()
