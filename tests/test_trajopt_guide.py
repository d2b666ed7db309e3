"""Trajopt's guided round (seeds around an RRT-Connect path) and its optimizer cache: guide waypoints checked
against the polyline geometry in NumPy, the cache against the robot's lifetime, and a published narrow-passage
problem that trajopt's own seeds do not solve, checked by the independent NumPy reference clearance."""

import gc
import os
import tarfile
import weakref

import numpy as np
import pytest
import warp as wp

wp.config.quiet = True

from test_motion_planners import _rigid, dense  # noqa: E402

from tiptop_warp.errors import InputError, NoPathError  # noqa: E402
from tiptop_warp.planning.motion import plan_motion  # noqa: E402
from tiptop_warp.planning.motion.reference import reference_clearance  # noqa: E402
from tiptop_warp.planning.motion.trajopt import TrajectoryOptimizer, TrajOptConfig  # noqa: E402
from tiptop_warp.planning.motion.trajopt.planner import optimizer_for  # noqa: E402
from tiptop_warp.planning.motion.trajopt.seeding import guide_seed_paths, guide_waypoints  # noqa: E402
from tiptop_warp.planning.moveit_yaml import load_motion_plan_request, load_planning_scene  # noqa: E402

MBM = os.path.join(os.path.dirname(__file__), "..", "benchmarks", "mbm", "problems.tar.bz2")


def distance_to_polyline(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Euclidean distance of each point [N, d] to the polyline [M, d] (closest point on every segment)."""
    a, b = poly[:-1], poly[1:]
    ab = b - a
    t = np.einsum("nmd,md->nm", points[:, None] - a[None], ab) / np.maximum((ab * ab).sum(1), 1e-300)
    closest = a[None] + np.clip(t, 0.0, 1.0)[..., None] * ab[None]
    return np.linalg.norm(points[:, None] - closest, axis=2).min(axis=1)


@pytest.mark.parametrize("M", [2, 3, 5, 12, 13, 30])
def test_guide_waypoints_trace_the_guide(M):
    rng = np.random.default_rng(M)
    T = 12
    for _ in range(20):
        guide = rng.uniform(-2.0, 2.0, (M, 7))
        if M > 2:
            guide[1] = guide[0] + 1e-4 * rng.normal(size=7)  # a very short first segment keeps an interval too
        w = guide_waypoints(guide, T)
        assert w.shape == (T, 7)
        np.testing.assert_array_equal(w[0], guide[0])
        np.testing.assert_allclose(w[-1], guide[-1], atol=1e-12)
        assert distance_to_polyline(w, guide).max() < 1e-9  # every waypoint on the guide
        if M <= T:  # every vertex is a waypoint, in order, so the waypoints' polyline is the guide's
            hits = [int(np.argmin(np.abs(w - v).max(axis=1))) for v in guide]
            assert all(np.abs(w[h] - v).max() < 1e-12 for h, v in zip(hits, guide))
            assert hits == sorted(hits) and len(set(hits)) == M
            mid = 0.5 * (w[:-1] + w[1:])
            assert distance_to_polyline(mid, guide).max() < 1e-9
        else:  # equal joint-space arc length between waypoints
            step = np.linalg.norm(np.diff(w, axis=0), axis=1)
            length = np.linalg.norm(np.diff(guide, axis=0), axis=1).sum()
            assert step.sum() <= length + 1e-9 and step.max() <= length / (T - 1) + 1e-9


def test_guide_seed_paths_are_pinned_and_within_limits(robot_cpu):
    lim = robot_cpu.joint_limits
    rng = np.random.default_rng(3)
    guide = rng.uniform(lim.lower, lim.upper, (4, robot_cpu.dof))
    c = TrajOptConfig()
    x = guide_seed_paths(robot_cpu, c, guide, np.random.default_rng(0))
    assert x.shape == (c.seeds, c.waypoints, robot_cpu.dof)
    np.testing.assert_allclose(x[0], guide_waypoints(guide, c.waypoints))
    np.testing.assert_allclose(x[:, 0], np.repeat(guide[:1], c.seeds, 0))
    np.testing.assert_allclose(x[:, -1], np.repeat(guide[-1:], c.seeds, 0))
    assert (x >= lim.lower - 1e-12).all() and (x <= lim.upper + 1e-12).all()
    assert len({x[k].tobytes() for k in range(c.seeds)}) == c.seeds  # distinct seeds


def test_optimize_guided_rejects_a_guide_that_misses_the_endpoints(robot_cpu):
    opt = TrajectoryOptimizer(robot_cpu, TrajOptConfig(seeds=2, waypoints=5))
    qs, qg = robot_cpu.config.q_home, robot_cpu.config.q_home + 0.1
    with pytest.raises(InputError, match="guide"):
        opt.optimize_guided(qs, qg, np.stack([qs, qs + 0.05]))
    with pytest.raises(InputError, match="guide"):
        opt.optimize_guided(qs, qg, np.full((3, 7), np.nan))


def test_optimizers_live_and_die_with_their_robot():
    from tiptop_warp.robot import load_robot

    a, b = load_robot("franka_panda", device="cpu"), load_robot("franka_panda", device="cpu")
    c = TrajOptConfig(seeds=2, waypoints=5)
    opt = optimizer_for(a, c)
    assert optimizer_for(a, c) is opt and opt.robot is a
    assert optimizer_for(b, c) is not opt and optimizer_for(b, c).robot is b
    assert optimizer_for(a, TrajOptConfig(seeds=3, waypoints=5)) is not opt
    gone = weakref.ref(a)
    del a, opt
    gc.collect()
    assert gone() is None  # no global table keeps the robot (or its buffers) alive


def _published(tmp_path, number: str) -> list[str]:
    """(scene, request) paths of table_under_pick_panda/NUMBER of the published MotionBenchMaker set."""
    names = [f"problems/table_under_pick_panda/{kind}{number}.yaml" for kind in ("scene", "request")]
    with tarfile.open(MBM) as tar:
        for name in names:
            tar.extract(name, tmp_path, filter="data")
    return [str(tmp_path / n) for n in names]


@pytest.fixture
def published_problem(tmp_path):
    """table_under_pick_panda/0092: a goal under the table, its retract chain backs out of the pocket."""
    return _published(tmp_path, "0092")


@pytest.fixture
def narrow_problem(tmp_path):
    """table_under_pick_panda/0005: a goal under the table that the optimizer's own seeds (no retries) do not
    reach with 12 or 4 waypoints on the 178-sphere model (0092 was such a goal on the 79-sphere model)."""
    return _published(tmp_path, "0005")


@pytest.mark.parametrize("waypoints", [12, 4])
def test_guided_round_solves_a_published_narrow_passage(narrow_problem, waypoints):
    """With 4 waypoints the guide has more vertices than the optimizer has waypoints: the guided round then
    runs on an optimizer with room for every vertex."""
    from tiptop_warp.robot import load_robot

    robot = load_robot("franka_panda", device="cpu")  # its own: the request sets the gripper opening
    world = load_planning_scene(narrow_problem[0])
    request = load_motion_plan_request(narrow_problem[1], robot)
    robot.set_gripper_opening(request.gripper_opening)
    qs, qg = request.q_start, request.q_goal
    with pytest.raises(NoPathError):  # the same rounds without the guide find no way
        plan_motion(robot, world, qs, qg, planner="trajopt", time_budget=30.0,
                    options={"guide": "off", "retries": 0, "waypoints": waypoints})
    res = plan_motion(robot, world, qs, qg, planner="trajopt", time_budget=30.0,
                      options={"guide_after": 0, "waypoints": waypoints})
    assert res.planner == "trajopt" and res.stats["guided"] and res.stats["guide_waypoints"] >= 3
    if waypoints == 4:
        assert res.stats["guide_waypoints"] > 4 and len(res.path) >= res.stats["guide_waypoints"]
    p, lim = res.trajectory.positions, robot.joint_limits
    np.testing.assert_allclose(p[[0, -1]], np.stack([qs, qg]), atol=1e-9)
    assert ((p >= lim.lower - 1e-9) & (p <= lim.upper + 1e-9)).all()
    clearance = reference_clearance(robot, world, dense(p), rigid_with_tcp=_rigid(robot))  # NumPy, independent
    assert clearance.min() > 0.0, f"independent check: penetration {-1000 * clearance.min():.3f} mm"


def test_root_chain_backs_out_of_the_goal_pocket(published_problem):
    """The goal's retract chain starts at the goal, goes out by valid edges, and is collision-free by the
    independent NumPy reference along its segments; its end has the TCP backed out by at least 8 cm."""
    from tiptop_warp.planning.motion import CollisionChecker
    from tiptop_warp.planning.motion.trajopt.planner import root_chain
    from tiptop_warp.robot import load_robot

    robot = load_robot("franka_panda", device="cpu")
    world = load_planning_scene(published_problem[0])
    request = load_motion_plan_request(published_problem[1], robot)
    robot.set_gripper_opening(request.gripper_opening)
    checker = CollisionChecker(robot, world, margin=0.0)
    chain = root_chain(checker, robot, request.q_goal)
    assert len(chain) >= 2 and (chain[0] == request.q_goal).all()
    assert checker.edges_valid(chain[:-1], chain[1:]).all()
    clearance = reference_clearance(robot, world, dense(chain, 50), rigid_with_tcp=_rigid(robot))
    assert clearance.min() > 0.0
    tcp = robot.tcp_pose(chain[[0, -1]])
    assert np.linalg.norm(tcp[1, :3, 3] - tcp[0, :3, 3]) >= 0.08 - 0.01  # IK to 1 cm
