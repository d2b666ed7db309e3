"""Perception end to end on rendered scenes, against the simulator's ground truth: every mode finds every object
(pixel IoU, centre error, hull volume against the true solids), grounds the instruction into the expected goal,
and hands the planner a valid scene; bad input raises the named errors before any work.

One world (a red block beside a blue can, a green ball, a tray) is built, settled and photographed from q_capture
once per module.
"""

import dataclasses

import numpy as np
import pytest
import trimesh

from tiptop_warp.errors import InputError
from tiptop_warp.observation import Observation
from tiptop_warp.perception.grounding.grounder import AmbiguousReferenceError, UnknownReferenceError
from tiptop_warp.perception.perceive import MODES, perceive, perceive_scene
from tiptop_warp.perception.scene_model import SceneModelError, separate, spec_from_fit, unique_names
from tiptop_warp.perception.types import Attributes, DepthError, ShapeFit
from tiptop_warp.pipeline import observed_scene
from tiptop_warp.robot import load_config
from tiptop_warp.scene import ObjectSpec, pose_xyz_yaw
from tiptop_warp.sim import SceneBuilder, SimWorld
from tiptop_warp.sim.camera import StereoCamera
from tiptop_warp.types import GoalAtom

INSTRUCTION = "put the red block and the green ball on the tray"
EXPECTED = {GoalAtom("block", "tray"), GoalAtom("ball", "tray")}


@pytest.fixture(scope="module")
def shot():
    cfg = load_config("franka_panda")
    scene = (SceneBuilder().robot(cfg.camera.q_capture)
             .add_box("block", size=(0.04, 0.05, 0.06), xy=(0.5, -0.1), yaw=0.4, colour=(0.85, 0.1, 0.1),
                      texture="checker", category="block")
             .add_cylinder("can", radius=0.03, height=0.1, xy=(0.5, -0.165), colour=(0.2, 0.4, 0.9), category="can")
             .add_sphere("ball", radius=0.025, xy=(0.62, 0.05), colour=(0.1, 0.6, 0.2), category="ball")
             .add_tray("tray", xy=(0.45, 0.2), size=(0.2, 0.15, 0.02), colour=(0.3, 0.3, 0.3), category="tray")
             .build())
    world = SimWorld(scene, cfg)
    world.settle(0.3)
    obs = StereoCamera(world).observe(INSTRUCTION)
    return obs, observed_scene(scene, world)


@pytest.fixture(scope="module")
def results(shot, robot_cpu):
    obs, truth = shot
    return {mode: perceive(obs, mode=mode, robot=robot_cpu, truth=truth) for mode in MODES}


@pytest.mark.parametrize("mode", MODES)
def test_every_object_is_found_where_it_is(results, shot, mode):
    """Each true object is matched by exactly one perceived object (the most-overlapped ground-truth instance);
    pixel IoU >= 0.85 and centre error <= 1 cm against the true solid's bounding-box centre; the hull's volume is
    within a factor 0.5-1.6 of the true convex hull's."""
    out = results[mode]
    truth = shot[1]
    if mode == "known":
        assert out.scene.names == truth.names
        for o in out.scene.objects:
            assert np.allclose(o.spec.world_from_object, truth.object(o.name).world_from_object)
        return
    assert sorted(out.report.matches.values()) == sorted(truth.names) and not out.report.missed
    for q in out.report.objects:
        assert q.iou >= 0.85, q
        assert q.centre_error <= 0.01, q
        assert 0.5 <= q.volume_ratio <= 1.6, q
    shapes = {out.report.matches[o.name]: (o.attributes.shape, o.attributes.container, o.attributes.colour)
              for o in out.scene.objects}
    assert shapes["block"][:2] == ("box", False) and shapes["can"][:2] == ("cylinder", False)
    assert shapes["ball"][:2] == ("sphere", False) and shapes["tray"][1]
    assert shapes["block"][2] == "red" and shapes["can"][2] == "blue" and shapes["ball"][2] == "green"


@pytest.mark.parametrize("mode", MODES)
def test_the_instruction_grounds_to_the_expected_goal(results, mode):
    """The instruction's goal, renamed to the true objects, is the expected one; the can stays where it is."""
    out = results[mode]
    matches = out.report.matches if mode != "known" else {n: n for n in out.scene.names}
    grounded = {GoalAtom(matches[a.obj], matches[a.support]) for a in out.goal}
    assert grounded == EXPECTED
    assert {matches[k] for k in out.grounding.keep} >= {"can"}


@pytest.mark.parametrize("mode", MODES)
def test_the_planner_gets_a_valid_scene(results, mode):
    """The perceived scene is a valid SceneSpec (every object on the table, none overlapping); pixel modes
    carry grasps for the movable objects, each assigned to its object (its TCP inside the object's fitted
    model grown by 1.5 cm) and wider than nothing, narrower than the opening."""
    out = results[mode]
    spec = out.scene.scene_spec()
    assert len(spec.objects) == 4 and spec.robot_q0 is not None
    if mode == "known":
        return
    for o in out.scene.objects:
        if o.spec.static:
            continue
        assert o.grasps is not None and len(o.grasps) > 0, o.name
        tcp = o.grasps.world_from_tcp[:, :3, 3]
        lo, hi = o.spec.local_bounds()
        local = (tcp - o.spec.world_from_object[:3, 3]) @ o.spec.world_from_object[:3, :3]
        assert np.all((local >= lo - 0.015) & (local <= hi + 0.015))
        assert np.all((o.grasps.width > 0) & (o.grasps.width <= 0.08))


def test_report_times_every_stage(results):
    """The stereo report times each stage and measures depth within the goal (median <= 5 mm at 0.5-0.8 m)."""
    rep = results["stereo"].report
    assert list(rep.timings) == ["depth", "point cloud", "table", "segmentation", "shapes", "attributes", "grasps",
                                 "scene model", "grounding"]
    assert all(v >= 0 for v in rep.timings.values()) and rep.total_seconds < 60
    assert rep.depth["depth_median_error_m"] <= 0.005 and rep.depth["depth_valid_share"] > 0.6
    d = rep.to_dict()
    assert d["mode"] == "stereo" and len(d["objects"]) == 4


def test_same_observation_same_scene(shot, results, robot_cpu):
    """Deterministic: perceiving the same pair again gives the same objects, poses and grasps."""
    again = perceive(shot[0], mode="stereo", robot=robot_cpu, truth=shot[1])
    first = results["stereo"]
    assert again.scene.names == first.scene.names
    for a, b in zip(again.scene.objects, first.scene.objects):
        assert np.array_equal(a.spec.world_from_object, b.spec.world_from_object) and a.spec.size == b.spec.size
        assert np.array_equal(a.grasps.world_from_tcp, b.grasps.world_from_tcp)


def test_grounding_errors_name_the_words(shot, robot_cpu):
    """A referent that matches nothing, or several objects, is a named error, never a guess."""
    obs = shot[0]
    with pytest.raises(UnknownReferenceError, match="purple"):
        perceive(obs, instruction="put the purple ball on the tray", robot=robot_cpu, mode="segmented")
    with pytest.raises(AmbiguousReferenceError, match="object"):
        perceive(obs, instruction="put the object on the tray", robot=robot_cpu, mode="segmented")


def test_bad_input_is_named(shot, robot_cpu):
    """An unknown mode, a mode whose ground truth is missing, known without the true scene, and a flat black
    pair (no texture: no depth) each raise their named error."""
    obs, truth = shot
    with pytest.raises(InputError, match="unknown perception mode"):
        perceive_scene(obs, mode="lidar", robot=robot_cpu)
    bare = dataclasses.replace(obs, depth=None, instance_ids=None, instance_names={})
    with pytest.raises(InputError, match="ground-truth depth"):
        perceive_scene(bare, mode="depth", robot=robot_cpu)
    with pytest.raises(InputError, match="true scene"):
        perceive_scene(obs, mode="known", robot=robot_cpu)
    black = dataclasses.replace(bare, rgb=np.zeros_like(obs.rgb))
    with pytest.raises(DepthError):
        perceive_scene(black, robot=robot_cpu)
    assert isinstance(black, Observation)


# ---------------------------------------------------------------- scene model pieces
def _attributes(colour="red"):
    return Attributes(colour, (0.8, 0.1, 0.1), "box", False, (0.05, 0.04, 0.03), 0.03, 6e-5)


def _fit(kind, size, xy, container=False, mesh=None):
    T = pose_xyz_yaw(*xy, 0.02, 0.3)
    mesh = mesh if mesh is not None else trimesh.creation.box((0.05, 0.04, 0.03), transform=T)
    return ShapeFit(kind, container, T, size, 0.001, mesh)


def test_fits_become_resting_specs():
    """A box fit rests on the table top whatever height it was fitted at; a flat container becomes a static
    tray; an 'other' fit becomes its hull as a mesh file whose bounds in the object frame are the hull's."""
    box = spec_from_fit("b", _fit("box", (0.05, 0.04, 0.03), (0.5, 0.0)), _attributes(), 0.001)
    assert box.shape == "box" and box.world_from_object[2, 3] == pytest.approx(0.001 + 0.015)
    tray = spec_from_fit("t", _fit("box", (0.2, 0.15, 0.02), (0.5, 0.2), container=True), _attributes(), 0.0)
    assert tray.shape == "tray" and tray.static and tray.is_container
    hull = trimesh.creation.icosphere(radius=0.03).convex_hull
    hull.apply_translation((0.6, 0.1, 0.05))
    other = spec_from_fit("o", _fit("other", (0.06, 0.06, 0.06), (0.6, 0.1), mesh=hull), _attributes(), 0.0)
    lo, hi = other.local_bounds()
    T = other.world_from_object
    local = (np.asarray(hull.vertices) - T[:3, 3]) @ T[:3, :3]  # the hull in the object frame
    assert other.shape == "mesh" and hi - lo == pytest.approx(local.max(0) - local.min(0), abs=1e-6)
    world_lo = (other.world_from_object @ np.r_[0.0, 0.0, lo[2], 1.0])[2]
    assert world_lo == pytest.approx(0.0, abs=1e-9)  # resting on the table top


def test_overlapping_fits_are_separated():
    """Two box fits 2 mm into each other are shrunk until they overlap by less than the layout tolerance;
    two fits that would have to lose more than MAX_SHRINK (one object seen twice) raise SceneModelError."""
    from tiptop_warp.scene import geometry as geo

    a = ObjectSpec("a", "box", (0.05, 0.05, 0.05), pose_xyz_yaw(0.5, 0.0, 0.025))
    b = ObjectSpec("b", "box", (0.05, 0.05, 0.05), pose_xyz_yaw(0.548, 0.0, 0.025))
    a2, b2 = separate([a, b])
    assert geo.overlap_depth(a2.world_parts()[0], b2.world_parts()[0]) <= geo.OVERLAP_TOLERANCE
    assert 0.045 < a2.size[0] < 0.05
    c = ObjectSpec("c", "box", (0.05, 0.05, 0.05), pose_xyz_yaw(0.51, 0.0, 0.025))
    with pytest.raises(SceneModelError, match="shrink"):
        separate([a, c])


def test_unique_names():
    assert unique_names(["red_box", "grey_container", "red_box"]) == ["red_box_1", "grey_container", "red_box_2"]


def test_camera_pose_comes_from_the_robots_own_model(shot, results, robot_cpu):
    """Perception places the camera at FK(q0) @ ee_from_cam of the planning model, as a real robot would: the
    simulator's pose agrees with it (< 1 mm, < 1 mrad), and an observation whose recorded camera pose is 5 cm off
    still gives the same objects in the same places."""
    offset = results["depth"].report.camera_offset
    assert offset[0] < 1e-3 and offset[1] < 1e-3
    obs, truth = shot
    wrong = obs.world_from_cam.copy()
    wrong[:3, 3] += (0.05, 0.0, 0.0)
    out = perceive_scene(dataclasses.replace(obs, world_from_cam=wrong), mode="depth", robot=robot_cpu, truth=truth)
    assert out.report.camera_offset[0] == pytest.approx(0.05, abs=1e-3)
    assert all(q.centre_error < 0.01 for q in out.report.objects)


def test_container_far_side_is_pulled_in_by_half_a_window(shot):
    """Stereo extends a surface half a matching window past an occluding edge: a container fit, straight ahead
    of the camera along world +x, comes back narrowed along x by block/2 * depth / fx and moved that half towards
    the camera (closed form); y, its height and boxes that are not containers stay as they were."""
    from tiptop_warp.perception.perceive import _without_far_fattening

    obs = shot[0]
    cam = obs.world_from_cam[:3, 3]
    T = pose_xyz_yaw(cam[0] + 0.3, cam[1], 0.01, 0.0)
    tray = ShapeFit("box", True, T, (0.2, 0.15, 0.02), 0.001, trimesh.creation.box((0.2, 0.15, 0.02)))
    out = _without_far_fattening(tray, obs, 9)
    depth = (T[:3, 3] - cam) @ obs.world_from_cam[:3, 2]
    grow = 4.5 * depth / obs.K[0, 0]
    assert out.size == pytest.approx((0.2 - grow, 0.15, 0.02), abs=1e-9)
    assert out.world_from_object[:3, 3] == pytest.approx(T[:3, 3] - [0.5 * grow, 0.0, 0.0], abs=1e-9)
    box = dataclasses.replace(tray, container=False)
    assert _without_far_fattening(box, obs, 9) is box
