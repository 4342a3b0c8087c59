"""Shared fixtures: the models folder and the robodyn command line (set by CTest)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = pathlib.Path(os.environ.get("ROBODYN_MODELS_DIR", ROOT / "models"))


@pytest.fixture(scope="session")
def models():
    return MODELS


@pytest.fixture(scope="session")
def atlas_path():
    return str(MODELS / "atlas" / "atlas.urdf")


@pytest.fixture(scope="session")
def acrobot_path():
    return str(MODELS / "rbd_test_urdf" / "Acrobot.urdf")


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("ROBODYN_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("ROBODYN_CLI (the robodyn command line) is not set")
    return path


@pytest.fixture(scope="session")
def cluster():
    """A Dask LocalCluster and its client: processes, two single-threaded workers, loopback
    only, no dashboard (the tests' network rule)."""
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None, worker_dashboard_address=None) as c:
        with distributed.Client(c) as client:
            yield c, client
