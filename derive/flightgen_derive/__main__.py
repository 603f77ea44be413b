"""Command line: build every kernel, export it as IR, write or check ir/*.json.

    python -m flightgen_derive --out DIR [--check] [--only NAME ...] [--list]

Exit codes: 0 success, 1 --check found differences or a kernel failed to
export, 2 usage error or wrong casadi version.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import NoReturn, Sequence

import casadi as ca

from .ir_export import ExportError, function_to_ir, ir_to_json
from .kernels import KERNELS, KERNELS_BY_NAME, Kernel

PROGRAM = "flightgen_derive"
REQUIREMENTS = Path(__file__).resolve().parent.parent / "requirements.txt"
EXIT_DIFFERENT = 1
EXIT_USAGE = 2


class OneLineArgumentParser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{PROGRAM}: error: {message} (see --help)\n")


def parse_arguments(argv: Sequence[str]) -> argparse.Namespace:
    parser = OneLineArgumentParser(prog=f"python -m {PROGRAM}", description=__doc__.splitlines()[0])
    parser.add_argument("--out", metavar="DIR", help="directory of the IR files (relative to the current directory)")
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 listing every IR file that would change")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="only these kernels")
    parser.add_argument("--list", action="store_true", help="list the kernels and exit")
    arguments = parser.parse_args(argv)
    if not arguments.list and arguments.out is None:
        parser.error("--out DIR is required")
    for name in arguments.only or []:
        if name not in KERNELS_BY_NAME:
            parser.error(f"unknown kernel {name!r}; --list shows the kernels")
    return arguments


def required_casadi_version() -> str:
    for line in REQUIREMENTS.read_text(encoding="utf-8").splitlines():
        requirement = line.split("#", 1)[0].strip()
        if requirement.startswith("casadi=="):
            return requirement[len("casadi=="):].strip()
    raise RuntimeError(f"{REQUIREMENTS} pins no casadi version")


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
        inputs=kernel.inputs, outputs=kernel.outputs,
    )
    nnz = tuple((output["name"], len(output["row"])) for output in ir["outputs"])
    return Exported(kernel, f"{kernel.name}.json", ir_to_json(ir), len(ir["instructions"]), nnz)


def write_atomically(path: Path, text: str) -> None:
    # A temporary file in the same directory, so os.replace is a rename on one
    # file system and a reader never sees a half-written file.
    descriptor, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8", newline="\n") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def read_or_none(path: Path) -> str | None:
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return None


def main(argv: Sequence[str]) -> int:
    arguments = parse_arguments(argv)
    required = required_casadi_version()
    if ca.__version__ != required:
        print(f"{PROGRAM}: error: casadi {ca.__version__} found, {required} required "
              f"(pinned in derive/requirements.txt)", file=sys.stderr)
        return EXIT_USAGE
    if arguments.list:
        for kernel in KERNELS:
            print(f"{kernel.name}: {kernel.doc}")
        return 0

    selected = [KERNELS_BY_NAME[name] for name in arguments.only] if arguments.only else list(KERNELS)
    exported = []
    for kernel in selected:
        try:
            exported.append(export(kernel))
        except ExportError as error:
            print(f"{PROGRAM}: error: {error}; nothing written", file=sys.stderr)
            return EXIT_DIFFERENT
        except Exception as error:  # a bug in a kernel's equations: name the kernel
            traceback.print_exc(file=sys.stderr)
            print(f"{PROGRAM}: error: building kernel {kernel.name!r} ({kernel.source}) raised "
                  f"{type(error).__name__}: {error}; nothing written (traceback above)", file=sys.stderr)
            return EXIT_DIFFERENT

    out = Path(arguments.out)
    if out.exists() and not out.is_dir():
        print(f"{PROGRAM}: error: --out {out} is not a directory", file=sys.stderr)
        return EXIT_USAGE
    changed = [e for e in exported if read_or_none(out / e.file_name) != e.text]
    produced = {e.file_name for e in exported}
    # Only a full run knows every file the kernels produce.
    stale = [] if arguments.only or not out.is_dir() else sorted(
        path for path in out.glob("*.json") if path.name not in produced
    )

    for e in exported:
        nnz = ", ".join(f"{name} nnz {count}" for name, count in e.output_nnz)
        state = ("would change" if arguments.check else "written") if e in changed else "unchanged"
        print(f"{e.kernel.name}: {e.n_instructions} instructions, {nnz}; {state}")

    if arguments.check:
        for e in changed:
            print(f"out of date: {out / e.file_name}")
        for path in stale:
            print(f"no kernel produces: {path}")
        return EXIT_DIFFERENT if changed or stale else 0

    out.mkdir(parents=True, exist_ok=True)
    for e in changed:
        write_atomically(out / e.file_name, e.text)
    for path in stale:
        path.unlink()
        print(f"removed {path}: no kernel produces it")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
