"""MoveIt planning-scene and MotionPlanRequest YAML (the format of the MotionBenchMaker problem sets).

Both YAML forms MoveIt writes are read: mappings (`position: {x: .., y: .., z: ..}`, `orientation: {x, y, z,
w}`) and the flow lists of MoveIt's own serialization and the published MotionBenchMaker files (`position: [x,
y, z]`, `orientation: [x, y, z, w]`; `translation` / `rotation` of a transform the same). Quaternions are
normalized on load.

Planning scene:
- `world.collision_objects[*]`: `id`, optional `pose` (the object's own pose; its primitive poses are then
  relative to it, as in MoveIt since Noetic), `primitives[*]` with `type` (box, sphere, cylinder, as names or
  SolidPrimitive codes 1, 2, 3) and `dimensions` (box [x, y, z], sphere [radius], cylinder [height, radius],
  metres), `primitive_poses[*]`; `header.frame_id` names the frame the poses are in.
- `fixed_frame_transforms[*]` (`child_frame_id` in the parent `header.frame_id`) are read: an object whose
  `header.frame_id` is one of them is moved by it. Any other frame (empty, the planning frame, the robot's base
  link or "world") is the robot's base frame.
- Deliberately ignored: `robot_state` (the scene's recorded robot state: the request's `start_state` is the
  query), `allowed_collision_matrix` (the robot's self-collision pairs come from its own collision model; the
  published matrices allow only pairs between robot links), `name`, `robot_model_name`, `is_diff`.

Motion plan request: `start_state.joint_state.name / position` and `goal_constraints[0].joint_constraints[*]
.joint_name / position`, returned in the robot's arm-joint order. Finger joints of the start state set the
gripper opening of the query (the sum of the finger joints, clamped to the robot's range); joints the robot
does not know, and a joint listed twice, are errors. `multi_dof_joint_state`, `workspace_parameters`,
`planner_id`, scaling factors and planning time are ignored (the benchmark sets its own budget).
"""

from __future__ import annotations

import dataclasses
import os

import numpy as np
import yaml

from tiptop_warp.errors import InputError, MoveItFormatError, short
from tiptop_warp.kernels.poses import matrix_to_pose7, pose7_to_matrix
from tiptop_warp.planning.world import Box, Cylinder, PlanningWorld, Sphere, SphereSet

PRIMITIVE_CODES = {1: "box", 2: "sphere", 3: "cylinder", 4: "cone"}
DIMENSIONS = {"box": 3, "sphere": 1, "cylinder": 2}


# ---------------------------------------------------------------------------- reading
def _read(source, what: str) -> dict:
    """A YAML mapping from a path (a str without a newline, or os.PathLike), YAML text, or a parsed mapping."""
    if isinstance(source, dict):
        return source
    text, where = source, "<string>"
    if isinstance(source, os.PathLike) or (isinstance(source, str) and "\n" not in source):
        where = os.fspath(source)
        try:
            with open(where, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise MoveItFormatError(f"{what}: cannot read {where} ({e.strerror or e})") from None
        except UnicodeDecodeError:
            raise MoveItFormatError(f"{what} {where}: not a text file (not UTF-8)") from None
    elif not isinstance(source, str):
        raise MoveItFormatError(f"{what}: expected a path, YAML text or a mapping, got {type(source).__name__}")
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise MoveItFormatError(f"{what} {where}: not valid YAML ({str(e)[:200]})") from None
    except RecursionError:
        raise MoveItFormatError(f"{what} {where}: nested too deeply") from None
    if not isinstance(data, dict):
        raise MoveItFormatError(f"{what} {where}: expected a YAML mapping at the top level, got {type(data).__name__}")
    return data


def _get(d, key: str, where: str, kind=None, default=...):
    if not isinstance(d, dict):
        raise MoveItFormatError(f"{where}: expected a mapping, got {type(d).__name__}")
    if key not in d or d[key] is None:
        if default is not ...:
            return default
        raise MoveItFormatError(f"{where}: missing field '{key}'")
    v = d[key]
    if kind is not None and not isinstance(v, kind):
        raise MoveItFormatError(f"{where}.{key}: expected {getattr(kind, '__name__', kind)}, got {type(v).__name__}")
    return v


def _number(v, where: str) -> float:
    try:
        x = float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else None
    except OverflowError:  # an int too large for a float
        x = None
    if x is None or not np.isfinite(x):
        raise MoveItFormatError(f"{where}: expected a finite number, got {short(v)}")
    return x


def _vector(v, keys: str, where: str) -> np.ndarray:
    """A geometry_msgs vector / point / quaternion as a mapping ({x: .., y: ..}) or a flow list ([x, y, ..])."""
    if isinstance(v, dict):
        return np.array([_number(_get(v, k, where), f"{where}.{k}") for k in keys])
    if isinstance(v, list):
        if len(v) != len(keys):
            raise MoveItFormatError(f"{where}: expected {len(keys)} values [{', '.join(keys)}], got {len(v)}")
        return np.array([_number(x, f"{where}[{i}]") for i, x in enumerate(v)])
    raise MoveItFormatError(f"{where}: expected a mapping or a list of {len(keys)} numbers, got {type(v).__name__}")


def _matrix(position: np.ndarray, quat_xyzw: np.ndarray, where: str) -> np.ndarray:
    """4x4 pose of a position and an (unnormalized) quaternion xyzw; a zero quaternion is an error."""
    if np.linalg.norm(quat_xyzw) < 1e-9:
        raise MoveItFormatError(f"{where}: zero quaternion")
    return pose7_to_matrix(np.concatenate([position, quat_xyzw]))


IDENTITY_XYZW = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}


def _pose(d, where: str) -> np.ndarray:
    """A geometry_msgs/Pose (position, orientation; missing orientation = identity) -> 4x4 matrix."""
    pos = _vector(_get(d, "position", where), "xyz", f"{where}.position")
    quat = _vector(_get(d, "orientation", where, default=IDENTITY_XYZW), "xyzw", f"{where}.orientation")
    return _matrix(pos, quat, f"{where}.orientation")


def _transform(d, where: str) -> np.ndarray:
    """A geometry_msgs/Transform (translation, rotation) -> 4x4 matrix."""
    pos = _vector(_get(d, "translation", where), "xyz", f"{where}.translation")
    quat = _vector(_get(d, "rotation", where, default=IDENTITY_XYZW), "xyzw", f"{where}.rotation")
    return _matrix(pos, quat, f"{where}.rotation")


def _frame_id(d) -> str:
    header = d.get("header") if isinstance(d, dict) else None
    frame = header.get("frame_id", "") if isinstance(header, dict) else ""
    return str(frame or "").lstrip("/")


def _fixed_frames(data: dict) -> dict[str, np.ndarray]:
    """child_frame_id -> base_from_child of the scene's fixed_frame_transforms (parents resolved in order)."""
    frames: dict[str, np.ndarray] = {}
    for i, ft in enumerate(_get(data, "fixed_frame_transforms", "planning scene", list, default=[])):
        where = f"fixed_frame_transforms[{i}]"
        child = str(_get(ft, "child_frame_id", where)).lstrip("/")
        T = _transform(_get(ft, "transform", where), f"{where}.transform")
        frames[child] = frames.get(_frame_id(ft), np.eye(4)) @ T
    return frames


def load_planning_scene(source) -> PlanningWorld:
    """A MoveIt planning-scene YAML (path, YAML text or parsed mapping) as a PlanningWorld.

    Objects with one primitive keep their id as the obstacle name; primitive k of a multi-primitive object is
    named "id/k". Raises MoveItFormatError naming the offending field (unknown primitive type, wrong number of
    dimensions, meshes or planes, which are not supported).
    """
    data = _read(source, "planning scene")
    frames = _fixed_frames(data)
    world = _get(data, "world", "planning scene", dict, default={})
    objects = _get(world, "collision_objects", "world", list, default=[])
    obstacles = []
    for i, obj in enumerate(objects):
        where = f"world.collision_objects[{i}]"
        oid = str(_get(obj, "id", where, default=f"object_{i}"))
        where = f"{where} ({oid if len(oid) <= 40 else short(oid)})"
        for unsupported in ("meshes", "planes"):
            if _get(obj, unsupported, where, list, default=[]):
                raise MoveItFormatError(f"{where}: {unsupported} are not supported (only box, sphere, cylinder)")
        prims = _get(obj, "primitives", where, list, default=[])
        poses = _get(obj, "primitive_poses", where, list, default=[])
        if len(prims) != len(poses):
            raise MoveItFormatError(f"{where}: {len(prims)} primitives but {len(poses)} primitive_poses")
        base = frames.get(_frame_id(obj), np.eye(4))
        if obj.get("pose") is not None:
            base = base @ _pose(obj["pose"], f"{where}.pose")
        for k, (prim, pose) in enumerate(zip(prims, poses)):
            pw = f"{where}.primitives[{k}]"
            kind = _get(prim, "type", pw)
            kind = PRIMITIVE_CODES.get(kind, kind) if isinstance(kind, int) else str(kind).lower()
            if kind not in DIMENSIONS:
                raise MoveItFormatError(f"{pw}: unknown primitive type {short(prim['type'])} "
                                        f"(supported: {', '.join(DIMENSIONS)})")
            dims = _get(prim, "dimensions", pw, list)
            if len(dims) != DIMENSIONS[kind]:
                raise MoveItFormatError(f"{pw}: a {kind} needs {DIMENSIONS[kind]} dimensions, got {len(dims)}")
            dims = [_number(v, f"{pw}.dimensions") for v in dims]
            if min(dims) <= 0:
                raise MoveItFormatError(f"{pw}: dimensions must be > 0, got {dims}")
            T = base @ _pose(pose, f"{where}.primitive_poses[{k}]")
            name = oid if len(prims) == 1 else f"{oid}/{k}"
            if kind == "box":
                obstacles.append(Box(name, T, dims))
            elif kind == "sphere":
                obstacles.append(Sphere(name, T[:3, 3], dims[0]))
            else:
                obstacles.append(Cylinder(name, T, radius=dims[1], height=dims[0]))
    try:
        return PlanningWorld(tuple(obstacles))
    except InputError as e:
        raise MoveItFormatError(f"planning scene: {e}") from None


@dataclasses.dataclass(frozen=True)
class MotionPlanRequest:
    """A joint-space query read from a MotionPlanRequest.

    Attributes:
        q_start, q_goal: arm joint positions [rad], shape [dof], in `robot.joint_names` order.
        gripper_opening: the start state's finger opening [m] (sum of its finger joints, clamped to the robot's
            range), or None when the start state names no finger joint.
    """

    q_start: np.ndarray
    q_goal: np.ndarray
    gripper_opening: float | None = None

    def __iter__(self):  # q_start, q_goal = request
        return iter((self.q_start, self.q_goal))


def load_motion_plan_request(source, robot) -> MotionPlanRequest:
    """The query of a MotionPlanRequest YAML (path, YAML text or parsed mapping).

    Raises MoveItFormatError for a missing field, a joint name the robot does not have, a joint listed twice,
    an arm joint missing from the start state or the goal constraints, or mismatched name / position lengths.
    """
    data = _read(source, "motion plan request")
    known = {n for n in robot.tree.joint_names if n}
    js = _get(_get(data, "start_state", "request", dict), "joint_state", "start_state", dict)
    names = _get(js, "name", "start_state.joint_state", list)
    positions = _get(js, "position", "start_state.joint_state", list)
    if len(names) != len(positions):
        raise MoveItFormatError(f"start_state.joint_state: {len(names)} names but {len(positions)} positions")
    start = _by_name(names, positions, known, "start_state.joint_state", robot.name)
    goals = _get(data, "goal_constraints", "request", list)
    if not goals:
        raise MoveItFormatError("request: goal_constraints is empty")
    jcs = _get(goals[0], "joint_constraints", "goal_constraints[0]", list)
    where = "goal_constraints[0].joint_constraints"
    g_names = [_get(jc, "joint_name", f"{where}[{i}]") for i, jc in enumerate(jcs)]
    g_pos = [_get(jc, "position", f"{where}[{i}]") for i, jc in enumerate(jcs)]
    goal = _by_name(g_names, g_pos, known, where, robot.name)
    fingers = [start[n] for n in robot.config.finger_joints if n in start]
    opening = None
    if fingers:  # each finger joint travels half the opening; clamp to what the gripper can do
        opening = float(np.clip(2.0 * np.mean(fingers), 0.0, robot.config.gripper_max_opening))
    return MotionPlanRequest(_arm(start, robot, "start_state.joint_state"), _arm(goal, robot, where), opening)


def _by_name(names, positions, known: set, where: str, robot_name: str) -> dict[str, float]:
    values: dict[str, float] = {}
    for n, p in zip(names, positions):
        if not isinstance(n, str):
            raise MoveItFormatError(f"{where}: joint names must be strings, got {type(n).__name__}")
        if n not in known:
            raise MoveItFormatError(f"{where}: unknown joint {n[:80]!r} (robot {robot_name} has {sorted(known)})")
        if n in values:
            raise MoveItFormatError(f"{where}: joint {n!r} is listed twice")
        values[n] = _number(p, f"{where} {n}")
    return values


def _arm(values: dict[str, float], robot, where: str) -> np.ndarray:
    missing = [n for n in robot.joint_names if n not in values]
    if missing:
        raise MoveItFormatError(f"{where}: missing joint(s) {missing}")
    return np.array([values[n] for n in robot.joint_names])


# ---------------------------------------------------------------------------- writing
def _r(x) -> float:
    return round(float(x), 6)


def _pose_dict(T: np.ndarray) -> dict:
    x, y, z, qx, qy, qz, qw = matrix_to_pose7(T)
    return {"position": {"x": _r(x), "y": _r(y), "z": _r(z)},
            "orientation": {"x": _r(qx), "y": _r(qy), "z": _r(qz), "w": _r(qw)}}


def dump_planning_scene(world: PlanningWorld, *, name: str = "scene", frame: str = "panda_link0",
                        robot_model: str = "panda") -> str:
    """A PlanningWorld as MoveIt planning-scene YAML (sphere sets become one object of sphere primitives)."""
    objects = []
    for o in world.obstacles:
        if isinstance(o, Box):
            prims, poses = [{"type": "box", "dimensions": [_r(v) for v in o.size]}], [_pose_dict(o.pose)]
        elif isinstance(o, Sphere):
            T = np.eye(4)
            T[:3, 3] = o.centre
            prims, poses = [{"type": "sphere", "dimensions": [_r(o.radius)]}], [_pose_dict(T)]
        elif isinstance(o, Cylinder):
            prims, poses = [{"type": "cylinder", "dimensions": [_r(o.height), _r(o.radius)]}], [_pose_dict(o.pose)]
        elif isinstance(o, SphereSet):
            prims = [{"type": "sphere", "dimensions": [_r(r)]} for r in o.radii]
            poses = []
            for c in o.centres:
                T = np.eye(4)
                T[:3, 3] = c
                poses.append(_pose_dict(T))
        else:
            raise InputError(f"cannot write obstacle {o.name!r} of type {type(o).__name__}")
        objects.append({"header": {"frame_id": frame}, "id": o.name, "primitives": prims, "primitive_poses": poses})
    scene = {"name": name, "robot_model_name": robot_model,
             "fixed_frame_transforms": [{"header": {"frame_id": frame}, "child_frame_id": frame,
                                         "transform": {"translation": {"x": 0.0, "y": 0.0, "z": 0.0},
                                                       "rotation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}}],
             "world": {"collision_objects": objects}, "is_diff": False}
    return yaml.safe_dump(scene, sort_keys=False, default_flow_style=None, width=120)


def dump_motion_plan_request(robot, q_start, q_goal, *, group: str = "panda_arm", frame: str = "panda_link0",
                             planning_time: float = 5.0) -> str:
    """A (q_start, q_goal) query as MoveIt MotionPlanRequest YAML with joint constraints."""
    qs, qg = np.asarray(q_start, dtype=float), np.asarray(q_goal, dtype=float)
    req = {
        "group_name": group,
        "allowed_planning_time": float(planning_time),
        "num_planning_attempts": 1,
        "max_velocity_scaling_factor": 1.0,
        "max_acceleration_scaling_factor": 1.0,
        "start_state": {"joint_state": {"header": {"frame_id": frame}, "name": list(robot.joint_names),
                                        "position": [_r(v) for v in qs]}},
        "goal_constraints": [{"name": "", "joint_constraints": [
            {"joint_name": n, "position": _r(v), "tolerance_above": 0.001, "tolerance_below": 0.001, "weight": 1.0}
            for n, v in zip(robot.joint_names, qg)]}],
    }
    return yaml.safe_dump(req, sort_keys=False, default_flow_style=None, width=120)
