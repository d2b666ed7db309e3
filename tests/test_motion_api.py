"""plan_motion's failures and repairs, the planner registry, and approach_retreat."""

import pickle
import re
import time

import numpy as np
import pytest

from tiptop_warp.errors import (
    GoalInCollisionError,
    InputError,
    JointLimitError,
    MotionPlanningError,
    NoPathError,
    PlannerUnavailableError,
    PlanningTimeoutError,
    StartInCollisionError,
)
from tiptop_warp.planning.motion import (
    CollisionChecker,
    PlannerOutput,
    approach_retreat,
    plan_motion,
    register_planner,
    registry,
)
from tiptop_warp.planning.motion.api import EXACT_BELOW
from tiptop_warp.planning.motion.reference import reference_clearance
from tiptop_warp.planning.world import Box, PlanningWorld, Sphere

TOP_DOWN = np.diag([1.0, -1.0, -1.0])


def box(name, lo, hi):
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    T = np.eye(4)
    T[:3, 3] = (lo + hi) / 2
    return Box(name, T, hi - lo)


TABLE = box("table", [0.2, -1.0, -0.1], [1.2, 1.0, 0.0])
# Two tall half-walls in the plane y = 0 in front of and behind the base, and a wall above the shoulder between
# them: the elbow, 0.316 m from the shoulder, can cross y = 0 nowhere, so the arm cannot swing from +y to -y.
WALLED = PlanningWorld((box("floor", [-1.5, -1.5, -0.2], [1.5, 1.5, -0.1]),
                        box("wall_front", [0.2, -0.01, -0.2], [1.5, 0.01, 1.8]),
                        box("wall_back", [-1.5, -0.01, -0.2], [-0.2, 0.01, 1.8]),
                        box("wall_top", [-0.2, -0.01, 0.5], [0.2, 0.01, 1.8])))
Q_LEFT = np.array([1.57, 0.6, 0.0, -1.8, 0.0, 2.4, 0.785])
Q_RIGHT = Q_LEFT * [-1, 1, 1, 1, 1, 1, 1]


def top_down_q(robot, p):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = TOP_DOWN, p
    res = robot.ik(T, num_seeds=16, q_init=np.asarray(robot.config.q_home))
    assert res.success[0]
    return res.q[0]


@pytest.fixture(scope="module")
def pair(robot_cpu):
    return top_down_q(robot_cpu, [0.5, 0.3, 0.25]), top_down_q(robot_cpu, [0.5, -0.3, 0.25])


# ---------------------------------------------------------------------------- endpoint errors
@pytest.mark.parametrize("which", ["start", "goal"])
def test_endpoint_inside_obstacle(robot_cpu, pair, which):
    qs, qg = pair
    q = qs if which == "start" else qg
    tcp = robot_cpu.tcp_pose(q)[0, :3, 3]
    world = PlanningWorld((TABLE, box("blocker", tcp - 0.06, tcp + 0.06)))
    error = StartInCollisionError if which == "start" else GoalInCollisionError
    t0 = time.perf_counter()
    with pytest.raises(error, match=rf"{which} configuration is in collision by \d+\.\d mm \(world:blocker by"):
        plan_motion(robot_cpu, world, qs, qg, planner="rrtc", time_budget=5.0)
    assert time.perf_counter() - t0 < 1.0


def test_goal_outside_joint_limits(robot_cpu, pair):
    qs, qg = pair
    qg = qg.copy()
    qg[3] = robot_cpu.joint_limits.upper[3] + 0.05
    with pytest.raises(JointLimitError, match="goal configuration is outside the joint limits: panda_joint4"):
        plan_motion(robot_cpu, PlanningWorld((TABLE,)), qs, qg)


@pytest.mark.parametrize("planner", ["rrtc", "rrtstar", "prm"])
def test_walled_off_goal_times_out_within_budget(robot_cpu, planner):
    checker = CollisionChecker(robot_cpu, WALLED)
    assert checker.valid(np.stack([Q_LEFT, Q_RIGHT])).all()
    budget = 1.0
    t0 = time.perf_counter()
    with pytest.raises(PlanningTimeoutError, match=f"{planner}: time budget ran out"):
        plan_motion(robot_cpu, WALLED, Q_LEFT, Q_RIGHT, planner=planner, time_budget=budget, checker=checker)
    assert time.perf_counter() - t0 < budget + 0.5


@pytest.mark.parametrize("budget", [0.3, 3.0])
def test_walled_off_goal_trajopt_fails_named_within_budget(robot_cpu, budget):
    """trajopt stops starting blocks and retry rounds at the deadline: a short budget ends in
    PlanningTimeoutError, a long one in NoPathError once every retry round failed; neither overruns."""
    checker = CollisionChecker(robot_cpu, WALLED)
    t0 = time.perf_counter()
    with pytest.raises((PlanningTimeoutError, NoPathError), match="trajopt") as err:
        plan_motion(robot_cpu, WALLED, Q_LEFT, Q_RIGHT, planner="trajopt", time_budget=budget, checker=checker)
    elapsed = time.perf_counter() - t0
    assert elapsed < budget + 0.5
    if err.type is PlanningTimeoutError:  # only once the deadline has really passed
        assert elapsed >= budget


def test_slightly_penetrating_start_is_repaired(robot_cpu, pair):
    qs, qg = pair
    spheres = robot_cpu.spheres(qs)[0]
    hand = [i for i, l in enumerate(robot_cpu.sphere_link_index) if robot_cpu.link_names[l] == "panda_hand"]
    s = max(hand, key=lambda i: spheres[i, 1])  # the hand sphere farthest towards +y, away from the arm
    depth, radius = 0.004, 0.03
    bump = Sphere("bump", spheres[s, :3] + [0.0, spheres[s, 3] + radius - depth, 0.0], radius)
    world = PlanningWorld((TABLE, bump))
    c0 = reference_clearance(robot_cpu, world, qs)[0]
    assert -0.01 < c0 < 0
    res = plan_motion(robot_cpu, world, qs, qg, planner="rrtc", time_budget=5.0)
    (rep,) = res.repairs
    assert rep.which == "start" and rep.penetration == pytest.approx(-c0, abs=1e-4) and "bump" in rep.detail
    assert rep.clearance > 0 and np.abs(rep.q_repaired - qs).max() < 0.1
    p = res.trajectory.positions
    np.testing.assert_allclose(p[0], qs, atol=1e-12)  # the trajectory starts where the robot is
    np.testing.assert_allclose(p[-1], qg, atol=1e-12)
    c = reference_clearance(robot_cpu, world, p)
    free = int(np.argmax(np.all(np.abs(p - rep.q_repaired) < 1e-12, axis=1)))  # end of the escape segment
    assert c[free:].min() > 0 and c[0] < 0


# ---------------------------------------------------------------------------- registry
def test_unknown_planner(robot_cpu, pair):
    with pytest.raises(PlannerUnavailableError, match="unknown planner 'magic'"):
        plan_motion(robot_cpu, PlanningWorld((TABLE,)), *pair, planner="magic")


def test_auto_order_depends_on_the_device(robot_cpu, pair):
    assert registry.auto_order("cuda:0") == registry.auto_order("cuda") == ("trajopt", "rrtc")
    assert registry.auto_order("cpu") == ("rrtc", "trajopt")  # trajopt is the slow one on the CPU
    world = PlanningWorld((TABLE, box("post", [0.45, -0.05, 0.0], [0.55, 0.05, 0.6])))
    res = plan_motion(robot_cpu, world, *pair, planner="auto", time_budget=5.0)
    assert res.planner == "rrtc" and [a.planner for a in res.attempts] == ["rrtc"]


def test_custom_planners_and_auto_fallback(robot_cpu, pair, monkeypatch):
    # trajopt as if never imported (other tests may have loaded it), and its module missing
    monkeypatch.setattr(registry, "_PLANNERS", {k: v for k, v in registry._PLANNERS.items() if k != "trajopt"})
    monkeypatch.setattr(registry, "_LAZY", {"trajopt": ("tiptop_warp.planning.motion.no_such_module", "plan")})
    monkeypatch.setattr(registry, "AUTO_ORDER_CPU", registry.AUTO_ORDER)  # trajopt first, as on a GPU
    qs, qg = pair
    world = PlanningWorld((TABLE, box("post", [0.45, -0.05, 0.0], [0.55, 0.05, 0.6])))
    with pytest.raises(PlannerUnavailableError, match="'trajopt' is not available: importing"):
        plan_motion(robot_cpu, world, qs, qg, planner="trajopt")
    res = plan_motion(robot_cpu, world, qs, qg, planner="auto", time_budget=5.0)
    assert res.planner == "rrtc" and [a.planner for a in res.attempts] == ["trajopt", "rrtc"]
    assert not res.attempts[0].ok and res.attempts[1].ok

    def straight(problem):  # through the post: must be rejected by validation
        return PlannerOutput(np.stack([problem.q_start, problem.q_goal]))

    register_planner("straight", straight)
    with pytest.raises(MotionPlanningError, match="straight: the returned path failed validation"):
        plan_motion(robot_cpu, world, qs, qg, planner="straight")
    register_planner("trajopt", straight)  # a failing first choice in "auto"
    res = plan_motion(robot_cpu, world, qs, qg, planner="auto", time_budget=5.0)
    assert res.planner == "rrtc" and "failed validation" in res.attempts[0].message
    with pytest.raises(ValueError, match="already registered"):
        register_planner("rrtc", straight)


# ---------------------------------------------------------------------------- passes and figures
def test_plan_motion_device_passes_and_figures(robot_cpu, pair, monkeypatch):
    from tiptop_warp.planning.motion.shortcut import SmoothSettings

    world = PlanningWorld((TABLE, box("post", [0.45, -0.05, 0.0], [0.55, 0.05, 0.6])))
    checker = CollisionChecker(robot_cpu, world)
    res = plan_motion(robot_cpu, world, *pair, planner="rrtc", checker=checker)
    s = res.stats
    assert s["transfers"] == 2 * s["launches"]  # every pass: one upload, one download
    # endpoints, one pass per rrtc iteration, the planner's path, shortcut rounds, the path (samples lie on it)
    assert s["launches"] <= 1 + max(1, s["iterations"]) + 1 + SmoothSettings.for_device("cpu").rounds + 1
    p = res.trajectory.positions
    tcp = robot_cpu.tcp_pose(p)[:, :3, 3]  # the kernel FK at every timed sample (chords of a few mrad); the result's
    # length is the host's, along the path's segments (polyline_tcp_length: the motion is rest-to-rest)
    assert res.tcp_path_length == pytest.approx(np.linalg.norm(np.diff(tcp, axis=0), axis=1).sum(), abs=1e-4)
    final = checker.check_paths([res.path, p], exact=True)
    # the samples lie on the checked path, between its validation samples: the path's reported clearance is the
    # minimum over those, so a timed sample between two of them may come closer by a curvature error (7.6 um for
    # one goal of the IK of 2026-12-16), far below the validation step
    assert final.valid.all() and res.min_clearance == pytest.approx(final.clearance.min(), abs=1e-4)

    monkeypatch.setattr(registry, "_PLANNERS", dict(registry._PLANNERS))
    register_planner("direct", lambda problem: PlannerOutput(np.stack([problem.q_start, problem.q_goal]),
                                                             smooth=False))
    free = PlanningWorld((TABLE,))
    checker = CollisionChecker(robot_cpu, free)
    res = plan_motion(robot_cpu, free, *pair, planner="direct", checker=checker)
    assert res.stats["launches"] == 2  # endpoints, the path (exact: it is final); the rest-to-rest samples lie on it
    final = checker.check_paths([res.path, res.trajectory.positions], exact=True, exact_below=EXACT_BELOW)
    # (float32, as above; exact below margin + EXACT_BELOW, reported as that above: the TCP stays 11.6 cm clear)
    assert res.min_clearance == pytest.approx(final.clearance.min(), abs=1e-6)


def test_certified_paths_are_not_checked_again_unless_dense(robot_cpu, pair, monkeypatch):
    """The kernel rrtc certifies its path: with validate "certified" plan_motion checks only the endpoints,
    and the deferred min_clearance equals the exact check of the path that "dense" runs (the same path and
    trajectory either way), and the certified path passes that dense check. A user planner that claims a
    certification it does not have is caught by "dense"."""
    world = PlanningWorld((TABLE, box("post", [0.45, -0.05, 0.0], [0.55, 0.05, 0.6])))
    runs = {}
    for mode in ("certified", "dense"):
        checker = CollisionChecker(robot_cpu, world)
        runs[mode] = (plan_motion(robot_cpu, world, *pair, planner="rrtc", checker=checker, validate=mode), checker)
    (cert, c_checker), (dense, _) = runs["certified"], runs["dense"]
    np.testing.assert_array_equal(cert.path, dense.path)
    np.testing.assert_array_equal(cert.trajectory.positions, dense.trajectory.positions)
    assert cert.stats["launches"] == 1 and dense.stats["launches"] == 2  # endpoints; endpoints and the path
    assert callable(cert.clearance) and not callable(dense.clearance)
    restored = pickle.loads(pickle.dumps(cert))  # pickling computes the clearance (the check is not picklable)
    assert not callable(cert.clearance) and restored.min_clearance == cert.min_clearance  # computed once, kept
    check = c_checker.check_paths([cert.path], exact=True)
    assert check.valid[0] and cert.min_clearance == pytest.approx(dense.min_clearance, abs=1e-9)
    assert cert.min_clearance == pytest.approx(float(check.clearance[0]), abs=1e-6)


    monkeypatch.setattr(registry, "_PLANNERS", dict(registry._PLANNERS))
    register_planner("liar", lambda problem: PlannerOutput(np.stack([problem.q_start, problem.q_goal]),
                                                           smooth=False, certified=True))  # through the post
    with pytest.raises(MotionPlanningError, match="liar: the returned path failed validation"):
        plan_motion(robot_cpu, world, *pair, planner="liar", validate="dense")


def test_a_deferred_clearance_is_the_one_at_the_planned_gripper_opening(robot_cpu, pair):
    """A small cube between the fingertips: far from the open fingers, inside the closed ones. The deferred
    clearance of a path planned with the gripper open is the open gripper's even when it is read after the
    gripper closed, and the robot's opening is left as it was."""
    from tiptop_warp.planning.motion.api import _DeferredClearance

    qs = pair[0]
    tip = robot_cpu.tcp_pose(qs)[0, :3, 3]
    world = PlanningWorld((box("cube", tip - 0.005, tip + 0.005),))
    checker = CollisionChecker(robot_cpu, world)
    path = np.stack([qs, qs + np.array([0, 0, 0, 0, 0, 0, 0.3])])  # a turn of the wrist about the cube
    opening = robot_cpu.gripper_opening
    try:
        robot_cpu.set_gripper_opening(0.08)
        deferred, open_value = _DeferredClearance(checker, path, 0.08), checker.path_clearance(path)
        robot_cpu.set_gripper_opening(0.0)
        closed_value = checker.path_clearance(path)
        assert open_value > 0.01 and closed_value < 0.0
        assert deferred() == pytest.approx(open_value, abs=1e-9) and robot_cpu.gripper_opening == 0.0
    finally:
        robot_cpu.set_gripper_opening(opening)


# ---------------------------------------------------------------------------- approach / retreat
def _line_check(robot, res, q, axis, distance, tol=0.0021):
    T0 = robot.tcp_pose(q)[0]
    T = robot.tcp_pose(res.trajectory.positions)
    d = T[:, :3, 3] - T0[:3, 3]
    along = d @ axis
    assert np.linalg.norm(d - along[:, None] * axis, axis=1).max() <= tol
    assert along[-1] == pytest.approx(distance, abs=1e-3) and along.min() >= min(0.0, distance) - 1e-3
    cos = (np.trace(np.swapaxes(T[:, :3, :3], 1, 2) @ T0[:3, :3], axis1=1, axis2=2) - 1) / 2
    assert np.arccos(np.clip(cos, -1, 1)).max() < 0.01


def test_approach_retreat_straight_lines(robot_cpu):
    world = PlanningWorld((TABLE,))
    q = top_down_q(robot_cpu, [0.5, 0.1, 0.15])
    down = robot_cpu.tcp_pose(q)[0, :3, 2]
    res = approach_retreat(robot_cpu, world, q, 0.08)  # along the gripper axis (down, towards the table)
    assert res.planner == "cartesian" and len(res.path) < res.stats["ik_points"]
    np.testing.assert_allclose(res.trajectory.positions[0], q, atol=1e-12)
    _line_check(robot_cpu, res, q, down, 0.08)
    assert res.tcp_path_length == pytest.approx(0.08, abs=2e-3)
    up = approach_retreat(robot_cpu, world, q, 0.1, "world_z")
    _line_check(robot_cpu, up, q, np.array([0.0, 0.0, 1.0]), 0.1)
    # an approach that ends at q, coming from 8 cm back along the gripper axis
    app = approach_retreat(robot_cpu, world, q, 0.08, "-tcp_z", towards_q=True)
    np.testing.assert_allclose(app.trajectory.positions[-1], q, atol=1e-12)
    _line_check(robot_cpu, app.reversed(), q, -down, 0.08)
    np.testing.assert_allclose(app.reversed().trajectory.velocities, -app.trajectory.velocities[::-1])
    assert reference_clearance(robot_cpu, world, res.trajectory.positions).min() > 0


def test_approach_falls_back_to_chained_ik(robot_cpu, monkeypatch):
    """When the batched line IK is not usable (here: reported failed), the points are solved one by one with
    q_init chaining and the segment is as straight."""
    world = PlanningWorld((TABLE,))
    q = top_down_q(robot_cpu, [0.5, 0.1, 0.15])
    down = robot_cpu.tcp_pose(q)[0, :3, 2]
    real_ik, calls = robot_cpu.ik, []

    def ik(targets, **kw):
        res = real_ik(targets, **kw)
        calls.append(np.asarray(targets).reshape(-1, 4, 4).shape[0])
        if calls[-1] > 1:
            res = res._replace(success=np.zeros_like(res.success))  # IKResult is a NamedTuple
        return res
    monkeypatch.setattr(robot_cpu, "ik", ik)
    res = approach_retreat(robot_cpu, world, q, 0.08)
    assert calls[0] == res.stats["ik_points"] - 1 and set(calls[1:]) == {1}  # one batch, then one by one
    _line_check(robot_cpu, res, q, down, 0.08)


def test_approach_blocked_names_the_obstacle(robot_cpu):
    q = top_down_q(robot_cpu, [0.5, 0.1, 0.2])
    tcp = robot_cpu.tcp_pose(q)[0, :3, 3]
    world = PlanningWorld((TABLE, box("brick", tcp + [-0.05, -0.05, -0.12], tcp + [0.05, 0.05, -0.06])))
    with pytest.raises(NoPathError, match="straight line is in collision .*world:brick"):
        approach_retreat(robot_cpu, world, q, 0.1)
    with pytest.raises(StartInCollisionError):
        approach_retreat(robot_cpu, PlanningWorld((box("cage", tcp - 0.05, tcp + 0.05),)), q, 0.05)


def test_planner_options_are_checked(robot_cpu, pair):
    """A misspelt option is an error naming it and the planner's options, not silently ignored; 'auto'
    accepts the options of any planner it tries."""
    world = PlanningWorld((TABLE,))
    with pytest.raises(InputError, match="planner 'rrtc' has no option 'rnage'; its options: certify, lanes, local"):
        plan_motion(robot_cpu, world, *pair, planner="rrtc", options={"rnage": 0.3})
    with pytest.raises(InputError, match="planner 'prm' has no option 'k_max'"):
        plan_motion(robot_cpu, world, *pair, planner="prm", options={"k_max": 3})
    with pytest.raises(InputError, match="no planner that 'auto' tries .* has option 'bogus'"):
        plan_motion(robot_cpu, world, *pair, planner="auto", options={"bogus": 1})
    res = plan_motion(robot_cpu, world, *pair, planner="auto", options={"range": 0.4, "iterations": 10})
    assert res.trajectory.positions.shape[1] == robot_cpu.dof
    assert {"iterations", "seeds", "sampling"} <= registry.get_planner("trajopt").options


# ---------------------------------------------------------------------------- settings (MotionOptions)
@pytest.mark.parametrize("kwargs,words", [
    ({"margin": -0.05}, "margin must be a number >= 0 and <= 0.5 m, got -0.05"),
    ({"margin": float("nan")}, "margin"),
    ({"seed": -1}, "seed must be an integer >= 0"),
    ({"seed": 1.5}, "seed must be an integer"),
    ({"seed": True}, "seed must be an integer"),
    ({"time_budget": 0}, "time_budget must be a number > 0 and <= 3600 s"),
    ({"time_budget": -1.0}, "time_budget"),
    ({"time_budget": float("nan")}, "time_budget"),
    ({"time_budget": float("inf")}, "time_budget"),
    ({"time_budget": "5"}, "time_budget"),
    ({"speed_scale": 0.0}, "speed_scale"),
    ({"speed_scale": 1.5}, "speed_scale"),
    ({"dt": 0.0}, "dt"),
    ({"dt": 1e-9}, "dt"),
    ({"repair_threshold": -0.01}, "repair_threshold"),
    ({"planning_buffer": -0.001}, "planning_buffer"),
    ({"smooth": "yes"}, "smooth"),
    ({"validate": "sometimes"}, "validate must be one of certified, dense"),
    ({"options": [("range", 0.3)]}, "options must be a dict"),
    ({"planner": 3}, "planner must be a planner name"),
    ({"time_budgte": 1.0}, "plan_motion has no option 'time_budgte'"),
    ({"options": {"range": -1}}, "option 'range' of planner 'rrtc' must be a number > 0 rad, got -1"),
    ({"planner": "prm", "options": {"k": 0}}, "option 'k' of planner 'prm' must be an integer >= 1"),
])
def test_bad_settings_are_refused_before_any_work(robot_cpu, pair, monkeypatch, kwargs, words):
    """Each bad value is an InputError naming it; no collision checker is built (no work started)."""
    from tiptop_warp.planning.motion import api

    monkeypatch.setattr(api, "CollisionChecker", lambda *a, **k: pytest.fail("work started"))
    kwargs = {"planner": "rrtc", **kwargs}
    with pytest.raises(InputError, match=re.escape(words)) as e:
        plan_motion(robot_cpu, PlanningWorld((TABLE,)), *pair, **kwargs)
    assert len(str(e.value)) < 200  # short messages


def test_request_and_keywords_plan_the_same_motion(robot_cpu, pair):
    """A MotionOptions request, the same settings as keywords, and a request with a keyword replacing one of its
    fields give the same path (same seed, same CPU)."""
    from tiptop_warp.planning.motion import MotionOptions

    world = PlanningWorld((TABLE, box("post", [0.45, -0.05, 0.0], [0.55, 0.05, 0.5])))
    request = MotionOptions(planner="rrtc", seed=4, time_budget=5.0, options={"range": 0.4})
    a = plan_motion(robot_cpu, world, *pair, request)
    b = plan_motion(robot_cpu, world, *pair, planner="rrtc", seed=4, time_budget=5.0, options={"range": 0.4})
    c = plan_motion(robot_cpu, world, *pair, MotionOptions(planner="rrtc", seed=9, options={"range": 0.4}), seed=4)
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_array_equal(a.path, c.path)
    assert a.planner == "rrtc"
    with pytest.raises(InputError, match="request must be a MotionOptions"):
        plan_motion(robot_cpu, world, *pair, {"planner": "rrtc"})


def test_motion_options_are_keyword_only():
    from tiptop_warp.planning.motion import MotionOptions

    with pytest.raises(TypeError):
        MotionOptions("rrtc")  # positional settings are what this replaces
    assert MotionOptions().planner == "auto" and MotionOptions().planner_options == {}


def test_user_planner_option_rules(robot_cpu, pair):
    """register_option_rules declares a user planner's option values; plan_motion checks them."""
    from tiptop_warp.planning.motion import OptionRule, register_option_rules

    def straight(problem):
        return PlannerOutput(np.stack([problem.q_start, problem.q_goal]))

    register_planner("straight_ruled", straight, options={"mode"}, replace=True)
    register_option_rules("straight_ruled", {"mode": OptionRule("str", choices=("fast", "slow"))})
    with pytest.raises(InputError, match="option 'mode' of planner 'straight_ruled' must be one of 'fast', 'slow'"):
        plan_motion(robot_cpu, PlanningWorld(), *pair, planner="straight_ruled", options={"mode": "medium"})
    res = plan_motion(robot_cpu, PlanningWorld(), *pair, planner="straight_ruled", options={"mode": "fast"})
    assert res.planner == "straight_ruled"


@pytest.mark.parametrize("kwargs,word", [({"margin": -0.01}, "margin"), ({"step": 0.0}, "step"),
                                         ({"tolerance": -1.0}, "tolerance"), ({"distance": float("nan")}, "distance"),
                                         ({"distance": 1.0, "step": 1e-6}, "IK points")])
def test_approach_retreat_refuses_bad_numbers(robot_cpu, pair, kwargs, word):
    with pytest.raises(InputError, match=word):
        approach_retreat(robot_cpu, PlanningWorld((TABLE,)), pair[0], **kwargs)


def test_rest_to_rest_samples_lie_on_the_polyline(robot_cpu):
    """Ruckig's phase-synchronized rest-to-rest timing moves along the straight segments (so the path's check is
    the motion's, and plan_motion skips re-checking the samples); blended timing leaves the polyline, and a
    sample moved 2e-6 rad off it is seen."""
    from tiptop_warp.planning.motion.api import _on_polyline_in_order, on_polyline
    from tiptop_warp.planning.timing import time_parameterize

    rng = np.random.default_rng(4)
    lim = robot_cpu.joint_limits
    mid, half = 0.5 * (lim.lower + lim.upper), 0.35 * (lim.upper - lim.lower)
    for n in (2, 4, 7):
        path = rng.uniform(mid - half, mid + half, size=(n, 7))
        rest = time_parameterize(path, lim, dt=0.002)
        assert on_polyline(rest.positions, path)
        assert _on_polyline_in_order(rest.positions, path, 1e-6)  # answered by the linear test, in order
        off = rest.positions.copy()
        off[len(off) // 3, 2] += 1e-4
        assert not on_polyline(off, path)
        off[len(off) // 3, 2] -= 1e-4 - 1e-7  # within the tolerance
        assert on_polyline(off, path)
        if n > 2:
            assert not on_polyline(time_parameterize(path, lim, dt=0.002, blend=True).positions, path)


def test_polyline_tcp_length_is_the_arc_length_of_the_tcp_curve(robot_cpu):
    """polyline_tcp_length (Richardson-extrapolated chords of at most 0.05 rad) against the chord sum of the kernel
    FK's TCP positions at 4000 points per segment (within ~1e-8 m of the arc): within 1e-5 m over metres of
    travel, closer than tcp_length's 0.01 rad chords, and it is what plan_motion reports for a rest-to-rest
    motion."""
    from tiptop_warp.planning.motion.api import polyline_tcp_length, tcp_length

    rng = np.random.default_rng(12)
    lim = robot_cpu.joint_limits
    mid, half = 0.5 * (lim.lower + lim.upper), 0.45 * (lim.upper - lim.lower)
    for n in (2, 3, 6):
        path = rng.uniform(mid - half, mid + half, size=(n, 7))
        t = np.linspace(0.0, 1.0, 4001)[:, None]
        dense = np.concatenate([a + t * (b - a) for a, b in zip(path[:-1], path[1:])])
        ref = np.linalg.norm(np.diff(robot_cpu.tcp_pose(dense)[:, :3, 3], axis=0), axis=1).sum()
        got = polyline_tcp_length(robot_cpu, path)
        assert ref > 0.5 and got == pytest.approx(ref, abs=1e-5)
        assert abs(got - ref) < abs(tcp_length(robot_cpu, dense[::40]) - ref) + 1e-6
    assert polyline_tcp_length(robot_cpu, path[:1]) == 0.0


def test_on_polyline_agrees_with_a_per_segment_loop():
    """on_polyline (nearest segment by a matrix product, then the max norm) says what a plain loop over every
    sample and segment in the max norm says, for points on, near and off the segments and at the corners."""
    from tiptop_warp.planning.motion.api import _on_polyline_in_order, on_polyline

    def loop(samples, path, tol=1e-6):
        for x in samples:
            best = np.inf
            for a, b in zip(path[:-1], path[1:]):
                d = b - a
                u = np.clip(np.dot(x - a, d) / max(np.dot(d, d), 1e-300), 0.0, 1.0)
                best = min(best, np.abs(x - (a + u * d)).max())
            if best > tol:
                return False
        return True

    rng = np.random.default_rng(9)
    for _ in range(60):
        path = rng.uniform(-2.0, 2.0, (rng.integers(2, 6), 7))
        k = rng.integers(0, len(path) - 1, 50)
        t = rng.choice([0.0, 1.0, 0.5, rng.uniform()], 50)
        samples = path[k] + t[:, None] * (path[k + 1] - path[k])
        samples[rng.integers(0, 50)] += rng.choice([0.0, 5e-7, 3e-6, 1e-3]) * rng.choice([-1.0, 1.0], 7)
        assert on_polyline(samples, path) == loop(samples, path)
        assert not _on_polyline_in_order(samples, path, 1e-6) or loop(samples, path)  # its True is an answer


@pytest.mark.parametrize("obstacles, message", [(("wall",), "obstacle 0 is a str"), ("wall", "tuple of Box"),
                                                ((TABLE, 3), "obstacle 1 is a int"), (None, "tuple of Box")])
def test_a_world_of_non_obstacles_is_named(obstacles, message):
    with pytest.raises(InputError, match=message):
        PlanningWorld(obstacles)


def test_plan_motion_names_a_world_that_is_not_one(robot_cpu, pair):
    with pytest.raises(InputError, match="world must be a PlanningWorld, got str"):
        plan_motion(robot_cpu, "world", *pair)
