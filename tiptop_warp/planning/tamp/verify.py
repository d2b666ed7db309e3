"""An independent check of a pick-and-place Plan against its scene, from the plan alone: forward kinematics
of every sample and the motion checker's collision kernels, not the particle costs that produced it.

Walking the steps: at a "close" the object between the fingers (the movable object nearest the TCP) is
taken, rigidly attached at its pose relative to the TCP then; at an "open" it is left where the TCP puts it.
Every trajectory must stay inside the joint limits and be collision-free (the carried object included)
against the table and every other object where it is at that moment; the object being grasped, carried or
just released is left out of the robot's check only on the straight segments next to it (the ones whose
label names it: approach, lift, lower, retreat), where the fingers must touch it. At the end every goal
object must rest on its support: lowest point within `rest_tolerance` above the face, and its footprint
inside the face.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.planning.motion import CollisionChecker
from tiptop_warp.planning.tamp.scene_model import TampScene, footprint, held_sphere_set
from tiptop_warp.types import GoalAtom, GripperStep, Plan

NEAR_TCP = 0.06  # [m] an object whose centre is this close to the TCP at a "close" is the one grasped


@dataclasses.dataclass
class PlanCheck:
    """problems: what is wrong (empty when the plan passes); final_poses: name -> world_from_object [4, 4]."""

    problems: list
    final_poses: dict

    @property
    def ok(self) -> bool:
        return not self.problems


def _grasped(poses: dict, tcp: np.ndarray) -> str | None:
    d = {n: np.linalg.norm(T[:3, 3] - tcp[:3, 3]) for n, T in poses.items()}
    name = min(d, key=d.get) if d else None
    return name if name is not None and d[name] <= NEAR_TCP else None


def _on(scene: TampScene, poses: dict, atom: GoalAtom, tol: float) -> str:
    """"" when atom.obj rests on atom.support at `poses`, else what is wrong."""
    spec = scene.spec.object(atom.obj)
    T = poses[atom.obj]
    face = scene.support(atom.support)
    F = face.frame if face.movable is None else poses[face.movable] @ face.frame
    foot, below = footprint(spec)
    local = (np.linalg.inv(F) @ (T @ np.c_[foot, np.ones(len(foot))].T)).T[:, :3]
    height = T[2, 3] - below - F[2, 3]
    if not -tol <= height <= tol + 0.01:
        return f"{atom}: its lowest point is {height * 1e3:.1f} mm above the support face"
    if face.round:
        outside = np.linalg.norm(local[:, :2], axis=1) > face.half[0] + tol
    else:
        outside = (np.abs(local[:, :2]) > face.half + tol).any(axis=1)
    if outside.any():
        return f"{atom}: its footprint leaves the support face"
    return ""


def walk(robot, scene: TampScene, plan: Plan):
    """The plan's trajectories with the world as the plan leaves it: yields (step, poses, held, tcp_from_held)
    per TrajectoryStep (poses: name -> world_from_object at the step's start; held: the carried object's name
    or None, rigid with the TCP at tcp_from_held [4, 4]); the last item is (None, final poses, None, None)."""
    poses = {m.spec.name: m.spec.world_from_object.copy() for m in scene.movable}
    held, tcp_from_obj, q = None, None, plan.q_init
    for step in plan.steps:
        if isinstance(step, GripperStep):
            tcp = robot.tcp_pose(q, check_limits=False)[0]
            if step.action == "close":
                held = _grasped(poses, tcp)
                tcp_from_obj = None if held is None else np.linalg.inv(tcp) @ poses[held]
            elif held is not None:
                poses[held] = tcp @ tcp_from_obj
                held = None
            continue
        yield step, dict(poses), held, tcp_from_obj
        q = step.positions[-1]
    yield None, poses, None, None


def verify_plan(robot, scene: TampScene, plan: Plan, goal, *, margin: float = 0.0,
                rest_tolerance: float = 2e-3) -> PlanCheck:
    """Check `plan` (see the module docstring); robot: the planning model."""
    from tiptop_warp.errors import TiptopError
    from tiptop_warp.plan_json import check_plan_limits

    problems = []
    try:
        check_plan_limits(plan, robot.joint_limits)
    except TiptopError as e:
        problems.append(f"limits: {e}")
    for step, poses, held, tcp_from_obj in walk(robot, scene, plan):
        if step is None:
            break
        near = next((n for n in poses if n in step.label.split()), None)
        skip = (near,) if near and step.label.split()[0] in ("approach", "lift", "lower", "retreat") else ()
        world = scene.world_at(poses, without=tuple({*skip, *(() if held is None else (held,))}))
        if held is not None and step.label.split()[0] != "lift":
            world = world.with_attached(held_sphere_set(scene.movable[scene.index(held)], tcp_from_obj))
        check = CollisionChecker(robot, world, margin=margin).check_paths([step.positions], exact=True)
        if not check.valid[0]:
            problems.append(f"{step.label!r}: in collision (clearance {check.clearance[0] * 1e3:.1f} mm)")
    for atom in goal:
        why = _on(scene, poses, atom, rest_tolerance)
        if why:
            problems.append(why)
    return PlanCheck(problems, poses)
