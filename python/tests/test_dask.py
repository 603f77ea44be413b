"""Monte Carlo on a Dask LocalCluster of two worker processes: the same
result as the single-process run, bit for bit, for any sharding."""

import numpy as np
import pytest

import flightgen
from conftest import SCENARIOS

distributed = pytest.importorskip("dask.distributed")

SCENARIOS_DISPERSED = [
    # Flown in the batched kernels' lanes (the coefficient-form 747).
    SCENARIOS / "b747-elevator-doublet-dispersed.toml",
    # Flown run by run on the vehicle's own kernels (the F-16).
    SCENARIOS / "f16-elevator-doublet-dispersed.toml",
]


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    with distributed.Client(cluster) as client:
        yield client
    cluster.close()


def assert_same(a: flightgen.MonteCarlo, b: flightgen.MonteCarlo) -> None:
    assert a.summary == b.summary
    for table in ("runs", "bands"):
        x, y = getattr(a, table), getattr(b, table)
        assert list(x) == list(y)
        for name in x:
            # Bit for bit: NaN where one has NaN, equal elsewhere.
            np.testing.assert_array_equal(x[name], y[name])


@pytest.mark.parametrize("scenario", SCENARIOS_DISPERSED, ids=lambda p: p.stem)
@pytest.mark.parametrize("shard_runs", [None, 1, 5])
def test_dask_is_the_single_process_run(client, scenario, shard_runs):
    single = flightgen.montecarlo(scenario, runs=23, seed=5)
    spread = flightgen.montecarlo(scenario, runs=23, seed=5, client=client, shard_runs=shard_runs)
    assert_same(spread, single)


def test_shards_cover_every_run_in_lanes():
    lanes = flightgen._native.MonteCarloPlan.lanes()
    cut = flightgen._dask.shards(1001, workers=2, shard_runs=10)
    assert cut[0][0] == 0 and sum(count for _, count in cut) == 1001
    assert all(first % lanes == 0 for first, _ in cut)
    assert all(a + n == b for (a, n), (b, _) in zip(cut, cut[1:]))


def test_bad_run_counts_are_refused(client):
    scenario = SCENARIOS_DISPERSED[0]
    with pytest.raises(ValueError, match="--runs 0 must be from 1"):
        flightgen.montecarlo(scenario, runs=0, client=client)
    with pytest.raises(ValueError, match="--runs 0 must be from 1"):
        flightgen.montecarlo(scenario, runs=0)
