#!/usr/bin/env bash
# `cpack -G DEB` in the build folder: the package holds the library, headers, CLI, Python
# package and models. Where the test runs as root on a machine without robodyn installed
# (CI), the .deb is also installed with dpkg, used (CLI, Python) and removed again.
# Usage: deb_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

(cd "$tmp" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/out" >"$tmp/cpack.log" 2>&1) ||
  { tail -30 "$tmp/cpack.log"; fail "cpack -G DEB"; }
deb=$(ls "$tmp"/out/robodyn_*.deb) || fail "no robodyn_*.deb produced"
dpkg-deb -c "$deb" | awk '{print $6}' >"$tmp/files"
for f in ./usr/lib/librobodyn_dynamics.a ./usr/include/robodyn/robodyn.h ./usr/bin/robodyn \
         ./usr/lib/python3/dist-packages/robodyn/__init__.py ./usr/share/robodyn/models/atlas/atlas.urdf \
         ./usr/lib/cmake/robodyn/robodynConfig.cmake ./usr/lib/pkgconfig/robodyn.pc; do
  grep -qxF "$f" "$tmp/files" || fail "$(basename "$deb") lacks $f"
done
grep -q '^\./usr/lib/python3/dist-packages/robodyn/_robodyn.*\.so$' "$tmp/files" || fail "no native Python module"
depends=$(dpkg-deb -f "$deb" Depends)
[[ $depends == *liblcm* && $depends == *libtinyxml2* ]] || fail "Depends lacks the shared libraries: $depends"

if [[ $(id -u) == 0 ]] && ! dpkg-query -W robodyn >/dev/null 2>&1; then
  dpkg -i "$deb" >"$tmp/dpkg.log" 2>&1 || { cat "$tmp/dpkg.log"; dpkg -r robodyn >/dev/null 2>&1 || true; fail "dpkg -i"; }
  status=0
  (cd "$tmp" && /usr/bin/robodyn --version && /usr/bin/robodyn info /usr/share/robodyn/models/atlas/atlas.urdf >/dev/null &&
     env -u PYTHONPATH -u ROBODYN_MODELS_DIR /usr/bin/python3 -c \
       'import robodyn; m = robodyn.Mechanism.from_urdf(robodyn.models_dir() + "/atlas/atlas.urdf"); print("python:", m.nv)') || status=$?
  dpkg -r robodyn >/dev/null || fail "dpkg -r robodyn"
  [[ $status == 0 ]] || fail "the installed .deb does not work"
  echo "deb test OK: $(basename "$deb") installed, used and removed"
else
  echo "deb test OK: $(basename "$deb") (not installed: not root, or robodyn already installed)"
fi
