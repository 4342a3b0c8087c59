"""Issue #22's Python reproducers: each used to crash or misread; now each raises."""
import numpy as np
import pytest

import robodyn as rd


@pytest.fixture
def atlas(atlas_path):
    return rd.Mechanism.from_urdf(atlas_path, floating=True)


def test_none_instead_of_objects_raises_type_error(atlas):
    state = rd.MechanismState(atlas)
    with pytest.raises(TypeError, match="mechanism"):
        rd.MechanismState(None)
    with pytest.raises(TypeError, match="mechanism"):
        rd.FunctionController(None, lambda t, s, tau: None)
    with pytest.raises(TypeError):
        rd.FunctionController(atlas, None)
    with pytest.raises(TypeError, match="visualizer"):
        rd.MechanismVisualizer(atlas, None)
    with pytest.raises(TypeError, match="mechanism"):
        rd.MechanismVisualizer(None, None)
    with pytest.raises(TypeError, match="mechanism"):
        rd.StandingController(None, rd.contact_points_from_collisions(atlas), state)
    with pytest.raises(TypeError, match="inner"):
        rd.PeriodicController(0.01, None, atlas.nv)
    with pytest.raises(TypeError, match="inner"):
        rd.TimedController(None)


def test_controller_for_another_size_is_refused_not_overflowed(atlas):
    state = rd.MechanismState(atlas)
    rd.set_atlas_nominal_configuration(state)
    wrong = rd.PeriodicController(0.01, rd.make_pd_hold(state), 5)
    with pytest.raises(rd.Error, match="nv = 5"):
        rd.simulate(state, 0.05, wrong, dt=1e-3)
    with pytest.raises(rd.Error, match="period"):
        rd.PeriodicController(float("nan"), rd.make_pd_hold(state), atlas.nv)


def test_big_endian_arrays_are_refused_not_misread(atlas):
    state = rd.MechanismState(atlas)
    q = state.q.copy()
    with pytest.raises(TypeError, match="native float64"):
        state.set_q(q.astype(">f8"))
    with pytest.raises(TypeError, match="native float64"):
        rd.inverse_dynamics(state, np.zeros(atlas.nv, dtype=">f8"))
    # Eigen-typed arguments are converted by value, so there the bytes are swapped correctly.
    assert np.allclose(rd.point_jacobian(state, "l_foot", np.array([0.1, 0.0, 0.0]).astype(">f8")),
                       rd.point_jacobian(state, "l_foot", np.array([0.1, 0.0, 0.0])))


def test_zero_and_non_finite_quaternions_are_refused(atlas):
    state = rd.MechanismState(atlas)
    q = state.q.copy()
    q[:4] = 0.0
    with pytest.raises(ValueError, match="unit quaternion"):
        state.set_q(q)
    with pytest.raises(ValueError, match="unit quaternion"):
        state.q = q
    q = state.q.copy()
    q[5] = np.nan
    with pytest.raises(ValueError, match="not finite"):
        state.set_q(q)


def test_resize_s_bounds_and_stale_views(atlas):
    state = rd.MechanismState(atlas)
    with pytest.raises(ValueError, match="ns = -1"):
        state.resize_s(-1)
    assert state.s.shape == (0,)
    state.resize_s(4)
    old = state.s
    old[:] = 7.0
    state.resize_s(1000)  # reallocates: the old view must not write freed memory
    assert not old.flags.writeable
    with pytest.raises(ValueError):
        old[0] = 1.0
    assert np.all(old == 7.0) and np.all(state.s == 0.0) and state.s.flags.writeable


def test_huge_pd_gains_give_a_controller_failure_not_a_nan_state(acrobot_path):
    # Issue 22: kp = 1e300 is a finite number, but kp * (q* - q) + kd * (0 - v) overflows to
    # inf / NaN, which used to pass the actuators and come back as a "diverged" state blamed on
    # the step. The plant rejects the torque and says why.
    acrobot = rd.Mechanism.from_urdf(acrobot_path)
    state = rd.MechanismState(acrobot)
    state.q = np.array([0.3, -0.2])
    kp, kd, target = 1e300, 1e300, np.array([1e300, -1e300])

    def pd(t, s, tau):
        with np.errstate(over="ignore", invalid="ignore"):
            tau[:] = kp * (target - s.q) - kd * s.v - kp * target

    r = rd.simulate(state, 0.1, rd.FunctionController(acrobot, pd), dt=1e-3)
    assert r.status == "controller_failure", r.message
    assert "non-finite torque on " + acrobot.v_names[0] in r.message
    assert np.isfinite(state.q).all() and np.isfinite(state.v).all()


def test_a_consumed_qp_builder_and_foreign_variables_are_refused():
    # Found by the argument fuzz: Problem(b) moves the builder out; a second Problem(b) after
    # b.add_variable() froze a half-moved builder and solve() crashed; value() of a variable of
    # another problem read past the solution.
    b = rd.qp.ProblemBuilder()
    x = b.add_variable()
    p = rd.qp.Problem(b)
    assert b.num_variables == 0  # consumed: a fresh, empty builder
    y = b.add_variables(3)
    p2 = rd.qp.Problem(b)
    assert p2.solve() == "optimal"
    assert p.solve() == "optimal" and p.value(x).shape == (1,)
    with pytest.raises(rd.Error, match="not one of this problem"):
        p.value(y)
    with pytest.raises(rd.Error):
        rd.qp.Problem(b)  # consumed again: no variables
