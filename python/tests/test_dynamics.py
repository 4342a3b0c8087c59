"""The dynamics bindings equal the C++ results bit for bit, and views are views."""
import json
import subprocess

import numpy as np
import pytest

import robodyn as rd


def cli_dynamics(cli, urdf, state, vdot, tau, tmp_path, floating):
    doc = {"q": list(state.q), "v": list(state.v), "vdot": list(vdot), "tau": list(tau)}
    path = tmp_path / "state.json"
    path.write_text(json.dumps(doc))  # repr of a float round-trips exactly
    args = [cli, "dynamics", urdf, "--state", str(path), "--json"] + (["--floating"] if floating else [])
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)


@pytest.mark.parametrize("model,floating", [("acrobot", False), ("atlas", True)])
def test_equal_to_cli_bit_for_bit(model, floating, atlas_path, acrobot_path, cli, tmp_path):
    urdf = atlas_path if model == "atlas" else acrobot_path
    mech = rd.Mechanism.from_urdf(urdf, floating=floating)
    state = rd.MechanismState(mech)
    state.set_random(7)
    rng = np.random.default_rng(3)
    vdot, tau = rng.standard_normal(mech.nv), rng.standard_normal(mech.nv)
    ref = cli_dynamics(cli, urdf, state, vdot, tau, tmp_path, floating)

    result = rd.DynamicsResult(mech)
    rd.mass_matrix_and_bias(state, result)
    np.testing.assert_array_equal(result.mass_matrix, np.array(ref["mass_matrix"]))
    np.testing.assert_array_equal(result.bias, ref["dynamics_bias"])
    np.testing.assert_array_equal(rd.mass_matrix(state), np.array(ref["mass_matrix"]))
    np.testing.assert_array_equal(rd.inverse_dynamics(state, vdot), ref["inverse_dynamics"])
    np.testing.assert_array_equal(rd.forward_dynamics_aba(state, tau), ref["forward_dynamics"])
    np.testing.assert_array_equal(rd.centroidal_momentum_matrix(state), np.array(ref["centroidal_momentum_matrix"]))
    np.testing.assert_array_equal(rd.center_of_mass(state), ref["center_of_mass"])
    assert rd.kinetic_energy(state) == ref["kinetic_energy"]
    assert rd.gravitational_potential_energy(state) == ref["potential_energy"]
    assert mech.q_names == ref["q_names"]


def test_identities_atlas(atlas_path):
    mech = rd.Mechanism.from_urdf(atlas_path, floating=True)
    state = rd.MechanismState(mech)
    state.set_random(1)
    M = rd.mass_matrix(state)
    np.testing.assert_allclose(0.5 * state.v @ M @ state.v, rd.kinetic_energy(state), rtol=1e-12)
    tau = rd.inverse_dynamics(state, np.linspace(-1, 1, mech.nv))
    np.testing.assert_allclose(rd.forward_dynamics_cholesky(state, tau), np.linspace(-1, 1, mech.nv), atol=1e-9)
    np.testing.assert_allclose(rd.forward_dynamics_aba(state, tau), np.linspace(-1, 1, mech.nv), atol=1e-9)
    A = rd.momentum_matrix(state)
    np.testing.assert_allclose(A @ state.v, rd.momentum(state), atol=1e-10)
    J = rd.geometric_jacobian(state, "l_foot")
    np.testing.assert_allclose(J @ state.v, state.twist("l_foot"), atol=1e-10)
    assert rd.point_jacobian(state, "r_foot", np.zeros(3)).shape == (3, mech.nv)


def test_q_v_s_are_views_not_copies(acrobot_path):
    mech = rd.Mechanism.from_urdf(acrobot_path)
    state = rd.MechanismState(mech)
    q = state.q
    assert state.q is q  # one cached view
    assert not q.flags.writeable and not q.flags.owndata
    state.q = np.array([0.3, -0.4])
    assert q[0] == 0.3  # the old view sees the new values: same memory
    with pytest.raises(ValueError):
        q[0] = 1.0  # read-only: a write could not invalidate the caches
    state.resize_s(3)
    s = state.s
    s[1] = 2.5
    assert state.s[1] == 2.5 and np.shares_memory(s, state.s)


def test_edit_block_refreshes_caches(acrobot_path):
    mech = rd.Mechanism.from_urdf(acrobot_path)
    state = rd.MechanismState(mech)
    state.q = np.array([0.1, 0.2])
    before = rd.mass_matrix(state)
    with state.edit_q() as q:
        assert np.shares_memory(q, state.q)
        q[1] = 1.3
        with pytest.raises(rd.Error, match="edit"):
            rd.mass_matrix(state)  # caches could be older than q here
    assert not q.flags.writeable
    other = rd.MechanismState(mech)
    other.q = np.array([0.1, 1.3])
    np.testing.assert_array_equal(rd.mass_matrix(state), rd.mass_matrix(other))
    assert not np.array_equal(before, rd.mass_matrix(state))


def test_outputs_into_caller_arrays(atlas_path):
    mech = rd.Mechanism.from_urdf(atlas_path, floating=True)
    state = rd.MechanismState(mech)
    state.set_random(2)
    out = np.empty((mech.nv, mech.nv))  # C order: written through its strides
    assert rd.mass_matrix(state, out) is out
    np.testing.assert_array_equal(out, rd.mass_matrix(state))
    result = rd.DynamicsResult(mech)
    view = result.mass_matrix
    assert rd.mass_matrix(state, result) is None
    np.testing.assert_array_equal(view, out)  # written in place, no copy
    tau = np.empty(mech.nv)
    rd.inverse_dynamics(state, np.zeros(mech.nv), tau)
    np.testing.assert_array_equal(tau, rd.dynamics_bias(state))


def test_bad_shapes_and_dtypes(acrobot_path, models):
    mech = rd.Mechanism.from_urdf(acrobot_path)
    state = rd.MechanismState(mech)
    with pytest.raises(ValueError, match=r"q: expected shape \(2,\), got \(3,\)"):
        state.q = np.zeros(3)
    with pytest.raises(TypeError, match="float64"):
        state.q = np.zeros(2, dtype=np.int64)
    with pytest.raises(TypeError, match="float64"):
        rd.mass_matrix(state, np.zeros((2, 2), dtype=np.float32))
    with pytest.raises(ValueError, match="shape"):
        rd.mass_matrix(state, np.zeros((3, 2)))
    read_only = np.zeros((2, 2))
    read_only.flags.writeable = False
    with pytest.raises(ValueError, match="read-only"):
        rd.mass_matrix(state, read_only)
    with pytest.raises(TypeError):
        rd.inverse_dynamics(state, [0.0, 0.0])  # arrays only: no silent conversion
    other = rd.DynamicsResult(rd.Mechanism.from_urdf(str(models / "atlas" / "atlas.urdf")))
    with pytest.raises(rd.Error, match="another mechanism"):
        rd.mass_matrix(state, other)


def test_loop_joints(models):
    mech = rd.Mechanism.from_urdf(str(models / "strandbeest" / "Strandbeest.urdf"))
    assert len(mech.loop_joints) > 0
    state = rd.MechanismState(mech)
    report = rd.close_loops(state, 1e-10, 200)
    assert report["converged"], report
    K, k, e = rd.loop_constraints(state)
    assert K.shape == (rd.num_loop_constraints(mech), mech.nv)
    vdot, lam = rd.constrained_forward_dynamics(state, np.zeros(mech.nv))
    assert np.linalg.norm(K @ vdot + k) < 1e-6


def test_derivatives_match_finite_differences(acrobot_path):
    mech = rd.Mechanism.from_urdf(acrobot_path)  # revolute only: q-tangent = dq
    state = rd.MechanismState(mech)
    state.q, state.v = np.array([0.3, -0.7]), np.array([0.4, 1.1])
    vdot, tau = np.array([0.2, -0.5]), np.array([0.1, 0.3])
    d = rd.inverse_dynamics_derivatives(state, vdot)
    f = rd.forward_dynamics_derivatives(state, tau)
    np.testing.assert_allclose(d["tau"], rd.inverse_dynamics(state, vdot), rtol=1e-14)  # another pass: ulps
    np.testing.assert_allclose(f["dvdot_dtau"] @ rd.mass_matrix(state), np.eye(2), atol=1e-12)
    h, q0 = 1e-6, state.q.copy()
    for k in range(2):
        e = np.eye(2)[k]
        state.q = q0 + h * e
        plus, fplus = rd.inverse_dynamics(state, vdot), rd.forward_dynamics_aba(state, tau)
        state.q = q0 - h * e
        minus, fminus = rd.inverse_dynamics(state, vdot), rd.forward_dynamics_aba(state, tau)
        np.testing.assert_allclose(d["dtau_dq"][:, k], (plus - minus) / (2 * h), atol=1e-7)
        np.testing.assert_allclose(f["dvdot_dq"][:, k], (fplus - fminus) / (2 * h), atol=1e-6)


def test_frames_of_merged_links(atlas_path):
    """A merged fixed-joint link is a frame: lookups by name work, J v is its twist in each
    coordinate, and finite differences of its pose give the world_aligned twist."""
    mech = rd.Mechanism.from_urdf(atlas_path, floating=True)
    s = rd.MechanismState(mech)
    s.set_random(3)
    name = "head_hokuyo_frame"
    for c in ("world", "body", "world_aligned"):
        J = rd.frame_jacobian(s, name, c)
        assert J.shape == (6, mech.nv)
        np.testing.assert_allclose(J @ s.v, rd.frame_velocity(s, name, c), atol=1e-12)
    np.testing.assert_allclose(rd.geometric_jacobian(s, name), rd.frame_jacobian(s, name, "world"))
    X = rd.frame_pose(s, name)
    np.testing.assert_allclose(s.transform_to_world(name).p, X.p)
    # d/dt of the frame origin along q(t) (v constant, q advanced by one small explicit step).
    eps = 1e-7
    s2 = rd.MechanismState(mech)
    q = s.q.copy()
    qdot = np.zeros(mech.nq)
    quat = q[:4]
    w = s.v[:3]
    qdot[:4] = 0.5 * np.array([-quat[1:] @ w, *(quat[0] * w + np.cross(quat[1:], w))])
    R = rd.frame_pose(s, "pelvis").R
    qdot[4:7] = R @ s.v[3:6]
    qdot[7:] = s.v[6:]
    qn = q + eps * qdot
    qn[:4] /= np.linalg.norm(qn[:4])
    s2.q = qn
    pdot = (rd.frame_pose(s2, name).p - X.p) / eps
    np.testing.assert_allclose(rd.frame_velocity(s, name, "world_aligned")[3:], pdot, atol=1e-5)
    with pytest.raises(rd.Error, match="closest: head_hokuyo_frame"):
        rd.frame_jacobian(s, "head_hokuyo_fram")
    with pytest.raises(rd.Error, match="expected world, body or world_aligned"):
        rd.frame_jacobian(s, name, "local")


def test_mjcf_by_extension(models):
    """MJCF files load through MuJoCo's compiler; MuJoCo's errors come through."""
    mech = rd.Mechanism.from_file(str(models / "mjcf" / "free_tree.xml"))
    assert (mech.nq, mech.nv) == (15, 13)  # free 7/6, ball 4/3, four one-coordinate joints
    assert mech.frames[mech.find_frame("hand_tcp")].name == "hand_tcp"
    urdf = rd.Mechanism.from_file(str(models / "rbd_test_urdf" / "Acrobot.urdf"))
    assert urdf.nv == 2
    with pytest.raises(rd.Error, match="MuJoCo cannot compile the model"):
        rd.Mechanism.from_file(str(models / "mjcf" / "missing.xml"))
