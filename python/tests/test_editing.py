"""Mechanism editing from Python: each edit checked against what it must preserve, by oracles
independent of the editing code (subtree sums, mass-matrix blocks, kinetic energy, M = J^T M' J)."""
import numpy as np
import pytest

import robodyn as rd


@pytest.fixture(scope="module")
def atlas(atlas_path):
    return rd.Mechanism.from_urdf(atlas_path, floating=True)


@pytest.fixture(scope="module")
def acrobot(acrobot_path):
    return rd.Mechanism.from_urdf(acrobot_path)


def random_state(mechanism, seed):
    state = rd.MechanismState(mechanism)
    state.set_random(seed)
    return state


def state_at(mechanism, q, v):
    state = rd.MechanismState(mechanism)
    state.q, state.v = q, v
    return state


def subtree_joints(mechanism, joint_name):
    """Names of the joint and every joint below its child, from parent_body alone."""
    root = mechanism.joints[mechanism.find_joint(joint_name)].child
    below = {root}
    for body in range(1, mechanism.num_bodies):  # parents come before children
        if mechanism.parent_body(body) in below:
            below.add(body)
    return {j.name for j in mechanism.joints if j.child in below}


def coordinates_by_name(mechanism, q, v, prefix=""):
    return {prefix + j.name: (q[j.q_index:j.q_index + j.nq], v[j.v_index:j.v_index + j.nv])
            for j in mechanism.joints}


def velocity_map_jacobian(state_map, q):
    """The map is linear in v at fixed q: its columns are the images of the unit vectors."""
    columns = [state_map.apply(q, e)[1] for e in np.eye(state_map.source_nv)]
    return np.column_stack(columns)


def assert_loops_closed(state):
    K, _, e = rd.loop_constraints(state)
    assert np.abs(e).max() < 1e-10 and np.abs(K @ state.v).max() < 1e-10


def test_remove_joint_subtree_drops_its_coordinates_and_mass(atlas):
    removed = subtree_joints(atlas, "l_leg_kny")
    assert removed >= {"l_leg_kny", "l_leg_aky", "l_leg_akx"}
    edited, state_map = rd.remove_joint(atlas, "l_leg_kny")
    lost = [j for j in atlas.joints if j.name in removed]
    assert edited.nq == atlas.nq - sum(j.nq for j in lost)
    assert edited.nv == atlas.nv - sum(j.nv for j in lost)
    lost_mass = sum(atlas.bodies[j.child].mass for j in lost)
    assert edited.total_mass == pytest.approx(atlas.total_mass - lost_mass, rel=1e-12)
    assert not any(j.name in removed for j in edited.joints)
    # The map copies every kept joint's coordinates, found here by name.
    state = random_state(atlas, 3)
    q, v = state_map.apply(state.q, state.v)
    before = coordinates_by_name(atlas, state.q, state.v)
    for name, (qj, vj) in coordinates_by_name(edited, q, v).items():
        np.testing.assert_array_equal(qj, before[name][0])
        np.testing.assert_array_equal(vj, before[name][1])


def test_remove_joint_as_loop_joint_keeps_the_motion(acrobot):
    edited, state_map = rd.remove_joint(acrobot, "elbow", rd.JointRemoval.loop_joint)
    assert [l.name for l in edited.loop_joints] == ["elbow"]
    assert (edited.nq, edited.nv) == (acrobot.nq - 1 + 7, acrobot.nv - 1 + 6)
    state = random_state(acrobot, 5)
    new = state_at(edited, *state_map.apply(state.q, state.v))
    assert rd.kinetic_energy(new) == pytest.approx(rd.kinetic_energy(state), rel=1e-12)
    np.testing.assert_allclose(rd.center_of_mass(new), rd.center_of_mass(state), atol=1e-12)
    assert_loops_closed(new)


def test_replace_joint_changes_the_type_and_starts_it_at_zero(acrobot):
    edited, state_map = rd.replace_joint(acrobot, "elbow", rd.JointType.prismatic, axis=np.array([1.0, 0, 0]))
    joint = edited.joints[edited.find_joint("elbow")]
    assert joint.type == rd.JointType.prismatic
    np.testing.assert_array_equal(joint.axis, [1, 0, 0])
    assert state_map.undetermined_joints == ["elbow"]
    q, v = state_map.apply(np.array([0.3, -0.7]), np.array([1.5, 2.0]))
    shoulder = edited.joints[edited.find_joint("shoulder")]
    assert q[shoulder.q_index] == 0.3 and v[shoulder.v_index] == 1.5
    assert q[joint.q_index] == 0.0 and v[joint.v_index] == 0.0


def test_submechanism_mass_matrix_is_the_block_of_the_original(atlas):
    hip = atlas.joints[atlas.find_joint("l_leg_hpy")]
    sub, state_map = rd.submechanism(atlas, atlas.bodies[hip.child].name)
    kept = subtree_joints(atlas, "l_leg_hpy") - {"l_leg_hpy"}
    assert {j.name for j in sub.joints} == kept
    np.testing.assert_array_equal(sub.gravity, atlas.gravity)
    state = random_state(atlas, 7)
    small = state_at(sub, *state_map.apply(state.q, state.v))
    M, M_sub = rd.mass_matrix(state), rd.mass_matrix(small)
    # Same joint order by name: the subtree's block of M does not depend on the root's motion.
    index = [atlas.joints[atlas.find_joint(j.name)].v_index for j in sub.joints]
    np.testing.assert_allclose(M_sub, M[np.ix_(index, index)], rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("body", ["l_foot", "r_hand"])
def test_reroot_preserves_mass_energy_and_the_mass_matrix(atlas, body):
    rerooted, state_map = rd.reroot(atlas, body)
    assert rerooted.joints[0].name == body + "_to_world"
    assert rerooted.joints[0].type == rd.JointType.floating
    assert (rerooted.nq, rerooted.nv) == (atlas.nq, atlas.nv)
    assert rerooted.total_mass == pytest.approx(atlas.total_mass, rel=1e-12)
    state = random_state(atlas, 11)
    new = state_at(rerooted, *state_map.apply(state.q, state.v))
    assert rd.kinetic_energy(new) == pytest.approx(rd.kinetic_energy(state), rel=1e-10)
    np.testing.assert_allclose(rd.center_of_mass(new), rd.center_of_mass(state), atol=1e-10)
    np.testing.assert_allclose(rd.momentum(new), rd.momentum(state), atol=1e-9)
    # v' = J v at fixed q, and the same kinetic energy for every v: M = J^T M' J.
    J = velocity_map_jacobian(state_map, state.q)
    np.testing.assert_allclose(J.T @ rd.mass_matrix(new) @ J, rd.mass_matrix(state), rtol=1e-9, atol=1e-9)


def test_maximal_coordinates_floats_every_body(acrobot):
    maximal, state_map = rd.maximal_coordinates(acrobot)
    assert (maximal.nq, maximal.nv) == (7 * acrobot.num_joints, 6 * acrobot.num_joints)
    assert sorted(l.name for l in maximal.loop_joints) == sorted(j.name for j in acrobot.joints)
    state = random_state(acrobot, 13)
    new = state_at(maximal, *state_map.apply(state.q, state.v))
    assert rd.kinetic_energy(new) == pytest.approx(rd.kinetic_energy(state), rel=1e-12)
    assert_loops_closed(new)
    J = velocity_map_jacobian(state_map, state.q)
    np.testing.assert_allclose(J.T @ rd.mass_matrix(new) @ J, rd.mass_matrix(state), rtol=1e-10, atol=1e-12)


def test_attach_stacks_the_sources(atlas, acrobot):
    both, state_map = rd.attach(atlas, "l_hand", acrobot, prefix="arm_")
    assert (both.nq, both.nv) == (atlas.nq + acrobot.nq, atlas.nv + acrobot.nv)
    assert both.total_mass == pytest.approx(atlas.total_mass + acrobot.total_mass, rel=1e-12)
    assert (state_map.source_nq, state_map.source_nv) == (atlas.nq + acrobot.nq, atlas.nv + acrobot.nv)
    assert [m.name for m in state_map.sources] == [atlas.name, acrobot.name]
    robot, arm = random_state(atlas, 17), random_state(acrobot, 19)
    q, v = state_map.apply(np.concatenate([robot.q, arm.q]), np.concatenate([robot.v, arm.v]))
    expected = coordinates_by_name(atlas, robot.q, robot.v)
    expected.update(coordinates_by_name(acrobot, arm.q, arm.v, prefix="arm_"))
    got = coordinates_by_name(both, q, v)
    assert got.keys() == expected.keys()
    for name, (qj, vj) in got.items():
        np.testing.assert_array_equal(qj, expected[name][0])
        np.testing.assert_array_equal(vj, expected[name][1])
    bolted, _ = rd.attach(atlas, "l_hand", acrobot, prefix="arm_", root_joint_type=rd.JointType.fixed)
    assert bolted.nv == atlas.nv + acrobot.nv - 1


def test_bad_arguments_are_clear_errors(atlas, acrobot):
    with pytest.raises(TypeError, match="mechanism"):
        rd.remove_joint(None, "l_leg_kny")
    with pytest.raises(TypeError, match="child"):
        rd.attach(atlas, "l_hand", None)
    with pytest.raises(rd.Error, match="reroot: unknown body 'nobody'"):
        rd.reroot(atlas, "nobody")
    with pytest.raises(rd.Error, match="already used|prefix"):
        rd.attach(atlas, "l_hand", atlas)
    _, state_map = rd.reroot(atlas, "l_foot")
    state = random_state(atlas, 1)
    with pytest.raises(ValueError, match=r"q: expected shape \(%d,\)" % atlas.nq):
        state_map.apply(state.q[:-1], state.v)
    with pytest.raises(TypeError, match="v: expected a float64"):
        state_map.apply(state.q, None)
    with pytest.raises(ValueError, match="unit quaternion"):
        state_map.apply(np.zeros(atlas.nq), state.v)
    bad = state.v.copy()
    bad[2] = np.nan
    with pytest.raises(ValueError, match=r"v\[2\] is not finite"):
        state_map.apply(state.q, bad)
