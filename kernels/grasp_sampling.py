"""Antipodal grasp sampling on an object's surface points: pair search, TCP poses, gripper clearance.

Three kernels, one thread per candidate, each with its launch function below (callers pass NumPy arrays and a
device and get NumPy arrays back):

- `antipodal_pairs`: candidate c draws a point i (Warp's counter-based generator keyed by (seed, c)) and scans
  every point j for the partner that maximizes q = min(-u . n_i, u . n_j), u the unit vector p_i -> p_j, among
  those min_width <= |p_j - p_i| <= max_width. Normals point out of the object, so a finger pressing along u at
  p_i and along -u at p_j is inside both friction cones when q >= cos(atan(mu)); quality (q - cos) / (1 - cos)
  in (0, 1], 0 when no partner is in the cones.
- `grasp_poses`: pair p and approach angle k. TCP +y is the closing axis u; +z (the approach) is the direction
  perpendicular to y nearest straight down, turned by angles[k] about y; x = y cross z. The TCP starts at the
  pair's midpoint and moves along z until the object's points in the finger slab reach `target_depth` behind it
  (towards the palm), no deeper than the palm allows and no lower than keeps every gripper sphere `clearance`
  above the table. The pads then close on the y extent of the object's points in the pad window (|x| within the
  pad half-width, z from the palm to the fingertips): the TCP moves to its middle and the width is that extent.
  Score = quality x min(1, (depth + tip) / (target_depth + tip)) x (0.5 + 0.5 max(0, approach . down)).
- `gripper_clearance`: the smallest signed clearance [m] of the gripper's spheres (TCP frame) at each pose to the
  table plane and to a point set (the scene's points); negative is penetration.
"""

from __future__ import annotations

import numpy as np
import warp as wp

from .poses import matrix_to_pose7, transforms_to_matrices

_BIG = wp.constant(1.0e6)


@wp.kernel(enable_backward=False)
def antipodal_pairs_kernel(
    # In:
    points: wp.array(dtype=wp.vec3),      # [N] the object's surface points [m]
    normals: wp.array(dtype=wp.vec3),     # [N] unit outward normals
    seed: int,
    cos_cone: float,                      # cos(atan(mu))
    min_width: float,                     # [m]
    max_width: float,                     # [m]
    # Out:
    first: wp.array(dtype=int),           # [C] index i
    second: wp.array(dtype=int),          # [C] best partner j (-1: none in range)
    quality: wp.array(dtype=float),       # [C] in [0, 1]
):
    c = wp.tid()
    n = points.shape[0]
    state = wp.rand_init(seed, c)
    i = wp.randi(state, 0, n)
    pi = points[i]
    ni = normals[i]
    best = float(-2.0)
    bj = int(-1)
    for j in range(n):
        d = points[j] - pi
        w = wp.length(d)
        if w >= min_width and w <= max_width:
            u = d / w
            q = wp.min(-wp.dot(u, ni), wp.dot(u, normals[j]))
            if q > best:
                best = q
                bj = j
    first[c] = i
    second[c] = bj
    value = float(0.0)
    if bj >= 0 and best >= cos_cone:
        value = wp.max((best - cos_cone) / (1.0 - cos_cone), 1.0e-6)
    quality[c] = value


@wp.struct
class Gripper:
    """The open gripper for the pose and clearance kernels (TCP frame: z approach, y closing axis)."""

    centres: wp.array(dtype=wp.vec3)      # [S] sphere centres [m]
    radii: wp.array(dtype=float)          # [S] [m]
    tip: float                            # fingertips past the TCP along +z [m]
    palm_depth: float                     # palm behind the TCP along -z [m]
    pad_half_width: float                 # fingers' half extent along x [m]
    max_opening: float                    # [m]


@wp.kernel(enable_backward=False)
def grasp_poses_kernel(
    # In:
    points: wp.array(dtype=wp.vec3),      # [N] the object's surface points [m]
    first: wp.array(dtype=int),           # [P]
    second: wp.array(dtype=int),          # [P]
    quality: wp.array(dtype=float),       # [P] 0: no pair
    angles: wp.array(dtype=float),        # [K] approach turns about the closing axis [rad]
    gripper: Gripper,
    table_normal: wp.vec3,
    table_offset: float,
    target_depth: float,                  # [m] object behind the TCP wanted
    clearance: float,                     # [m]
    min_grip: float,                      # [m] least finger length beside the object
    # Out:
    poses: wp.array(dtype=wp.transform),  # [P * K] world_from_tcp
    width: wp.array(dtype=float),         # [P * K] [m]
    score: wp.array(dtype=float),         # [P * K] 0: invalid
):
    p, k = wp.tid()
    out = p * angles.shape[0] + k
    poses[out] = wp.transform_identity()
    width[out] = 0.0
    score[out] = 0.0
    if quality[p] <= 0.0:
        return
    a = points[first[p]]
    b = points[second[p]]
    y = wp.normalize(b - a)
    down = -table_normal
    zd = down - wp.dot(down, y) * y
    if wp.length(zd) < 1.0e-3:
        return  # a vertical closing axis
    zd = wp.normalize(zd)
    xb = wp.cross(y, zd)
    z = wp.cos(angles[k]) * zd + wp.sin(angles[k]) * xb
    x = wp.cross(y, z)
    m = 0.5 * (a + b)
    half_open = 0.5 * gripper.max_opening
    entry = float(-_BIG)
    for j in range(points.shape[0]):
        d = points[j] - m
        if wp.abs(wp.dot(d, x)) <= gripper.pad_half_width and wp.abs(wp.dot(d, y)) <= half_open:
            entry = wp.max(entry, -wp.dot(d, z))
    s = wp.min(target_depth - entry, gripper.palm_depth - clearance - entry)
    nz = wp.dot(table_normal, z)
    if nz < -1.0e-6:
        for q in range(gripper.centres.shape[0]):
            c = gripper.centres[q]
            cw = m + c[0] * x + c[1] * y + c[2] * z
            s = wp.min(s, (wp.dot(table_normal, cw) - table_offset - gripper.radii[q] - clearance) / (-nz))
    depth = entry + s
    if depth + gripper.tip < min_grip:
        return
    tcp = m + s * z
    lo = float(_BIG)
    hi = float(-_BIG)
    for j in range(points.shape[0]):
        d = points[j] - tcp
        dz = wp.dot(d, z)
        dy = wp.dot(d, y)
        if wp.abs(wp.dot(d, x)) <= gripper.pad_half_width and dz >= -gripper.palm_depth and dz <= gripper.tip:
            if wp.abs(dy) <= half_open:
                lo = wp.min(lo, dy)
                hi = wp.max(hi, dy)
    if hi < lo or hi - lo > gripper.max_opening - 2.0 * clearance:
        return
    tcp = tcp + 0.5 * (lo + hi) * y
    R = wp.mat33(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2])
    poses[out] = wp.transform(tcp, wp.quat_from_matrix(R))
    width[out] = hi - lo
    depth_factor = wp.min(1.0, (depth + gripper.tip) / (target_depth + gripper.tip))
    score[out] = quality[p] * depth_factor * (0.5 + 0.5 * wp.max(0.0, -nz))


@wp.kernel(enable_backward=False)
def gripper_clearance_kernel(
    # In:
    poses: wp.array(dtype=wp.transform),  # [G] world_from_tcp
    gripper: Gripper,
    bound_centre: wp.vec3,                # TCP frame centre of a sphere holding every gripper sphere
    bound_radius: float,                  # [m]
    points: wp.array(dtype=wp.vec3),      # [M] scene points [m]
    table_normal: wp.vec3,
    table_offset: float,
    # Out:
    clearance: wp.array(dtype=float),     # [G] smallest sphere clearance [m]
):
    g = wp.tid()
    T = poses[g]
    inv = wp.transform_inverse(T)
    best = float(_BIG)
    for q in range(gripper.centres.shape[0]):
        cw = wp.transform_point(T, gripper.centres[q])
        best = wp.min(best, wp.dot(table_normal, cw) - table_offset - gripper.radii[q])
    for j in range(points.shape[0]):
        local = wp.transform_point(inv, points[j])
        if wp.length(local - bound_centre) < bound_radius:
            for q in range(gripper.centres.shape[0]):
                best = wp.min(best, wp.length(local - gripper.centres[q]) - gripper.radii[q])
    clearance[g] = best


# ---------------------------------------------------------------------------- launches
def _vec3(a, device):
    return wp.array(np.ascontiguousarray(a, np.float32).reshape(-1, 3), dtype=wp.vec3, device=device)


def make_gripper(centres, radii, *, tip: float, palm_depth: float, pad_half_width: float, max_opening: float,
                 device="cpu") -> Gripper:
    """The Gripper struct of sphere centres [S, 3] and radii [S] in the TCP frame [m]."""
    g = Gripper()
    g.centres = _vec3(centres, device)
    g.radii = wp.array(np.asarray(radii, np.float32), dtype=float, device=device)
    g.tip, g.palm_depth, g.pad_half_width, g.max_opening = float(tip), float(palm_depth), float(pad_half_width), \
        float(max_opening)
    return g


def antipodal_pairs(points, normals, *, count: int, seed: int, mu: float, min_width: float, max_width: float,
                    device="cpu"):
    """Launch antipodal_pairs_kernel for `count` candidates: (first [C], second [C], quality [C]) NumPy arrays."""
    P, N = _vec3(points, device), _vec3(normals, device)
    first = wp.zeros(count, dtype=int, device=device)
    second = wp.zeros(count, dtype=int, device=device)
    quality = wp.zeros(count, dtype=float, device=device)
    cos_cone = float(np.cos(np.arctan(mu)))
    wp.launch(antipodal_pairs_kernel, dim=count, device=device,
              inputs=[P, N, int(seed), cos_cone, float(min_width), float(max_width)], outputs=[first, second, quality])
    return first.numpy(), second.numpy(), quality.numpy()


def grasp_poses(points, first, second, quality, angles, gripper: Gripper, table_normal, table_offset: float, *,
                target_depth: float, clearance: float, min_grip: float, device="cpu"):
    """Launch grasp_poses_kernel over pairs x angles: (world_from_tcp [P * K, 4, 4], width [P * K], score [P * K]),
    candidate p * K + k; score 0 marks an invalid candidate."""
    n_pairs, n_angles = len(first), len(angles)
    poses = wp.zeros(n_pairs * n_angles, dtype=wp.transform, device=device)
    width = wp.zeros(n_pairs * n_angles, dtype=float, device=device)
    score = wp.zeros(n_pairs * n_angles, dtype=float, device=device)
    if n_pairs == 0 or n_angles == 0:
        return np.zeros((0, 4, 4)), np.zeros(0), np.zeros(0)
    wp.launch(grasp_poses_kernel, dim=(n_pairs, n_angles), device=device,
              inputs=[_vec3(points, device), wp.array(np.asarray(first, np.int32), dtype=int, device=device),
                      wp.array(np.asarray(second, np.int32), dtype=int, device=device),
                      wp.array(np.asarray(quality, np.float32), dtype=float, device=device),
                      wp.array(np.asarray(angles, np.float32), dtype=float, device=device), gripper,
                      wp.vec3(*np.asarray(table_normal, float)), float(table_offset), float(target_depth),
                      float(clearance), float(min_grip)],
              outputs=[poses, width, score])
    return transforms_to_matrices(poses.numpy().astype(float)), width.numpy().astype(float), score.numpy().astype(float)


def gripper_clearance(world_from_tcp, gripper: Gripper, points, table_normal, table_offset: float, device="cpu"):
    """Launch gripper_clearance_kernel: smallest clearance [m] of the gripper spheres at each pose [G, 4, 4] to the
    table and the points [M, 3], shape [G]."""
    G = len(world_from_tcp)
    if G == 0:
        return np.zeros(0)
    centres, radii = gripper.centres.numpy(), gripper.radii.numpy()
    bound_centre = 0.5 * ((centres - radii[:, None]).min(0) + (centres + radii[:, None]).max(0))
    bound_radius = float(np.max(np.linalg.norm(centres - bound_centre, axis=1) + radii)) + 1e-4
    out = wp.zeros(G, dtype=float, device=device)
    pts = np.asarray(points, np.float32).reshape(-1, 3)
    tf = wp.array(matrix_to_pose7(np.asarray(world_from_tcp, float)).astype(np.float32), dtype=wp.transform,
                  device=device)
    wp.launch(gripper_clearance_kernel, dim=G, device=device,
              inputs=[tf, gripper,
                      wp.vec3(*bound_centre), bound_radius, _vec3(pts, device),
                      wp.vec3(*np.asarray(table_normal, float)), float(table_offset)],
              outputs=[out])
    return out.numpy().astype(float)
