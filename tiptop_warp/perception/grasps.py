"""Grasps of perceived objects: antipodal pairs on their points, TCP poses, scene collision filter, fallback.

Per object: its surface points are the observed ones plus columns under the footprint's outline down to the
table (shapes.wall_points: the camera sees one side; the columns close the back), thinned to one point per
`voxel` cube. Normals by PCA over the `neighbours` nearest points, oriented away from the object's middle (its
xy bounding-box centre at half its height). The kernels of tiptop_warp.kernels.grasp_sampling draw antipodal
pairs (friction coefficient `mu`, width <= the opening) and turn each pair and approach angle into a TCP pose
(TCP +y the closing axis, +z the approach, chosen perpendicular to the closing axis nearest straight down and
turned by `approach_angles` about it; the TCP pushed along the approach until the pads are `depth` into the
object, fingertips `clearance` above the table), scored antipodality x depth x top-down preference (see the
kernel module) x closeness of the TCP to the object's middle, in (0, 1]. A candidate survives when no gripper
sphere penetrates the table or any object's points by more than `clearance`; near-duplicates (within 1 cm and
15 degrees of a better one) are dropped, the best `max_grasps` kept, best first. Kind "top" when the approach is
within 30 degrees of straight down, else "side".

Every grasp is assigned to the object whose points are nearest its pads' middles (mean of the two distances); one
farther than `assign_distance` from every point of its object is dropped. An object left with none gets the
top-down fallback: straight down at its footprint's centre, closing across the narrower side of its minimum-area
rectangle (when that fits the opening), at `depth` under its top or as low as the table allows, scored
`fallback_score` (it is built for its object, so the assignment does not drop it).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import cv2
import numpy as np
from scipy.spatial import cKDTree

from tiptop_warp.errors import InputError
from tiptop_warp.kernels import grasp_sampling as gk
from tiptop_warp.perception.shapes import to_table, wall_points, world_from_table
from tiptop_warp.perception.types import Grasps, TablePlane
from tiptop_warp.robot.gripper import GripperModel

TOP_ANGLE = np.radians(30.0)  # approach within this of straight down: a "top" grasp


@dataclasses.dataclass(frozen=True)
class GraspConfig:
    """Options of `grasp_objects`.

    Attributes:
        candidates: antipodal pairs drawn per object; mu: friction coefficient of the cones (0.3, narrower than
            the simulated 1.0: with 0.5, pairs up to 27 degrees off a box's face normals closed on its edges and
            the box turned out of the pads during a carry over a wall).
        max_width: widest pair [m] (and the opening used); min_width: narrowest pair [m].
        depth: how deep [m] the TCP (the pads' middles) goes behind the object's near surface (2.5 cm: at 2 cm
            below a stereo-seen top a 10 cm can held top-down slipped out of the pads in 2 of 3 carries).
        approach_angles: turns [rad] of the approach about the closing axis from the most downward one.
        clearance: how far [m] a gripper sphere may penetrate the table or points; min_grip: least finger length
            beside the object [m]; voxel: thinning cube [m]; neighbours: PCA neighbourhood size.
        max_grasps: kept per object; assign_distance: farthest [m] a grasp's pads may be from its object's points;
        fallback_score: score of the top-down fallback; extend_down: add the outline columns; seed.
        centre_scale: [m] scores are multiplied by exp(-0.5 (r / centre_scale)^2), r the TCP's distance from the
            object's middle: a grasp near the centre of mass holds against the carry's accelerations (a can
            held by its top 2 cm turns out of the pads when the arm swings).
    """

    candidates: int = 192
    mu: float = 0.3
    max_width: float = 0.08
    min_width: float = 0.005
    depth: float = 0.025
    approach_angles: tuple[float, ...] = (0.0, 0.5236, -0.5236, 1.0472, -1.0472)
    clearance: float = 0.002
    min_grip: float = 0.008
    voxel: float = 0.003
    neighbours: int = 12
    max_grasps: int = 32
    assign_distance: float = 0.01
    fallback_score: float = 0.1
    centre_scale: float = 0.05
    extend_down: bool = True
    seed: int = 0

    def __post_init__(self):
        for name in ("candidates", "max_grasps", "neighbours"):
            if not isinstance(getattr(self, name), int) or getattr(self, name) < 1:
                raise InputError(f"GraspConfig.{name} must be a positive int, got {getattr(self, name)!r}")
        for name in ("mu", "max_width", "depth", "voxel", "assign_distance", "fallback_score", "centre_scale"):
            if not np.isfinite(getattr(self, name)) or getattr(self, name) <= 0:
                raise InputError(f"GraspConfig.{name} must be positive, got {getattr(self, name)}")
        if not 0 <= self.min_width < self.max_width or self.clearance < 0 or self.fallback_score > 1:
            raise InputError("GraspConfig: need 0 <= min_width < max_width, clearance >= 0, fallback_score <= 1")


# ---------------------------------------------------------------------------- points and normals
def thin(points: np.ndarray, voxel: float) -> np.ndarray:
    """One point (the first) per `voxel` cube [m], order kept, [M, 3]."""
    keys = np.floor(np.asarray(points) / voxel).astype(np.int64)
    _, idx = np.unique(keys, axis=0, return_index=True)
    return np.asarray(points)[np.sort(idx)]


def surface_points(points: np.ndarray, table: TablePlane, config: GraspConfig) -> np.ndarray:
    """The object's points for grasping: observed plus outline columns (extend_down), thinned, float64 [M, 3]."""
    p = np.asarray(points, float)
    if config.extend_down:
        p = np.concatenate([p, wall_points(p, table, step=config.voxel)])
    return thin(p, config.voxel)


def object_middle(points: np.ndarray, table: TablePlane) -> np.ndarray:
    """The object's middle [m] (3,): its xy bounding-box centre over the table at half its height (near its
    centre of mass for an upright solid)."""
    local = to_table(np.asarray(points, float), table)
    mid_local = np.array([*(0.5 * (local[:, :2].min(0) + local[:, :2].max(0))), 0.5 * local[:, 2].max()])
    T = world_from_table(table)
    return T[:3, :3] @ mid_local + T[:3, 3]


def estimate_normals(points: np.ndarray, table: TablePlane, neighbours: int = 12) -> np.ndarray:
    """Unit normals [N, 3] by PCA over each point's nearest neighbours, pointing away from the object's middle."""
    p = np.asarray(points, float)
    k = min(neighbours, len(p))
    _, idx = cKDTree(p).query(p, k=k)
    nb = p[idx.reshape(len(p), k)]
    d = nb - nb.mean(1, keepdims=True)
    _, vecs = np.linalg.eigh(np.einsum("nki,nkj->nij", d, d))
    n = vecs[:, :, 0]
    flip = np.einsum("ij,ij->i", n, p - object_middle(p, table)) < 0
    n[flip] *= -1
    return n


# ---------------------------------------------------------------------------- per object
def _empty() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return np.zeros((0, 4, 4)), np.zeros(0), np.zeros(0)


def _suppress(T: np.ndarray, score: np.ndarray, keep_max: int) -> np.ndarray:
    """Indices of the best-first grasps with no better one within 1 cm and 15 degrees (y and z axes)."""
    order = np.argsort(-score, kind="stable")
    kept: list[int] = []
    for g in order:
        ok = True
        for h in kept:
            if np.linalg.norm(T[g, :3, 3] - T[h, :3, 3]) < 0.01 and T[g, :3, 2] @ T[h, :3, 2] > np.cos(0.26) and \
                    abs(T[g, :3, 1] @ T[h, :3, 1]) > np.cos(0.26):
                ok = False
                break
        if ok:
            kept.append(g)
            if len(kept) == keep_max:
                break
    return np.asarray(kept, int)


def object_candidates(points, normals, scene_points, table: TablePlane, gripper: GripperModel, struct,
                      config: GraspConfig, seed: int, device="cpu"):
    """Collision-free antipodal grasps of one object: (world_from_tcp [G, 4, 4], width [G], score [G]), best
    first, near-duplicates removed."""
    first, second, quality = gk.antipodal_pairs(points, normals, count=config.candidates, seed=seed, mu=config.mu,
                                                min_width=config.min_width,
                                                max_width=min(config.max_width, gripper.max_opening), device=device)
    ok = quality > 0
    if not ok.any():
        return _empty()
    pairs = np.unique(np.column_stack([first[ok], second[ok]]), axis=0, return_index=True)[1]
    sel = np.flatnonzero(ok)[np.sort(pairs)]
    T, width, score = gk.grasp_poses(points, first[sel], second[sel], quality[sel], config.approach_angles, struct,
                                     table.normal, table.offset, target_depth=config.depth,
                                     clearance=config.clearance, min_grip=config.min_grip, device=device)
    valid = score > 0
    T, width, score = T[valid], width[valid], score[valid]
    if len(T) == 0:
        return _empty()
    clear = gk.gripper_clearance(T, struct, scene_points, table.normal, table.offset, device=device)
    free = clear >= -config.clearance
    T, width, score = T[free], width[free], score[free]
    offset = np.linalg.norm(T[:, :3, 3] - object_middle(points, table), axis=1)
    score = score * np.exp(-0.5 * (offset / config.centre_scale) ** 2)
    keep = _suppress(T, score, config.max_grasps)
    return T[keep], width[keep], score[keep]


def top_down_fallback(points, table: TablePlane, gripper: GripperModel, config: GraspConfig):
    """The fallback grasp of one object (module docstring): (world_from_tcp [1, 4, 4], width [1]) or None when the
    narrower side is wider than the opening."""
    local = to_table(points, table)
    (cx, cy), (w, l), angle = cv2.minAreaRect(local[:, :2].astype(np.float32))
    a = np.radians(angle)
    u, v = np.array([np.cos(a), np.sin(a)]), np.array([-np.sin(a), np.cos(a)])
    closing, width = (u, w) if w <= l else (v, l)
    if width > min(config.max_width, gripper.max_opening) - 2 * config.clearance:
        return None
    top = float(np.percentile(local[:, 2], 99.0))
    lowest = gripper.tip + config.clearance  # the fingertips' spheres above the table
    z = max(top - config.depth, lowest, top - (gripper.palm_depth - config.clearance))
    y = np.array([*closing, 0.0])
    zax = np.array([0.0, 0.0, -1.0])
    table_from_tcp = np.eye(4)
    table_from_tcp[:3, :3] = np.column_stack([np.cross(y, zax), y, zax])
    table_from_tcp[:3, 3] = [cx, cy, z]
    return (world_from_table(table) @ table_from_tcp)[None], np.array([float(width)])


def assign_grasps(world_from_tcp: np.ndarray, width: np.ndarray, objects_points: Sequence[np.ndarray],
                  max_distance: float = 0.01) -> np.ndarray:
    """Object index of each grasp by its pads' middles' mean distance to the objects' points, -1 where that is
    over `max_distance` [m] for the nearest object, shape [G]."""
    T = np.asarray(world_from_tcp, float).reshape(-1, 4, 4)
    if len(T) == 0:
        return np.zeros(0, int)
    half = 0.5 * np.asarray(width, float)[:, None] * T[:, :3, 1]
    pads = np.concatenate([T[:, :3, 3] + half, T[:, :3, 3] - half])
    dist = np.stack([cKDTree(np.asarray(p, float)).query(pads)[0] for p in objects_points], axis=1)  # [2G, O]
    mean = 0.5 * (dist[:len(T)] + dist[len(T):])
    best = np.argmin(mean, axis=1)
    return np.where(mean[np.arange(len(T)), best] <= max_distance, best, -1)


def grasp_objects(objects_points: Sequence[np.ndarray], table: TablePlane, gripper, config: GraspConfig = GraspConfig(),
                  normals: Sequence[np.ndarray] | None = None, device="cpu") -> list[Grasps]:
    """Grasps of every object, best first (see the module docstring).

    Args:
        objects_points: each object's observed world points [N_o, 3] [m].
        table: the support plane. gripper: the robot's GripperModel (hand and finger spheres in the TCP frame,
            tiptop_warp.robot.gripper).
        config: options. normals: per object, unit outward normals of its points [N_o, 3]; given, the points are
            used as they are (no outline columns, no thinning). device: the Warp device of the kernels.

    Returns:
        One Grasps per object, in order; an object may have none when its fallback does not fit either.
    """
    if normals is not None and len(normals) != len(objects_points):
        raise InputError(f"{len(normals)} normal arrays for {len(objects_points)} objects")
    g = gripper
    if not isinstance(g, GripperModel):
        raise InputError(f"grasp_objects needs the robot's GripperModel, got {type(g).__name__}")
    struct = gk.make_gripper(g.centres, g.radii, tip=g.tip, palm_depth=g.palm_depth, pad_half_width=g.pad_half_width,
                             max_opening=g.max_opening, device=device)
    if normals is None:
        surf = [surface_points(p, table, config) for p in objects_points]
        nrm = [estimate_normals(s, table, config.neighbours) for s in surf]
    else:
        surf = [np.asarray(p, float) for p in objects_points]
        nrm = [np.asarray(n, float) for n in normals]
    scene = np.concatenate(surf) if surf else np.zeros((0, 3))
    found = [object_candidates(s, n, scene, table, g, struct, config, config.seed + o, device)
             for o, (s, n) in enumerate(zip(surf, nrm))]
    T = np.concatenate([f[0] for f in found]) if found else np.zeros((0, 4, 4))
    width = np.concatenate([f[1] for f in found]) if found else np.zeros(0)
    score = np.concatenate([f[2] for f in found]) if found else np.zeros(0)
    owner = assign_grasps(T, width, surf, config.assign_distance)
    down = -np.asarray(table.normal, float) / np.linalg.norm(table.normal)
    out = []
    for o in range(len(objects_points)):
        mine = np.flatnonzero(owner == o)
        To, wo, so = T[mine], width[mine], score[mine]
        if len(mine) == 0:
            fb = top_down_fallback(surf[o], table, g, config)
            if fb is not None:
                To, wo, so = fb[0], fb[1], np.array([config.fallback_score])
        order = np.argsort(-so, kind="stable")
        To, wo, so = To[order], wo[order], so[order]
        kind = tuple("top" if t[:3, 2] @ down >= np.cos(TOP_ANGLE) else "side" for t in To)
        out.append(Grasps(world_from_tcp=To, score=so, width=wo, kind=kind))
    return out
