"""Open-loop execution of a Plan at the control rate, recording desired vs actual joint and TCP positions.

The tracker talks to the robot through `RobotInterface` only, so the same code drives the Newton
simulation (tiptop_warp.sim) and could drive a real arm. It never imports the simulator.
"""

from __future__ import annotations

import dataclasses
from typing import Protocol

import numpy as np

from tiptop_warp.control.impedance import ImpedanceController
from tiptop_warp.control.interpolate import TrajectoryInterpolator
from tiptop_warp.errors import TiptopError
from tiptop_warp.types import GripperStep, Plan


class TrackingError(TiptopError):
    """Execution stopped: the arm left the tracking bound, or did not start where the plan starts."""


class RobotInterface(Protocol):
    """What execution needs from a robot (simulated or real). Units: rad, rad/s, N m, m, s."""

    dt: float  # control period [s]

    def q(self) -> np.ndarray: ...
    def qd(self) -> np.ndarray: ...
    def mass_matrix(self) -> np.ndarray: ...
    def bias_forces(self) -> np.ndarray: ...
    def tcp_pose(self) -> np.ndarray: ...
    def step(self, tau: np.ndarray) -> None: ...
    def set_gripper(self, width: float) -> None: ...
    def gripper_width(self) -> float: ...


@dataclasses.dataclass
class GripperEvent:
    label: str
    action: str
    width: float  # finger opening when the gripper came to rest [m]


@dataclasses.dataclass
class ExecutionReport:
    """Recorded execution. Arrays have one row per control cycle of the trajectory steps.

    Attributes:
        time [s], q_des / q [rad] (K, dof), tcp_des / tcp [m] (K, 3): desired vs measured.
        gripper_events: width after each gripper action. clipped_cycles: cycles with torque clipping.
    """

    time: np.ndarray
    q_des: np.ndarray
    q: np.ndarray
    tcp_des: np.ndarray
    tcp: np.ndarray
    gripper_events: list[GripperEvent]
    clipped_cycles: int
    duration: float

    def joint_error(self) -> tuple[float, float]:
        """(max, rms) over cycles of the largest joint error [rad]."""
        e = np.abs(self.q - self.q_des).max(axis=1) if len(self.q) else np.zeros(1)
        return float(e.max()), float(np.sqrt(np.mean(e**2)))

    def tcp_error(self) -> tuple[float, float]:
        """(max, rms) TCP position error [m]."""
        e = np.linalg.norm(self.tcp - self.tcp_des, axis=1) if len(self.tcp) else np.zeros(1)
        return float(e.max()), float(np.sqrt(np.mean(e**2)))

    def summary(self) -> dict:
        jm, jr = self.joint_error()
        tm, tr = self.tcp_error()
        return {"duration_s": self.duration, "joint_error_max_rad": jm, "joint_error_rms_rad": jr,
                "tcp_error_max_m": tm, "tcp_error_rms_m": tr, "torque_clipped_cycles": self.clipped_cycles,
                "gripper": [dataclasses.asdict(e) for e in self.gripper_events]}


@dataclasses.dataclass(frozen=True)
class TrackerOptions:
    """Bounds and gripper handling. max_joint_error [rad] aborts execution; start_tolerance [rad] is how far
    the arm may be from plan.q_init; gripper widths [m]; gripper_timeout / settle [s]; grasp_hold [s]: after a
    close comes to rest, the arm holds still this long more (a force grasp's force builds once the fingers
    stop, as the Franka Hand's grasp returns at its force); max_duration [s] bounds the control cycles one plan
    may run."""

    max_joint_error: float = 0.1
    start_tolerance: float = 0.05
    open_width: float = 0.08
    close_width: float = 0.0
    gripper_timeout: float = 2.0
    gripper_settle_speed: float = 1e-3  # [m/s] finger speed under which the gripper counts as at rest
    grasp_hold: float = 0.15
    max_duration: float = 600.0  # [s] longest plan executed: a longer one is refused before anything moves


def execute_plan(plan: Plan, robot: RobotInterface, controller: ImpedanceController, tcp_fk,
                 options: TrackerOptions = TrackerOptions(), on_cycle=None) -> ExecutionReport:
    """Run every step of `plan` on `robot`.

    Args:
        tcp_fk: planning-model FK, q [K, dof] -> world_from_tcp [K, 4, 4] (e.g. Robot.tcp_pose), for the
            desired TCP path.
        on_cycle: optional callback `on_cycle(t)` after every control cycle (e.g. to record a replay).
    """
    if not plan.duration <= options.max_duration:
        raise TrackingError(f"the plan lasts {plan.duration:.4g} s, more than the {options.max_duration:g} s the "
                            "tracker executes (TrackerOptions.max_duration)")
    start_gap = np.abs(robot.q() - plan.q_init).max()
    if start_gap > options.start_tolerance:
        raise TrackingError(f"the arm is {start_gap:.3f} rad from the plan's q_init (tolerance "
                            f"{options.start_tolerance} rad)")
    log = {"time": [], "q_des": [], "q": [], "tcp": []}
    events, clipped, t = [], 0, 0.0
    hold = np.asarray(plan.q_init, float)
    for step in plan.steps:
        if isinstance(step, GripperStep):
            t, n_clip = _run_gripper(step, robot, controller, hold, options, t, on_cycle)
            events.append(GripperEvent(step.label, step.action, robot.gripper_width()))
            clipped += n_clip
            continue
        follow = TrajectoryInterpolator(step)
        for k in range(int(np.ceil(follow.duration / robot.dt)) + 1):
            q_des, qd_des, qdd_des = follow(k * robot.dt)
            q = robot.q()  # measured at the same instant as q_des, before the step
            log["time"].append(t)
            log["q_des"].append(q_des)
            log["q"].append(q)
            log["tcp"].append(robot.tcp_pose()[:3, 3])
            err = np.abs(q - q_des).max()
            if err > options.max_joint_error:
                raise TrackingError(f"step {step.label!r}: joint tracking error {err:.3f} rad at t = {t:.2f} s "
                                    f"exceeds the bound {options.max_joint_error} rad")
            clipped += _cycle(robot, controller, q_des, qd_des, qdd_des)
            t += robot.dt
            if on_cycle is not None:
                on_cycle(t)
        hold = step.positions[-1]
    q_des = np.asarray(log["q_des"]).reshape(-1, len(hold))
    tcp_des = tcp_fk(q_des)[:, :3, 3] if len(q_des) else np.zeros((0, 3))
    return ExecutionReport(np.asarray(log["time"]), q_des, np.asarray(log["q"]).reshape(-1, len(hold)), tcp_des,
                           np.asarray(log["tcp"]).reshape(-1, 3), events, clipped, t)


def _cycle(robot: RobotInterface, controller: ImpedanceController, q_des, qd_des, qdd_des) -> int:
    cmd = controller.torque(robot.q(), robot.qd(), q_des, qd_des, qdd_des, robot.mass_matrix(), robot.bias_forces())
    robot.step(cmd.tau)
    return int(cmd.clipped)


def _run_gripper(step: GripperStep, robot: RobotInterface, controller, hold, options: TrackerOptions, t: float,
                 on_cycle):
    """Command the fingers and hold the arm still until they come to rest (or time out)."""
    robot.set_gripper(options.open_width if step.action == "open" else options.close_width)
    zero = np.zeros_like(hold)
    clipped, waited, last, rest = 0, 0.0, robot.gripper_width(), None
    min_wait = 0.1
    after = options.grasp_hold if step.action == "close" else 0.0
    while waited < options.gripper_timeout:
        clipped += _cycle(robot, controller, hold, zero, zero)
        waited += robot.dt
        if on_cycle is not None:
            on_cycle(t + waited)
        width = robot.gripper_width()
        if rest is None and waited > min_wait and abs(width - last) / robot.dt < options.gripper_settle_speed:
            rest = waited
        if rest is not None and waited - rest >= after:
            break
        last = width
    return t + waited, clipped
