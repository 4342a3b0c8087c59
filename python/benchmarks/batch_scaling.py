"""Scaling of robodyn.batch on this machine: scenarios per second with 1 and 2 threads, and
through a Dask LocalCluster of 2 single-threaded worker processes (loopback, no dashboard);
then the Dask overhead per task, from tasks of (almost) zero work and from the time per task
at several task lengths.

    PYTHONPATH=build/python python3 python/benchmarks/batch_scaling.py [--scenarios 32] [--duration 2]

The scenarios are Atlas push-recovery runs under the QP controller (300 Hz, RK4 at 1/600 s).
"""
import argparse
import math
import os
import pathlib
import time

from robodyn import batch

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = pathlib.Path(os.environ.get("ROBODYN_MODELS_DIR", ROOT / "models"))


def push_sweep(n, duration):
    atlas = str(MODELS / "atlas" / "atlas.urdf")
    return [batch.Scenario(urdf=atlas, duration=duration,
                           push=batch.Push(force=(150 * math.cos(2 * math.pi * i / n),
                                                  150 * math.sin(2 * math.pi * i / n), 0.0)))
            for i in range(n)]


def timed(f, repeat=3):
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--scenarios", type=int, default=32)
    p.add_argument("--duration", type=float, default=2.0)
    args = p.parse_args()
    work = push_sweep(args.scenarios, args.duration)
    n = len(work)
    t1 = timed(lambda: batch.run(work, workers=1, progress=False))
    t2 = timed(lambda: batch.run(work, workers=2, progress=False))
    print("%d scenarios of %.1f s simulated" % (n, args.duration))
    print("threads 1: %.2f s  %.1f scenarios/s" % (t1, n / t1))
    print("threads 2: %.2f s  %.1f scenarios/s  (%.2fx one thread)" % (t2, n / t2, t1 / t2))

    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        batch.run(work[:2], client=client, progress=False)  # workers import robodyn once
        chunk = max(1, n // 8)
        td = timed(lambda: batch.run(work, client=client, chunk_size=chunk, progress=False))
        print("dask 2 workers (%d tasks of %d): %.2f s  %.1f scenarios/s  (%.2fx one thread)"
              % (math.ceil(n / chunk), chunk, td, n / td, t1 / td))
        empty = [batch.Scenario(urdf=work[0].urdf, duration=0.0) for _ in range(64)]
        te = timed(lambda: batch.run(empty, client=client, chunk_size=1, progress=False))
        te_local = timed(lambda: batch.run(empty, workers=1, progress=False))
        # Two workers share the 64 tasks: each spends te on 32 of them, the scenarios' own
        # cost taken out.
        per_task = (2 * te - te_local) / 64
        print("dask overhead per task: %.1f ms (64 tasks of one zero-length scenario)" % (1e3 * per_task))
        per_scenario = t1 / n
        for chunk in (1, 2, 4, 8):
            tc = timed(lambda: batch.run(work, client=client, chunk_size=chunk, progress=False), repeat=2)
            ideal = n * per_scenario / 2
            print("  chunk %d (task %.0f ms): %.2f s, efficiency %.0f%% of 2 ideal workers"
                  % (chunk, 1e3 * chunk * per_scenario, tc, 100 * ideal / tc))


if __name__ == "__main__":
    main()
