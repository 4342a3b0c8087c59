"""Every bound function, constructor and method survives hostile arguments (issue #22)."""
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
    assert int(run.stdout.strip()) > 1000  # the fuzz really reached the API
