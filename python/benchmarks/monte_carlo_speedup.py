"""The uncertainty notebook's Monte-Carlo band (double pendulum released at rest from
theta = (60, 30) deg +- 1 deg, RK4 at 1 ms, samples every 10 ms) computed one run after the
other (robodyn.simulate in a loop, the notebook's way), through robodyn.batch on 1 and 2
threads, and on a Dask LocalCluster of 2 single-threaded worker processes (loopback, no
dashboard). Prints each wall time (best of --repeat), the speed-up over the sequential loop,
and checks every band equals the sequential one bit for bit.

    PYTHONPATH=build/python python3 python/benchmarks/monte_carlo_speedup.py [--samples 200] [--duration 5]
"""
import argparse
import math
import os
import pathlib
import time

import numpy as np

from robodyn import monte_carlo

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = pathlib.Path(os.environ.get("ROBODYN_MODELS_DIR", ROOT / "models"))


def best_of(repeat, f):
    best, out = math.inf, None
    for _ in range(repeat):
        start = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - start)
    return best, out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--samples", type=int, default=200)
    p.add_argument("--duration", type=float, default=5.0)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--no-dask", action="store_true")
    args = p.parse_args()
    urdf = str(MODELS / "double_pendulum" / "double_pendulum.urdf")
    draws = monte_carlo.draw_starts(np.radians([60.0, 30.0]), np.radians([1.0, 1.0]), args.samples, seed=0)
    T = args.duration
    print("%d Monte-Carlo runs of %.1f s (double pendulum, RK4 at 1 ms), best of %d"
          % (args.samples, T, args.repeat))
    t_seq, reference = best_of(args.repeat, lambda: monte_carlo.sequential_band(urdf, draws, T))
    rows = [("one after the other (robodyn.simulate loop)", t_seq, reference)]
    for workers in (1, 2):
        t, results = best_of(args.repeat, lambda: monte_carlo.run_pendulum(urdf, draws, T, workers=workers))
        rows.append(("robodyn.batch, %d thread%s" % (workers, "s" if workers > 1 else ""), t,
                     monte_carlo.band(results)))
    if not args.no_dask:
        from distributed import Client, LocalCluster
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None) as cluster, Client(cluster) as client:
            monte_carlo.run_pendulum(urdf, draws[:2], 0.01, client=client)  # workers import robodyn once
            chunk = max(1, args.samples // 8)
            t, results = best_of(args.repeat, lambda: monte_carlo.run_pendulum(
                urdf, draws, T, client=client, chunk_size=chunk))
            rows.append(("Dask LocalCluster, 2 workers, %d tasks" % math.ceil(args.samples / chunk), t,
                         monte_carlo.band(results)))
    print("%-46s %9s %10s %9s" % ("runner", "wall [s]", "runs/s", "speed-up"))
    for name, t, band in rows:
        same = all(np.array_equal(a, b) for a, b in zip(band, reference))
        print("%-46s %9.3f %10.1f %8.2fx%s" % (name, t, args.samples / t, t_seq / t,
                                               "" if same else "  BAND DIFFERS"))
        if not same:
            raise SystemExit("the band of '%s' differs from the sequential one" % name)
    t, mean, sigma = reference
    print("final sigma of theta1, theta2: %.3f, %.3f deg" % tuple(np.degrees(sigma[-1])))


if __name__ == "__main__":
    main()
