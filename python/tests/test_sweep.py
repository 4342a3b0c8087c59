"""python3 -m robodyn.sweep: the JSON contract, the polar map, one-line errors."""
import json
import subprocess
import sys

import pytest


def sweep(*args):
    return subprocess.run([sys.executable, "-m", "robodyn.sweep", *args], capture_output=True, text=True,
                          timeout=120)


def test_json_and_map(tmp_path):
    png = tmp_path / "map.png"
    run = sweep("--push-forces", "100,5000", "--push-directions", "4", "--duration", "0.8",
                "--push-time", "0.1", "--workers", "2", "--json", "--plot", str(png))
    assert run.returncode == 0, run.stderr
    doc = json.loads(run.stdout)
    assert doc["wall_time"] > 0 and len(doc["results"]) == 8
    first, back = doc["results"][0], doc["results"][2]
    assert first["force"] == 100 and first["direction"] == [1.0, 0.0, 0.0]
    assert back["direction"][0] == pytest.approx(-1.0) and abs(back["direction"][1]) < 1e-12
    assert set(first) >= {"force", "direction", "standing", "max_foot_slip", "com_excursion"}
    assert all(r["standing"] for r in doc["results"][:4])      # 100 N for 0.1 s: recovered
    assert not any(r["standing"] for r in doc["results"][4:])  # 5 kN: nobody stands that
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10000


def test_scheduler_gives_the_threaded_results(cluster):
    c, _ = cluster
    common = ["--push-forces", "150,600", "--push-directions", "3", "--duration", "0.3", "--push-time", "0.1",
              "--json"]
    local = sweep(*common, "--workers", "2")
    remote = sweep(*common, "--scheduler", c.scheduler_address)
    assert local.returncode == 0 and remote.returncode == 0, local.stderr + remote.stderr
    assert json.loads(local.stdout)["results"] == json.loads(remote.stdout)["results"]


@pytest.mark.parametrize("args, message", [
    (["--push-directions", "4"], "--push-forces"),
    (["--push-forces", "1,x", "--push-directions", "4"], "comma-separated numbers"),
    (["--push-forces", "100", "--push-directions", "0"], "integer >= 1"),
    (["--push-forces", "100", "--push-directions", "2", "--urdf", "missing.urdf"], "missing.urdf: no such file"),
    (["--push-forces", "100", "--push-directions", "2", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"],
     "not allowed with"),
    (["--push-forces", "100", "--push-directions", "2", "--plot", "map.jpg"], ".png"),
])
def test_bad_options_are_one_line(args, message):
    run = sweep(*args)
    assert run.returncode == 2
    assert run.stderr.count("\n") == 1 and message in run.stderr, run.stderr
