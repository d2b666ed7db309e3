"""Perception's geometry front half (depth, point cloud, table, segments) against independent references:
NumPy twins of the kernels, scipy connected components, least-squares planes and the renderer's ground truth.

One world (Franka at q_capture, a box touching a cylinder of another colour, a sphere and a tray) and one empty
table are rendered once per module; the stereo pipeline's stages are run once on it and timed.
"""

import time

import numpy as np
import pytest
import scipy.sparse as sp
from conftest import DEVICES
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from tiptop_warp.kernels import perception as kp
from tiptop_warp.observation import Observation
from tiptop_warp.perception.cloud import CloudConfig, point_cloud
from tiptop_warp.perception.depth import StereoConfig, ground_truth_depth, stereo_depth
from tiptop_warp.perception.segment import segment_objects, segments_from_instances
from tiptop_warp.perception.table import TableConfig, fit_table
from tiptop_warp.perception.types import (
    DepthError,
    DepthImage,
    EmptyPointCloudError,
    NoObjectsError,
    NoTableError,
    PointCloud,
)


# ---------------------------------------------------------------- rendered scenes
def _observe(builder) -> Observation:
    from tiptop_warp.robot import load_config
    from tiptop_warp.sim import SimWorld
    from tiptop_warp.sim.camera import StereoCamera

    config = load_config("franka_panda")
    world = SimWorld(builder.robot(config.camera.q_capture).build(), config)
    world.settle(0.3)
    return StereoCamera(world).observe("put the block in the tray")


@pytest.fixture(scope="module")
def obs() -> Observation:
    from tiptop_warp.sim import SceneBuilder

    return _observe(SceneBuilder()
                    .add_box("block", size=(0.05, 0.05, 0.05), xy=(0.50, -0.08), colour=(0.85, 0.1, 0.1))
                    .add_cylinder("can", radius=0.03, height=0.1, xy=(0.50, -0.025), colour=(0.1, 0.2, 0.85))
                    .add_sphere("ball", radius=0.025, xy=(0.65, -0.05), colour=(0.9, 0.8, 0.1))
                    .add_tray("tray", xy=(0.62, 0.15), colour=(0.1, 0.6, 0.2)))


@pytest.fixture(scope="module")
def empty_obs() -> Observation:
    from tiptop_warp.sim import SceneBuilder

    return _observe(SceneBuilder())


@pytest.fixture(scope="module")
def robot_spheres(obs):
    from tiptop_warp.robot import load_robot

    s = load_robot("franka_panda", device="cpu").spheres(obs.q0[None])[0]
    return s[:, :3], s[:, 3]


@pytest.fixture(scope="module")
def stereo(obs, robot_spheres):
    """The stereo pipeline run once: depth, cloud, table, segments, and the seconds of each stage."""
    stereo_depth(obs)  # warm-up: loads the kernel modules once
    times, out = {}, {}
    start = time.perf_counter()
    out["depth"] = stereo_depth(obs)
    times["depth"] = time.perf_counter() - start
    start = time.perf_counter()
    out["cloud"] = point_cloud(obs, out["depth"], robot_spheres=robot_spheres)
    times["cloud"] = time.perf_counter() - start
    start = time.perf_counter()
    out["table"] = fit_table(out["cloud"])
    times["table"] = time.perf_counter() - start
    start = time.perf_counter()
    out["segments"] = segment_objects(out["cloud"], out["table"])
    times["segments"] = time.perf_counter() - start
    print("\nstereo pipeline on a 640x480 pair (CPU): " + ", ".join(f"{k} {v * 1e3:.0f} ms" for k, v in times.items()))
    return out


def _unproject_numpy(depth, K, T):
    h, w = depth.shape
    u, v = np.meshgrid(np.arange(w, dtype=float), np.arange(h, dtype=float))
    cam = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones((h, w))], -1) * depth[..., None]
    return cam @ T[:3, :3].T + T[:3, 3]


def _pixel_iou(pixels: np.ndarray, truth: np.ndarray) -> float:
    mask = np.zeros(truth.size, bool)
    mask[pixels] = True
    return float((mask & truth).sum() / (mask | truth).sum())


# ---------------------------------------------------------------- kernels vs NumPy / scipy
@pytest.mark.parametrize("device", DEVICES)
def test_unprojection_kernel_matches_numpy(device):
    """unproject vs a NumPy twin of p = T @ (K^-1 [u, v, 1] d) on random depths; flags vs the depth range and
    a brute-force point-in-sphere test."""
    rng = np.random.default_rng(0)
    depth = rng.uniform(0.1, 1.2, (48, 64)).astype(np.float32)
    depth[rng.random(depth.shape) < 0.1] = np.nan
    depth[rng.random(depth.shape) < 0.05] = 0.0
    K = np.array([[80.0, 0, 31.5], [0, 82.0, 24.0], [0, 0, 1]])
    c, s = np.cos(0.4), np.sin(0.4)
    T = np.array([[c, 0, s, 0.3], [0, 1, 0, -0.1], [-s, 0, c, 0.6], [0, 0, 0, 1.0]]) @ np.diag([1, -1, -1, 1.0])
    centres, radii = rng.uniform(-0.2, 0.6, (5, 3)), rng.uniform(0.05, 0.15, 5)
    points, flags = kp.unproject(depth, K, T, min_depth=0.2, max_depth=1.0, sphere_centres=centres,
                                 sphere_radii=radii, margin=0.01, device=device)
    ref = _unproject_numpy(depth.astype(float), K, T)
    in_range = (depth >= 0.2) & (depth <= 1.0)
    assert np.abs(points[in_range] - ref[in_range]).max() < 1e-5
    inside = (np.linalg.norm(ref[..., None, :] - centres, axis=-1) < radii + 0.01).any(-1)
    expected = np.where(~in_range, kp.FLAG_DEPTH, np.where(inside, kp.FLAG_ROBOT, kp.FLAG_VALID))
    near_surface = np.abs(np.linalg.norm(ref[..., None, :] - centres, axis=-1) - radii - 0.01).min(-1) < 1e-5
    assert np.array_equal(flags[~near_surface], expected[~near_surface])
    assert (flags == kp.FLAG_ROBOT).sum() > 50 and (flags == kp.FLAG_VALID).sum() > 500


@pytest.mark.parametrize("device", DEVICES)
def test_plane_inlier_counts_match_numpy(device):
    """plane_inlier_counts vs |n . p - d| <= threshold counted in NumPy, over more points than one chunk."""
    rng = np.random.default_rng(1)
    points = rng.uniform(-1, 1, (3 * kp.SCORE_CHUNK + 17, 3)).astype(np.float32)
    n = rng.normal(size=(40, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    planes = np.concatenate([n, rng.uniform(-0.5, 0.5, (40, 1))], axis=1).astype(np.float32)
    planes[3] = 0.0  # a rejected hypothesis scores nothing
    counts = kp.plane_inlier_counts(points, planes, 0.02, device=device)
    dist = np.abs(points.astype(float) @ planes[:, :3].T.astype(float) - planes[:, 3].astype(float))
    ref = (dist <= 0.02).sum(axis=0)
    ref[3] = 0
    assert np.abs(counts - ref).max() <= 2  # float32 rounding at the threshold
    assert counts[3] == 0
    mask = kp.plane_inliers(points, planes[0], 0.02, device=device)
    assert np.abs(int(mask.sum()) - ref[0]) <= 2


@pytest.mark.parametrize("device", DEVICES)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_clustering_matches_scipy_connected_components(device, seed):
    """cluster_labels vs scipy connected_components on the radius graph (cKDTree pairs) with the colour
    criterion: the same partition, every component labelled by its smallest index."""
    rng = np.random.default_rng(seed)
    n = 2500
    points = rng.uniform(0, 0.3, (n, 3)).astype(np.float32) * np.float32([1, 1, 0.1])
    colours = rng.uniform(0, 100, (n, 3)).astype(np.float32) * np.float32([1, 0.3, 0.3])
    radius, threshold = 0.012, 40.0
    labels = kp.cluster_labels(points, colours, radius=radius, colour_threshold=threshold, device=device)
    pairs = cKDTree(points.astype(float)).query_pairs(radius, output_type="ndarray")
    pairs = pairs[np.linalg.norm(colours[pairs[:, 0]].astype(float) - colours[pairs[:, 1]], axis=1) <= threshold]
    count, ref = connected_components(sp.coo_matrix((np.ones(len(pairs)), pairs.T), shape=(n, n)), directed=False)
    smallest = np.full(count, n)
    np.minimum.at(smallest, ref, np.arange(n))
    assert 20 < count < n - 100  # neither all singletons nor one blob
    assert np.array_equal(labels, smallest[ref])


# ---------------------------------------------------------------- depth and cloud on the rendered scene
def test_ground_truth_cloud_of_the_table_lies_on_z0(obs, robot_spheres):
    """Ground-truth depth unprojected by the kernel: every table pixel's point is on z = 0 within 0.1 mm."""
    depth = ground_truth_depth(obs)
    assert np.isnan(depth.depth[obs.depth == 0]).all() and (depth.depth[obs.depth > 0] > 0).all()
    cloud = point_cloud(obs, depth, robot_spheres=robot_spheres)
    table = obs.instance_ids.reshape(-1)[cloud.pixels] == obs.instance_id("table")
    assert table.sum() > 100_000
    assert np.abs(cloud.points[table, 2]).max() < 1e-4
    assert np.array_equal(cloud.colours, obs.rgb[0].reshape(-1, 3)[cloud.pixels])


def test_stereo_depth_error_against_ground_truth(obs, stereo):
    """SGBM depth vs the renderer's depth at 0.5-0.8 m: median |error| <= 5 mm; invalid pixels are NaN (never
    0), the leftmost num_disparities columns among them; the share of valid pixels is reported."""
    depth, truth = stereo["depth"].depth, obs.depth
    config = StereoConfig()
    band = (truth >= 0.5) & (truth <= 0.8)
    valid = np.isfinite(depth)
    err = np.abs(depth - truth)[valid & band]
    matchable = band.copy()
    matchable[:, :config.num_disparities] = False
    print(f"\nstereo depth at 0.5-0.8 m: median |error| {np.median(err) * 1e3:.2f} mm, 90th pct "
          f"{np.percentile(err, 90) * 1e3:.1f} mm; valid {(valid & band).sum() / band.sum():.1%} of the pixels, "
          f"{(valid & matchable).sum() / matchable.sum():.1%} right of the disparity range")
    assert np.median(err) <= 5e-3
    assert (valid & matchable).sum() / matchable.sum() > 0.85
    assert not (depth == 0).any() and not valid[:, :config.num_disparities - 1].any()
    assert (depth[valid] >= config.min_depth).all() and (depth[valid] <= config.max_depth).all()


def test_robot_spheres_remove_points():
    """Points inside a sphere grown by the margin leave the cloud; EmptyPointCloudError when nothing is left."""
    K = np.array([[50.0, 0, 10], [0, 50.0, 10], [0, 0, 1]])
    obs = Observation(rgb=np.zeros((2, 20, 20, 3), np.uint8), K=K, baseline=0.06, world_from_cam=np.eye(4),
                      q0=np.zeros(7), instruction="")
    depth = DepthImage(np.full((20, 20), 0.5, np.float32), "stereo")
    cloud = point_cloud(obs, depth, robot_spheres=(np.array([[0.0, 0.0, 0.5]]), np.array([0.02])),
                        config=CloudConfig(robot_margin=0.01))
    assert len(cloud) < 400 and (np.linalg.norm(cloud.points - [0, 0, 0.5], axis=1) >= 0.03 - 1e-6).all()
    with pytest.raises(EmptyPointCloudError, match="robot"):
        point_cloud(obs, depth, robot_spheres=(np.array([[0.0, 0.0, 0.5]]), np.array([1.0])))


# ---------------------------------------------------------------- table
def test_ransac_recovers_a_tilted_plane_with_outliers():
    """A plane tilted 4 deg with 1 mm noise and 30 % outliers: the fit's normal and offset vs the least-squares
    plane of the true inliers (and the generating plane)."""
    rng = np.random.default_rng(3)
    tilt = np.radians(4.0)
    normal = np.array([np.sin(tilt), 0.0, np.cos(tilt)])
    xy = rng.uniform([0.3, -0.3], [0.9, 0.3], (7000, 2))
    z = (0.05 - normal[0] * xy[:, 0]) / normal[2] + rng.normal(0, 0.001, 7000)
    inliers = np.column_stack([xy, z])
    outliers = rng.uniform([0.3, -0.3, -0.1], [0.9, 0.3, 0.3], (3000, 3))
    points = np.concatenate([inliers, outliers]).astype(np.float32)
    cloud = PointCloud(points, np.zeros((10000, 3), np.uint8), np.arange(10000), (100, 100))
    plane = fit_table(cloud, TableConfig(inlier_threshold=0.004))
    centre = inliers.mean(axis=0)
    ls = np.linalg.svd(inliers - centre)[2][2]
    ls *= np.sign(ls[2])
    assert np.degrees(np.arccos(min(1.0, plane.normal @ ls))) < 0.1
    assert abs(plane.offset - ls @ centre) < 5e-4 and abs(plane.offset - 0.05) < 1e-3
    truth = np.zeros(10000, bool)
    truth[:7000] = True
    found = np.zeros(10000, bool)
    found[plane.inliers] = True
    assert (found & truth).sum() / truth.sum() > 0.99 and (found & ~truth).sum() < 150


def test_rendered_table_is_at_height_zero(stereo):
    """The stereo cloud's table: normal within 0.5 deg of +z, height within 2 mm of the true 0, bounds inside
    what the camera sees (x 0.3-0.99 m)."""
    plane = stereo["table"]
    assert plane.normal[2] > np.cos(np.radians(0.5)) and abs(plane.height) < 2e-3
    assert 0.24 < plane.lo[0] < 0.35 and 0.85 < plane.hi[0] < 1.0 and plane.lo[1] < -0.2 and plane.hi[1] > 0.2
    print(f"\nstereo table: height {plane.height * 1e3:+.2f} mm, tilt "
          f"{np.degrees(np.arccos(plane.normal[2])):.3f} deg, {len(plane.inliers)} inliers")


def test_vertical_wall_has_no_table():
    """Points on a vertical wall (and too few points) raise NoTableError naming the reason."""
    rng = np.random.default_rng(4)
    wall = np.column_stack([np.full(5000, 0.7), rng.uniform(-0.3, 0.3, 5000), rng.uniform(0, 0.5, 5000)])
    cloud = PointCloud(wall.astype(np.float32), np.zeros((5000, 3), np.uint8), np.arange(5000), (50, 100))
    with pytest.raises(NoTableError, match="horizontal"):
        fit_table(cloud)
    with pytest.raises(NoTableError, match="too few"):
        fit_table(cloud.subset(np.arange(10)))


# ---------------------------------------------------------------- segments
def _check_segments(obs, segments, min_iou: float) -> dict[str, float]:
    ids = obs.instance_ids.reshape(-1)
    ious = {}
    for k, name in obs.instance_names.items():
        if name == "table":
            continue
        truth = ids == k
        scores = [_pixel_iou(s.cloud.pixels, truth) for s in segments]
        best = int(np.argmax(scores))
        ious[name] = scores[best]
        assert scores[best] >= min_iou, (name, scores[best])
        assert sorted(scores)[-2:][0] < 0.1  # no second segment of the same object
    return ious


def test_stereo_segments_match_the_instance_masks(obs, stereo):
    """Each of the 4 objects (a box touching a cylinder of another colour, a sphere, a tray) gets one segment of
    pixel IoU >= 0.85 with its ground-truth instance mask, and there are no others (the slivers of table texture
    that block matching drags along the objects' edges are dropped); segments are sorted by centroid x then y."""
    segments = stereo["segments"]
    ious = _check_segments(obs, segments, 0.85)
    assert len(segments) == 4
    print("\nstereo segment IoU: " + ", ".join(f"{k} {v:.3f}" for k, v in ious.items()) +
          f" ({len(segments)} segments)")
    centroids = [tuple(s.cloud.points.mean(axis=0)[:2]) for s in segments]
    assert centroids == sorted(centroids)
    for s in segments:
        assert np.array_equal(s.cloud.points, stereo["cloud"].points[s.index])


def test_ground_truth_depth_segments_and_instances(obs, robot_spheres):
    """With ground-truth depth the clusters match the instance masks to IoU >= 0.95, and the segmented mode's
    segments are the instance masks themselves."""
    cloud = point_cloud(obs, ground_truth_depth(obs), robot_spheres=robot_spheres)
    segments = segment_objects(cloud, fit_table(cloud))
    assert len(segments) == 4
    _check_segments(obs, segments, 0.95)
    oracle = segments_from_instances(obs, cloud)
    assert len(oracle) == 4
    _check_segments(obs, oracle, 0.999)


def test_empty_table_has_no_objects(empty_obs):
    """An empty table: the table is found, then NoObjectsError."""
    cloud = point_cloud(empty_obs, stereo_depth(empty_obs))
    with pytest.raises(NoObjectsError):
        segment_objects(cloud, fit_table(cloud))


def test_all_nan_depth_raises_depth_error(obs):
    """Blank images and all-NaN / all-zero depth raise DepthError, not an OpenCV or Warp traceback."""
    blank = Observation(rgb=np.zeros_like(obs.rgb), K=obs.K, baseline=obs.baseline,
                        world_from_cam=obs.world_from_cam, q0=obs.q0, instruction="",
                        depth=np.zeros_like(obs.depth))
    with pytest.raises(DepthError, match="stereo"):
        stereo_depth(blank)
    with pytest.raises(DepthError, match="ground truth"):
        ground_truth_depth(blank)
    with pytest.raises(EmptyPointCloudError):
        point_cloud(obs, DepthImage(np.full(obs.depth.shape, np.nan, np.float32), "stereo"))


def test_table_and_segments_are_deterministic(stereo):
    """The same cloud and seed give the same table and the same segments, point for point."""
    cloud = stereo["cloud"]
    plane = fit_table(cloud)
    assert np.array_equal(plane.inliers, stereo["table"].inliers) and plane.offset == stereo["table"].offset
    again = segment_objects(cloud, plane)
    assert [s.index.tolist() for s in again] == [s.index.tolist() for s in stereo["segments"]]
