#!/usr/bin/env bash
# The real-time plant over udpm, inside a private network namespace this script makes (only
# lo; exit 77 = CTest skip where that is not permitted):
#  1. an on-time controller misses no deadline and its commands act one tick after their
#     state; one whose commands take 1.5 periods to arrive misses nearly every deadline, its
#     commands arrive late and act two ticks after their state;
#  2. the controller killed at t ≈ 5 s: the simulator notices within the timeout, holds the
#     robot with its local PD hold, ends with status controller_lost and prints the JSON;
#  3. the controller hung (SIGSTOP): the local hold takes over, a new `robodyn
#     balance-controller` started by hand takes over again, and the hung one's answers, once
#     it continues, are counted and ignored;
#  4. the simulator killed: the controller notices the silence and exits cleanly.
set -euo pipefail
robodyn=$1
models=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
if [[ ${ROBODYN_IN_PRIVATE_NETNS:-} != 1 ]]; then
  if ! unshare --net true 2>/dev/null; then
    echo "SKIP: cannot create a network namespace (unshare --net needs root or CAP_SYS_ADMIN)" >&2
    exit 77
  fi
  exec unshare --net env ROBODYN_IN_PRIVATE_NETNS=1 bash "$0" "$@"
fi
ip link set lo up
ip link set lo multicast on
ip route add 224.0.0.0/4 dev lo
url='udpm://239.255.76.67:7667?ttl=0'
urdf=$models/atlas/atlas.urdf
cpu=$(( $(nproc) - 1 ))
tmp=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done; rm -rf "$tmp"; }
trap cleanup EXIT
common=(balance --lcm "$url" --headless --json --urdf "$urdf" --no-private-network --rt-priority 20 --cpu "$cpu")
check() {  # check FILE LABEL JS-EXPRESSIONS…
  local file=$1 label=$2
  shift 2
  node -e "
const d = JSON.parse(require('fs').readFileSync(process.argv[1], 'utf8'));
const errors = [];
for (const e of process.argv.slice(3)) if (!eval(e)) errors.push(e);
if (errors.length) { console.error(process.argv[2] + ': failed: ' + errors.join('; ') + '\n' + JSON.stringify(d, null, 1)); process.exit(1); }
console.log(process.argv[2] + ': OK (misses ' + d.deadline_misses + ', late ' + d.late_commands + ', age ' + JSON.stringify(d.command_age_ticks) + ', lost at ' + d.controller_lost_at + ', regained at ' + d.controller_regained_at + ')');
" "$file" "$label" "$@" || fail "$label"
}
child_of() {  # the balance-controller child of `robodyn balance` $1, waiting for it to exist
  local c=""
  for _ in $(seq 100); do
    c=$(pgrep -P "$1" -f balance-controller || true)
    [[ -n $c ]] && { echo "$c"; return; }
    sleep 0.1
  done
  fail "no controller process under $1"
}

# 1. On time, and 1.5 periods late (5 ms at 300 Hz).
"$robodyn" "${common[@]}" --duration 2 >"$tmp/on_time.json" || fail "on-time run: $(cat "$tmp/on_time.json")"
# On time: at most 2 % misses (this 2-vCPU VM stalls both processes now and then even under
# SCHED_FIFO: 1 of 600 seen; see soak_test.sh), against >= 90 % for the late controller below.
check "$tmp/on_time.json" "on time" "d.timing === 'real-time' && d.status === 'completed' && d.standing" \
  "d.deadline_misses <= (d.fallbacks.length ? 30 : 12) && d.late_commands <= d.deadline_misses" \
  "d.command_age_ticks.median === 1 && d.controller_lost_at === null"
"$robodyn" "${common[@]}" --duration 2 --controller-delay-ms 5 >"$tmp/late.json" || true
check "$tmp/late.json" "1.5 periods late" "d.timing === 'real-time' && d.controller_lost_at === null" \
  "d.deadline_misses >= 0.9 * d.controller_ticks" "d.round_trip_us.median > 3333" \
  "d.command_age_ticks.median === 2" "d.stale_commands + d.rejected_commands <= 3"

# 2. Killed at t ≈ 5 s (wall clock after the controller started; the run is paced at 1).
"$robodyn" "${common[@]}" --duration 8 >"$tmp/killed.json" &
bal=$!
pids+=("$bal")
ctl=$(child_of "$bal")
sleep 5
kill -9 "$ctl"
if wait "$bal"; then fail "a run that lost its controller exited 0"; fi
check "$tmp/killed.json" "killed" "d.status === 'controller_lost' && d.controller_exit_code === -9" \
  "d.controller_lost_at > 2 && d.controller_lost_at < 7.5 && d.controller_regained_at === null" \
  "d.ticks_without_controller > 100 && d.final_time === 8" \
  "d.standing === true && d.final_speed < 0.05 && d.com_height.max_error < 0.05"

# 3. Hung at ≈ 2 s, a new controller at ≈ 3.5 s, the hung one continued at ≈ 5 s.
"$robodyn" "${common[@]}" --duration 8 >"$tmp/restarted.json" &
bal=$!
pids+=("$bal")
ctl=$(child_of "$bal")
sleep 2
kill -STOP "$ctl"
sleep 1.5
"$robodyn" balance-controller --lcm "$url" --urdf "$urdf" --idle-timeout 3 2>"$tmp/restarted.log" &
pids+=($!)
sleep 1.5
kill -CONT "$ctl"
wait "$bal" || fail "restarted run: $(cat "$tmp/restarted.json")"
check "$tmp/restarted.json" "hung, then a new controller" "d.status === 'completed' && d.standing === true" \
  "d.controller_lost_at > 1 && d.controller_lost_at < 4.5 && d.controller_losses === 1" \
  "d.controller_regained_at > d.controller_lost_at && d.controller_regained_at < d.controller_lost_at + 4" \
  "d.ticks_without_controller > 50 && d.ticks_without_controller < 0.6 * d.controller_ticks" \
  "d.duplicate_commands + d.stale_commands + d.out_of_order_commands > 0" "d.com_height.max_error < 0.05"

# 4. The simulator dies: the controller exits by itself, with a message, exit code 0.
"$robodyn" sim-server --lcm "$url" --urdf "$urdf" --duration 60 >/dev/null 2>&1 &
sim=$!
pids+=("$sim")
"$robodyn" balance-controller --lcm "$url" --urdf "$urdf" --idle-timeout 1 2>"$tmp/orphan.log" &
orphan=$!
sleep 3
kill -9 "$sim"
start=$(date +%s%N)
wait "$orphan" || fail "the controller of a dead simulator exited with $?: $(cat "$tmp/orphan.log")"
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
grep -q "the simulator is gone" "$tmp/orphan.log" || fail "no message: $(cat "$tmp/orphan.log")"
(( elapsed_ms < 4000 )) || fail "the controller took $elapsed_ms ms to notice"
echo "real-time faults OK"
