"""The one place poses change form: 4x4 homogeneous matrices, 7-vectors (x, y, z, qx, qy, qz, qw) and
`wp.transform` (Warp's layout is the same 7-vector: position, then the quaternion xyzw).

Host-side NumPy (float64), batched over any leading shape. Quaternions are xyzw and unit; a rotation matrix goes
to the quaternion with w >= 0 by Shepperd's method (the largest of w, x, y, z is found first, so no branch
divides by a small number: S. W. Shepperd, "Quaternion from rotation matrix", J. Guidance and Control 1(3),
1978). Used by the kinematics and IK launch helpers beside it, the planning world and the MoveIt loaders.
"""

from __future__ import annotations

import numpy as np
import warp as wp


def quat_to_matrix(quat_xyzw: np.ndarray) -> np.ndarray:
    """Rotation matrices of quaternions xyzw (normalized here), shape [..., 4] -> [..., 3, 3]."""
    q = np.asarray(quat_xyzw, np.float64)
    x, y, z, w = np.moveaxis(q / np.linalg.norm(q, axis=-1, keepdims=True), -1, 0)
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0], R[..., 0, 1], R[..., 0, 2] = 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)
    R[..., 1, 0], R[..., 1, 1], R[..., 1, 2] = 2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)
    R[..., 2, 0], R[..., 2, 1], R[..., 2, 2] = 2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)
    return R


def matrix_to_quat(R: np.ndarray) -> np.ndarray:
    """Unit quaternions xyzw (w >= 0) of rotation matrices, shape [..., 3, 3] -> [..., 4] (Shepperd)."""
    R = np.asarray(R, np.float64)
    tr = R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2]
    # 4 q_i^2 for i = w, x, y, z: the largest is the safe one to divide by
    four_sq = np.stack([1 + tr, 1 + 2 * R[..., 0, 0] - tr, 1 + 2 * R[..., 1, 1] - tr, 1 + 2 * R[..., 2, 2] - tr], -1)
    k = np.argmax(four_sq, axis=-1)
    s = 2.0 * np.sqrt(np.maximum(np.take_along_axis(four_sq, k[..., None], -1)[..., 0], 1e-30))  # 4 |q_k|
    d21, d02, d10 = R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]
    s21, s02, s10 = R[..., 2, 1] + R[..., 1, 2], R[..., 0, 2] + R[..., 2, 0], R[..., 1, 0] + R[..., 0, 1]
    candidates = np.stack([
        np.stack([d21, d02, d10, 0.25 * s * s], -1),     # k = 0: w largest
        np.stack([0.25 * s * s, s10, s02, d21], -1),     # k = 1: x largest
        np.stack([s10, 0.25 * s * s, s21, d02], -1),     # k = 2: y largest
        np.stack([s02, s21, 0.25 * s * s, d10], -1),     # k = 3: z largest
    ], -2) / s[..., None, None]
    q = np.take_along_axis(candidates, k[..., None, None], -2)[..., 0, :]
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., 3:4] < 0.0, -q, q)


def matrix_to_pose7(T: np.ndarray) -> np.ndarray:
    """4x4 poses -> (x, y, z, qx, qy, qz, qw), shape [..., 4, 4] -> [..., 7]."""
    T = np.asarray(T, np.float64)
    return np.concatenate([T[..., :3, 3], matrix_to_quat(T[..., :3, :3])], axis=-1)


def pose7_to_matrix(pose7: np.ndarray) -> np.ndarray:
    """(x, y, z, qx, qy, qz, qw) -> 4x4 poses (the quaternion normalized), shape [..., 7] -> [..., 4, 4]."""
    p = np.asarray(pose7, np.float64)
    T = np.zeros(p.shape[:-1] + (4, 4))
    T[..., :3, :3] = quat_to_matrix(p[..., 3:7])
    T[..., :3, 3] = p[..., :3]
    T[..., 3, 3] = 1.0
    return T


def matrix_to_transform(T: np.ndarray) -> wp.transform:
    """One 4x4 homogeneous matrix as a `wp.transform` (position, quaternion xyzw)."""
    return wp.transform(*matrix_to_pose7(T).tolist())


def transforms_to_matrices(tf: np.ndarray) -> np.ndarray:
    """Warp transforms as an array [..., 7] (position, quaternion xyzw) -> 4x4 matrices [..., 4, 4], in the
    input's float dtype."""
    tf = np.asarray(tf)
    return pose7_to_matrix(tf).astype(tf.dtype if np.issubdtype(tf.dtype, np.floating) else np.float64)
