"""Initial placements of the particles: uniform over each support face, yaws aligned with the face for half
of them, and, per particle, rejection of draws whose footprint overlaps an object already there (2-D
separating-axis test of the convex footprints), so a packing starts from disjoint placements."""

from __future__ import annotations

import numpy as np

from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.scene_model import TampScene
from tiptop_warp.planning.tamp.skeleton import Skeleton

TRIES = 24            # draws per particle and move; the first without overlap is kept (else the last)
OVERLAP_MARGIN = 0.004  # [m] footprints must be this far apart to count as disjoint


def yaw_pose(x: float, y: float, z: float, yaw: float, R0: np.ndarray) -> np.ndarray:
    """world_from_object [4, 4] at (x, y, z) [m], turned by `yaw` [rad] about world z from rotation R0."""
    c, s = np.cos(yaw), np.sin(yaw)
    T = np.eye(4)
    T[:3, :3] = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ R0
    T[:3, 3] = (x, y, z)
    return T


def _polygon(foot: np.ndarray, T: np.ndarray) -> np.ndarray:
    """World xy [F, 2] of footprint points (object frame [F, 3]) at pose T, in convex order about their centre."""
    xy = (foot @ T[:3, :3].T + T[:3, 3])[:, :2]
    c = xy.mean(axis=0)
    return xy[np.argsort(np.arctan2(xy[:, 1] - c[1], xy[:, 0] - c[0]))]


def polygons_overlap(a: np.ndarray, b: np.ndarray, margin: float = 0.0) -> bool:
    """Whether convex polygons a [A, 2] and b [B, 2] come closer than `margin` along every edge normal
    (separating-axis theorem; single points and segments work too)."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        normals = np.c_[-edges[:, 1], edges[:, 0]]
        for nrm in normals[np.linalg.norm(normals, axis=1) > 1e-12]:
            nrm = nrm / np.linalg.norm(nrm)
            pa, pb = a @ nrm, b @ nrm
            if pa.max() + margin <= pb.min() or pb.max() + margin <= pa.min():
                return False
    if len(a) < 3 and len(b) < 3:  # no edge normal separated two points: compare the points
        return bool(np.linalg.norm(a[:, None] - b[None], axis=2).min() < margin)
    return True


def _aligned_yaws(face_yaw: np.ndarray, R0: np.ndarray, shape, rng: np.random.Generator) -> np.ndarray:
    aligned = face_yaw - np.arctan2(R0[1, 0], R0[0, 0]) + 0.5 * np.pi * rng.integers(0, 4, shape)
    return np.where(rng.uniform(size=shape) < 0.5, aligned, rng.uniform(-np.pi, np.pi, shape))


def sample_placements(scene: TampScene, skeleton: Skeleton, n: int, rng: np.random.Generator,
                      config: TampConfig) -> np.ndarray:
    """Placements [n, M, 4] (x, y, z [m], yaw [rad]) over each move's support face (where a movable support
    is at that time), resting on it with the release gap, clear of the objects there where a draw allows."""
    M = len(skeleton.moves)
    out = np.zeros((n, M, 4))
    where = {m.spec.name: np.repeat(m.spec.world_from_object[None], n, 0) for m in scene.movable}
    for k, mv in enumerate(skeleton.moves):
        obj = scene.movable[scene.index(mv.obj)]
        face = scene.support(mv.support)
        R0 = obj.spec.world_from_object[:3, :3]
        half = np.maximum(face.half - float(np.linalg.norm(obj.foot[:, :2], axis=1).max()), 0.0)
        frames = np.broadcast_to(face.frame if face.movable is None else where[face.movable] @ face.frame, (n, 4, 4))
        u = rng.uniform(-1.0, 1.0, (n, TRIES, 2))
        if face.round:
            u *= np.sqrt(rng.uniform(0, 1, (n, TRIES, 1))) / np.maximum(np.linalg.norm(u, axis=2, keepdims=True), 1e-9)
        local = np.concatenate([u * half, np.zeros((n, TRIES, 1)), np.ones((n, TRIES, 1))], axis=2)
        p = np.einsum("nij,ntj->nti", frames, local)[..., :3]
        yaw = _aligned_yaws(np.arctan2(frames[:, 1, 0], frames[:, 0, 0])[:, None], R0, (n, TRIES), rng)
        others = [m for m in scene.movable if m.spec.name not in (mv.obj, face.movable)]
        for i in range(n):
            blockers = [_polygon(m.foot, where[m.spec.name][i]) for m in others]
            for t in range(TRIES):
                T = yaw_pose(p[i, t, 0], p[i, t, 1], p[i, t, 2] + obj.below + config.release_gap, yaw[i, t], R0)
                mine = _polygon(obj.foot, T)
                if not any(polygons_overlap(mine, b, OVERLAP_MARGIN) for b in blockers):
                    break
            out[i, k] = (*T[:3, 3], yaw[i, t])
            where[mv.obj][i] = T
    return out
