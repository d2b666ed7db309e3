"""The particle planner end to end on the example problems (CPU, small particle counts).

Every returned plan is checked by `verify_plan`, which knows nothing of particles: forward kinematics and the
motion checker along every trajectory (the carried object attached), joint limits, and each goal object
resting inside its support's face at the end, with object poses carried through the plan's own grasps and
releases. The single pick-and-place and the stack are also executed in Newton, where every goal atom must
hold at the end.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.grasps import GripperModel
from tiptop_warp.planning.tamp.planner import TampPlanningError, plan_tamp
from tiptop_warp.planning.tamp.problem import GoalError, TampProblem, check_goal, load_problem
from tiptop_warp.planning.tamp.scene_model import build_scene
from tiptop_warp.planning.tamp.verify import verify_plan
from tiptop_warp.types import GoalAtom, GripperStep

EXAMPLES = os.path.join(os.path.dirname(os.path.dirname(__file__)), "benchmarks", "tamp_problems")
CONFIG = TampConfig(particles=32, steps=300, time_budget=60.0)


def _problem(name: str) -> TampProblem:
    return load_problem(os.path.join(EXAMPLES, f"{name}.yaml"))


@pytest.fixture(scope="module")
def solved(robot_cpu):
    """Plans of the example problems, planned once for the module (name -> (problem, TampResult))."""
    cache = {}

    def get(name: str, config: TampConfig = CONFIG):
        if name not in cache:
            problem = _problem(name)
            cache[name] = (problem, plan_tamp(problem, robot_cpu, config=config, seed=0))
        return cache[name]

    return get


def _verified(robot, problem, result):
    scene = build_scene(problem.scene, GripperModel.from_robot(robot))
    check = verify_plan(robot, scene, result.plan, problem.goal)
    assert check.ok, check.problems
    return check


@pytest.mark.parametrize("name, moves", [("pick_place", 1), ("two_trays", 2), ("stack_3", 2)])
def test_plans_pass_the_independent_check(robot_cpu, solved, name, moves):
    problem, res = solved(name)
    _verified(robot_cpu, problem, res)
    assert len(res.skeleton.moves) == moves
    grips = [s.action for s in res.plan.steps if isinstance(s, GripperStep)]
    assert grips == ["close", "open"] * moves


def test_round_objects_into_a_movable_tray(robot_cpu):
    """A cylinder and a sphere into a tray that may itself move: the tray's walls (not its bounding box) are
    what the fingers and the released objects must clear, and a ball's outline (its equator), not its lowest
    point, must stay inside the tray's face."""
    problem = load_problem(os.path.join(os.path.dirname(__file__), "data", "tamp_can_ball_tray.yaml"))
    res = plan_tamp(problem, robot_cpu, config=TampConfig(particles=64, steps=300), seed=0)
    check = _verified(robot_cpu, problem, res)
    tray = check.final_poses["tray"]
    for name, radius in (("can", 0.03), ("ball", 0.025)):
        local = np.linalg.solve(tray, check.final_poses[name])[:3, 3]
        assert np.all(np.abs(local[:2]) + radius <= np.array([0.11, 0.09]) - 0.006 + 2e-3), name  # inside the rim


def test_stack_places_the_middle_block_first(solved):
    """On(b0, b1), On(b1, b2) is listed top-down: b1 must go onto b2 before b0 goes onto b1."""
    _, res = solved("stack_3")
    assert [(m.obj, m.support) for m in res.skeleton.moves] == [("b1", "b2"), ("b0", "b1")]


@pytest.mark.parametrize("name, blocker", [("blocked_grasp", None), ("occupied_region", "occupant")])
def test_an_object_in_the_way_is_moved_first(robot_cpu, solved, name, blocker):
    """The direct skeleton cannot reach zero cost; a skeleton that first clears a non-goal object can."""
    problem, res = solved(name)
    _verified(robot_cpu, problem, res)
    first = res.skeleton.moves[0]
    assert first.purpose == "clear" and first.support == "table"
    if blocker is not None:
        assert first.obj == blocker
    direct = [a for a in res.attempts if not a.skeleton.clear_moves]
    assert direct and all(a.failure for a in direct)


def test_four_blocks_packed_into_a_square(robot_cpu, solved):
    problem, res = solved("pack_4", TampConfig(particles=64, steps=300, time_budget=120.0))
    check = _verified(robot_cpu, problem, res)
    centres = np.array([check.final_poses[f"block{k}"][:2, 3] for k in range(4)])
    gaps = np.linalg.norm(centres[:, None] - centres[None], axis=2)[np.triu_indices(4, 1)]
    assert gaps.min() >= 0.05 - 1e-3  # 5 cm blocks upright side by side: centres at least a block apart


def test_an_object_larger_than_every_region_fails_by_name_within_the_budget(robot_cpu):
    config = TampConfig(particles=16, steps=100, time_budget=20.0)
    with pytest.raises(TampPlanningError, match="support"):
        plan_tamp(_problem("infeasible"), robot_cpu, config=config)


def test_a_goal_naming_a_missing_object_is_refused_at_once():
    """cuTAMP's search hung on such a goal; here the goal check refuses it before anything is built."""
    problem = _problem("pick_place")
    with pytest.raises(GoalError, match="unknown object 'mug'"):
        check_goal(problem.scene, [GoalAtom("mug", "tray")])


def test_same_seed_same_plan(robot_cpu, solved):
    problem, res = solved("pick_place")
    again = plan_tamp(problem, robot_cpu, config=CONFIG, seed=0)
    a, b = res.plan.trajectories, again.plan.trajectories
    assert len(a) == len(b) and all(np.array_equal(x.positions, y.positions) for x, y in zip(a, b))


@pytest.mark.parametrize("name", ["pick_place", "stack_3"])
def test_plans_execute_in_newton(robot_cpu, solved, name):
    from tiptop_warp.pipeline import run_episode

    problem, res = solved(name)
    ep = run_episode(problem.scene, problem.goal, robot=robot_cpu, plan=res.plan)
    assert ep.outcome.success, (ep.outcome.satisfied, ep.outcome.failure_reason)


def test_block_over_wall_episode_plans_with_the_particle_planner(robot_cpu):
    """The scenario episode's default planner is the particle planner, planning from stereo pixels in the
    perceived scene (its steps name the perceived block), and its plan works in Newton."""
    from tiptop_warp.pipeline import run_episode
    from tiptop_warp.scenario import load_scenario

    module = load_scenario("block_over_wall")
    ep = run_episode(module.build_scene(0), module.GOAL, robot=robot_cpu, tamp_config=TampConfig(particles=32))
    assert ep.outcome.success, (ep.outcome.satisfied, ep.outcome.failure_reason)
    assert [s.label for s in ep.plan.steps][:2] == ["transit to red_box", "approach red_box"]  # not the scripted plan


def test_tamp_bench_command_reports_and_executes(tmp_path):
    """tamp-bench over a folder of one problem, --execute: exit 0, the JSON has the per-problem figures and the
    goal checked in simulation."""
    import json
    import shutil

    from tiptop_warp.cli import main

    folder = tmp_path / "problems"
    folder.mkdir()
    shutil.copy(os.path.join(EXAMPLES, "pick_place.yaml"), folder)
    out = tmp_path / "bench.json"
    assert main(["tamp-bench", str(folder), "--particles", "32", "--execute", "--json", str(out)]) == 0
    rep = json.loads(out.read_text())
    rec = rep["records"][0]
    assert rep["solved"] == rep["problems"] == 1 and rec["success"] and rec["execution_success"]
    assert rec["goal_holds"] == {"On(block, tray)": True}
    assert 0 < rec["first_satisfied_s"] <= rec["total_s"] and rec["skeletons_tried"] == 1


def test_plan_command_writes_a_plan_file_that_loads(tmp_path):
    from tiptop_warp.cli import main
    from tiptop_warp.plan_json import load_plan

    plan_file = tmp_path / "plan.json"
    assert main(["plan", os.path.join(EXAMPLES, "stack_3.yaml"), "--particles", "32", "--plan-out",
                 str(plan_file)]) == 0
    plan = load_plan(str(plan_file))
    assert [s.action for s in plan.steps if isinstance(s, GripperStep)] == ["close", "open"] * 2


def test_plan_command_refuses_bad_input_before_work(tmp_path, capsys):
    from tiptop_warp.cli import main

    assert main(["plan", str(tmp_path / "missing.yaml")]) == 2
    assert main(["plan", os.path.join(EXAMPLES, "pick_place.yaml"), "--budget", "0"]) == 2
    assert "--budget" in capsys.readouterr().err


def test_plan_replay_carries_the_object_with_the_tcp(robot_cpu, solved, tmp_path):
    """plan --html's frames: while held, the block keeps its pose relative to the TCP (from FK); at the end
    every object is where the independent check says the plan leaves it."""
    from tiptop_warp.viz.plan_replay import plan_recording, write_plan_html

    problem, res = solved("pick_place")
    scene = build_scene(problem.scene, GripperModel.from_robot(robot_cpu))
    rec = plan_recording(robot_cpu, scene, res.plan)
    tcp = np.array(rec.links["panda_hand_tcp"])
    block = np.array(rec.objects["block"])
    rel = np.linalg.solve(tcp, block)  # tcp_from_block per frame
    moving = np.linalg.norm(np.diff(block[:, :3, 3], axis=0), axis=1) > 1e-6
    held = np.flatnonzero(moving)
    assert held.size > 10 and np.abs(rel[held] - rel[held[0]]).max() < 1e-6
    assert np.allclose(block[-1], verify_plan(robot_cpu, scene, res.plan, problem.goal).final_poses["block"])
    assert len(rec.time) == pytest.approx(res.plan.duration * 30, rel=0.05, abs=len(res.plan.trajectories) + 1)
    assert write_plan_html(robot_cpu, scene, res.plan, str(tmp_path / "plan.html")) > 10_000
