"""flightgen from Python: the generated flight-dynamics kernels, trim, linear
models, modes, simulation, sweeps and Monte Carlo, at Rust speed.

Every vehicle the command line flies is here, through the one vehicle
interface; every answer has the command line's keys, and every error its
message (docs/python.md).

>>> import flightgen
>>> b747 = flightgen.Aircraft.shipped("b747")
>>> trim = b747.trim()
>>> round(trim.alpha_rad, 4)
0.079
"""

from ._native import AnalysisError, BATCH_LANES
from ._aircraft import Aircraft, LinearModel, Modes, Trim
from ._runs import MonteCarlo, Simulation, Sweep, montecarlo, simulate, sweep
from . import _dask, kernels  # noqa: F401 (_dask: Monte Carlo on a cluster, flightgen._dask)

__all__ = [
    "AnalysisError",
    "Aircraft",
    "BATCH_LANES",
    "LinearModel",
    "Modes",
    "MonteCarlo",
    "Simulation",
    "Sweep",
    "Trim",
    "kernels",
    "montecarlo",
    "simulate",
    "sweep",
]
