"""Known-pose pick-and-place plans: IK at a handful of top-down TCP poses, straight Cartesian approach /
lift / lower segments, Ruckig timing. The baseline the particle planner is compared against, and the plan
generator of the scripted scenarios until that planner lands.

Given a PlanningWorld, the two free-space moves (to the pre-grasp pose, and carrying the object to the
pre-place pose with it attached to the TCP) are collision-free motions from `plan_motion`; the short
vertical segments next to the object and the support are straight TCP lines that are not checked (the
fingers must come close to the object there).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import TiptopError
from tiptop_warp.planning.tamp.goal import GoalError
from tiptop_warp.planning.tamp.scene_model import obstacles
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.planning.world import PlanningWorld, SphereSet, box_spheres
from tiptop_warp.robot import Robot
from tiptop_warp.scene import ObjectSpec, SceneSpec
from tiptop_warp.types import GoalAtom, GripperStep, Plan, TrajectoryStep

TOP_DOWN = np.diag([1.0, -1.0, -1.0])  # TCP z axis pointing down, fingers closing along world y
PLACE_CLEARANCE = 0.005  # [m] gap between the object's bottom and the support when the gripper opens


class UnreachableError(TiptopError):
    """No IK solution for a pose the plan needs; the message names it."""


@dataclasses.dataclass(frozen=True)
class PickPlaceSettings:
    """approach: height of the pre-grasp / pre-place pose above the grasp / place pose [m]; lift: how far
    the object is raised after the grasp [m]; cartesian_step: spacing of the IK points on straight TCP
    segments [m]; speed_scale: fraction of the joint limits; dt: plan sample period [s] (TiPToP uses 0.02);
    limit_margin: how far inside the position limits the IK answers stay [rad]."""

    approach: float = 0.10
    lift: float = 0.15
    limit_margin: float = 0.02  # [rad] IK answers stay this far inside the joint limits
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
    IK_ALTERNATIVES = 6  # pre-pose IK solutions tried until the straight segment below it is clear

    def __init__(self, robot: Robot, q0: np.ndarray, settings: PickPlaceSettings, world: PlanningWorld | None):
        self.robot, self.s, self.world = robot, settings, world
        self.q = np.asarray(q0, dtype=float)
        self.steps: list[TrajectoryStep | GripperStep] = []

    def _ik(self, T: np.ndarray, what: str, q_near: np.ndarray | None, seed: int = 0) -> np.ndarray:
        res = self.robot.ik(T, q_init=q_near, num_seeds=16, seed=seed, limit_margin=self.s.limit_margin)
        if not res.success[0]:
            raise UnreachableError(f"no IK solution for the {what} pose at {np.round(T[:3, 3], 3).tolist()} m "
                                   f"(best error {res.pos_err[0] * 1e3:.1f} mm, {res.rot_err[0]:.3f} rad)")
        return res.q[0]

    def _line(self, q_from: np.ndarray, T_from: np.ndarray, dz: float, label: str) -> np.ndarray:
        """Vertical straight TCP segment of length |dz| [m] from T_from as chained IK points, from q_from."""
        n = max(2, int(np.ceil(abs(dz) / self.s.cartesian_step)) + 1)
        path = [q_from]
        for z in np.linspace(0.0, dz, n)[1:]:
            path.append(self._ik(_offset(T_from, z), label, path[-1]))
        return np.asarray(path)

    def _clear(self, path: np.ndarray, ignore: tuple[str, ...], held: SphereSet | None = None) -> bool:
        if self.world is None:
            return True
        from tiptop_warp.planning.motion import CollisionChecker

        world = self.world
        for name in ignore:
            world = world.without_object(name)
        return CollisionChecker(self.robot, world.with_attached(held)).path_valid(path)

    def move_then_line(self, T_above: np.ndarray, dz: float, move_label: str, line_label: str, *,
                       ignore: tuple[str, ...] = (), held: SphereSet | None = None) -> None:
        """Move to T_above (collision-free, carrying `held`), then the straight segment dz below it. With a
        world, the pre-pose IK solution is chosen among restarts so the segment clears all but `ignore`."""
        for k in range(self.IK_ALTERNATIVES if self.world is not None else 1):
            q_above = self._ik(T_above, move_label, self.q if k == 0 else None, seed=k)
            line = self._line(q_above, T_above, dz, line_label)
            if self._clear(line, ignore):
                break
        else:
            raise UnreachableError(f"{line_label}: the straight segment below the {move_label} pose collides with "
                                   f"the scene for all {self.IK_ALTERNATIVES} arm configurations tried")
        self._move(q_above, move_label, held)
        self._timed(line, line_label)

    def line(self, T_from: np.ndarray, dz: float, label: str, *, ignore: tuple[str, ...] = (),
             held: SphereSet | None = None) -> None:
        """Straight segment dz from the current configuration; with a world it must clear all but `ignore`."""
        path = self._line(self.q, T_from, dz, label)
        if not self._clear(path, ignore, held):
            raise UnreachableError(f"{label}: the straight {abs(dz) * 100:.0f} cm segment collides with the scene")
        self._timed(path, label)

    def _move(self, q: np.ndarray, label: str, held: SphereSet | None) -> None:
        """Free-space move to q: collision-free with a world, else the straight joint-space line."""
        if self.world is None:
            self._timed(np.stack([self.q, q]), label)
            return
        from tiptop_warp.planning.motion import plan_motion

        res = plan_motion(self.robot, self.world.with_attached(held), self.q, q, planner="rrtc",
                          speed_scale=self.s.speed_scale, dt=self.s.dt, label=label)
        self.steps.append(res.trajectory)
        self.q = res.trajectory.positions[-1]

    def gripper(self, action: str, label: str) -> None:
        self.steps.append(GripperStep(label, action))

    def _timed(self, path: np.ndarray, label: str) -> None:
        step = time_parameterize(path, self.robot.joint_limits, speed_scale=self.s.speed_scale, dt=self.s.dt,
                                 label=label)
        self.steps.append(step)
        self.q = step.positions[-1]


def pick_and_place_plan(robot: Robot, q0, grasp: np.ndarray, place: np.ndarray,
                        settings: PickPlaceSettings = PickPlaceSettings(), *, world: PlanningWorld | None = None,
                        held: SphereSet | None = None, support: tuple[str, ...] = ()) -> Plan:
    """Plan: approach above `grasp`, descend, close, lift, carry above `place`, lower, open, retreat.

    Args:
        robot: planning model; q0: start configuration [rad].
        grasp, place: world_from_tcp at the grasp and at the release, [4, 4] (top-down poses from
            `top_down_tcp`; place is where the TCP is when the gripper opens).
        world: obstacles for the free-space moves, the object to move included; None: no checking.
        held: the moved object as spheres in the TCP frame at the grasp, named like its obstacle in `world`;
            it is attached to the TCP (and dropped from the obstacles) for the carry.
        support: obstacle names the lowering and the retreat may come close to (what the object goes on).
    """
    p = _Planner(robot, q0, settings, world)
    s = settings
    obj = (held.name,) if held is not None else ()
    p.move_then_line(_offset(grasp, s.approach), -s.approach, "approach", "descend", ignore=obj)
    p.gripper("close", "grasp")
    p.line(grasp, s.lift, "lift", ignore=obj)  # the held object starts on its support: arm only
    if world is not None and held is not None:
        p.world = world.without_object(held.name)
    p.move_then_line(_offset(place, s.lift), -s.lift, "carry", "lower", ignore=support, held=held)
    p.gripper("open", "release")
    p.line(place, s.approach, "retreat", ignore=support)
    return Plan(np.asarray(q0, dtype=float), tuple(p.steps))


# ---------------------------------------------------------------- the baseline over a scene
def grasp_pose(spec: ObjectSpec, world_from_object: np.ndarray, max_opening: float) -> np.ndarray:
    """Top-down TCP pose at the object's centre (it at `world_from_object`), fingers closing across its
    narrower horizontal side."""
    T = world_from_object
    lo, hi = spec.local_bounds()
    width_x, width_y = hi[0] - lo[0], hi[1] - lo[1]
    yaw = np.arctan2(T[1, 0], T[0, 0])
    if width_x < width_y:  # close along the object's x: turn the fingers by 90 degrees
        yaw += np.pi / 2
    if min(width_x, width_y) >= max_opening:
        raise GoalError(f"{spec.name!r} is {min(width_x, width_y) * 100:.1f} cm across its narrow side: wider than "
                        f"the gripper's {max_opening * 100:.0f} cm opening")
    yaw = (yaw + np.pi / 2) % np.pi - np.pi / 2  # the grasp is symmetric: keep the wrist turn small
    return top_down_tcp((T @ np.append(0.5 * (lo + hi), 1.0))[:3], yaw)


def place_pose(scene: SceneSpec, poses: dict, obj: str, support: str, grasp: np.ndarray) -> np.ndarray:
    """TCP pose that releases `obj` (held at its centre) just above the centre of `support`'s top face, the
    objects at `poses` (name -> world_from_object)."""
    if support == "table":
        top, xy = scene.table.top_z, poses[obj][:2, 3]
    else:
        T = poses[support]
        top = float((T @ np.array([0, 0, scene.object(support).support().z, 1.0]))[2])
        xy = T[:2, 3]
    below = -scene.object(obj).local_bounds()[0][2]
    yaw = np.arctan2(grasp[1, 0], grasp[0, 0])
    return top_down_tcp([xy[0], xy[1], top + below + PLACE_CLEARANCE], yaw)


def held_spheres(spec: ObjectSpec, world_from_object: np.ndarray, grasp: np.ndarray) -> SphereSet:
    """The object as spheres in the TCP frame at the grasp (its bounding box, covered)."""
    lo, hi = spec.local_bounds()
    centre = np.eye(4)
    centre[:3, 3] = 0.5 * (lo + hi)
    return box_spheres(spec.name, hi - lo, np.linalg.solve(grasp, world_from_object @ centre))


def scripted_plan(robot: Robot, scene: SceneSpec, q0, goal: tuple[GoalAtom, ...],
                  settings: PickPlaceSettings = PickPlaceSettings(), *, collision_free: bool = True) -> Plan:
    """One top-down pick-and-place per goal atom from the scene's object poses (perceived, or known), chained;
    with `collision_free`, the free-space moves avoid the table and the other objects (where earlier atoms put
    them) and carry the object."""
    q, steps = np.asarray(q0, dtype=float), []
    poses = {o.name: o.world_from_object for o in scene.objects}
    for atom in goal:
        spec = scene.object(atom.obj)
        grasp = grasp_pose(spec, poses[atom.obj], robot.config.gripper_max_opening)
        place = place_pose(scene, poses, atom.obj, atom.support, grasp)
        world = obstacles(scene, poses) if collision_free else None
        held = held_spheres(spec, poses[atom.obj], grasp) if collision_free else None
        support = () if atom.support == "table" else (atom.support,)
        sub = pick_and_place_plan(robot, q, grasp, place, settings, world=world, held=held, support=support)
        steps.extend(sub.steps)
        q = sub.trajectories[-1].positions[-1]
        poses[atom.obj] = place @ np.linalg.solve(grasp, poses[atom.obj])  # where the release leaves it
    return Plan(np.asarray(q0, dtype=float), tuple(steps))
