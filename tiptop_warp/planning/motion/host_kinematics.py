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
    robot.tcp_pose to float32 rounding (about 1e-6 m). The chain's steps and the base matrix are prepared once
    per chain and base pose (`_steps`): per call that preparation had been most of the time for a few hundred
    configurations."""
    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    steps, base_r, base_t, tip = _steps(robot)
    v = np.tile(tip, (len(q), 1))
    for col, rotation, pre_r, pre_t in steps:
        v = _rotate(v, rotation, q[:, col]) if rotation is not None else v + q[:, col, None] * pre_t[1]
        v = v @ pre_r + pre_t[0]
    return v @ base_r + base_t


_STEPS: dict = {}  # (id(chain), base pose) -> (chain, steps, base_r, base_t, tip)


def _steps(robot) -> tuple[list, np.ndarray, np.ndarray, np.ndarray]:
    """The folded chain of `robot` as steps from the TCP to the root, (q column, rotation or None, R^T [3, 3],
    (t [3], prismatic axis [3])), the base pose as R^T and t, and the TCP origin in its joint's frame; cached
    per chain object and base pose."""
    chain = robot.tcp_chain
    base = np.asarray(robot.arrays.base_pose, np.float64)
    key = (id(chain), base.tobytes())
    hit = _STEPS.get(key)
    if hit is None or hit[0] is not chain:
        steps = []
        for pre, axis, kind, col in reversed(list(zip(chain.joint_from_previous, chain.joint_axis, chain.joint_type,
                                                      chain.q_column))):
            rotation = _rotation(axis) if kind == JOINT_REVOLUTE else None
            steps.append((int(col), rotation, pre[:3, :3].T.copy(), (pre[:3, 3].copy(), np.asarray(axis, float))))
        base_m = transforms_to_matrices(base)
        if len(_STEPS) > 16:
            _STEPS.clear()
        hit = _STEPS[key] = (chain, steps, base_m[:3, :3].T.copy(), base_m[:3, 3].copy(), chain.tip[:3, 3].copy())
    return hit[1:]


def _rotation(axis: np.ndarray) -> tuple:
    """How `_rotate` turns about a unit axis: ("principal", i, j, sign) about +-e_k, else ("general", axis, K)."""
    axis = np.asarray(axis, np.float64)
    principal = np.flatnonzero(np.abs(axis) == 1.0)
    if len(principal) == 1:
        k = int(principal[0])
        return ("principal", (k + 1) % 3, (k + 2) % 3, float(axis[k]))
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return ("general", axis, K)


def _rotate(v: np.ndarray, rotation: tuple, angle: np.ndarray) -> np.ndarray:
    """Points v [N, 3] rotated by angles [N] [rad] about the axis `rotation` describes (`_rotation`): about a
    coordinate axis, as every Panda joint turns, two coordinates mixed by cos and sin; else Rodrigues."""
    c, s = np.cos(angle), np.sin(angle)
    if rotation[0] == "principal":
        _, i, j, sign = rotation
        s = s * sign  # about -e_k: the opposite turn
        out = v.copy()
        out[:, i] = c * v[:, i] - s * v[:, j]
        out[:, j] = s * v[:, i] + c * v[:, j]
        return out
    _, axis, K = rotation
    c, s = c[:, None], s[:, None]
    return v * c + (v @ K.T) * s + np.outer(v @ axis, axis) * (1.0 - c)
