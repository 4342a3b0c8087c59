#!/usr/bin/env bash
# robodyn info on a 10 000-link chain with --timing-samples 0 ("skip"): it must summarize the
# model without evaluating any dynamics (it used to run the timing loop anyway, O(n²) per call,
# and allocate the n × n matrices). CTest's timeout is the hang detector.
set -euo pipefail
robodyn=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
n=10000
awk -v n=$n 'BEGIN {
  print "<robot name=\"chain\">"
  for (i = 0; i <= n; ++i)
    printf "<link name=\"l%d\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n", i
  for (i = 1; i <= n; ++i)
    printf "<joint name=\"j%d\" type=\"continuous\"><parent link=\"l%d\"/><child link=\"l%d\"/><origin xyz=\"0 0 -0.1\"/><axis xyz=\"0 1 0\"/></joint>\n", i, i - 1, i
  print "</robot>"
}' >"$tmp/chain.urdf"
out=$("$robodyn" info "$tmp/chain.urdf" --timing-samples 0 --json)
node -e "
const d = JSON.parse(require('fs').readFileSync(0, 'utf8'));
if (d.nv !== $n || d.num_joints !== $n) { console.error('nv', d.nv, 'joints', d.num_joints); process.exit(1); }
if (Object.keys(d.timings).length !== 0) { console.error('timings not skipped', d.timings); process.exit(1); }
" <<<"$out" || fail "10^4-link chain summary"
text=$("$robodyn" info "$tmp/chain.urdf" --timing-samples 0)
grep -q "timings: skipped" <<<"$text" || fail "text output does not say the timings were skipped"
echo "ok: $n-link chain summarized, timings skipped"
