#!/usr/bin/env bash
# The plain CMake habit: the default generator (Unix Makefiles) configures and builds the CLI.
# Usage: makefiles_test.sh SOURCE_DIR
set -euo pipefail
source=$(cd "$1" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake -S "$source" -B "$tmp/build" -G "Unix Makefiles" -DROBODYN_BUILD_TESTS=OFF -DROBODYN_BUILD_BENCHMARKS=OFF \
      -DROBODYN_BUILD_EXAMPLES=OFF -DROBODYN_BUILD_PYTHON=OFF >"$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log"; echo "FAIL: configure with Unix Makefiles" >&2; exit 1; }
cmake --build "$tmp/build" --target robodyn -j "${ROBODYN_JOBS:-2}" >"$tmp/build.log" 2>&1 ||
  { tail -30 "$tmp/build.log"; echo "FAIL: make robodyn" >&2; exit 1; }
"$tmp/build/bin/robodyn" --version
"$tmp/build/bin/robodyn" view --help >/dev/null  # the viewer (whose npm step broke Make) is in
echo "makefiles test OK"
