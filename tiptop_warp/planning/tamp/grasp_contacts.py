"""Where closing fingers first touch an object's solid, and whether those contacts can hold it.

For a grasp (the TCP pose in the object frame; TCP +y the closing axis, +z the approach) each pad is a plane
normal to y sweeping the pad window: |x| <= pad_half_width, -palm_depth <= z <= tip (GripperModel). Closing,
the -y pad moves along +y and the +y pad along -y until they meet the solid. Along a grid of lines parallel
to y through the window, the solid's first point from each side is found by sampling its signed distance
(`solids.object_sdf`) every `step`; a pad touches where that point is farthest out over the lines (for a
convex solid, the support point of the window's slab). The lines whose first point lies within `patch` of
that extreme form the contact patch; the patch's normal is the mean outward normal (the SDF gradient) there.

A grasp holds by friction when each patch normal lies in the friction cone about the closing axis
(n . (-+y) >= cos(atan(mu)), the antipodal condition of Nguyen 1988) and when the patches sit near the middle
of the pads (|x| of the patch centroid <= `centred` x pad_half_width): a pad touching with its corner only
(the TCP beside a can's axis, the approach tilted) presses a point far from the object's centre line and
rolls the object out of the grip as it closes or lifts.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.planning.tamp.solids import object_sdf
from tiptop_warp.robot.gripper import GripperModel
from tiptop_warp.scene import ObjectSpec

MU = 0.3  # friction coefficient of the cones (perception.grasps.GraspConfig.mu: narrower than the simulated 1.0)
CENTRED = 0.5  # a patch centroid at most this share of the pad half-width from the pad's middle (along x)
CENTRING_SCALE = 0.25  # share of the pad half-width at which the centring factor is exp(-1/2)


@dataclasses.dataclass(frozen=True)
class Contacts:
    """Per grasp [G]: width [m] between the two first contacts (0: a pad meets nothing), quality = the smaller of
    the two patch normals' cosines with their pad's pressing direction, offset [m] = the larger |x| of the two
    patch centroids in the TCP frame."""

    width: np.ndarray
    quality: np.ndarray
    offset: np.ndarray

    def holds(self, gripper: GripperModel, mu: float = MU, centred: float = CENTRED) -> np.ndarray:
        """Whether each grasp's contacts are inside the friction cones and near the pads' middles, [G] bool."""
        cone = np.cos(np.arctan(mu))
        return (self.width > 0) & (self.quality >= cone) & (self.offset <= centred * gripper.pad_half_width)

    def centring(self, gripper: GripperModel, scale: float = CENTRING_SCALE) -> np.ndarray:
        """Score factor in [0, 1] per grasp, exp(-0.5 (offset / (scale x pad_half_width))^2): a cylinder pinched
        near a pad's edge is pushed out sideways by the edge's slanted contact normal as the grip tightens."""
        return np.exp(-0.5 * (np.minimum(self.offset, 1.0) / (scale * gripper.pad_half_width)) ** 2)


def _window(gripper: GripperModel, nx: int, nz: int, step: float):
    xs = np.linspace(-gripper.pad_half_width, gripper.pad_half_width, nx)
    zs = np.linspace(-gripper.palm_depth, gripper.tip, nz)
    half = 0.5 * gripper.max_opening
    ys = np.arange(-half, half + 0.5 * step, step)
    X, Z = np.meshgrid(xs, zs, indexing="ij")
    return X.ravel(), Z.ravel(), ys


def _normals(obj: ObjectSpec, p: np.ndarray, eps: float = 1e-4) -> np.ndarray:
    """Unit outward normals [N, 3] of the solid at points p [N, 3] (central differences of its SDF)."""
    g = np.stack([object_sdf(obj, p + eps * e) - object_sdf(obj, p - eps * e) for e in np.eye(3)], axis=-1)
    return g / np.maximum(np.linalg.norm(g, axis=-1, keepdims=True), 1e-12)


def pad_contacts(obj: ObjectSpec, gripper: GripperModel, object_from_tcp: np.ndarray, *, nx: int = 9, nz: int = 12,
                 step: float = 5e-4, patch: float = 1e-3) -> Contacts:
    """The first contacts of both pads of each grasp (module docstring).

    Args:
        obj: the object (its solid in its frame); gripper: the pad window and opening.
        object_from_tcp: grasp poses [G, 4, 4]; nx, nz: lines across / along the pad; step: sampling along the
            lines [m]; patch: how far behind the extreme a line's contact still counts as the patch [m].
    """
    T = np.asarray(object_from_tcp, float).reshape(-1, 4, 4)
    X, Z, ys = _window(gripper, nx, nz, step)
    L, S = len(X), len(ys)
    local = np.stack(np.broadcast_arrays(X[:, None], ys[None, :], Z[:, None]), axis=-1)  # [L, S, 3] TCP frame
    width, quality, offset = np.zeros(len(T)), np.full(len(T), -1.0), np.full(len(T), np.inf)
    for g, Tg in enumerate(T):
        p = local @ Tg[:3, :3].T + Tg[:3, 3]
        inside = (object_sdf(obj, p.reshape(-1, 3)) < 0.0).reshape(L, S)
        hit = inside.any(axis=1)
        if not hit.any():
            continue
        lo = np.where(hit, ys[np.argmax(inside, axis=1)], np.inf)            # first inside from -y
        hi = np.where(hit, ys[S - 1 - np.argmax(inside[:, ::-1], axis=1)], -np.inf)  # first inside from +y
        q, off = [], []
        for first, sign, extreme in ((lo, -1.0, lo.min()), (hi, 1.0, hi.max())):
            on = hit & (np.abs(first - extreme) <= patch)
            pts = np.column_stack([X[on], first[on], Z[on]]) @ Tg[:3, :3].T + Tg[:3, 3]
            n = _normals(obj, pts).mean(axis=0)
            q.append(float(sign * (n @ Tg[:3, 1]) / max(np.linalg.norm(n), 1e-12)))
            off.append(abs(float(X[on].mean())))
        width[g], quality[g], offset[g] = hi.max() - lo.min(), min(q), max(off)
    return Contacts(width, quality, offset)
