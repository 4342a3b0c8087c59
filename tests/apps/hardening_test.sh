#!/usr/bin/env bash
# Issue #22's command-line reproducers: absurd options, unbounded inputs, lost recordings and
# signals. Each check runs the command as a user would and asserts the exit code, a one-line
# message naming the problem, and — for recordings — that no data was lost.
set -uo pipefail
robodyn=$1
models=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
atlas=$models/atlas/atlas.urdf
acrobot=$models/rbd_test_urdf/Acrobot.urdf

# expect CODE PATTERN -- command...: the exit code, and the pattern on stderr, within 20 s.
expect() {
  local code=$1 pattern=$2
  shift 3
  timeout 20 "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  [[ $got == 124 ]] && fail "hung (20 s): $*"
  [[ $got == "$code" ]] || fail "exit $got (expected $code): $* — $(head -c 300 "$tmp/err")"
  grep -qE -- "$pattern" "$tmp/err" || fail "message '$pattern' missing: $* — $(head -c 300 "$tmp/err")"
}

# Options: NaN, negatives, absurd magnitudes are usage errors (exit 2), never a hang.
expect 2 "not a finite number" -- "$robodyn" simulate "$atlas" --ground --control-rate nan
expect 2 "not a pacing factor" -- "$robodyn" simulate "$atlas" --ground --realtime -1
expect 2 "not a pacing factor" -- "$robodyn" simulate "$atlas" --ground --realtime 1e-9
expect 2 "not a port" -- "$robodyn" simulate "$atlas" --ground --view --port -5
expect 2 "--dt 1e-300 s would take 1e\+301 steps" -- "$robodyn" simulate "$atlas" --ground --dt 1e-300
expect 2 "Hz is out of range" -- "$robodyn" simulate "$atlas" --ground --control-rate 1e12
expect 2 "Hz is out of range" -- "$robodyn" balance --headless --duration 1 --rate 1e9
expect 2 "not a finite number" -- "$robodyn" balance --headless --push inf
expect 2 "not a finite number" -- "$robodyn" balance --headless --push 10 --push-direction nan,0,0
expect 2 "must not be zero" -- "$robodyn" balance --headless --push 10 --push-direction 0,0,0
expect 2 "three numbers" -- "$robodyn" balance --headless --push 10 --push-direction 1,0
expect 2 "not a finite number" -- "$robodyn" view "$acrobot" --height nan
expect 2 "usage error" -- "$robodyn" simulate "$atlas" --no-such-option
# --json: the error is also a JSON document on stdout.
expect 2 "not a finite number" -- "$robodyn" simulate "$atlas" --ground --dt nan --json
node -e "const d=JSON.parse(require('fs').readFileSync(0,'utf8')); process.exit(d.status==='error' && d.exit_code===2 ? 0 : 1)" \
  <"$tmp/out" || fail "--json error document: $(cat "$tmp/out")"

# Unbounded inputs: a device is not a model file, a state file must say what it means.
expect 1 "not a regular file" -- "$robodyn" info /dev/zero
echo '{"Q": [0.3, -0.4]}' >"$tmp/misspelt.json"
expect 1 'unknown key "Q"' -- "$robodyn" dynamics "$acrobot" --state "$tmp/misspelt.json"
expect 1 "not a regular file" -- "$robodyn" dynamics "$acrobot" --state /dev/zero
echo '{"q": [1e300, 1e300], "v": [1e300, 1e300]}' >"$tmp/huge.json"
expect 1 "not finite" -- "$robodyn" dynamics "$acrobot" --state "$tmp/huge.json" --json
grep -q nan "$tmp/out" && fail "huge inputs printed nan"

# Recordings: a full disk is an error naming the file as partial, not "recorded to".
expect 1 "partial" -- "$robodyn" simulate "$atlas" --ground --controller pd-hold --duration 2 --record /dev/full
grep -q "recorded" "$tmp/out" && fail "/dev/full reported as recorded"

# SIGINT and SIGTERM mid-run (docs/cli.md, "Signals and recordings"): honoured within a step,
# the summary printed, exit 130 / 143, and the recording complete to its last line — for
# `simulate --record` (the trajectory CSV) and `balance` (its --cycle-log, one time per tick).
# interrupt SIGNAL CODE OUT ERR -- command…: starts it, signals it after 2 s, checks the exit code
# and that it ended within 3 s of the signal.
interrupt() {
  local signal=$1 code=$2 out=$3 err=$4
  shift 5
  "$@" >"$out" 2>"$err" &
  local pid=$!
  sleep 2
  kill -"$signal" $pid
  local start=$(date +%s%N)
  wait $pid
  local got=$?
  local elapsed_ms=$((($(date +%s%N) - start) / 1000000))
  [[ $got == "$code" ]] || fail "SIG$signal: exit $got, expected $code: $* — $(head -c 300 "$err")"
  ((elapsed_ms < 3000)) || fail "SIG$signal took ${elapsed_ms} ms to be honoured: $*"
}
for sig in TERM:143 INT:130; do
  interrupt "${sig%:*}" "${sig#*:}" "$tmp/sig.json" "$tmp/sig.err" -- "$robodyn" simulate "$atlas" --ground \
    --controller pd-hold --duration 60 --realtime 1 --sample 0.01 --record "$tmp/run.csv" --json
  node -e "
const fs = require('fs');
const d = JSON.parse(fs.readFileSync('$tmp/sig.json', 'utf8'));
const lines = fs.readFileSync('$tmp/run.csv', 'utf8').split('\n');
if (lines[lines.length - 1] !== '') { console.error('last line not terminated'); process.exit(1); }
const header = lines[0].split(',').length, body = lines.slice(1, -1);
if (body.some(l => l.split(',').length !== header)) { console.error('a line has the wrong field count'); process.exit(1); }
const last_t = Number(body[body.length - 1].split(',')[0]);
if (d.status !== 'interrupted') { console.error('status ' + d.status); process.exit(1); }
if (!(d.final_time > 0.5) || Math.abs(last_t - d.final_time) > 0.0101) {
  console.error('samples lost: last sample ' + last_t + ' s, final time ' + d.final_time + ' s'); process.exit(1); }
" || fail "SIG${sig%:*}: simulate --record"

  interrupt "${sig%:*}" "${sig#*:}" "$tmp/bal.json" "$tmp/bal.err" -- "$robodyn" balance --headless --duration 60 \
    --realtime 1 --cycle-log "$tmp/cycles.txt" --json
  node -e "
const fs = require('fs');
const d = JSON.parse(fs.readFileSync('$tmp/bal.json', 'utf8'));
const text = fs.readFileSync('$tmp/cycles.txt', 'utf8');
const lines = text.split('\n');
if (lines[lines.length - 1] !== '') { console.error('last line not terminated'); process.exit(1); }
const times = lines.slice(0, -1).map(Number);
if (times.some(x => !Number.isFinite(x) || x < 0)) { console.error('a cycle time is not a number'); process.exit(1); }
if (d.status !== 'interrupted') { console.error('status ' + d.status); process.exit(1); }
if (!(d.final_time > 0.5) || times.length !== d.controller_ticks) {
  console.error(times.length + ' cycle times for ' + d.controller_ticks + ' ticks at t = ' + d.final_time); process.exit(1); }
" || fail "SIG${sig%:*}: balance --cycle-log"
done
echo "hardening_test: all checks passed"
