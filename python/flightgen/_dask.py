"""Monte Carlo on a Dask cluster: the runs cut into shards by run index,
each flown on a worker, put together on the client into the command line's
own outputs. Run i's draws depend on (seed, i) alone, and every shard
starts at a multiple of the batched kernels' lanes, so the result is the
single-process run's bit for bit, whatever the number of workers."""

from __future__ import annotations

import functools
import math
from typing import Any, List, Optional, Tuple

from . import _native


@functools.lru_cache(maxsize=8)
def _plan(path: str) -> _native.MonteCarloPlan:
    """The scenario, read once per process (client and each worker)."""
    return _native.MonteCarloPlan.load(path)


def fly_shard(path: str, seed: int, first: int, count: int) -> list:
    """Runs `first .. first + count` of the scenario at `path` (on a worker)."""
    return _plan(path).fly_shard(seed, first, count)


def shards(runs: int, workers: int, shard_runs: Optional[int] = None) -> List[Tuple[int, int]]:
    """(first, count) of each shard: about four per worker by default, each
    a whole number of lanes but the last."""
    lanes = _native.MonteCarloPlan.lanes()
    size = shard_runs if shard_runs is not None else math.ceil(runs / (4 * max(workers, 1)))
    if size < 1:
        raise ValueError(f"shard_runs={shard_runs}: a shard flies at least one run")
    size = math.ceil(size / lanes) * lanes
    return [(first, min(size, runs - first)) for first in range(0, runs, size)]


def run(client: Any, path: str, runs: int, seed: int, shard_runs: Optional[int]) -> Tuple[str, str, str]:
    """(summary JSON, per-run CSV, bands CSV) of `runs` runs flown on the
    cluster of `client` (a `dask.distributed.Client`). The scenario's files
    must be readable at the same paths on every worker."""
    plan = _plan(path)
    plan.check(runs)
    workers = len(client.scheduler_info().get("workers", {}))
    futures = [
        client.submit(fly_shard, path, seed, first, count, pure=False)
        for first, count in shards(runs, workers, shard_runs)
    ]
    return plan.assemble(seed, runs, client.gather(futures))
