"""Shape fitting of perception (tiptop_warp/perception/shapes.py) on synthetic one-sided views.

The point clouds are sampled from the surfaces of known solids that one camera sees (back-face culled, and for
solids made of several boxes, occluded points removed by a segment-box test), with stereo-like noise along the
viewing ray: the references are the solids' closed-form sizes and volumes.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from tiptop_warp.perception import shapes
from tiptop_warp.perception.types import PointCloud, Segment, TablePlane

TABLE_Z = 0.1  # [m] the table's top in the world
NOISE = 0.002  # [m] standard deviation along the viewing ray
SPACING = 0.003  # [m] mean spacing of the samples on a surface


def table_plane(z: float = TABLE_Z) -> TablePlane:
    return TablePlane(normal=np.array([0.0, 0.0, 1.0]), offset=z, inliers=np.zeros(0, int), height=z,
                      lo=np.array([-1.0, -1.0]), hi=np.array([1.0, 1.0]))


def camera_at(target: np.ndarray, elevation_deg: float = 55.0, azimuth_deg: float = -120.0,
              distance: float = 0.7) -> np.ndarray:
    el, az = np.radians(elevation_deg), np.radians(azimuth_deg)
    return target + distance * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])


def _rect_samples(rng, centre, u, v, nrm, hu, hv):
    n = max(int(4 * hu * hv / SPACING ** 2), 4)
    a, b = rng.uniform(-1, 1, (2, n))
    return centre + a[:, None] * hu * u + b[:, None] * hv * v, np.tile(nrm, (n, 1))


def box_faces(rng, centre, size, yaw=0.0):
    """Samples [N, 3] and outward normals [N, 3] of a box's faces except its bottom."""
    c, s = np.cos(yaw), np.sin(yaw)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    h = 0.5 * np.asarray(size, float)
    pts, nrms = [], []
    for k in range(3):
        for sign in (1.0, -1.0):
            if k == 2 and sign < 0:
                continue
            n = sign * R[:, k]
            u, v = R[:, (k + 1) % 3], R[:, (k + 2) % 3]
            p, q = _rect_samples(rng, centre + h[k] * n, u, v, n, h[(k + 1) % 3], h[(k + 2) % 3])
            pts.append(p)
            nrms.append(q)
    return np.concatenate(pts), np.concatenate(nrms)


def _hits_box(p, cam, centre, size, yaw):
    """Whether the segment p -> cam passes through the box (slab test), [N]."""
    c, s = np.cos(yaw), np.sin(yaw)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    a = (p - centre) @ R
    d = (cam - centre) @ R - a
    h = 0.5 * np.asarray(size) - 1e-4
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (-h - a) / d, (h - a) / d
    lo = np.nanmax(np.minimum(t1, t2), axis=1)
    hi = np.nanmin(np.maximum(t1, t2), axis=1)
    return (hi >= lo) & (hi > 1e-6) & (lo < 1.0)


def observe(points, normals, cam, rng, boxes=()):
    """The samples the camera at `cam` sees, with noise along the ray: float32 [M, 3]."""
    keep = np.einsum("ij,ij->i", normals, cam - points) > 0
    p = points[keep] + 1e-4 * normals[keep]
    for centre, size, yaw in boxes:
        p = p[~_hits_box(p, cam, np.asarray(centre), size, yaw)]
    ray = (p - cam) / np.linalg.norm(p - cam, axis=1, keepdims=True)
    p = p + rng.normal(0, NOISE, (len(p), 1)) * ray + rng.normal(0, 0.0005, p.shape)
    return p.astype(np.float32)


def segment_of(points) -> Segment:
    n = len(points)
    cloud = PointCloud(np.asarray(points, np.float32), np.zeros((n, 3), np.uint8), np.arange(n), (480, 640))
    return Segment(cloud, np.arange(n))


def view_box(rng, centre_xy, size, yaw=0.0, **cam):
    centre = np.array([*centre_xy, TABLE_Z + 0.5 * size[2]])
    p, n = box_faces(rng, centre, size, yaw)
    return observe(p, n, camera_at(centre, **cam), rng)


def view_boxes(rng, boxes, **cam):
    """One solid made of boxes (centre [3], size [3], yaw) seen by one camera."""
    pts, nrms = zip(*(box_faces(rng, np.asarray(c), s, y) for c, s, y in boxes))
    pts, nrms = np.concatenate(pts), np.concatenate(nrms)
    inside = np.zeros(len(pts), bool)  # faces shared with another box are inside the solid
    for c, s, y in boxes:
        cs, sn = np.cos(y), np.sin(y)
        R = np.array([[cs, -sn, 0], [sn, cs, 0], [0, 0, 1.0]])
        inside |= (np.abs((pts - c) @ R) < 0.5 * np.asarray(s) - 1e-4).all(1)
    target = np.mean([c for c, _, _ in boxes], axis=0)
    return observe(pts[~inside], nrms[~inside], camera_at(target, **cam), rng, boxes)


def view_cylinder(rng, centre_xy, radius, height, **cam):
    n_side = int(2 * np.pi * radius * height / SPACING ** 2)
    t, z = rng.uniform(0, 2 * np.pi, n_side), rng.uniform(0, height, n_side)
    side_n = np.column_stack([np.cos(t), np.sin(t), np.zeros(n_side)])
    n_top = int(np.pi * radius ** 2 / SPACING ** 2)
    rr, tt = radius * np.sqrt(rng.uniform(0, 1, n_top)), rng.uniform(0, 2 * np.pi, n_top)
    base = np.array([*centre_xy, TABLE_Z])
    pts = np.concatenate([base + np.column_stack([radius * side_n[:, :2], z]),
                          base + np.column_stack([rr * np.cos(tt), rr * np.sin(tt), np.full(n_top, height)])])
    nrm = np.concatenate([side_n, np.tile([0, 0, 1.0], (n_top, 1))])
    return observe(pts, nrm, camera_at(base + [0, 0, 0.5 * height], **cam), rng)


def view_sphere(rng, centre_xy, radius, **cam):
    n = int(4 * np.pi * radius ** 2 / SPACING ** 2)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    c = np.array([*centre_xy, TABLE_Z + radius])
    pts = c + radius * d
    return observe(pts, d, camera_at(c, **cam), rng)


def tray_boxes(centre_xy, size, wall=0.006):
    x, y, z = size
    cx, cy = centre_xy
    b = TABLE_Z
    return [((cx, cy, b + 0.5 * wall), (x, y, wall), 0.0),
            ((cx + 0.5 * (x - wall), cy, b + 0.5 * z), (wall, y, z), 0.0),
            ((cx - 0.5 * (x - wall), cy, b + 0.5 * z), (wall, y, z), 0.0),
            ((cx, cy + 0.5 * (y - wall), b + 0.5 * z), (x - 2 * wall, wall, z), 0.0),
            ((cx, cy - 0.5 * (y - wall), b + 0.5 * z), (x - 2 * wall, wall, z), 0.0)]


def yaw_of(T):
    return float(np.arctan2(T[1, 0], T[0, 0]))


def box_size_error(fit, size, yaw):
    """Largest error [m] of a fitted box's full extents, comparing with the x / y swap a quarter turn allows."""
    s = np.asarray(fit.size)
    d = (yaw_of(fit.world_from_object) - yaw + 0.25 * np.pi) % (0.5 * np.pi) - 0.25 * np.pi  # off a quarter turn
    q = round((yaw_of(fit.world_from_object) - yaw - d) / (0.5 * np.pi)) % 2
    ref = np.array([size[1], size[0], size[2]]) if q else np.asarray(size)
    return float(np.abs(s - ref).max()), abs(d)


# ---------------------------------------------------------------------------- tests
@pytest.mark.parametrize("size,yaw", [((0.05, 0.04, 0.06), 0.3), ((0.08, 0.05, 0.03), -1.0), ((0.04, 0.04, 0.1), 0.0)])
def test_box_classified_and_sized(size, yaw):
    """A box seen from one side is a "box" with its full extents within 1 cm (closed form: the sampled box's
    size), its yaw within 5 degrees (modulo a quarter turn, which swaps x and y) and its centre within 1 cm."""
    rng = np.random.default_rng(1)
    pts = view_box(rng, (0.5, 0.1), size, yaw)
    fit = shapes.fit_shape(segment_of(pts), table_plane())
    assert fit.kind == "box" and not fit.container, (fit.kind, fit.residual)
    err, dyaw = box_size_error(fit, size, yaw)
    assert err < 0.01 and dyaw < np.radians(5), (fit.size, size, dyaw)
    assert np.abs(fit.world_from_object[:3, 3] - [0.5, 0.1, TABLE_Z + 0.5 * size[2]]).max() < 0.01
    assert -0.5 * np.pi <= yaw_of(fit.world_from_object) < 0.5 * np.pi


@pytest.mark.parametrize("radius,height", [(0.03, 0.08), (0.025, 0.12), (0.04, 0.05)])
def test_cylinder_classified_and_sized(radius, height):
    """A cylinder is a "cylinder" with its radius and height within 1 cm (radius within 3 mm) of the sampled one,
    centred on its axis within 5 mm."""
    rng = np.random.default_rng(2)
    pts = view_cylinder(rng, (0.45, -0.1), radius, height)
    fit = shapes.fit_shape(segment_of(pts), table_plane())
    assert fit.kind == "cylinder", (fit.kind, fit.residual)
    assert abs(fit.size[0] - radius) < 0.003 and abs(fit.size[1] - height) < 0.01, fit.size
    assert np.abs(fit.world_from_object[:2, 3] - [0.45, -0.1]).max() < 0.005


@pytest.mark.parametrize("radius", [0.03, 0.045])
def test_sphere_classified_and_sized(radius):
    """A ball is a "sphere" with its radius within 5 mm and centre within 1 cm of the sampled one."""
    rng = np.random.default_rng(3)
    pts = view_sphere(rng, (0.55, 0.0), radius)
    fit = shapes.fit_shape(segment_of(pts), table_plane())
    assert fit.kind == "sphere", (fit.kind, fit.residual)
    assert abs(fit.size[0] - radius) < 0.005
    assert np.abs(fit.world_from_object[:3, 3] - [0.55, 0.0, TABLE_Z + radius]).max() < 0.01


def test_tray_is_a_container():
    """A tray (6 mm walls around a 6 mm floor; interior partly hidden behind its near wall) is a container of kind
    "box" sized (x, y, rim height) within 1 cm; a solid box of the same outer size is not."""
    rng = np.random.default_rng(4)
    size = (0.16, 0.12, 0.035)
    pts = view_boxes(rng, tray_boxes((0.5, 0.0), size))
    fit = shapes.fit_shape(segment_of(pts), table_plane())
    assert fit.container and fit.kind == "box", (fit.kind, fit.container)
    assert box_size_error(fit, size, 0.0)[0] < 0.01, fit.size
    solid = shapes.fit_shape(segment_of(view_box(rng, (0.5, 0.0), size)), table_plane())
    assert not solid.container and solid.kind == "box"


def test_hull_reaches_the_table_and_bounds_the_points():
    """The hull's lowest vertex is on the table (the points extended down), it contains every observed point,
    and its volume is within 40 % of the box's (the noise inflates it; a one-sided view without extension would
    give a thin shell); the columns of `down_step` give the same hull."""
    rng = np.random.default_rng(5)
    size = (0.06, 0.05, 0.07)
    pts = view_box(rng, (0.4, 0.2), size, 0.4)
    fit = shapes.fit_shape(segment_of(pts), table_plane())
    assert abs(fit.mesh.vertices[:, 2].min() - TABLE_Z) < 0.003
    eq = ConvexHull(fit.mesh.vertices).equations  # outward unit normals and offsets of the hull's facets
    assert fit.mesh.is_watertight and (pts @ eq[:, :3].T + eq[:, 3]).max() < 1e-6
    ratio = fit.mesh.volume / np.prod(size)
    print(f"box hull volume / true volume: {ratio:.2f}")
    assert 0.9 < ratio < 1.4
    cols = shapes.fit_shape(segment_of(pts), table_plane(), shapes.ShapeConfig(down_step=0.005))
    assert abs(cols.mesh.volume - fit.mesh.volume) < 1e-3 * fit.mesh.volume


def test_concave_object_decomposition_beats_the_hull():
    """An L-shaped block (two boxes, true volume the sum of theirs) is "other"; its convex hull fills the notch,
    the coacd decomposition of the height-map mesh does not: its volume error is under a third of the hull's."""
    rng = np.random.default_rng(6)
    h = 0.05
    boxes = [((0.50, 0.00, TABLE_Z + h / 2), (0.12, 0.04, h), 0.0),
             ((0.54, 0.06, TABLE_Z + h / 2), (0.04, 0.08, h), 0.0)]
    true = 0.12 * 0.04 * h + 0.04 * 0.08 * h
    pts = view_boxes(rng, boxes, azimuth_deg=-60.0)
    t0 = time.perf_counter()
    fit = shapes.fit_shape(segment_of(pts), table_plane(), shapes.ShapeConfig(decomposition="coacd"))
    dt = time.perf_counter() - t0
    parts = sum(p.volume for p in fit.parts)
    print(f"L-shape: true {true * 1e6:.0f} cm3, hull {fit.mesh.volume * 1e6:.0f} cm3, {len(fit.parts)} parts "
          f"{parts * 1e6:.0f} cm3, {dt:.2f} s")
    assert fit.kind == "other" and len(fit.parts) >= 2
    assert abs(parts - true) < abs(fit.mesh.volume - true) / 3


def test_heightfield_mesh_is_watertight_with_the_closed_form_volume():
    """A flat 4 x 3 cell height map at 2 cm extrudes to a watertight box whose outline is a quarter cell inside
    the cells' (volume (4 - 0.5)(3 - 0.5) cell^2 x 2 cm, closed form); an irregular map with cells touching only
    diagonally is watertight once fill_footprint joins them, its volume between those of its cells at their
    lowest and highest heights with the same inset."""
    cell = 0.01
    mesh = shapes.heightfield_mesh(np.full((4, 3), 0.02), np.zeros(2), cell)
    assert mesh.is_watertight and abs(mesh.volume - 3.5 * 2.5 * cell ** 2 * 0.02) < 1e-12
    h = np.full((4, 4), np.nan)
    h[0, 0], h[1, 0], h[1, 1], h[2, 2], h[3, 2] = 0.01, 0.02, 0.03, 0.02, 0.01
    h = shapes.fill_footprint(h)
    mesh = shapes.heightfield_mesh(h, np.zeros(2), cell)
    n = np.isfinite(h).sum()
    assert mesh.is_watertight and 0.3 * n * cell ** 2 * 0.01 < mesh.volume < n * cell ** 2 * 0.03


def test_classification_accuracy_and_time():
    """Over 12 random solids (boxes, cylinders, balls; random sizes and views) the kind is right for all, and the
    fit takes under 0.2 s an object; prints the accuracy, worst size error and time per object."""
    rng = np.random.default_rng(7)
    right, worst, times = 0, 0.0, []
    for k in range(12):
        kind = ("box", "cylinder", "sphere")[k % 3]
        cam = dict(elevation_deg=rng.uniform(45, 70), azimuth_deg=rng.uniform(-180, 180),
                   distance=rng.uniform(0.6, 0.85))
        if kind == "box":
            size, yaw = tuple(rng.uniform([0.03, 0.03, 0.03], [0.1, 0.1, 0.12])), rng.uniform(-1.5, 1.5)
            pts = view_box(rng, (0.5, 0.0), size, yaw, **cam)
        elif kind == "cylinder":
            size = (rng.uniform(0.02, 0.045), rng.uniform(0.04, 0.12))
            pts = view_cylinder(rng, (0.5, 0.0), *size, **cam)
        else:
            size = (rng.uniform(0.025, 0.05),)
            pts = view_sphere(rng, (0.5, 0.0), *size, **cam)
        t0 = time.perf_counter()
        fit = shapes.fit_shape(segment_of(pts), table_plane())
        times.append(time.perf_counter() - t0)
        right += fit.kind == kind
        err = box_size_error(fit, size, yaw)[0] if kind == "box" else np.abs(np.subtract(fit.size, size)).max()
        worst = max(worst, err) if fit.kind == kind else worst
    print(f"classified {right}/12, worst size error {worst * 1000:.1f} mm, {np.mean(times) * 1000:.0f} ms/object")
    assert right == 12 and worst < 0.01 and np.mean(times) < 0.2


def test_too_few_points_raise():
    """Fewer than MIN_POINTS points, or points on the table, raise ShapeFitError."""
    with pytest.raises(shapes.ShapeFitError):
        shapes.fit_shape(segment_of(np.zeros((3, 3))), table_plane())
    flat = np.column_stack([np.random.default_rng(0).uniform(0, 0.05, (50, 2)), np.full(50, TABLE_Z)])
    with pytest.raises(shapes.ShapeFitError):
        shapes.fit_shape(segment_of(flat), table_plane())
