"""Signed distances with their analytic gradients, for the fused (tape-free) trajectory-optimizer kernels.

Each `*_grad` function returns (distance [m], unit gradient of the distance with respect to the query point,
world frame). They agree with the distance functions of kernels/collision.py; where a distance is not
differentiable (on a box edge or corner from inside, on a cylinder's axis or rim) they return one of the
one-sided gradients. Checked against central finite differences and Warp's autodiff of the collision.py
functions in tests/test_trajopt_grad.py.
"""

from __future__ import annotations

import warp as wp

from .collision import Primitives, from_segment

TINY = wp.constant(1.0e-9)  # [m] below this length a direction is undefined and the gradient is zero


@wp.func
def unit_or_zero(v: wp.vec3):
    """v / |v|, or zero for a (near) zero vector."""
    n = wp.length(v)
    if n > TINY:
        return v / n
    return wp.vec3(0.0)


@wp.func
def box_sdf_grad(p: wp.vec3, world_from_box: wp.transform, half_extents: wp.vec3):
    """(distance, gradient) of the point p to an oriented box."""
    local = wp.transform_point(wp.transform_inverse(world_from_box), p)
    d = wp.abs(local) - half_extents
    outside = wp.max(d, wp.vec3(0.0))
    n = wp.length(outside)
    g = wp.vec3(0.0)
    dist = float(0.0)
    if n > 0.0:
        dist = n
        g = wp.vec3(wp.sign(local[0]) * outside[0], wp.sign(local[1]) * outside[1], wp.sign(local[2]) * outside[2]) / n
    else:  # inside: the face of the largest (least negative) d
        if d[0] >= d[1] and d[0] >= d[2]:
            dist = d[0]
            g = wp.vec3(wp.sign(local[0]), 0.0, 0.0)
        elif d[1] >= d[2]:
            dist = d[1]
            g = wp.vec3(0.0, wp.sign(local[1]), 0.0)
        else:
            dist = d[2]
            g = wp.vec3(0.0, 0.0, wp.sign(local[2]))
    return dist, wp.quat_rotate(wp.transform_get_rotation(world_from_box), g)


@wp.func
def cylinder_sdf_grad(p: wp.vec3, world_from_cylinder: wp.transform, radius: float, half_height: float):
    """(distance, gradient) of the point p to a solid cylinder along its local z axis."""
    local = wp.transform_point(wp.transform_inverse(world_from_cylinder), p)
    rho = wp.sqrt(local[0] * local[0] + local[1] * local[1])
    radial_dir = wp.vec3(0.0)
    if rho > TINY:
        radial_dir = wp.vec3(local[0] / rho, local[1] / rho, 0.0)
    axial_dir = wp.vec3(0.0, 0.0, wp.sign(local[2]))
    radial = rho - radius
    axial = wp.abs(local[2]) - half_height
    rp = wp.max(radial, 0.0)
    ap = wp.max(axial, 0.0)
    n = wp.sqrt(rp * rp + ap * ap)
    dist = float(0.0)
    g = wp.vec3(0.0)
    if n > 0.0:
        dist = n
        g = (rp / n) * radial_dir + (ap / n) * axial_dir
    elif radial > axial:
        dist = radial
        g = radial_dir
    else:
        dist = axial
        g = axial_dir
    return dist, wp.quat_rotate(wp.transform_get_rotation(world_from_cylinder), g)


@wp.func
def capsule_sdf_grad(p: wp.vec3, a: wp.vec3, b: wp.vec3, radius: float):
    """(distance, gradient) of the point p to a capsule (segment a-b swept by a sphere of `radius`)."""
    v = from_segment(p, a, b)
    return wp.length(v) - radius, unit_or_zero(v)


@wp.func
def primitive_clearance_grad(c: wp.vec3, r: float, world: Primitives, kind: int, k: int):
    """(clearance [m], gradient wrt the centre) of sphere (c, r) to primitive k of a kind
    (0 box, 1 plane, 2 sphere, 3 capsule, 4 cylinder); the twin of collision.primitive_clearance."""
    d = float(0.0)
    g = wp.vec3(0.0)
    if kind == 0:
        d, g = box_sdf_grad(c, world.box_world_from_box[k], world.box_half_extents[k])
    elif kind == 1:
        g = world.plane_normals[k]
        d = wp.dot(g, c) - world.plane_offsets[k]
    elif kind == 2:
        v = c - world.sphere_centres[k]
        d = wp.length(v) - world.sphere_radii[k]
        g = unit_or_zero(v)
    elif kind == 3:
        d, g = capsule_sdf_grad(c, world.capsule_a[k], world.capsule_b[k], world.capsule_radii[k])
    else:
        d, g = cylinder_sdf_grad(c, world.cylinder_world_from_cylinder[k], world.cylinder_radii[k],
                                 world.cylinder_half_heights[k])
    return d - r, g


@wp.func
def penetration_slope(clearance: float, eta: float):
    """d penetration_cost / d clearance (collision.penetration_cost): -(eta - c) / eta inside the activation
    band, -1 deeper, 0 outside."""
    p = eta - clearance
    s = float(0.0)
    if p > eta:
        s = -1.0
    elif p > 0.0:
        s = -p / eta
    return s
