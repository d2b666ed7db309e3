"""Grasp candidates per object from its geometry, filtered by gripper-vs-object overlap and scored.

The particle planner samples a grasp index per Pick from a `GraspSet` and optimizes arm configurations to
reach world_from_object @ object_from_tcp[g]. Frames: the TCP (`panda_hand_tcp`, 0.1034 m below the hand,
between the fingertips) has +z the approach direction (out of the palm towards the object) and +y the
fingers' closing axis. Grasps are written in the object frame (centred on its bounding box); "top" and
"bottom" are along the object's +z, the world's up for an object standing upright as the planner places
objects. Candidates (`candidates.py`):

- box: top-down grasps closing across either horizontal axis (both finger orientations) at three offsets
  along the other axis, and side grasps through each vertical face closing across the other horizontal axis;
- cylinder: top-down grasps at 12 yaws and side grasps from 8 directions around the axis (both flips);
- sphere: top-down grasps at 8 yaws; tray: rim grasps, approaching down onto each wall (middle and two
  offsets along it), closing across the wall thickness;
- mesh: the box candidates of its bounding box, filtered against that box (to be replaced by grasps on the
  mesh surface).

A candidate is dropped when the object is wider across the fingers than the opening minus 2 * clearance, when
a gripper sphere (hand, fingers open at `GripperModel.max_opening`) penetrates the object's solid
(`solids.object_sdf`) by more than `clearance`, or when one reaches below the object's bottom + clearance
(it would hit the support). The fingers' sides facing the object may be beside it at any distance.

Score in (0, 1], the product of three factors, sorted best first (ties keep generation order):
  kind: top 1.0, rim 0.9, side 0.6 (an approach from above keeps the hand clear of neighbours on the table
      and of the table itself; a side grasp sweeps the wide hand past both);
  centre: exp(-0.5 (r / 0.05 m)^2), r the horizontal distance from the TCP to the bounding-box centre (near
      the centre of mass, gravity's torque about the pads' contact is small);
  width: 0.5 + 0.5 (1 - width / max_opening) (room for the open fingers to pass the object).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import InputError, TiptopError, short
from tiptop_warp.planning.tamp import candidates
from tiptop_warp.planning.tamp.grasp_contacts import pad_contacts
from tiptop_warp.planning.tamp.solids import object_sdf
from tiptop_warp.robot.gripper import GripperModel
from tiptop_warp.scene import ObjectSpec

KIND_FACTOR = {"top": 1.0, "rim": 0.9, "side": 0.6}
CENTRE_SCALE = 0.05  # [m] horizontal TCP offset from the centre at which the centre factor is exp(-1/2)


@dataclasses.dataclass(frozen=True)
class GraspCandidates:
    """Grasps proposed from outside the planner (perception's antipodal grasps), in the object frame: poses
    object_from_tcp [G, 4, 4], widths across the fingers [m] [G], scores in (0, 1] [G], kinds [G]. The planner
    filters them against its own model of the object (`filter_candidates`) and keeps their scores."""

    object_from_tcp: np.ndarray
    width: np.ndarray
    score: np.ndarray
    kind: tuple[str, ...]


class GraspError(TiptopError, ValueError):
    """No grasp candidate of an object survives the filters; the message says why."""


@dataclasses.dataclass(frozen=True)
class GraspSet:
    """The grasp candidates of one object, best first.

    Attributes:
        obj: the object's name; object_from_tcp: TCP pose in the object frame at each grasp, shape [G, 4, 4];
        score: in (0, 1], higher is better, non-increasing, shape [G]; width: the object's extent across the
        fingers [m], shape [G]; kind: per grasp "top", "side" or "rim".
    """

    obj: str
    object_from_tcp: np.ndarray
    score: np.ndarray
    width: np.ndarray
    kind: tuple[str, ...]

    def __post_init__(self):
        T, n = np.asarray(self.object_from_tcp), len(self.kind)
        if T.shape != (n, 4, 4) or np.shape(self.score) != (n,) or np.shape(self.width) != (n,):
            raise InputError(f"grasp set of {self.obj!r}: poses [G, 4, 4], scores, widths and kinds must agree on G, "
                             f"got {T.shape}, {np.shape(self.score)}, {np.shape(self.width)}, {n}")
        if not set(self.kind) <= set(KIND_FACTOR):
            raise InputError(f"grasp set of {self.obj!r}: kinds are {', '.join(KIND_FACTOR)}, got {short(self.kind)}")

    def __len__(self) -> int:
        return len(self.score)


def grasp_candidates(obj: ObjectSpec, gripper: GripperModel, *, clearance: float = 0.002,
                     max_grasps: int = 64) -> GraspSet:
    """The filtered, scored grasp candidates of `obj` (see the module docstring), best first.

    Args:
        obj: the object; gripper: the gripper's spheres (`GripperModel.from_robot`).
        clearance: how far a gripper sphere may penetrate the object, and the margin each side between the
            object and the open fingers [m]; max_grasps: keep at most this many of the best.

    Returns:
        GraspSet of at most `max_grasps` grasps.

    Raises:
        GraspError: no candidate survives (the object is too wide, too low or nowhere clear of the gripper).
        InputError: a bad argument.
    """
    _check_arguments(obj, gripper, clearance, max_grasps)
    cand = candidates.generate(obj, gripper, clearance=clearance)
    if not cand.kind:
        lo, hi = obj.local_bounds()
        raise GraspError(f"object {obj.name!r} is too low ({short(float(hi[2] - lo[2]))} m) for the fingers "
                         "to grip it above its support")
    fits = cand.width <= gripper.max_opening - 2.0 * clearance
    depth = penetration(obj, gripper, cand.object_from_tcp)
    above = lowest_point(gripper, cand.object_from_tcp) >= obj.local_bounds()[0][2] + clearance
    keep = fits & (depth <= clearance) & above
    if not keep.any():
        raise GraspError(_no_grasp_message(obj, gripper, clearance, cand.width, fits, depth, above))
    idx = np.flatnonzero(keep)
    score = grasp_scores(cand.object_from_tcp[idx], cand.width[idx], [cand.kind[i] for i in idx],
                         centre=0.5 * np.sum(obj.local_bounds(), axis=0), max_opening=gripper.max_opening)
    rank = np.argsort(-score, kind="stable")[:max_grasps]
    order = idx[rank]
    return GraspSet(obj=obj.name, object_from_tcp=_frozen(cand.object_from_tcp[order]), score=_frozen(score[rank]),
                    width=_frozen(cand.width[order]), kind=tuple(cand.kind[i] for i in order))


def filter_candidates(obj: ObjectSpec, gripper: GripperModel, given: GraspCandidates, *, clearance: float = 0.002,
                      max_grasps: int = 64) -> GraspSet:
    """`given` grasps of `obj` that pass grasp_candidates' filters against the planner's model of it (fit the
    opening, no gripper sphere deeper than `clearance` into its solid, none below its bottom), best score first.

    Raises:
        GraspError: none passes; InputError: a bad argument.
    """
    _check_arguments(obj, gripper, clearance, max_grasps)
    T = np.asarray(given.object_from_tcp, float).reshape(-1, 4, 4)
    width, score = np.asarray(given.width, float).ravel(), np.asarray(given.score, float).ravel()
    if not (len(T) == len(width) == len(score) == len(given.kind)) or not set(given.kind) <= set(KIND_FACTOR):
        raise InputError(f"grasp candidates of {obj.name!r}: poses, widths, scores and kinds must agree in number, "
                         f"kinds among {', '.join(KIND_FACTOR)}")
    if not len(T):
        raise GraspError(f"object {obj.name!r}: no grasp candidates were given")
    fits = width <= gripper.max_opening - 2.0 * clearance
    depth = penetration(obj, gripper, T)
    above = lowest_point(gripper, T) >= obj.local_bounds()[0][2] + clearance
    keep = np.flatnonzero(fits & (depth <= clearance) & above)
    if not len(keep):
        raise GraspError(_no_grasp_message(obj, gripper, clearance, width, fits, depth, above))
    contacts = pad_contacts(obj, gripper, T[keep])
    score = score.copy()
    score[keep] *= contacts.centring(gripper)
    keep = keep[contacts.holds(gripper)]
    if not len(keep):
        raise GraspError(f"object {obj.name!r}: no given grasp touches it inside the friction cones with the "
                         "middle of its pads")
    order = keep[np.argsort(-score[keep], kind="stable")[:max_grasps]]
    return GraspSet(obj=obj.name, object_from_tcp=_frozen(T[order]), score=_frozen(np.maximum(score[order], 1e-12)),
                    width=_frozen(width[order]), kind=tuple(given.kind[i] for i in order))


def merged_candidates(obj: ObjectSpec, gripper: GripperModel, given: GraspCandidates | None, *,
                      max_grasps: int = 64) -> GraspSet:
    """The given grasps that pass `filter_candidates` together with the shape-derived `grasp_candidates` of a
    box, cylinder or sphere, best score first; either alone when the other has none (a mesh or tray keeps its
    given grasps alone when any survive). Perception's pairs can all sit on one side of a can (tilted
    approaches pushed along their axis) and the few that hold may not reach the goal; the fitted primitive's
    own candidates are centred on it by construction.

    Raises:
        GraspError: neither set has a grasp.
    """
    sets = []
    if given is not None:
        try:
            sets.append(filter_candidates(obj, gripper, given, max_grasps=max_grasps))
        except GraspError:
            pass
    if not sets or obj.shape in ("box", "cylinder", "sphere"):
        try:
            sets.append(grasp_candidates(obj, gripper, max_grasps=max_grasps))
        except GraspError:
            if not sets:
                raise
    if len(sets) == 1:
        return sets[0]
    T = np.concatenate([g.object_from_tcp for g in sets])
    score, width = np.concatenate([g.score for g in sets]), np.concatenate([g.width for g in sets])
    kind = sets[0].kind + sets[1].kind
    order = np.argsort(-score, kind="stable")[:max_grasps]
    return GraspSet(obj=obj.name, object_from_tcp=_frozen(T[order]), score=_frozen(score[order]),
                    width=_frozen(width[order]), kind=tuple(kind[i] for i in order))


def penetration(obj: ObjectSpec, gripper: GripperModel, object_from_tcp: np.ndarray) -> np.ndarray:
    """Per grasp, the deepest a gripper sphere sinks into the object's solid [m] (<= 0: none), shape [G].

    Args:
        obj: the object; gripper: its spheres; object_from_tcp: grasp poses, shape [G, 4, 4].
    """
    c = _sphere_centres(gripper, object_from_tcp)
    return (gripper.radii - object_sdf(obj, c.reshape(-1, 3)).reshape(c.shape[:2])).max(axis=1)


def lowest_point(gripper: GripperModel, object_from_tcp: np.ndarray) -> np.ndarray:
    """Per grasp, the lowest z of the gripper's spheres in the object frame [m], shape [G]."""
    return (_sphere_centres(gripper, object_from_tcp)[..., 2] - gripper.radii).min(axis=1)


def _sphere_centres(gripper: GripperModel, object_from_tcp: np.ndarray) -> np.ndarray:
    T = np.asarray(object_from_tcp, float).reshape(-1, 4, 4)
    return np.einsum("gij,sj->gsi", T[:, :3, :3], gripper.centres) + T[:, None, :3, 3]


def grasp_scores(object_from_tcp: np.ndarray, width: np.ndarray, kind, *, centre: np.ndarray,
                 max_opening: float) -> np.ndarray:
    """Scores in (0, 1] of grasps (poses [G, 4, 4], widths [m] [G], kinds), the module docstring's formula.

    Args:
        centre: the bounding-box centre in the object frame [m], shape [3]; max_opening: [m].
    """
    r = np.linalg.norm(np.asarray(object_from_tcp)[:, :2, 3] - np.asarray(centre)[:2], axis=1)
    kind_factor = np.array([KIND_FACTOR[k] for k in kind])
    width_factor = 0.5 + 0.5 * np.clip(1.0 - np.asarray(width) / max_opening, 0.0, 1.0)
    return np.maximum(kind_factor * np.exp(-0.5 * (r / CENTRE_SCALE) ** 2) * width_factor, 1e-12)


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a, dtype=float)
    a.flags.writeable = False
    return a


def _check_arguments(obj, gripper, clearance, max_grasps) -> None:
    if not isinstance(obj, ObjectSpec):
        raise InputError(f"grasp_candidates needs an ObjectSpec, got {type(obj).__name__}")
    if not isinstance(gripper, GripperModel):
        raise InputError(f"grasp_candidates needs a GripperModel, got {type(gripper).__name__}")
    if isinstance(clearance, bool) or not isinstance(clearance, (int, float)) or not 0.0 <= clearance < 0.02:
        raise InputError(f"clearance must be a number in [0, 0.02) m, got {short(clearance)}")
    if isinstance(max_grasps, bool) or not isinstance(max_grasps, (int, np.integer)) or max_grasps < 1:
        raise InputError(f"max_grasps must be a positive integer, got {short(max_grasps)}")


def _no_grasp_message(obj, gripper, clearance, width, fits, depth, above) -> str:
    if not fits.any():
        return (f"object {obj.name!r} is {100 * width.min():.1f} cm across its narrowest grasp axis; the gripper "
                f"opens {100 * gripper.max_opening:.1f} cm, less {1e3 * clearance:.1f} mm clearance a side")
    if not (fits & above).any():
        return f"object {obj.name!r}: every grasp that fits the opening reaches below its bottom (the support)"
    return (f"object {obj.name!r}: all {int((fits & above).sum())} grasps that fit the opening put the gripper "
            f"{1e3 * depth[fits & above].min():.1f} mm or more into it (allowed: {1e3 * clearance:.1f} mm)")
