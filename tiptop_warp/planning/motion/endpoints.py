"""Endpoints of a motion query: shape and limit checks, and the small repair of an endpoint that perception
noise left slightly in collision (a local search for the nearest free configuration, one kernel pass per
search radius), or a named Start/GoalInCollisionError naming what it touches."""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import GoalInCollisionError, InputError, JointLimitError, StartInCollisionError
from tiptop_warp.planning.motion import reference
from tiptop_warp.planning.motion.checker import CollisionChecker

REPAIR_THRESHOLD = 0.01  # [m] endpoints penetrating less than this are moved out of collision
REPAIR_RADII = (0.002, 0.005, 0.01, 0.02, 0.04, 0.08)  # [rad] local-search radii, tried in order
REPAIR_SAMPLES = 128  # perturbations per radius (one kernel pass)


@dataclasses.dataclass(frozen=True)
class Repair:
    """An endpoint that was slightly in collision and was moved out.

    Attributes:
        which: "start" or "goal"; q_requested / q_repaired [rad], shape [dof].
        penetration: how far the requested configuration was inside (margin - clearance) [m].
        clearance: clearance of the repaired configuration [m]; detail: what the requested one touched.
    """

    which: str
    q_requested: np.ndarray
    q_repaired: np.ndarray
    penetration: float
    clearance: float
    detail: str


def endpoint_configuration(robot, q, which: str) -> np.ndarray:
    """q [rad] as float64 of shape [dof], clipped onto the limits; InputError (wrong shape, NaN) or
    JointLimitError (outside the limits by more than 1e-6 rad) naming `which` ("start" / "goal")."""
    q = np.asarray(q, dtype=np.float64)
    if q.shape != (robot.dof,) or not np.isfinite(q).all():
        raise InputError(f"{which} configuration must be {robot.dof} finite numbers, got shape {q.shape}")
    lim = robot.joint_limits
    out = (q < lim.lower - 1e-6) | (q > lim.upper + 1e-6)
    if out.any():
        j = int(np.flatnonzero(out)[0])
        raise JointLimitError(f"{which} configuration is outside the joint limits: {robot.joint_names[j]} = "
                              f"{q[j]:.4f} rad not in [{lim.lower[j]:.4f}, {lim.upper[j]:.4f}]")
    return np.clip(q, lim.lower, lim.upper)


def ensure_collision_free(robot, world, checker: CollisionChecker, q: np.ndarray, clearance: float, which: str,
                  threshold: float, spare: float,
                  rng: np.random.Generator) -> tuple[np.ndarray, Repair | None, float]:
    """(q, None, clearance) when q's clearance [m] is > margin; else the nearest of random perturbations (growing
    radii, one kernel pass each) with clearance > margin + spare [m] when the penetration is below `threshold`,
    with its Repair and clearance; else Start/GoalInCollisionError naming what q touches."""
    clearance = float(clearance)
    if clearance > checker.margin:
        return q, None, clearance
    penetration = checker.margin - clearance
    detail = reference.explain(robot, world, q, checker.margin, rigid_with_tcp=checker.rigid_with_tcp)
    error = StartInCollisionError if which == "start" else GoalInCollisionError
    if penetration > threshold:
        raise error(f"{which} configuration is in collision by {1000 * penetration:.1f} mm ({detail}); only "
                    f"penetrations below {1000 * threshold:.1f} mm are repaired")
    lim = robot.joint_limits
    for radius in REPAIR_RADII:
        cand = np.clip(q + rng.uniform(-radius, radius, (REPAIR_SAMPLES, robot.dof)), lim.lower, lim.upper)
        c = checker.clearance(cand)
        ok = c > checker.margin + max(spare, 1e-4)
        if ok.any():
            best = np.flatnonzero(ok)[np.argmin(np.linalg.norm(cand[ok] - q, axis=1))]
            # the short escape segment itself is not validated: it starts in collision by construction
            return cand[best], Repair(which, q.copy(), cand[best], penetration, float(c[best]), detail), float(c[best])
    raise error(f"{which} configuration is in collision by {1000 * penetration:.1f} mm ({detail}) and no "
                f"configuration within {REPAIR_RADII[-1]} rad of it is free")
