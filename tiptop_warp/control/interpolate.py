"""Desired joint state between the samples of a TrajectoryStep (plans come at e.g. 50 Hz, control runs at
500-1000 Hz): cubic Hermite in position from the sampled positions and velocities, linear in acceleration."""

from __future__ import annotations

import numpy as np

from tiptop_warp.types import TrajectoryStep


class TrajectoryInterpolator:
    def __init__(self, step: TrajectoryStep):
        self.step = step
        self.duration = step.duration

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q_des [rad], qd_des [rad/s], qdd_des [rad/s^2]) at time t [s] from the step's start (clamped)."""
        s = self.step
        if len(s.positions) == 1 or t >= self.duration:
            return s.positions[-1], s.velocities[-1], s.accelerations[-1]
        t = max(t, 0.0)
        k = min(int(t / s.dt), len(s.positions) - 2)
        u = t / s.dt - k
        p0, p1 = s.positions[k], s.positions[k + 1]
        m0, m1 = s.velocities[k] * s.dt, s.velocities[k + 1] * s.dt
        h00, h10, h01, h11 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2
        q = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1
        d00, d10, d01, d11 = 6 * u**2 - 6 * u, 3 * u**2 - 4 * u + 1, -6 * u**2 + 6 * u, 3 * u**2 - 2 * u
        qd = (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1) / s.dt
        qdd = (1 - u) * s.accelerations[k] + u * s.accelerations[k + 1]
        return q, qd, qdd
