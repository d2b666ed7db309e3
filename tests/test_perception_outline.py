"""Kinds and footprints from the image silhouette (tiptop_warp/perception/outline.py, shapes.fit_shape with a view).

References are independent of the fitted model: the image is ray cast per pixel against the true solid (slab test
for a box, quadratic for a cylinder's side and a ball, discs for caps), coloured against a grey table; the points
are the solid's surface samples the camera sees with stereo-like noise along the ray (tests/
test_perception_shapes.py), and, as stereo does to small objects, with the depth of a cube's corners lost and its
top domed. Sizes are the sampled solids' closed-form ones.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_perception_shapes import TABLE_Z, table_plane, view_box, view_cylinder, view_sphere, yaw_of

from tiptop_warp.perception import shapes
from tiptop_warp.perception.outline import CameraView, silhouette
from tiptop_warp.perception.segment import normalised_lab
from tiptop_warp.perception.types import PointCloud, Segment

H, W, F = 480, 640, 600.0
K = np.array([[F, 0.0, 320.0], [0.0, F, 240.0], [0.0, 0.0, 1.0]])
TABLE_RGB = (120, 120, 118)
OBJECT_RGB = (200, 30, 30)


def camera(target, elevation_deg=62.0, azimuth_deg=-160.0, distance=0.7) -> np.ndarray:
    """world_from_cam [4, 4] (OpenCV axes) of a camera `distance` [m] from `target` looking at it."""
    el, az = np.radians(elevation_deg), np.radians(azimuth_deg)
    centre = np.asarray(target) + distance * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    z = (np.asarray(target) - centre) / np.linalg.norm(np.asarray(target) - centre)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    T[:3, 3] = centre
    return T


def rays(T: np.ndarray) -> np.ndarray:
    """World directions [H * W, 3] of the pixels' rays."""
    v, u = np.mgrid[:H, :W]
    d = np.stack([(u - K[0, 2]) / F, (v - K[1, 2]) / F, np.ones_like(u, float)], axis=-1).reshape(-1, 3)
    return d @ T[:3, :3].T


def hits_box(o, d, centre, size, yaw) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    a, b = (o - centre) @ R, d @ R
    h = 0.5 * np.asarray(size)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (-h - a) / b, (h - a) / b
    return np.nanmax(np.minimum(t1, t2), axis=1) <= np.nanmin(np.maximum(t1, t2), axis=1)


def hits_cylinder(o, d, xy, radius, height) -> np.ndarray:
    p = o[:2] - np.asarray(xy)
    a, b, c = (d[:, :2] ** 2).sum(1), 2 * d[:, :2] @ p, p @ p - radius ** 2
    disc = b * b - 4 * a * c
    hit = np.zeros(len(d), bool)
    for sign in (-1.0, 1.0):  # the side between the caps
        t = (-b + sign * np.sqrt(np.maximum(disc, 0))) / (2 * a)
        z = o[2] + t * d[:, 2]
        hit |= (disc >= 0) & (z >= TABLE_Z) & (z <= TABLE_Z + height)
    t = (TABLE_Z + height - o[2]) / d[:, 2]  # the top cap
    q = o[:2] + t[:, None] * d[:, :2] - xy
    return hit | ((q ** 2).sum(1) <= radius ** 2)


def hits_sphere(o, d, centre, radius) -> np.ndarray:
    p = o - centre
    b = d @ p
    return b * b - (d * d).sum(1) * (p @ p - radius ** 2) >= 0


def view_of(hit: np.ndarray, T: np.ndarray, segment_pixels: np.ndarray) -> CameraView:
    rgb = np.tile(np.array(TABLE_RGB, np.uint8), (H * W, 1))
    rgb[hit] = OBJECT_RGB
    taken = np.zeros(H * W, bool)
    taken[segment_pixels] = True
    return CameraView(normalised_lab(rgb).reshape(H, W, 3), K, T, taken, normalised_lab(np.array([TABLE_RGB]))[0])


def stereo_like(points: np.ndarray, T: np.ndarray, hit: np.ndarray) -> Segment:
    """The points as a segment whose pixels are their projections (kept where the ray hits the object)."""
    p = (points - T[:3, 3]) @ T[:3, :3]
    u = np.round(p[:, 0] / p[:, 2] * F + K[0, 2]).astype(int)
    v = np.round(p[:, 1] / p[:, 2] * F + K[1, 2]).astype(int)
    pix = v * W + u
    keep = (u >= 0) & (u < W) & (v >= 0) & (v < H) & hit[np.clip(pix, 0, H * W - 1)]
    pix, index = np.unique(pix[keep], return_index=True)
    pts = points[keep][index]
    cloud = PointCloud(pts.astype(np.float32), np.tile(np.array(OBJECT_RGB, np.uint8), (len(pts), 1)), pix, (H, W))
    return Segment(cloud, np.arange(len(pts)))


def blur_cube(points: np.ndarray, centre_xy, side: float, yaw: float, rng) -> np.ndarray:
    """A cube's points as stereo gives them: the depth within 8 mm of a vertical edge lost (the left-right check
    drops the corners), the top lowered towards its border (block matching averages it with the table)."""
    c, s = np.cos(yaw), np.sin(yaw)
    u = (points[:, :2] - centre_xy) @ np.array([[c, -s], [s, c]])
    to_edge = 0.5 * side - np.abs(u)
    corner = np.hypot(*np.clip(0.008 - to_edge, 0, None).T) > 0.0
    out = points[~corner | (rng.uniform(size=len(points)) < 0.1)].copy()
    rim = np.clip(0.008 - (0.5 * side - np.abs((out[:, :2] - centre_xy) @ np.array([[c, -s], [s, c]]))).min(1), 0, None)
    top = out[:, 2] > TABLE_Z + side - 0.003
    out[top, 2] -= 0.6 * rim[top]
    return out


@pytest.mark.parametrize("side,yaw", [(0.045, 0.4), (0.05, -0.2), (0.04, 1.1)])
def test_stereo_like_cube_is_a_box_from_its_silhouette(side, yaw):
    """A 4-5 cm cube whose corners lost their depth and whose top is domed (as stereo sees it) is a box with its
    sides within 3 mm and its yaw within 5 degrees (modulo a quarter turn) by its silhouette."""
    rng = np.random.default_rng(11)
    xy = np.array([0.52, -0.08])
    T = camera([*xy, TABLE_Z + 0.5 * side])
    hit = hits_box(T[:3, 3], rays(T), np.array([*xy, TABLE_Z + 0.5 * side]), (side, side, side), yaw)
    seg = stereo_like(blur_cube(view_box(rng, xy, (side, side, side), yaw), xy, side, yaw, rng), T, hit)
    fit = shapes.fit_shape(seg, table_plane(), view=view_of(hit, T, seg.cloud.pixels))
    assert fit.kind == "box", fit
    assert np.abs(np.subtract(fit.size[:2], side)).max() < 0.003, fit.size
    d = (yaw_of(fit.world_from_object) - yaw + 0.25 * np.pi) % (0.5 * np.pi) - 0.25 * np.pi
    assert abs(d) < np.radians(5) and np.abs(fit.world_from_object[:2, 3] - xy).max() < 0.003


@pytest.mark.parametrize("radius,height", [(0.033, 0.101), (0.0425, 0.033), (0.03, 0.1)])
def test_can_is_a_cylinder_from_its_silhouette(radius, height):
    """YCB soup and tuna cans: a cylinder with its radius within 2 mm and its axis within 3 mm."""
    rng = np.random.default_rng(12)
    xy = np.array([0.48, 0.05])
    T = camera([*xy, TABLE_Z + 0.5 * height], azimuth_deg=-150.0)
    hit = hits_cylinder(T[:3, 3], rays(T), xy, radius, height)
    seg = stereo_like(view_cylinder(rng, xy, radius, height), T, hit)
    fit = shapes.fit_shape(seg, table_plane(), view=view_of(hit, T, seg.cloud.pixels))
    assert fit.kind == "cylinder", fit
    assert abs(fit.size[0] - radius) < 0.002 and np.abs(fit.world_from_object[:2, 3] - xy).max() < 0.003


@pytest.mark.parametrize("radius", [0.026, 0.0325])
def test_ball_is_a_sphere_from_its_silhouette(radius):
    """A plum and a tennis ball (YCB radii): a sphere with its radius within 2 mm."""
    rng = np.random.default_rng(13)
    xy = np.array([0.55, 0.0])
    centre = np.array([*xy, TABLE_Z + radius])
    T = camera(centre, elevation_deg=58.0)
    hit = hits_sphere(T[:3, 3], rays(T), centre, radius)
    seg = stereo_like(view_sphere(rng, xy, radius), T, hit)
    fit = shapes.fit_shape(seg, table_plane(), view=view_of(hit, T, seg.cloud.pixels))
    assert fit.kind == "sphere", fit
    assert abs(fit.size[0] - radius) < 0.002


def test_object_of_the_table_colour_has_no_silhouette():
    """Without a colour edge the silhouette is not traced (the RMS rule decides)."""
    T = camera([0.5, 0.0, TABLE_Z])
    pixels = np.arange(200 * W + 300, 200 * W + 340)
    view = view_of(np.zeros(H * W, bool), T, pixels)
    assert silhouette(pixels, view) is None


def _two_touching_tops(colour_a, colour_b, gap=0.004, spacing=0.00125):
    """A cloud of a grey table (z 0) and the tops (z 5 cm) of two 4 cm squares `gap` [m] apart along x, the
    points between them blended from both colours (a colour ramp, as the pixels across a narrow gap are); one
    point per pixel of a camera looking straight down at `spacing` [m] a pixel."""
    from tiptop_warp.perception.types import TablePlane

    xs = np.arange(-0.06, 0.06, spacing)
    ys = np.arange(-0.03, 0.03, spacing)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    x, y = gx.ravel(), gy.ravel()
    in_a = (np.abs(x + 0.5 * gap + 0.02) <= 0.02) & (np.abs(y) <= 0.02)
    in_b = (np.abs(x - 0.5 * gap - 0.02) <= 0.02) & (np.abs(y) <= 0.02)
    bridge = (np.abs(x) < 0.5 * gap) & (np.abs(y) <= 0.02)
    z = np.where(in_a | in_b | bridge, 0.05, 0.0)
    w = np.clip((x + 0.5 * gap) / max(gap, 1e-9), 0, 1)[:, None]
    rgb = np.where((in_a | in_b | bridge)[:, None], (1 - w) * colour_a + w * colour_b, 0.45)
    rgb = np.where(in_a[:, None], colour_a, np.where(in_b[:, None], colour_b, rgb))
    shape = (len(ys), len(xs))
    pixels = np.ravel_multi_index((np.tile(np.arange(len(ys)), len(xs)), np.repeat(np.arange(len(xs)), len(ys))),
                                  shape)
    cloud = PointCloud(np.column_stack([x, y, z]).astype(np.float32), (255 * rgb).astype(np.uint8), pixels, shape)
    table = TablePlane(np.array([0.0, 0.0, 1.0]), 0.0, np.flatnonzero(z == 0.0), 0.0, np.array([-0.06, -0.03]),
                       np.array([0.06, 0.03]))
    return cloud, table


@pytest.mark.parametrize("colour_b", [(0.95, 0.85, 0.15), (0.5, 0.2, 0.65)])
def test_objects_linked_through_blended_colours_are_split(colour_b):
    """A red and a yellow (or purple) square joined by a 3 cm ramp of blended colours (what stereo noise and
    the blended pixels between objects a few mm apart make) are one cluster by single linkage (each step is a
    few deltaE), two with the colour-group split, each square whole in one of them."""
    from tiptop_warp.perception.segment import SegmentConfig, segment_objects

    cloud, table = _two_touching_tops(np.array([0.85, 0.1, 0.1]), np.array(colour_b), gap=0.03)
    one = segment_objects(cloud, table, SegmentConfig(split_distance=0.0, min_object_height=0.01))
    two = segment_objects(cloud, table, SegmentConfig(min_object_height=0.01))
    assert len(one) == 1 and len(two) == 2
    x = cloud.points[:, 0]
    for square in (x < -0.015, x > 0.015):  # each square's raised points are all in one part, not the other's
        raised = np.flatnonzero(square & (cloud.points[:, 2] > 0.04))
        shares = sorted(np.isin(raised, s.index).mean() for s in two)
        assert shares[0] == 0.0 and shares[1] == 1.0, shares


def test_one_colour_object_is_not_split():
    """A single red square (the ramp between two of one colour is that colour) stays one cluster."""
    from tiptop_warp.perception.segment import segment_objects

    red = np.array([0.85, 0.1, 0.1])
    cloud, table = _two_touching_tops(red, red, gap=0.0)
    assert len(segment_objects(cloud, table)) == 1
