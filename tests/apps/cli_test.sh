#!/usr/bin/env bash
# robodyn info / dynamics: JSON contents, and one-line errors with a non-zero exit for bad input.
set -euo pipefail
robodyn=$1
models=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# python3 is not guaranteed on a fresh machine: check JSON with node (installed for the viewer).
json_get() { node -e "const d=JSON.parse(require('fs').readFileSync(0,'utf8')); console.log(JSON.stringify(eval('d'+process.argv[1])))" "$1"; }

info=$("$robodyn" info "$models/atlas/atlas.urdf" --floating --json --timing-samples 64)
[[ $(json_get .nq <<<"$info") == 37 ]] || fail "Atlas floating nq"
[[ $(json_get .nv <<<"$info") == 36 ]] || fail "Atlas floating nv"
[[ $(json_get '.q_names[0]' <<<"$info") == '"pelvis_to_world_qw"' ]] || fail "first q name"
[[ $(json_get '.v_names[3]' <<<"$info") == '"pelvis_to_world_vx"' ]] || fail "fourth v name"
[[ $(json_get '.joints.length' <<<"$info") == 31 ]] || fail "joint count"
kept=$("$robodyn" info "$models/atlas/atlas.urdf" --keep-fixed-joints --json --timing-samples 0)
[[ $(json_get .num_bodies <<<"$kept") == 71 ]] || fail "kept fixed joints: 70 links + world"

# dynamics: the Acrobot at q = (0.3, -0.4), v = 0: bias = gravity torques of the closed form.
echo '{"q": [0.3, -0.4], "v": [0, 0], "vdot": [1, 0], "tau": [0, 0]}' >"$tmp/s.json"
dyn=$("$robodyn" dynamics "$models/rbd_test_urdf/Acrobot.urdf" --state "$tmp/s.json" --json)
node -e "
const d = JSON.parse(require('fs').readFileSync(0, 'utf8'));
const g = 9.81, q1 = 0.3, q2 = -0.4;
const g2 = g * 1 * Math.sin(q1 + q2), g1 = g * 0.5 * Math.sin(q1) + g * (Math.sin(q1) + Math.sin(q1 + q2));
const ok = Math.abs(d.dynamics_bias[0] - g1) < 1e-12 && Math.abs(d.dynamics_bias[1] - g2) < 1e-12;
const M = d.mass_matrix, id = d.inverse_dynamics;
const ok2 = Math.abs(id[0] - (M[0][0] + d.dynamics_bias[0])) < 1e-12;
if (!ok || !ok2 || d.v_names[1] !== 'elbow') { console.error(JSON.stringify(d)); process.exit(1); }
" <<<"$dyn" || fail "Acrobot dynamics values"

expect_error() {  # expect_error PATTERN command...
  local pattern=$1; shift
  local err
  if err=$("$@" 2>&1 >/dev/null); then fail "expected failure: $*"; fi
  [[ $(wc -l <<<"$err") == 1 ]] || fail "error is not one line: $err"
  grep -q -- "$pattern" <<<"$err" || fail "error '$err' does not mention '$pattern'"
}
echo '{"q": [0.3], "v": [0, 0]}' >"$tmp/short.json"
expect_error '"q" has 1 entries; expected 2' "$robodyn" dynamics "$models/rbd_test_urdf/Acrobot.urdf" --state "$tmp/short.json"
echo '{"q": [1, 0, 0, 0.1, 0, 0, 0.9' "$(printf ', 0%.0s' {1..30})" ']}' >"$tmp/quat.json"
expect_error 'not normalized' "$robodyn" dynamics "$models/atlas/atlas.urdf" --floating --state "$tmp/quat.json"
echo '{"q": [NaN, 0]}' >"$tmp/nan.json"
expect_error 'not valid JSON' "$robodyn" dynamics "$models/rbd_test_urdf/Acrobot.urdf" --state "$tmp/nan.json"
echo '{"q": [1e999, 0]}' >"$tmp/inf.json"
expect_error 'not' "$robodyn" dynamics "$models/rbd_test_urdf/Acrobot.urdf" --state "$tmp/inf.json"
expect_error 'cannot open' "$robodyn" dynamics "$models/rbd_test_urdf/Acrobot.urdf" --state "$tmp/missing.json"
expect_error 'missing.urdf' "$robodyn" dynamics "$tmp/missing.urdf" --state "$tmp/s.json"

# dynamics --frames: a merged fixed-joint link of Atlas is a frame with pose, twist and Jacobians
# (J v = twist in each coordinate); a misspelt name fails listing the frame.
printf '{"q": [1, 0, 0, 0%s], "v": [%s]}' "$(printf ', 0.1%.0s' {1..33})" "$(printf '0.2, %.0s' {1..35})0.3" >"$tmp/atlas.json"
fr=$("$robodyn" dynamics "$models/atlas/atlas.urdf" --floating --state "$tmp/atlas.json" --json --frames head_hokuyo_frame pelvis)
node -e "
const d = JSON.parse(require('fs').readFileSync(0, 'utf8'));
const v = Array(35).fill(0.2).concat([0.3]);
let worst = 0;
for (const f of ['head_hokuyo_frame', 'pelvis'])
  for (const c of ['world', 'body', 'world_aligned']) {
    const J = d.frames[f].jacobian[c], V = d.frames[f].velocity[c];
    for (let i = 0; i < 6; ++i) worst = Math.max(worst, Math.abs(J[i].reduce((s, x, k) => s + x * v[k], 0) - V[i]));
  }
if (worst > 1e-12 || d.frames.head_hokuyo_frame.body !== 'head' || d.frames.pelvis.quaternion_wxyz[0] !== 1) {
  console.error(worst, JSON.stringify(d.frames).slice(0, 300)); process.exit(1); }
" <<<"$fr" || fail "dynamics --frames"
expect_error "unknown frame or body 'head_hokuyo_fram'; closest: head_hokuyo_frame" "$robodyn" dynamics \
  "$models/atlas/atlas.urdf" --floating --state "$tmp/atlas.json" --frames head_hokuyo_fram

# MJCF through MuJoCo's compiler: info picks it by extension; what MuJoCo cannot compile fails
# with MuJoCo's message on one line.
mj=$("$robodyn" info "$models/mjcf/free_tree.xml" --json --timing-samples 0)
[[ $(json_get .nq <<<"$mj") == 15 && $(json_get .nv <<<"$mj") == 13 ]] || fail "MJCF free_tree nq/nv: $(json_get .nq <<<"$mj")"
[[ $(json_get '.q_names[0]' <<<"$mj") == '"root_qw"' ]] || fail "MJCF free joint q names"
printf '<mujoco><worldbody><body><joint/><geom type="sphere" size="0.1" mass="0"/></body></worldbody></mujoco>' >"$tmp/massless.xml"
expect_error "MuJoCo cannot compile the model: Error: mass and inertia of moving bodies must be larger than mjMINVAL" \
  "$robodyn" info "$tmp/massless.xml"
expect_error "an MJCF model declares its free joints" "$robodyn" info "$models/mjcf/cartpole.xml" --floating
echo '{"q": [0.1, 0.2]}' >"$tmp/cp.json"
"$robodyn" dynamics "$models/mjcf/cartpole.xml" --state "$tmp/cp.json" --json --frames pole >/dev/null || fail "MJCF dynamics"
printf '<robot name="x">\n<link name="a"/>\n<joint name="j" type="wobbly"><parent link="a"/><child link="b"/></joint>\n</robot>\n' >"$tmp/bad.urdf"
expect_error 'bad.urdf:3' "$robodyn" info "$tmp/bad.urdf"
# convert: merged Atlas written and read back has the same coordinates.
"$robodyn" convert "$models/atlas/atlas.urdf" "$tmp/atlas_merged.urdf" --merge-fixed-joints >/dev/null
again=$("$robodyn" info "$tmp/atlas_merged.urdf" --floating --json --timing-samples 0)
[[ $(json_get .nv <<<"$again") == 36 ]] || fail "converted Atlas nv"
[[ "$(json_get .q_names <<<"$again")" == "$(json_get .q_names <<<"$info")" ]] || fail "converted Atlas coordinate names"
"$robodyn" convert "$models/atlas/atlas.urdf" "$tmp/atlas_world.urdf" --floating >/dev/null
world=$("$robodyn" info "$tmp/atlas_world.urdf" --json --timing-samples 0)
[[ $(json_get .nq <<<"$world") == 37 ]] || fail "explicit floating joint from a world link"
kept=$("$robodyn" convert "$models/atlas/atlas.urdf" "$tmp/atlas_kept.urdf" --json)
[[ $(json_get .bodies <<<"$kept") == 71 ]] || fail "convert keeps fixed joints by default"
expect_error 'cannot open' "$robodyn" convert "$models/atlas/atlas.urdf" "$tmp/no/such/dir/x.urdf"
# Loop joints: the floating Strandbeest with its fixed joints kept (RBD.jl's model) closes its
# 42 loops; dynamics prints λ and K v̇ + k; a loop that cannot close is reported.
beest=$("$robodyn" info "$models/strandbeest/Strandbeest.urdf" --floating --keep-fixed-joints --close-loops --json --timing-samples 0)
[[ $(json_get .num_joints <<<"$beest") == 92 ]] || fail "Strandbeest tree joints"
[[ $(json_get .num_loop_joints <<<"$beest") == 42 ]] || fail "Strandbeest loop joints"
[[ $(json_get .num_loop_constraints <<<"$beest") == 210 ]] || fail "Strandbeest loop constraint rows"
[[ $(json_get .loop_closure.converged <<<"$beest") == true ]] || fail "Strandbeest loops do not close"
node -e "const d=JSON.parse(require('fs').readFileSync(0,'utf8')); process.exit(d.loop_closure.residual < 1e-9 ? 0 : 1)" <<<"$beest" || fail "Strandbeest closure residual"
text=$("$robodyn" info "$models/strandbeest/Strandbeest.urdf" --close-loops --timing-samples 0)
grep -q 'loop closure from the zero configuration: residual' <<<"$text" || fail "info --close-loops text"
echo '{}' >"$tmp/zero.json"
bdyn=$("$robodyn" dynamics "$models/strandbeest/Strandbeest.urdf" --state "$tmp/zero.json" --close-loops --no-baumgarte --json)
node -e "
const d = JSON.parse(require('fs').readFileSync(0, 'utf8')).loop_constraints;
const ok = d.lambda.length === 210 && d.lambda_names[0].endsWith('[0]') && d.constraint_residual_norm < 1e-9 &&
           d.rank === 72 && d.lambda.some(x => Math.abs(x) > 1e-3);
if (!ok) { console.error(JSON.stringify(d).slice(0, 300)); process.exit(1); }" <<<"$bdyn" || fail "Strandbeest constrained dynamics"
text=$("$robodyn" dynamics "$models/strandbeest/Strandbeest.urdf" --state "$tmp/zero.json")
grep -q '^loop constraints (210 rows' <<<"$text" || fail "dynamics text output with loops"
cat >"$tmp/open_loop.urdf" <<'URDF'
<robot name="open_loop">
  <link name="base"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/></joint>
  <loop_joint name="unreachable" type="continuous"><axis xyz="0 1 0"/>
    <link1 link="base" rpy="0 0 0" xyz="5 0 0"/><link2 link="arm" rpy="0 0 0" xyz="1 0 0"/></loop_joint>
</robot>
URDF
open=$("$robodyn" info "$tmp/open_loop.urdf" --close-loops --json --timing-samples 0)
[[ $(json_get .loop_closure.converged <<<"$open") == false ]] || fail "an unreachable loop reports converged"
[[ $(json_get .loop_closure.worst_loop_joint <<<"$open") == '"unreachable"' ]] || fail "worst loop joint"
expect_error "do not close.*unreachable" "$robodyn" dynamics "$tmp/open_loop.urdf" --state "$tmp/zero.json" --close-loops
sed 's/link="arm" rpy/link="arn" rpy/' "$tmp/open_loop.urdf" >"$tmp/bad_loop.urdf"
expect_error 'bad_loop.urdf:5:.*arn' "$robodyn" info "$tmp/bad_loop.urdf"
# view: serves the page and its bundle on 127.0.0.1, then exits after --duration.
"$robodyn" view "$models/atlas/atlas.urdf" --floating --port 0 --duration 20 --json >"$tmp/view.json" 2>/dev/null &
view_pid=$!
for _ in $(seq 100); do [[ -s $tmp/view.json ]] && break; sleep 0.1; done
url=$(json_get .url <"$tmp/view.json" | tr -d '"')
[[ $url == http://127.0.0.1:* ]] || fail "view URL '$url' is not on 127.0.0.1"
node -e "
(async () => {
  const page = await (await fetch(process.argv[1])).text();
  const js = await fetch(new URL('main.min.js', process.argv[1]));
  if (!page.includes('main.min.js') || !js.ok || (await js.text()).length < 100000) process.exit(1);
})().catch(() => process.exit(1));" "$url" || fail "view does not serve the page and bundle"
kill "$view_pid" 2>/dev/null; wait "$view_pid" 2>/dev/null || true
# simulate --view: prints the viewer URL and the summary, paced to real time.
sim=$("$robodyn" simulate "$models/atlas/atlas.urdf" --ground --controller pd-hold --duration 0.5 --view --port 0 --linger 0 --json 2>"$tmp/sim_err.txt")
grep -q 'viewer: http://127.0.0.1:' "$tmp/sim_err.txt" || fail "simulate --view prints no viewer URL"
[[ $(json_get .status <<<"$sim") == '"completed"' ]] || fail "simulate --view status"
node -e "const d=JSON.parse(require('fs').readFileSync(0,'utf8')); process.exit(d.real_time_factor < 1.5 ? 0 : 1)" <<<"$sim" || fail "simulate --view is not paced to real time"
echo "cli_test: all checks passed"
