"""The command line: replay writes a machine-readable report; bad input gives a named error, exit code 2."""

import json

import numpy as np

from tiptop_warp.cli import main
from tiptop_warp.plan_json import save_plan
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.types import GripperStep, Plan

Q0 = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
Q1 = np.array([0.3, -0.5, 0.2, -2.0, 0.1, 1.7, 0.5])


def test_replay_json_report(robot_cpu, tmp_path):
    traj = time_parameterize(np.stack([Q0, Q1, Q0]), robot_cpu.joint_limits, dt=0.02, label="wave")
    plan_path, out = tmp_path / "plan.json", tmp_path / "report.json"
    save_plan(Plan(Q0, (traj, GripperStep("squeeze", "close"))), str(plan_path))
    assert main(["replay", str(plan_path), "--json", str(out)]) == 0
    rep = json.loads(out.read_text())
    assert rep["tracking"]["duration_s"] >= traj.duration
    assert 0 < rep["tracking"]["tcp_error_max_m"] < 5e-3
    assert rep["tracking"]["tcp_error_rms_m"] <= rep["tracking"]["tcp_error_max_m"]
    assert rep["tracking"]["gripper"][0]["width"] < 1e-3  # closed on nothing


def test_bad_input_exit_codes(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"version": "1.0.0", "q_init": [0.0] * 6, "steps": []}))
    assert main(["replay", str(bad)]) == 2
    assert "q_init must have shape [7]" in capsys.readouterr().err
    assert main(["run", "no_such_scene"]) == 2
    assert "box_to_tray" in capsys.readouterr().err


def test_demo_figures(tmp_path):
    """The kinematics demo solves its whole grid and circle and writes a replay page."""
    from tiptop_warp.demo import run_demo

    figures = run_demo(out_html=str(tmp_path / "demo.html"))
    assert figures["ik_solved"] == figures["ik_targets"] == 36
    assert figures["circle_solved"] == 60
    assert 0 < figures["collision_free"] < 36  # the grid reaches into the obstacle box: the check must see it
    assert (tmp_path / "demo.html").stat().st_size == figures["html_bytes"]
