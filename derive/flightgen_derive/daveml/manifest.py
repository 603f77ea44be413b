"""The project's imported DAVE-ML models: `derive/daveml/<model>/model.toml`.

    name = "nesc_f16"                 # kernel prefix: a lower-case identifier
    doc = "The NESC F-16 …"
    source = "where the facts come from"
    [[files]]
    file = "aero.dml"                 # beside model.toml
    outputs = ["cx", "cy"]            # optional: varIDs or names; default the <isOutput/> ones
    law = true                        # optional: a control law a scenario's [controller] flies
    [vehicle]                         # optional: compose a 6-DOF force and moment (daveml_vehicle.py)
    aero = "aero.dml"                 # the coefficients
    inertia = "inertia.dml"           # the mass properties (a file without inputs)
    propulsion = "prop.dml"           # optional: thrust force and moment
    parameters = ["CD"]               # optional: constants of the aero file a vehicle file may set

Each file becomes the kernel `<name>_<file stem>` (x → y: its inputs in SI,
its outputs in SI) and, if it has inputs, `<name>_<file stem>_jacobian`
(x → dy_dx). `scripts/import-daveml` writes these files; docs/daveml.md
describes the workflow.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import casadi as ca

from ..ir_export import ArgumentInfo
from .errors import DavemlError
from .model import Model, Variable, load, si_unit

MODEL_DIRECTORY = Path(__file__).resolve().parent.parent.parent / "daveml"
MANIFEST = "model.toml"
NAME_PATTERN = re.compile(r"[a-z][a-z0-9_]*\Z")


@dataclass(frozen=True)
class ModelFile:
    path: Path
    outputs: tuple[str, ...]
    law: bool = False


@dataclass(frozen=True)
class VehicleSpec:
    """model.toml's [vehicle]: which files compose the force-and-moment kernel."""

    aero: Path
    inertia: Path
    parameters: tuple[str, ...]
    manifest: Path
    propulsion: Path | None = None


@dataclass(frozen=True)
class Manifest:
    name: str
    doc: str
    source: str
    directory: Path
    files: tuple[ModelFile, ...]
    vehicle: VehicleSpec | None = None


@dataclass(frozen=True)
class KernelSpec:
    """What kernels.py needs to register one kernel of an imported model."""

    name: str
    doc: str
    source: str
    inputs: tuple[ArgumentInfo, ...]
    outputs: tuple[ArgumentInfo, ...]
    build: Callable[[], tuple[ca.SX, dict[str, ca.SX]]]


@dataclass(frozen=True)
class Imported:
    """One file of a manifest, read: its model, outputs and kernel name."""

    kernel: str
    model: Model
    outputs: tuple[Variable, ...]
    relative: str


def parse_manifest(path: Path) -> Manifest:
    def fail(message: str) -> DavemlError:
        return DavemlError(str(path), 1, "model.toml", message)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as error:
        raise fail(str(error)) from None
    unknown = set(data) - {"name", "doc", "source", "files", "vehicle"}
    if unknown:
        raise fail(f"unknown field {sorted(unknown)[0]!r} (expected name, doc, source, files, vehicle)")
    for key in ("name", "doc", "source"):
        if not isinstance(data.get(key), str):
            raise fail(f"field {key!r} must be a string")
    if not NAME_PATTERN.match(data["name"]):
        raise fail(f"name {data['name']!r} must be a lower-case identifier (kernel names start with it)")
    files = []
    for k, entry in enumerate(data.get("files", [])):
        if not isinstance(entry, dict) or not isinstance(entry.get("file"), str) or \
                set(entry) - {"file", "outputs", "law"}:
            raise fail(f"files[{k}] must be a table with 'file' (a string) and optionally 'outputs' and 'law'")
        outputs = entry.get("outputs", [])
        if not isinstance(outputs, list) or not all(isinstance(o, str) for o in outputs):
            raise fail(f"files[{k}].outputs must be a list of strings")
        if not isinstance(entry.get("law", False), bool):
            raise fail(f"files[{k}].law must be true or false")
        files.append(ModelFile(path.parent / entry["file"], tuple(outputs), entry.get("law", False)))
    if not files:
        raise fail("lists no [[files]]")
    vehicle = _vehicle(data["vehicle"], path, files, fail) if "vehicle" in data else None
    return Manifest(data["name"], data["doc"], data["source"], path.parent, tuple(files), vehicle)


def _vehicle(table: object, path: Path, files: list[ModelFile], fail: Callable[[str], DavemlError]) -> VehicleSpec:
    if not isinstance(table, dict) or set(table) - {"aero", "inertia", "propulsion", "parameters"}:
        raise fail("[vehicle] must be a table with 'aero', 'inertia' (file names of [[files]]) "
                   "and optionally 'propulsion' and 'parameters'")
    listed = {f.path.name for f in files}
    chosen = []
    for key in ("aero", "inertia", "propulsion"):
        name = table.get(key)
        if key == "propulsion" and name is None:
            chosen.append(None)
            continue
        if not isinstance(name, str) or name not in listed:
            raise fail(f"vehicle.{key} must name one of the [[files]] ({', '.join(sorted(listed))}); "
                       f"it is {name!r}")
        chosen.append(path.parent / name)
    parameters = table.get("parameters", [])
    if not isinstance(parameters, list) or not all(isinstance(p, str) for p in parameters):
        raise fail("vehicle.parameters must be a list of strings (constants of the aero file, by varID or name)")
    return VehicleSpec(chosen[0], chosen[1], tuple(parameters), path, chosen[2])


def kernel_name(manifest_name: str, file: Path) -> str:
    stem = re.sub(r"[^0-9a-z_]+", "_", file.stem.lower()).strip("_")
    return f"{manifest_name}_{stem}"


def read(manifest: Manifest) -> list[Imported]:
    imported = []
    for entry in manifest.files:
        name = kernel_name(manifest.name, entry.path)
        model = load(entry.path, table_prefix=name)
        outputs = tuple(model.outputs(entry.outputs))
        for variable in (*model.inputs, *outputs):
            si_unit(variable)
        imported.append(Imported(name, model, outputs, entry.path.name))
    return imported


def laws(directory: Path = MODEL_DIRECTORY) -> list[str]:
    """The kernels of the files flagged `law = true`, in manifest order."""
    return [kernel_name(m.name, f.path) for m in manifests(directory) for f in m.files if f.law]


def manifests(directory: Path = MODEL_DIRECTORY) -> list[Manifest]:
    return [parse_manifest(path) for path in sorted(directory.glob(f"*/{MANIFEST}"))]


def _arguments(item: Imported) -> tuple[ArgumentInfo, ArgumentInfo, ArgumentInfo]:
    inputs = item.model.inputs
    x = ArgumentInfo("x", f"inputs of {item.relative} in SI (DAVE-ML varIDs: "
                     f"{', '.join(v.var_id for v in inputs) or 'none'})",
                     tuple(v.name for v in inputs), tuple(si_unit(v).si for v in inputs))
    y = ArgumentInfo("y", f"outputs of {item.relative} in SI (varIDs: {', '.join(v.var_id for v in item.outputs)})",
                     tuple(v.name for v in item.outputs), tuple(si_unit(v).si for v in item.outputs))
    dy_dx = ArgumentInfo("dy_dx", "Jacobian of the outputs with respect to the inputs (SI)",
                         y.row_labels, (), x.row_labels)
    return x, y, dy_dx


def kernel_specs(manifest: Manifest) -> list[KernelSpec]:
    specs = []
    for item in read(manifest):
        x_info, y_info, jacobian_info = _arguments(item)
        source = str(item.model.path.relative_to(MODEL_DIRECTORY.parent.parent)) \
            if item.model.path.is_relative_to(MODEL_DIRECTORY.parent.parent) else str(item.model.path)

        def build(item: Imported = item) -> tuple[ca.SX, dict[str, ca.SX]]:
            x = ca.SX.sym("x", len(item.model.inputs))
            y = item.model.si_outputs(x, item.outputs)
            return x, {"y": y, "dy_dx": ca.jacobian(y, x)}

        title = f"{item.model.title} ({manifest.doc})"
        specs.append(KernelSpec(item.kernel, f"DAVE-ML model {title}: outputs in SI.", source,
                                (x_info,), (y_info,), build))
        if item.model.inputs:
            specs.append(KernelSpec(f"{item.kernel}_jacobian", f"Jacobian of the DAVE-ML model {title}.",
                                    source, (x_info,), (jacobian_info,), build))
    return specs


def all_kernel_specs(directory: Path = MODEL_DIRECTORY) -> list[KernelSpec]:
    return [spec for manifest in manifests(directory) for spec in kernel_specs(manifest)]
