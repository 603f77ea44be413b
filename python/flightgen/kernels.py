"""Every generated kernel, on numpy arrays.

`flightgen.kernels.aircraft_xdot(x, u, p)` evaluates the kernel at one
point (each input a 1-D array of its length) or at many (each input
`(batch, length)`, the batch on the leading axis, through the kernel's
batched SIMD twin). It returns the kernel's outputs, dense: a vector
output as `(nrow,)` (or `(batch, nrow)`), a matrix such as a Jacobian as
`(nrow, ncol)` (or `(batch, nrow, ncol)`); one output alone, several as a
tuple. `names()` lists the kernels; `info(name)` gives each argument's
name, shape, labels and units (docs/conventions.md)."""

from __future__ import annotations

from typing import Any, Dict, List, Tuple, Union

import numpy as np

from . import _native

Output = Union[np.ndarray, Tuple[np.ndarray, ...]]


def names() -> List[str]:
    """Every generated kernel's name."""
    return _native.kernel_names()


def info(name: str) -> Dict[str, List[Dict[str, Any]]]:
    """The inputs and outputs of kernel `name`: each with its name, shape
    (nrow, ncol), number of stored values, row labels and row units."""
    inputs, outputs = _native.kernel_info(name)

    def described(arguments: list) -> List[Dict[str, Any]]:
        keys = ("name", "shape", "nnz", "labels", "units")
        return [dict(zip(keys, argument)) for argument in arguments]

    return {"inputs": described(inputs), "outputs": described(outputs)}


class Kernel:
    """One generated kernel, callable on numpy arrays (see the module)."""

    def __init__(self, name: str) -> None:
        self.name = name
        self._info = info(name)
        ins = ", ".join(f"{a['name']}[{a['nnz']}]" for a in self._info["inputs"])
        outs = ", ".join(f"{a['name']}{a['shape']}" for a in self._info["outputs"])
        self.__doc__ = f"{name}({ins}) -> {outs}"

    def __call__(self, *inputs: Any) -> Output:
        arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in inputs]
        batched = bool(arrays) and arrays[0].ndim == 2
        rows = [a if a.ndim == 2 else a.reshape(1, -1) for a in arrays]
        outputs = []
        for argument, value in zip(self._info["outputs"], _native.call_kernel(self.name, rows)):
            if argument["shape"][1] == 1:
                value = value[:, :, 0]
            outputs.append(value if batched else value[0])
        return outputs[0] if len(outputs) == 1 else tuple(outputs)

    def __repr__(self) -> str:
        return f"<flightgen kernel {self.__doc__}>"


_kernels: Dict[str, Kernel] = {}


def __getattr__(name: str) -> Kernel:
    if name.startswith("__"):
        raise AttributeError(name)
    if name not in _kernels:
        if name not in _native.kernel_names():
            raise AttributeError(
                f"flightgen.kernels has no kernel `{name}`; flightgen.kernels.names() lists them"
            )
        _kernels[name] = Kernel(name)
    return _kernels[name]


def __dir__() -> List[str]:
    return ["Kernel", "info", "names", *_native.kernel_names()]
