#!/usr/bin/env bash
# `robodyn balance --lcm udpm://…`: the simulator and the controller as two processes over
# real UDP multicast, inside a private network namespace this script creates (only `lo`, so
# nothing leaves the machine), in real time (the default) and in lock step. Exit 77 (CTest
# skip) where namespaces are not permitted; the host network is never used instead.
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
# Three runs inside one namespace: 2 s standing and 2 s with a 50 N push on the pelvis at 1 s
# in real time, and 2 s in lock step; SCHED_FIFO on one CPU (both processes) so that builds
# running on the same cores do not preempt the loop.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unshare --net bash -c '
  set -euo pipefail
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo
  run() { "$1" balance --lcm "$2" --duration 2 --headless --json --urdf "$3" --rt-priority 20 --cpu "$4" --no-private-network "${@:6}"; }
  run "$@" >"$5/standing.json"
  run "$@" --push 50 >"$5/pushed.json"
  run "$@" --lock-step >"$5/lockstep.json"
' bash "$robodyn" "$url" "$models/atlas/atlas.urdf" "$cpu" "$tmp" || fail "balance over LCM failed: $(cat "$tmp"/*.json)"
check() {  # check JSON LABEL TIMING
  node -e "
const d = JSON.parse(process.argv[1]);
const timing = process.argv[3];
const errors = [];
const expect = (ok, what) => { if (!ok) errors.push(what); };
expect(d.mode === 'lcm' && d.timing === timing && d.status === 'completed', 'timing ' + d.timing + ', status ' + d.status + ' ' + d.message);
expect(d.lock_step === (timing === 'lock-step'), 'lock_step ' + d.lock_step);
expect(d.standing === true, 'not standing');
expect(d.controller_exit_code === 0, 'controller exit code ' + d.controller_exit_code);
expect(d.controller_ticks === 600, 'ticks ' + d.controller_ticks);
expect(d.rejected_commands === 0 && d.duplicate_commands === 0 && d.out_of_order_commands === 0, 'rejected ' + d.rejected_commands);
expect(d.controller_lost_at === null, 'controller lost at ' + d.controller_lost_at);
if (timing === 'real-time') {
  // a loaded machine may miss a few; not many
  expect(d.deadline_misses <= 6 && d.late_commands <= d.deadline_misses, 'deadline misses ' + d.deadline_misses + ', late ' + d.late_commands);
  expect(d.realtime === 1 && d.wall_time > 1.9, 'paced to the wall clock: realtime ' + d.realtime + ', wall ' + d.wall_time);
  expect(d.command_age_ticks.median === 1, 'command age ' + JSON.stringify(d.command_age_ticks));
  expect(d.commands_applied >= 590, 'commands applied ' + d.commands_applied);
} else {
  expect(d.deadline_misses === null && d.command_timeouts <= 3, 'lock step: misses ' + d.deadline_misses + ', timeouts ' + d.command_timeouts);
  expect(d.command_age_ticks.max === 0, 'lock step command age ' + JSON.stringify(d.command_age_ticks));
}
const r = d.round_trip_us, c = d.controller_compute_us;
expect(r.count >= 590 && r.min > 0 && r.min <= r.median && r.median <= r.p99 && r.p99 <= r.max, 'round trip ' + JSON.stringify(r));
expect(r.median < 3333, 'median round trip ' + r.median + ' us');
expect(c && c.count >= 590 && c.min > 0 && c.median <= r.median, 'controller compute ' + JSON.stringify(c) + ' vs round trip ' + r.median);
const m = d.memory_kb;
expect(m.simulator.length === 2 && m.simulator[0] > 0 && m.controller.length === 2 && m.controller[0] > 0, 'memory ' + JSON.stringify(m));
expect(d.max_effort_ratio > 0 && d.max_effort_ratio <= 1 && d.saturated_ticks === 0, 'effort ratio ' + d.max_effort_ratio + ', saturated ' + d.saturated_ticks);
expect(d.com_height.max_error < 0.02, 'CoM height error ' + d.com_height.max_error);
expect(d.max_foot_slip < 1e-3, 'foot slip ' + d.max_foot_slip);
if (errors.length) { console.error(process.argv[2] + ': ' + errors.join('; ') + '\n' + process.argv[1]); process.exit(1); }
console.log(process.argv[2] + ': round trip median ' + r.median.toFixed(1) + ' us, max ' + r.max.toFixed(1) + ' us; compute median ' + c.median.toFixed(1) + ' us');
" "$1" "$2" "$3" || fail "$2"
}
check "$(cat "$tmp/standing.json")" "standing" real-time
check "$(cat "$tmp/pushed.json")" "pushed 50 N" real-time
check "$(cat "$tmp/lockstep.json")" "lock step" lock-step
# Without an outer namespace: balance makes its own private network for a udpm URL (LCM and
# the controller process inside, then the simulator's thread leaves it).
own=$("$robodyn" balance --lcm "$url" --duration 2 --headless --json --urdf "$models/atlas/atlas.urdf" \
  --rt-priority 20 --cpu "$cpu") || fail "balance in its own private network failed: $own"
grep -q '"private_network": true' <<<"$own" || fail "private network not used: $own"
check "$own" "own private network" real-time
echo "two processes over udpm in a network namespace OK"
