"""casadi.Function (SX) → flightgen IR (ARCHITECTURE.md, format version 2) → JSON text.

The IR is a contract with codegen/, so this module is strict: it refuses any
op that codegen does not support instead of exporting something codegen would
have to guess about. The only `OP_CALL`s it accepts are those of the tables in
a `tables.Registry` and their first-order derivatives (`tables.py`).
"""

from __future__ import annotations

import json
import math
import struct
from dataclasses import dataclass
from typing import Any, Sequence

import casadi as ca

from .tables import REGISTRY, Registry, Table

FORMAT = "flightgen-ir"
FORMAT_VERSION = 2

# CasADi 3.8.2's names of the first-order derivative Functions of a Function
# `<name>` (measured; derive/README.md "Tables"): ca.jacobian calls
# fwd1_wrap_<name>(x, out, seed) = ∇T·seed, ca.gradient calls
# adj1_wrap_<name>(x, out, seed) = seed·∇T.
FORWARD_PREFIX = "fwd1_wrap_"
ADJOINT_PREFIX = "adj1_wrap_"

# Arity of every op codegen supports (ARCHITECTURE.md, "Supported ops").
# input, output and const carry their operands in other fields.
UNARY_OPS: frozenset[str] = frozenset(
    "assign neg twice sq inv sqrt exp log log1p expm1 sin cos tan asin acos atan "
    "sinh cosh tanh asinh acosh atanh fabs floor ceil sign not".split()
)
BINARY_OPS: frozenset[str] = frozenset(
    "add sub mul div pow constpow atan2 copysign fmin fmax fmod hypot lt le eq ne "
    "and or if_else_zero".split()
)
SPECIAL_OPS: frozenset[str] = frozenset({"input", "output", "const"})
SUPPORTED_OPS: frozenset[str] = UNARY_OPS | BINARY_OPS | SPECIAL_OPS


def _op_names() -> dict[int, str]:
    """Op code → IR op name, from the casadi.OP_* module constants."""
    names: dict[int, str] = {}
    for attribute in dir(ca):
        if attribute.startswith("OP_"):
            code = getattr(ca, attribute)
            if code in names:
                raise RuntimeError(f"casadi op codes collide: {attribute} and OP_{names[code].upper()}")
            names[code] = attribute[len("OP_"):].lower()
    return names


OP_NAMES: dict[int, str] = _op_names()


class ExportError(Exception):
    """A function cannot be expressed in the IR."""


def float_to_bits(value: float) -> str:
    """IEEE-754 binary64 bit pattern as 0x + 16 lower-case hex digits."""
    return "0x%016x" % struct.unpack(">Q", struct.pack(">d", value))[0]


def bits_to_float(bits: str) -> float:
    """Inverse of float_to_bits; keeps NaN payloads, ±inf and −0."""
    if len(bits) != 18 or not bits.startswith("0x"):
        raise ValueError(f"not a 0x + 16 hex digit bit pattern: {bits!r}")
    return struct.unpack(">d", struct.pack(">Q", int(bits[2:], 16)))[0]


@dataclass(frozen=True)
class ArgumentInfo:
    """Human-facing description of one input or output of a kernel."""

    name: str
    doc: str
    row_labels: tuple[str, ...] = ()
    row_units: tuple[str, ...] = ()
    col_labels: tuple[str, ...] = ()


def _argument_ir(kernel: str, info: ArgumentInfo, sparsity: ca.Sparsity) -> dict[str, Any]:
    nrow, ncol = sparsity.size1(), sparsity.size2()
    for field, labels, expected in (
        ("row_labels", info.row_labels, nrow),
        ("row_units", info.row_units, nrow),
        ("col_labels", info.col_labels, ncol),
    ):
        if labels and len(labels) != expected:
            raise ExportError(
                f"{kernel}: argument {info.name!r} has {len(labels)} {field}, expected 0 or {expected}"
            )
    return {
        "name": info.name,
        "doc": info.doc,
        "nrow": nrow,
        "ncol": ncol,
        "colind": [int(c) for c in sparsity.colind()],
        "row": [int(r) for r in sparsity.row()],
        "row_labels": list(info.row_labels),
        "row_units": list(info.row_units),
        "col_labels": list(info.col_labels),
    }


class _Calls:
    """Maps the OP_CALLs of one function to table instructions, collecting the
    tables used (first use first) and handing out fresh slots after CasADi's."""

    def __init__(self, function: ca.Function, kernel: str, registry: Registry) -> None:
        self.function = function
        self.kernel = kernel
        self.registry = registry
        self.next_slot = int(function.sz_w())
        self.used: dict[str, Table] = {}
        self._instructions: list[ca.SX] | None = None

    def new_slot(self) -> int:
        self.next_slot += 1
        return self.next_slot - 1

    def callee(self, k: int) -> ca.Function:
        if self._instructions is None:
            self._instructions = self.function.instructions_sx()
        return self._instructions[k].which_function()

    def instructions(self, k: int) -> list[dict[str, Any]]:
        callee = self.callee(k)
        name, kind = callee.name(), callee.class_name()
        where = f"{self.kernel}: instruction {k} (call)"
        table_name = name
        for prefix in (FORWARD_PREFIX, ADJOINT_PREFIX):
            if name.startswith(prefix):
                table_name = name[len(prefix):]
        table = self.registry.get(table_name)
        if table is None or (table_name == name) != (kind == "LinearInterpolant"):
            raise ExportError(
                f"{where}: calls {name!r} ({kind}), which is neither a table declared with "
                f"flightgen_derive.tables nor its first-order derivative ({FORWARD_PREFIX}<table>, "
                f"{ADJOINT_PREFIX}<table>); inline the function or declare the table")
        self.used.setdefault(table.name, table)
        dims = len(table.axes)
        reads = [int(i) for i in self.function.instruction_input(k)]
        writes = [int(i) for i in self.function.instruction_output(k)]
        in_nnz = [callee.sparsity_in(i).nnz() for i in range(callee.n_in())]
        out_nnz = [callee.sparsity_out(i).nnz() for i in range(callee.n_out())]
        if name == table_name:
            expected_in, expected_out = [dims], [1]
        elif name.startswith(FORWARD_PREFIX):
            expected_in, expected_out = [dims, 0, dims], [1]
        else:
            expected_in, expected_out = [dims, 0, 1], [dims]
        if in_nnz != expected_in or out_nnz != expected_out or len(reads) != sum(in_nnz) or len(writes) != sum(out_nnz):
            raise ExportError(f"{where}: {name!r} takes nonzeros {in_nnz} and gives {out_nnz}, expected "
                              f"{expected_in} and {expected_out} for the {dims}-D table {table.name!r}")
        args = reads[:dims]
        if name == table_name:
            return [{"op": "table", "table": table.name, "in": args, "out": writes[0]}]

        def slope(axis: int) -> tuple[dict[str, Any], int]:
            out = self.new_slot()
            return {"op": "table_slope", "table": table.name, "axis": axis, "in": args, "out": out}, out

        program: list[dict[str, Any]] = []
        if name.startswith(ADJOINT_PREFIX):
            seed = reads[dims]
            for axis in range(dims):
                instruction, out = slope(axis)
                program += [instruction, {"op": "mul", "in": [out, seed], "out": writes[axis]}]
            return program
        # Forward: Σ_axis slope_axis · seed_axis, summed in axis order like
        # CasADi's product of the 1 × dims Jacobian with the seed.
        total: int | None = None
        for axis in range(dims):
            instruction, out = slope(axis)
            product = writes[0] if dims == 1 else self.new_slot()
            program += [instruction, {"op": "mul", "in": [out, reads[dims + axis]], "out": product}]
            if total is None:
                total = product
            else:
                result = writes[0] if axis == dims - 1 else self.new_slot()
                program.append({"op": "add", "in": [total, product], "out": result})
                total = result
        return program


def table_ir(table: Table) -> dict[str, Any]:
    """A table as the IR stores it: every number as its exact bit pattern."""
    return {
        "name": table.name,
        "doc": table.doc,
        "source": table.source,
        "unit": table.unit,
        "edge": table.edge,
        "axes": [{"name": axis.name, "unit": axis.unit, "breakpoints": [float_to_bits(b) for b in axis.breakpoints]}
                 for axis in table.axes],
        "values": [float_to_bits(v) for v in table.values],
    }


def _instruction_ir(function: ca.Function, kernel: str, k: int, calls: _Calls) -> list[dict[str, Any]]:
    code = function.instruction_id(k)
    op = OP_NAMES.get(code, f"<unknown op code {code}>")
    where = f"{kernel}: instruction {k} ({op})"
    if op == "call":
        return calls.instructions(k)
    if op == "parameter":
        raise ExportError(f"{where}: reads a free symbol; every symbol must be a kernel input")
    if op not in SUPPORTED_OPS:
        raise ExportError(f"{where}: op not supported by the IR (see ARCHITECTURE.md)")
    reads = [int(i) for i in function.instruction_input(k)]
    writes = [int(i) for i in function.instruction_output(k)]
    if op == "input":
        return [{"op": op, "arg": reads[0], "nz": reads[1], "out": writes[0]}]
    if op == "output":
        return [{"op": op, "in": [reads[0]], "res": writes[0], "nz": writes[1]}]
    if op == "const":
        value = float(function.instruction_constant(k))
        return [{"op": op, "bits": float_to_bits(value), "value": repr(value), "out": writes[0]}]
    expected_arity = 1 if op in UNARY_OPS else 2
    if len(reads) != expected_arity or len(writes) != 1:
        raise ExportError(f"{where}: reads {reads}, writes {writes}; expected {expected_arity} operand(s) and one result")
    return [{"op": op, "in": reads, "out": writes[0]}]


def _check_single_assignment(kernel: str, instructions: Sequence[dict[str, Any]], n_slots: int) -> None:
    """The IR promises: every slot < n_slots, written before read; derive
    additionally exports one slot per value."""
    written: set[int] = set()
    for k, instruction in enumerate(instructions):
        for slot in instruction.get("in", []):
            if not 0 <= slot < n_slots or slot not in written:
                raise ExportError(f"{kernel}: instruction {k} ({instruction['op']}) reads slot {slot} before it is written")
        if "out" in instruction:
            slot = instruction["out"]
            if not 0 <= slot < n_slots:
                raise ExportError(f"{kernel}: instruction {k} writes slot {slot} >= n_slots {n_slots}")
            if slot in written:
                raise ExportError(f"{kernel}: instruction {k} reuses slot {slot}; export with live_variables=False")
            written.add(slot)


def _check_outputs_complete(kernel: str, function: ca.Function, instructions: Sequence[dict[str, Any]]) -> None:
    seen: set[tuple[int, int]] = set()
    for k, instruction in enumerate(instructions):
        if instruction["op"] == "output":
            key = (instruction["res"], instruction["nz"])
            if key in seen:
                raise ExportError(f"{kernel}: instruction {k} writes output {key} a second time")
            seen.add(key)
    expected = {(i, nz) for i in range(function.n_out()) for nz in range(function.sparsity_out(i).nnz())}
    if seen != expected:
        raise ExportError(f"{kernel}: output nonzeros written {len(seen)}, expected {len(expected)}")


def function_to_ir(
    function: ca.Function,
    *,
    name: str,
    doc: str,
    source: str,
    inputs: Sequence[ArgumentInfo],
    outputs: Sequence[ArgumentInfo],
    registry: Registry = REGISTRY,
    cargo_feature: str | None = None,
) -> dict[str, Any]:
    """The IR dict of an SX function, with keys in the order they are written.
    Calls of tables in `registry` become table instructions."""
    if not function.is_a("SXFunction"):
        raise ExportError(f"{name}: only SX functions have a straight-line algorithm (got {function.class_name()})")
    if len(inputs) != function.n_in() or len(outputs) != function.n_out():
        raise ExportError(
            f"{name}: {len(inputs)} inputs / {len(outputs)} outputs described, "
            f"function has {function.n_in()} / {function.n_out()}"
        )
    for i, info in enumerate(inputs):
        if function.name_in(i) != info.name:
            raise ExportError(f"{name}: input {i} is {function.name_in(i)!r}, described as {info.name!r}")
    for i, info in enumerate(outputs):
        if function.name_out(i) != info.name:
            raise ExportError(f"{name}: output {i} is {function.name_out(i)!r}, described as {info.name!r}")
    calls = _Calls(function, name, registry)
    instructions = [i for k in range(function.n_instructions()) for i in _instruction_ir(function, name, k, calls)]
    n_slots = calls.next_slot
    _check_single_assignment(name, instructions, n_slots)
    _check_outputs_complete(name, function, instructions)
    return {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "name": name,
        "doc": doc,
        "casadi_version": ca.__version__,
        "source": source,
        **({"cargo_feature": cargo_feature} if cargo_feature is not None else {}),
        "inputs": [_argument_ir(name, info, function.sparsity_in(i)) for i, info in enumerate(inputs)],
        "outputs": [_argument_ir(name, info, function.sparsity_out(i)) for i, info in enumerate(outputs)],
        "n_slots": n_slots,
        "tables": [table_ir(table) for table in calls.used.values()],
        "instructions": instructions,
    }


def _inline(value: Any) -> str:
    return json.dumps(value, ensure_ascii=False, separators=(", ", ": "), allow_nan=False)


def _argument_json(argument: dict[str, Any], indent: str) -> str:
    inner = indent + "  "
    fields = ",\n".join(f"{inner}{_inline(key)}: {_inline(value)}" for key, value in argument.items())
    return f"{indent}{{\n{fields}\n{indent}}}"


def _list_json(items: list[str], indent: str) -> str:
    if not items:
        return "[]"
    return "[\n" + ",\n".join(items) + f"\n{indent}]"


def ir_to_json(ir: dict[str, Any]) -> str:
    """Pretty JSON, 2-space indent, one line per instruction, keys in the
    order of the dict, trailing newline. The same IR always gives the same text."""
    lines = []
    for key, value in ir.items():
        if key in ("inputs", "outputs", "tables"):
            text = _list_json([_argument_json(argument, "    ") for argument in value], "  ")
        elif key == "instructions":
            text = _list_json([f"    {_inline(instruction)}" for instruction in value], "  ")
        else:
            text = _inline(value)
        lines.append(f"  {_inline(key)}: {text}")
    return "{\n" + ",\n".join(lines) + "\n}\n"


def constant_value(instruction: dict[str, Any]) -> float:
    """The value of a const instruction, from its authoritative bits."""
    value = bits_to_float(instruction["bits"])
    shown = float(instruction["value"])
    if not (float_to_bits(shown) == instruction["bits"] or (math.isnan(shown) and math.isnan(value))):
        raise ValueError(f"const bits {instruction['bits']} disagree with value {instruction['value']}")
    return value
