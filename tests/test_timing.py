"""Ruckig time-parameterization: limits respected (checked on the samples by finite differences), endpoints
exact, rest-to-rest segments on the waypoint polyline, speed scale = exact time scaling."""

import numpy as np
import pytest

from tiptop_warp.errors import InputError
from tiptop_warp.planning.timing import drop_collinear, time_parameterize

WAYPOINTS = np.array([[0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785], [0.3, 0.1, -0.2, -1.8, 0.1, 1.9, 0.5],
                      [0.6, 0.3, -0.1, -1.5, 0.0, 1.8, 0.9], [0.2, 0.0, 0.3, -2.0, -0.2, 2.1, 0.6]])


def distance_to_polyline(x: np.ndarray, path: np.ndarray) -> np.ndarray:
    best = np.full(len(x), np.inf)
    for a, b in zip(path[:-1], path[1:]):
        d = b - a
        t = np.clip((x - a) @ d / (d @ d), 0, 1)
        best = np.minimum(best, np.linalg.norm(a + t[:, None] * d - x, axis=1))
    return best


@pytest.mark.parametrize("blend", [False, True])
@pytest.mark.parametrize("scale", [0.5, 1.0])
def test_limits_and_endpoints(robot_cpu, blend, scale):
    lim = robot_cpu.joint_limits
    traj = time_parameterize(WAYPOINTS, lim, speed_scale=scale, dt=0.001, blend=blend)
    np.testing.assert_allclose(traj.positions[0], WAYPOINTS[0], atol=1e-12)
    np.testing.assert_allclose(traj.positions[-1], WAYPOINTS[-1], atol=1e-9)
    assert np.abs(traj.velocities[[0, -1]]).max() < 1e-9
    tol = 1.0 + 1e-3
    assert (np.abs(traj.velocities) <= lim.velocity * scale * tol).all()
    assert (np.abs(traj.accelerations) <= lim.acceleration * scale**2 * tol).all()
    # the samples are self-consistent: differentiated positions give the reported velocities
    fd_vel = np.diff(traj.positions, axis=0) / traj.dt
    np.testing.assert_allclose(fd_vel, 0.5 * (traj.velocities[1:] + traj.velocities[:-1]), atol=2e-3)
    jerk = np.diff(traj.accelerations, axis=0) / traj.dt
    assert (np.abs(jerk) <= lim.jerk * scale**3 * tol + 1e-6).all()
    assert robot_cpu.within_limits(traj.positions).all()
    on_path = distance_to_polyline(traj.positions, WAYPOINTS)
    if blend:
        assert traj.duration < time_parameterize(WAYPOINTS, lim, speed_scale=scale).duration
    else:
        assert on_path.max() < 1e-6, "rest-to-rest segments must stay on the polyline"


def test_speed_scale_is_time_scaling(robot_cpu):
    full = time_parameterize(WAYPOINTS, robot_cpu.joint_limits, speed_scale=1.0)
    half = time_parameterize(WAYPOINTS, robot_cpu.joint_limits, speed_scale=0.5)
    assert half.duration == pytest.approx(2 * full.duration, rel=1e-2)


def test_dense_straight_path_does_not_stop_at_every_sample(robot_cpu):
    dense = np.linspace(WAYPOINTS[0], WAYPOINTS[1], 50)
    assert len(drop_collinear(dense)) == 2
    a = time_parameterize(dense, robot_cpu.joint_limits)
    b = time_parameterize(WAYPOINTS[:2], robot_cpu.joint_limits)
    assert a.duration == pytest.approx(b.duration, abs=1e-9)


def test_single_waypoint_and_bad_input(robot_cpu):
    lim = robot_cpu.joint_limits
    still = time_parameterize(WAYPOINTS[:1], lim)
    assert still.positions.shape == (1, 7) or still.duration == 0.0
    with pytest.raises(InputError, match="shape"):
        time_parameterize(np.zeros((3, 6)), lim)
    with pytest.raises(InputError, match="NaN"):
        time_parameterize(np.full((2, 7), np.nan), lim)
    with pytest.raises(InputError, match="joint 4"):
        time_parameterize(np.zeros((2, 7)), lim)  # joint 4 upper limit is -0.0698
    with pytest.raises(InputError, match="speed_scale"):
        time_parameterize(WAYPOINTS, lim, speed_scale=1.5)
