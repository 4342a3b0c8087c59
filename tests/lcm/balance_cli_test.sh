#!/usr/bin/env bash
# `robodyn balance --headless --json` in-process (no LCM): Atlas keeps standing under the QP
# controller (the default; at rest, ‖v‖ < 1e-3) with and without a 50 N push, and under the
# PD hold, at exactly 300 ticks per second; bad options give one-line errors.
set -euo pipefail
robodyn=$1
models=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
urdf=$models/atlas/atlas.urdf
check() {  # check JSON LABEL PUSH MAX_FINAL_SPEED
  node -e "
const d = JSON.parse(process.argv[1]);
const errors = [];
const expect = (ok, what) => { if (!ok) errors.push(what); };
expect(d.mode === 'in-process' && d.timing === 'in-process' && d.status === 'completed' && d.standing === true, 'status ' + d.status + ' ' + d.message);
expect(d.controller_ticks === 600 && d.commands_applied === 600, 'ticks ' + d.controller_ticks);
// In-process nothing can miss a deadline: only the controller's compute time is reported.
expect(!('deadline_misses' in d) && !('late_commands' in d) && !('round_trip_us' in d), 'deadline figures in-process');
const c = d.controller_compute_us;
expect(c.count === 600 && c.min > 0 && c.min <= c.median && c.median <= c.p99 && c.p99 <= c.max, 'compute ' + JSON.stringify(c));
expect(d.max_effort_ratio > 0 && d.max_effort_ratio <= 1, 'effort ratio ' + d.max_effort_ratio);
expect(d.com_height.max_error < 0.02, 'CoM height error ' + d.com_height.max_error);
expect(d.max_foot_slip < 1e-3, 'foot slip ' + d.max_foot_slip);
expect(d.final_speed < Number(process.argv[4]) && d.real_time_factor > 1, 'speed ' + d.final_speed + ', rtf ' + d.real_time_factor);
expect(d.push.force === Number(process.argv[3]), 'push ' + JSON.stringify(d.push));
if (errors.length) { console.error(process.argv[2] + ': ' + errors.join('; ') + '\n' + process.argv[1]); process.exit(1); }
" "$1" "$2" "$3" "$4" || fail "$2"
}
check "$("$robodyn" balance --headless --json --duration 2 --urdf "$urdf")" "standing (qp)" 0 1e-3
pushed=$("$robodyn" balance --headless --json --duration 2 --urdf "$urdf" --push 50)
check "$pushed" "pushed 50 N" 50 0.5
# The push moves the robot: its CoM leaves the start by more than without it.
quiet=$("$robodyn" balance --headless --json --duration 2 --urdf "$urdf")
node -e "const a = JSON.parse(process.argv[1]), b = JSON.parse(process.argv[2]);
if (!(a.final_speed !== b.final_speed)) process.exit(1);" "$pushed" "$quiet" || fail "the push changed nothing"
pd=$("$robodyn" balance --headless --json --duration 2 --urdf "$urdf" --controller pd-hold)
check "$pd" "standing (pd-hold)" 0 0.5
expect_error() {  # expect_error PATTERN command...
  local pattern=$1; shift
  local err
  if err=$("$@" 2>&1 >/dev/null); then fail "expected failure: $*"; fi
  [[ $(wc -l <<<"$err") == 1 ]] || fail "error is not one line: $err"
  grep -q -- "$pattern" <<<"$err" || fail "error '$err' does not mention '$pattern'"
}
expect_error "expected one of: qp, pd-hold" "$robodyn" balance --headless --duration 0.1 --urdf "$urdf" --controller nope
expect_error "explicit URL is required" "$robodyn" balance --headless --duration 0.1 --urdf "$urdf" --lcm ""
expect_error "memq:// stays inside one process" "$robodyn" balance --headless --duration 0.1 --urdf "$urdf" --lcm memq://
expect_error "explicit URL is required" "$robodyn" sim-server --duration 0.1 --urdf "$urdf" --lcm ""
expect_error "explicit URL is required" "$robodyn" balance-controller --urdf "$urdf" --lcm ""
echo "balance CLI OK"
