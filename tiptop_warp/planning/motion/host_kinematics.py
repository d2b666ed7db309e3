"""Host-side (NumPy, float64) forward kinematics of the TCP position, with no device work.

Used where TCP positions are needed without a device round trip: the TCP path length of a trajectory
(api.tcp_length) and the off-line test of straight TCP segments (cartesian.py). The chain is the robot's
`tcp_chain` (folded onto its actuated joints at the current gripper opening).
"""

from __future__ import annotations

import numpy as np

from tiptop_warp.kernels.poses import transforms_to_matrices
from tiptop_warp.robot.urdf import JOINT_REVOLUTE


def tcp_positions(robot, q) -> np.ndarray:
    """World TCP positions [m] of configurations q [N, dof] [rad], shape [N, 3]: forward kinematics on the host
    (NumPy, float64; no device work, so no round trip). The TCP origin is carried from the TCP frame to the
    world frame, joint motion by joint motion, along the chain folded onto its actuated joints
    (`robot.tcp_chain`), so only points are moved (no batched matrix products). Agrees with
    robot.tcp_pose to float32 rounding (about 1e-6 m)."""
    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    chain = robot.tcp_chain
    v = np.tile(chain.tip[:3, 3], (len(q), 1))
    for pre, axis, kind, col in reversed(list(zip(chain.joint_from_previous, chain.joint_axis, chain.joint_type,
                                                  chain.q_column))):
        v = _rotate(v, axis, q[:, col]) if kind == JOINT_REVOLUTE else v + q[:, col, None] * axis
        v = v @ pre[:3, :3].T + pre[:3, 3]
    base = transforms_to_matrices(np.asarray(robot.arrays.base_pose, np.float64))
    return v @ base[:3, :3].T + base[:3, 3]


def _rotate(v: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Points v [N, 3] rotated about a unit axis through the origin by angles [N] [rad] (Rodrigues; about a
    coordinate axis, as every Panda joint turns, two coordinates mixed by cos and sin)."""
    c, s = np.cos(angle), np.sin(angle)
    principal = np.flatnonzero(np.abs(axis) == 1.0)
    if len(principal) == 1:
        k = int(principal[0])
        i, j = (k + 1) % 3, (k + 2) % 3
        s = s * axis[k]  # about -e_k: the opposite turn
        out = v.copy()
        out[:, i] = c * v[:, i] - s * v[:, j]
        out[:, j] = s * v[:, i] + c * v[:, j]
        return out
    c, s = c[:, None], s[:, None]
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return v * c + (v @ K.T) * s + np.outer(v @ axis, axis) * (1.0 - c)
