"""Plan JSON v1.0.0: export -> import is lossless; malformed files are rejected with a named reason."""

import json

import numpy as np
import pytest

from tiptop_warp.errors import PlanFormatError
from tiptop_warp.plan_json import load_plan, plan_from_dict, plan_to_dict, save_plan
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.types import GripperStep, Plan, TrajectoryStep

Q0 = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
Q1 = np.array([0.3, -0.5, 0.1, -2.0, 0.1, 1.6, 0.6])


@pytest.fixture
def plan(robot_cpu):
    a = time_parameterize(np.stack([Q0, Q1]), robot_cpu.joint_limits, dt=0.02, label="approach")
    b = time_parameterize(np.stack([Q1, Q0]), robot_cpu.joint_limits, dt=0.02, label="retreat")
    return Plan(Q0, (a, GripperStep("grasp", "close"), b, GripperStep("release", "open")))


def test_round_trip(plan, tmp_path):
    path = tmp_path / "plan.json"
    save_plan(plan, str(path))
    back = load_plan(str(path))
    np.testing.assert_array_equal(back.q_init, plan.q_init)
    assert len(back.steps) == len(plan.steps)
    for s, t in zip(plan.steps, back.steps):
        assert type(s) is type(t) and s.label == t.label
        if isinstance(s, TrajectoryStep):
            assert s.dt == t.dt
            for field in ("positions", "velocities", "accelerations"):
                np.testing.assert_array_equal(getattr(s, field), getattr(t, field))
        else:
            assert s.action == t.action


def test_tiptop_file_without_accelerations(plan):
    d = plan_to_dict(plan)
    for s in d["steps"]:
        s.pop("accelerations", None)
    back = plan_from_dict(json.loads(json.dumps(d)))
    traj = back.trajectories[0]
    np.testing.assert_allclose(traj.accelerations, np.gradient(traj.velocities, traj.dt, axis=0))


def _broken(plan, edit):
    d = json.loads(json.dumps(plan_to_dict(plan)))
    edit(d)
    return d


@pytest.mark.parametrize("edit, match", [
    (lambda d: d.update(version="0.9"), "version"),
    (lambda d: d.update(q_init=[0.0] * 6), r"q_init must have shape \[7\]"),
    (lambda d: d["steps"][0]["positions"][3].pop(), "positions"),
    (lambda d: d["steps"][0]["positions"][2].__setitem__(1, float("nan")), "NaN"),
    (lambda d: d["steps"][0].update(dt=-0.02), "dt must be a positive"),
    (lambda d: d["steps"][0].update(dt=0), "dt must be a positive"),
    (lambda d: d["steps"][1].update(action="squeeze"), "gripper action"),
    (lambda d: d["steps"][0].update(type="teleport"), "'type'"),
    (lambda d: d["steps"][2]["positions"].__setitem__(0, [1.0] * 7), "starts .* rad away"),
    (lambda d: d["steps"][0]["velocities"].pop(), "velocities"),
    (lambda d: d.pop("steps"), "steps"),
])
def test_malformed_plans_are_rejected(plan, edit, match):
    with pytest.raises(PlanFormatError, match=match):
        plan_from_dict(_broken(plan, edit))


def test_not_json(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text("{not json")
    with pytest.raises(PlanFormatError, match="not valid JSON"):
        load_plan(str(p))
    with pytest.raises(PlanFormatError, match="not found"):
        load_plan(str(tmp_path / "missing.json"))


# ------------------------------------------------------------------ the plan against the robot (issue: bad input)
def _edited(plan, **changes):
    """The plan's dict with step 0 (a trajectory) edited."""
    d = plan_to_dict(plan)
    d["steps"][0].update(changes)
    return d


def test_a_timed_plan_is_within_the_limits(plan, robot_cpu):
    """A Ruckig-timed plan passes (its samples touch the velocity / acceleration limits but never exceed them)."""
    from tiptop_warp.plan_json import check_plan_limits

    check_plan_limits(plan_from_dict(plan_to_dict(plan)), robot_cpu.joint_limits)


def test_limit_violations_are_named(plan, robot_cpu):
    """Positions past a joint limit, velocities of 1e6 rad/s, a teleporting sample and a 10000 s plan are each
    refused before anything moves, naming the joint and the limit."""
    from tiptop_warp.plan_json import check_plan_limits

    lim = robot_cpu.joint_limits
    d = plan_to_dict(plan)
    pos = np.array(d["steps"][0]["positions"])
    cases = []
    past = pos.copy()
    past[len(past) // 2, 0] = 2.95  # joint 1 limit: 2.8973 rad (datasheet); positions checked before moves
    cases.append((_edited(plan, positions=past.tolist()), "joint 1 position 2.95 rad .* limit 2.897"))
    fast = np.array(d["steps"][0]["velocities"])
    fast[3, 2] = 1e6
    cases.append((_edited(plan, velocities=fast.tolist()), "joint 3 velocity 1e\\+06 rad/s"))
    jump = pos.copy()
    jump[5, 1] += 0.2  # 0.2 rad in one 20 ms sample = 10 rad/s, over joint 2's 2.175 rad/s
    cases.append((_edited(plan, positions=jump.tolist()), "joint 2 moves 0.2[0-9]* rad between samples 4 and 5"))
    q = d["q_init"]
    long = {"version": "1.0.0", "q_init": q,
            "steps": [{"type": "trajectory", "dt": 10000, "positions": [q, q], "velocities": [[0] * 7] * 2}]}
    cases.append((long, "lasts 1e\\+04 s, more than the 600 s allowed"))
    for data, message in cases:
        with pytest.raises(PlanFormatError, match=message):
            check_plan_limits(plan_from_dict(data), lim)


@pytest.mark.parametrize("dt, message", [(True, "got True"), (10**400, r"got 10{36}\.\.\.$"),
                                         (0, "got 0"), ("0.02", "got '0.02'")])
def test_dt_must_be_a_positive_number(plan, dt, message):
    with pytest.raises(PlanFormatError, match=message):
        plan_from_dict(_edited(plan, dt=dt))


def test_booleans_are_not_numbers(plan):
    d = plan_to_dict(plan)
    d["q_init"] = [True] * 7
    with pytest.raises(PlanFormatError, match="not true / false"):
        plan_from_dict(d)


@pytest.mark.parametrize("content, message", [(b"\xff\xfe\x00\x01", "not a text file"),
                                              (b"[" * 100000, "nested too deeply|not valid JSON")])
def test_undecodable_files_are_named(tmp_path, content, message):
    path = tmp_path / "plan.json"
    path.write_bytes(content)
    with pytest.raises(PlanFormatError, match=message):
        load_plan(str(path))
    with pytest.raises(PlanFormatError, match="cannot read plan file"):
        load_plan(str(tmp_path))


def test_the_tracker_refuses_a_plan_longer_than_its_bound(robot_cpu):
    """execute_plan checks the plan's duration before the first control cycle (no robot call is made)."""
    from tiptop_warp.control.tracker import TrackerOptions, TrackingError, execute_plan

    q = Q0.tolist()
    long = plan_from_dict({"version": "1.0.0", "q_init": q, "steps": [
        {"type": "trajectory", "dt": 10000, "positions": [q, q], "velocities": [[0] * 7] * 2}]})

    class Untouchable:  # any call would mean the tracker started executing
        def __getattr__(self, name):
            raise AssertionError(f"robot.{name} used before the plan was checked")

    with pytest.raises(TrackingError, match="lasts 1e\\+04 s"):
        execute_plan(long, Untouchable(), None, None, TrackerOptions(max_duration=600.0))
