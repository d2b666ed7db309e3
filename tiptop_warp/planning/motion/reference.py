"""Plain NumPy (float64) clearance of a robot in a PlanningWorld: the independent twin of the fused kernel,
used to explain collisions in error messages and to validate trajectories in tests.

Sphere centres come from `robot.spheres` (the FK and sphere kernels of kernels/kinematics.py); every signed
distance is computed here in closed form, per obstacle, so the worst contact can be named.
"""

from __future__ import annotations

import numpy as np

from tiptop_warp.planning.world import Box, Cylinder, PlanningWorld, Sphere, SphereSet


def _sdf(obstacle, p: np.ndarray) -> np.ndarray:
    """Signed distance [m] of points p [..., 3] to one obstacle (negative inside)."""
    if isinstance(obstacle, Sphere):
        return np.linalg.norm(p - obstacle.centre, axis=-1) - obstacle.radius
    if isinstance(obstacle, SphereSet):
        return (np.linalg.norm(p[..., None, :] - obstacle.centres, axis=-1) - obstacle.radii).min(-1)
    T = obstacle.pose
    local = (p - T[:3, 3]) @ T[:3, :3]
    if isinstance(obstacle, Box):
        q = np.abs(local) - 0.5 * obstacle.size
        return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(-1), 0.0)
    if isinstance(obstacle, Cylinder):
        radial = np.linalg.norm(local[..., :2], axis=-1) - obstacle.radius
        axial = np.abs(local[..., 2]) - 0.5 * obstacle.height
        return np.hypot(np.maximum(radial, 0.0), np.maximum(axial, 0.0)) + np.minimum(np.maximum(radial, axial), 0.0)
    raise TypeError(f"unknown obstacle type {type(obstacle).__name__}")


def contacts(robot, world: PlanningWorld, q, *, rigid_with_tcp: set[int] | None = None,
             attached_vs_robot: bool = True) -> dict[str, np.ndarray]:
    """Clearance [m] per contact kind, each shape [N]: one entry per obstacle name ("world:NAME"), "self", and
    for a held object "held:NAME" (vs each obstacle) and "held:robot" (vs links not rigid with the TCP)."""
    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    sph = robot.spheres(q, check_limits=False)
    c, r = sph[..., :3], sph[0, :, 3]
    out = {}
    for o in world.obstacles:
        out[f"world:{o.name}"] = (_sdf(o, c) - r).min(-1)
    if len(robot.self_collision_pairs):
        i, j = robot.self_collision_pairs.T
        out["self"] = np.concatenate([(np.linalg.norm(x[:, i] - x[:, j], axis=-1) - r[i] - r[j]).min(-1)
                                      for x in np.array_split(c, max(1, len(c) // 128))])
    att = world.attached
    if att is not None:
        T = robot.tcp_pose(q, check_limits=False)
        ac = np.einsum("nij,aj->nai", T[:, :3, :3], att.centres) + T[:, None, :3, 3]
        for o in world.obstacles:
            out[f"held:{o.name}"] = (_sdf(o, ac) - att.radii).min(-1)
        if attached_vs_robot:
            rigid = rigid_with_tcp if rigid_with_tcp is not None else set()
            keep = np.array([l not in rigid for l in robot.sphere_link_index])
            if keep.any():
                d = np.linalg.norm(ac[:, :, None] - c[:, None, keep], axis=-1) - att.radii[:, None] - r[keep][None, None]
                out["held:robot"] = d.min(axis=(1, 2))
    return out


def reference_clearance(robot, world: PlanningWorld, q, **kwargs) -> np.ndarray:
    """Minimum clearance [m] over all contacts, shape [N] (1e6 when there is nothing to collide with)."""
    parts = contacts(robot, world, q, **kwargs)
    n = len(np.atleast_2d(q))
    return np.min(np.stack(list(parts.values())), axis=0) if parts else np.full(n, 1e6)


def explain(robot, world: PlanningWorld, q, margin: float = 0.0, **kwargs) -> str:
    """Words for what one configuration q [dof] collides with, worst first (e.g. "world:table by 12.3 mm")."""
    parts = {k: float(v[0]) for k, v in contacts(robot, world, q, **kwargs).items()}
    bad = sorted((v, k) for k, v in parts.items() if v <= margin)
    if not bad:
        return "nothing"
    return ", ".join(f"{k} by {1000 * (margin - v):.1f} mm" for v, k in bad[:3])
