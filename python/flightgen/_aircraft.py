"""A vehicle of any kind, its trim, its linear model and its modes."""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Any, Dict, List, Optional

import numpy as np

from . import _native
from ._files import PathLike, existing


class Trim:
    """A steady trim. Its attributes are the keys of `flightgen trim --json`
    (`alpha_rad`, `theta_rad`, `elevator_rad`, `throttle`, `residual`, …;
    docs/cli.md), SI units as the key names say; `state` and `controls` are
    the vehicle's arrays at the trim, in its order."""

    __slots__ = ("_native",)

    def __init__(self, native: _native.Trim) -> None:
        self._native = native

    def __getattr__(self, name: str) -> Any:
        fields = self._native.fields
        if name in fields:
            return fields[name]
        raise AttributeError(
            f"a trim has no `{name}`; its keys are {', '.join(fields)}"
        )

    def __dir__(self) -> List[str]:
        return [*self._native.fields, "state", "controls", "as_dict"]

    @property
    def state(self) -> np.ndarray:
        """The full state (heading and position zero), vehicle order."""
        return self._native.state

    @property
    def controls(self) -> np.ndarray:
        """The controls, vehicle order."""
        return self._native.controls

    def as_dict(self) -> Dict[str, Any]:
        """The keys of `flightgen trim --json`, as a new dict."""
        return dict(self._native.fields)

    def __repr__(self) -> str:
        f = self._native.fields
        return (
            f"Trim({f['aircraft']!r}: V {f['speed_m_s']:.3f} m/s, h {f['altitude_m']:.1f} m, "
            f"alpha {f['alpha_rad']:.6f} rad, theta {f['theta_rad']:.6f} rad, "
            f"elevator {f['elevator_rad']:.6f} rad, throttle {f['throttle']:.5f}, "
            f"residual {f['residual']:.1e})"
        )


@dataclass(frozen=True)
class LinearModel:
    """ẋ = A x + B u at a trim, SI units, angles in rad: `A[i, j]` is
    ∂ẋ_i/∂x_j and `B[i, j]` is ∂ẋ_i/∂u_j, rows and columns named by
    `states` and `inputs` (the keys of `flightgen linearize --json`)."""

    A: np.ndarray
    B: np.ndarray
    states: List[str]
    state_units: List[str]
    inputs: List[str]
    input_units: List[str]
    axes: str

    def to_statespace(self) -> Any:
        """The model as a `control.StateSpace` of python-control (installed
        separately), with every state as an output."""
        import control  # python-control; not a dependency of flightgen

        n = len(self.states)
        return control.ss(
            self.A,
            self.B,
            np.eye(n),
            np.zeros((n, len(self.inputs))),
            states=self.states,
            inputs=self.inputs,
            outputs=self.states,
        )


class Aircraft:
    """A vehicle of any kind of model file, with the kernels of its kind."""

    __slots__ = ("_native",)

    def __init__(self, native: _native.Aircraft) -> None:
        self._native = native

    @classmethod
    def load(cls, path: PathLike) -> "Aircraft":
        """Reads a model file of any vehicle kind (docs/aircraft-files.md)."""
        return cls(_native.Aircraft.load(existing(path)))

    @classmethod
    def shipped(cls, name: str) -> "Aircraft":
        """A file shipped with flightgen by name: `Aircraft.shipped_names()`."""
        return cls(_native.Aircraft.shipped(name))

    @staticmethod
    def shipped_names() -> List[str]:
        """The names `Aircraft.shipped` takes."""
        return _native.Aircraft.shipped_names()

    @property
    def name(self) -> str:
        return self._native.name

    @property
    def file(self) -> str:
        """The file it was read from, as named then."""
        return str(self._native.file)

    @property
    def notes(self) -> List[str]:
        """What the file's reader took where the file is silent."""
        return self._native.notes

    @property
    def parameters(self) -> Dict[str, float]:
        """The kernels' parameters by name, SI (units: `parameter_units`)."""
        return {name: value for name, _, value in self._native.parameters}

    @property
    def parameter_units(self) -> Dict[str, str]:
        return {name: unit for name, unit, _ in self._native.parameters}

    @property
    def states(self) -> List[str]:
        """State names, in array order (units: `state_units`)."""
        return self._native.layout[0][0]

    @property
    def state_units(self) -> List[str]:
        return self._native.layout[0][1]

    @property
    def controls(self) -> List[str]:
        """Control names, in array order (units: `control_units`)."""
        return self._native.layout[1][0]

    @property
    def control_units(self) -> List[str]:
        return self._native.layout[1][1]

    def with_parameters(self, **values: float) -> "Aircraft":
        """A copy with parameters overridden by name, SI, as
        `flightgen … --set NAME=VALUE` does (e.g. `xcg=0.30`)."""
        return Aircraft(
            self._native.with_set([f"{name}={float(v)!r}" for name, v in values.items()])
        )

    def trim(
        self,
        speed: Optional[float] = None,
        altitude: Optional[float] = None,
        gamma: Optional[float] = None,
        turn_rate: Optional[float] = None,
        pitch_rate: Optional[float] = None,
        limits: str = "error",
    ) -> Trim:
        """The steady trim: straight, climbing, in a coordinated turn or at
        the instant of a pull-up. Each value overrides the file's flight
        condition: speed (true airspeed) m/s, altitude m, gamma rad (climb
        positive), turn_rate rad/s (right positive), pitch_rate rad/s.
        `limits="warn"` computes a trim beyond the file's limits with a
        warning for each, as `--limits warn` does."""
        if limits not in ("error", "warn"):
            raise ValueError(f"limits={limits!r}: write 'error' or 'warn'")
        condition = [speed, altitude, gamma, turn_rate, pitch_rate]
        native = self._native.trim(condition, limits == "warn")
        for warning in native.warnings:
            warnings.warn(warning, stacklevel=2)
        return Trim(native)

    def linearize(self, trim: Optional[Trim] = None, axes: str = "body") -> LinearModel:
        """A and B at `trim` (default: the trim at the file's condition), in
        body or stability axes."""
        if axes not in ("body", "stability"):
            raise ValueError(f"axes={axes!r}: write 'body' or 'stability'")
        trim = trim if trim is not None else self.trim()
        return LinearModel(**self._native.linearize(trim._native, axes == "stability"))

    def modes(self, trim: Optional[Trim] = None) -> List[Dict[str, Any]]:
        """The five flight modes (and an extra state's own root, such as the
        F-16's engine) at `trim`: the `modes` list of `flightgen modes
        --json`, each with `name`, `re`, `im`, `wn`, `zeta`, …"""
        trim = trim if trim is not None else self.trim()
        return self._native.modes(trim._native)

    def __repr__(self) -> str:
        return f"Aircraft({self.name!r}, file={self.file!r})"
