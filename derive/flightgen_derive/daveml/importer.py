"""Import a user's DAVE-ML files as a model of the project (derive/daveml/NAME/).

scripts/import-daveml copies the files and writes model.toml beside them,
then `scripts/regen` makes the IR, generated kernels and check-data tests.

    scripts/import-daveml NAME FILE.dml... [--outputs [FILE=]VAR,VAR...]... [--parameters VAR,...] [--replace] [--no-regen]

When one file gives aerodynamic coefficients and another the mass
properties, by their AIAA S-119 names (and at most one other only thrust),
the model is also composed into a force-and-moment kernel (model.toml's
[vehicle]; daveml_vehicle.py) and a
starter vehicle file core/vehicles/NAME.toml is written (not over an
existing one unless --replace). Nothing is written unless every file reads, every output is known and every
check-data shot passes in CasADi. Exit codes: 0 done, 1 a shot failed or
regen failed, 2 bad input (the message names the file, line and element).
docs/daveml.md describes the workflow; docs/troubleshooting.md lists the errors.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import NoReturn, Sequence

from .check import run_shots
from .errors import DavemlError
from .manifest import (MANIFEST, MODEL_DIRECTORY, Imported, ModelFile, Manifest, VehicleSpec, kernel_name,
                       parse_manifest, read)
from .model import si_unit

PROGRAM = "import-daveml"
NAME = re.compile(r"[a-z][a-z0-9_-]*\Z")
EXIT_FAILED, EXIT_USAGE = 1, 2
REPOSITORY = Path(__file__).resolve().parents[3]
VEHICLE_DIRECTORY = REPOSITORY / "core" / "vehicles"


class Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{PROGRAM}: error: {message} (see --help)\n")


def fail(message: str, code: int = EXIT_USAGE) -> NoReturn:
    print(f"{PROGRAM}: error: {message}; nothing written", file=sys.stderr)
    sys.exit(code)


def _outputs(specs: Sequence[str], files: Sequence[Path]) -> dict[Path, tuple[str, ...]]:
    chosen: dict[Path, tuple[str, ...]] = {}
    for spec in specs:
        file_part, _, names = spec.rpartition("=")
        if not file_part:
            if len(files) != 1:
                fail(f"--outputs {spec!r} names no file; with several files write FILE=VAR,VAR")
            target = files[0]
        else:
            matches = [f for f in files if f.name == file_part or str(f) == file_part]
            if len(matches) != 1:
                fail(f"--outputs {spec!r}: {file_part!r} is not one of the files given")
            target = matches[0]
        chosen[target] = tuple(n for n in names.split(",") if n)
    return chosen


def manifest_text(manifest: Manifest, items: Sequence[Imported]) -> str:
    lines = [
        f"# Imported DAVE-ML model {manifest.name!r}: written by scripts/import-daveml (docs/daveml.md).",
        "# Its kernels (inputs and outputs in SI, in this order):",
    ]
    for item in items:
        lines.append(f"#   {item.kernel}(x) -> y" + (f", {item.kernel}_jacobian(x) -> dy_dx" if item.model.inputs else ""))
        for v in item.model.inputs:
            lines.append(f"#     x: {v.name} [{si_unit(v).si}] (varID {v.var_id}, {v.units} in the file)")
        for v in item.outputs:
            lines.append(f"#     y: {v.name} [{si_unit(v).si}] (varID {v.var_id}, {v.units} in the file)")
    lines += [f"name = {_toml(manifest.name)}", f"doc = {_toml(manifest.doc)}", f"source = {_toml(manifest.source)}"]
    for entry in manifest.files:
        lines += ["", "[[files]]", f"file = {_toml(entry.path.name)}"]
        if entry.outputs:
            lines.append("outputs = [" + ", ".join(_toml(o) for o in entry.outputs) + "]")
        if entry.law:
            lines.append("law = true")
    if manifest.vehicle is not None:
        v = manifest.vehicle
        lines += ["", "# Composed into the kernel " + f"{manifest.name}_force_moment (docs/daveml.md, \"Flying a model\").",
                  "[vehicle]", f"aero = {_toml(v.aero.name)}", f"inertia = {_toml(v.inertia.name)}",
                  *([f"propulsion = {_toml(v.propulsion.name)}"] if v.propulsion is not None else []),
                  "parameters = [" + ", ".join(_toml(p) for p in v.parameters) + "]"]
    return "\n".join(lines) + "\n"


def vehicle_spec(manifest: Manifest, items: Sequence[Imported], parameters: tuple[str, ...]) -> VehicleSpec | None:
    """The [vehicle] of a model that composes (one aero and one inertia file
    by their outputs' names, and the composition accepts them), else None;
    why not is printed."""
    from .. import daveml_vehicle as dv
    aero = [i for i in items if {v.name for v in i.outputs} <= set(dv.AERO_OUTPUTS)]
    inertia = [i for i in items if {v.name for v in i.outputs} <= set(dv.INERTIA_OUTPUTS)]
    if len(aero) != 1 or len(inertia) != 1:
        print(f"not composed into a vehicle: {len(aero)} files give only aerodynamic coefficients and "
              f"{len(inertia)} only mass properties (by their S-119 names); one of each is needed")
        return None
    thrust = [i for i in items if {v.name for v in i.outputs} <= set(dv.THRUST_OUTPUTS)]
    if len(thrust) > 1:
        print(f"not composed into a vehicle: {len(thrust)} files give only thrust; one is composed")
        return None
    spec = VehicleSpec(aero[0].model.path, inertia[0].model.path, parameters, manifest.directory / MANIFEST,
                       thrust[0].model.path if thrust else None)
    try:
        dv.composition(Manifest(manifest.name, manifest.doc, manifest.source, manifest.directory,
                                manifest.files, spec))
    except DavemlError as error:
        if parameters:
            fail(str(error))
        print(f"not composed into a vehicle: {error}")
        return None
    return spec


def _toml(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog=PROGRAM, description=__doc__.splitlines()[0])
    parser.add_argument("name", help="the model's name: lower case, digits, _ and -; kernels start with it")
    parser.add_argument("files", nargs="+", type=Path, metavar="FILE.dml")
    parser.add_argument("--outputs", action="append", default=[], metavar="[FILE=]VAR,VAR",
                        help="the outputs of a file (varIDs or names); default: those flagged <isOutput/>")
    parser.add_argument("--doc", default=None, help="one line saying what the model is")
    parser.add_argument("--source", default=None, help="where the model comes from (default: the files given)")
    parser.add_argument("--parameters", default="", metavar="VAR,VAR",
                        help="constants of the aero file a vehicle file may set (varIDs or names)")
    parser.add_argument("--replace", action="store_true", help="replace an imported model of the same name")
    parser.add_argument("--no-regen", action="store_true", help="do not run scripts/regen afterwards")
    parser.add_argument("--models-dir", type=Path, default=MODEL_DIRECTORY, help=argparse.SUPPRESS)
    parser.add_argument("--vehicles-dir", type=Path, default=None, help=argparse.SUPPRESS)
    return parser


def _manifest(parser: argparse.ArgumentParser, arguments: argparse.Namespace) -> Manifest:
    """The model's manifest from the command line, its name and files checked."""
    if not NAME.match(arguments.name):
        parser.error(f"NAME {arguments.name!r} must start with a lower-case letter and hold only a-z, 0-9, _ and -")
    prefix = arguments.name.replace("-", "_")
    files = [f.resolve() for f in arguments.files]
    stems = [kernel_name(prefix, f) for f in files]
    if len(set(stems)) != len(stems):
        parser.error("two files give the same kernel name (their stems differ only in case or punctuation)")
    target = arguments.models_dir / arguments.name
    if target.exists() and not arguments.replace:
        fail(f"{target} exists: an imported model has that name (pass --replace to replace it)")
    for f in files:
        if not f.is_file():
            fail(f"{f}: no such file")
    if not arguments.replace or not target.exists():
        from ..kernels import KERNELS_BY_NAME
        taken = [s for s in stems if s in KERNELS_BY_NAME or f"{s}_jacobian" in KERNELS_BY_NAME]
        if taken:
            fail(f"the kernel name {taken[0]!r} is taken; choose another NAME")
    outputs = _outputs(arguments.outputs, files)
    return Manifest(prefix, arguments.doc or f"imported from {', '.join(f.name for f in files)}",
                    arguments.source or ", ".join(f.name for f in arguments.files), target,
                    tuple(ModelFile(f, outputs.get(f, ())) for f in files))


def _checked(manifest: Manifest) -> list[Imported]:
    """The files read, each with check data that all pass (else exit)."""
    try:
        items = read(manifest)
    except DavemlError as error:
        fail(str(error))
    unchecked = [item for item in items if not item.model.shots]
    if unchecked:
        names = ", ".join(str(item.model.path.name) for item in unchecked)
        fail(f"{names}: no <checkData> static shots; flightgen checks every imported kernel against its file's own "
             "check data (the import here, scripts/regen's tests after it), so a file without any is not imported. "
             "Fix: add <checkData> with at least one <staticShot> of inputs and expected outputs "
             "(docs/daveml.md, \"Check data as tests\")")
    failed = [(item, r) for item in items for r in run_shots(item) if not r.passed]
    if failed:
        for item, result in failed:
            print(result.describe(str(item.model.path)), file=sys.stderr)
        fail(f"{len(failed)} checked outputs of the files' own check data disagree with the import (above)",
             EXIT_FAILED)
    return items


def _install(manifest: Manifest, items: Sequence[Imported], vehicle: VehicleSpec | None,
             arguments: argparse.Namespace) -> None:
    """The files and model.toml into the models directory, staged and renamed."""
    target = manifest.directory
    arguments.models_dir.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{arguments.name}.", dir=arguments.models_dir))
    try:
        for entry in manifest.files:
            shutil.copyfile(entry.path, stage / entry.path.name)
        staged_vehicle = None if vehicle is None else VehicleSpec(
            target / vehicle.aero.name, target / vehicle.inertia.name, vehicle.parameters, target / MANIFEST,
            None if vehicle.propulsion is None else target / vehicle.propulsion.name)
        staged = Manifest(manifest.name, manifest.doc, manifest.source, target,
                          tuple(ModelFile(target / e.path.name, e.outputs) for e in manifest.files), staged_vehicle)
        (stage / MANIFEST).write_text(manifest_text(staged, items), encoding="utf-8")
        parse_manifest(stage / MANIFEST)
        if target.exists():
            old = target.with_name(f".{arguments.name}.old")
            shutil.rmtree(old, ignore_errors=True)
            os.replace(target, old)
            os.replace(stage, target)
            shutil.rmtree(old)
        else:
            os.replace(stage, target)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        raise


def main(argv: Sequence[str]) -> int:
    parser = _parser()
    arguments = parser.parse_args(argv)
    manifest = _manifest(parser, arguments)
    items = _checked(manifest)
    parameters = tuple(p for p in arguments.parameters.split(",") if p)
    vehicle = vehicle_spec(manifest, items, parameters)
    if parameters and vehicle is None:
        fail("--parameters is given, but the model does not compose into a vehicle (above)")
    _install(manifest, items, vehicle, arguments)
    target = manifest.directory
    checked = sum(len(item.model.shots) for item in items)
    print(f"imported {arguments.name!r} into {target}: {len(items)} files, {checked} check-data shots pass")
    if vehicle is not None:
        # Beside a scratch models directory (tests), the project's core/vehicles/ for the project's.
        vehicles = arguments.vehicles_dir or (
            VEHICLE_DIRECTORY if arguments.models_dir.resolve() == MODEL_DIRECTORY.resolve()
            else arguments.models_dir.parent / "vehicles")
        write_vehicle_file(parse_manifest(target / MANIFEST), vehicles, arguments.name, arguments.replace)
    for item in items:
        print(f"  {item.kernel}: {len(item.model.inputs)} inputs -> {len(item.outputs)} outputs, "
              f"{len(item.model.functions)} tables, {len(item.model.shots)} shots")
    if arguments.no_regen:
        print("next: scripts/regen (IR, generated kernels, check-data tests)")
        return 0
    return EXIT_FAILED if subprocess.call([str(REPOSITORY / "scripts" / "regen")]) else 0


def write_vehicle_file(manifest: Manifest, directory: Path, name: str, replace: bool) -> None:
    from .. import daveml_vehicle as dv
    from ..writing import write_atomically
    from ..daveml_vehicle_file import vehicle_file_text
    composition = dv.composition(manifest)
    assert composition is not None
    path = directory / f"{name}.toml"
    print(f"  {composition.kernel}: {len(composition.controls)} controls, {len(composition.parameters)} parameters")
    if path.exists() and not replace:
        print(f"  kept {path} (it exists; --replace rewrites it)")
        return
    directory.mkdir(parents=True, exist_ok=True)
    write_atomically(path, vehicle_file_text(composition, manifest.doc, manifest.source))
    print(f"  wrote the starter vehicle file {path}: fly it with [vehicle.daveml] file = \"…\" (docs/daveml.md)")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
