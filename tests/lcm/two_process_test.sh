#!/usr/bin/env bash
# `robodyn balance --lcm udpm://…`: the simulator and the controller as two processes over
# real UDP multicast, inside a private network namespace this script creates (only `lo`, so
# nothing leaves the machine). Exit 77 (CTest skip) where namespaces are not permitted; the
# host network is never used instead.
set -euo pipefail
robodyn=$1
models=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
if ! unshare --net true 2>/dev/null; then
  echo "SKIP: cannot create a network namespace (unshare --net needs root or CAP_SYS_ADMIN); this test runs udpm only inside one" >&2
  exit 77
fi
url='udpm://239.255.76.67:7667?ttl=0'
cpu=$(( $(nproc) - 1 ))
# Both runs inside one namespace: 2 s standing, then 2 s with a 50 N push on the pelvis at 1 s;
# SCHED_FIFO on one CPU (both processes, which in lock step never run at once) so that builds
# running on the same cores do not preempt the loop.
out=$(unshare --net bash -c '
  set -euo pipefail
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo
  "$1" balance --lcm "$2" --duration 2 --headless --json --urdf "$3" --rt-priority 20 --cpu "$4"
  echo "---"
  "$1" balance --lcm "$2" --duration 2 --headless --json --urdf "$3" --rt-priority 20 --cpu "$4" --push 50
' bash "$robodyn" "$url" "$models/atlas/atlas.urdf" "$cpu") || fail "balance over LCM failed: $out"
check() {  # check JSON LABEL
  node -e "
const d = JSON.parse(process.argv[1]);
const errors = [];
const expect = (ok, what) => { if (!ok) errors.push(what); };
expect(d.mode === 'lcm' && d.status === 'completed', 'status ' + d.status + ' ' + d.message);
expect(d.standing === true, 'not standing');
expect(d.controller_exit_code === 0, 'controller exit code ' + d.controller_exit_code);
expect(d.controller_ticks === 600, 'ticks ' + d.controller_ticks);
expect(d.commands_applied >= 597 && d.late_commands <= 3, 'commands ' + d.commands_applied + ', late ' + d.late_commands);
expect(d.rejected_commands === 0, 'rejected ' + d.rejected_commands);
expect(d.deadline_misses <= 6, 'deadline misses ' + d.deadline_misses + ' (a loaded machine may miss a few; not many)');
const c = d.control_cycle_us;
expect(c.count >= 590 && c.min > 0 && c.min <= c.median && c.median <= c.p99 && c.p99 <= c.max, 'cycle stats ' + JSON.stringify(c));
expect(c.median < 3333, 'median cycle ' + c.median + ' us');
expect(d.com_height.max_error < 0.02, 'CoM height error ' + d.com_height.max_error);
expect(d.max_foot_slip < 1e-3, 'foot slip ' + d.max_foot_slip);
if (errors.length) { console.error(process.argv[2] + ': ' + errors.join('; ') + '\n' + process.argv[1]); process.exit(1); }
console.log(process.argv[2] + ': cycle median ' + c.median.toFixed(1) + ' us, p99 ' + c.p99.toFixed(1) + ' us, max ' + c.max.toFixed(1) + ' us');
" "$1" "$2" || fail "$2"
}
check "${out%%---*}" "standing"
check "${out##*---}" "pushed 50 N"
# Without an outer namespace: balance makes its own private network for a udpm URL (LCM and
# the controller process inside, then the simulator's thread leaves it).
own=$("$robodyn" balance --lcm "$url" --duration 2 --headless --json --urdf "$models/atlas/atlas.urdf" \
  --rt-priority 20 --cpu "$cpu") || fail "balance in its own private network failed: $own"
grep -q '"private_network": true' <<<"$own" || fail "private network not used: $own"
check "$own" "own private network"
echo "two processes over udpm in a network namespace OK"
