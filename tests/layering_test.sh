#!/usr/bin/env bash
# tools/check-layering on made-up module folders: the scenarios layer may include control,
# lcm and viz; control, lcm and viz may not include scenarios; a module missing from the
# layer table is an error.
set -euo pipefail
check=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
mkdir -p "$tmp/ok/scenarios" "$tmp/ok/control"
printf '#include "robodyn/control/control.h"\n#include "robodyn/lcm/lcm.h"\n#include "robodyn/viz/viz.h"\n' >"$tmp/ok/scenarios/a.cc"
printf '#include "robodyn/sim/sim.h"\n' >"$tmp/ok/control/b.cc"
"$check" "$tmp/ok" >/dev/null || fail "scenarios including control, lcm and viz was refused"
for lower in control lcm viz sim; do
  mkdir -p "$tmp/up_$lower/$lower"
  printf '#include "robodyn/scenarios/atlas_scene.h"\n' >"$tmp/up_$lower/$lower/c.cc"
  if out=$("$check" "$tmp/up_$lower" 2>&1); then fail "$lower including scenarios was accepted"; fi
  grep -q "'$lower' may not include 'scenarios'" <<<"$out" || fail "unexpected message: $out"
done
mkdir -p "$tmp/unknown/newmodule"
if "$check" "$tmp/unknown" 2>/dev/null; then fail "a module without a table entry was accepted"; fi
echo "layering checks OK"
