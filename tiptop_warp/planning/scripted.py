"""Known-pose pick-and-place plans: IK at a handful of top-down TCP poses, straight Cartesian approach /
lift / lower segments, Ruckig timing. The baseline the particle planner is compared against, and the plan
generator of the scripted scenarios until that planner lands. It does no collision checking.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import TiptopError
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.robot import Robot
from tiptop_warp.types import GripperStep, Plan, TrajectoryStep

TOP_DOWN = np.diag([1.0, -1.0, -1.0])  # TCP z axis pointing down, fingers closing along world y


class UnreachableError(TiptopError):
    """No IK solution for a pose the plan needs; the message names it."""


@dataclasses.dataclass(frozen=True)
class PickPlaceSettings:
    """approach: height of the pre-grasp / pre-place pose above the grasp / place pose [m]; lift: how far
    the object is raised after the grasp [m]; cartesian_step: spacing of the IK points on straight TCP
    segments [m]; speed_scale: fraction of the joint limits; dt: plan sample period [s] (TiPToP uses 0.02)."""

    approach: float = 0.10
    lift: float = 0.15
    cartesian_step: float = 0.01
    speed_scale: float = 0.5
    dt: float = 0.02


def top_down_tcp(position, yaw: float = 0.0) -> np.ndarray:
    """world_from_tcp with the gripper pointing down at `position` [m], rotated by `yaw` [rad] about z."""
    c, s = np.cos(yaw), np.sin(yaw)
    T = np.eye(4)
    T[:3, :3] = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ TOP_DOWN
    T[:3, 3] = position
    return T


def _offset(T: np.ndarray, dz: float) -> np.ndarray:
    out = T.copy()
    out[2, 3] += dz
    return out


class _Planner:
    def __init__(self, robot: Robot, q0: np.ndarray, settings: PickPlaceSettings):
        self.robot, self.s = robot, settings
        self.q = np.asarray(q0, dtype=float)
        self.steps: list[TrajectoryStep | GripperStep] = []

    def _ik(self, T: np.ndarray, what: str) -> np.ndarray:
        res = self.robot.ik(T, q_init=self.q, num_seeds=16)
        if not res.success[0]:
            raise UnreachableError(f"no IK solution for the {what} pose at {np.round(T[:3, 3], 3).tolist()} m "
                                   f"(best error {res.pos_err[0] * 1e3:.1f} mm, {res.rot_err[0]:.3f} rad)")
        return res.q[0]

    def move_to(self, T: np.ndarray, label: str) -> None:
        """Joint-space move (straight line in joint space) to the IK solution nearest the current q."""
        q = self._ik(T, label)
        self._timed(np.stack([self.q, q]), label)

    def straight(self, T_from: np.ndarray, dz: float, label: str) -> None:
        """Vertical straight TCP segment of length |dz| [m] from T_from, as chained IK points."""
        n = max(2, int(np.ceil(abs(dz) / self.s.cartesian_step)) + 1)
        path = [self.q]
        for z in np.linspace(0.0, dz, n)[1:]:
            self.q = self._ik(_offset(T_from, z), label)
            path.append(self.q)
        self._timed(np.asarray(path), label)

    def gripper(self, action: str, label: str) -> None:
        self.steps.append(GripperStep(label, action))

    def _timed(self, path: np.ndarray, label: str) -> None:
        step = time_parameterize(path, self.robot.joint_limits, speed_scale=self.s.speed_scale, dt=self.s.dt,
                                 label=label)
        self.steps.append(step)
        self.q = step.positions[-1]


def pick_and_place_plan(robot: Robot, q0, grasp: np.ndarray, place: np.ndarray,
                        settings: PickPlaceSettings = PickPlaceSettings()) -> Plan:
    """Plan: approach above `grasp`, descend, close, lift, carry above `place`, lower, open, retreat.

    Args:
        robot: planning model; q0: start configuration [rad].
        grasp, place: world_from_tcp at the grasp and at the release, [4, 4] (top-down poses from
            `top_down_tcp`; place is where the TCP is when the gripper opens).
    """
    p = _Planner(robot, q0, settings)
    s = settings
    p.move_to(_offset(grasp, s.approach), "approach")
    p.straight(_offset(grasp, s.approach), -s.approach, "descend")
    p.gripper("close", "grasp")
    p.straight(grasp, s.lift, "lift")
    p.move_to(_offset(place, s.lift), "carry")
    p.straight(_offset(place, s.lift), -s.lift, "lower")
    p.gripper("open", "release")
    p.straight(place, s.approach, "retreat")
    return Plan(np.asarray(q0, dtype=float), tuple(p.steps))
