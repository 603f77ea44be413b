"""Simulation, sweeps and Monte Carlo: the command line's subcommands, run
in this process with the GIL released. Their results are its JSON summary
and its CSV columns as numpy arrays (docs/cli.md names every column)."""

from __future__ import annotations

import csv
import io
import json
import os
import tempfile
import warnings
from dataclasses import dataclass
from typing import Any, Dict, Mapping, Optional, Tuple, Union

import numpy as np

from . import _native
from ._aircraft import Aircraft
from ._files import PathLike, existing

Scenario = Union[PathLike, Mapping[str, Any]]
Columns = Dict[str, np.ndarray]


def _columns(path: str) -> Columns:
    """A CSV file's columns (`_columns_of`)."""
    with open(path, newline="") as file:
        return _columns_of(file.read())


def _columns_of(text: str) -> Columns:
    """A CSV text's columns: numbers as float arrays (an empty field is
    NaN), any other column as an array of strings."""
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    columns: Columns = {}
    for index, name in enumerate(header):
        values = [row[index] for row in body]
        try:
            columns[name] = np.array([float(v) if v else np.nan for v in values])
        except ValueError:
            columns[name] = np.array(values)
    return columns


def _frame(columns: Columns) -> Any:
    import pandas  # optional: pip install flightgen[pandas]

    return pandas.DataFrame(columns)


def _scenario_file(scenario: Scenario, folder: str, base_dir: Optional[PathLike]) -> str:
    """The scenario's file: its path, or a dict written as TOML into
    `folder`, its relative `vehicle.aircraft` path taken from `base_dir`
    (default: the current directory)."""
    if not isinstance(scenario, Mapping):
        return existing(scenario)
    table = json.loads(json.dumps(scenario))  # a deep copy of plain data
    vehicle = table.get("vehicle", {})
    aircraft = vehicle.get("aircraft") if isinstance(vehicle, dict) else None
    if isinstance(aircraft, str) and (aircraft.endswith(".toml") or os.sep in aircraft):
        base = os.fspath(base_dir) if base_dir is not None else os.getcwd()
        vehicle["aircraft"] = os.path.abspath(os.path.join(base, aircraft))
    path = os.path.join(folder, "scenario.toml")
    with open(path, "w") as file:
        file.write(_native.toml_text(table))
    return path


@dataclass(frozen=True)
class Simulation:
    """One run: `columns` are the CSV's (`t`, the states, air data, …, and
    `status`), `summary` the JSON summary of `flightgen simulate --json`.
    `stopped` says why a run that ended early stopped (its output up to the
    last good sample is all here); None when it flew its whole duration."""

    columns: Columns
    summary: Dict[str, Any]
    stopped: Optional[str]

    def __getitem__(self, column: str) -> np.ndarray:
        return self.columns[column]

    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame (pandas installed separately)."""
        return _frame(self.columns)


def simulate(
    scenario: Scenario,
    *,
    integrator: Optional[str] = None,
    earth: Optional[str] = None,
    linear: bool = False,
    format: str = "si",
    base_dir: Optional[PathLike] = None,
) -> Simulation:
    """Flies a scenario: a file, or a dict of the same tables (docs/cli.md,
    "Scenario files"). The options are `flightgen simulate`'s:
    integrator "rk4" or "dopri5", earth "flat", "sphere", "rotating-sphere"
    or "wgs84", `linear` (also the linear model), format "si" or "nesc"."""
    with tempfile.TemporaryDirectory(prefix="flightgen-") as folder:
        path = _scenario_file(scenario, folder, base_dir)
        csv_path = os.path.join(folder, "run.csv")
        args = ["simulate", path, "--json", "--csv", csv_path, "--format", format]
        args += ["--integrator", integrator] if integrator else []
        args += ["--earth", earth] if earth else []
        args += ["--linear"] if linear else []
        try:
            summary, stopped = json.loads(_native.execute(args)), None
            summary["csv"] = None  # the columns are here, not in a file
        except _native.AnalysisError as error:
            if not os.path.exists(csv_path):
                raise
            summary, stopped = {}, str(error)
            warnings.warn(stopped, stacklevel=2)
        return Simulation(_columns(csv_path), summary, stopped)


@dataclass(frozen=True)
class Sweep:
    """A grid of trims: `summary` is `flightgen sweep --json`; `rows` its
    rows as columns (one row per grid point and mode)."""

    summary: Dict[str, Any]

    @property
    def rows(self) -> Columns:
        rows = self.summary["rows"]
        keys = rows[0].keys() if rows else []
        columns: Columns = {}
        for key in keys:
            values = [row[key] for row in rows]
            if all(isinstance(v, (int, float)) or v is None for v in values):
                columns[key] = np.array([np.nan if v is None else v for v in values], dtype=float)
            else:
                columns[key] = np.array(values)
        return columns

    def to_pandas(self) -> Any:
        return _frame(self.rows)


def _range(name: str, value: Tuple[float, float, int]) -> str:
    first, last, count = value
    return f"--{name}={float(first)!r}:{float(last)!r}:{int(count)}"


def sweep(
    aircraft: Union[PathLike, Aircraft],
    speed: Tuple[float, float, int],
    altitude: Tuple[float, float, int],
    gamma: Optional[float] = None,
) -> Sweep:
    """Trims, linearizes and finds the modes over a grid: `speed` (m/s) and
    `altitude` (m) as (first, last, count), evenly spaced and inclusive;
    `gamma` in degrees as `flightgen sweep --gamma` takes it."""
    if isinstance(aircraft, Aircraft):
        if aircraft._native.set:
            raise ValueError(
                "sweep reads the aircraft from its file, and this one has parameters overridden "
                f"({', '.join(aircraft._native.set)}): write them into a copy of the file"
            )
        aircraft = aircraft.file
    args = ["sweep", existing(aircraft), _range("speed", speed), _range("altitude", altitude), "--json"]
    args += [f"--gamma={float(gamma)!r}"] if gamma is not None else []
    return Sweep(json.loads(_native.execute(args)))


@dataclass(frozen=True)
class MonteCarlo:
    """Dispersed runs: `runs` one row per run (its sampled values, outcome
    figures and status), `bands` the 5/50/95 % of every channel per output
    time, `summary` the JSON of `flightgen montecarlo --json`."""

    runs: Columns
    bands: Columns
    summary: Dict[str, Any]

    def to_pandas(self) -> Any:
        """The per-run table as a pandas DataFrame."""
        return _frame(self.runs)


def montecarlo(
    scenario: Scenario,
    runs: int = 100,
    seed: int = 0,
    *,
    client: Any = None,
    shard_runs: Optional[int] = None,
    base_dir: Optional[PathLike] = None,
) -> MonteCarlo:
    """Flies `runs` dispersed copies of a scenario with a `[dispersions]`
    section (docs/cli.md), run i's draws from (seed, i) alone: on this
    machine's cores, or on a Dask cluster when `client` is a
    `dask.distributed.Client` (`pip install flightgen[dask]`), in shards of
    about `shard_runs` runs (default: four shards per worker). Both give
    the same result, bit for bit."""
    with tempfile.TemporaryDirectory(prefix="flightgen-") as folder:
        path = _scenario_file(scenario, folder, base_dir)
        if client is not None:
            from . import _dask

            # The workers read the file by the path the client gives them.
            path = os.path.abspath(path)
            summary, runs_text, bands_text = _dask.run(client, path, int(runs), int(seed), shard_runs)
            return MonteCarlo(_columns_of(runs_text), _columns_of(bands_text), json.loads(summary))
        runs_csv, bands_csv = os.path.join(folder, "runs.csv"), os.path.join(folder, "bands.csv")
        args = ["montecarlo", path, f"--runs={int(runs)}", f"--seed={int(seed)}", "--json"]
        args += ["--csv", runs_csv, "--bands", bands_csv]
        summary = json.loads(_native.execute(args))
        return MonteCarlo(_columns(runs_csv), _columns(bands_csv), summary)
