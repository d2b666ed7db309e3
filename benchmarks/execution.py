"""Execution figures in the Newton simulation (CPU):

    python benchmarks/execution.py

1. Tracking error of a Ruckig-timed 7-joint tour at 0.5x and 1x speed with the full impedance law and with
   its feed-forward terms removed (the TiPToP paper's point: without gravity compensation the arm droops).
2. Simulated seconds per wall second for the Franka + 5 objects at the default dt, with the controller
   computing torques every step.
"""

import time

import numpy as np
import warp as wp

from tiptop_warp.control import ImpedanceController, execute_plan
from tiptop_warp.control.tracker import TrackerOptions
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.robot import load_robot
from tiptop_warp.sim import SceneBuilder, SimWorld
from tiptop_warp.types import Plan

TOUR = np.array([[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785], [0.5, -0.3, 0.3, -1.9, 0.4, 1.9, 0.3],
                 [-0.3, 0.1, -0.2, -1.6, -0.3, 2.2, 1.2], [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]])
VARIANTS = {"full law": {}, "no M*qdd feed-forward": {"inertia_feedforward": False},
            "no gravity/Coriolis": {"bias_feedforward": False}, "PD only": {"bias_feedforward": False,
                                                                            "inertia_feedforward": False}}


def tracking_table(robot):
    world = SimWorld(SceneBuilder().robot(TOUR[0]).build(), robot.config)
    world.settle(0.3)
    loose = TrackerOptions(max_joint_error=10.0)  # measure the droop instead of aborting on it
    print(f"{'controller':<24} {'speed':>5} | {'TCP max [mm]':>12} {'TCP rms [mm]':>12} {'joint max [rad]':>15} "
          f"{'clipped cycles':>14}")
    for scale in (0.5, 1.0):
        traj = time_parameterize(TOUR, robot.joint_limits, speed_scale=scale, dt=0.02, label="tour")
        for name, opts in VARIANTS.items():
            world.reset()
            ctrl = ImpedanceController.from_config(robot.config, **opts)
            rep = execute_plan(Plan(TOUR[0], (traj,)), world, ctrl, robot.tcp_pose, loose)
            (tm, tr), (jm, _) = rep.tcp_error(), rep.joint_error()
            print(f"{name:<24} {scale:>5.1f} | {tm * 1e3:>12.2f} {tr * 1e3:>12.2f} {jm:>15.4f} {rep.clipped_cycles:>14}")
    print(f"tour: {len(TOUR)} waypoints, {traj.duration:.2f} s at 1x; gains kp={robot.config.kp.tolist()}")


def throughput(robot, seconds: float = 3.0):
    scene = (SceneBuilder()
             .add_box("block", size=(0.04, 0.04, 0.05), xy=(0.5, 0.0), mass=0.08)
             .add_box("cube", size=(0.05, 0.05, 0.05), xy=(0.6, -0.2), mass=0.1)
             .add_cylinder("can", radius=0.03, height=0.1, xy=(0.65, 0.15), mass=0.1)
             .add_sphere("ball", radius=0.025, xy=(0.4, -0.25), mass=0.05)
             .add_tray("tray", xy=(0.45, 0.28), static=False, mass=0.3)
             .build())
    world = SimWorld(scene, robot.config)
    world.settle(0.3)
    ctrl = ImpedanceController.from_config(robot.config)
    q0, zero = world.q(), np.zeros(7)
    n = int(seconds / world.dt)
    t = time.perf_counter()
    for _ in range(n):
        cmd = ctrl.torque(world.q(), world.qd(), q0, zero, zero, world.mass_matrix(), world.bias_forces())
        world.step(cmd.tau)
    wall = time.perf_counter() - t
    print(f"Franka + 5 objects, dt {world.dt * 1e3:.0f} ms, impedance control every step: {n / wall:,.0f} steps/s = "
          f"{n * world.dt / wall:.2f} simulated s per wall s (CPU, one core)")


def main():
    wp.config.log_level = wp.LOG_WARNING
    robot = load_robot("franka_panda")
    tracking_table(robot)
    throughput(robot)


if __name__ == "__main__":
    main()
