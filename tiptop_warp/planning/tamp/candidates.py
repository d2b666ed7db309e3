"""Unfiltered grasp candidates of an object's shape, in its frame (grasps.py filters and scores them).

Each candidate is a TCP pose (z the approach, y the closing axis, x = y cross z) and the object's width across
the fingers. Depths: a downward grasp puts the TCP GRASP_DEPTH below a flat top (a sphere: its radius, the
equator, so the widest section is between the pads), less where the palm would touch the top or the
fingertips would come within SUPPORT_MARGIN of the floor under them (the support, or a tray's base plate), and
is dropped when less than MIN_GRIP of finger length is left beside the object. A side grasp puts the TCP
GRASP_DEPTH inside a flat face (a cylinder: its radius, on the axis) at the object's mid-height, raised until
the hand is SUPPORT_MARGIN above the object's bottom, and is dropped when that puts the TCP within MIN_GRIP of
the top.
"""

from __future__ import annotations

import typing

import numpy as np

from tiptop_warp.scene import ObjectSpec
from tiptop_warp.scene.specs import TRAY_WALL

GRASP_DEPTH = 0.02  # [m] TCP (between the pads' middles) below the surface the fingers pass
SUPPORT_MARGIN = 0.005  # [m] fingertips / hand above the floor under them
MIN_GRIP = 0.008  # [m] least finger length beside the object
MIN_OFFSET = 0.005  # [m] offsets along a free axis closer to the middle than this are not added
CYLINDER_TOP_YAWS, CYLINDER_SIDE_DIRECTIONS, SPHERE_YAWS = 12, 8, 8
DOWN = np.array([0.0, 0.0, -1.0])


class Candidates(typing.NamedTuple):
    """object_from_tcp [N, 4, 4]; width [m] [N]; kind per candidate ("top", "side", "rim")."""

    object_from_tcp: np.ndarray
    width: np.ndarray
    kind: tuple[str, ...]


def tcp_pose(approach: np.ndarray, closing: np.ndarray, position: np.ndarray) -> np.ndarray:
    """TCP pose [4, 4] with +z along `approach`, +y along `closing` (unit, orthogonal) at `position` [m]."""
    T = np.eye(4)
    T[:3, :3] = np.column_stack([np.cross(closing, approach), closing, approach])
    T[:3, 3] = position
    return T


def generate(obj: ObjectSpec, gripper, *, clearance: float) -> Candidates:
    """Every candidate of `obj` for `gripper` (a grasps.GripperModel); `clearance` [m] keeps the palm off."""
    lo, hi = obj.local_bounds()
    out: list[tuple[np.ndarray, float, str]] = []
    if obj.shape in ("box", "mesh"):
        out += _box_top(gripper, lo, hi, clearance) + _box_side(gripper, lo, hi, clearance)
    elif obj.shape == "cylinder":
        out += _round_top(gripper, obj.size[0], lo, hi, CYLINDER_TOP_YAWS, clearance, GRASP_DEPTH)
        out += _cylinder_side(gripper, obj.size[0], lo, hi, clearance)
    elif obj.shape == "sphere":
        out += _sphere_top(gripper, obj.size[0], lo, hi, clearance)
    elif obj.shape == "tray":
        out += _tray_rim(gripper, lo, hi, clearance)
    if not out:
        return Candidates(np.zeros((0, 4, 4)), np.zeros(0), ())
    return Candidates(np.stack([o[0] for o in out]), np.array([o[1] for o in out]), tuple(o[2] for o in out))


def down_depth(gripper, top: float, floor: float, clearance: float, target: float = GRASP_DEPTH) -> float | None:
    """Depth [m] of the TCP below `top` for a downward grasp over `floor` (`target` where there is room), None
    when too little finger is left beside the object."""
    d = min(target, gripper.palm_depth - 2.0 * clearance, top - floor - gripper.tip - SUPPORT_MARGIN)
    return d if d + gripper.tip >= MIN_GRIP else None


def side_height(gripper, R: np.ndarray, lo_z: float, hi_z: float) -> float | None:
    """TCP height [m] of a side grasp with rotation R (object_from_tcp), None when it is too near the top."""
    low = np.min(gripper.centres @ R[2] - gripper.radii)  # lowest gripper point below the TCP
    z = max(0.5 * (lo_z + hi_z), lo_z + SUPPORT_MARGIN - low)
    return z if z <= hi_z - MIN_GRIP else None


def offsets(half: float, gripper) -> list[float]:
    """Offsets [m] along a free axis of half-length `half`: the middle, and halfway to where a finger would
    overhang the end."""
    u = 0.5 * (half - gripper.pad_half_width)
    return [0.0, u, -u] if u >= MIN_OFFSET else [0.0]


def _axis(k: int) -> np.ndarray:
    return np.eye(3)[k]


def _box_top(gripper, lo, hi, clearance) -> list:
    c, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    d = down_depth(gripper, hi[2], lo[2], clearance)
    if d is None:
        return []
    out = []
    for k in (0, 1):  # closing across axis k, offsets along the other one
        j = 1 - k
        for sign in (1.0, -1.0):
            for u in offsets(half[j], gripper):
                p = c + u * _axis(j)
                p[2] = hi[2] - d
                out.append((tcp_pose(DOWN, sign * _axis(k), p), 2.0 * half[k], "top"))
    return out


def _box_side(gripper, lo, hi, clearance) -> list:
    c, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    out = []
    for k in (0, 1):  # entering through the faces normal to axis k, closing across the other one
        j = 1 - k
        d = min(GRASP_DEPTH, gripper.palm_depth - 2.0 * clearance, 2.0 * half[k])
        for face in (1.0, -1.0):
            for sign in (1.0, -1.0):
                T = tcp_pose(-face * _axis(k), sign * _axis(j), c + face * (half[k] - d) * _axis(k))
                z = side_height(gripper, T[:3, :3], lo[2], hi[2])
                if z is not None:
                    T[2, 3] = z
                    out.append((T, 2.0 * half[j], "side"))
    return out


def _round_top(gripper, radius, lo, hi, n_yaws, clearance, target) -> list:
    d = down_depth(gripper, hi[2], lo[2], clearance, target)
    if d is None:
        return []
    out = []
    for yaw in 2.0 * np.pi * np.arange(n_yaws) / n_yaws:
        closing = np.array([np.cos(yaw), np.sin(yaw), 0.0])
        out.append((tcp_pose(DOWN, closing, [0.0, 0.0, hi[2] - d]), 2.0 * radius, "top"))
    return out


def _sphere_top(gripper, radius, lo, hi, clearance) -> list:
    """Down to the equator where there is room; none when the equator stays past the fingertips."""
    out = _round_top(gripper, radius, lo, hi, SPHERE_YAWS, clearance, radius)
    return [o for o in out if o[0][2, 3] - gripper.tip <= 0.0]


def _cylinder_side(gripper, radius, lo, hi, clearance) -> list:
    d = min(radius, gripper.palm_depth - 2.0 * clearance)  # the axis between the pads where there is room
    if radius - d > gripper.tip:
        return []
    out = []
    for phi in 2.0 * np.pi * np.arange(CYLINDER_SIDE_DIRECTIONS) / CYLINDER_SIDE_DIRECTIONS:
        outward = np.array([np.cos(phi), np.sin(phi), 0.0])
        for sign in (1.0, -1.0):
            T = tcp_pose(-outward, sign * np.array([-outward[1], outward[0], 0.0]), (radius - d) * outward)
            z = side_height(gripper, T[:3, :3], lo[2], hi[2])
            if z is not None:
                T[2, 3] = z
                out.append((T, 2.0 * radius, "side"))
    return out


def _tray_rim(gripper, lo, hi, clearance) -> list:
    """Down onto each wall, closing across its thickness; the inner fingertip stays over the base plate."""
    c, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    d = down_depth(gripper, hi[2], lo[2] + TRAY_WALL, clearance)
    if d is None:
        return []
    out = []
    for k in (0, 1):  # the walls normal to axis k, running along the other one
        j = 1 - k
        for face in (1.0, -1.0):
            for sign in (1.0, -1.0):
                for u in offsets(half[j] - TRAY_WALL, gripper):
                    p = c + face * (half[k] - 0.5 * TRAY_WALL) * _axis(k) + u * _axis(j)
                    p[2] = hi[2] - d
                    out.append((tcp_pose(DOWN, sign * _axis(k), p), TRAY_WALL, "rim"))
    return out
