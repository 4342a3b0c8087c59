"""simulate_uncertain (the Measurement scalar) against sensitivities by finite differences."""
import numpy as np
import pytest

import robodyn as rd


@pytest.mark.skipif(not hasattr(rd, "simulate_uncertain"), reason="built without the scalars module")
def test_linear_propagation_matches_finite_differences(models):
    mech = rd.Mechanism.from_urdf(str(models / "double_pendulum" / "double_pendulum.urdf"))
    q0, sigma0, dt, steps = np.radians([60.0, 30.0]), np.radians([1.0, 0.5]), 1e-3, 500
    t, x, sigma = rd.simulate_uncertain(mech, q0, sigma0, dt, steps, sample_every=50)
    assert x.shape == (11, 4) and t[-1] == pytest.approx(0.5)

    def final(q):
        s = rd.MechanismState(mech)
        s.q = q
        rd.simulate(s, 0.5, integrator="rk4", dt=dt, record=False)
        return np.concatenate([s.q, s.v])

    np.testing.assert_allclose(final(q0), x[-1], atol=1e-10)  # the same RK4 steps on double
    h = 1e-6  # central differences: error O(h^2) relative to the sensitivities
    columns = [(final(q0 + h * e) - final(q0 - h * e)) / (2 * h) for e in np.eye(2)]
    fd_sigma = np.sqrt(sum((c * s) ** 2 for c, s in zip(columns, sigma0)))
    np.testing.assert_allclose(sigma[-1], fd_sigma, rtol=1e-5)
    assert sigma[0, 0] == pytest.approx(sigma0[0]) and sigma[0, 2] == 0.0
