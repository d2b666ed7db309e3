"""Impedance law and trajectory interpolation against closed forms (no simulator needed)."""

import numpy as np

from tiptop_warp.control import ImpedanceController, TrajectoryInterpolator
from tiptop_warp.types import TrajectoryStep


def test_impedance_law_and_clipping():
    rng = np.random.default_rng(0)
    kp, kd, lim = rng.uniform(10, 600, 7), rng.uniform(1, 50, 7), np.full(7, 1e6)
    q, qd, q_des, qd_des, qdd_des, bias = (rng.normal(size=7) for _ in range(6))
    A = rng.normal(size=(7, 7))
    M = A @ A.T + 7 * np.eye(7)
    cmd = ImpedanceController(kp, kd, lim).torque(q, qd, q_des, qd_des, qdd_des, M, bias)
    np.testing.assert_allclose(cmd.tau, kp * (q_des - q) + kd * (qd_des - qd) + bias + M @ qdd_des)
    assert not cmd.clipped
    pd_only = ImpedanceController(kp, kd, lim, bias_feedforward=False, inertia_feedforward=False)
    np.testing.assert_allclose(pd_only.torque(q, qd, q_des, qd_des, qdd_des, M, bias).tau,
                               kp * (q_des - q) + kd * (qd_des - qd))
    small = ImpedanceController(kp, kd, np.full(7, 0.5)).torque(q, qd, q_des, qd_des, qdd_des, M, bias)
    assert small.clipped and np.abs(small.tau).max() <= 0.5
    np.testing.assert_allclose(small.tau_unclipped, cmd.tau)


def test_hermite_interpolation_reproduces_a_cubic():
    """Samples of a cubic polynomial with exact velocities: the interpolant is that cubic everywhere."""
    dt, T = 0.02, 30
    t = np.arange(T) * dt
    c = np.random.default_rng(1).normal(size=(4, 7))
    pos = c[0] + c[1] * t[:, None] + c[2] * t[:, None] ** 2 + c[3] * t[:, None] ** 3
    vel = c[1] + 2 * c[2] * t[:, None] + 3 * c[3] * t[:, None] ** 2
    acc = 2 * c[2] + 6 * c[3] * t[:, None]
    f = TrajectoryInterpolator(TrajectoryStep("cubic", dt, pos, vel, acc))
    for tq in np.linspace(0, t[-1], 97):
        q, qd, qdd = f(tq)
        np.testing.assert_allclose(q, c[0] + c[1] * tq + c[2] * tq**2 + c[3] * tq**3, atol=1e-10)
        np.testing.assert_allclose(qd, c[1] + 2 * c[2] * tq + 3 * c[3] * tq**2, atol=1e-9)
        np.testing.assert_allclose(qdd, 2 * c[2] + 6 * c[3] * tq, atol=1e-9)
    np.testing.assert_array_equal(f(10.0)[0], pos[-1])  # clamped past the end
