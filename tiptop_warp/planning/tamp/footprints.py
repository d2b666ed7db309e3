"""What rests on what, and which objects may be in the way: the geometric facts the task layer reads.

`initial_supports` says what each object rests on in the scene as given; `clear_candidates` picks the
non-goal movable objects that a plan may have to move out of the way first (cuTAMP's "move the can that
blocks the crackers' grasp", an occupant of the placement region). Pure NumPy on `tiptop_warp.scene` specs;
objects are seen through their `ObjectSpec.parts()` boxes (a cylinder or a sphere as its bounding box, which
only makes a neighbour look closer).
"""

from __future__ import annotations

import numpy as np

from tiptop_warp.scene import ObjectSpec, SceneSpec
from tiptop_warp.scene.specs import PLACEMENT_TOLERANCE

TABLE = "table"
# [m] horizontal gap under which a neighbour may block a grasp. The Franka Hand's finger collision spheres
# (robots/franka_panda/spheres.json, radii 12-13 mm about centres up to 18.5 mm off the pad) put finger
# material about 2.5 cm beside the pad it closes with; 5 mm more for the approach.
NEAR = 0.03


def _bottom(obj: ObjectSpec) -> float:
    return float(min(p.corners()[:, 2].min() for p in obj.world_parts()))


def _z_range(obj: ObjectSpec) -> tuple[float, float]:
    z = np.concatenate([p.corners()[:, 2] for p in obj.world_parts()])
    return float(z.min()), float(z.max())


def footprint(obj: ObjectSpec) -> np.ndarray:
    """The object's outline seen from above: the convex hull of its parts' corners [m], shape [V, 2], CCW."""
    return convex_hull_2d(np.concatenate([p.corners()[:, :2] for p in obj.world_parts()]))


def convex_hull_2d(points: np.ndarray) -> np.ndarray:
    """Convex hull of points [N, 2] by Andrew's monotone chain, counter-clockwise, shape [V, 2]."""
    pts = sorted({(round(float(x), 12), round(float(y), 12)) for x, y in points})
    if len(pts) <= 2:
        return np.array(pts, float)

    def half(seq):
        out: list = []
        for p in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(pts) + half(pts[::-1]), float)


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    t = 0.0 if not ab @ ab > 0 else float(np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0))
    return float(np.linalg.norm(p - a - t * ab))


def _separated(P: np.ndarray, Q: np.ndarray) -> bool:
    """Whether an edge normal of P or Q separates the convex polygons strictly (touching is not separated)."""
    for poly in (P, Q):
        for i in range(len(poly)):
            e = poly[(i + 1) % len(poly)] - poly[i]
            n = np.array([e[1], -e[0]])
            if n @ n > 0 and ((P @ n).max() < (Q @ n).min() or (Q @ n).max() < (P @ n).min()):
                return True
    return False


def polygon_gap(P: np.ndarray, Q: np.ndarray) -> float:
    """Distance [m] between convex polygons P [n, 2] and Q [m, 2]; 0 when they touch or overlap."""
    if not _separated(P, Q):
        return 0.0
    return min(_segment_distance(p, B[i], B[(i + 1) % len(B)]) for A, B in ((P, Q), (Q, P)) for p in A
               for i in range(len(B)))


def _rests_on(obj: ObjectSpec, support: ObjectSpec, tolerance: float) -> float | None:
    """Vertical error [m] between obj's bottom and support's top face when obj's bottom centre lies on that face."""
    face = support.support()
    corners = np.concatenate([p.corners() for p in obj.world_parts()])
    centre = 0.5 * (corners[:, :2].min(axis=0) + corners[:, :2].max(axis=0))
    local = np.linalg.solve(support.world_from_object, [centre[0], centre[1], corners[:, 2].min(), 1.0])
    error = abs(local[2] - face.z)
    inside = (np.hypot(local[0], local[1]) <= face.half_xy[0] + PLACEMENT_TOLERANCE if face.round
              else np.all(np.abs(local[:2]) <= face.half_xy + PLACEMENT_TOLERANCE))
    return float(error) if error <= tolerance and inside else None


def initial_supports(scene: SceneSpec, *, tolerance: float = 2e-3) -> dict[str, str]:
    """What each object rests on in the scene as given.

    Args:
        scene: the scene.
        tolerance: largest gap [m] between an object's bottom and a face that still counts as resting on it
            (the scene builder's REST_TOLERANCE).

    Returns:
        object name -> "table", the name of the object whose support face it stands on (the closest face in
        height; ties go to the first declared), or "" for a fixed object that hangs in the air (a shelf board).
    """
    out: dict[str, str] = {}
    for o in scene.objects:
        best, best_error = "", np.inf
        if abs(_bottom(o) - scene.table.top_z) <= tolerance:
            best, best_error = TABLE, abs(_bottom(o) - scene.table.top_z)
        for s in scene.objects:
            error = None if s is o else _rests_on(o, s, tolerance)
            if error is not None and error < best_error:
                best, best_error = s.name, error
        out[o.name] = best
    return out


def support_region(obj: ObjectSpec) -> tuple[np.ndarray, float]:
    """The support face of `obj` in the world: its outline seen from above [m], shape [V, 2] (CCW; a round face as
    the 24-gon around it), and its height [m]. Only meaningful for an upright object (the face's normal is +z)."""
    face = obj.support()
    if face.round:
        t = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
        local = face.half_xy[0] / np.cos(np.pi / 24) * np.stack([np.cos(t), np.sin(t)], axis=1)
    else:
        local = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * face.half_xy
    T = obj.world_from_object
    local3 = np.hstack([local, np.full((len(local), 1), face.z)])
    return convex_hull_2d(local3 @ T[:2, :3].T + T[:2, 3]), float((T @ [0.0, 0.0, face.z, 1.0])[2])


def region_occupants(scene: SceneSpec, support: str, supports: dict[str, str]) -> list[str]:
    """Objects resting on `support`'s top face, or standing on its level with their outline over that face."""
    s = scene.object(support)
    region, face_z = support_region(s)
    return [o.name for o in scene.objects if o is not s and (supports[o.name] == support or (
        abs(_bottom(o) - face_z) <= PLACEMENT_TOLERANCE and polygon_gap(footprint(o), region) == 0.0))]


def grasp_neighbours(scene: SceneSpec, obj: str, *, near: float = NEAR) -> list[str]:
    """Objects whose outline comes within `near` [m] of `obj`'s and whose height range overlaps its own."""
    o = scene.object(obj)
    lo, hi = _z_range(o)
    poly = footprint(o)
    out = []
    for c in scene.objects:
        if c is not o:
            clo, chi = _z_range(c)
            if clo < hi and chi > lo and polygon_gap(footprint(c), poly) <= near:
                out.append(c.name)
    return out


def clear_candidates(scene: SceneSpec, goal_support: dict[str, str], supports: dict[str, str], *,
                     near: float = NEAR) -> dict[str, frozenset[str]]:
    """Non-goal movable objects a skeleton may move to the table first, each with the goal objects whose moves
    it may be in the way of, in scene order.

    Those near a goal object (`grasp_neighbours`), the occupants of a goal support's face (`region_occupants`;
    the table is no region; in the way of every object that goes there), anything resting on a goal object,
    and, so that these can be picked, anything resting on a candidate (in the way of what that one is).
    """
    reasons: dict[str, set[str]] = {}
    for obj, support in goal_support.items():
        blockers = grasp_neighbours(scene, obj, near=near) + [n for n, s in supports.items() if s == obj]
        if support != TABLE:
            blockers += region_occupants(scene, support, supports)
        for n in blockers:
            reasons.setdefault(n, set()).add(obj)
    grew = True
    while grew:
        grew = False
        for n, s in supports.items():
            if s in reasons and not reasons[s] <= reasons.get(n, set()):
                reasons.setdefault(n, set()).update(reasons[s])
                grew = True
    movable = {o.name for o in scene.objects if not o.static}
    return {n: frozenset(reasons[n]) for n in scene.names if n in reasons and n in movable and n not in goal_support}
