"""Scene builder: resting poses, support faces, and one SceneError per kind of invalid scene."""

import numpy as np
import pytest
import trimesh

from tiptop_warp.errors import TiptopError
from tiptop_warp.scene.specs import TRAY_WALL
from tiptop_warp.sim import ObjectSpec, SceneBuilder, SceneError, pose_xyz_yaw, resting_pose


def test_scene_error_is_a_value_error():
    assert issubclass(SceneError, ValueError) and issubclass(SceneError, TiptopError)


def test_objects_rest_on_the_table_and_on_each_other():
    scene = (SceneBuilder().table(top_z=0.1)
             .add_box("block", size=(0.04, 0.04, 0.05), xy=(0.5, 0.0), yaw=0.3)
             .add_cylinder("can", radius=0.03, height=0.1, xy=(0.6, 0.2))
             .add_sphere("ball", radius=0.025, xy=(0.7, -0.2))
             .add_tray("tray", xy=(0.5, -0.3))
             .add_box("cube", size=(0.04, 0.04, 0.04), xy=(0.5, -0.3), on="tray")
             .build())
    z = {o.name: o.world_from_object[2, 3] for o in scene.objects}
    assert z["block"] == pytest.approx(0.125) and z["can"] == pytest.approx(0.15) and z["ball"] == pytest.approx(0.125)
    assert z["tray"] == pytest.approx(0.11) and z["cube"] == pytest.approx(0.1 + TRAY_WALL + 0.02)
    R = scene.object("block").world_from_object[:3, :3]
    assert np.allclose(R, pose_xyz_yaw(0, 0, 0, 0.3)[:3, :3])
    assert scene.object("tray").static and scene.object("tray").is_container
    assert scene.names == ("block", "can", "ball", "tray", "cube")
    face = scene.object("tray").support()
    assert face.half_xy == pytest.approx([0.1 - TRAY_WALL, 0.075 - TRAY_WALL])


def test_mesh_object_rests_on_its_lowest_vertex(tmp_path):
    path = str(tmp_path / "wedge.stl")
    trimesh.creation.box(extents=(0.04, 0.06, 0.08)).export(path)
    scene = SceneBuilder().add_mesh("wedge", path, scale=0.5, xy=(0.5, 0.0)).build()
    spec = scene.object("wedge")
    assert spec.world_from_object[2, 3] == pytest.approx(0.02)
    lo, hi = spec.local_bounds()
    assert hi - lo == pytest.approx([0.02, 0.03, 0.04])


def test_static_objects_may_hang_and_carry_objects():
    """A static shelf board in the air is allowed, and a box resting on it is supported (not floating)."""
    SceneBuilder().add_box("board", size=(0.2, 0.2, 0.02), xy=(0.5, 0.0), z=0.3, static=True) \
        .add_box("on_board", size=(0.04,) * 3, xy=(0.55, 0.05), on="board").build()


def test_stacked_and_touching_objects_are_allowed():
    SceneBuilder().add_box("a", size=(0.04, 0.04, 0.04), xy=(0.5, 0.0)) \
        .add_box("b", size=(0.04, 0.04, 0.04), xy=(0.54, 0.0)) \
        .add_box("c", size=(0.04, 0.04, 0.04), xy=(0.5, 0.0), on="a").build()


@pytest.mark.parametrize("build, match", [
    (lambda b: b.add_box("a", size=(0.04, 0.04, 0.04), xy=(0.5, 0)).add_box("a", size=(0.04,) * 3, xy=(0.6, 0)),
     "duplicate object name 'a'"),
    (lambda b: b.add_box("table", size=(0.04,) * 3, xy=(0.5, 0)), "'table' is reserved"),
    (lambda b: b.add_box("neg", size=(0.04, -0.04, 0.04), xy=(0.5, 0)), "'neg'.*positive"),
    (lambda b: b.add_cylinder("flat", radius=0.03, height=0.0, xy=(0.5, 0)), "'flat'.*positive"),
    (lambda b: b.add_sphere("dot", radius=-0.01, xy=(0.5, 0)), "'dot'.*positive"),
    (lambda b: b.add_box("short", size=(0.04, 0.04), xy=(0.5, 0)), "'short'.*3 finite"),
    (lambda b: b.add_box("light", size=(0.04,) * 3, xy=(0.5, 0), mass=0.0), "'light'.*positive mass"),
    (lambda b: b.add_box("slick", size=(0.04,) * 3, xy=(0.5, 0), friction=-1), "'slick'.*friction"),
    (lambda b: b.add_box("red", size=(0.04,) * 3, xy=(0.5, 0), colour=(2, 0, 0)), "'red'.*colour"),
    (lambda b: b.add_box("far", size=(0.04,) * 3, xy=(1.5, 0)), "'far' is off the table"),
    (lambda b: b.add_box("edge", size=(0.1,) * 3, xy=(0.98, 0)), "'edge' is off the table"),
    (lambda b: b.add_box("sunk", size=(0.04,) * 3, xy=(0.5, 0), z=0.0), "'sunk' sinks 20.0 mm into the table"),
    (lambda b: b.add_box("a", size=(0.04,) * 3, xy=(0.5, 0)).add_box("b", size=(0.04,) * 3, xy=(0.52, 0.01)),
     "'a' and 'b' overlap by 20.0 mm"),
    (lambda b: b.add_box("a", size=(0.08, 0.02, 0.04), xy=(0.5, 0)).add_box("b", size=(0.08, 0.02, 0.04),
                                                                             xy=(0.5, 0.03), yaw=1.2),
     "'a' and 'b' overlap"),
    (lambda b: b.add_box("c", size=(0.04,) * 3, xy=(0.5, 0), on="nothing"), "'c' is to rest on 'nothing'"),
    (lambda b: b.add_mesh("ghost", "/no/such/file.stl", xy=(0.5, 0)), "'ghost': mesh file .* does not exist"),
    (lambda b: b.add_tray("tiny", size=(0.01, 0.1, 0.02), xy=(0.5, 0)), "'tiny'.*too small"),
    # issue 10: each of these built before and fell, floated or raised from deep inside numpy / a dataclass
    (lambda b: b.add_box("under", size=(0.04,) * 3, xy=(0.5, 0), z=-0.5), "'under' is 520.0 mm below the table"),
    (lambda b: b.add_box("hover", size=(0.04,) * 3, xy=(0.5, 0), z=0.3), "'hover' floats: its bottom is 280.0 mm"),
    (lambda b: b.add_box("a", size=(0.04,) * 3, xy=(0.5, 0)).add_box("off", size=(0.04,) * 3, xy=(0.7, 0.2), on="a"),
     "'off' floats: its bottom is 40.0 mm"),
    (lambda b: b.add_box("xyz", size=(0.04,) * 3, xy=(0.5, 0, 1)), r"'xyz': xy \(x, y\) \[m\] must be 2 finite"),
    (lambda b: b.add_box("typo", size=(0.04,) * 3, xy=(0.5, 0), colur=(1, 0, 0)), "'typo': unknown option.*colur"),
    (lambda b: b.add_box("s", size=(0.04,) * 3, xy="0.5, 0"), "'s': xy .* must be numbers"),
    (lambda b: b.add_box("y", size=(0.04,) * 3, xy=(0.5, 0), yaw=float("nan")), "'y': yaw"),
    (lambda b: b.add_box("big", size=(0.04,) * 3, xy=(0.5, 10**400)), r"'big': xy.*numbers, got .{1,60}$"),
])
def test_invalid_scenes_raise_scene_error_naming_the_object(build, match):
    with pytest.raises(SceneError, match=match):
        build(SceneBuilder()).build()


def test_objects_in_a_tray_do_not_overlap_its_rim_but_across_it_do():
    b = SceneBuilder().add_tray("tray", xy=(0.5, 0.0)).add_box("in", size=(0.04,) * 3, xy=(0.5, 0.0), on="tray")
    b.build()
    b.add_box("rim", size=(0.04,) * 3, xy=(0.6, 0.0))  # straddles the tray's +x wall
    with pytest.raises(SceneError, match="'tray' and 'rim' overlap"):
        b.build()


def test_unloadable_mesh_names_the_object(tmp_path):
    path = tmp_path / "junk.stl"
    path.write_bytes(b"this is not a mesh")
    with pytest.raises(SceneError, match="'junk'.*cannot be loaded"):
        SceneBuilder().add_mesh("junk", str(path), xy=(0.5, 0.0)).build()


def test_unknown_shape_and_bad_pose():
    with pytest.raises(SceneError, match="'blob': unknown shape 'blob_shape'"):
        ObjectSpec("blob", "blob_shape", (0.1,), np.eye(4))
    with pytest.raises(SceneError, match="'skew'.*rigid"):
        ObjectSpec("skew", "sphere", (0.1,), np.diag([2.0, 1, 1, 1]))


def test_static_objects_need_no_mass_and_unknown_names_raise():
    scene = SceneBuilder().add_box("shelf", size=(0.1, 0.1, 0.02), xy=(0.5, 0.0), mass=0.0, static=True).build()
    with pytest.raises(SceneError, match="no object 'mug'.*shelf"):
        scene.object("mug")


def test_resting_pose_puts_the_lowest_point_on_the_surface():
    can = ObjectSpec("can", "cylinder", (0.03, 0.1), np.eye(4))
    T = resting_pose(can, (0.5, 0.1), 0.5, surface_z=0.2)
    assert T[:3, 3] == pytest.approx([0.5, 0.1, 0.25])
