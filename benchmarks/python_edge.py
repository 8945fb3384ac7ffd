"""The Python edge's cost: wall time of one posture.predict / reach.predict call from a Python loop against
the native solve's own time (solve_time_s, measured inside the C++ call), median over many calls.

Run: python benchmarks/python_edge.py [--calls 3000]   (figures in docs/benchmarks.md)
"""

import argparse
import statistics
import time

import manikin.posture as mp
from manikin import reach


def measure(call, calls):
    for _ in range(200):  # warm the caches (native body, options, task)
        call()
    wall, native = [], []
    for _ in range(calls):
        t0 = time.perf_counter()
        r = call()
        wall.append(time.perf_counter() - t0)
        native.append(r.solve_time_s)
    return statistics.median(wall), statistics.median(native)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--calls", type=int, default=3000)
    args = parser.parse_args()
    task, body = mp.Task(1.0, (0.0, -50.0)), mp.WorkerBody.from_anthropometry()
    reach_body = reach.ReachBody.from_anthropometry("deleva_male", stature=1.80)
    cases = {
        "posture.predict(body, Task(1.0, (0, -50)), starts=1)": lambda: mp.predict(body, task, starts=1),
        "reach.predict(body, (0.25, 0.75, 0.35)), 10 steps": lambda: reach.predict(reach_body, (0.25, 0.75, 0.35)),
    }
    for name, call in cases.items():
        wall, native = measure(call, args.calls)
        print(f"{name}: wall {wall * 1e6:.1f} us, native {native * 1e6:.1f} us, ratio {wall / native:.3f}")


if __name__ == "__main__":
    main()
