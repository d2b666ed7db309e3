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
