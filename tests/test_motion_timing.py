"""Rest-to-rest polyline timing (planning/timing.py) and path shortcutting."""

import numpy as np
import pytest
from conftest import random_configurations

from tiptop_warp.planning.motion import CollisionChecker
from tiptop_warp.planning.motion.problem import path_length
from tiptop_warp.planning.motion.shortcut import remove_redundant, smooth
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.planning.world import PlanningWorld


def distance_to_polyline(x, path):
    best = np.full(len(x), np.inf)
    for a, b in zip(path[:-1], path[1:]):
        d = b - a
        t = np.clip(((x - a) @ d) / (d @ d), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(a + t[:, None] * d - x, axis=1))
    return best


@pytest.mark.parametrize("speed_scale", [1.0, 0.3])
def test_polyline_timing_stays_on_the_line_and_in_the_limits(robot_cpu, speed_scale):
    lim = robot_cpu.joint_limits
    # segments where different joints limit velocity, acceleration and jerk (7-DoF phase synchronization fails
    # on the first: its samples left this line by 0.065 rad)
    d = np.array([0.801, 0.186, 1.257, 0.646, 0.993, 0.044, 1.546])
    start = 0.5 * (lim.lower + lim.upper) - 0.5 * d
    path = np.concatenate([[start, start + d], random_configurations(robot_cpu, 4, seed=8)])
    tr = time_parameterize(path, lim, speed_scale=speed_scale, dt=0.002)
    assert distance_to_polyline(tr.positions, path).max() < 1e-9
    np.testing.assert_allclose(tr.positions[[0, -1]], path[[0, -1]], atol=1e-12)
    v = np.diff(tr.positions, axis=0) / tr.dt
    a = np.diff(v, axis=0) / tr.dt
    j = np.diff(a, axis=0) / tr.dt
    s = speed_scale
    assert (np.abs(v) <= lim.velocity * s * (1 + 1e-6)).all()
    assert (np.abs(a) <= lim.acceleration * s**2 * (1 + 1e-3)).all()
    assert (np.abs(j) <= lim.jerk * s**3 * (1 + 1e-3)).all()
    # the limiting joint reaches its velocity limit on the long first segment (time-optimal on the line)
    assert np.abs(v).max(axis=0).max() / (lim.velocity * s).max() > 0.5
    # the sampled velocities are the derivative of the positions
    np.testing.assert_allclose(tr.velocities[1:-1], (tr.positions[2:] - tr.positions[:-2]) / (2 * tr.dt), atol=0.05)


def test_single_waypoint_and_duplicates(robot_cpu):
    q = np.asarray(robot_cpu.config.q_home)
    tr = time_parameterize(np.stack([q, q, q]), robot_cpu.joint_limits)
    assert len(tr.positions) == 1 and tr.duration == 0.0


def test_shortcut_straightens_a_detour_in_free_space(robot_cpu):
    checker = CollisionChecker(robot_cpu, PlanningWorld())
    q0 = np.asarray(robot_cpu.config.q_home)
    q1 = q0 + [0.8, 0.2, -0.3, 0.3, 0.2, -0.2, 0.5]
    rng = np.random.default_rng(0)
    detour = q0 + np.linspace(0, 1, 8)[:, None] * (q1 - q0) + np.concatenate(
        [[np.zeros(7)], rng.normal(0, 0.15, (6, 7)), [np.zeros(7)]])
    detour = np.clip(detour, robot_cpu.joint_limits.lower, robot_cpu.joint_limits.upper)
    assert checker.path_valid(detour)
    out = smooth(checker, detour, np.random.default_rng(1))
    np.testing.assert_array_equal(out[[0, -1]], detour[[0, -1]])
    assert path_length(out) <= path_length(detour) and len(out) == 2  # nothing in the way: the straight line
    assert len(remove_redundant(checker, detour)) == 2
