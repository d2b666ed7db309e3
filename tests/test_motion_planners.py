"""Sampling planners through plan_motion on a few problems of benchmarks/motion_problems, every trajectory
checked independently: NumPy signed distances (and the robot model's own collision kernels) on a dense
resampling of the timed samples, joint / velocity / acceleration / jerk limits from finite differences of the
positions, and the requested start and goal."""

import os

import numpy as np
import pytest

from tiptop_warp.planning.motion import path_length, plan_motion
from tiptop_warp.planning.motion.reference import reference_clearance
from tiptop_warp.planning.moveit_yaml import load_motion_plan_request, load_planning_scene
from tiptop_warp.planning.world import SphereSet

PROBLEMS = os.path.join(os.path.dirname(__file__), "..", "benchmarks", "motion_problems")
SUBSET = ["table_pick/0001", "table_pick/0002", "shelf/0001", "cage/0001", "cage/0002"]


@pytest.fixture(scope="module")
def problems(robot_cpu):
    out = {}
    for name in SUBSET:
        family, k = name.split("/")
        world = load_planning_scene(os.path.join(PROBLEMS, family, f"scene{k}.yaml"))
        out[name] = (world, *load_motion_plan_request(os.path.join(PROBLEMS, family, f"request{k}.yaml"), robot_cpu))
    return out


def dense(positions: np.ndarray, sub: int = 4) -> np.ndarray:
    """Positions with `sub` - 1 extra points on each straight piece between consecutive samples."""
    t = np.arange(sub)[None, :, None] / sub
    inner = positions[:-1, None] + t * (positions[1:] - positions[:-1])[:, None]
    return np.concatenate([inner.reshape(-1, positions.shape[1]), positions[-1:]])


def assert_trajectory_ok(robot, world, result, q_start, q_goal, speed_scale=1.0):
    tr = result.trajectory
    p, dt, lim = tr.positions, tr.dt, robot.joint_limits
    np.testing.assert_allclose(p[0], q_start, atol=1e-9)
    np.testing.assert_allclose(p[-1], q_goal, atol=1e-9)
    np.testing.assert_allclose(tr.velocities[[0, -1]], 0.0, atol=1e-9)
    assert ((p >= lim.lower - 1e-9) & (p <= lim.upper + 1e-9)).all()
    v = np.diff(p, axis=0) / dt
    a = np.diff(v, axis=0) / dt
    j = np.diff(a, axis=0) / dt
    tol = 1 + 1e-3
    assert (np.abs(v) <= lim.velocity * speed_scale * tol).all(), np.abs(v / lim.velocity).max()
    assert (np.abs(a) <= lim.acceleration * speed_scale**2 * tol).all(), np.abs(a / lim.acceleration).max()
    assert (np.abs(j) <= lim.jerk * speed_scale**3 * tol).all(), np.abs(j / lim.jerk).max()
    q = dense(p)
    clearance = reference_clearance(robot, world, q, rigid_with_tcp=_rigid(robot))
    assert clearance.min() > 0.0, f"independent check: penetration {-1000 * clearance.min():.3f} mm"
    assert result.min_clearance == pytest.approx(clearance.min(), abs=3e-3)
    _, world_min = robot.world_collision(p, world.collision_world("cpu"))
    _, self_min = robot.self_collision(p)
    assert world_min.min() > 0.0 and self_min.min() > 0.0


def _rigid(robot):
    from tiptop_warp.planning.motion import CollisionChecker
    from tiptop_warp.planning.world import PlanningWorld

    return CollisionChecker(robot, PlanningWorld()).rigid_with_tcp


@pytest.mark.parametrize("name", SUBSET)
def test_rrtc_trajectories_are_valid(robot_cpu, problems, name):
    world, qs, qg = problems[name]
    res = plan_motion(robot_cpu, world, qs, qg, planner="rrtc", time_budget=10.0, seed=0)
    assert res.planner == "rrtc" and res.repairs == ()
    assert_trajectory_ok(robot_cpu, world, res, qs, qg)
    assert res.path_length >= np.linalg.norm(qg - qs) - 1e-9
    assert res.tcp_path_length > 0 and res.planning_time > 0 and res.timing_time > 0


@pytest.mark.parametrize("planner", ["rrtstar", "prm"])
@pytest.mark.parametrize("name", ["table_pick/0002", "cage/0001"])
def test_other_planners_trajectories_are_valid(robot_cpu, problems, planner, name):
    world, qs, qg = problems[name]
    res = plan_motion(robot_cpu, world, qs, qg, planner=planner, time_budget=10.0, seed=1,
                      options={"refine_iterations": 50} if planner == "rrtstar" else {})
    assert res.planner == planner
    assert_trajectory_ok(robot_cpu, world, res, qs, qg)


@pytest.mark.parametrize("planner", ["rrtc", "rrtstar", "prm"])
def test_same_seed_same_path(robot_cpu, problems, planner):
    world, qs, qg = problems["shelf/0001"]
    kw = dict(planner=planner, time_budget=10.0, options={"refine_iterations": 30} if planner == "rrtstar" else {})
    a = plan_motion(robot_cpu, world, qs, qg, seed=3, **kw)
    b = plan_motion(robot_cpu, world, qs, qg, seed=3, **kw)
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_array_equal(a.trajectory.positions, b.trajectory.positions)


def test_speed_scale_and_held_object(robot_cpu, problems):
    world, qs, qg = problems["cage/0002"]
    held = SphereSet("cube", [[0.0, 0.0, -0.005], [0.0, 0.02, -0.005]], [0.025, 0.02])  # between the fingers
    world = world.with_attached(held)
    res = plan_motion(robot_cpu, world, qs, qg, planner="rrtc", time_budget=10.0, speed_scale=0.5, dt=0.004)
    assert res.trajectory.dt == 0.004
    assert_trajectory_ok(robot_cpu, world, res, qs, qg, speed_scale=0.5)


def two_pass_rrt_connect(problem):
    """Reference: RRT-Connect with the direct edge, the extensions and the connect attempts towards the valid
    new nodes each checked in a pass of their own (rrt.rrt_connect checks them all in one pass)."""
    from tiptop_warp.planning.motion import rrt

    if rrt.direct_path(problem) is not None:
        return np.stack([problem.q_start, problem.q_goal])
    rng, trees, a = problem.rng(1), [rrt.Tree(problem.q_start), rrt.Tree(problem.q_goal)], 0
    while True:
        ta, tb = trees[a], trees[1 - a]
        q_rand = rrt.uniform_samples(problem.robot, rng, int(problem.options["batch"]))
        near = ta.nearest(q_rand)
        q_new = rrt.steer(ta.nodes[near], q_rand, rrt.RANGE)
        ok = problem.checker.edges_valid(ta.nodes[near], q_new)
        if ok.any():
            new_idx = ta.add(q_new[ok], near[ok])
            chains = rrt._chains(tb, q_new[ok], rrt.RANGE)
            good = [problem.checker.edges_valid(c.points[:-1], c.points[1:], groups=np.zeros(len(c.points) - 1)).sum()
                    for c in chains]
            hit = rrt._grow(tb, chains, np.array(good))
            if hit is not None:
                pa, pb = ta.path_to(int(new_idx[hit[0]])), tb.path_to(hit[1])
                return np.concatenate([pa, pb[::-1][1:]]) if a == 0 else np.concatenate([pb, pa[::-1][1:]])
        a = 1 - a


@pytest.mark.parametrize("batch", [4, 64])
def test_rrtc_one_pass_per_iteration_same_path_as_separate_passes(robot_cpu, problems, batch):
    import time

    from tiptop_warp.planning.motion import CollisionChecker, MotionProblem
    from tiptop_warp.planning.motion.rrt import rrt_connect

    for name in ["shelf/0001", "cage/0001", "cage/0002"]:
        world, qs, qg = problems[name]
        checker = CollisionChecker(robot_cpu, world, margin=0.002)
        for seed in range(2):
            problem = MotionProblem(robot_cpu, world, checker, qs, qg, time.perf_counter() + 30, seed, {"batch": batch})
            launches = checker.launches
            out = rrt_connect(problem)
            assert checker.launches - launches == max(1, out.stats["iterations"])
            np.testing.assert_array_equal(out.path, two_pass_rrt_connect(problem))


def test_smoothing_settings_by_device(robot_cpu, problems):
    import time

    from tiptop_warp.planning.motion import CollisionChecker, MotionProblem
    from tiptop_warp.planning.motion.rrt import rrt_connect
    from tiptop_warp.planning.motion.shortcut import SmoothSettings, smooth

    cpu, gpu = SmoothSettings.for_device("cpu"), SmoothSettings.for_device("cuda:0")
    assert gpu.batch > cpu.batch and gpu.rounds < cpu.rounds
    world, qs, qg = problems["cage/0001"]
    base = CollisionChecker(robot_cpu, world)
    checker = base.with_margin(0.002)
    raw = rrt_connect(MotionProblem(robot_cpu, world, checker, qs, qg, time.perf_counter() + 30, 0, {"batch": 4})).path
    for settings in (cpu, gpu):
        launches = checker.launches
        out = smooth(checker, raw, np.random.default_rng(0), settings=settings)
        assert checker.launches - launches <= settings.rounds  # one pass per round, bypasses included
        np.testing.assert_array_equal(out[[0, -1]], raw[[0, -1]])
        assert path_length(out) < path_length(raw) and base.path_valid(out)
        np.testing.assert_array_equal(out, smooth(checker, raw, np.random.default_rng(0), settings=settings))
