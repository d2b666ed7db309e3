"""Generate the collision-sphere model of the Franka Panda (`spheres.json` beside this file).

Run `python robots/franka_panda/generate_spheres.py` (with the repository root on PYTHONPATH) to regenerate the
file. The output is deterministic: no random numbers are drawn anywhere.

Source geometry: the collision elements of `panda_description` from the `example-robot-data` PyPI package
(links 0-7 and the hand carry watertight STL meshes, each finger four boxes).

Per link the model is a union of spheres that satisfies, and is verified here to satisfy:

* coverage: every vertex of the link's collision geometry (for a box: its 8 corners and points sampled on its
  faces and edges) is at most `MAX_GAP` (1 cm; `FINE_MAX_GAP`, 6 mm, on the hand and fingers) from the union
  of spheres, i.e.
  `min_i max(0, |p - c_i| - r_i) <= MAX_GAP`;
* tightness: every centre lies inside the solid at depth `d_i` (distance to the surface) and `r_i - d_i <=
  MAX_EXCESS` (10.5 mm; `FINE_MAX_EXCESS`, 6.5 mm, on the hand and fingers). Since the ball of radius `d_i` about `c_i` lies inside the solid, every point of sphere i
  is then within `r_i - d_i` of the geometry, so the union adds at most `MAX_EXCESS` beyond it. A link made of
  several geometries (the fingers' boxes) uses `max_g depth_g(c)` as the depth, a lower bound of the depth in
  their union, so the bound stays valid.

Algorithm: candidate centres on a regular grid inside each solid, candidate radius `depth(c) + delta`; a greedy
set cover of surface samples (all vertices plus about one point per 4 mm voxel of the surface) where a sample
counts as covered if `|p - c| <= r + COVER_TOL` (COVER_TOL = 7.5 mm < MAX_GAP, the margin); a few values of
delta are tried and the one giving the fewest spheres is kept. The hand and fingers use a tighter fit (LINK_FIT:
cover tolerance 5 mm, deltas 5-6 mm): they are what touches the scene at a grasp. Then redundant spheres are
dropped, each sample is assigned to the covering sphere it is deepest in, and each radius shrinks to what its
samples need. Centres and radii are rounded to 0.1 mm (radii upwards) and the bounds re-checked.

The file also lists the link pairs self-collision checking uses: pairs of sphere-carrying links that are not
adjacent in the kinematic tree (fixed joints collapsed), not disabled in the SRDF with reason "Adjacent" or
"Default", and not already overlapping at the SRDF "default" configuration with the fingers fully open; and,
among those, the pairs proven to stay more than 1 cm apart everywhere inside the joint limits and gripper range
(self_collision_never_pairs, tiptop_warp/robot/self_pairs.py), which the collision model leaves out.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import sys
import time
import xml.etree.ElementTree as ET

import numpy as np
import trimesh

HERE = os.path.dirname(os.path.abspath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(HERE))
if REPO_ROOT not in sys.path:
    sys.path.insert(0, REPO_ROOT)

from tiptop_warp.robot import config  # noqa: E402
from tiptop_warp.robot.urdf import parse_urdf  # noqa: E402

OUTPUT = os.path.join(HERE, "spheres.json")
GENERATOR = "robots/franka_panda/generate_spheres.py"
PACKAGE = "example-robot-data"
URDF_REL = "robots/panda_description/urdf/panda.urdf"
SRDF_REL = "robots/panda_description/srdf/panda.srdf"

LINKS = ["panda_link0", "panda_link1", "panda_link2", "panda_link3", "panda_link4", "panda_link5", "panda_link6",
         "panda_link7", "panda_hand", "panda_leftfinger", "panda_rightfinger"]
MIN_TOTAL_MOVING = 50                # spheres over links 1-7, hand and fingers

MAX_GAP = 0.010                      # [m] coverage bound (vertex to union of spheres), every link
MAX_EXCESS = 0.0105                  # [m] tightness bound r - depth(c), links 0-7 (deltas <= 10 mm, then rounding)
FINE_LINKS = ("panda_hand", "panda_leftfinger", "panda_rightfinger")
FINE_MAX_GAP = 0.006                 # [m] coverage bound of FINE_LINKS
FINE_MAX_EXCESS = 0.0065             # [m] tightness bound of FINE_LINKS (deltas <= 6 mm, then rounding)
COVER_TOL = 0.0075                   # [m] a sample counts as covered within this distance (margin to MAX_GAP)
DELTAS = (0.008, 0.010)              # [m] candidate radius = depth + delta (<= MAX_EXCESS)
# The hand and fingers are what touches the scene at a grasp: a goal between shelves or under a table must not be
# rejected by sphere excess the meshes do not have, and the finger spheres must not eat into the grasp opening.
# There a sample counts as covered within 5 mm and radii exceed the depth by at most 6 mm. Each fit is
# (cover tolerance [m], candidate deltas [m]).
LINK_FIT = {name: (0.005, (0.005, 0.006)) for name in FINE_LINKS}
MIN_DEPTH = 0.0005                   # [m] centres at least this deep inside the solid
GRID_SPACING = 0.008                 # [m] candidate centre grid (finer for small geometry, see _candidate_grid)
SURFACE_SPACING = 0.004              # [m] lattice spacing of surface samples
ROUND = 1e-4                         # [m] output resolution
HOME_FINGER = 0.04                   # [m] each finger at the home configuration (fully open)
SRDF_DROP_REASONS = ("Adjacent", "Default")


# ----------------------------------------------------------------------------------------------------------------
# Package and geometry
# ----------------------------------------------------------------------------------------------------------------

def package_share_dir() -> str:
    """The `share/example-robot-data` folder of the installed example-robot-data package."""
    return config.package_share_dir(PACKAGE)


def urdf_path() -> str:
    return os.path.join(package_share_dir(), URDF_REL)


def srdf_path() -> str:
    return os.path.join(package_share_dir(), SRDF_REL)


def load_tree():
    share = package_share_dir()
    return parse_urdf(os.path.join(share, URDF_REL), package_dirs={PACKAGE: share})


def link_meshes(tree, link: str) -> list[tuple[str, trimesh.Trimesh]]:
    """The collision geometry of a link as (kind, watertight mesh in the link frame) pairs."""
    out = []
    for g in tree.collisions[link]:
        if g.kind == "mesh":
            m = trimesh.load(g.mesh_path, force="mesh", process=True)
            m.apply_transform(g.link_from_geom)
        elif g.kind == "box":
            m = trimesh.creation.box(extents=np.asarray(g.size, float), transform=g.link_from_geom)
        else:
            raise ValueError(f"{link}: unsupported collision geometry {g.kind!r}")
        if not m.is_watertight:
            raise ValueError(f"{link}: collision geometry {g.kind} is not watertight")
        out.append((g.kind, m))
    if not out:
        raise ValueError(f"{link} has no collision geometry")
    return out


def lattice_samples(mesh: trimesh.Trimesh, spacing: float) -> np.ndarray:
    """Vertices plus a barycentric lattice on every triangle (edges included) with at most `spacing` between
    neighbouring lattice points along the triangle's edges."""
    tris = mesh.triangles
    pts = [mesh.vertices]
    edge = np.max(np.linalg.norm(tris - np.roll(tris, 1, axis=1), axis=2), axis=1)
    ns = np.maximum(1, np.ceil(edge / spacing).astype(int))
    for n in np.unique(ns):
        ij = np.array([(i, j) for i in range(n + 1) for j in range(n + 1 - i)], float) / n
        bary = np.column_stack([1.0 - ij.sum(1), ij])                       # (k, 3)
        t = tris[ns == n]                                                   # (m, 3, 3)
        pts.append(np.einsum("kv,mvd->mkd", bary, t).reshape(-1, 3))
    return _unique_points(np.concatenate(pts))


def _cell_keys(pts: np.ndarray, size: float) -> np.ndarray:
    """One int64 key per cell of a cubic grid with cells of `size` (coordinates within +-2^19 cells)."""
    q = np.floor(pts / size).astype(np.int64) + (1 << 20)
    return (q[:, 0] << 42) | (q[:, 1] << 21) | q[:, 2]


def _unique_points(pts: np.ndarray) -> np.ndarray:
    """Drop repeated points (closer than ~1 micrometre), keeping the first of each, order preserved."""
    _, idx = np.unique(_cell_keys(pts + 5e-7, 1e-6), return_index=True)
    return pts[np.sort(idx)]


def surface_samples(mesh: trimesh.Trimesh, spacing: float) -> np.ndarray:
    """About one surface point per `spacing`-sized voxel (a dense lattice thinned on a voxel grid), all vertices
    always included."""
    dense = lattice_samples(mesh, spacing / 2.0)
    _, idx = np.unique(_cell_keys(dense, spacing), return_index=True)
    return _unique_points(np.concatenate([mesh.vertices, dense[np.sort(idx)]]))


def box_check_points(mesh: trimesh.Trimesh, spacing: float) -> np.ndarray:
    """The points a box's coverage is checked on: corners and a lattice on its faces (which includes edges)."""
    return lattice_samples(mesh, spacing)


# ----------------------------------------------------------------------------------------------------------------
# Point-to-mesh geometry (vectorised NumPy)
# ----------------------------------------------------------------------------------------------------------------

def _dot(u, v):
    return (u * v).sum(axis=-1)


def _segments_dist2(P, A, B):
    """Squared distance of points P (n, 3) to segments A-B (m, 3) -> (n, m)."""
    ab = B - A                                                              # (m, 3)
    ap = P[:, None, :] - A[None]                                            # (n, m, 3)
    t = np.clip(_dot(ap, ab[None]) / np.maximum(_dot(ab, ab), 1e-30)[None], 0.0, 1.0)
    d = ap - t[..., None] * ab[None]
    return _dot(d, d)


def point_mesh_distance(points: np.ndarray, mesh: trimesh.Trimesh, chunk: int = 512) -> np.ndarray:
    """Exact unsigned distance from each point (n, 3) to a triangle mesh's surface -> (n,).

    For each triangle the closest point is either the projection onto its plane (when that falls inside the
    triangle) or lies on one of its edges, so the distance to the surface is the minimum of the distances to the
    planes of the triangles whose interior contains the projection and the distances to all (unique) edges.
    """
    points = np.asarray(points, float)
    tris = np.asarray(mesh.triangles, float)
    A, B, C = tris[:, 0], tris[:, 1], tris[:, 2]
    nrm = np.cross(B - A, C - A)
    nrm = nrm / np.maximum(np.linalg.norm(nrm, axis=-1, keepdims=True), 1e-30)
    edges = np.asarray(mesh.vertices, float)[mesh.edges_unique]             # (e, 2, 3)
    ea, eb = edges[:, 0], edges[:, 1]
    # in-plane edge normals: the projection q is inside iff dot(q - U, cross(nrm, V - U)) >= 0 for all 3 edges
    edge_in = [(U, np.cross(nrm, V - U)) for U, V in ((A, B), (B, C), (C, A))]
    out = np.empty(len(points))
    for s in range(0, len(points), chunk):
        P = points[s:s + chunk]
        h = P @ nrm.T - _dot(A, nrm)[None]                                  # (n, m) signed plane distance
        Q = P[:, None, :] - h[..., None] * nrm[None]
        inside = np.ones(h.shape, bool)
        for U, w in edge_in:
            inside &= _dot(Q - U[None], w[None]) >= 0.0
        d2 = _segments_dist2(P, ea, eb).min(axis=1)
        d2 = np.minimum(d2, np.where(inside, h * h, np.inf).min(axis=1))
        out[s:s + chunk] = np.sqrt(d2)
    return out


def winding_number(points: np.ndarray, triangles: np.ndarray, chunk: int = 512) -> np.ndarray:
    """Generalised winding number of a closed triangle mesh at each point (about +-1 inside, 0 outside), from the
    solid angles of the triangles (Van Oosterom and Strackee)."""
    points = np.asarray(points, float)
    out = np.empty(len(points))
    for s in range(0, len(points), chunk):
        a, b, c = (triangles[None, :, k, :] - points[s:s + chunk, None, :] for k in range(3))
        la, lb, lc = (np.linalg.norm(v, axis=-1) for v in (a, b, c))
        num = _dot(a, np.cross(b, c))
        den = la * lb * lc + _dot(a, b) * lc + _dot(a, c) * lb + _dot(b, c) * la
        out[s:s + chunk] = np.arctan2(num, den).sum(axis=1) / (2.0 * math.pi)
    return out


def signed_depth(points: np.ndarray, mesh: trimesh.Trimesh) -> np.ndarray:
    """Distance to the mesh surface, positive inside the (watertight) mesh, negative outside."""
    inside = np.abs(winding_number(points, np.asarray(mesh.triangles, float))) > 0.5
    return np.where(inside, 1.0, -1.0) * point_mesh_distance(points, mesh)


def inside_depth(points: np.ndarray, mesh: trimesh.Trimesh) -> np.ndarray:
    """Like signed_depth, but -inf for every point outside (its distance is not computed)."""
    points = np.asarray(points, float)
    inside = np.abs(winding_number(points, np.asarray(mesh.triangles, float))) > 0.5
    out = np.full(len(points), -np.inf)
    out[inside] = point_mesh_distance(points[inside], mesh)
    return out


def union_depth(points: np.ndarray, meshes: list[trimesh.Trimesh]) -> np.ndarray:
    """max over the geometries of the signed depth: a lower bound of the depth inside their union."""
    return np.max([signed_depth(points, m) for m in meshes], axis=0)


def gaps(points: np.ndarray, spheres: np.ndarray) -> np.ndarray:
    """Distance from each point to the union of spheres (0 inside): min_i max(0, |p - c_i| - r_i)."""
    d = np.linalg.norm(points[:, None, :] - spheres[None, :, :3], axis=-1) - spheres[None, :, 3]
    return np.maximum(d.min(axis=1), 0.0)


# ----------------------------------------------------------------------------------------------------------------
# Sphere fitting
# ----------------------------------------------------------------------------------------------------------------

def _grid_axes(mesh: trimesh.Trimesh) -> list[np.ndarray]:
    """Candidate-centre grid axes over a geometry's bounding box (spacing GRID_SPACING, finer for small parts)."""
    lo, hi = mesh.bounds
    spacing = min(GRID_SPACING, float(np.min(hi - lo)) / 5.0)
    return [np.arange(l + 0.5 * ((h - l) % spacing), h, spacing) if h - l > spacing else np.array([(l + h) / 2])
            for l, h in zip(lo, hi)]


def grid_inside(mesh: trimesh.Trimesh, axes: list[np.ndarray]) -> np.ndarray:
    """Points of the grid axes[0] x axes[1] x axes[2] inside a watertight mesh, by ray parity along z.

    One ray per (x, y) column: the crossings are the z values where the column's line meets the triangles whose
    xy projection contains (x, y); a grid point is inside when an odd number of crossings lie below it. The
    column is nudged by ~1e-9 m so that it never runs exactly through an edge or a vertex (that nudge can only
    misclassify points within ~1e-9 m of the surface, which are dropped anyway as too shallow; every chosen
    centre is re-checked with the winding number).
    """
    tris = np.asarray(mesh.triangles, float)
    a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
    xs, ys, zs = axes
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    q = np.column_stack([X.ravel() + 1.234567e-9, Y.ravel() + 2.345678e-9])   # (k, 2) columns
    # 2D barycentric coordinates of every column in every triangle's xy projection
    e1, e2 = (b - a)[:, :2], (c - a)[:, :2]
    det = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]                          # (m,)
    valid = np.abs(det) > 1e-18                                              # vertical triangles never cross
    det = np.where(valid, det, 1.0)
    d = q[:, None, :] - a[None, :, :2]                                       # (k, m, 2)
    u = (d[..., 0] * e2[None, :, 1] - d[..., 1] * e2[None, :, 0]) / det[None]
    v = (e1[None, :, 0] * d[..., 1] - e1[None, :, 1] * d[..., 0]) / det[None]
    hit = valid[None] & (u >= 0) & (v >= 0) & (u + v <= 1)
    zc = a[None, :, 2] + u * (b - a)[None, :, 2] + v * (c - a)[None, :, 2]   # crossing heights (k, m)
    zc = np.where(hit, zc, np.inf)
    below = (zc[:, :, None] < zs[None, None, :]).sum(axis=1)                # (k, nz) crossings under each point
    inside = (below % 2 == 1).reshape(len(xs), len(ys), len(zs))
    P = np.stack(np.meshgrid(xs, ys, zs, indexing="ij"), axis=-1)
    return P[inside]


SLACK_STEP = 1.25e-4                 # [m] quantisation of the greedy's cover test (conservative, see below)


def _slack_codes(centres, depth, samples, chunk=256) -> np.ndarray:
    """codes[p, c] = ceil((|samples[p] - centres[c]| - depth[c]) / SLACK_STEP) clipped to [0, 255] (uint8).

    Candidate c with radius depth + delta reaches sample p within the cover tolerance if codes[p, c] <= k with
    k = floor((delta + COVER_TOL) / SLACK_STEP) < 255: rounding the slack up keeps that test conservative.
    """
    c = centres.astype(np.float32)
    cc = (c * c).sum(1)[None, :]
    dep = depth.astype(np.float32)[None, :]
    out = np.empty((len(samples), len(centres)), np.uint8)
    for s in range(0, len(samples), chunk):
        p = samples[s:s + chunk].astype(np.float32)
        d2 = (p * p).sum(1)[:, None] + cc - 2.0 * (p @ c.T)
        sl = np.sqrt(np.maximum(d2, 0.0)) - dep
        out[s:s + chunk] = np.clip(np.ceil(sl / np.float32(SLACK_STEP) + np.float32(1e-3)), 0, 255)
    return out


def _greedy_cover(codes: np.ndarray, k: int, chunk=1024) -> list[int] | None:
    """Greedy set cover: candidate c covers sample p iff codes[p, c] <= k. Returns chosen candidates or None."""
    assert 0 <= k < 255
    if not (codes.min(axis=1) <= k).all():
        return None
    counts = np.zeros(codes.shape[1], np.int64)
    for s in range(0, codes.shape[0], chunk):
        counts += (codes[s:s + chunk] <= k).sum(axis=0)
    uncovered = np.ones(codes.shape[0], bool)
    chosen = []
    while uncovered.any():
        best = int(np.argmax(counts))                                       # ties: lowest index (deterministic)
        newly = uncovered & (codes[:, best] <= k)
        counts -= (codes[newly] <= k).sum(axis=0)
        uncovered &= ~newly
        chosen.append(best)
    return chosen


def _refine(centres, radii, depth, samples, tol):
    """Drop redundant spheres, then shrink each radius to what the samples assigned to it need."""
    dist = np.linalg.norm(samples[None, :, :] - centres[:, None, :], axis=-1)   # (k, p)
    keep = list(range(len(centres)))
    # drop spheres whose samples are all covered by the others, smallest first
    for i in sorted(keep, key=lambda i: (radii[i], i)):
        others = [j for j in keep if j != i]
        if others and (dist[others] <= radii[others, None] + tol).any(axis=0).all():
            keep = others
    centres, radii, depth, dist = centres[keep], radii[keep].copy(), depth[keep], dist[keep]
    # each sample goes to the covering sphere it is deepest inside (smallest |p - c| - r); each radius shrinks to
    # its own samples, so no radius grows and every sample stays covered
    slack = np.where(dist <= radii[:, None] + tol, dist - radii[:, None], np.inf)
    owner = np.argmin(slack, axis=0)
    for i in range(len(centres)):
        need = dist[i, owner == i] - tol
        radii[i] = min(radii[i], max(float(need.max()) if need.size else 0.0, 1e-3))
    return centres, radii, depth


def _round_spheres(spheres: np.ndarray) -> np.ndarray:
    out = spheres.copy()
    out[:, :3] = np.round(out[:, :3] / ROUND) * ROUND
    out[:, 3] = np.ceil(out[:, 3] / ROUND - 1e-6) * ROUND
    return np.round(out, 4)


def link_fit(name: str) -> tuple[float, tuple[float, ...]]:
    """(cover tolerance [m], candidate deltas [m]) of a link's fit."""
    return LINK_FIT.get(name, (COVER_TOL, DELTAS))


def link_bounds(name: str) -> tuple[float, float]:
    """(coverage bound [m], excess bound [m]) the fit of a link must meet."""
    return (FINE_MAX_GAP, FINE_MAX_EXCESS) if name in FINE_LINKS else (MAX_GAP, MAX_EXCESS)


def fit_link(geoms: list[tuple[str, trimesh.Trimesh]], deltas=DELTAS, cover_tol: float = COVER_TOL
             ) -> tuple[np.ndarray, dict]:
    """Fit spheres [k, 4] (x, y, z, r in the link frame) to a link's geometry; returns them with a report."""
    meshes = [m for _, m in geoms]
    samples = np.concatenate([surface_samples(m, min(SURFACE_SPACING, float(np.max(m.extents)) / 10.0))
                              for m in meshes])
    # candidate centres: grid points inside some geometry, depth as in union_depth (max over the geometries)
    cand = _unique_points(np.concatenate([grid_inside(m, _grid_axes(m)) for m in meshes]))
    depth = np.full(len(cand), -np.inf)
    for m in meshes:
        depth = np.maximum(depth, inside_depth(cand, m))
    ok = depth >= MIN_DEPTH
    cand, depth = cand[ok], depth[ok]
    codes = _slack_codes(cand, depth, samples)
    best = None
    for delta in deltas:
        chosen = _greedy_cover(codes, int(math.floor((delta + cover_tol) / SLACK_STEP + 1e-9)))
        if chosen is None:
            continue
        c, r, d = _refine(cand[chosen], depth[chosen] + delta, depth[chosen], samples, cover_tol)
        score = (len(c), float(np.sum(r - d)))
        if best is None or score < best[0]:
            best = (score, delta, c, r)
    if best is None:
        raise RuntimeError("no delta gives a cover")
    _, delta, c, r = best
    spheres = _round_spheres(np.column_stack([c, r]))
    return spheres, {"delta": delta, "n_candidates": int(len(cand)), "n_samples": int(len(samples))}


# ----------------------------------------------------------------------------------------------------------------
# Verification
# ----------------------------------------------------------------------------------------------------------------

def link_check_points(geoms: list[tuple[str, trimesh.Trimesh]]) -> np.ndarray:
    """Points the coverage bound is stated on: mesh vertices; box corners plus samples on faces and edges."""
    pts = []
    for kind, m in geoms:
        pts.append(m.vertices if kind == "mesh" else box_check_points(m, 0.002))
    return np.concatenate(pts)


def fibonacci_sphere(n: int) -> np.ndarray:
    """n nearly evenly spread unit vectors (golden-angle spiral), shape (n, 3)."""
    i = np.arange(n) + 0.5
    polar, azimuth = np.arccos(1.0 - 2.0 * i / n), math.pi * (1.0 + math.sqrt(5.0)) * i
    return np.column_stack([np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar), np.cos(polar)])


def surface_excess(spheres: np.ndarray, meshes: list[trimesh.Trimesh], n: int = 256) -> float:
    """How far the union of spheres reaches beyond the geometry [m]: the largest distance from a point of a
    sphere's surface (n points each) that lies outside every geometry to the nearest geometry. Over a ball the
    distance to a solid is largest on its surface, so this samples the true excess of the union."""
    pts = (spheres[:, None, :3] + spheres[:, None, 3:] * fibonacci_sphere(n)[None]).reshape(-1, 3)
    return float(np.max(-np.minimum(union_depth(pts, meshes), 0.0)))


def verify_link(spheres: np.ndarray, geoms: list[tuple[str, trimesh.Trimesh]]) -> dict:
    meshes = [m for _, m in geoms]
    vgap = gaps(link_check_points(geoms), spheres)
    sgap = gaps(np.concatenate([lattice_samples(m, 0.003) for m in meshes]), spheres)
    depth = union_depth(spheres[:, :3], meshes)
    excess = spheres[:, 3] - depth
    return {"n_spheres": int(len(spheres)), "max_vertex_gap_m": round(float(vgap.max()), 5),
            "max_surface_gap_m": round(float(sgap.max()), 5), "max_excess_m": round(float(excess.max()), 5),
            "sampled_excess_m": round(surface_excess(spheres, meshes), 5),
            "min_centre_depth_m": round(float(depth.min()), 5)}


# ----------------------------------------------------------------------------------------------------------------
# Self-collision pairs
# ----------------------------------------------------------------------------------------------------------------

def rigid_groups(tree) -> dict[str, str]:
    """Each link's rigid body: the topmost link reached by walking up through fixed joints."""
    from tiptop_warp.robot.urdf import JOINT_FIXED  # noqa: PLC0415

    group = {}
    for i, name in enumerate(tree.link_names):                          # parents come first
        p = tree.parent[i]
        group[name] = group[tree.link_names[p]] if p >= 0 and tree.joint_type[i] == JOINT_FIXED else name
    return group


def adjacent(tree, a: str, b: str) -> bool:
    """Same rigid body, or rigid bodies joined by one moving joint (parent/child after collapsing fixed joints)."""
    group = rigid_groups(tree)
    if group[a] == group[b]:
        return True
    for x, y in ((a, b), (b, a)):
        gi = tree.link_index(group[x])                                  # top link of x's body: its joint moves
        if tree.parent[gi] >= 0 and group[tree.link_names[tree.parent[gi]]] == group[y]:
            return True
    return False


def srdf_disabled(path: str) -> dict[frozenset, str]:
    root = ET.parse(path).getroot()
    return {frozenset((e.get("link1"), e.get("link2"))): e.get("reason", "")
            for e in root.findall("disable_collisions")}


def srdf_home(path: str) -> dict[str, float]:
    root = ET.parse(path).getroot()
    for gs in root.findall("group_state"):
        if gs.get("name") == "default":
            return {j.get("name"): float(j.get("value")) for j in gs.findall("joint")}
    raise ValueError("SRDF has no group_state 'default'")


def home_link_poses(links: list[str]) -> dict[str, np.ndarray]:
    """World-from-link transforms [4, 4] at the SRDF default configuration, fingers fully open."""
    import pytorch_kinematics as pk  # noqa: PLC0415
    import torch  # noqa: PLC0415

    with open(urdf_path(), "rb") as f, contextlib.redirect_stderr(io.StringIO()):
        chain = pk.build_chain_from_urdf(f.read())       # (silences its notes on the URDF's <dynamics> extras)
    chain = chain.to(dtype=torch.float64)
    home = srdf_home(srdf_path())
    q = [HOME_FINGER if "finger" in n else home[n] for n in chain.get_joint_parameter_names()]
    fk = chain.forward_kinematics(torch.tensor([q], dtype=torch.float64))
    return {n: fk[n].get_matrix()[0].numpy() for n in links}


def self_collision_pairs(tree, link_spheres: dict[str, np.ndarray], log=print) -> list[list[str]]:
    disabled = srdf_disabled(srdf_path())
    poses = home_link_poses(list(link_spheres))
    world = {n: s[:, :3] @ poses[n][:3, :3].T + poses[n][:3, 3] for n, s in link_spheres.items()}
    names = [n for n in LINKS if n in link_spheres]
    pairs = []
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if adjacent(tree, a, b):
                continue
            reason = disabled.get(frozenset((a, b)))
            if reason in SRDF_DROP_REASONS:
                continue
            pen = (link_spheres[a][:, None, 3] + link_spheres[b][None, :, 3]
                   - np.linalg.norm(world[a][:, None] - world[b][None], axis=-1))
            if pen.max() > 0.0:
                log(f"  dropping {a} - {b}: spheres overlap by {1000 * pen.max():.1f} mm at the home configuration")
                continue
            pairs.append([a, b])
    return pairs


# ----------------------------------------------------------------------------------------------------------------
# Main
# ----------------------------------------------------------------------------------------------------------------

def parameters() -> dict:
    return {"max_gap_m": MAX_GAP, "max_excess_m": MAX_EXCESS, "fine_links": list(FINE_LINKS),
            "fine_max_gap_m": FINE_MAX_GAP, "fine_max_excess_m": FINE_MAX_EXCESS, "cover_tol_m": COVER_TOL,
            "deltas_m": list(DELTAS), "link_fit": {k: [v[0], list(v[1])] for k, v in LINK_FIT.items()},
            "min_depth_m": MIN_DEPTH, "grid_spacing_m": GRID_SPACING, "surface_spacing_m": SURFACE_SPACING,
            "round_m": ROUND, "home_finger_m": HOME_FINGER, "srdf_drop_reasons": list(SRDF_DROP_REASONS),
            "source": f"package://{PACKAGE}/{URDF_REL}"}


def generate(log=print) -> tuple[dict, list[str]]:
    """Build the model. Returns the JSON document and a list of violated requirements (empty if all hold)."""
    tree = load_tree()
    links, stats, errors = {}, {}, []
    for name in LINKS:
        t0 = time.perf_counter()
        geoms = link_meshes(tree, name)
        tol, deltas = link_fit(name)
        spheres, info = fit_link(geoms, deltas, tol)
        max_gap, max_excess = link_bounds(name)
        st = verify_link(spheres, geoms)
        links[name], stats[name] = spheres, st
        log(f"{name:18s} {st['n_spheres']:3d} spheres  vertex gap {1000 * st['max_vertex_gap_m']:5.2f} mm  "
            f"surface gap {1000 * st['max_surface_gap_m']:5.2f} mm  excess {1000 * st['max_excess_m']:5.2f} mm "
            f"(sampled {1000 * st['sampled_excess_m']:5.2f} mm)  "
            f"min depth {1000 * st['min_centre_depth_m']:4.2f} mm  (delta {1000 * info['delta']:.0f} mm, "
            f"{info['n_candidates']} candidates, {info['n_samples']} samples, {time.perf_counter() - t0:.2f} s)")
        if st["max_vertex_gap_m"] > max_gap:
            errors.append(f"{name}: vertex gap {st['max_vertex_gap_m']} m > {max_gap} m")
        if st["max_excess_m"] > max_excess:
            errors.append(f"{name}: excess {st['max_excess_m']} m > {max_excess} m")
        if st["min_centre_depth_m"] <= 0.0:
            errors.append(f"{name}: a sphere centre is not inside the geometry")
    total = sum(len(s) for n, s in links.items() if n != "panda_link0")
    log(f"total {sum(len(s) for s in links.values())} spheres ({total} on links 1-7, hand and fingers)")
    if total < MIN_TOTAL_MOVING:
        errors.append(f"only {total} spheres on the moving links, need >= {MIN_TOTAL_MOVING}")

    log("self-collision pairs:")
    pairs = self_collision_pairs(tree, links, log=log)
    for a, b in pairs:
        log(f"  {a} - {b}")
    log(f"{len(pairs)} pairs")
    doc = {"robot": "franka_panda", "generator": GENERATOR, "parameters": parameters(),
           "links": {n: s.tolist() for n, s in links.items()}, "self_collision_link_pairs": pairs,
           "stats": stats}
    return doc, errors


def dumps(doc: dict) -> str:
    """The file's text: one sphere per line, so diffs stay readable."""
    text = json.dumps(doc, indent=2)
    # collapse the innermost [x, y, z, r] and [link, link] lists onto single lines
    import re  # noqa: PLC0415

    return re.sub(r"\[\s+([^\[\]{}]*?)\s+\]", lambda m: "[" + " ".join(m.group(1).split()) + "]", text) + "\n"


def record_never_pairs(doc: dict, log=print) -> None:
    """Adds the candidate pairs proven never to come within 1 cm (tiptop_warp.robot.self_pairs) to the written
    file as "self_collision_never_pairs": the robot is loaded from the file just written, so the proof runs on
    these spheres."""
    from tiptop_warp.robot import load_robot  # noqa: PLC0415
    from tiptop_warp.robot.self_pairs import never_pairs  # noqa: PLC0415

    log("self-collision pairs that cannot come within 1 cm (proof over the joint limits and gripper range):")
    doc["self_collision_never_pairs"] = never_pairs(load_robot("franka_panda", device="cpu"),
                                                    doc["self_collision_link_pairs"], log=log)
    with open(OUTPUT, "w") as f:
        f.write(dumps(doc))


def main() -> int:
    t0 = time.perf_counter()
    doc, errors = generate()
    with open(OUTPUT, "w") as f:
        f.write(dumps(doc))
    record_never_pairs(doc)
    print(f"wrote {OUTPUT} in {time.perf_counter() - t0:.1f} s")
    if errors:
        print("REQUIREMENTS VIOLATED:\n  " + "\n  ".join(errors))
        return 1
    print("all requirements hold")
    return 0


if __name__ == "__main__":
    sys.exit(main())
