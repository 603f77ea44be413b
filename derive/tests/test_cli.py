"""python -m flightgen_derive: writing, --check, --only, usage errors, atomicity."""

from __future__ import annotations

import contextlib
import io
import shutil
import tempfile
import unittest
from pathlib import Path
from unittest import mock

from flightgen_derive import __main__ as cli
from flightgen_derive.ir_export import ExportError

ONE = "rigid_body_dxdot_du"
TWO = "rigid_body_xdot"


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = cli.main(list(argv))
        except SystemExit as exit_:
            code = int(exit_.code or 0)
    return code, out.getvalue(), err.getvalue()


class CliTest(unittest.TestCase):
    def setUp(self) -> None:
        self.directory = Path(tempfile.mkdtemp())
        self.addCleanup(shutil.rmtree, self.directory)

    def test_write_then_check_is_clean(self) -> None:
        code, out, _ = run("--out", str(self.directory), "--only", ONE, TWO)
        self.assertEqual(code, 0)
        self.assertIn(f"{ONE}: ", out)
        self.assertEqual(sorted(p.name for p in self.directory.iterdir()), [f"{ONE}.json", f"{TWO}.json"])
        self.assertEqual(run("--out", str(self.directory), "--only", ONE, TWO, "--check")[0], 0)

    def test_check_reports_changed_and_writes_nothing(self) -> None:
        run("--out", str(self.directory), "--only", ONE)
        target = self.directory / f"{ONE}.json"
        target.write_text("{}\n", encoding="utf-8")
        code, out, _ = run("--out", str(self.directory), "--only", ONE, "--check")
        self.assertEqual(code, 1)
        self.assertIn(f"out of date: {target}", out)
        self.assertEqual(target.read_text(encoding="utf-8"), "{}\n")

    def test_check_reports_files_no_kernel_produces(self) -> None:
        with mock.patch.object(cli, "KERNELS", (cli.KERNELS_BY_NAME[ONE],)):
            run("--out", str(self.directory))
            stale = self.directory / "retired_kernel.json"
            stale.write_text("{}\n", encoding="utf-8")
            code, out, _ = run("--out", str(self.directory), "--check")
            self.assertEqual(code, 1)
            self.assertIn(f"no kernel produces: {stale}", out)
            self.assertTrue(stale.exists())

    def test_failed_export_writes_nothing(self) -> None:
        real_export = cli.export

        def failing(kernel: cli.Kernel) -> cli.Exported:
            if kernel.name == TWO:
                raise ExportError(f"{TWO}: instruction 3 (erf): op not supported")
            return real_export(kernel)

        with mock.patch.object(cli, "export", failing):
            code, _, err = run("--out", str(self.directory), "--only", ONE, TWO)
        self.assertEqual(code, 1)
        self.assertIn("nothing written", err)
        self.assertEqual(list(self.directory.iterdir()), [])

    def test_usage_errors_exit_2_with_one_line(self) -> None:
        for argv in ((), ("--out", str(self.directory), "--only", "no_such_kernel"), ("--bogus",)):
            code, _, err = run(*argv)
            self.assertEqual(code, 2, argv)
            self.assertEqual(len(err.strip().splitlines()), 1, err)

    def test_wrong_casadi_version_exits_2(self) -> None:
        with mock.patch.object(cli, "required_casadi_version", return_value="0.0.1"):
            code, _, err = run("--list")
        self.assertEqual(code, 2)
        self.assertIn("0.0.1 required", err)
        self.assertIn(f"casadi {cli.ca.__version__} found", err)

    def test_list(self) -> None:
        code, out, _ = run("--list")
        self.assertEqual(code, 0)
        self.assertEqual(len(out.splitlines()), len(cli.KERNELS))

    def test_pinned_version_is_read_from_requirements(self) -> None:
        self.assertRegex(cli.required_casadi_version(), r"^\d+\.\d+\.\d+$")


if __name__ == "__main__":
    unittest.main()
