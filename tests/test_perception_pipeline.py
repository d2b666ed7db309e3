"""Episodes from pixels: the pipeline photographs the scene from q_capture, perceives it from the stereo pair,
grounds the instruction, plans with the particle planner in the perceived scene and executes in Newton; success
is checked on the scenario's expected goal in the simulated final state. And `tiptop-warp perceive`."""

import json

import pytest

from tiptop_warp.cli import main
from tiptop_warp.pipeline import run_episode
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.scenario import load_scenario
from tiptop_warp.types import GoalAtom


@pytest.fixture(scope="module")
def box_to_tray():
    return load_scenario("box_to_tray")


def test_stereo_episode_succeeds(box_to_tray, robot_cpu):
    """box_to_tray from stereo pixels: every object perceived and matched to its true object, the instruction
    grounded to the expected goal, the plan executed, On(block, tray) holding at the end; the episode starts at
    q_capture (the photograph's configuration)."""
    ep = run_episode(box_to_tray.build_scene(0), box_to_tray.GOAL, robot=robot_cpu, perception="stereo",
                     instruction=box_to_tray.INSTRUCTION, tamp_config=TampConfig(particles=32))
    o = ep.outcome
    assert o.failure_stage == "" and o.success, o.failure_reason
    assert o.grounded == (GoalAtom("block", "tray"),)
    assert sorted(q["truth"] for q in o.perception["objects"]) == ["block", "can", "tray"]
    assert ep.plan.q_init == pytest.approx(robot_cpu.config.camera.q_capture, abs=2e-3)
    assert {"perception_s", "grounding_s", "planning_s", "execution_wall_s"} <= set(o.timings)


def test_ungroundable_instruction_is_a_grounding_failure(box_to_tray, robot_cpu):
    """An instruction naming nothing in the scene ends the episode at the grounding stage with the named error
    (which words matched nothing), before any planning or motion."""
    ep = run_episode(box_to_tray.build_scene(0), box_to_tray.GOAL, robot=robot_cpu, perception="segmented",
                     instruction="put the purple banana on the tray")
    o = ep.outcome
    assert o.failure_stage == "grounding" and "purple" in o.failure_reason and ep.plan is None
    assert not o.success and o.perception["mode"] == "segmented"


def test_perceive_command(tmp_path, capsys):
    """`tiptop-warp perceive box_to_tray --json --html`: exit 0 (grounded goal = the scenario's), the JSON maps
    each perceived object to its true object and carries the stage times; the Meshcat page is written."""
    out, page = tmp_path / "p.json", tmp_path / "p.html"
    code = main(["perceive", "box_to_tray", "--json", str(out), "--html", str(page)])
    printed = capsys.readouterr().out
    assert code == 0, printed
    rep = json.loads(out.read_text())
    assert sorted(rep["matches"].values()) == ["block", "can", "tray"]
    assert rep["grounded_goal_true_names"] == ["On(block, tray)"] and rep["grounding_matches_expected"]
    assert rep["timings_s"]["depth"] > 0 and rep["depth"]["depth_median_error_m"] < 0.005
    assert "grounded goal" in printed and page.stat().st_size > 50_000


def test_perceive_command_bad_input(capsys):
    """A bad mode is refused by the parser; an unknown scenario is one line naming it (exit 2, no traceback)."""
    assert main(["perceive", "box_to_tray", "--mode", "lidar"]) == 2
    assert main(["perceive", "no_such_scene"]) == 2
    err = capsys.readouterr().err
    assert "unknown scenario 'no_such_scene'" in err and "Traceback" not in err


def test_an_instruction_of_its_own_is_checked_on_its_grounded_goal(box_to_tray, robot_cpu):
    """With no expected goal, an episode checks the goal grounded from its instruction (in true names): "put the
    blue can on the tray" moves the can, and On(can, tray) is what succeeds; no goal and no instruction is a
    named error."""
    ep = run_episode(box_to_tray.build_scene(0), None, robot=robot_cpu, perception="known",
                     instruction="put the blue can on the tray", tamp_config=TampConfig(particles=32))
    assert ep.outcome.goal == (GoalAtom("can", "tray"),) and ep.outcome.success, ep.outcome.failure_reason
    from tiptop_warp.errors import InputError

    with pytest.raises(InputError, match="instruction"):
        run_episode(box_to_tray.build_scene(0), None, robot=robot_cpu)
