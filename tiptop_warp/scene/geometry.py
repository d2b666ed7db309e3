"""Pure NumPy geometry of scene specs: poses, oriented boxes and their overlap, mesh bounds.

No newton here: the scene builder validates specs with these helpers before any simulator exists.
"""

from __future__ import annotations

import dataclasses
import functools
import os

import numpy as np

from tiptop_warp.errors import SceneError

OVERLAP_TOLERANCE = 1e-3  # [m] penetration depth two boxes may share before they count as overlapping


def pose_xyz_yaw(x: float, y: float, z: float, yaw: float = 0.0) -> np.ndarray:
    """world_from_object for a position [m] and a rotation `yaw` [rad] about world +z, shape [4, 4]."""
    c, s = np.cos(yaw), np.sin(yaw)
    T = np.eye(4)
    T[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    T[:3, 3] = (x, y, z)
    return T


@dataclasses.dataclass(frozen=True, eq=False)
class OrientedBox:
    """A box in the world: centre [m] (3,), rotation world_from_box (3, 3), half extents [m] (3,)."""

    centre: np.ndarray
    rotation: np.ndarray
    half: np.ndarray

    def corners(self) -> np.ndarray:
        """The 8 corners in the world [m], shape [8, 3]."""
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
        return self.centre + (signs * self.half) @ self.rotation.T

    def pose(self) -> np.ndarray:
        """The box frame as a 4x4 transform (rotation, centre)."""
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = self.rotation, self.centre
        return T

    def transformed(self, T: np.ndarray) -> OrientedBox:
        """This box moved by the rigid transform T (4, 4)."""
        return OrientedBox(T[:3, :3] @ self.centre + T[:3, 3], T[:3, :3] @ self.rotation, self.half)


def box_from_bounds(lo: np.ndarray, hi: np.ndarray) -> OrientedBox:
    """The axis-aligned box spanning local bounds lo..hi [m]."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    return OrientedBox(0.5 * (lo + hi), np.eye(3), 0.5 * (hi - lo))


def overlap_depth(a: OrientedBox, b: OrientedBox) -> float:
    """Penetration depth [m] of two oriented boxes by the separating-axis test (<= 0: apart or touching).

    The depth is the smallest overlap of the boxes' projections over the 15 candidate axes, an upper bound of
    the true penetration depth; a negative value is a lower bound of the gap along the separating axis.
    """
    axes = [a.rotation[:, i] for i in range(3)] + [b.rotation[:, i] for i in range(3)]
    for i in range(3):
        for j in range(3):
            c = np.cross(a.rotation[:, i], b.rotation[:, j])
            n = np.linalg.norm(c)
            if n > 1e-9:
                axes.append(c / n)
    d = b.centre - a.centre
    depth = np.inf
    for axis in axes:
        ra = np.sum(a.half * np.abs(a.rotation.T @ axis))
        rb = np.sum(b.half * np.abs(b.rotation.T @ axis))
        depth = min(depth, ra + rb - abs(float(d @ axis)))
    return float(depth)


@functools.lru_cache(maxsize=64)
def _load_mesh_cached(path: str, mtime: float):
    import trimesh

    mesh = trimesh.load(path, force="mesh")
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.vertices) < 4 or len(mesh.faces) < 4:
        raise ValueError("no triangle mesh with at least 4 vertices and faces in the file")
    mesh.vertices.flags.writeable = False
    return mesh


def load_mesh(path: str, owner: str):
    """Load a trimesh-readable mesh file (cached); errors raise SceneError naming `owner`."""
    if not os.path.isfile(path):
        raise SceneError(f"object {owner!r}: mesh file {path!r} does not exist")
    try:
        return _load_mesh_cached(os.path.abspath(path), os.path.getmtime(path))
    except Exception as e:  # trimesh raises many kinds of errors for unreadable files
        raise SceneError(f"object {owner!r}: mesh file {path!r} cannot be loaded: {e}") from None


def mesh_bounds(path: str, scale: np.ndarray, owner: str) -> tuple[np.ndarray, np.ndarray]:
    """Local bounds (lo, hi) [m] of the scaled mesh, each shape [3]."""
    vertices = np.asarray(load_mesh(path, owner).vertices) * scale
    return vertices.min(axis=0), vertices.max(axis=0)
