"""MoveIt planning-scene / MotionPlanRequest YAML loaders against hand-written files with known contents."""

import os

import numpy as np
import pytest
import yaml

from tiptop_warp.errors import MoveItFormatError
from tiptop_warp.planning.moveit_yaml import (
    dump_motion_plan_request,
    dump_planning_scene,
    load_motion_plan_request,
    load_planning_scene,
)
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


# ---------------------------------------------------------------- published MotionBenchMaker files and flow lists
MBM_ARCHIVE = os.path.join(os.path.dirname(DATA), "..", "..", "benchmarks", "mbm", "problems.tar.bz2")
MBM_FAMILIES = ("bookshelf_small", "bookshelf_tall", "bookshelf_thin", "box", "cage", "table_pick", "table_under_pick")


@pytest.fixture(scope="module")
def mbm_samples(tmp_path_factory):
    """Problem 0100 of each published family, extracted from the shipped archive as published."""
    import tarfile

    out = tmp_path_factory.mktemp("mbm")
    with tarfile.open(MBM_ARCHIVE) as tar:
        members = [m for m in tar.getmembers() if m.name.endswith("0100.yaml")]
        tar.extractall(out, members=members, filter="data")
    return out / "problems"


def test_published_samples_load(mbm_samples, robot_cpu):
    """The seven published samples (flow-list poses, 9-joint start states, robot_state, ACM, fixed frames) load;
    spot values are read off the files by hand."""
    for family in MBM_FAMILIES:
        folder = mbm_samples / f"{family}_panda"
        world = load_planning_scene(folder / "scene0100.yaml")
        req = load_motion_plan_request(folder / "request0100.yaml", robot_cpu)
        raw = yaml.safe_load((folder / "request0100.yaml").read_text())["start_state"]["joint_state"]
        assert len(raw["name"]) == 9 and len(world.obstacles) > 0
        np.testing.assert_allclose(req.q_start, raw["position"][:7])  # the files list the arm joints first
        assert req.gripper_opening == pytest.approx(robot_cpu.config.gripper_max_opening)  # 2 x 0.065 clamped
    text = (mbm_samples / "table_pick_panda" / "request0100.yaml").read_text()
    goal = yaml.safe_load(text)["goal_constraints"][0]["joint_constraints"]
    by_name = {jc["joint_name"]: jc["position"] for jc in goal}
    req = load_motion_plan_request(text, robot_cpu)
    np.testing.assert_allclose(req.q_goal, [by_name[n] for n in robot_cpu.joint_names])


FLOW_SCENE = """
fixed_frame_transforms:
  - header: {frame_id: panda_link0}
    child_frame_id: shelf_frame
    transform: {translation: [0.5, 0.0, 0.2], rotation: [0, 0, 0.7071067811865476, 0.7071067811865476]}
world:
  collision_objects:
    - id: block
      primitives: [{type: box, dimensions: [0.1, 0.2, 0.3]}]
      primitive_poses: [{position: [0.4, -0.1, 0.15], orientation: [0, 0, 0, 2.0]}]
    - id: in_frame
      header: {frame_id: shelf_frame}
      primitives: [{type: sphere, dimensions: [0.05]}]
      primitive_poses: [{position: [0.1, 0.0, 0.0]}]
"""


def test_flow_lists_and_fixed_frames():
    """Flow-list poses equal the mapping form; an unnormalized quaternion is normalized; an object in a fixed
    frame is moved by that frame (90 deg about z at (0.5, 0, 0.2): local +x lands on world +y)."""
    by_name = {o.name: o for o in load_planning_scene(FLOW_SCENE).obstacles}
    np.testing.assert_allclose(by_name["block"].pose, [[1, 0, 0, 0.4], [0, 1, 0, -0.1], [0, 0, 1, 0.15], [0, 0, 0, 1]],
                               atol=1e-12)
    np.testing.assert_allclose(by_name["in_frame"].centre, [0.5, 0.1, 0.2], atol=1e-9)
    mapping = FLOW_SCENE.replace("position: [0.4, -0.1, 0.15], orientation: [0, 0, 0, 2.0]",
                                 "position: {x: 0.4, y: -0.1, z: 0.15}, orientation: {x: 0, y: 0, z: 0, w: 1}")
    np.testing.assert_allclose({o.name: o for o in load_planning_scene(mapping).obstacles}["block"].pose,
                               by_name["block"].pose)


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("[0.4, -0.1, 0.15]", "[0.4, -0.1]"), r"position: expected 3 values"),
    (lambda t: t.replace("orientation: [0, 0, 0, 2.0]", "orientation: [0, 0, 0, 0]"), "zero quaternion"),
    (lambda t: t.replace("[0.4, -0.1, 0.15]", "[0.4, -0.1, 1" + "0" * 400 + "]"), r"finite number, got .{1,40}$"),
    (lambda t: t.replace("[0.4, -0.1, 0.15]", "0.4"), "expected a mapping or a list"),
])
def test_bad_flow_poses_are_named(edit, message):
    with pytest.raises(MoveItFormatError, match=message):
        load_planning_scene(edit(FLOW_SCENE))


def test_request_fingers_and_duplicates(robot_cpu):
    """Finger joints set the opening (sum, clamped to the range); a joint listed twice is an error."""
    names = list(robot_cpu.joint_names)
    q = [0.1, 0.2, 0.3, -2.0, 0.5, 1.6, 0.7]
    req = {"start_state": {"joint_state": {"name": names + ["panda_finger_joint1", "panda_finger_joint2"],
                                           "position": q + [0.01, 0.01]}},
           "goal_constraints": [{"joint_constraints": [{"joint_name": n, "position": v} for n, v in zip(names, q)]}]}
    assert load_motion_plan_request(req, robot_cpu).gripper_opening == pytest.approx(0.02)
    no_fingers = dict(req, start_state={"joint_state": {"name": names, "position": q}})
    assert load_motion_plan_request(no_fingers, robot_cpu).gripper_opening is None
    twice = dict(req, start_state={"joint_state": {"name": names + [names[0]], "position": q + [0.5]}})
    with pytest.raises(MoveItFormatError, match="listed twice"):
        load_motion_plan_request(twice, robot_cpu)


@pytest.mark.parametrize("content, message", [(b"\xff\xfe\x00binary", "not a text file"),
                                              (b"[" * 100000, "not valid YAML|nested too deeply")])
def test_undecodable_files_are_named(tmp_path, content, message):
    path = tmp_path / "scene.yaml"
    path.write_bytes(content)
    with pytest.raises(MoveItFormatError, match=message):
        load_planning_scene(path)
    with pytest.raises(MoveItFormatError, match="cannot read"):
        load_planning_scene(tmp_path)  # a directory
