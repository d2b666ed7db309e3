"""The wrist stereo camera against closed forms: table depth from ray-plane intersection, instance pixels
unprojected into the objects' boxes, SGBM depth from the pair; Observation validation and its .npz round trip.

One world (Franka at q_home + 4 objects in the camera's view) is built, settled and rendered once per module.
"""

import subprocess
import sys

import cv2
import numpy as np
import pytest

from tiptop_warp.observation import BACKGROUND_ID, ROBOT_ID, Observation, ObservationError
from tiptop_warp.robot import load_config
from tiptop_warp.sim import SceneBuilder, SceneError, SimWorld
from tiptop_warp.sim.camera import StereoCamera, texture_image

SGBM_DISPARITIES = 128  # [px] search range; the leftmost SGBM_DISPARITIES columns of the left image get none


@pytest.fixture(scope="module")
def world():
    scene = (SceneBuilder()
             .add_box("block", size=(0.04, 0.05, 0.06), xy=(0.45, -0.02), yaw=0.5, colour=(0.8, 0.1, 0.1))
             .add_cylinder("can", radius=0.03, height=0.1, xy=(0.38, -0.15), colour=(0.1, 0.6, 0.2))
             .add_sphere("ball", radius=0.025, xy=(0.33, 0.06), colour=(0.2, 0.3, 0.8))
             .add_tray("tray", xy=(0.52, 0.17), colour=(0.7, 0.6, 0.2))
             .build())
    w = SimWorld(scene, load_config("franka_panda"))
    w.settle(0.3)
    return w


@pytest.fixture(scope="module")
def camera(world):
    return StereoCamera(world)


@pytest.fixture(scope="module")
def obs(world, camera):
    world.reset()
    camera.observe("warm-up")  # the first render compiles / loads the render kernel
    o = camera.observe("put the block in the tray")
    print(f"\nStereoCamera {o.width}x{o.height}, RGB + depth + shape index, both views: "
          f"{camera.last_render_seconds * 1e3:.0f} ms per stereo pair (CPU)")
    return o


def _rays(K: np.ndarray, R: np.ndarray, h: int, w: int) -> np.ndarray:
    """World directions of each pixel's ray, scaled to unit optical-axis depth, shape [h, w, 3]."""
    u, v = np.meshgrid(np.arange(w, dtype=float), np.arange(h, dtype=float))
    cam = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones((h, w))], axis=-1)
    return cam @ R.T


def _unproject(o: Observation, mask: np.ndarray) -> np.ndarray:
    """World points [N, 3] of the masked pixels of the left camera's depth."""
    rays = _rays(o.K, o.world_from_cam[:3, :3], o.height, o.width)
    return o.world_from_cam[:3, 3] + rays[mask] * o.depth[mask][:, None]


def _table_depth(T: np.ndarray, K: np.ndarray, top_z: float, h: int, w: int) -> np.ndarray:
    """Closed-form optical-axis depth of the plane z = top_z seen from world_from_cam T, shape [h, w]."""
    return (top_z - T[2, 3]) / _rays(K, T[:3, :3], h, w)[..., 2]


# ---------------------------------------------------------------- geometry of the rendering
def test_observation_carries_the_camera_pose_and_the_arm(world, camera, obs):
    assert obs.rgb.shape == (2, 480, 640, 3) and obs.rgb.dtype == np.uint8 and obs.has_oracle
    assert obs.K == pytest.approx(world.config.camera.intrinsics) and obs.baseline == pytest.approx(0.06)
    expected = world.link_pose("panda_hand") @ world.config.camera.ee_from_cam
    assert np.abs(obs.world_from_cam - expected).max() < 1e-9
    assert obs.q0 == pytest.approx(world.q()) and obs.instruction == "put the block in the tray"
    left, right = camera.poses()
    assert np.allclose(right[:3, :3], left[:3, :3]) and np.allclose(left[:3, :3].T @ (right[:3, 3] - left[:3, 3]),
                                                                    [0.06, 0.0, 0.0])
    assert obs.world_from_cam[2, 2] < -0.9  # the wrist camera at q_home looks down at the table


def test_table_depth_is_the_ray_plane_intersection(world, obs):
    table = obs.instance_ids == obs.instance_id("table")
    assert table.mean() > 0.5
    err = np.abs(obs.depth - _table_depth(obs.world_from_cam, obs.K, world.scene.table.top_z, obs.height,
                                          obs.width))[table]
    print(f"\ntable depth vs ray-plane: median {np.median(err) * 1e6:.2f} um, max {err.max() * 1e6:.2f} um")
    # well under the 2 mm asked; the 10 um bound also pins OpenCV's pixel centres (a half-pixel shift: ~130 um)
    assert np.median(err) < 1e-5 and np.percentile(err, 99) < 1e-4


def test_depth_is_zero_where_nothing_is_seen(obs):
    background = obs.instance_ids == BACKGROUND_ID
    assert background.any()  # the rows below the table's near edge see nothing
    assert (obs.depth[background] == 0).all() and (obs.depth[~background] > 0.2).all()


def test_instance_pixels_unproject_into_their_objects(world, obs):
    for name in world.objects:
        spec = world.scene.object(name)
        mask = obs.instance_ids == obs.instance_id(name)
        assert mask.sum() > 300, name
        T = world.object_pose(name)
        local = (_unproject(obs, mask) - T[:3, 3]) @ T[:3, :3]  # points in the object frame
        lo, hi = spec.local_bounds()
        if spec.shape == "cylinder":
            outside = np.maximum(np.hypot(local[:, 0], local[:, 1]) - spec.size[0], np.abs(local[:, 2]) - hi[2])
        elif spec.shape == "sphere":
            outside = np.linalg.norm(local, axis=1) - spec.size[0]
        else:
            outside = np.max(np.maximum(local - hi, lo - local), axis=1)
        assert outside.max() < 2e-3, (name, outside.max())
        # and the points cover the object: its top face is seen at the top
        top = (T[:3, :3] @ np.array([0.0, 0.0, hi[2]]) + T[:3, 3])[2]
        assert _unproject(obs, mask)[:, 2].max() == pytest.approx(top, abs=3e-3), name


def test_instance_ids_cover_table_objects_robot_and_background(world, camera, obs):
    assert obs.instance_names == {0: "table", 1: "block", 2: "can", 3: "ball", 4: "tray"}
    assert set(np.unique(obs.instance_ids)) == {BACKGROUND_ID, 0, 1, 2, 3, 4}
    for s, owner in world.shape_owner.items():
        expected = ROBOT_ID if owner in world.robot.link_bodies else obs.instance_id(owner)
        assert camera.shape_instance[s] == expected


def test_stereo_matching_recovers_the_depth(obs):
    grey = [cv2.cvtColor(im, cv2.COLOR_RGB2GRAY) for im in obs.rgb]
    block = 5
    sgbm = cv2.StereoSGBM_create(minDisparity=0, numDisparities=SGBM_DISPARITIES, blockSize=block,
                                 P1=8 * block**2, P2=32 * block**2, uniquenessRatio=5, speckleWindowSize=100,
                                 speckleRange=2, mode=cv2.STEREO_SGBM_MODE_SGBM_3WAY)
    disparity = sgbm.compute(*grey).astype(np.float32) / 16.0
    fb = obs.K[0, 0] * obs.baseline
    matchable = (obs.instance_ids >= 0) & (np.arange(obs.width) >= SGBM_DISPARITIES)[None, :]
    valid = matchable & (disparity > 0.5)
    z_stereo = fb / np.where(valid, disparity, 1.0)
    err = np.abs(z_stereo - obs.depth)
    residual = disparity - fb / np.where(obs.depth > 0, obs.depth, 1.0)  # [px]: the declared baseline's check
    lines = [f"\nSGBM depth vs ground truth, {valid.sum() / matchable.sum() * 100:.0f} % of pixels matched: "
             f"median {np.median(err[valid]) * 1e3:.2f} mm, p90 {np.percentile(err[valid], 90) * 1e3:.1f} mm, "
             f"disparity residual median {np.median(residual[valid]):+.3f} px"]
    assert valid.sum() > 0.8 * matchable.sum()
    assert np.median(err[valid]) < 5e-3 and abs(np.median(residual[valid])) < 0.25
    for k, name in obs.instance_names.items():
        mask = valid & (obs.instance_ids == k)
        if mask.sum() < 500:
            continue  # (mostly in the unmatchable band)
        e = np.median(err[mask])
        lines.append(f"  {name}: {mask.sum()} px, median {e * 1e3:.2f} mm")
        assert e < 1e-2, name
    print("\n".join(lines))


def test_the_camera_follows_the_hand(world, camera, obs):
    world.reset()
    q = world.q() + np.array([0.25, 0.0, 0.0, 0.1, 0.0, -0.15, 0.0])
    for _ in range(300):
        world.step(world.hold_torque(q))
    moved = camera.observe("again")
    hand = world.link_pose("panda_hand")
    world.reset()
    assert np.linalg.norm(moved.world_from_cam[:3, 3] - obs.world_from_cam[:3, 3]) > 0.02
    assert np.abs(moved.world_from_cam - hand @ world.config.camera.ee_from_cam).max() < 1e-9
    table = moved.instance_ids == 0
    err = np.abs(moved.depth - _table_depth(moved.world_from_cam, moved.K, 0.0, moved.height, moved.width))[table]
    assert np.median(err) < 1e-5
    assert not camera.observe("rgb only", oracle=False).has_oracle


def test_textures_are_checkers_that_do_not_repeat(camera):
    assert camera.textured
    tex = texture_image("checker", seed=1, square=0.025, subdivisions=4)
    assert tex.shape == (160, 160, 4) and tex.dtype == np.uint8 and (tex[..., 3] == 255).all()
    squares = tex[::4, ::4, 0].astype(int)
    light = (np.add.outer(np.arange(40), np.arange(40)) % 2).astype(bool)
    assert squares[light].min() > squares[~light].max() - 40  # light squares are lighter ...
    assert np.std(squares[light]) > 10  # ... but each has its own brightness: no period for the matcher
    with pytest.raises(SceneError, match="unknown texture 'wood'"):
        texture_image("wood", 0, 0.01)


# ---------------------------------------------------------------- Observation
def _small(**overrides) -> dict:
    h, w = 4, 6
    fields = dict(rgb=np.zeros((2, h, w, 3), np.uint8), K=np.array([[5.0, 0, 3], [0, 5, 2], [0, 0, 1]]),
                  baseline=0.06, world_from_cam=np.eye(4), q0=np.zeros(7), instruction="stack them",
                  depth=np.full((h, w), 0.5, np.float32), instance_ids=np.zeros((h, w), np.int32),
                  instance_names={0: "table"})
    fields.update(overrides)
    return fields


@pytest.mark.parametrize("field, value, message", [
    ("rgb", np.zeros((2, 4, 6, 3), np.float32), "uint8 stereo pair"),
    ("rgb", np.zeros((4, 6, 3), np.uint8), r"\[2, H, W, 3\]"),
    ("K", np.eye(2), "3x3"),
    ("K", np.array([[-5.0, 0, 3], [0, 5, 2], [0, 0, 1]]), "focal lengths"),
    ("K", np.array([[5.0, 0, 3], [0, 5, 2], [0, 0, 2]]), "pinhole"),
    ("K", np.array([[5.0, 0, 30], [0, 5, 2], [0, 0, 1]]), "principal point"),
    ("baseline", 0.0, "baseline"),
    ("world_from_cam", np.diag([1.0, 1.0, -1.0, 1.0]), "rigid"),
    ("world_from_cam", np.eye(3), "4x4"),
    ("q0", np.array([0.0, np.nan]), "q0"),
    ("instruction", None, "instruction"),
    ("depth", np.zeros((4, 6)), "float32"),
    ("depth", np.full((4, 6), np.nan, np.float32), "NaN"),
    ("instance_ids", np.zeros((4, 6), np.int64), "int32"),
    ("instance_ids", np.full((4, 6), 3, np.int32), r"ids \[3\]"),
    ("instance_names", {0: "table", 1: "table"}, "repeated"),
    ("instance_names", {-1: "table"}, "ids >= 0"),
])
def test_observation_rejects_bad_fields(field, value, message):
    with pytest.raises(ObservationError, match=message):
        Observation(**_small(**{field: value}))


def test_observation_arrays_are_read_only_copies():
    rgb = np.zeros((2, 4, 6, 3), np.uint8)
    o = Observation(**_small(rgb=rgb, instance_ids=np.array([[0, -1, -2, 0, 0, 0]] * 4, np.int32)))
    rgb[:] = 7
    assert (o.rgb == 0).all() and not o.rgb.flags.writeable and not o.depth.flags.writeable
    assert o.instance_id("table") == 0 and (o.height, o.width) == (4, 6)
    with pytest.raises(ObservationError, match="no instance named 'mug'"):
        o.instance_id("mug")


def test_observation_npz_round_trip(obs, tmp_path):
    path = obs.save(tmp_path / "scene")
    assert path.endswith("scene.npz")
    back = Observation.load(path)
    for name in ("rgb", "K", "world_from_cam", "q0", "depth", "instance_ids"):
        a, b = getattr(obs, name), getattr(back, name)
        assert a.dtype == b.dtype and np.array_equal(a, b), name
    assert (back.baseline, back.instruction, back.instance_names) == (obs.baseline, obs.instruction,
                                                                      obs.instance_names)
    rgb_only = Observation(**_small(depth=None, instance_ids=None, instance_names={}))
    back = Observation.load(rgb_only.save(tmp_path / "rgb_only.npz"))
    assert back.depth is None and back.instance_ids is None and not back.has_oracle
    np.savez(tmp_path / "other.npz", x=np.zeros(3))
    with pytest.raises(ObservationError, match="not an observation file"):
        Observation.load(tmp_path / "other.npz")
    with pytest.raises(ObservationError, match="cannot read"):
        Observation.load(tmp_path / "missing.npz")


def test_observation_module_needs_no_simulator():
    code = ("import sys, tiptop_warp.observation; "
            "assert not {'newton', 'warp', 'tiptop_warp.sim'} & set(sys.modules), sorted(sys.modules)")
    subprocess.run([sys.executable, "-c", code], check=True)
