"""MoveIt planning-scene / MotionPlanRequest YAML loaders against hand-written files with known contents."""

import os

import numpy as np
import pytest
import yaml

from tiptop_warp.errors import MoveItFormatError
from tiptop_warp.planning.moveit_yaml import (dump_motion_plan_request, dump_planning_scene, load_motion_plan_request,
                                              load_planning_scene)
from tiptop_warp.planning.world import Box, Cylinder, PlanningWorld, Sphere, SphereSet

DATA = os.path.join(os.path.dirname(__file__), "data", "moveit")
S = np.sqrt(0.5)


def data(name):
    return os.path.join(DATA, name)


def test_scene_known_contents():
    world = load_planning_scene(data("scene_basic.yaml"))
    by_name = {o.name: o for o in world.obstacles}
    assert list(by_name) == ["table", "ball", "can", "rack/0", "rack/1"]
    table, ball, can = by_name["table"], by_name["ball"], by_name["can"]
    assert isinstance(table, Box) and isinstance(ball, Sphere) and isinstance(can, Cylinder)
    np.testing.assert_allclose(table.size, [1.0, 1.2, 0.05])
    np.testing.assert_allclose(table.pose, [[1, 0, 0, 0.6], [0, 1, 0, 0], [0, 0, 1, -0.025], [0, 0, 0, 1]], atol=1e-12)
    np.testing.assert_allclose(ball.centre, [0.4, 0.3, 0.3])
    assert ball.radius == 0.05
    assert (can.height, can.radius) == (0.2, 0.04)  # MoveIt order: [height, radius]
    np.testing.assert_allclose(can.pose[:3, 3], [0.5, -0.3, 0.1])
    np.testing.assert_allclose(can.pose[:3, 2], [0.0, -1.0, 0.0], atol=1e-6)  # 90 deg about x: axis z -> -y
    # primitive poses relative to the object pose (90 deg about z at (0.3, 0, 0.5))
    for name, y in (("rack/0", 0.1), ("rack/1", -0.1)):
        box = by_name[name]
        np.testing.assert_allclose(box.pose[:3, 3], [0.3, y, 0.5], atol=1e-6)
        np.testing.assert_allclose(box.pose[:3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-6)
        np.testing.assert_allclose(box.size, [0.1, 0.02, 0.3])


def test_scene_from_text_and_mapping():
    text = open(data("scene_basic.yaml")).read()
    a, b = load_planning_scene(text), load_planning_scene(yaml.safe_load(text))
    assert [o.name for o in a.obstacles] == [o.name for o in b.obstacles]
    assert load_planning_scene("world: {collision_objects: []}\n").obstacles == ()


def test_request_known_contents(robot_cpu):
    qs, qg = load_motion_plan_request(data("request_basic.yaml"), robot_cpu)
    np.testing.assert_allclose(qs, [0.1, 0.2, 0.3, -2.0, 0.5, 1.6, 0.7])
    np.testing.assert_allclose(qg, [-0.5, 0.3, -0.2, -1.8, 0.1, 2.0, 0.8])


@pytest.mark.parametrize("loader, name, message", [
    ("scene", "scene_cone.yaml", r"primitives\[0\]: unknown primitive type 'cone'"),
    ("request", "request_unknown_joint.yaml", "unknown joint 'panda_joint8_typo'"),
    ("request", "request_missing_joint.yaml", r"missing joint\(s\) \['panda_joint4'\]"),
    ("scene", "no_such_file.yaml", "cannot read"),
])
def test_bad_files_name_the_problem(robot_cpu, loader, name, message):
    with pytest.raises(MoveItFormatError, match=message):
        if loader == "scene":
            load_planning_scene(data(name))
        else:
            load_motion_plan_request(data(name), robot_cpu)


def _scene(**prim):
    base = {"type": "box", "dimensions": [0.1, 0.1, 0.1]}
    base.update(prim)
    pose = {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}
    return {"world": {"collision_objects": [{"id": "thing", "primitives": [base], "primitive_poses": [pose]}]}}


@pytest.mark.parametrize("scene, message", [
    (_scene(type="sphere", dimensions=[0.1, 0.2]), "a sphere needs 1 dimensions, got 2"),
    (_scene(type=4), "unknown primitive type 4"),
    (_scene(dimensions=[0.1, -0.1, 0.1]), "dimensions must be > 0"),
    (_scene(dimensions=[0.1, "wide", 0.1]), "expected a finite number"),
    ({"world": {"collision_objects": [{"id": "m", "meshes": [{"vertices": []}]}]}}, "meshes are not supported"),
    ({"world": {"collision_objects": [{"id": "a", "primitives": [{"type": "box", "dimensions": [1, 1, 1]}]}]}},
     "1 primitives but 0 primitive_poses"),
    ({"world": {"collision_objects": [_scene()["world"]["collision_objects"][0]] * 2}}, "names must be unique"),
])
def test_bad_scene_fields(scene, message):
    with pytest.raises(MoveItFormatError, match=message):
        load_planning_scene(scene)


def test_bad_request_fields(robot_cpu):
    good = yaml.safe_load(open(data("request_basic.yaml")))
    bad = dict(good, start_state={"joint_state": {"name": ["panda_joint1"], "position": [0.0, 1.0]}})
    with pytest.raises(MoveItFormatError, match="1 names but 2 positions"):
        load_motion_plan_request(bad, robot_cpu)
    with pytest.raises(MoveItFormatError, match="goal_constraints is empty"):
        load_motion_plan_request(dict(good, goal_constraints=[]), robot_cpu)
    with pytest.raises(MoveItFormatError, match="missing field 'start_state'"):
        load_motion_plan_request({"goal_constraints": good["goal_constraints"]}, robot_cpu)


def test_round_trip(robot_cpu):
    rot = np.eye(4)
    rot[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]
    rot[:3, 3] = [0.4, 0.1, 0.2]
    world = PlanningWorld((Box("b", rot, [0.1, 0.2, 0.3]), Sphere("s", [0.1, 0.2, 0.3], 0.05),
                           Cylinder("c", rot, radius=0.03, height=0.2),
                           SphereSet("blob", [[0.5, 0.0, 0.1], [0.5, 0.05, 0.1]], [0.02, 0.03])))
    back = load_planning_scene(dump_planning_scene(world))
    names = [o.name for o in back.obstacles]
    assert names == ["b", "s", "c", "blob/0", "blob/1"]
    np.testing.assert_allclose(back.obstacles[0].pose, rot, atol=1e-6)
    np.testing.assert_allclose(back.obstacles[2].pose, rot, atol=1e-6)
    assert back.obstacles[2].radius == 0.03 and back.obstacles[2].height == 0.2
    np.testing.assert_allclose(back.obstacles[4].centre, [0.5, 0.05, 0.1])
    qs, qg = np.array([0.1, -0.2, 0.3, -2.0, 0.1, 1.5, 0.7]), np.array([-0.1, 0.2, -0.3, -1.5, 0.2, 1.8, 0.5])
    a, b = load_motion_plan_request(dump_motion_plan_request(robot_cpu, qs, qg), robot_cpu)
    np.testing.assert_allclose(a, qs, atol=1e-6)
    np.testing.assert_allclose(b, qg, atol=1e-6)
