"""Ruckig time-parameterization: limits respected (checked on the samples by finite differences), endpoints
exact, rest-to-rest segments on the waypoint polyline, speed scale = exact time scaling; the vectorized
samplers equal the per-sample Trajectory.at_time reference."""

import numpy as np
import pytest
from ruckig import InputParameter, Result, Ruckig, Trajectory

from tiptop_warp.errors import InputError
from tiptop_warp.planning import timing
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


# --- the vectorized samplers against Ruckig's own at_time (sample_reference) -------------------------------

DTS = [0.001, 0.002, 0.0037, 0.01]  # 0.0037 s divides no segment duration


def random_path(limits, seed: int) -> np.ndarray:
    """5-20 waypoints: a random walk of 0.05-0.4 rad steps, sometimes with a repeated waypoint and a run of
    collinear ones (the drop_collinear cases), clipped to the position limits."""
    rng = np.random.default_rng(seed)
    m = int(rng.integers(5, 21))
    mid, half = 0.5 * (limits.lower + limits.upper), 0.5 * (limits.upper - limits.lower)
    steps = rng.normal(size=(m - 1, 7))
    steps *= rng.uniform(0.05, 0.4, (m - 1, 1)) / np.linalg.norm(steps, axis=1, keepdims=True)
    path = mid + rng.uniform(-0.6, 0.6, 7) * half + np.concatenate([np.zeros((1, 7)), np.cumsum(steps, axis=0)])
    if seed % 2:
        path = np.concatenate([path[:2], np.linspace(path[1], path[2], 6)[1:-1], path[2:3], path[2:]])
    return np.clip(path, limits.lower, limits.upper)


def assert_same_samples(a, b, atol=1e-9):
    assert a.positions.shape == b.positions.shape and a.dt == b.dt
    for name in ("positions", "velocities", "accelerations"):
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=0, atol=atol, err_msg=name)


@pytest.mark.parametrize("blend", [False, True])
@pytest.mark.parametrize("seed", range(6))
def test_vectorized_sampling_equals_at_time_reference(robot_cpu, blend, seed):
    lim = robot_cpu.joint_limits
    path = random_path(lim, seed)
    for dt, scale in zip(DTS, [1.0, 0.5, 1.0, 0.3]):
        fast = time_parameterize(path, lim, speed_scale=scale, dt=dt, blend=blend)
        ref = time_parameterize(path, lim, speed_scale=scale, dt=dt, blend=blend, reference=True)
        assert_same_samples(fast, ref)
        np.testing.assert_array_equal(fast.positions[-1], path[-1])
        assert not fast.velocities[-1].any() and not fast.accelerations[-1].any()


def test_uniform_random_waypoints_and_degenerate_paths(robot_cpu):
    lim = robot_cpu.joint_limits
    rng = np.random.default_rng(3)
    for path in [rng.uniform(lim.lower, lim.upper, (4, 7)), WAYPOINTS[:1], WAYPOINTS[[0, 0, 0]], WAYPOINTS[:2]]:
        for blend in (False, True):
            ref = time_parameterize(path, lim, dt=0.0037, blend=blend, reference=True)
            assert_same_samples(time_parameterize(path, lim, dt=0.0037, blend=blend), ref)


def test_batched_line_profiles_equal_one_dof_solves(robot_cpu):
    """One Ruckig call with a free DoF per segment gives each segment the profile its own one-DoF solve gives."""
    lim = robot_cpu.joint_limits
    path = drop_collinear(random_path(lim, 4))
    profiles, durations = timing.line_profiles(path, lim.velocity, lim.acceleration, lim.jerk)
    for k, (profile, duration) in enumerate(zip(profiles, durations)):
        single = timing.LineSegment(path[k], path[k + 1], lim.velocity, lim.acceleration, lim.jerk)
        assert duration == single.duration
        alone = single.traj.profiles[0][0]
        for field in ("t", "j", "p", "v", "a"):
            assert getattr(profile, field) == getattr(alone, field), field


def test_brake_pre_trajectories_are_sampled_like_at_time():
    """Segments starting above the velocity / acceleration limits begin with Ruckig's brake phases."""
    rng = np.random.default_rng(0)
    braking = 0
    for _ in range(20):
        dof = 3
        vmax, amax, jmax = rng.uniform(0.5, 2, dof), rng.uniform(2, 10, dof), rng.uniform(50, 500, dof)
        segments, p0, v0, a0 = [], rng.uniform(-1, 1, dof), rng.uniform(-2, 2, dof) * vmax, rng.uniform(-2, 2, dof) * amax
        for _ in range(2):
            inp = InputParameter(dof)
            inp.current_position, inp.current_velocity, inp.current_acceleration = p0, v0, a0
            inp.target_position, inp.target_velocity = rng.uniform(-1, 1, dof), rng.uniform(-0.5, 0.5, dof) * vmax
            inp.target_acceleration = np.zeros(dof)
            inp.max_velocity, inp.max_acceleration, inp.max_jerk = vmax, amax, jmax
            traj = Trajectory(dof)
            assert Ruckig(dof).calculate(inp, traj) in (Result.Working, Result.Finished)
            segments.append(traj)
            braking += sum(p.brake.duration > 0 for p in traj.profiles[0])
            p0, v0, a0 = np.array(inp.target_position), np.array(inp.target_velocity), np.zeros(dof)
        end = np.array(segments[-1].at_time(segments[-1].duration)[0])
        for dt in DTS:
            assert_same_samples(timing.sample_trajectories(segments, end, dt), timing.sample_reference(segments, end, dt))
    assert braking > 10


def test_drop_collinear_shortcut_equals_the_loop(robot_cpu):
    lim = robot_cpu.joint_limits
    for seed in range(20):
        path = random_path(lim, seed)
        np.testing.assert_array_equal(drop_collinear(path), timing.drop_collinear_loop(path))
    dense = np.linspace(WAYPOINTS[0], WAYPOINTS[1], 50)
    np.testing.assert_array_equal(drop_collinear(dense), timing.drop_collinear_loop(dense))


def test_pass_through_velocities_equal_the_per_waypoint_loop(robot_cpu):
    lim = robot_cpu.joint_limits
    path, vmax, amax = drop_collinear(random_path(lim, 5)), lim.velocity, lim.acceleration
    expected = np.zeros_like(path)
    for k in range(1, len(path) - 1):  # the original one-waypoint-at-a-time formulation
        d0, d1 = path[k] - path[k - 1], path[k + 1] - path[k]
        t0, t1 = np.max(np.abs(d0) / vmax), np.max(np.abs(d1) / vmax)
        speed = np.minimum(np.abs(d0) / max(t0, 1e-9), np.abs(d1) / max(t1, 1e-9))
        cap = np.minimum(np.sqrt(amax * np.minimum(np.abs(d0), np.abs(d1))), vmax)
        expected[k] = np.where(np.sign(d0) == np.sign(d1), np.sign(d1) * np.minimum(0.5 * speed, cap), 0.0)
    np.testing.assert_array_equal(timing.pass_through_velocities(path, vmax, amax), expected)
