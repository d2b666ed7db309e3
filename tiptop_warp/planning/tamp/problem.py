"""Problem files: a table-top task and motion planning problem as YAML (version 1), loaded into a TampProblem.

    version: 1
    name: pick_place                                 # optional
    robot: franka_panda                              # optional; checks q_start against its joint limits
    q_start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785] # optional [rad], default the robot's home
    instruction: "put the block on the tray"         # optional
    table: {size: [0.8, 1.0, 0.04], centre_xy: [0.6, 0.0], top_z: 0.0}   # optional, TableSpec's fields
    objects:
      - {name: block, shape: box, size: [0.05, 0.05, 0.05], position: [0.5, -0.1, 0.025], yaw: 0.3}
      - {name: tray, shape: tray, size: [0.2, 0.15, 0.02], position: [0.5, 0.2, 0.01], movable: false}
    goal: [[block, tray]]                            # On(object, support); support: an object or "table"

Objects: shape box / tray [x, y, z] (a tray's z is its rim height), cylinder [radius, height], sphere
[radius], mesh (`mesh: FILE` relative to the problem file, optional `scale`, no size); `position` is the
centre of the bounding box in the robot base frame [m]; `yaw` [rad] about +z or `quaternion` [w, x, y, z]
(normalized on load); `movable` (default true; false = fixed); `colour`, `category`, `mass`, `friction`,
`texture`. Objects must rest on the table or on another object (scene.validate_layout). Every bad field is a
ProblemFileError naming the file and the field path.
"""

from __future__ import annotations

import dataclasses
import os

import numpy as np

from tiptop_warp.errors import SceneError, short
from tiptop_warp.planning.tamp import problem_fields as f
from tiptop_warp.planning.tamp.goal import GoalError, check_goal
from tiptop_warp.planning.tamp.problem_fields import ProblemFileError
from tiptop_warp.planning.tamp.problem_write import problem_to_dict
from tiptop_warp.planning.tamp.rotations import quaternion_matrix, yaw_matrix
from tiptop_warp.scene import ObjectSpec, SceneSpec, TableSpec
from tiptop_warp.types import GoalAtom

__all__ = ["GoalError", "ProblemFileError", "TampProblem", "check_goal", "load_problem", "problem_from_dict",
           "problem_to_dict"]

VERSION = f.VERSION
DEFAULT_ROBOT = "franka_panda"
TOP_REQUIRED, TOP_OPTIONAL = ("version", "objects", "goal"), ("name", "robot", "q_start", "instruction", "table")
TABLE_KEYS = ("size", "centre_xy", "top_z", "texture", "colour", "friction")
OBJECT_REQUIRED = ("name", "shape", "position")
OBJECT_OPTIONAL = ("size", "yaw", "quaternion", "movable", "colour", "category", "mass", "friction", "texture",
                   "mesh", "scale")
SIZES = {"box": "[x, y, z]", "tray": "[x, y, rim height]", "cylinder": "[radius, height]", "sphere": "[radius]"}


@dataclasses.dataclass(frozen=True)
class TampProblem:
    """A planning problem: the scene, the goal and where the robot starts.

    Attributes:
        scene: table + objects (a problem file's `movable: false` is ObjectSpec.static=True); its robot_q0 is
            q_start. goal: On(object, support) atoms, checked by check_goal.
        q_start: start configuration [rad], shape [7], or None for the robot's home.
        instruction: the task in words; name: the problem's name; source: the file it came from, "" if built
            in code.
        grasps: optional grasp candidates per object name (grasps.GraspCandidates, e.g. perceived ones), used
            instead of those the planner derives from the object's shape; objects not named keep the latter.
    """

    scene: SceneSpec
    goal: tuple[GoalAtom, ...]
    q_start: np.ndarray | None = None
    instruction: str = ""
    name: str = ""
    source: str = ""
    grasps: dict | None = None


def load_problem(path: str) -> TampProblem:
    """Read a problem file (YAML); mesh paths in it are relative to its folder.

    Raises:
        ProblemFileError: the file is missing, not YAML (with the line), or has a bad field (with its path).
    """
    where = str(path)
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except OSError as e:
        raise ProblemFileError(f"{where}: cannot read the problem file ({e.strerror or e})") from None
    except UnicodeDecodeError:
        raise ProblemFileError(f"{where}: not a text file (not UTF-8)") from None
    data = f.parse_yaml(text, where)
    return problem_from_dict(data, base_dir=os.path.dirname(os.path.abspath(path)), source=where)


def problem_from_dict(data: dict, *, base_dir: str = ".", source: str = "") -> TampProblem:
    """A TampProblem from a parsed problem file.

    Args:
        data: the file's top-level mapping. base_dir: folder that mesh paths are relative to.
        source: the file's name, shown in errors and kept in TampProblem.source.
    """
    where = source or "problem"
    f.mapping(data, where, required=TOP_REQUIRED, optional=TOP_OPTIONAL)
    version = data["version"]
    if isinstance(version, bool) or version != VERSION:
        raise ProblemFileError(f"{where}: version: unsupported version {short(version)}; this reader reads "
                               f"version {VERSION}")
    q_start = _q_start(data, where)
    table = _table({} if data.get("table") is None else data["table"], f"{where}: table")  # absent/null: default
    objects = data["objects"]
    if not isinstance(objects, list) or not objects:
        raise ProblemFileError(f"{where}: objects: expected a non-empty list of objects, got {short(objects)}")
    specs = tuple(_object(o, f"{where}: objects[{i}]", base_dir) for i, o in enumerate(objects))
    _check_names(specs, where)
    try:
        scene = SceneSpec(table, specs, q_start)
    except SceneError as e:
        raise ProblemFileError(f"{where}: {_objects_named(str(e), specs)}: {e}") from None
    if not isinstance(data["goal"], list):
        raise ProblemFileError(f"{where}: goal: expected a list of [object, support] pairs, got {short(data['goal'])}")
    try:
        goal = check_goal(scene, data["goal"])
    except GoalError as e:
        raise ProblemFileError(f"{where}: goal{'' if e.index is None else f'[{e.index}]'}: {e}") from None
    name, instruction = (_text(data.get(k), f"{where}: {k}") for k in ("name", "instruction"))
    return TampProblem(scene, goal, scene.robot_q0, instruction, name, source)


def _text(value, where: str) -> str:
    """An optional string field: absent, null or "" is ""."""
    return "" if value is None or value == "" else f.string(value, where)


def _q_start(data: dict, where: str) -> np.ndarray | None:
    """q_start checked against the joint limits of `robot` (read from its robot.toml, no kernels built)."""
    from tiptop_warp.errors import UnknownRobotError
    from tiptop_warp.robot.config import load_config

    robot = f.string(data.get("robot", DEFAULT_ROBOT), f"{where}: robot")
    if "robot" not in data and data.get("q_start") is None:
        return None
    try:
        config = load_config(robot)
    except UnknownRobotError as e:
        raise ProblemFileError(f"{where}: robot: {e}") from None
    if data.get("q_start") is None:
        return None
    lim, dof = config.limits, len(config.arm_joints)
    q = np.array(f.numbers(data["q_start"], dof, f"{where}: q_start", f"(one per joint of {robot}) [rad]"))
    for j in range(dof):
        if not lim.lower[j] <= q[j] <= lim.upper[j]:
            raise ProblemFileError(f"{where}: q_start[{j}]: {q[j]:.6g} rad is outside {config.arm_joints[j]}'s "
                                   f"limits [{lim.lower[j]:.6g}, {lim.upper[j]:.6g}] rad ({robot})")
    return q


def _table(value, where: str) -> TableSpec:
    f.mapping(value, where, required=(), optional=TABLE_KEYS)
    lengths = {"size": 3, "centre_xy": 2, "colour": 3}
    fields = {k: f.numbers(v, lengths[k], f"{where}.{k}") for k, v in value.items() if k in lengths}
    fields |= {k: f.number(value[k], f"{where}.{k}") for k in ("top_z", "friction") if k in value}
    if "texture" in value:
        fields["texture"] = "" if value["texture"] is None else f.string(value["texture"], f"{where}.texture")
    try:
        return TableSpec(**fields)
    except SceneError as e:
        raise ProblemFileError(f"{where}: {e}") from None


def _object(value, where: str, base_dir: str) -> ObjectSpec:
    """One entry of `objects`, read into an ObjectSpec whose frame is centred on its bounding box."""
    f.mapping(value, where, required=OBJECT_REQUIRED, optional=OBJECT_OPTIONAL)
    name = f.string(value["name"], f"{where}.name")
    shape = f.string(value["shape"], f"{where}.shape")
    if shape not in (*SIZES, "mesh"):
        raise ProblemFileError(f"{where}.shape: unknown shape {short(shape)}; shapes: {', '.join([*SIZES, 'mesh'])}")
    options = _options(value, where)
    if shape == "mesh":
        for key in ("size",):
            if key in value:
                raise ProblemFileError(f"{where}.{key}: a mesh takes its size from its file (use scale)")
        size, mesh = (), _mesh(value, where, base_dir)
    else:
        for key in ("mesh", "scale"):
            if key in value:
                raise ProblemFileError(f"{where}.{key}: only a mesh object takes {key}, not a {shape}")
        if "size" not in value:
            raise ProblemFileError(f"{where}: missing key size (a {shape} needs {SIZES[shape]} in metres)")
        size, mesh = f.numbers(value["size"], len(SIZES[shape].split(",")), f"{where}.size",
                               f"{SIZES[shape]} in metres"), {}
    rotation = _rotation(value, where)
    position = np.array(f.numbers(value["position"], 3, f"{where}.position", "[x, y, z] in metres"))
    try:
        spec = ObjectSpec(name, shape, size, np.eye(4), is_container=shape == "tray", **mesh, **options)
        lo, hi = spec.local_bounds()
    except SceneError as e:
        raise ProblemFileError(f"{where}: {e}") from None
    pose = np.eye(4)
    pose[:3, :3] = rotation
    pose[:3, 3] = position - rotation @ (0.5 * (lo + hi))  # a mesh's frame is its file's, not the box centre
    return dataclasses.replace(spec, world_from_object=pose)


def _options(value: dict, where: str) -> dict:
    options = {"static": not f.boolean(value.get("movable", True), f"{where}.movable"),
               "category": f.string(value.get("category", value["shape"]), f"{where}.category"),
               "texture": f.string(value.get("texture"), f"{where}.texture", optional=True)}
    if "colour" in value:
        options["colour"] = f.numbers(value["colour"], 3, f"{where}.colour", "RGB in [0, 1]")
    options |= {k: f.number(value[k], f"{where}.{k}") for k in ("mass", "friction") if k in value}
    return options


def _mesh(value: dict, where: str, base_dir: str) -> dict:
    if "mesh" not in value:
        raise ProblemFileError(f"{where}: missing key mesh (a mesh object needs a mesh file)")
    path = os.path.normpath(os.path.join(base_dir, f.string(value["mesh"], f"{where}.mesh")))
    if not os.path.isfile(path):
        raise ProblemFileError(f"{where}.mesh: mesh file {path} does not exist (paths are relative to the problem "
                               "file)")
    scale, at = value.get("scale", 1.0), f"{where}.scale"
    scale = f.numbers(scale, 3, at, "[x, y, z]") if isinstance(scale, list) else (f.number(scale, at),) * 3
    return {"mesh_path": path, "mesh_scale": scale}


def _rotation(value: dict, where: str) -> np.ndarray:
    """world_from_object rotation from `yaw` [rad] about +z or a `quaternion` [w, x, y, z], shape [3, 3]."""
    if "yaw" in value and "quaternion" in value:
        raise ProblemFileError(f"{where}: give yaw or quaternion, not both")
    if "quaternion" in value:
        q = np.array(f.numbers(value["quaternion"], 4, f"{where}.quaternion", "[w, x, y, z]"))
        if np.linalg.norm(q) < 1e-9:
            raise ProblemFileError(f"{where}.quaternion: a zero quaternion is no rotation")
        return quaternion_matrix(q)
    return yaw_matrix(f.number(value.get("yaw", 0.0), f"{where}.yaw"))


def _check_names(specs: tuple[ObjectSpec, ...], where: str) -> None:
    first: dict[str, int] = {}
    for i, s in enumerate(specs):
        if s.name == "table":
            raise ProblemFileError(f"{where}: objects[{i}].name: 'table' is reserved (it names the table)")
        if s.name in first:
            raise ProblemFileError(f"{where}: objects[{i}].name: duplicate name {s.name!r} (also "
                                   f"objects[{first[s.name]}])")
        first[s.name] = i


def _objects_named(message: str, specs) -> str:
    """The field paths of the objects a layout error names ("objects[1], objects[3]"), else "objects"."""
    hits = [f"objects[{i}]" for i, s in enumerate(specs) if repr(s.name) in message]
    return ", ".join(hits) or "objects"
