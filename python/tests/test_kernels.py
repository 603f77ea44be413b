"""The raw kernels: one point and a batch give the same bits, the Jacobian
is the linear model's A and matches central differences of ẋ, and every
kernel of the registry is callable with its own sizes."""

import numpy as np
import pytest

import flightgen
from flightgen import kernels


@pytest.fixture(scope="module")
def point():
    aircraft = flightgen.Aircraft.shipped("b747")
    trim = aircraft.trim()
    return aircraft, trim, np.array(list(aircraft.parameters.values()))


def test_batch_is_bit_for_bit_each_point(point):
    _, trim, p = point
    rng = np.random.default_rng(1)
    n = 3 * flightgen.BATCH_LANES + 5  # whole groups of lanes and a remainder
    x = trim.state + rng.normal(0, 0.05, (n, trim.state.size)) * np.abs(trim.state + 1)
    u = np.tile(trim.controls, (n, 1))
    batch = kernels.aircraft_xdot(x, u, np.tile(p, (n, 1)))
    assert batch.shape == (n, 12)
    for i in range(n):
        np.testing.assert_array_equal(batch[i], kernels.aircraft_xdot(x[i], u[i], p))


def test_fused_jacobian_is_the_body_axes_a(point):
    aircraft, trim, p = point
    xdot, a, b = kernels.aircraft_fused(trim.state, trim.controls, p)
    model = aircraft.linearize(trim, axes="body")
    np.testing.assert_array_equal(a, model.A)
    np.testing.assert_array_equal(b, model.B)
    np.testing.assert_array_equal(xdot, kernels.aircraft_xdot(trim.state, trim.controls, p))


def test_jacobian_matches_central_differences(point):
    _, trim, p = point
    _, a, _ = kernels.aircraft_fused(trim.state, trim.controls, p)
    for j in range(12):
        h = 1e-6 * max(1.0, abs(trim.state[j]))
        up, down = trim.state.copy(), trim.state.copy()
        up[j] += h
        down[j] -= h
        column = (
            kernels.aircraft_xdot(up, trim.controls, p) - kernels.aircraft_xdot(down, trim.controls, p)
        ) / (2 * h)
        # Central differences of a smooth ẋ at step 1e-6: error ~1e-8 relative.
        np.testing.assert_allclose(a[:, j], column, rtol=1e-6, atol=1e-8)


def test_every_kernel_runs_at_its_sizes():
    for name in kernels.names():
        described = kernels.info(name)
        inputs = [np.full(arg["nnz"], 0.5) for arg in described["inputs"]]
        outputs = getattr(kernels, name)(*inputs)
        outputs = outputs if isinstance(outputs, tuple) else (outputs,)
        assert len(outputs) == len(described["outputs"])
        for out, arg in zip(outputs, described["outputs"]):
            nrow, ncol = arg["shape"]
            assert out.shape == ((nrow,) if ncol == 1 else (nrow, ncol)), name


def test_wrong_sizes_are_refused(point):
    _, trim, p = point
    with pytest.raises(ValueError, match="input `u`: expected 4 values"):
        kernels.aircraft_xdot(trim.state, trim.controls[:3], p)
    with pytest.raises(ValueError, match="takes 3 inputs"):
        kernels.aircraft_xdot(trim.state, trim.controls)
    with pytest.raises(AttributeError, match="names()"):
        kernels.no_such_kernel
