"""Host-side (NumPy, float64) forward kinematics of the TCP position, with no device work.

Used where TCP positions are needed without a device round trip: the TCP path length of a trajectory
(api.tcp_length) and the off-line test of straight TCP segments (cartesian.py). The chain of links from the
root to the TCP comes from the checker's per-robot tables (checker_tables.py).
"""

from __future__ import annotations

import numpy as np

from kernels.kinematics import transforms_to_matrices
from tiptop_warp.planning.motion.checker_tables import robot_tables
from tiptop_warp.robot.urdf import JOINT_FIXED, JOINT_PRISMATIC, JOINT_REVOLUTE


def tcp_positions(robot, q) -> np.ndarray:
    """World TCP positions [m] of configurations q [N, dof] [rad], shape [N, 3]: forward kinematics on the host
    (NumPy, float64; no device work, so no round trip). The TCP origin is carried from the TCP frame to the
    world frame, joint motion by joint motion, with the fixed transforms between actuated joints merged, so
    only points are moved (no batched matrix products). Agrees with robot.tcp_pose to float32 rounding
    (about 1e-6 m)."""
    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    v = np.zeros((len(q), 3))
    for step in _tcp_steps(robot):
        if isinstance(step, tuple):
            col, axis, kind = step
            v = _rotate(v, axis, q[:, col]) if kind == JOINT_REVOLUTE else v + q[:, col, None] * axis
        else:
            v = v @ step[:3, :3].T + step[:3, 3]
    return v


def _tcp_steps(robot) -> list:
    """The maps that take a point from the TCP frame to the world frame, in order: 4x4 matrices (the fixed
    transforms between two actuated joints, merged) and actuated joints as (q column, axis, joint type)."""
    tree, fixed = robot.tree, robot._joint_fixed_values()
    steps, pending = [], np.eye(4)
    for l in reversed(robot_tables(robot).tcp_chain):
        col, kind, axis = int(robot._q_index[l]), int(tree.joint_type[l]), tree.joint_axis[l]
        if col >= 0 and kind != JOINT_FIXED:
            steps += [pending, (col, axis, kind)]
            pending = tree.parent_from_joint[l]
        else:
            pending = tree.parent_from_joint[l] @ _joint_matrix(kind, axis, fixed[l]) @ pending
    base = transforms_to_matrices(np.asarray(robot.arrays.base_pose, np.float64))
    return steps + [base @ pending]


def _joint_matrix(kind: int, axis: np.ndarray, value: float) -> np.ndarray:
    """4x4 motion of a joint held at `value` [rad or m]."""
    T = np.eye(4)
    if kind == JOINT_REVOLUTE:
        T[:3, :3] = _rotate(np.eye(3), axis, np.full(3, value)).T
    elif kind == JOINT_PRISMATIC:
        T[:3, 3] = value * axis
    return T


def _rotate(v: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Points v [N, 3] rotated about a unit axis through the origin by angles [N] [rad] (Rodrigues)."""
    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return v * c + (v @ K.T) * s + np.outer(v @ axis, axis) * (1.0 - c)
