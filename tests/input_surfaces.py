"""The input surfaces that the property tests (test_input_properties.py) and benchmarks/fuzz_inputs.py drive with
arbitrary input: each is a strategy of inputs and a function that feeds one input to the public API.

The contract every surface must keep: an input either loads into something valid or raises a TiptopError;
never another exception, never a hang.
"""

from __future__ import annotations

import copy

import numpy as np
from hypothesis import strategies as st

Q0 = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]

scalars = (st.none() | st.booleans() | st.integers(min_value=-(10**400), max_value=10**400)
           | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=8))
json_values = st.recursive(scalars, lambda inner: st.lists(inner, max_size=6)
                           | st.dictionaries(st.text(max_size=8), inner, max_size=5), max_leaves=25)


def _paths(tree, prefix=()):
    """Every (path, leaf-or-container) of a nested dict / list."""
    yield prefix
    if isinstance(tree, dict):
        for k, v in tree.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            yield from _paths(v, prefix + (i,))


@st.composite
def mutated(draw, valid: dict, max_edits: int = 3):
    """`valid` with up to `max_edits` nodes replaced by arbitrary JSON values or deleted."""
    doc = copy.deepcopy(valid)
    for _ in range(draw(st.integers(1, max_edits))):
        paths = [p for p in _paths(doc) if p]
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        parent = doc
        for key in path[:-1]:
            parent = parent[key]
        if draw(st.booleans()) and isinstance(parent, dict):
            del parent[path[-1]]
        else:
            parent[path[-1]] = draw(json_values)
    return doc


# ------------------------------------------------------------------------------------------ plan JSON
VALID_PLAN = {"version": "1.0.0", "q_init": Q0, "steps": [
    {"type": "trajectory", "label": "move", "dt": 0.02, "positions": [Q0, Q0, Q0], "velocities": [[0.0] * 7] * 3},
    {"type": "gripper", "label": "grasp", "action": "close"}]}

plan_inputs = json_values | mutated(VALID_PLAN)


def feed_plan(data, robot):
    from tiptop_warp import plan_json

    plan = plan_json.plan_from_dict(data, robot.dof)
    if hasattr(plan_json, "check_plan_limits"):  # (absent before plans were checked against the robot)
        plan_json.check_plan_limits(plan, robot.joint_limits)


plan_file_inputs = st.binary(max_size=200) | json_values.map(lambda v: repr(v).encode())


def feed_plan_file(content: bytes, robot, tmp_dir):
    import os

    from tiptop_warp.plan_json import load_plan

    path = os.path.join(tmp_dir, "plan.json")
    with open(path, "wb") as f:
        f.write(content)
    load_plan(path, robot.dof)


# ------------------------------------------------------------------------------------------ MoveIt YAML
VALID_SCENE = {"name": "scene", "robot_model_name": "panda",
               "fixed_frame_transforms": [{"child_frame_id": "world", "transform": {
    "translation": [0, 0, 0], "rotation": [0, 0, 0, 1]}}],
    "world": {"collision_objects": [
        {"id": "box", "primitives": [{"type": "box", "dimensions": [0.1, 0.2, 0.3]}],
         "primitive_poses": [{"position": [0.5, 0.0, 0.2], "orientation": [0, 0, 0, 1]}]},
        {"id": "can", "header": {"frame_id": "world"}, "primitives": [{"type": "cylinder", "dimensions": [0.2, 0.04]}],
         "primitive_poses": [{"position": {"x": 0.4, "y": 0.3, "z": 0.1},
                              "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}]}]}}
ARM = [f"panda_joint{i}" for i in range(1, 8)]
VALID_REQUEST = {"group_name": "panda_arm", "planner_id": "RRTConnect", "allowed_planning_time": 5.0,
                 "start_state": {"joint_state": {"name": ARM + ["panda_finger_joint1"], "position": Q0 + [0.04]}},
                 "goal_constraints": [{"joint_constraints": [{"joint_name": n, "position": v}
                                                             for n, v in zip(ARM, Q0)]}]}

scene_inputs = json_values | mutated(VALID_SCENE) | st.text(max_size=200)
request_inputs = json_values | mutated(VALID_REQUEST) | st.text(max_size=200)


def _yaml_source(data):
    """Dicts as they are; anything else as YAML text (the loaders take a path, text or a mapping; text with no
    newline would be read as a path)."""
    return data if isinstance(data, dict) else f"{data}\n" if isinstance(data, str) else f"{data!r}\n"


def feed_scene(data, robot):
    from tiptop_warp.planning.moveit_yaml import load_planning_scene

    load_planning_scene(_yaml_source(data))


def feed_request(data, robot):
    from tiptop_warp.planning.moveit_yaml import load_motion_plan_request

    load_motion_plan_request(_yaml_source(data), robot)


# ------------------------------------------------------------------------------------------ scene builder
OPTION_NAMES = ("yaw", "z", "on", "mass", "friction", "colour", "category", "texture", "static", "colur", "height")
builder_values = scalars | st.lists(scalars, max_size=4) | st.tuples(st.floats(-2, 2), st.floats(-2, 2))


@st.composite
def builder_calls(draw):
    shape = draw(st.sampled_from(["box", "cylinder", "sphere", "tray"]))
    size = {"box": (0.04, 0.04, 0.04), "tray": (0.2, 0.15, 0.02)}.get(shape)
    kwargs = {"xy": draw(builder_values | st.just((0.5, 0.0)))}
    if shape in ("box", "tray"):
        kwargs["size"] = draw(builder_values | st.just(size))
    else:
        kwargs["radius"] = draw(builder_values | st.just(0.03))
        if shape == "cylinder":
            kwargs["height"] = draw(builder_values | st.just(0.1))
    for name in draw(st.lists(st.sampled_from(OPTION_NAMES), max_size=3, unique=True)):
        kwargs[name] = draw(builder_values)
    return shape, draw(scalars | st.just("obj")), kwargs


def feed_builder(call, robot):
    from tiptop_warp.sim import SceneBuilder

    shape, name, kwargs = call
    getattr(SceneBuilder(), f"add_{shape}")(name, **kwargs).build()


# ------------------------------------------------------------------------------------------ robot API
finite_or_not = st.floats(allow_nan=True, allow_infinity=True) | st.floats(-4, 4)
robot_arrays = (json_values
                | st.lists(finite_or_not, min_size=0, max_size=9)
                | st.lists(st.lists(finite_or_not, min_size=7, max_size=7), min_size=0, max_size=3)
                | st.lists(st.lists(finite_or_not, min_size=4, max_size=4), min_size=4, max_size=4))


def feed_robot_fk(data, robot):
    robot.fk(data)


def feed_robot_ik(data, robot):
    robot.ik(data, num_seeds=2, max_iters=3)


# ------------------------------------------------------------------------------------------ planning world
pose_values = json_values | st.lists(st.lists(finite_or_not, min_size=4, max_size=4), min_size=4, max_size=4)
obstacle_args = st.tuples(st.sampled_from(["box", "sphere", "cylinder", "raw"]), scalars | st.just("o"),
                          pose_values, builder_values | st.just((0.1, 0.2, 0.3)))


def feed_world(args, robot):
    from tiptop_warp.planning.world import Box, Cylinder, PlanningWorld, Sphere

    kind, name, pose, size = args
    if kind == "box":
        obstacle = Box(name, pose, size)
    elif kind == "sphere":
        obstacle = Sphere(name, size, pose)
    elif kind == "cylinder":
        obstacle = Cylinder(name, pose, radius=size, height=name)
    else:
        obstacle = size  # anything at all in the obstacle list
    PlanningWorld((obstacle,)).collision_world()


# ------------------------------------------------------------------------------------------ problem files
VALID_PROBLEM = {"version": 1, "name": "p", "robot": "franka_panda", "q_start": Q0, "instruction": "stack",
                 "table": {"size": [0.8, 1.0, 0.04], "centre_xy": [0.6, 0.0], "top_z": 0.0},
                 "objects": [{"name": "a", "shape": "box", "size": [0.04, 0.04, 0.04], "position": [0.5, 0.0, 0.02],
                              "yaw": 0.3, "colour": [0.5, 0.1, 0.1], "mass": 0.1},
                             {"name": "b", "shape": "cylinder", "size": [0.03, 0.1], "position": [0.5, 0.2, 0.05],
                              "quaternion": [1, 0, 0, 0.2]},
                             {"name": "t", "shape": "tray", "size": [0.2, 0.15, 0.02], "position": [0.6, -0.2, 0.01],
                              "movable": False}],
                 "goal": [["a", "t"], ["b", "table"]]}
problem_inputs = json_values | mutated(VALID_PROBLEM, max_edits=2)
problem_texts = st.text(max_size=200) | mutated(VALID_PROBLEM, max_edits=2).map(lambda d: repr(d) + "\n")


def feed_problem(data, robot):
    from tiptop_warp.planning.tamp.problem import problem_from_dict

    problem_from_dict(data, base_dir="/nonexistent", source="fuzz.yaml")


def feed_problem_text(text, robot):
    from tiptop_warp.planning.tamp.problem import problem_from_dict
    from tiptop_warp.planning.tamp.problem_fields import parse_yaml

    problem_from_dict(parse_yaml(text, "fuzz.yaml"), source="fuzz.yaml")


SURFACES = {  # name -> (strategy, feed(input, robot))
    "planning world obstacles": (obstacle_args, feed_world),
    "robot.fk": (robot_arrays, feed_robot_fk),
    "robot.ik": (robot_arrays, feed_robot_ik),
    "plan JSON (plan_from_dict + check_plan_limits)": (plan_inputs, feed_plan),
    "MoveIt planning scene": (scene_inputs, feed_scene),
    "MoveIt motion plan request": (request_inputs, feed_request),
    "scene builder": (builder_calls(), feed_builder),
    "problem file (problem_from_dict)": (problem_inputs, feed_problem),
    "problem file text (YAML)": (problem_texts, feed_problem_text),
}


MAX_MESSAGE = 400  # characters: an error message names the problem, it does not print the input back


def outcome(feed, value, robot) -> str:
    """'valid', 'named error' (a TiptopError with a short message), 'long message (N characters)' or
    'other: TypeName' for one input."""
    from tiptop_warp.errors import TiptopError

    try:
        with np.errstate(all="ignore"):
            feed(value, robot)
    except TiptopError as e:
        return "named error" if len(str(e)) <= MAX_MESSAGE else f"long message ({len(str(e))} characters)"
    except Exception as e:  # noqa: BLE001 - the outcome being counted
        return f"other: {type(e).__name__}"
    return "valid"
