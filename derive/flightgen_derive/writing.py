"""Writing generated files: each atomically and only when it changes, and
the `--check` that writes nothing and names every file that would change.

Shared by the repository's command line (`python -m flightgen_derive`), its
one-file generators and a user's `derive/model.py` (`project.main`), so
that all of them fail, check and write the same way. Reads no repository
file: the installed package uses it too.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, NoReturn, Sequence

from .ir_export import ExportError, function_to_ir, ir_to_json
from .kernel import Kernel

EXIT_DIFFERENT = 1
EXIT_USAGE = 2


class OneLineArgumentParser(argparse.ArgumentParser):
    """A usage error is one line on stderr and exit code 2."""

    def __init__(self, *args, program: str, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.program = program

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{self.program}: error: {message} (see --help)\n")


def write_atomically(path: Path, text: str) -> None:
    # A temporary file in the same directory, so os.replace is a rename on one
    # file system and a reader never sees a half-written file.
    descriptor, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8", newline="\n") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        # mkstemp makes the file private (0600); the result gets the mode an
        # ordinary write would give it.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def read_or_none(path: Path) -> str | None:
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return None


@dataclass(frozen=True)
class Exported:
    kernel: Kernel
    file_name: str
    text: str
    n_instructions: int
    output_nnz: tuple[tuple[str, int], ...]


def export(kernel: Kernel) -> Exported:
    function = kernel.build()
    ir = function_to_ir(
        function, name=kernel.name, doc=kernel.doc, source=kernel.source,
        inputs=kernel.inputs, outputs=kernel.outputs, cargo_feature=kernel.cargo_feature,
    )
    nnz = tuple((output["name"], len(output["row"])) for output in ir["outputs"])
    return Exported(kernel, f"{kernel.name}.json", ir_to_json(ir), len(ir["instructions"]), nnz)


def export_all(kernels: Sequence[Kernel], program: str,
               export_one: Callable[[Kernel], Exported] = export) -> list[Exported] | None:
    """Every kernel exported, or None once one fails, after naming it on
    stderr: then nothing may be written, so that files never mix runs."""
    exported = []
    for kernel in kernels:
        try:
            exported.append(export_one(kernel))
        except ExportError as error:
            print(f"{program}: error: {error}; nothing written", file=sys.stderr)
            return None
        except Exception as error:  # a bug in a kernel's equations: name the kernel
            traceback.print_exc(file=sys.stderr)
            print(f"{program}: error: building kernel {kernel.name!r} ({kernel.source}) raised "
                  f"{type(error).__name__}: {error}; nothing written (traceback above)", file=sys.stderr)
            return None
    return exported


def ir_changes(out: Path, exported: Sequence[Exported], full: bool) -> tuple[list[tuple[Path, str]], list[Path]]:
    """(the IR files whose text would change, with that text; the `*.json`
    of `out` that no kernel produces). Only a full run knows every file the
    kernels produce, so only a full run finds stale ones."""
    changed = [(out / e.file_name, e.text) for e in exported if read_or_none(out / e.file_name) != e.text]
    produced = {e.file_name for e in exported}
    stale = [] if not full or not out.is_dir() else sorted(
        path for path in out.glob("*.json") if path.name not in produced
    )
    return changed, stale


def report(exported: Sequence[Exported], changed: Sequence[tuple[Path, str]], check: bool) -> None:
    """One line per kernel: its size and whether its file changes."""
    changed_names = {path.name for path, _ in changed}
    for e in exported:
        nnz = ", ".join(f"{name} nnz {count}" for name, count in e.output_nnz)
        state = ("would change" if check else "written") if e.file_name in changed_names else "unchanged"
        print(f"{e.kernel.name}: {e.n_instructions} instructions, {nnz}; {state}")


def apply(changed: Sequence[tuple[Path, str]], stale: Sequence[Path], check: bool) -> int:
    """Write the changed files and remove the stale ones; with `check`,
    only name them and return EXIT_DIFFERENT if there are any."""
    if check:
        for path, _ in changed:
            print(f"out of date: {path}")
        for path in stale:
            print(f"no kernel produces: {path}")
        return EXIT_DIFFERENT if changed or stale else 0
    for path, text in changed:
        path.parent.mkdir(parents=True, exist_ok=True)
        write_atomically(path, text)
    for path in stale:
        path.unlink()
        print(f"removed {path}: no kernel produces it")
    return 0
