"""Every bound function, constructor, method and settable property survives hostile arguments
(issue #22): None, wrong dtypes, big-endian, wrong shapes, strides (negative, Fortran order,
views), read-only and 0-d arrays, NaN/inf, huge integers — through every module of the
extension (robodyn, robodyn.qp, robodyn.dual) and robodyn.batch.run."""
import json
import pathlib
import subprocess
import sys

CHILD = pathlib.Path(__file__).with_name("argument_fuzz_child.py")


def test_no_call_crashes_or_hangs(models, tmp_path):
    log = tmp_path / "calls.log"
    run = subprocess.run([sys.executable, str(CHILD), str(models), str(log)], capture_output=True, text=True,
                         timeout=240)
    last = log.read_text().splitlines()[-1:] if log.exists() else ["(no call logged)"]
    assert run.returncode == 0, f"exit {run.returncode} at: {last[0]}\n{run.stderr[-2000:]}"
    report = json.loads(run.stdout.strip().splitlines()[-1])
    assert report["calls"] > 50000  # the fuzz really reached the API
    # Every bound function, and every method and settable property of every bound class, was
    # called (enumerated with dir()): a new binding without a live instance here fails this.
    assert report["not_reached"] == [], report["not_reached"]
