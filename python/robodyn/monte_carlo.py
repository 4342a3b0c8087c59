"""Monte-Carlo bands through robodyn.batch: the uncertainty notebook's double pendulum
(examples/notebooks/02_double_pendulum_uncertainty.ipynb) released at rest from angles drawn
from N(theta0, sigma0^2), each draw one batch scenario, the band the mean and standard
deviation of the sampled angles at every sample time.

    from robodyn import monte_carlo
    draws = monte_carlo.draw_starts(theta0, sigma0, 200, seed=0)
    t, mean, sigma = monte_carlo.band(monte_carlo.run_pendulum(urdf, draws, 5.0, workers=2))
    t, mean, sigma = monte_carlo.band(monte_carlo.run_pendulum(urdf, draws, 5.0, client=client))
    t, mean, sigma = monte_carlo.sequential_band(urdf, draws, 5.0)   # one after the other

The scenarios are passive (controller "none", off the ground, RK4 at dt, samples every
sample_interval), so each run takes the very steps of ``robodyn.simulate(state, T,
integrator="rk4", dt=dt, sample_interval=...)``: the batch band equals the sequential one
bit for bit, which python/tests/test_batch.py checks.
"""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from . import batch

__all__ = ["draw_starts", "pendulum_scenarios", "run_pendulum", "band", "sequential_band"]


def draw_starts(theta0: Sequence[float], sigma0: Sequence[float], samples: int, seed: int = 0) -> np.ndarray:
    """samples x len(theta0) starting angles from N(theta0, diag(sigma0)^2), as the notebook draws them."""
    rng = np.random.default_rng(seed)
    theta0, sigma0 = np.asarray(theta0, dtype=float), np.asarray(sigma0, dtype=float)
    return np.array([theta0 + sigma0 * rng.standard_normal(theta0.size) for _ in range(samples)])


def pendulum_scenarios(urdf: str, starts: np.ndarray, duration: float, dt: float = 1e-3,
                       sample_interval: float = 0.01) -> list:
    """One passive scenario per row of ``starts`` (q; released at rest), trajectory recorded."""
    return [batch.Scenario(urdf=urdf, ground=False, q=[float(x) for x in q0],
                           controller=batch.Controller(name="none"), duration=duration,
                           integrator="rk4", dt=dt, record_trajectory=True, sample_interval=sample_interval)
            for q0 in starts]


def run_pendulum(urdf: str, starts: np.ndarray, duration: float, dt: float = 1e-3,
                 sample_interval: float = 0.01, workers: int = 0, client=None,
                 chunk_size: Optional[int] = None) -> list:
    """The draws through robodyn.batch.run (threads, or Dask with ``client``)."""
    return batch.run(pendulum_scenarios(urdf, starts, duration, dt, sample_interval), workers=workers,
                     client=client, chunk_size=chunk_size, progress=False)


def band(results: list, key: str = "q"):
    """(t, mean, sigma) over the runs' trajectories (population sigma, as numpy's std).

    Every run must have completed with the same sample times; otherwise ValueError naming the
    first that did not (a band over runs that stopped early would be silently biased)."""
    if not results:
        raise ValueError("band: no results")
    for i, r in enumerate(results):
        if r.get("status") != "completed" or "trajectory" not in r:
            raise ValueError("band: run %d did not complete with a trajectory (%s: %s)"
                             % (i, r.get("status"), r.get("message")))
    t = results[0]["trajectory"]["t"]
    for i, r in enumerate(results):
        if not np.array_equal(r["trajectory"]["t"], t):
            raise ValueError("band: run %d has other sample times than run 0" % i)
    samples = np.stack([r["trajectory"][key] for r in results])
    return t, samples.mean(axis=0), samples.std(axis=0)


def sequential_band(urdf: str, starts: np.ndarray, duration: float, dt: float = 1e-3,
                    sample_interval: float = 0.01, key: str = "q"):
    """The same band from robodyn.simulate, one run after the other (the notebook's way)."""
    from . import _robodyn as rd

    mechanism = rd.Mechanism.from_urdf(urdf)
    runs = []
    for q0 in starts:
        s = rd.MechanismState(mechanism)
        s.q = np.asarray(q0, dtype=float)
        r = rd.simulate(s, duration, integrator="rk4", dt=dt, sample_interval=sample_interval)
        if not r.ok:
            raise ValueError("sequential_band: a run failed: " + r.message)
        runs.append({"status": "completed", "trajectory": {"t": r.t, "q": r.q, "v": r.v}})
    return band(runs, key)
