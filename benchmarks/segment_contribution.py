"""Park's segment contributions: the one native call (dynamics/segment_contribution.hpp) against the N + 1
inverse-dynamics passes from Python that it replaced (written out below, as they were), on a 7-segment chain;
best of 5 repeats. Both give the same numbers (checked here).

Run: python benchmarks/segment_contribution.py   (figures in docs/benchmarks.md)
"""

import timeit

import numpy as np

import manikin


def python_passes(tree, q, w, a, threshold=1e-6):
    """The N + 1 passes of manikin 0.1.0's segment_contribution, percentages included."""
    full = manikin.inverse_dynamics(tree, q, w, a)
    n = len(tree)
    parents = np.array(tree.parents)
    has_parent = parents >= 0
    w_rel = w - np.where(has_parent, w[:, np.maximum(parents, 0)], 0.0)
    a_rel = a - np.where(has_parent, a[:, np.maximum(parents, 0)], 0.0)
    forces, moments = [], []
    for k in range(n):
        beyond = np.array([k in tree.path(i) for i in range(n)])
        r = manikin.inverse_dynamics(tree, q, w - np.outer(w_rel[:, k], beyond), a - np.outer(a_rel[:, k], beyond))
        forces.append(r.force)
        moments.append(r.moment)
    force, moment = np.stack(forces), np.stack(moments)
    total = np.concatenate([full.force, full.moment[..., np.newaxis]], axis=-1)
    changed = np.concatenate([force, moment[..., np.newaxis]], axis=-1)
    near_zero = np.abs(total) <= threshold
    with np.errstate(divide="ignore", invalid="ignore"):
        percent = np.where(near_zero, np.nan, 100.0 * (changed - total) / np.where(near_zero, 1.0, total))
    return moment, percent


def main():
    rng = np.random.default_rng(1)
    tree = manikin.PlanarChain([manikin.Segment(f"s{i}", 0.4, 2.0, 0.45, 0.3) for i in range(7)])
    for frames, number in ((1, 500), (100, 100), (1000, 20)):
        q, w, a = (rng.uniform(-1, 1, (frames, 7)) for _ in range(3))
        c = manikin.segment_contribution(tree, q, w, a)
        moment, percent = python_passes(tree, q, w, a)
        np.testing.assert_allclose(c.moment, moment, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(c.percent, percent, rtol=1e-9, atol=1e-9)
        def native_call(q=q, w=w, a=a):
            return manikin.segment_contribution(tree, q, w, a)

        native = min(timeit.repeat(native_call, number=number, repeat=5))
        loop = min(timeit.repeat(lambda q=q, w=w, a=a: python_passes(tree, q, w, a), number=number, repeat=5))
        print(f"T = {frames:4d}: native {native / number * 1e3:.3f} ms, Python passes {loop / number * 1e3:.3f} ms")


if __name__ == "__main__":
    main()
