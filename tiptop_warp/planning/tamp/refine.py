"""A satisfying particle into an executable Plan: per move, a collision-free transit to the pre-grasp, a
straight approach along the gripper axis, close, a straight lift, a collision-free carry (the object attached
to the TCP) to above the release, a straight lowering, open, a straight retreat along the gripper axis.

Transits and carries come from `plan_motion` in the scene as it is at that moment (objects moved earlier are
where they were released); straight segments from `approach_retreat` (IK along the line, collision-checked);
all Ruckig-timed. Any failure raises RefinementError naming the move and the motion, so the planner can fall
through to the next particle.
"""

from __future__ import annotations

import numpy as np

from tiptop_warp.errors import MotionPlanningError, TiptopError
from tiptop_warp.planning.motion import plan_motion
from tiptop_warp.planning.motion.cartesian import approach_retreat
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.particles import grasp_targets
from tiptop_warp.planning.tamp.placements import yaw_pose
from tiptop_warp.planning.tamp.scene_model import TampScene, held_sphere_set
from tiptop_warp.planning.tamp.skeleton import Skeleton
from tiptop_warp.types import GripperStep, Plan, TrajectoryStep

TRANSIT_CLEARANCE = 0.02  # [m] kept by transits and carries where they can (a tracked arm strays 1-3 cm)
# [m] the opened fingers keep from everything but the released object, from the release on, where some particle
# allows it (planner._try_refine falls back to 0): the sphere model of a finger and the tracked wrist are a few mm
# off, and a finger opening against a bowl's wall wedges the hand
RELEASE_CLEARANCE = 0.004


class RefinementError(MotionPlanningError):
    """A satisfying particle could not be turned into collision-free motions; the message says where."""


class _Refiner:
    def __init__(self, robot, scene: TampScene, q_start: np.ndarray, config: TampConfig, seed: int,
                 release_clearance: float):
        self.robot, self.scene, self.cfg, self.seed = robot, scene, config, seed
        self.release_clearance = release_clearance
        self.q = np.asarray(q_start, dtype=float)
        self.poses = {m.spec.name: m.spec.world_from_object for m in scene.movable}
        self.steps: list[TrajectoryStep | GripperStep] = []

    def _timing(self) -> dict:
        return {"speed_scale": self.cfg.speed_scale, "dt": self.cfg.dt}

    def transit(self, world, q_goal: np.ndarray, label: str) -> None:
        """A collision-free motion to q_goal keeping TRANSIT_CLEARANCE from everything where one exists (the
        executed arm lags its plan by up to a few centimetres in fast motions), else any collision-free one."""
        for margin in (TRANSIT_CLEARANCE, 0.0):
            try:
                res = plan_motion(self.robot, world, self.q, q_goal, planner="auto", seed=self.seed, label=label,
                                  time_budget=5.0 if margin == 0.0 else 2.0, margin=margin, **self._timing())
                break
            except MotionPlanningError:
                if margin == 0.0:
                    raise
        self._append(res.trajectory)

    def line(self, world, q: np.ndarray, distance: float, direction: str, label: str, *,
             towards: bool, margin: float = 0.0) -> tuple[np.ndarray, TrajectoryStep]:
        """Straight TCP segment ending at q (towards) or starting at q: (its other end [rad], the timed step)."""
        res = approach_retreat(self.robot, world, q, distance, direction, towards_q=towards, label=label,
                               margin=margin, **self._timing())
        if towards:
            return res.trajectory.positions[0], res.trajectory
        return res.trajectory.positions[-1], res.trajectory

    def _append(self, traj: TrajectoryStep) -> None:
        self.steps.append(traj)
        self.q = traj.positions[-1]

    def move(self, obj: str, support: str, q_pick, q_place, place, grasp: int) -> None:
        model = self.scene.movable[self.scene.index(obj)]
        tcp_from_object = np.linalg.inv(model.grasps.object_from_tcp[grasp])
        without = self.scene.world_at(self.poses, without=(obj,))
        start, approach = self.line(without, q_pick, self.cfg.approach, "-tcp_z", f"approach {obj}", towards=True)
        self.transit(self.scene.world_at(self.poses), start, f"transit to {obj}")
        self._append(approach)
        self.steps.append(GripperStep(f"grasp {obj}", "close"))
        top, lift = self.line(without, q_pick, self.cfg.lift, "world_z", f"lift {obj}", towards=False)
        self._append(lift)
        held = without.with_attached(held_sphere_set(model, tcp_from_object))
        above, lower = self.line(held, q_place, self.cfg.lift, "world_z", f"lower {obj} onto {support}", towards=True)
        self.transit(held, above, f"carry {obj}")
        self._append(lower)
        self.steps.append(GripperStep(f"release {obj}", "open"))
        self.poses[obj] = yaw_pose(*place, model.spec.world_from_object[:3, :3])
        self._append(self.retreat(obj, q_place))

    def retreat(self, obj: str, q_place: np.ndarray) -> TrajectoryStep:
        """The retreat from a released object, `release_clearance` from everything else."""
        world = self.scene.world_at(self.poses, without=(obj,))
        return self.line(world, q_place, self.cfg.approach, "-tcp_z", f"retreat from {obj}", towards=False,
                         margin=self.release_clearance)[1]


SNAP_POSITION, SNAP_ROTATION = 5e-4, 5e-3  # [m], [rad]: how close snapped configurations reach their targets


def snap(robot, scene: TampScene, skeleton: Skeleton, q: np.ndarray, place: np.ndarray, grasp: np.ndarray,
         config: TampConfig) -> np.ndarray:
    """The particle's configurations [2M, dof] moved onto their exact grasp targets (IK started from each; a
    satisfying particle is within the 5 mm tolerance, so this is a small step), where IK converges; the
    carried object then sits in the hand as planned."""
    targets = grasp_targets(scene, skeleton, place[None], grasp[None])[0]
    ik = robot.ik(targets, q_init=q, num_seeds=1, max_iters=50, pos_tol=SNAP_POSITION, rot_tol=SNAP_ROTATION,
                  limit_margin=config.limit_margin)
    return np.where(ik.success[:, None], ik.q, q)


def refine(robot, scene: TampScene, skeleton: Skeleton, q: np.ndarray, place: np.ndarray, grasp: np.ndarray,
           q_start: np.ndarray, config: TampConfig, *, seed: int = 0,
           release_clearance: float = RELEASE_CLEARANCE) -> Plan:
    """The Plan of one particle.

    Args:
        q: its configurations [2M, dof] [rad] (pick and release of each move); place: its placements [M, 4]
            (x, y, z [m], yaw [rad]); grasp: its grasp index per move [M]; q_start: where the robot is [rad].
        release_clearance: [m] kept by each retreat from everything but the released object.

    Raises:
        RefinementError: a transit, carry or straight segment could not be planned (the message names it).
    """
    q = snap(robot, scene, skeleton, q, place, grasp, config)
    r = _Refiner(robot, scene, q_start, config, seed, release_clearance)
    for m, mv in enumerate(skeleton.moves):
        try:
            r.move(mv.obj, mv.support, q[2 * m], q[2 * m + 1], place[m], int(grasp[m]))
        except TiptopError as e:
            raise RefinementError(f"move {m + 1} ({mv.obj} onto {mv.support}): {e}") from e
    return Plan(np.asarray(q_start, dtype=float), tuple(r.steps))
