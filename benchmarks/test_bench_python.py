"""pytest-benchmark figures of the Python layer (not part of the test suite; figures in docs/benchmarks.md).

Run: pip install ".[bench]" && pytest benchmarks --benchmark-only
"""

import numpy as np
import pytest

import manikin

CHAIN = manikin.PlanarChain([manikin.Segment(f"s{i}", 0.3, 2.0, 0.45, 0.3) for i in range(10)])
RNG = np.random.default_rng(0)


def test_single_posture_kinematics(benchmark):
    q = RNG.uniform(-3, 3, 10)
    benchmark(CHAIN.kinematics, q)


@pytest.mark.parametrize("frames", [1_000, 100_000])
def test_trajectory_kinematics_with_accelerations(benchmark, frames):
    q = RNG.uniform(-3, 3, (frames, 10))
    benchmark(CHAIN.kinematics, q, q, q)


def test_trajectory_jacobian_100k(benchmark):
    q = RNG.uniform(-3, 3, (100_000, 10))
    benchmark(CHAIN.jacobian, q, 9)


def test_scale_deleva(benchmark):
    benchmark(manikin.anthropometry.segments, "deleva_male", mass=80, stature=1.8)


def test_inverse_dynamics_100k_frames(benchmark):
    """Segment-frames per second of the Python batch call: 10 segments × 10⁵ frames per call."""
    q = RNG.uniform(-3, 3, (100_000, 10))
    benchmark(manikin.inverse_dynamics, CHAIN, q, q, q)


def test_inverse_dynamics_relative_100k_frames(benchmark):
    q = RNG.uniform(-3, 3, (100_000, 10))
    benchmark(manikin.inverse_dynamics, CHAIN, q, q, q, method="relative")
