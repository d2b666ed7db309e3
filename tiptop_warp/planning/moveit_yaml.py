"""MoveIt planning-scene and MotionPlanRequest YAML (the format of the MotionBenchMaker problem sets).

Planning scene: `world.collision_objects[*]` with `id`, optional `pose` (the object's own pose; its primitive
poses are then relative to it, as in MoveIt since Noetic), `primitives[*]` with `type` (box, sphere, cylinder,
as names or SolidPrimitive codes 1, 2, 3) and `dimensions` (box [x, y, z], sphere [radius], cylinder
[height, radius], metres), and `primitive_poses[*]` with `position` {x, y, z} and `orientation` {x, y, z, w}.
Every frame is taken to be the robot's base frame: `header.frame_id` and `fixed_frame_transforms` are ignored.
Motion plan request: `start_state.joint_state.name / position` and `goal_constraints[0].joint_constraints[*]
.joint_name / position`, returned in the robot's arm-joint order; other joints the robot knows (fingers) are
ignored, joints it does not know are an error.
"""

from __future__ import annotations

import os

import numpy as np
import yaml

from tiptop_warp.errors import InputError, MoveItFormatError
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
            with open(where) as f:
                text = f.read()
        except OSError as e:
            raise MoveItFormatError(f"{what}: cannot read {where} ({e.strerror})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise MoveItFormatError(f"{what} {where}: not valid YAML ({e})") from None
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
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
        raise MoveItFormatError(f"{where}: expected a finite number, got {v!r}")
    return float(v)


def _pose(d, where: str) -> np.ndarray:
    """A geometry_msgs/Pose mapping -> 4x4 matrix (missing orientation = identity)."""
    p = _get(d, "position", where, dict)
    pos = [_number(_get(p, k, f"{where}.position"), f"{where}.position.{k}") for k in "xyz"]
    o = _get(d, "orientation", where, dict, default={"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0})
    q = np.array([_number(_get(o, k, f"{where}.orientation"), f"{where}.orientation.{k}") for k in "xyzw"])
    n = np.linalg.norm(q)
    if n < 1e-9:
        raise MoveItFormatError(f"{where}.orientation: zero quaternion")
    x, y, z, w = q / n
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    T[:3, 3] = pos
    return T


def load_planning_scene(source) -> PlanningWorld:
    """A MoveIt planning-scene YAML (path, YAML text or parsed mapping) as a PlanningWorld.

    Objects with one primitive keep their id as the obstacle name; primitive k of a multi-primitive object is
    named "id/k". Raises MoveItFormatError naming the offending field (unknown primitive type, wrong number of
    dimensions, meshes or planes, which are not supported).
    """
    data = _read(source, "planning scene")
    world = _get(data, "world", "planning scene", dict, default={})
    objects = _get(world, "collision_objects", "world", list, default=[])
    obstacles = []
    for i, obj in enumerate(objects):
        where = f"world.collision_objects[{i}]"
        oid = str(_get(obj, "id", where, default=f"object_{i}"))
        where = f"{where} ({oid})"
        for unsupported in ("meshes", "planes"):
            if _get(obj, unsupported, where, list, default=[]):
                raise MoveItFormatError(f"{where}: {unsupported} are not supported (only box, sphere, cylinder)")
        prims = _get(obj, "primitives", where, list, default=[])
        poses = _get(obj, "primitive_poses", where, list, default=[])
        if len(prims) != len(poses):
            raise MoveItFormatError(f"{where}: {len(prims)} primitives but {len(poses)} primitive_poses")
        base = _pose(obj["pose"], f"{where}.pose") if obj.get("pose") is not None else np.eye(4)
        for k, (prim, pose) in enumerate(zip(prims, poses)):
            pw = f"{where}.primitives[{k}]"
            kind = _get(prim, "type", pw)
            kind = PRIMITIVE_CODES.get(kind, kind) if isinstance(kind, int) else str(kind).lower()
            if kind not in DIMENSIONS:
                raise MoveItFormatError(f"{pw}: unknown primitive type {prim['type']!r} "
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


def load_motion_plan_request(source, robot) -> tuple[np.ndarray, np.ndarray]:
    """(q_start, q_goal) [rad], each shape [dof] in `robot.joint_names` order, from a MotionPlanRequest YAML.

    Raises MoveItFormatError for a missing field, a joint name the robot does not have, an arm joint missing
    from the start state or the goal constraints, or mismatched name / position lengths.
    """
    data = _read(source, "motion plan request")
    known = {n for n in robot.tree.joint_names if n}
    js = _get(_get(data, "start_state", "request", dict), "joint_state", "start_state", dict)
    names = _get(js, "name", "start_state.joint_state", list)
    positions = _get(js, "position", "start_state.joint_state", list)
    if len(names) != len(positions):
        raise MoveItFormatError(f"start_state.joint_state: {len(names)} names but {len(positions)} positions")
    start = _by_name(names, positions, known, robot, "start_state.joint_state")
    goals = _get(data, "goal_constraints", "request", list)
    if not goals:
        raise MoveItFormatError("request: goal_constraints is empty")
    jcs = _get(goals[0], "joint_constraints", "goal_constraints[0]", list)
    g_names = [str(_get(jc, "joint_name", f"goal_constraints[0].joint_constraints[{i}]")) for i, jc in enumerate(jcs)]
    g_pos = [_get(jc, "position", f"goal_constraints[0].joint_constraints[{i}]") for i, jc in enumerate(jcs)]
    goal = _by_name(g_names, g_pos, known, robot, "goal_constraints[0].joint_constraints")
    return start, goal


def _by_name(names, positions, known: set, robot, where: str) -> np.ndarray:
    values = {}
    for n, p in zip(names, positions):
        n = str(n)
        if n not in known:
            raise MoveItFormatError(f"{where}: unknown joint {n!r} (robot {robot.name} has {sorted(known)})")
        values[n] = _number(p, f"{where} {n}")
    missing = [n for n in robot.joint_names if n not in values]
    if missing:
        raise MoveItFormatError(f"{where}: missing joint(s) {missing}")
    return np.array([values[n] for n in robot.joint_names])


# ---------------------------------------------------------------------------- writing
def _r(x) -> float:
    return round(float(x), 6)


def _pose_dict(T: np.ndarray) -> dict:
    from tiptop_warp.planning.world import _pose7

    x, y, z, qx, qy, qz, qw = _pose7(T)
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
