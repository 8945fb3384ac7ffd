"""What the ergonomic assessment costs (docs/benchmarks.md, "The ergonomic assessment"): predict() on the
thesis's 24 tasks with and without the default assessment; assess() of one posture; the force polygon and
the largest hand force of one posture; max_acceptable_load of one task; the lifting equation.

    python benchmarks/ergonomics_cost.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import time

import manikin.ergonomics as me
import manikin.posture as mp


def best_of(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    body, tasks = mp.thesis_body(), mp.thesis.appendix_d_tasks()
    with_ = best_of(lambda: mp.predict(body, tasks), args.repeat)
    without = best_of(lambda: mp.predict(body, tasks, assessment=None), args.repeat)
    print(f"predict, 24 tasks, adaptive multistart, one thread: {with_ * 1e3:.1f} ms with the assessment, "
          f"{without * 1e3:.1f} ms without ({(with_ / without - 1) * 100:+.1f} %)")
    one = mp.Task(1.0, (0.0, -50.0))
    single = best_of(lambda: [mp.predict(body, one, starts=1) for _ in range(200)], args.repeat) / 200
    single_none = best_of(lambda: [mp.predict(body, one, starts=1, assessment=None) for _ in range(200)],
                          args.repeat) / 200
    print(f"predict, one task, one start: {single * 1e6:.0f} µs with, {single_none * 1e6:.0f} µs without")
    r = mp.predict(body, one)
    n = 200
    assess = best_of(lambda: [me.assess(body, r) for _ in range(n)], args.repeat) / n
    force = best_of(lambda: [me.largest_hand_force(body, r, 0.0) for _ in range(50)], args.repeat) / 50
    polygon = best_of(lambda: [me.force_polygon(body, r, friction=0.4) for _ in range(20)], args.repeat) / 20
    print(f"assess() of a result: {assess * 1e6:.0f} µs; largest_hand_force: {force * 1e3:.2f} ms; "
          f"force_polygon: {polygon * 1e3:.2f} ms")
    loads = []
    for h in (1.5, 1.0, 0.5):
        t = time.perf_counter()
        a = mp.max_acceptable_load(body, h)
        loads.append((h, time.perf_counter() - t, a.predictions))
    print("max_acceptable_load: " + ", ".join(f"{h} m {dt * 1e3:.0f} ms ({k} predictions)" for h, dt, k in loads))
    lift = me.lifting_task(10.0, horizontal=0.4, vertical=0.3, travel=0.5, lifts_per_minute=3, duration="moderate")
    per = best_of(lambda: [me.lifting_equation(lift) for _ in range(10000)], args.repeat) / 10000
    print(f"lifting_equation: {per * 1e6:.2f} µs per call")


if __name__ == "__main__":
    main()
