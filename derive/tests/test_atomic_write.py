"""Writing IR files: a failed or interrupted write leaves the previous file intact.

`write_atomically` writes a temporary file in the target's directory and
renames it over the target. These tests make each step fail (the write, the
fsync, the rename, an interrupt between them) and check that the old contents
survive byte for byte and no temporary file is left behind; and that a kernel
whose build raises is named in the error and nothing at all is written.
"""

from __future__ import annotations

import contextlib
import io
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path
from unittest import mock

from flightgen_derive import __main__ as cli

OLD = '{"old": true}\n'
NEW = '{"new": true}\n' * 1000


class WriteAtomicallyTest(unittest.TestCase):
    def setUp(self) -> None:
        self.directory = Path(tempfile.mkdtemp())
        self.addCleanup(shutil.rmtree, self.directory)
        self.target = self.directory / "kernel.json"
        self.target.write_text(OLD, encoding="utf-8")

    def assert_untouched(self) -> None:
        self.assertEqual(self.target.read_text(encoding="utf-8"), OLD)
        self.assertEqual(sorted(p.name for p in self.directory.iterdir()), ["kernel.json"])

    def test_success_replaces_the_file(self) -> None:
        cli.write_atomically(self.target, NEW)
        self.assertEqual(self.target.read_text(encoding="utf-8"), NEW)
        self.assertEqual(sorted(p.name for p in self.directory.iterdir()), ["kernel.json"])

    def test_failing_fsync_leaves_the_old_file(self) -> None:
        with mock.patch.object(cli.os, "fsync", side_effect=OSError(28, "No space left on device")):
            with self.assertRaises(OSError):
                cli.write_atomically(self.target, NEW)
        self.assert_untouched()

    def test_failing_rename_leaves_the_old_file(self) -> None:
        with mock.patch.object(cli.os, "replace", side_effect=PermissionError(13, "Permission denied")):
            with self.assertRaises(PermissionError):
                cli.write_atomically(self.target, NEW)
        self.assert_untouched()

    def test_interrupt_before_the_rename_leaves_the_old_file(self) -> None:
        # Ctrl-C (a BaseException, not an Exception) between write and rename.
        with mock.patch.object(cli.os, "replace", side_effect=KeyboardInterrupt):
            with self.assertRaises(KeyboardInterrupt):
                cli.write_atomically(self.target, NEW)
        self.assert_untouched()

    def test_failing_write_leaves_the_old_file(self) -> None:
        real_fdopen = os.fdopen

        class FullDisk:
            """The stream of the temporary file; the disk fills after 10 characters."""

            def __init__(self, stream) -> None:
                self.stream = stream

            def __enter__(self):
                return self

            def __exit__(self, *exc) -> bool:
                self.stream.close()
                return False

            def write(self, text: str) -> int:
                self.stream.write(text[:10])
                raise OSError(28, "No space left on device")

        with mock.patch.object(cli.os, "fdopen", lambda *a, **k: FullDisk(real_fdopen(*a, **k))):
            with self.assertRaises(OSError):
                cli.write_atomically(self.target, NEW)
        self.assert_untouched()

    def test_a_writer_killed_before_the_rename_leaves_the_old_file(self) -> None:
        # A child process writes the whole new file and is killed (SIGKILL:
        # no cleanup runs) at the worst moment, just before the rename.
        script = (
            "import os, signal, sys\n"
            "from pathlib import Path\n"
            "from flightgen_derive import __main__ as cli\n"
            "cli.os.replace = lambda *a: os.kill(os.getpid(), signal.SIGKILL)\n"
            "cli.write_atomically(Path(sys.argv[1]), 'x' * 1_000_000)\n"
        )
        derive_dir = Path(cli.__file__).resolve().parent.parent
        child = subprocess.run([sys.executable, "-c", script, str(self.target)], cwd=derive_dir)
        self.assertEqual(child.returncode, -signal.SIGKILL)
        self.assertEqual(self.target.read_text(encoding="utf-8"), OLD)
        # What is left is the dot-file temporary, which `ir/*.json` globs
        # (derive's stale check, codegen's directory reader) never match.
        leftovers = [p.name for p in self.directory.iterdir() if p.name != "kernel.json"]
        self.assertEqual(len(leftovers), 1, leftovers)
        self.assertTrue(leftovers[0].startswith(".kernel.json.") and leftovers[0].endswith(".tmp"), leftovers)
        self.assertEqual(sorted(p.name for p in self.directory.glob("*.json")), ["kernel.json"])


def run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(list(argv))
    return code, out.getvalue(), err.getvalue()


class FailingExportTest(unittest.TestCase):
    def setUp(self) -> None:
        self.directory = Path(tempfile.mkdtemp())
        self.addCleanup(shutil.rmtree, self.directory)

    def test_a_kernel_that_raises_is_named_and_nothing_is_written(self) -> None:
        one, two = "rigid_body_dxdot_du", "rigid_body_xdot"
        run("--out", str(self.directory), "--only", one, two)
        before = {p.name: p.read_bytes() for p in self.directory.iterdir()}
        # Make one file stale, so a write would happen if the export went on.
        (self.directory / f"{one}.json").write_text(OLD, encoding="utf-8")
        before[f"{one}.json"] = OLD.encode()
        kernel_class = type(cli.KERNELS_BY_NAME[two])
        with mock.patch.object(kernel_class, "build", autospec=True,
                               side_effect=ZeroDivisionError("float division by zero")):
            code, _, err = run("--out", str(self.directory), "--only", one, two)
        self.assertEqual(code, cli.EXIT_DIFFERENT)
        self.assertIn("ZeroDivisionError: float division by zero", err)
        self.assertIn(f"building kernel '{one}'", err)  # the first kernel built raises
        self.assertIn("nothing written", err)
        self.assertIn("Traceback", err)
        self.assertEqual({p.name: p.read_bytes() for p in self.directory.iterdir()}, before)


if __name__ == "__main__":
    unittest.main()
