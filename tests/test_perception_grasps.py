"""Grasps of perception (tiptop_warp/perception/grasps.py and kernels/grasp_sampling.py).

The kernels are checked against brute-force NumPy twins; the pipeline on synthetic one-sided views of known
solids (test_perception_shapes' samplers), against the solids' closed-form widths and surfaces and the Franka's
gripper spheres.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import DEVICES
from test_perception_shapes import TABLE_Z, table_plane, view_box, view_cylinder, view_sphere

from tiptop_warp.kernels import grasp_sampling as gk
from tiptop_warp.perception import grasps as G


@pytest.fixture(scope="module")
def gripper():
    from tiptop_warp.robot import load_robot
    from tiptop_warp.robot.gripper import GripperModel

    return GripperModel.from_robot(load_robot("franka_panda"))


def _struct(g, device="cpu"):
    return gk.make_gripper(g.centres, g.radii, tip=g.tip, palm_depth=g.palm_depth, pad_half_width=g.pad_half_width,
                           max_opening=g.max_opening, device=device)


def _box_points(rng, n=400):
    """Points and exact outward normals on the faces of a 5 x 4 x 6 cm box at the origin."""
    h = np.array([0.025, 0.02, 0.03])
    face = rng.integers(0, 6, n)
    axis, sign = face // 2, np.where(face % 2, -1.0, 1.0)
    p = rng.uniform(-h, h, (n, 3))
    p[np.arange(n), axis] = sign * h[axis]
    nrm = np.zeros((n, 3))
    nrm[np.arange(n), axis] = sign
    return p, nrm


@pytest.mark.parametrize("device", DEVICES)
def test_antipodal_kernel_matches_numpy_twin(device):
    """For 24 candidates, the kernel's partner j and quality equal a brute-force NumPy search from the same first
    point (max over j of min(-u.n_i, u.n_j) within the width range, mapped to (q - cos) / (1 - cos))."""
    rng = np.random.default_rng(0)
    p, n = _box_points(rng)
    first, second, quality = gk.antipodal_pairs(p, n, count=24, seed=3, mu=0.5, min_width=0.005, max_width=0.08,
                                                device=device)
    cos = np.cos(np.arctan(0.5))
    for i, j, q in zip(first, second, quality):
        d = p - p[i]
        w = np.linalg.norm(d, axis=1)
        ok = (w >= 0.005) & (w <= 0.08)
        u = d[ok] / w[ok, None]
        score = np.minimum(-u @ n[i], np.einsum("ij,ij->i", u, n[ok]))
        best = score.max()
        ref = max((best - cos) / (1 - cos), 1e-6) if best >= cos else 0.0
        assert abs(q - ref) < 1e-4
        if ref > 0:
            dj = (p[j] - p[i]) / np.linalg.norm(p[j] - p[i])
            assert abs(min(-dj @ n[i], dj @ n[j]) - best) < 1e-5
    assert (quality > 0).sum() >= 8  # side-face points find partners on the opposite face


@pytest.mark.parametrize("device", DEVICES)
def test_clearance_kernel_matches_numpy_twin(device, gripper):
    """The kernel's smallest clearance of the gripper spheres at random poses to the table plane and random points
    equals a NumPy double loop."""
    rng = np.random.default_rng(1)
    pts = rng.uniform([-0.1, -0.1, 0.0], [0.1, 0.1, 0.15], (300, 3))
    T = np.tile(np.eye(4), (8, 1, 1))
    for k in range(8):
        q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        T[k, :3, :3] = q * np.sign(np.linalg.det(q))
        T[k, :3, 3] = rng.uniform([-0.05, -0.05, 0.05], [0.05, 0.05, 0.2])
    got = gk.gripper_clearance(T, _struct(gripper, device), pts, [0, 0, 1.0], 0.02, device=device)
    for k in range(8):
        c = gripper.centres @ T[k, :3, :3].T + T[k, :3, 3]
        table = (c[:, 2] - 0.02 - gripper.radii).min()
        points = (np.linalg.norm(c[:, None] - pts[None], axis=2) - gripper.radii[:, None]).min()
        assert abs(got[k] - min(table, points)) < 1e-5


def _check_grasp(T, width, pts, gripper, clearance, solid_sdf, true_width):
    """Shared assertions of a top grasp: closing axis horizontal, width, pads on the surface, no penetration."""
    y = T[:3, 1]
    assert abs(y[2]) < 0.1  # closing across, not up-down
    assert T[:3, 2] @ [0, 0, -1.0] > np.cos(np.radians(30))
    assert abs(width - true_width(y)) < 0.005, (width, true_width(y))
    pads = T[:3, 3] + 0.5 * width * np.array([[1.0], [-1.0]]) * y
    assert np.abs(solid_sdf(pads)).max() < 0.005
    c = gripper.centres @ T[:3, :3].T + T[:3, 3]
    assert (c[:, 2] - TABLE_Z - gripper.radii).min() >= -clearance - 1e-6
    assert (np.linalg.norm(c[:, None] - pts[None], axis=2) - gripper.radii[:, None]).min() >= -clearance - 1e-6


def _box_sdf(p, centre, size, yaw):
    c, s = np.cos(yaw), np.sin(yaw)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    d = np.abs((p - centre) @ R) - 0.5 * np.asarray(size)
    return np.linalg.norm(np.maximum(d, 0), axis=1) + np.minimum(d.max(1), 0)


def test_top_grasps_on_box_cylinder_sphere(gripper):
    """On a yawed 5 x 4 x 6 cm box, a 2.5 cm radius cylinder and a 2.5 cm radius ball standing near each other,
    each object's best grasp is a top grasp closing horizontally across it, scored no higher than its distance
    from the object's middle allows: width within 5 mm of the solid's
    extent along the closing axis (box: |y.u| a + |y.v| b; cylinder, ball: the diameter, with the TCP within
    8 mm of the axis), both pads within 5 mm of the solid's surface, and no gripper sphere below the table or into any
    object's observed points by more than the clearance."""
    rng = np.random.default_rng(2)
    yaw, size = 0.3, (0.05, 0.04, 0.06)
    box_c = np.array([0.5, 0.1, TABLE_Z + 0.03])
    cyl_c, ball_c = np.array([0.4, -0.05]), np.array([0.6, -0.05, TABLE_Z + 0.025])
    objs = [view_box(rng, box_c[:2], size, yaw), view_cylinder(rng, cyl_c, 0.025, 0.08),
            view_sphere(rng, ball_c[:2], 0.025)]
    cfg = G.GraspConfig()
    out = G.grasp_objects(objs, table_plane(), gripper, cfg)
    scene = np.concatenate(objs)
    R = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])

    def cyl_sdf(p):
        radial = np.linalg.norm(p[:, :2] - cyl_c, axis=1) - 0.025
        axial = np.abs(p[:, 2] - TABLE_Z - 0.04) - 0.04
        return np.hypot(np.maximum(radial, 0), np.maximum(axial, 0)) + np.minimum(np.maximum(radial, axial), 0)

    checks = [(lambda p: _box_sdf(p, box_c, size, yaw), lambda y: np.abs(y[:2] @ R) @ size[:2], None),
              (cyl_sdf, lambda y: 0.05, cyl_c), (lambda p: np.linalg.norm(p - ball_c, axis=1) - 0.025,
                                                 lambda y: 0.05, ball_c[:2])]
    middles = [np.array([*box_c[:2], TABLE_Z + 0.03]), np.array([*cyl_c, TABLE_Z + 0.04]), ball_c]
    for grasps, (sdf, true_width, axis), middle in zip(out, checks, middles):
        assert len(grasps) >= 3 and grasps.kind[0] == "top"
        assert np.all(np.diff(grasps.score) <= 0) and (grasps.score > 0).all() and (grasps.score <= 1).all()
        # the score carries the centre factor: never above exp(-r^2 / 2 s^2), r the TCP's distance from the
        # solid's middle (the points' middle is within a few mm of it: 5 mm of slack)
        r = np.maximum(np.linalg.norm(grasps.world_from_tcp[:, :3, 3] - middle, axis=1) - 0.005, 0.0)
        assert np.all(grasps.score <= np.exp(-0.5 * (r / cfg.centre_scale) ** 2) + 1e-9)
        T = grasps.world_from_tcp[0]
        _check_grasp(T, grasps.width[0], scene, gripper, cfg.clearance, sdf, true_width)
        if axis is not None:  # the closing line passes within 8 mm of the axis (one-sided points: chords off it)
            off = T[:2, 3] - axis
            assert np.linalg.norm(off) < 0.008, (off @ T[:2, 0], off @ T[:2, 1])
        for T in grasps.world_from_tcp:  # every grasp is clear of the table and the points
            c = gripper.centres @ T[:3, :3].T + T[:3, 3]
            assert (c[:, 2] - TABLE_Z - gripper.radii).min() >= -cfg.clearance - 1e-6
            assert (np.linalg.norm(c[:, None] - scene[None], axis=2) - gripper.radii[:, None]).min() \
                >= -cfg.clearance - 1e-5


def test_fallback_fires_without_antipodal_pairs(gripper):
    """A 6 x 3 cm patch seen only from above (normals all up, no columns added) has no antipodal pair: its one
    grasp is the top-down fallback at its centre closing across its 3 cm side, scored fallback_score."""
    rng = np.random.default_rng(3)
    xy = rng.uniform([-0.03, -0.015], [0.03, 0.015], (600, 2))
    c, s = np.cos(0.5), np.sin(0.5)
    pts = np.column_stack([xy @ np.array([[c, s], [-s, c]]) + [0.5, 0.0], np.full(600, TABLE_Z + 0.04)])
    cfg = G.GraspConfig(extend_down=False)
    (grasps,) = G.grasp_objects([pts], table_plane(), gripper, cfg, normals=[np.tile([0, 0, 1.0], (600, 1))])
    assert len(grasps) == 1 and grasps.kind == ("top",) and grasps.score[0] == cfg.fallback_score
    T = grasps.world_from_tcp[0]
    assert abs(grasps.width[0] - 0.03) < 0.003 and np.linalg.norm(T[:2, 3] - [0.5, 0.0]) < 0.003
    assert abs(abs(T[:2, 1] @ [-s, c]) - 1) < 1e-3  # closing along the patch's short axis
    assert T[2, 3] - TABLE_Z >= gripper.tip  # fingertips above the table


def test_grasp_far_from_its_object_is_dropped():
    """assign_grasps gives each grasp the object nearest its pads' middles and -1 to one whose pads are 5 cm from
    every point (over the 1 cm limit)."""
    a = np.column_stack([np.linspace(0, 0.05, 50), np.zeros(50), np.zeros(50)])
    b = a + [0.3, 0.0, 0.0]
    T = np.tile(np.eye(4), (3, 1, 1))
    T[0, :3, 3] = [0.025, 0.0, 0.0]
    T[1, :3, 3] = [0.325, 0.0, 0.0]
    T[2, :3, 3] = [0.025, 0.05, 0.05]
    owner = G.assign_grasps(T, np.full(3, 0.004), [a, b], 0.01)
    assert owner.tolist() == [0, 1, -1]


def test_normals_point_out_of_a_box():
    """PCA normals of a box's observed points (away from its middle) are within 20 degrees of the true face
    normal for 85 % of the points away from its edges and within 35 degrees for 95 % (2 mm noise over a 12-point
    neighbourhood of about 6 mm tilts some)."""
    rng = np.random.default_rng(4)
    pts = view_box(rng, (0.5, 0.0), (0.06, 0.06, 0.06))
    n = G.estimate_normals(pts, table_plane(), 12)
    local = pts - [0.5, 0.0, TABLE_Z + 0.03]
    axis = np.argmax(np.abs(local) / 0.03, axis=1)
    interior = (np.sort(np.abs(local) / 0.03, axis=1)[:, 1] < 0.7)
    true = np.zeros_like(local)
    true[np.arange(len(local)), axis] = np.sign(local[np.arange(len(local)), axis])
    cos = np.einsum("ij,ij->i", n, true)[interior]
    assert (cos > np.cos(np.radians(20))).mean() > 0.85 and (cos > np.cos(np.radians(35))).mean() > 0.95
