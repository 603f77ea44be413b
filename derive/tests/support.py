"""Shared helpers for the derive tests: random points, evaluation, comparison."""

from __future__ import annotations

import math
import random
from typing import Sequence

import casadi as ca


def evaluate(function: ca.Function, *arguments: Sequence[float]) -> list[list[float]]:
    """Nonzeros (CCS order) of every output of a casadi.Function."""
    results = function(*[ca.DM(list(argument)) for argument in arguments])
    if function.n_out() == 1:
        results = [results]
    return [[float(value) for value in ca.DM(result).nonzeros()] for result in results]


def dense_column_major(function: ca.Function, output: int, nonzeros: Sequence[float]) -> list[list[float]]:
    """Rows × columns matrix of one output, from its CCS nonzeros."""
    sparsity = function.sparsity_out(output)
    matrix = [[0.0] * sparsity.size2() for _ in range(sparsity.size1())]
    colind, row = sparsity.colind(), sparsity.row()
    for column in range(sparsity.size2()):
        for k in range(colind[column], colind[column + 1]):
            matrix[row[k]][column] = nonzeros[k]
    return matrix


def uniform(rng: random.Random, ranges: Sequence[tuple[float, float]]) -> list[float]:
    return [rng.uniform(low, high) for low, high in ranges]


def rigid_body_state(rng: random.Random) -> list[float]:
    return uniform(rng, [(-100, 250), (-30, 30), (-40, 40), (-2, 2), (-2, 2), (-2, 2),
                         (-3, 3), (-1.3, 1.3), (-3, 3), (-1e4, 1e4), (-1e4, 1e4), (-1e4, 100)])


def rigid_body_input(rng: random.Random) -> list[float]:
    return uniform(rng, [(-1e5, 1e5)] * 3 + [(-1e5, 1e5)] * 3)


def symmetric_parameters(rng: random.Random) -> list[float]:
    ix, iz = rng.uniform(1e3, 5e4), rng.uniform(1e3, 5e4)
    # |Ixz| < sqrt(Ix Iz) keeps the tensor positive definite.
    ixz = rng.uniform(-0.5, 0.5) * math.sqrt(ix * iz)
    return [rng.uniform(500, 3e4), rng.uniform(9.7, 9.9), ix, rng.uniform(1e3, 5e4), iz, ixz]


def full_tensor_parameters(rng: random.Random) -> list[float]:
    m, g, ix, iy, iz, ixz = symmetric_parameters(rng)
    ixy = rng.uniform(-0.2, 0.2) * math.sqrt(ix * iy)
    iyz = rng.uniform(-0.2, 0.2) * math.sqrt(iy * iz)
    return [m, g, ix, iy, iz, ixy, iyz, ixz]


def max_relative_error(actual: Sequence[float], expected: Sequence[float]) -> float:
    """Largest |a − e| / max(|e|, scale), with scale the vector's largest
    magnitude times 1e-3 so that entries near zero do not dominate."""
    scale = max((abs(e) for e in expected), default=0.0) * 1e-3
    worst = 0.0
    for a, e in zip(actual, expected, strict=True):
        denominator = max(abs(e), scale, 1e-300)
        worst = max(worst, abs(a - e) / denominator)
    return worst
