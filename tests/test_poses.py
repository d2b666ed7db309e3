"""The pose module (kernels/poses.py) against closed forms: axis-angle quaternions, Rodrigues matrices, and the
near-pi rotations where a trace-based conversion loses precision."""

import numpy as np
import warp as wp

from tiptop_warp.kernels import poses


def _axis_angle(n: int, seed: int, angles=None):
    rng = np.random.default_rng(seed)
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    theta = rng.uniform(0.0, np.pi, n) if angles is None else np.asarray(angles, float)
    K = np.zeros((n, 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -axis[:, 2], axis[:, 1], -axis[:, 0]
    K -= np.swapaxes(K, 1, 2)
    s, c = np.sin(theta)[:, None, None], np.cos(theta)[:, None, None]
    R = np.eye(3) + s * K + (1 - c) * K @ K  # Rodrigues
    q = np.concatenate([axis * np.sin(theta / 2)[:, None], np.cos(theta / 2)[:, None]], axis=1)  # w >= 0
    return R, q


def test_quaternion_matrix_closed_forms():
    for angles in (None, np.full(64, np.pi - 1e-7), np.full(64, 1e-9)):
        R, q = _axis_angle(64, seed=1, angles=angles)
        np.testing.assert_allclose(poses.quat_to_matrix(q), R, atol=1e-12)
        got = poses.matrix_to_quat(R)
        # q and -q are one rotation; at w = 0 both signs satisfy w >= 0
        err = np.minimum(np.abs(got - q).max(1), np.abs(got + q).max(1))
        assert err.max() < 1e-6
        assert (got[:, 3] >= 0).all()
    np.testing.assert_allclose(poses.quat_to_matrix([0.0, 0.0, 0.0, 2.0]), np.eye(3))  # normalized


def test_pose7_matrix_and_warp_transform_round_trip():
    R, q = _axis_angle(16, seed=2)
    T = np.tile(np.eye(4), (16, 1, 1))
    T[:, :3, :3], T[:, :3, 3] = R, np.random.default_rng(3).normal(size=(16, 3))
    p7 = poses.matrix_to_pose7(T)
    np.testing.assert_allclose(poses.pose7_to_matrix(p7), T, atol=1e-12)
    tf = poses.matrix_to_transform(T[5])
    np.testing.assert_allclose(wp.transform_get_translation(tf), T[5, :3, 3], atol=1e-6)
    # Warp rotates a point by the transform the same way the matrix does
    p = np.array([0.3, -0.2, 0.7])
    np.testing.assert_allclose(wp.transform_point(tf, wp.vec3(*p)), T[5, :3, :3] @ p + T[5, :3, 3], atol=1e-6)
    np.testing.assert_allclose(poses.transforms_to_matrices(np.array(tf, np.float64)), T[5], atol=1e-6)
