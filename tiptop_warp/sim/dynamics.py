"""Rigid-body dynamics of the arm read from the MuJoCo model that SolverMuJoCo compiled.

The solver's own MjData holds, after a step, the mass matrix and bias of the state *before* that step; this
module evaluates them at the current Newton state on a private MjData (mj_kinematics, mj_comPos, mj_crb,
mj_comVel, mj_rne: tens of microseconds on the CPU).
"""

from __future__ import annotations

import mujoco
import numpy as np


class ArmDynamics:
    """Mass matrix and bias forces of a set of Newton dofs, evaluated by MuJoCo.

    Args:
        mj_model: the solver's compiled MjModel.
        mjc_dof_to_newton_dof: the solver's dof map for the first world, shape [nv].
        coords: Newton joint_q indices of every robot joint (hinge / slide), shape [n].
        dofs: Newton joint_qd indices of the same joints, shape [n].
        arm: which of those n joints form the arm block that the readouts return, shape [7].
    """

    def __init__(self, mj_model, mjc_dof_to_newton_dof: np.ndarray, coords: np.ndarray, dofs: np.ndarray,
                 arm: np.ndarray):
        self.m = mj_model
        self.d = mujoco.MjData(mj_model)
        newton_to_mjc = {int(n): i for i, n in enumerate(mjc_dof_to_newton_dof) if n >= 0}
        self.mjc_dofs = np.array([newton_to_mjc[int(d)] for d in dofs])
        self.mjc_qpos = np.array([mj_model.jnt_qposadr[mj_model.dof_jntid[i]] for i in self.mjc_dofs])
        self.coords, self.dofs = np.asarray(coords), np.asarray(dofs)
        self.arm_mjc = self.mjc_dofs[np.asarray(arm)]
        self._full_m = np.zeros((mj_model.nv, mj_model.nv))
        self._bias = np.zeros(mj_model.nv)
        self._key: object = None

    def update(self, joint_q: np.ndarray, joint_qd: np.ndarray, key: object) -> None:
        """Evaluate at Newton's joint_q / joint_qd unless already done for `key` (e.g. the step count)."""
        if key == self._key:
            return
        m, d = self.m, self.d
        d.qpos[self.mjc_qpos] = joint_q[self.coords]
        d.qvel[:] = 0.0
        d.qvel[self.mjc_dofs] = joint_qd[self.dofs]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_crb(m, d)
        mujoco.mj_fullM(m, d, self._full_m)
        mujoco.mj_comVel(m, d)
        mujoco.mj_rne(m, d, 0, self._bias)
        self._key = key

    def mass_matrix(self) -> np.ndarray:
        """Arm block of the joint-space inertia (armature included) [kg m^2], shape [7, 7]."""
        return self._full_m[np.ix_(self.arm_mjc, self.arm_mjc)].copy()

    def bias_forces(self) -> np.ndarray:
        """Gravity + Coriolis/centrifugal torques on the arm joints [N m], shape [7]."""
        return self._bias[self.arm_mjc].copy()

    def gravity_forces(self) -> np.ndarray:
        """Gravity torques on the arm joints at the last evaluated configuration [N m], shape [7]."""
        m, d = self.m, self.d
        qvel = d.qvel.copy()
        d.qvel[:] = 0.0
        mujoco.mj_comVel(m, d)
        g = np.zeros(m.nv)
        mujoco.mj_rne(m, d, 0, g)
        d.qvel[:] = qvel
        mujoco.mj_comVel(m, d)
        return g[self.arm_mjc]
