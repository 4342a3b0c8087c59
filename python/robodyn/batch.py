"""Many simulations at once: balancing scenarios as plain data, run on threads or on Dask.

    from robodyn import batch
    scenarios = [batch.Scenario(push=batch.Push(force=(f, 0, 0)), duration=1.0) for f in (100, 200)]
    results = batch.run(scenarios, workers=2)                 # threads, GIL released
    results = batch.run(scenarios, client=distributed.Client("tcp://host:8786"))
    frame = batch.to_dataframe(results)                        # with pandas

A scenario is a :class:`Scenario` or a dict with the same keys (nested dicts for
``controller``, ``push`` and ``contact``); docs/batch.md lists every key and default. Each
result is a dict: status, message, standing, max_foot_slip, com_excursion, com_height_min,
final_time, steps, wall_time (and trajectory when ``record_trajectory``). Every value but
wall_time is the same bit for bit for any number of threads or Dask workers.
"""
from __future__ import annotations

import dataclasses
import math
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Optional, Sequence, Union

from . import _robodyn

__all__ = ["Controller", "Push", "Contact", "Scenario", "run", "to_dataframe", "ProgressBar"]


@dataclass
class Controller:
    """The controller and its parameters (qp: the QP standing controller; pd-hold; none: zero
    torque, a passive run)."""
    name: str = "qp"
    rate: float = 300.0
    com_kp: float = 10.0
    pelvis_kp: float = 20.0
    posture_kp: float = 100.0
    posture_kd: float = 20.0
    mu: float = 0.8
    pelvis: str = "pelvis"
    feet: list = field(default_factory=lambda: ["l_foot", "r_foot"])
    pd_frequency: float = 25.0


@dataclass
class Push:
    """A world-frame force [N] at a body point during [start, start + duration) [s]."""
    body: str = "pelvis"
    force: tuple = (0.0, 0.0, 0.0)
    point: tuple = (0.0, 0.0, 0.0)
    start: float = 0.5
    duration: float = 0.1


@dataclass
class Contact:
    """The foot contact law: Hunt-Crossley normal force, viscoelastic Coulomb friction."""
    stiffness: float = 500e3
    damping: float = 0.2
    exponent: float = 1.5
    mu: float = 0.8
    tangential_stiffness: float = 20e3
    tangential_damping: float = 100.0


@dataclass
class Scenario:
    """One run; urdf None is Atlas, q/v None the nominal stance at rest. ground False: the
    model as its URDF says (fixed base), no contact, zero configuration (Monte-Carlo of a
    pendulum with controller name "none")."""
    urdf: Optional[str] = None
    ground: bool = True
    q: Optional[Sequence[float]] = None
    v: Optional[Sequence[float]] = None
    controller: Controller = field(default_factory=Controller)
    push: Push = field(default_factory=Push)
    contact: Contact = field(default_factory=Contact)
    duration: float = 2.0
    integrator: str = "rk4"
    dt: float = 0.0
    record_trajectory: bool = False
    sample_interval: float = 0.01


def _as_dict(scenario: Union[Scenario, dict], index: int) -> dict:
    if dataclasses.is_dataclass(scenario) and not isinstance(scenario, type):
        d = dataclasses.asdict(scenario)
    elif isinstance(scenario, dict):
        d = dict(scenario)
    else:
        raise TypeError("scenario %d: expected a robodyn.batch.Scenario or a dict, got %s"
                        % (index, type(scenario).__name__))
    # numpy arrays and tuples travel as lists (and pickle small to Dask workers).
    for key in ("q", "v"):
        if d.get(key) is not None:
            d[key] = [float(x) for x in d[key]]
    return d


class ProgressBar:
    """A one-line progress bar on a terminal (stderr): done/total, rate, time left."""

    def __init__(self, total: int, stream=None, label: str = "scenarios"):
        self.total, self.label = total, label
        self.stream = stream or sys.stderr
        self.start = time.monotonic()

    def __call__(self, done: int, total: int = 0) -> None:
        total = total or self.total
        elapsed = time.monotonic() - self.start
        width = 30
        filled = int(width * done / max(total, 1))
        rate = done / elapsed if elapsed > 0 else 0.0
        left = (total - done) / rate if rate > 0 else float("nan")
        self.stream.write("\r[%s%s] %d/%d %s  %.1f/s  %s left " % (
            "#" * filled, "." * (width - filled), done, total, self.label, rate,
            "?" if math.isnan(left) else "%.0f s" % left))
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()


def _progress_callback(progress, total: int) -> Optional[Callable[[int, int], Any]]:
    if progress is None:
        progress = sys.stderr.isatty()
    if progress is True:
        return ProgressBar(total)
    if progress is False:
        return None
    if callable(progress):
        return progress
    raise TypeError("progress: expected None, a bool or a callable(done, total)")


def run(scenarios: Iterable[Union[Scenario, dict]], workers: int = 0, client=None,
        chunk_size: Optional[int] = None, progress=None, retries: int = 3) -> list:
    """Runs the scenarios; returns one result dict per scenario, in scenario order.

    Without ``client``: ``workers`` threads in this process (0: one per core), GIL released.
    With a ``dask.distributed.Client``: chunks of ``chunk_size`` scenarios (default: about
    four chunks per Dask thread) become Dask tasks, each running its chunk through the same
    threaded runner; a task whose worker dies is retried (``retries``). ``progress``: None
    shows a bar when stderr is a terminal, True/False force it, a callable(done, total) gets
    the counts. A failing scenario has its status and message in its own result.
    """
    dicts = [_as_dict(s, i) for i, s in enumerate(scenarios)]
    if not isinstance(workers, int) or workers < 0:
        raise ValueError("workers must be an integer >= 0 (0: one per core), got %r" % (workers,))
    report = _progress_callback(progress, len(dicts))
    if client is None:
        return _robodyn.run_batch(dicts, workers, report)
    return _run_dask(dicts, client, chunk_size, report, retries)


def _run_chunk(chunk: list, threads: int) -> list:
    """One Dask task: a chunk of scenario dicts through the threaded runner."""
    return _robodyn.run_batch(chunk, threads, None)


def _run_dask(dicts: list, client, chunk_size: Optional[int], report, retries: int) -> list:
    from distributed import as_completed  # only a Dask run needs Dask

    if not dicts:
        return []
    threads = max(1, sum(client.nthreads().values()))
    if chunk_size is None:
        chunk_size = max(1, math.ceil(len(dicts) / (4 * threads)))
    if not isinstance(chunk_size, int) or chunk_size < 1:
        raise ValueError("chunk_size must be an integer >= 1, got %r" % (chunk_size,))
    chunks = [dicts[i:i + chunk_size] for i in range(0, len(dicts), chunk_size)]
    if report is not None and getattr(client, "dashboard_link", None):
        print("robodyn.batch: Dask dashboard at %s" % client.dashboard_link, file=sys.stderr)
    # One runner thread per task: the Dask worker's own threads fill the cores, and a task
    # is the unit Dask reschedules when a worker is lost.
    futures = client.map(_run_chunk, chunks, [1] * len(chunks), pure=False, retries=retries)
    if report is not None:
        sizes = {f.key: len(c) for f, c in zip(futures, chunks)}
        done = 0
        for future in as_completed(futures):
            done += sizes[future.key]
            report(done, len(dicts))
    results = []
    for chunk_results in client.gather(futures):
        results.extend(chunk_results)
    return results


def to_dataframe(results: list):
    """The results as a pandas DataFrame (one row per scenario; trajectories left out)."""
    try:
        import pandas
    except ImportError as e:
        raise ImportError("to_dataframe needs pandas (Debian: python3-pandas); the results "
                          "are also a plain list of dicts") from e
    return pandas.DataFrame([{k: v for k, v in r.items() if k != "trajectory"} for r in results])
