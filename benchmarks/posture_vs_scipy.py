"""Posture prediction: manikin's native SLSQP (NLopt) against SciPy's SLSQP on the same problem, in one run.

Both solve the corrected model of the 24 Appendix D tasks with the thesis's body, the same analytic
objective, gradient, constraints and Jacobians (SciPy calls manikin's ``PostureProblem`` through the
bindings), the same objective scale and bounds, from the same starts:

* local solve: from the thesis's INIT posture, each task ``--repeats`` times; the median time per solve;
* multistart: ``--starts`` seeded uniform starts per task; the time per start.

manikin is timed twice: as it ships (the arms tied, deferred ranges of motion, Gauss-Newton steps onto
the closures: SolverOptions.tie_arms / defer_ranges / closure_steps), and with those off, so that NLopt
sees exactly the problem SciPy sees (10 variables, every row, the same start).

The figures go to docs/benchmarks.md. SciPy is a benchmark-only dependency (``pip install ".[bench]"``).

Run: ``python benchmarks/posture_vs_scipy.py [--repeats 20] [--starts 20]``
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
from scipy.optimize import minimize

from manikin import _core
from manikin.posture import WorkerBody
from manikin.posture.predict import _options
from manikin.posture.thesis import appendix_d_tasks


def scipy_solve(problem, x0, scale, ftol):
    """SciPy SLSQP on a manikin PostureProblem (SciPy wants c(x) ≥ 0; manikin's inequalities are ≤ 0)."""
    cache = {}

    def at(x):
        key = x.tobytes()
        if key not in cache:
            cache.clear()
            cache[key] = problem.evaluate(x)
        return cache[key]

    constraints = [
        {"type": "eq", "fun": lambda x: at(x).equalities, "jac": lambda x: at(x).equality_jacobian},
        {
            "type": "ineq",
            "fun": lambda x: -at(x).inequalities,
            "jac": lambda x: -at(x).inequality_jacobian,
        },
    ]
    r = minimize(
        lambda x: (at(x).objective / scale, at(x).gradient / scale),
        x0,
        jac=True,
        method="SLSQP",
        bounds=list(zip(problem.lower, problem.upper)),
        constraints=constraints,
        options={"maxiter": 3000, "ftol": ftol},
    )
    return r.x, r.nfev


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=20, help="local solves per task (default 20)")
    ap.add_argument("--starts", type=int, default=20, help="multistart starts per task (default 20)")
    args = ap.parse_args(argv)

    body = WorkerBody.from_anthropometry()
    model = body._native()
    options, _ = _options(None, None, 0.5, False, (), 9.81)
    tasks = [t._native() for t in appendix_d_tasks()]
    problems = [_core.PostureProblem(model, t, options) for t in tasks]
    solver = _core.SolverOptions()
    # The native automatic scale: (0.1 × body weight × height)², as in predict_posture.
    height = sum(s.length for s in (body.shank, body.thigh, body.torso, body.neck_head))
    scale = (0.1 * model.total_mass * 9.81 * height) ** 2

    plain = _core.SolverOptions()
    plain.tie_arms = plain.defer_ranges = False
    plain.closure_steps = 0
    variants = {"manikin": solver, "manikin, reductions off": plain}
    ftol = solver.ftol_rel

    native_t = {k: [] for k in variants}
    native_wall, scipy_t, gaps, feasible = [], [], [], {k: 0 for k in [*variants, "SciPy"]}
    for _ in range(args.repeats):
        for task, problem in zip(tasks, problems):
            for name, so in variants.items():
                t0 = time.perf_counter()
                r = _core.predict_posture(model, task, options, so)
                if so is solver:
                    native_wall.append(time.perf_counter() - t0)
                native_t[name].append(r.solve_time_s)  # the native solve alone, without the Python result
                feasible[name] += r.success
            x0 = problem.initial()
            t0 = time.perf_counter()
            xs, _ = scipy_solve(problem, x0, scale, ftol)
            scipy_t.append(time.perf_counter() - t0)
            e = problem.evaluate(xs)
            ok = e.max_violation <= solver.feasibility_tolerance
            feasible.SciPy += ok
            if r.success and ok:
                gaps.append(abs(e.objective - r.objective) / r.objective)
    n_local = len(scipy_t)
    med_scipy = statistics.median(scipy_t)
    print(f"local solve from INIT, {n_local} solves per solver:")
    for name in variants:
        med = statistics.median(native_t[name])
        print(
            f"  {name:24s} median {med * 1e6:8.1f} us  feasible {feasible[name]}/{n_local}"
            f"  SciPy / this {med_scipy / med:.1f}x"
        )
    print(f"  {'SciPy SLSQP':24s} median {med_scipy * 1e6:8.1f} us  feasible {feasible['SciPy']}/{n_local}")
    print(
        f"  manikin called from Python, native result included: {statistics.median(native_wall) * 1e6:.1f} us;"
        f"  objective gap (reductions off vs SciPy) where both feasible: median {statistics.median(gaps):.1e},"
        f" max {max(gaps):.1e}"
    )

    # Multistart: the same uniform starts in the bounds for both (numpy's generator, seed 0).
    rng = np.random.default_rng(0)
    starts = [rng.uniform(p.lower, p.upper, (args.starts, p.size)) for p in problems]
    native_s = {k: 0.0 for k in variants}
    best_native = {k: [] for k in variants}
    for name, so in variants.items():
        for task, xs0 in zip(tasks, starts):
            best = np.inf
            for x0 in xs0:
                s = _core.SolverOptions()
                s.tie_arms, s.defer_ranges, s.closure_steps = so.tie_arms, so.defer_ranges, so.closure_steps
                s.initial = x0
                r = _core.predict_posture(model, task, options, s)
                native_s[name] += r.solve_time_s
                if r.success:
                    best = min(best, r.objective)
            best_native[name].append(best)
    t0 = time.perf_counter()
    best_scipy = []
    for problem, xs0 in zip(problems, starts):
        best = np.inf
        for x0 in xs0:
            xs, _ = scipy_solve(problem, x0, scale, ftol)
            e = problem.evaluate(xs)
            if e.max_violation <= solver.feasibility_tolerance:
                best = min(best, e.objective)
        best_scipy.append(best)
    scipy_s = time.perf_counter() - t0
    n = len(tasks) * args.starts
    print(
        f"multistart, {len(tasks)} tasks x {args.starts} starts (SciPy {scipy_s / n * 1e6:.1f} us per start):"
    )
    for name in variants:
        agree = sum(abs(a - b) <= 1e-3 * a for a, b in zip(best_native[name], best_scipy))
        print(
            f"  {name:24s} {native_s[name] / n * 1e6:8.1f} us per start;  SciPy / this {scipy_s / native_s[name]:.1f}x;"
            f"  best objectives agree with SciPy's (0.1 %) in {agree}/{len(tasks)} tasks"
        )


if __name__ == "__main__":
    main()
