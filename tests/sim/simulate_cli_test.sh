#!/usr/bin/env bash
# `robodyn simulate` as a user runs it: Atlas standing summary as JSON, recording and reading
# back the CSV header, and one-line errors with a non-zero exit.
set -euo pipefail
robodyn=$1
models=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$("$robodyn" simulate "$models/atlas/atlas.urdf" --ground --controller pd-hold --duration 1 --json --record "$tmp/atlas.csv")
grep -q '"status": "completed"' <<<"$out" || fail "status: $out"
grep -q '"contact_points": 12' <<<"$out" || fail "contact points: $out"
grep -q '"contact_shapes": 0' <<<"$out" || fail "Atlas keeps its points only: $out"
grep -q '"steps": 334' <<<"$out" || fail "1 s at 3 ms is 334 steps: $out"
head -1 "$tmp/atlas.csv" | grep -q '^t,q:pelvis_to_world_qw,' || fail "CSV header: $(head -c 200 "$tmp/atlas.csv")"
# 1 s sampled every 10 ms at a 3 ms step: samples every 9 ms (rounded to whole steps) → 112 + header
lines=$(wc -l <"$tmp/atlas.csv")
[[ $lines -ge 100 && $lines -le 130 ]] || fail "CSV has $lines lines"

# A 300 Hz digital controller under the adaptive integrator ticks exactly 300 times in 1 s.
out=$("$robodyn" simulate "$models/atlas/atlas.urdf" --ground --controller pd-hold --duration 1 --integrator dopri5 \
  --control-rate 300 --json)
grep -q '"controller_ticks": 300,' <<<"$out" || fail "ticks: $out"
grep -q '"status": "completed"' <<<"$out" || fail "dopri5 status: $out"

"$robodyn" simulate "$models/rbd_test_urdf/Acrobot.urdf" --duration 0.5 --integrator mk4 --dt 1e-3 \
  --record "$tmp/acrobot.jsonl" | grep -q "status completed" || fail "acrobot run"
head -1 "$tmp/acrobot.jsonl" | grep -q '"format":"robodyn-trajectory"' || fail "JSON-lines header"

# A scene (root link 'world', one floating joint per object) on the ground with its collision
# shapes: every object settles (the lid on the crate) and is reported under "bodies".
out=$("$robodyn" simulate "$models/scenes/objects_on_ground.urdf" --ground --duration 1 --json)
grep -q '"status": "completed"' <<<"$out" || fail "scene status: $out"
grep -q '"contact_shapes": 6' <<<"$out" || fail "scene shapes: $out"
grep -q '"lid": {' <<<"$out" || fail "scene bodies: $out"
if err=$("$robodyn" simulate "$models/rbd_test_urdf/Acrobot.urdf" --ground 2>&1); then fail "Acrobot on the ground accepted"; fi
grep -q "nothing can touch the ground" <<<"$err" || fail "message: $err"
[[ $(wc -l <<<"$err") -eq 1 ]] || fail "error is not one line: $err"

if err=$("$robodyn" simulate "$models/rbd_test_urdf/Acrobot.urdf" --integrator euler 2>&1); then fail "bad integrator accepted"; fi
grep -q "unknown integrator 'euler'; expected rk4" <<<"$err" || fail "message: $err"
[[ $(wc -l <<<"$err") -eq 1 ]] || fail "error is not one line: $err"
echo "simulate CLI OK"
