"""Sphere collision kernels: signed distances, smooth penetration cost, and their launch wrappers.

Robots and held objects are approximated by spheres; the world by oriented boxes, planes, spheres,
capsules and oriented cylinders. Every kernel writes a per-configuration cost (differentiable through `wp.Tape` with respect to
the sphere centres) and a per-configuration minimum clearance (not differentiated). Lengths are in metres.
All signed distances are negative inside the primitive; a sphere (c, r) has clearance ``sdf(c) - r``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import partial

import numpy as np
import warp as wp

CLEARANCE_INIT = 1.0e6
"""Value [m] the minimum-clearance outputs start from; it stays there when nothing was tested."""
_CLEARANCE_INIT = wp.constant(CLEARANCE_INIT)


@wp.func
def sdf_box_local(local: wp.vec3, half_extents: wp.vec3):
    """Signed distance [m] from `local` [m], in a box's frame, to the box of `half_extents` [m] about its origin."""
    d = wp.abs(local) - half_extents
    return wp.length(wp.max(d, wp.vec3(0.0))) + wp.min(wp.max(d), 0.0)


@wp.func
def sdf_box(p: wp.vec3, world_from_box: wp.transform, half_extents: wp.vec3):
    """Signed distance [m] from point `p` [m] to an oriented box with `half_extents` [m]."""
    # p - t rotated back: one quaternion rotation (transform_inverse then transform_point take two)
    rot = wp.transform_get_rotation(world_from_box)
    return sdf_box_local(wp.quat_rotate_inv(rot, p - wp.transform_get_translation(world_from_box)), half_extents)


@wp.func
def sdf_plane(p: wp.vec3, normal: wp.vec3, offset: float):
    """Signed distance [m] from `p` to the plane dot(normal, x) = offset; the unit `normal` points outside."""
    return wp.dot(normal, p) - offset


@wp.func
def sdf_sphere(p: wp.vec3, centre: wp.vec3, radius: float):
    """Signed distance [m] from `p` to a sphere."""
    return wp.length(p - centre) - radius


@wp.func
def from_segment(p: wp.vec3, a: wp.vec3, b: wp.vec3):
    """p minus its closest point on the segment a-b [m] (a capsule's distance and normal come from it)."""
    ab = b - a
    ab_sq = wp.dot(ab, ab)
    t = float(0.0)
    if ab_sq > 0.0:
        t = wp.clamp(wp.dot(p - a, ab) / ab_sq, 0.0, 1.0)
    return p - (a + t * ab)


@wp.func
def sdf_capsule(p: wp.vec3, a: wp.vec3, b: wp.vec3, radius: float):
    """Signed distance [m] from `p` to the capsule swept by a sphere of `radius` along segment a-b."""
    return wp.length(from_segment(p, a, b)) - radius


@wp.func
def sdf_cylinder(p: wp.vec3, world_from_cylinder: wp.transform, radius: float, half_height: float):
    """Signed distance [m] from `p` to a solid cylinder along its local z axis, centred on its frame origin."""
    rot = wp.transform_get_rotation(world_from_cylinder)
    local = wp.quat_rotate_inv(rot, p - wp.transform_get_translation(world_from_cylinder))
    radial = wp.sqrt(local[0] * local[0] + local[1] * local[1]) - radius
    axial = wp.abs(local[2]) - half_height
    outside = wp.sqrt(wp.max(radial, 0.0) * wp.max(radial, 0.0) + wp.max(axial, 0.0) * wp.max(axial, 0.0))
    inside = wp.min(wp.max(radial, axial), 0.0)
    return outside + inside


@wp.func
def penetration_cost(clearance: float, eta: float):
    """Smooth (C1) penetration cost of a `clearance` [m] with activation distance `eta` [m] (CHOMP form).

    With p = eta - clearance: 0 for p <= 0, p^2 / (2 eta) for 0 < p <= eta, p - eta / 2 beyond;
    eta = 0 gives the hinge max(0, -clearance).
    """
    p = eta - clearance
    cost = float(0.0)
    if p > eta:
        cost = p - 0.5 * eta
    elif p > 0.0:
        cost = p * p / (2.0 * eta)
    return cost


@wp.struct
class Primitives:
    """The arrays of a CollisionWorld as one kernel argument (see CollisionWorld for shapes and units)."""

    box_world_from_box: wp.array(dtype=wp.transform)
    box_half_extents: wp.array(dtype=wp.vec3)
    plane_normals: wp.array(dtype=wp.vec3)
    plane_offsets: wp.array(dtype=float)
    sphere_centres: wp.array(dtype=wp.vec3)
    sphere_radii: wp.array(dtype=float)
    capsule_a: wp.array(dtype=wp.vec3)
    capsule_b: wp.array(dtype=wp.vec3)
    capsule_radii: wp.array(dtype=float)
    cylinder_world_from_cylinder: wp.array(dtype=wp.transform)
    cylinder_radii: wp.array(dtype=float)
    cylinder_half_heights: wp.array(dtype=float)


@wp.struct
class RobotSpheres:
    """A robot's collision spheres, contiguous per link, with each link's bounding sphere: one kernel argument
    (built by `robot_spheres`; tiptop_warp.robot.collision_model holds the robot's)."""

    local: wp.array(dtype=wp.vec3)          # [S] centre in its link frame [m]
    radius: wp.array(dtype=float)           # [S] [m]
    link_start: wp.array(dtype=int)         # [L] first sphere of each link
    link_count: wp.array(dtype=int)         # [L] sphere count of each link (0: none)
    bound_local: wp.array(dtype=wp.vec3)    # [L] bounding-sphere centre, link frame [m]
    bound_radius: wp.array(dtype=float)     # [L] bounding-sphere radius [m]


@wp.struct
class HeldObject:
    """Spheres rigidly attached to one link (a held object), their bounding sphere, and the links they must not
    touch: one kernel argument (built by `held_object`; empty arrays when nothing is held)."""

    link: int                               # the link they are attached to (the TCP)
    local: wp.array(dtype=wp.vec3)          # [A] centres in that link's frame [m]
    radius: wp.array(dtype=float)           # [A] [m]
    bound_local: wp.vec3                    # bounding-sphere centre, link frame [m]
    bound_radius: float                     # [m]
    vs_links: wp.array(dtype=int)           # [V] links checked against the held spheres


def robot_spheres(local, radius, link_start, link_count, bound_local, bound_radius, *, device) -> RobotSpheres:
    """A RobotSpheres on `device` from NumPy tables (shapes and units as its fields), as float32 / int32."""
    out = RobotSpheres()
    out.local = wp.array(np.asarray(local, np.float32).reshape(-1, 3), dtype=wp.vec3, device=device)
    out.radius = wp.array(np.asarray(radius, np.float32).reshape(-1), dtype=float, device=device)
    out.link_start = wp.array(np.asarray(link_start, np.int32), dtype=int, device=device)
    out.link_count = wp.array(np.asarray(link_count, np.int32), dtype=int, device=device)
    out.bound_local = wp.array(np.asarray(bound_local, np.float32).reshape(-1, 3), dtype=wp.vec3, device=device)
    out.bound_radius = wp.array(np.asarray(bound_radius, np.float32).reshape(-1), dtype=float, device=device)
    return out


def held_object(link: int, local, radius, bound_local, bound_radius: float, vs_links, *, device) -> HeldObject:
    """A HeldObject on `device` from NumPy tables (local [A, 3] [m], radius [A] [m], bound_local [3] [m],
    bound_radius [m], vs_links [V]); A = 0 holds nothing."""
    out = HeldObject()
    out.link = int(link)
    out.local = wp.array(np.asarray(local, np.float32).reshape(-1, 3), dtype=wp.vec3, device=device)
    out.radius = wp.array(np.asarray(radius, np.float32).reshape(-1), dtype=float, device=device)
    out.bound_local = wp.vec3(*np.asarray(bound_local, np.float64).reshape(3).tolist())
    out.bound_radius = float(bound_radius)
    out.vs_links = wp.array(np.asarray(vs_links, np.int32).reshape(-1), dtype=int, device=device)
    return out


PRIMITIVE_KINDS = wp.constant(5)  # box, plane, sphere, capsule, cylinder


@wp.func
def primitive_count(world: Primitives, kind: int):
    """Number of primitives of a kind (0 box, 1 plane, 2 sphere, 3 capsule, 4 cylinder)."""
    if kind == 0:
        return world.box_world_from_box.shape[0]
    if kind == 1:
        return world.plane_normals.shape[0]
    if kind == 2:
        return world.sphere_centres.shape[0]
    if kind == 3:
        return world.capsule_a.shape[0]
    return world.cylinder_world_from_cylinder.shape[0]


@wp.func
def primitive_clearance(c: wp.vec3, r: float, world: Primitives, kind: int, k: int):
    """Clearance [m] of sphere (c, r) to primitive k of a kind (0 box, 1 plane, 2 sphere, 3 capsule, 4 cylinder)."""
    d = float(0.0)
    if kind == 0:
        d = sdf_box(c, world.box_world_from_box[k], world.box_half_extents[k])
    elif kind == 1:
        d = sdf_plane(c, world.plane_normals[k], world.plane_offsets[k])
    elif kind == 2:
        d = sdf_sphere(c, world.sphere_centres[k], world.sphere_radii[k])
    elif kind == 3:
        d = sdf_capsule(c, world.capsule_a[k], world.capsule_b[k], world.capsule_radii[k])
    else:
        d = sdf_cylinder(c, world.cylinder_world_from_cylinder[k], world.cylinder_radii[k],
                         world.cylinder_half_heights[k])
    return d - r


@wp.func
def bounding_clearance(c: wp.vec3, r: float, world: Primitives, kind: int, k: int):
    """A lower bound [m] of primitive_clearance(c, r, world, kind, k) without a rotation: for a box or a
    cylinder the clearance of sphere (c, r) to the primitive's circumscribed sphere, -CLEARANCE_INIT for the
    other kinds (their own test is as cheap)."""
    if kind == 0:
        centre = wp.transform_get_translation(world.box_world_from_box[k])
        return wp.length(c - centre) - wp.length(world.box_half_extents[k]) - r
    if kind == 4:
        centre = wp.transform_get_translation(world.cylinder_world_from_cylinder[k])
        rc = world.cylinder_radii[k]
        hh = world.cylinder_half_heights[k]
        return wp.length(c - centre) - wp.sqrt(rc * rc + hh * hh) - r
    return -_CLEARANCE_INIT


@wp.kernel
def world_collision_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),                # [N, S] robot sphere centres [m]
    radii: wp.array(dtype=float),                      # [S] [m]
    world: Primitives,                                 # the obstacles
    eta: float,                                        # activation distance [m]
    weight: float,
    # Out:
    cost: wp.array(dtype=float),                       # [N] zeroed by the caller
    min_clearance: wp.array(dtype=float),              # [N] [m] preset to CLEARANCE_INIT
    sphere_clearance: wp.array2d(dtype=float),         # [N, S] [m] written by every thread
):
    """Robot spheres [N, S] against every world primitive; launch dim (N, S).

    Each thread sums its sphere's cost in a register and adds it to cost[i] with one atomic at the end.
    """
    i, j = wp.tid()
    c = centres[i, j]
    r = radii[j]
    total = float(0.0)
    nearest = float(_CLEARANCE_INIT)
    for kind in range(PRIMITIVE_KINDS):
        for k in range(primitive_count(world, kind)):
            d = primitive_clearance(c, r, world, kind, k)
            total += penetration_cost(d, eta)
            nearest = wp.min(nearest, d)
    # The atomics stay in the kernel body: inside a @wp.func they would run again in the adjoint's replay.
    # No `if total > 0` guard: the adjoint replays dynamic loops in reverse, so after them it sees the
    # loop-carried `total` at its initial value and a guard on it would drop every gradient.
    wp.atomic_add(cost, i, weight * total)
    sphere_clearance[i, j] = nearest
    wp.atomic_min(min_clearance, i, nearest)


@wp.kernel(enable_backward=False)
def world_clearance_links_kernel(
    # In:
    link_pose: wp.array2d(dtype=wp.transform),         # [N, L] world_from_link
    spheres: RobotSpheres,                             # contiguous per link, with link bounds
    world: Primitives,
    exact_below: float,                                # [m] link-primitive pairs with bounds closer are exact
    # Out:
    min_clearance: wp.array(dtype=float),              # [N] [m] preset to CLEARANCE_INIT by the caller
):
    """Minimum clearance of the robot spheres to the world per configuration with a link-level broadphase;
    dim (N, L). A primitive whose distance to the link's bounding sphere (or to its own circumscribed sphere) is
    exact_below or more contributes that distance (a lower bound of its spheres' clearances), so the result is exact wherever it is below
    exact_below and never above the truth. Far primitives are ruled out by their circumscribed sphere
    (`bounding_clearance`) before the bound's own distance (a rotation) is computed."""
    i, l = wp.tid()
    n_s = spheres.link_count[l]
    if n_s == 0:
        return
    T = link_pose[i, l]
    cb = wp.transform_point(T, spheres.bound_local[l])
    rb = spheres.bound_radius[l]
    s0 = spheres.link_start[l]
    best = float(_CLEARANCE_INIT)
    for kind in range(PRIMITIVE_KINDS):
        for k in range(primitive_count(world, kind)):
            db = bounding_clearance(cb, rb, world, kind, k)  # no rotation: rules out most far primitives
            if db < exact_below:
                db = primitive_clearance(cb, rb, world, kind, k)
            if db < exact_below:
                for s in range(s0, s0 + n_s):
                    best = wp.min(best, primitive_clearance(wp.transform_point(T, spheres.local[s]), spheres.radius[s],
                                                            world, kind, k))
            else:
                best = wp.min(best, db)
    wp.atomic_min(min_clearance, i, best)


@wp.kernel
def sphere_set_collision_kernel(
    # In:
    centres_a: wp.array2d(dtype=wp.vec3),  # [N, SA] [m]
    radii_a: wp.array(dtype=float),        # [SA] [m]
    centres_b: wp.array2d(dtype=wp.vec3),  # [N, SB] [m]
    radii_b: wp.array(dtype=float),        # [SB] [m]
    eta: float,                            # activation distance [m]
    weight: float,
    # Out:
    cost: wp.array(dtype=float),           # [N] zeroed by the caller
    min_clearance: wp.array(dtype=float),  # [N] [m] preset to CLEARANCE_INIT
):
    """Sphere set A [N, SA] against a per-configuration sphere set B [N, SB]; launch dim (N, SA, SB)."""
    i, j, k = wp.tid()
    d = sdf_sphere(centres_a[i, j], centres_b[i, k], radii_b[k]) - radii_a[j]
    pen = penetration_cost(d, eta)
    if pen > 0.0:
        wp.atomic_add(cost, i, weight * pen)
    wp.atomic_min(min_clearance, i, d)


@wp.kernel
def self_collision_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),    # [N, S] [m]
    radii: wp.array(dtype=float),          # [S] [m]
    pairs: wp.array(dtype=wp.vec2i),       # [K] sphere indices
    eta: float,                            # activation distance [m]
    weight: float,
    # Out:
    cost: wp.array(dtype=float),           # [N] zeroed by the caller
    min_clearance: wp.array(dtype=float),  # [N] [m] preset to CLEARANCE_INIT
):
    """Sphere pairs [K] within each configuration of spheres [N, S]; launch dim (N, K)."""
    i, k = wp.tid()
    a = pairs[k][0]
    b = pairs[k][1]
    d = sdf_sphere(centres[i, a], centres[i, b], radii[b]) - radii[a]
    pen = penetration_cost(d, eta)
    if pen > 0.0:
        wp.atomic_add(cost, i, weight * pen)
    wp.atomic_min(min_clearance, i, d)


@dataclass
class CollisionWorld:
    """World primitives as device arrays. Build with `CollisionWorld.from_numpy`.

    Attributes:
        box_world_from_box: Box poses, shape [B], dtype wp.transform (position [m], quaternion xyzw).
        box_half_extents: Box half extents [m], shape [B], dtype wp.vec3.
        plane_normals: Unit plane normals pointing out of the solid half-space, shape [P], dtype wp.vec3.
        plane_offsets: Plane offsets [m] (plane is dot(n, x) = offset), shape [P].
        sphere_centres: Sphere centres [m], shape [Q], dtype wp.vec3.
        sphere_radii: Sphere radii [m], shape [Q].
        capsule_a: Capsule segment starts [m], shape [C], dtype wp.vec3.
        capsule_b: Capsule segment ends [m], shape [C], dtype wp.vec3.
        capsule_radii: Capsule radii [m], shape [C].
        cylinder_world_from_cylinder: Cylinder poses, shape [Y], dtype wp.transform; the axis is local z and
            the frame origin is the cylinder's centre.
        cylinder_radii: Cylinder radii [m], shape [Y].
        cylinder_half_heights: Half of each cylinder's length along its axis [m], shape [Y].
    """

    box_world_from_box: wp.array
    box_half_extents: wp.array
    plane_normals: wp.array
    plane_offsets: wp.array
    sphere_centres: wp.array
    sphere_radii: wp.array
    capsule_a: wp.array
    capsule_b: wp.array
    capsule_radii: wp.array
    cylinder_world_from_cylinder: wp.array
    cylinder_radii: wp.array
    cylinder_half_heights: wp.array

    def primitives(self) -> Primitives:
        """The arrays as one kernel argument."""
        p = Primitives()
        for field in Primitives.vars:
            setattr(p, field, getattr(self, field))
        return p

    @property
    def device(self) -> wp.Device:
        """The device holding the primitive arrays."""
        return self.box_world_from_box.device

    @classmethod
    def from_numpy(cls, *, boxes=None, planes=None, spheres=None, capsules=None, cylinders=None,
                   device=None) -> CollisionWorld:
        """Validates NumPy primitives and copies them to `device`; each group is optional (None = none).

        Args:
            boxes: (poses [B, 7] as x, y, z [m], qx, qy, qz, qw; half_extents [B, 3] [m], >= 0).
            planes: (normals [P, 3], nonzero, normalised here; offsets [P] [m]).
            spheres: (centres [Q, 3] [m]; radii [Q] [m], >= 0).
            capsules: (a [C, 3] [m]; b [C, 3] [m]; radii [C] [m], >= 0).
            cylinders: (poses [Y, 7] as x, y, z [m], qx, qy, qz, qw of the centre, axis = local z;
                radii [Y] [m], >= 0; half_heights [Y] [m], >= 0).
            device: Warp device for the arrays; None for the default device.

        Raises:
            ValueError: If a group has the wrong number of parts, a wrong shape, non-finite values, a negative
                size, a zero-length normal or a zero quaternion.
        """
        poses, half = _parts("boxes", boxes, ((7,), (3,)))
        normals, offsets = _parts("planes", planes, ((3,), ()))
        centres, radii = _parts("spheres", spheres, ((3,), ()))
        cap_a, cap_b, cap_r = _parts("capsules", capsules, ((3,), (3,), ()))
        cyl_poses, cyl_r, cyl_h = _parts("cylinders", cylinders, ((7,), (), ()))
        for name, size in (("box half extents", half), ("sphere radii", radii), ("capsule radii", cap_r),
                           ("cylinder radii", cyl_r), ("cylinder half heights", cyl_h)):
            if np.any(size < 0.0):
                raise ValueError(f"{name} must be >= 0, got minimum {size.min()}")
        poses = _normalise_poses("box", poses)
        cyl_poses = _normalise_poses("cylinder", cyl_poses)
        normal_norm = np.linalg.norm(normals, axis=1, keepdims=True)
        if np.any(normal_norm < 1e-6):
            raise ValueError("plane normals must have nonzero length")
        vec3s = partial(wp.array, dtype=wp.vec3, device=device)
        floats = partial(wp.array, dtype=float, device=device)
        return cls(
            box_world_from_box=wp.array(poses, dtype=wp.transform, device=device),
            box_half_extents=vec3s(half),
            plane_normals=vec3s(normals / normal_norm),
            plane_offsets=floats(offsets),
            sphere_centres=vec3s(centres),
            sphere_radii=floats(radii),
            capsule_a=vec3s(cap_a),
            capsule_b=vec3s(cap_b),
            capsule_radii=floats(cap_r),
            cylinder_world_from_cylinder=wp.array(cyl_poses, dtype=wp.transform, device=device),
            cylinder_radii=floats(cyl_r),
            cylinder_half_heights=floats(cyl_h),
        )


def _normalise_poses(name: str, poses: np.ndarray) -> np.ndarray:
    """Poses [K, 7] with unit quaternions; raises ValueError on a zero quaternion."""
    quat_norm = np.linalg.norm(poses[:, 3:], axis=1, keepdims=True)
    if np.any(quat_norm < 1e-6):
        raise ValueError(f"{name} pose quaternions (columns 3:7) must be nonzero")
    return np.concatenate([poses[:, :3], poses[:, 3:] / quat_norm], axis=1)


def _parts(name: str, group, trailing_shapes: tuple) -> list[np.ndarray]:
    """Splits one primitive group into float32 arrays of shape [count, *trailing] (empty when None)."""
    if group is None:
        return [np.zeros((0, *t), np.float32) for t in trailing_shapes]
    if len(group) != len(trailing_shapes):
        raise ValueError(f"{name} must be a tuple of {len(trailing_shapes)} arrays, got {len(group)}")
    parts = [np.asarray(x, dtype=np.float32) for x in group]
    count = parts[0].shape[0] if parts[0].ndim > 0 else -1
    for k, (x, t) in enumerate(zip(parts, trailing_shapes)):
        if x.shape != (count, *t):
            want = ", ".join(["count", *map(str, t)])
            raise ValueError(f"{name} part {k} must have shape [{want}] with count {count}, got {x.shape}")
        if not np.all(np.isfinite(x)):
            raise ValueError(f"{name} part {k} has non-finite values")
    return parts


@dataclass
class CollisionResult:
    """Outputs of a collision launch.

    Attributes:
        cost: Weighted penetration cost per configuration, shape [N]; differentiable.
        min_clearance: Minimum signed clearance [m] per configuration, shape [N]; CLEARANCE_INIT if none.
        sphere_clearance: Minimum clearance [m] per sphere, shape [N, S] (world collision only, else None).
    """

    cost: wp.array
    min_clearance: wp.array
    sphere_clearance: wp.array | None = None


def _check_radii(name: str, centres: wp.array, radii: wp.array) -> None:
    """Raises ValueError unless `radii` has one entry per sphere column of `centres` [N, S]."""
    if centres.ndim != 2 or radii.shape != (centres.shape[1],):
        raise ValueError(f"{name}: centres [N, S] need radii [S], got shapes {centres.shape} and {radii.shape}")


def _outputs(n: int, device, requires_grad: bool, eta: float, cost, min_clearance) -> tuple[wp.array, wp.array]:
    """Checks `eta`, allocates missing outputs of length `n`, zeroes cost and resets min clearance."""
    if eta < 0.0:
        raise ValueError(f"eta must be >= 0, got {eta}")
    if cost is None:
        cost = wp.zeros(n, dtype=float, device=device, requires_grad=requires_grad)
    if min_clearance is None:
        min_clearance = wp.empty(n, dtype=float, device=device)
    if cost.shape != (n,) or min_clearance.shape != (n,):
        raise ValueError(f"cost and min_clearance must have shape ({n},), got {cost.shape}, {min_clearance.shape}")
    if requires_grad and not cost.requires_grad:
        raise ValueError("cost needs requires_grad=True when the centres have it, or their gradients stay zero")
    cost.zero_()
    min_clearance.fill_(CLEARANCE_INIT)
    return cost, min_clearance


def world_collision(
    centres: wp.array, radii: wp.array, world: CollisionWorld, *, eta: float, weight: float = 1.0,
    cost: wp.array | None = None, min_clearance: wp.array | None = None, sphere_clearance: wp.array | None = None,
) -> CollisionResult:
    """Penetration cost of robot spheres against a CollisionWorld, one value per configuration.

    Args:
        centres: Sphere centres [m], shape [N, S], dtype wp.vec3; set requires_grad for gradients.
        radii: Sphere radii [m], shape [S].
        world: Primitives on the same device as `centres`.
        eta: Activation distance [m], >= 0: pairs closer than this cost something.
        weight: Cost multiplier.
        cost, min_clearance, sphere_clearance: Optional preallocated outputs ([N], [N], [N, S]).

    Returns:
        The cost, minimum clearance and per-sphere clearance arrays (on the device of `centres`).

    Raises:
        ValueError: On mismatched shapes or devices, eta < 0, or a given `cost` without requires_grad while
            `centres` has it (its gradient would silently stay zero).
    """
    _check_radii("world_collision", centres, radii)
    n, s = centres.shape
    if world.device != centres.device:
        raise ValueError(f"world is on {world.device} but centres are on {centres.device}")
    cost, min_clearance = _outputs(n, centres.device, centres.requires_grad, eta, cost, min_clearance)
    if sphere_clearance is None:
        sphere_clearance = wp.empty((n, s), dtype=float, device=centres.device)
    if sphere_clearance.shape != (n, s):
        raise ValueError(f"sphere_clearance must have shape ({n}, {s}), got {sphere_clearance.shape}")
    w = world  # the kernel writes every entry of sphere_clearance
    wp.launch(
        world_collision_kernel, dim=(n, s), device=centres.device,
        inputs=[centres, radii, w.primitives(), eta, weight],
        outputs=[cost, min_clearance, sphere_clearance],
    )  # fmt: skip
    return CollisionResult(cost, min_clearance, sphere_clearance)


def sphere_set_collision(
    centres_a: wp.array, radii_a: wp.array, centres_b: wp.array, radii_b: wp.array, *, eta: float,
    weight: float = 1.0, cost: wp.array | None = None, min_clearance: wp.array | None = None,
) -> CollisionResult:
    """Penetration cost between sphere sets A [N, SA] and B [N, SB] of each configuration.

    Args:
        centres_a, centres_b: Sphere centres [m], shapes [N, SA] and [N, SB], dtype wp.vec3.
        radii_a, radii_b: Sphere radii [m], shapes [SA] and [SB].
        eta, weight, cost, min_clearance: As in `world_collision`.

    Returns:
        The cost and minimum clearance arrays, shape [N] each.

    Raises:
        ValueError: As in `world_collision`, or if A and B differ in N.
    """
    _check_radii("sphere_set_collision A", centres_a, radii_a)
    _check_radii("sphere_set_collision B", centres_b, radii_b)
    n = centres_a.shape[0]
    if centres_b.shape[0] != n:
        raise ValueError(f"centres_a and centres_b need the same count N, got {n} and {centres_b.shape[0]}")
    grad = centres_a.requires_grad or centres_b.requires_grad
    cost, min_clearance = _outputs(n, centres_a.device, grad, eta, cost, min_clearance)
    wp.launch(
        sphere_set_collision_kernel, dim=(n, centres_a.shape[1], centres_b.shape[1]), device=centres_a.device,
        inputs=[centres_a, radii_a, centres_b, radii_b, eta, weight], outputs=[cost, min_clearance],
    )  # fmt: skip
    return CollisionResult(cost, min_clearance)


def self_collision(
    centres: wp.array, radii: wp.array, pairs: wp.array, *, eta: float, weight: float = 1.0,
    cost: wp.array | None = None, min_clearance: wp.array | None = None,
) -> CollisionResult:
    """Penetration cost between listed sphere pairs within each configuration.

    Args:
        centres: Sphere centres [m], shape [N, S], dtype wp.vec3.
        radii: Sphere radii [m], shape [S].
        pairs: Sphere index pairs, shape [K], dtype wp.vec2i; indices in [0, S).
        eta, weight, cost, min_clearance: As in `world_collision`.

    Returns:
        The cost and minimum clearance arrays, shape [N] each.

    Raises:
        ValueError: As in `world_collision` (pair indices are not checked).
    """
    _check_radii("self_collision", centres, radii)
    n = centres.shape[0]
    cost, min_clearance = _outputs(n, centres.device, centres.requires_grad, eta, cost, min_clearance)
    wp.launch(
        self_collision_kernel, dim=(n, pairs.shape[0]), device=centres.device,
        inputs=[centres, radii, pairs, eta, weight], outputs=[cost, min_clearance],
    )  # fmt: skip
    return CollisionResult(cost, min_clearance)


def world_clearance_links(link_pose: wp.array, spheres: RobotSpheres, world: CollisionWorld, *, exact_below: float,
                          min_clearance: wp.array) -> None:
    """Launch world_clearance_links_kernel over (N, L) = link_pose.shape; min_clearance [N] is preset here."""
    min_clearance.fill_(CLEARANCE_INIT)
    wp.launch(world_clearance_links_kernel, dim=link_pose.shape, device=link_pose.device,
              inputs=[link_pose, spheres, world.primitives(), exact_below], outputs=[min_clearance])
