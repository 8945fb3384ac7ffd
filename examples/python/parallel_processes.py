"""Posture predictions in worker processes (multiprocessing, as joblib and Dask use it): the bodies, tasks and
options go to the processes by pickle, the results come back by pickle, and each equals the one predicted here.

Run: python examples/python/parallel_processes.py [--processes 2]

(For many tasks on one machine, `manikin.posture.predict(body, tasks, threads=...)` is faster: native threads
share the body without copying it. Processes are for work spread over machines or mixed with Python code.)
"""

import argparse
import multiprocessing
from concurrent.futures import ProcessPoolExecutor

import manikin.ergonomics as me
import manikin.posture as mp


def predict_one(body, task, assessment):
    """Runs in a worker process: everything it gets and returns crosses by pickle."""
    return mp.predict(body, task, assessment=assessment)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--processes", type=int, default=2)
    args = parser.parse_args()

    # a woman of 1.63 m and 60 kg (de Leva's proportions, the thesis's foot scaled to her), assessed as a woman
    body = mp.WorkerBody.from_anthropometry("deleva_female", stature=1.63, mass=60.0, foot="scaled")
    assessment = me.AssessmentOptions(low_back=me.LowBack(sex="female"), strength=me.Strength(sex="female"))
    tasks = [mp.Task(h, (0.0, -f)) for h in (0.6, 1.0, 1.4) for f in (30.0, 60.0)]
    context = multiprocessing.get_context("spawn")  # a fresh interpreter per process, as on macOS and Windows
    with ProcessPoolExecutor(max_workers=args.processes, mp_context=context) as pool:
        remote = list(pool.map(predict_one, [body] * len(tasks), tasks, [assessment] * len(tasks)))
    local = mp.predict(body, tasks, assessment=assessment)
    same = sum(r == s for r, s in zip(remote, local))
    print(f"{len(tasks)} tasks in {args.processes} processes: {same} of {len(tasks)} results equal to this "
          "process's")
    for r in remote:
        print(f"  {r.task.hand_height:.1f} m, {-r.task.load_r[1]:.0f} N per hand: {r.verdict or r.reason}, "
              f"L5/S1 {r.l5s1_compression:.0f} N, {r.population_percent_capable:.1f} % capable ({r.limiting_joint})")
    if same != len(tasks):
        raise SystemExit("a result that crossed processes differs from the one predicted here")


if __name__ == "__main__":
    main()
