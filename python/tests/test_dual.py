"""Dual numbers from Python: the scalar against closed forms, the directional derivatives of the
dynamics against central finite differences and against the analytical derivatives."""
import math

import numpy as np
import pytest

import robodyn as rd
from robodyn import dual


@pytest.fixture(scope="module")
def atlas(atlas_path):
    return rd.Mechanism.from_urdf(atlas_path, floating=True)


@pytest.fixture
def state(atlas):
    s = rd.MechanismState(atlas)
    s.set_random(23)
    return s


def directions(state, seed):
    """A tangent direction (nv), its configuration direction (nq), and a velocity direction."""
    rng = np.random.default_rng(seed)
    delta = rng.standard_normal(state.nv)
    return delta, dual.configuration_direction(state, delta), rng.standard_normal(state.nv)


def central_difference(f, state, dq, dv, h=1e-6):
    """(f(x + h d) - f(x - h d)) / 2h along the straight line through (q, v); f sees a state."""
    q, v = state.q.copy(), state.v.copy()
    moved = rd.MechanismState(state.mechanism)

    def at(t):
        moved.q, moved.v = q + t * dq, v + t * dv
        return f(moved)

    return (at(h) - at(-h)) / (2 * h)


def test_scalar_arithmetic_and_functions_match_closed_forms():
    x = rd.Dual(0.7, 1.0)
    y = x * dual.sin(x) + dual.exp(x) / x - 3.0
    expected = math.sin(0.7) + 0.7 * math.cos(0.7) + math.exp(0.7) * (1 / 0.7 - 1 / 0.7 ** 2)
    assert y.value == pytest.approx(0.7 * math.sin(0.7) + math.exp(0.7) / 0.7 - 3.0, rel=1e-15)
    assert y.derivative == pytest.approx(expected, rel=1e-14)
    z = 2.0 / dual.sqrt(x) + dual.log(x) * dual.cos(x) - abs(-x) ** 3.0
    f = lambda t: 2 / math.sqrt(t) + math.log(t) * math.cos(t) - t ** 3
    assert z.derivative == pytest.approx((f(0.7 + 1e-6) - f(0.7 - 1e-6)) / 2e-6, rel=1e-8)
    angle = dual.atan2(rd.Dual(1.0, 0.5), rd.Dual(2.0, -1.0))
    assert angle.value == pytest.approx(math.atan2(1, 2))
    assert angle.derivative == pytest.approx((2 * 0.5 - 1 * -1.0) / 5)
    assert rd.Dual(1.0, 5.0) < 2.0 and rd.Dual(3.0, 0.0) == rd.Dual(3.0, 9.0)  # values only
    assert repr(rd.Dual(1.5, -2.0)) == "Dual(1.5, -2)"
    assert (1 - rd.Dual(2.0, 1.0)).derivative == -1.0 and (3 * rd.Dual(2.0, 1.0)).derivative == 3.0


def test_numpy_object_arrays_of_duals_use_the_methods():
    xs = np.array([rd.Dual(0.1 * k, 1.0) for k in range(5)], dtype=object)
    ys = np.sin(xs) * 2.0 + np.sqrt(xs + 1.0)
    np.testing.assert_allclose([y.derivative for y in ys],
                               [2 * math.cos(0.1 * k) + 0.5 / math.sqrt(0.1 * k + 1) for k in range(5)], rtol=1e-14)


def test_mass_matrix_derivative_matches_finite_differences(state):
    _, dq, _ = directions(state, 1)
    M, dM = dual.mass_matrix(state, dq)
    np.testing.assert_allclose(M, rd.mass_matrix(state), rtol=1e-14, atol=1e-14)
    fd = central_difference(rd.mass_matrix, state, dq, np.zeros(state.nv))
    assert np.abs(dM).max() > 1e-2  # a direction that moves M
    np.testing.assert_allclose(dM, fd, rtol=1e-6, atol=1e-6 * np.abs(dM).max())


def test_inverse_dynamics_derivative_matches_finite_differences_and_rnea_derivatives(state):
    delta, dq, dv = directions(state, 2)
    vdot, dvdot = np.linspace(-1, 1, state.nv), np.cos(np.arange(state.nv))
    tau, dtau = dual.inverse_dynamics(state, vdot, dq=dq, dv=dv, dvdot=dvdot)
    np.testing.assert_allclose(tau, rd.inverse_dynamics(state, vdot), rtol=1e-13, atol=1e-10)
    analytic = rd.inverse_dynamics_derivatives(state, vdot)
    along = analytic["dtau_dq"] @ delta + analytic["dtau_dv"] @ dv + analytic["mass_matrix"] @ dvdot
    np.testing.assert_allclose(dtau, along, rtol=1e-9, atol=1e-9 * np.abs(dtau).max())
    fd = central_difference(lambda s: rd.inverse_dynamics(s, vdot), state, dq, dv)
    fd += rd.mass_matrix(state) @ dvdot  # linear in vdot
    np.testing.assert_allclose(dtau, fd, rtol=1e-6, atol=1e-6 * np.abs(dtau).max())


@pytest.mark.parametrize("algorithm", ["forward_dynamics_aba", "forward_dynamics_cholesky"])
def test_forward_dynamics_derivative_matches_finite_differences_and_aba_derivatives(state, algorithm):
    delta, dq, dv = directions(state, 3)
    tau, dtau = np.sin(np.arange(state.nv)), np.linspace(1, -1, state.nv)
    vdot, dvdot = getattr(dual, algorithm)(state, tau, dq=dq, dv=dv, dtau=dtau)
    np.testing.assert_allclose(vdot, getattr(rd, algorithm)(state, tau), rtol=1e-10, atol=1e-10)
    analytic = rd.forward_dynamics_derivatives(state, tau)
    along = analytic["dvdot_dq"] @ delta + analytic["dvdot_dv"] @ dv + analytic["dvdot_dtau"] @ dtau
    np.testing.assert_allclose(dvdot, along, rtol=1e-8, atol=1e-8 * np.abs(dvdot).max())
    # Along tau alone the derivative is M^-1 dtau.
    _, only_tau = getattr(dual, algorithm)(state, tau, dtau=dtau)
    np.testing.assert_allclose(only_tau, np.linalg.solve(rd.mass_matrix(state), dtau), rtol=1e-9, atol=1e-9)
    fd = central_difference(lambda s: rd.forward_dynamics_aba(s, tau), state, dq, dv)
    fd += only_tau
    np.testing.assert_allclose(dvdot, fd, rtol=1e-6, atol=1e-6 * np.abs(dvdot).max())


def test_configuration_direction_is_the_velocity_map(state):
    delta, dq, _ = directions(state, 4)
    # Q(q) delta is tangent to the unit sphere at the quaternion; one-coordinate joints copy.
    floating = state.mechanism.joints[0]
    quat = state.q[floating.q_index:floating.q_index + 4]
    assert abs(quat @ dq[floating.q_index:floating.q_index + 4]) < 1e-12
    revolute = [j for j in state.mechanism.joints if j.type == rd.JointType.revolute]
    assert all(dq[j.q_index] == delta[j.v_index] for j in revolute)


def test_bad_arguments_are_clear_errors(state, atlas):
    with pytest.raises(TypeError):
        dual.mass_matrix(None, np.zeros(atlas.nq))
    with pytest.raises(TypeError, match="dq: expected a float64 numpy array"):
        dual.mass_matrix(state, None)
    with pytest.raises(ValueError, match=r"dq: expected shape \(%d,\)" % atlas.nq):
        dual.mass_matrix(state, np.zeros(atlas.nv))
    with pytest.raises(TypeError, match="vdot"):
        dual.inverse_dynamics(state, None)
    with pytest.raises(ValueError, match=r"dv: expected shape \(%d,\)" % atlas.nv):
        dual.forward_dynamics_aba(state, np.zeros(atlas.nv), dv=np.zeros(3))
    bad = np.zeros(atlas.nv)
    bad[4] = np.inf
    with pytest.raises(ValueError, match=r"dtau\[4\] is not finite"):
        dual.forward_dynamics_aba(state, np.zeros(atlas.nv), dtau=bad)
    with pytest.raises(TypeError, match="float64"):
        dual.configuration_direction(state, np.zeros(atlas.nv, dtype=np.int64))
    with pytest.raises(TypeError):
        rd.Dual("1.0")
