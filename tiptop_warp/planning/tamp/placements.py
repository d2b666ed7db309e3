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


def _outline(foot: np.ndarray, R0: np.ndarray) -> np.ndarray:
    """Footprint points (object frame [F, 3]) turned by R0 to world xy [F, 2] about the origin, in convex order
    about their centre (a turn about world z and a shift keep that order)."""
    xy = (foot @ R0.T)[:, :2]
    c = xy.mean(axis=0)
    return xy[np.argsort(np.arctan2(xy[:, 1] - c[1], xy[:, 0] - c[0]))]


def _placed(outline: np.ndarray, xy: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """The outline [F, 2] turned by yaw [...] [rad] and moved to xy [..., 2]: polygons [..., F, 2]."""
    c, s = np.cos(yaw)[..., None], np.sin(yaw)[..., None]
    x, y = outline[:, 0], outline[:, 1]
    return np.stack([c * x - s * y, s * x + c * y], axis=-1) + xy[..., None, :]


def _separated_along(a: np.ndarray, b: np.ndarray, margin: float) -> np.ndarray:
    """Whether an edge normal of polygons a [..., A, 2] separates them from b [..., B, 2] by at least `margin`
    (bool [...]; degenerate edges separate nothing)."""
    edges = np.roll(a, -1, axis=-2) - a
    normals = np.stack([-edges[..., 1], edges[..., 0]], axis=-1)
    length = np.linalg.norm(normals, axis=-1, keepdims=True)
    unit = normals / np.maximum(length, 1e-12)
    pa = np.einsum("...kd,...pd->...kp", unit, a)  # [..., axes, A]
    pb = np.einsum("...kd,...pd->...kp", unit, b)
    gap = (pa.max(-1) + margin <= pb.min(-1)) | (pb.max(-1) + margin <= pa.min(-1))
    return np.any(gap & (length[..., 0] > 1e-12), axis=-1)


def footprints_overlap(a: np.ndarray, b: np.ndarray, margin: float = 0.0) -> np.ndarray:
    """Whether convex polygons a [..., A, 2] and b [..., B, 2] (convex order, at least 3 vertices, broadcast
    over the leading axes) come closer than `margin` [m]: no edge normal of either separates them by that much
    (separating-axis theorem). Returns bool [...]."""
    a, b = np.broadcast_arrays(a[..., :, None, :], b[..., None, :, :])  # align the leading axes only
    a, b = a[..., :, 0, :], b[..., 0, :, :]
    return ~(_separated_along(a, b, margin) | _separated_along(b, a, margin))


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
    turn = {m.spec.name: np.zeros(n) for m in scene.movable}  # [rad] about world z from the scene's pose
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
        mine = _placed(_outline(obj.foot, R0), p[..., :2], yaw)  # [n, TRIES, F, 2]
        free = np.ones((n, TRIES), bool)
        for m in others:  # their footprints where this particle has them so far
            outline = _outline(m.foot, m.spec.world_from_object[:3, :3])
            theirs = _placed(outline, where[m.spec.name][:, :2, 3], turn[m.spec.name])
            free &= ~footprints_overlap(mine, theirs[:, None], OVERLAP_MARGIN)
        t = np.where(free.any(axis=1), free.argmax(axis=1), TRIES - 1)  # the first free draw, else the last
        rows = np.arange(n)
        z = p[rows, t, 2] + obj.below + config.release_gap
        out[:, k] = np.column_stack([p[rows, t, 0], p[rows, t, 1], z, yaw[rows, t]])
        turn[mv.obj] = out[:, k, 3]
        for i in range(n):
            where[mv.obj][i] = yaw_pose(*out[i, k], R0)
    return out
