"""Exact signed distance of an object's solid in its own frame, in NumPy (the grasp filter's reference).

Negative inside, positive outside, in metres. Box, cylinder (axis along local z) and sphere are the closed
forms (Quilez, "distance functions", iquilezles.org/articles/distfunctions); a tray is the union of its base
plate and four walls (`ObjectSpec.parts`), whose distance is the minimum of the parts' distances (exact
outside the solid; inside it is the depth below the nearest part's surface, which bounds the true depth from
below). A mesh is its bounding box for now (conservative: the box contains the mesh).
"""

from __future__ import annotations

import numpy as np

from tiptop_warp.scene import ObjectSpec


def box_sdf(points: np.ndarray, centre: np.ndarray, half: np.ndarray) -> np.ndarray:
    """Signed distance [m] of points [N, 3] to an axis-aligned box (centre [3], half extents [3]), shape [N]."""
    q = np.abs(np.asarray(points, float) - centre) - half
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=-1)
    return outside + np.minimum(q.max(axis=-1), 0.0)


def cylinder_sdf(points: np.ndarray, radius: float, half_height: float) -> np.ndarray:
    """Signed distance [m] of points [N, 3] to a cylinder centred on the origin, axis along z, shape [N]."""
    p = np.asarray(points, float)
    d = np.stack([np.linalg.norm(p[:, :2], axis=-1) - radius, np.abs(p[:, 2]) - half_height], axis=-1)
    return np.linalg.norm(np.maximum(d, 0.0), axis=-1) + np.minimum(d.max(axis=-1), 0.0)


def object_sdf(obj: ObjectSpec, points: np.ndarray) -> np.ndarray:
    """Signed distance [m] of points [N, 3] in the object frame to `obj`'s solid, shape [N]."""
    p = np.asarray(points, float).reshape(-1, 3)
    if obj.shape == "sphere":
        return np.linalg.norm(p, axis=-1) - obj.size[0]
    if obj.shape == "cylinder":
        return cylinder_sdf(p, obj.size[0], 0.5 * obj.size[1])
    # box, mesh (its bounding box) and tray (the union of its parts): boxes aligned with the object frame
    return np.min([box_sdf(p, part.centre, part.half) for part in obj.parts()], axis=0)
