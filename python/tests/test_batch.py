"""robodyn.batch: threads (GIL released) and Dask give the same results as each other, bit
for bit; failures stay in their own result; a Dask worker killed mid-run is survived."""
import math
import os
import signal
import threading
import time

import pytest

from robodyn import batch


def sweep(atlas_path, forces=(100.0, 400.0), k=4, duration=0.3):
    out = []
    for f in forces:
        for i in range(k):
            a = 2 * math.pi * i / k
            out.append(batch.Scenario(urdf=atlas_path, duration=duration,
                                      push=batch.Push(force=(f * math.cos(a), f * math.sin(a), 0.0),
                                                      start=0.1)))
    return out


def deterministic(results):
    return [{k: v for k, v in r.items() if k != "wall_time"} for r in results]


def test_threads_agree_and_dicts_equal_dataclasses(atlas_path):
    scenarios = sweep(atlas_path)
    one = batch.run(scenarios, workers=1, progress=False)
    two = batch.run(scenarios, workers=2, progress=False)
    assert deterministic(one) == deterministic(two)
    as_dicts = [dict(urdf=atlas_path, duration=0.3,
                     push=dict(force=list(s.push.force), start=0.1)) for s in scenarios[:2]]
    assert deterministic(batch.run(as_dicts, workers=2, progress=False)) == deterministic(one[:2])
    assert all(r["status"] == "completed" for r in one[:4])
    assert one[0]["com_excursion"] != one[5]["com_excursion"]


def test_failures_stay_in_their_own_result(atlas_path):
    scenarios = sweep(atlas_path, forces=(100.0,), k=2)
    scenarios.insert(1, batch.Scenario(urdf="no/such.urdf", duration=0.3))
    scenarios.append(batch.Scenario(urdf=atlas_path, duration=0.3, push=batch.Push(body="no_such_body")))
    results = batch.run(scenarios, workers=2, progress=False)
    assert [r["status"] for r in results] == ["completed", "error", "completed", "error"]
    assert results[1]["message"].startswith("scenario 1: ") and "no/such.urdf" in results[1]["message"]
    assert "no_such_body" in results[3]["message"]
    with pytest.raises(KeyError, match="unknown key 'pussh'"):
        batch.run([{"pussh": {}}], progress=False)
    with pytest.raises(KeyError, match="push: unknown key 'forse'"):
        batch.run([{"push": {"forse": [1, 0, 0]}}], progress=False)
    with pytest.raises(TypeError, match="duration"):
        batch.run([{"duration": "long"}], progress=False)
    with pytest.raises(ValueError, match="workers"):
        batch.run([], workers=-1)


def test_gil_released_progress_trajectory_and_table(atlas_path):
    ticks = []
    stop = threading.Event()

    def count():  # runs only while the batch does not hold the GIL
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    seen = []
    scenarios = sweep(atlas_path, forces=(100.0,), k=4, duration=0.5)
    scenarios[0].record_trajectory = True
    counter.start()
    start = time.monotonic()
    results = batch.run(scenarios, workers=1, progress=lambda done, total: seen.append((done, total)))
    end = time.monotonic()
    stop.set()
    counter.join()
    assert sum(start < t < end for t in ticks) > 10
    assert seen == [(1, 4), (2, 4), (3, 4), (4, 4)]
    trajectory = results[0]["trajectory"]
    assert trajectory["q"].shape == (len(trajectory["t"]), 37) and trajectory["t"][-1] == pytest.approx(0.5)
    assert "trajectory" not in results[1]
    pandas = pytest.importorskip("pandas")
    frame = batch.to_dataframe(results)
    assert isinstance(frame, pandas.DataFrame) and len(frame) == 4 and "trajectory" not in frame.columns


def test_dask_equals_threads(atlas_path, cluster):
    _, client = cluster
    scenarios = sweep(atlas_path)
    threaded = batch.run(scenarios, workers=2, progress=False)
    seen = []
    dask = batch.run(scenarios, client=client, chunk_size=3, progress=lambda d, t: seen.append(d))
    assert deterministic(dask) == deterministic(threaded)
    assert seen[-1] == len(scenarios)


def test_dask_survives_a_worker_killed_mid_run(atlas_path, cluster):
    _, client = cluster
    # Tasks of about a second each, so the kill lands while one is running.
    scenarios = sweep(atlas_path, forces=(100.0, 200.0, 300.0), k=4, duration=4.0)
    threaded = batch.run(scenarios, workers=2, progress=False)
    out, killed = {}, []

    def work():
        out["results"] = batch.run(scenarios, client=client, chunk_size=2, progress=False)

    runner = threading.Thread(target=work)
    runner.start()
    deadline = time.monotonic() + 30
    while not killed and time.monotonic() < deadline:
        busy = [w for w, tasks in client.processing().items() if tasks]
        if busy:
            pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)
        time.sleep(0.05)
    runner.join(120)
    assert killed, "no task was ever seen running"
    assert deterministic(out["results"]) == deterministic(threaded)


def test_monte_carlo_band_equals_the_sequential_one(models, cluster):
    # The uncertainty notebook's Monte-Carlo band (double pendulum from N(theta0, 1 deg^2))
    # through the batch runner on threads and on Dask: the same band as robodyn.simulate one
    # run after the other, bit for bit (a passive scenario must take plain simulate()'s steps;
    # a controller tick grid or another step would move the band).
    import numpy as np
    from robodyn import monte_carlo

    _, client = cluster
    urdf = str(models / "double_pendulum" / "double_pendulum.urdf")
    draws = monte_carlo.draw_starts(np.radians([60.0, 30.0]), np.radians([1.0, 1.0]), 12, seed=3)
    t0, mean0, sigma0 = monte_carlo.sequential_band(urdf, draws, 1.0)
    assert len(t0) == 101 and sigma0[-1].min() > 1e-3  # a real band, not one run repeated
    for results in (monte_carlo.run_pendulum(urdf, draws, 1.0, workers=2),
                    monte_carlo.run_pendulum(urdf, draws, 1.0, client=client, chunk_size=5)):
        t, mean, sigma = monte_carlo.band(results)
        assert np.array_equal(t, t0)
        assert np.array_equal(mean, mean0) and np.array_equal(sigma, sigma0)
    # A run that did not complete is not averaged in silently.
    bad = monte_carlo.run_pendulum(urdf, draws[:2], 1.0, dt=0.5)
    bad[1] = dict(bad[1], status="diverged", message="made up")
    with pytest.raises(ValueError, match="run 1"):
        monte_carlo.band(bad)
