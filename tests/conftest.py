"""Shared fixtures. Every kernel test runs on each available Warp device (Newton's pattern): "cpu" always,
"cuda" where a GPU is present, with the same assertions."""

import numpy as np
import pytest
import warp as wp

wp.config.log_level = wp.LOG_WARNING
DEVICES = ["cpu"] + (["cuda"] if wp.is_cuda_available() else [])


def pytest_sessionstart(session):
    """Compile every kernel module once up front (cached on disk), not test by test."""
    from tiptop_warp.kernels.warmup import compile_all

    for device in DEVICES:
        compile_all(device)


@pytest.fixture(scope="session", params=DEVICES)
def robot(request):
    """The Franka planning model on each device, built once per session."""
    from tiptop_warp.robot import load_robot

    return load_robot("franka_panda", device=request.param)


@pytest.fixture(scope="session")
def robot_cpu():
    from tiptop_warp.robot import load_robot

    return load_robot("franka_panda", device="cpu")


def random_configurations(robot, n: int, seed: int) -> np.ndarray:
    """Uniform joint configurations inside the position limits, shape [n, dof]."""
    rng = np.random.default_rng(seed)
    return rng.uniform(robot.joint_limits.lower, robot.joint_limits.upper, size=(n, robot.dof))


def rotation_angle(Ra: np.ndarray, Rb: np.ndarray) -> np.ndarray:
    """Angle [rad] of Ra^T Rb, accurate near zero (atan2 of the skew and symmetric parts)."""
    R = np.swapaxes(Ra, -1, -2) @ Rb
    skew = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], -1)
    return np.arctan2(0.5 * np.linalg.norm(skew, axis=-1), 0.5 * (np.trace(R, axis1=-2, axis2=-1) - 1.0))
