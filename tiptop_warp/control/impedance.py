"""Joint impedance control with model feed-forward (the TiPToP execution law):

    tau = Kp (q_d - q) + Kd (qd_d - qd) + c(q, qd) + g(q) + M(q) qdd_d

c + g are the simulator's (or robot's) bias forces, M its joint-space inertia. Torques are clipped to the
joint torque limits and the clipping is reported, never hidden.
"""

from __future__ import annotations

import dataclasses

import numpy as np


@dataclasses.dataclass(frozen=True)
class TorqueCommand:
    """One control cycle's output.

    Attributes:
        tau: joint torques to apply [N m], shape [dof], inside the torque limits.
        tau_unclipped: the law's torques before clipping [N m], shape [dof].
        clipped: whether any joint hit its torque limit.
    """

    tau: np.ndarray
    tau_unclipped: np.ndarray
    clipped: bool


class ImpedanceController:
    """PD + bias (gravity, Coriolis) + inertia feed-forward joint controller.

    Args:
        kp: stiffness per joint [N m / rad]; kd: damping per joint [N m s / rad].
        torque_limits: symmetric torque limits [N m].
        bias_feedforward: add gravity + Coriolis (off shows the droop the TiPToP paper warns about).
        inertia_feedforward: add M qdd_d.
    """

    def __init__(self, kp, kd, torque_limits, *, bias_feedforward: bool = True, inertia_feedforward: bool = True):
        self.kp, self.kd = np.asarray(kp, float), np.asarray(kd, float)
        self.torque_limits = np.asarray(torque_limits, float)
        self.bias_feedforward = bias_feedforward
        self.inertia_feedforward = inertia_feedforward

    @classmethod
    def from_config(cls, config, **options) -> ImpedanceController:
        """Gains and torque limits from a RobotConfig (robots/NAME/robot.toml)."""
        return cls(config.kp, config.kd, config.limits.torque, **options)

    def torque(self, q, qd, q_des, qd_des, qdd_des, mass_matrix, bias) -> TorqueCommand:
        """Torques for one cycle from measured (q, qd) and desired (q_des, qd_des, qdd_des) joint states."""
        tau = self.kp * (q_des - q) + self.kd * (qd_des - qd)
        if self.bias_feedforward:
            tau = tau + bias
        if self.inertia_feedforward:
            tau = tau + mass_matrix @ qdd_des
        clipped = np.clip(tau, -self.torque_limits, self.torque_limits)
        return TorqueCommand(clipped, tau, bool(np.any(clipped != tau)))
