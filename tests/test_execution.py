"""Impedance execution in the Newton simulation: holding still, tracking Ruckig-timed paths, a scripted
pick-and-place that ends with On(block, tray), and replay of an exported plan."""

import numpy as np
import pytest

from tiptop_warp.control import ImpedanceController, TrackingError, execute_plan
from tiptop_warp.pipeline import run_scripted_episode
from tiptop_warp.plan_json import load_plan, save_plan
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.sim import SceneBuilder, SimWorld
from tiptop_warp.types import Plan

PATH = np.array([[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785], [0.5, -0.3, 0.3, -1.9, 0.4, 1.9, 0.3],
                 [-0.3, 0.1, -0.2, -1.6, -0.3, 2.2, 1.2], [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]])


@pytest.fixture(scope="module")
def world(robot_cpu):
    w = SimWorld(SceneBuilder().robot(PATH[0]).build(), robot_cpu.config)
    w.settle(0.3)
    return w


@pytest.fixture(autouse=True)
def _reset(world):
    world.reset()


def test_gravity_hold(world, robot_cpu):
    """Holding q0 for 2 s with the impedance law: the TCP drifts < 1 mm."""
    start = world.tcp_pose()[:3, 3]
    still = time_parameterize(PATH[:1], robot_cpu.joint_limits)
    hold = Plan(PATH[0], (type(still)("hold", 2.0, np.stack([PATH[0]] * 2), np.zeros((2, 7)), np.zeros((2, 7))),))
    execute_plan(hold, world, ImpedanceController.from_config(robot_cpu.config), robot_cpu.tcp_pose)
    assert np.linalg.norm(world.tcp_pose()[:3, 3] - start) < 1e-3


@pytest.mark.parametrize("scale", [0.5, 1.0])
def test_tracking_error_within_5mm(world, robot_cpu, scale):
    """A Ruckig-timed 7-joint path tracked with max TCP error <= 5 mm (the figure TiPToP reports)."""
    traj = time_parameterize(PATH, robot_cpu.joint_limits, speed_scale=scale, dt=0.02, label="tour")
    rep = execute_plan(Plan(PATH[0], (traj,)), world, ImpedanceController.from_config(robot_cpu.config),
                       robot_cpu.tcp_pose)
    tcp_max, _ = rep.tcp_error()
    assert tcp_max <= 5e-3, f"max TCP error {tcp_max * 1e3:.2f} mm at speed scale {scale}"
    assert rep.clipped_cycles == 0
    # the recorded desired TCP really is the path's: its start and end are FK of the first and last waypoint
    np.testing.assert_allclose(rep.tcp_des[-1], robot_cpu.tcp_pose(PATH[-1])[0, :3, 3], atol=1e-6)


def test_droop_without_feedforward_is_caught(world, robot_cpu):
    """Without gravity compensation the arm sags: the tracker aborts with a named error."""
    traj = time_parameterize(PATH[:2], robot_cpu.joint_limits, speed_scale=0.5, dt=0.02, label="sag")
    weak = ImpedanceController(robot_cpu.config.kp * 0.05, robot_cpu.config.kd * 0.2,
                               robot_cpu.config.limits.torque, bias_feedforward=False)
    with pytest.raises(TrackingError, match="tracking error"):
        execute_plan(Plan(PATH[0], (traj,)), world, weak, robot_cpu.tcp_pose)


def test_plan_must_start_where_the_arm_is(world, robot_cpu):
    traj = time_parameterize(PATH[1:3], robot_cpu.joint_limits, dt=0.02)
    with pytest.raises(TrackingError, match="q_init"):
        execute_plan(Plan(PATH[1], (traj,)), world, ImpedanceController.from_config(robot_cpu.config),
                     robot_cpu.tcp_pose)


def box_tray_scene():
    return (SceneBuilder()
            .add_box("block", size=(0.04, 0.045, 0.05), xy=(0.5, -0.12), yaw=0.3, mass=0.08)
            .add_tray("tray", xy=(0.5, 0.22))
            .build())


def test_scripted_pick_and_place_then_replay(robot_cpu, tmp_path):
    """Known-pose plan: the block is grasped (width reads its 4 cm side), lifted 15 cm, placed: On(block, tray).
    The exported plan, imported again, replays to the same result."""
    ep = run_scripted_episode(box_tray_scene(), [("block", "tray")], robot=robot_cpu, perception="known")
    assert ep.outcome.success, ep.outcome
    grasp = next(e for e in ep.report.gripper_events if e.action == "close")
    assert grasp.width == pytest.approx(0.04, abs=2e-3)
    lift = [s for s in ep.plan.trajectories if s.label == "lift"][0]
    rise = robot_cpu.tcp_pose(lift.positions[[0, -1]])[:, 2, 3]
    assert rise[1] - rise[0] == pytest.approx(0.15, abs=1e-3)
    assert ep.outcome.tracking["tcp_error_max_m"] <= 5e-3
    path = tmp_path / "plan.json"
    save_plan(ep.plan, str(path))
    again = run_scripted_episode(box_tray_scene(), [("block", "tray")], robot=robot_cpu, plan=load_plan(str(path)))
    assert again.outcome.success
