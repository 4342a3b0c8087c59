#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then use it as an outside project would:
#  1. a CMake project (Debug) with find_package(robodyn REQUIRED COMPONENTS ...) builds and
#     computes Atlas's M and ABA from the installed models (tests/install/consumer);
#  2. the same program builds with `pkg-config --cflags --libs robodyn` instead;
#  3. the installed CLI reports its version and finds its models from another folder;
#  4. a COMPONENTS request for a module that does not exist fails.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
for f in lib/librobodyn_dynamics.a include/robodyn/robodyn.h include/robodyn/dynamics/mass_matrix.h \
         bin/robodyn share/robodyn/models/atlas/atlas.urdf lib/cmake/robodyn/robodynConfig.cmake \
         lib/pkgconfig/robodyn.pc; do
  [[ -e $prefix/$f ]] || fail "not installed: $f"
done

# 1. CMake consumer, Debug, against the Release libraries.
cmake -S "$source/tests/install/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "find_package(robodyn)"; }
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { tail -30 "$tmp/build.log"; fail "consumer build"; }
(cd "$tmp" && "$tmp/consumer/consumer") || fail "the CMake consumer's dynamics are wrong"

# 2. pkg-config consumer (the default, Release-like flags).
flags=$(PKG_CONFIG_PATH=$prefix/lib/pkgconfig pkg-config --cflags --libs robodyn) || fail "pkg-config robodyn"
# shellcheck disable=SC2086
g++ -O1 "$source/tests/install/consumer/consumer.cc" -o "$tmp/consumer_pc" \
    -DROBODYN_INSTALLED_MODELS="\"$prefix/share/robodyn/models\"" $flags || fail "pkg-config consumer build"
"$tmp/consumer_pc" || fail "the pkg-config consumer's dynamics are wrong"

# 3. The installed CLI, run from a folder without models.
version=$("$prefix/bin/robodyn" --version)
[[ $version =~ ^robodyn\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "robodyn --version printed '$version'"
# Neither $tmp/models nor <prefix>/../models exists: only <prefix>/share/robodyn/models can serve.
(cd "$tmp" && "$prefix/bin/robodyn" balance --headless --duration 0.05 >"$tmp/balance.txt" 2>&1) || {
  cat "$tmp/balance.txt"; fail "the installed robodyn balance did not find its model"; }

# 4. An unknown component is an error.
mkdir -p "$tmp/bad"
printf 'cmake_minimum_required(VERSION 3.16)\nproject(bad CXX)\nfind_package(robodyn REQUIRED COMPONENTS no_such_module)\n' \
  >"$tmp/bad/CMakeLists.txt"
if cmake -S "$tmp/bad" -B "$tmp/bad/build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null 2>&1; then
  fail "find_package(robodyn COMPONENTS no_such_module) succeeded"
fi
echo "install test OK: $version"
