"""A short simulation, the QP example and balancing steps from Python."""
import numpy as np
import pytest

import robodyn as rd
from robodyn import qp


@pytest.fixture(scope="module")
def atlas_on_ground(atlas_path):
    mech = rd.Mechanism.from_urdf(atlas_path, floating=True)
    contact = rd.SoftContact(mech, rd.contact_points_from_collisions(mech), [rd.HalfSpace.ground()],
                             rd.atlas_contact_model())
    state = rd.MechanismState(mech)
    assert rd.set_atlas_nominal_configuration(state) == 12
    state.resize_s(contact.num_states)
    rd.place_on_ground(state, contact)
    return mech, contact, state


def test_pd_hold_simulation(atlas_on_ground):
    mech, contact, nominal = atlas_on_ground
    state = rd.MechanismState(mech)
    state.q, state.v = nominal.q, nominal.v
    state.resize_s(contact.num_states)
    pd = rd.make_pd_hold(state, contact)
    z0 = rd.center_of_mass(state)[2]
    r = rd.simulate(state, 0.2, pd, contact=contact, integrator="rk4", dt=1.0 / 300, sample_interval=0.01)
    assert r.ok, r.message
    assert r.q.shape == (len(r.t), mech.nq) and r.s.shape[1] == contact.num_states
    assert abs(r.t[-1] - 0.2) < 1e-12
    np.testing.assert_array_equal(r.q[-1], state.q)  # the state holds the final sample
    assert abs(rd.center_of_mass(state)[2] - z0) < 0.02


def test_python_controller_and_callback(acrobot_path):
    mech = rd.Mechanism.from_urdf(acrobot_path)
    state = rd.MechanismState(mech)
    calls = []

    def damping(t, s, tau):
        tau[:] = -0.5 * s.v
        calls.append(t)

    r = rd.simulate(state, 0.1, rd.FunctionController(mech, damping), dt=1e-3,
                    on_sample=lambda t, s: t < 0.05)
    assert r.status == "stopped_by_callback" and calls


def test_qp_example():
    # The README's QP: a puck pushed by four thrusters (0 <= f <= 3 N) follows a target force.
    builder = qp.ProblemBuilder()
    force = builder.add_variables(4, "f")
    goal = np.array([1.0, 0.5])
    desired = builder.add_vector_parameter(2, lambda: goal)
    angles = np.pi / 6 + np.arange(4) * np.pi / 2
    thrusters = np.vstack([np.cos(angles), np.sin(angles)])
    builder.minimize(qp.squared_norm(thrusters @ force - desired) + 1e-3 * qp.squared_norm(force))
    builder.add_constraint(qp.range(0.0, force, 3.0), "thrust limits")
    problem = qp.Problem(builder)
    for target in ([1.0, 0.5], [-2.0, 1.0], [10.0, 0.0]):
        goal[:] = target
        assert problem.solve() == "optimal"
        f = problem.value(force)
        assert np.all(f >= -1e-9) and np.all(f <= 3 + 1e-9)
    assert abs(f.max() - 3.0) < 1e-9  # 10 N along x is out of reach: thrusters saturate
    goal[:] = [1.0, 0.5]
    problem.solve()
    np.testing.assert_allclose(thrusters @ problem.value(force), goal, atol=1e-2)


def test_qp_infeasible_and_bad_parameter():
    b = qp.ProblemBuilder()
    x = b.add_variables(1)
    b.minimize(qp.squared_norm(x))
    b.add_constraint(x >= 2.0)
    b.add_constraint(x <= 1.0)
    p = qp.Problem(b)
    assert p.solve() == "primal_infeasible" and np.isnan(p.value(x)[0])
    b = qp.ProblemBuilder()
    x = b.add_variables(2)
    b.minimize(qp.squared_norm(x - b.add_vector_parameter(2, lambda: np.zeros(3))))
    with pytest.raises(rd.Error, match="expected 2"):
        qp.Problem(b).solve()


def test_balancing_step(atlas_on_ground):
    mech, contact, nominal = atlas_on_ground
    controller = rd.StandingController(mech, contact.points, nominal)
    tau = controller.compute(0.0, nominal)
    mbc = controller.momentum_controller
    assert mbc.outcome == "solved" and mbc.fallbacks == 0
    assert tau.shape == (mech.nv,) and np.all(np.isfinite(tau)) and np.all(tau[:6] == 0)
    timed = rd.TimedController(controller)
    state = rd.MechanismState(mech)
    state.q, state.v = nominal.q, nominal.v
    state.resize_s(contact.num_states)
    r = rd.simulate(state, 0.05, rd.PeriodicController(1 / 300, timed, mech.nv), contact=contact,
                    integrator="rk4", dt=1 / 600)
    assert r.ok and r.controller_ticks == 15 and len(timed.durations) == 15
    assert np.linalg.norm(state.v) < 0.05
