#!/usr/bin/env bash
# `pip install --no-build-isolation .` (the form that works with Debian's setuptools and no
# Python registry) into a fresh virtual environment outside the tree; then, from another
# folder, `import robodyn` finds its native module and models and computes Atlas's mass matrix.
# Usage: pip_test.sh SOURCE_DIR
set -euo pipefail
source=$(cd "$1" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# Debian's interpreter; its numpy and setuptools are visible through --system-site-packages.
/usr/bin/python3 -m venv --system-site-packages "$tmp/venv" || fail "python3 -m venv (python3-venv)"
# The same build folder depth as build/, so the compiler cache serves the objects again.
ROBODYN_PIP_BUILD_DIR=$source/build-pip "$tmp/venv/bin/pip" install --no-build-isolation --no-deps \
  --no-index -q "$source" >"$tmp/pip.log" 2>&1 || { tail -40 "$tmp/pip.log"; fail "pip install"; }
cd "$tmp"
env -u PYTHONPATH -u ROBODYN_MODELS_DIR "$tmp/venv/bin/python" - <<'PY' || fail "import robodyn in the venv"
import pathlib, sys
import numpy as np
import robodyn
here = pathlib.Path(robodyn.__file__).resolve()
assert str(here).startswith(sys.prefix), f"robodyn imported from {here}, not the venv {sys.prefix}"
atlas = robodyn.Mechanism.from_urdf(robodyn.models_dir() + "/atlas/atlas.urdf", floating=True)
state = robodyn.MechanismState(atlas)
M = robodyn.mass_matrix(state)
assert M.shape == (atlas.nv, atlas.nv) and np.allclose(M, M.T) and np.all(np.linalg.eigvalsh(M) > 0)
print("pip test OK:", here.parent, "M", M.shape, "M[0,0] =", M[0, 0])
PY
