"""Tape-free gradient of the trajectory optimizer's cost: five kernels, no atomics on the joint gradient.

The cost is the one of rollout.py (see its module docstring for the layout of x [K * T * dof] and of the
P = (T - 1) * S + 1 interpolated configurations of a seed); these kernels compute its gradient with respect to
the waypoints directly, in the order the work falls apart:

1. `interpolate_fk_kernel` (one thread per configuration): interpolate, then the link poses (kinematics.fk_tree).
2. `world_sphere_grad_kernel` (configuration x sphere): the sphere's centre and the gradient of its world
   penetration cost with respect to that centre (sdf_grad's analytic SDF gradients); `world_link_grad_kernel`
   (configuration x link) gives the same with a link-level broadphase (the pipeline's default).
3. `self_sphere_grad_kernel` (configuration x link pair, with the link-level broadphase of rollout.py): adds
   the self-collision cost's gradient to both spheres of every penetrating pair.
4. `link_wrench_kernel` (configuration x link) and `joint_grad_kernel` (configuration): Jacobian-transpose
   by spatial-force accumulation. With f_s the gradient on sphere centre c_s, a revolute joint j with world
   axis w_j through o_j receives sum over the spheres below it of f_s . (w_j x (c_s - o_j)) = w_j . (M - o_j x F),
   where F = sum f_s and M = sum c_s x f_s over its subtree: both are summed per link (one thread per link),
   then pushed from children to parents once, so the cost is O(spheres + links) per configuration instead of
   O(spheres x joints).
5. `waypoint_grad_kernel` (seed x waypoint x joint): gathers the configurations' gradients back onto the
   waypoints by the interpolation weights, and adds the analytic gradient of the smoothness and joint-limit
   terms.

Checked against wp.Tape on the rollout.py forward pass and against finite differences in
tests/test_trajopt_grad.py.
"""

from __future__ import annotations

import warp as wp

from .collision import (
    PRIMITIVE_KINDS,
    Primitives,
    RobotSpheres,
    bounding_clearance,
    primitive_clearance,
    primitive_count,
)
from .kinematics import JOINT_PRISMATIC, JOINT_REVOLUTE, LinkTree, fk_link_tree
from .rollout import SelfGroups, interpolated, link_bounds_gap, second_difference, strided_row, third_difference, xat
from .sdf_grad import penetration_slope, primitive_clearance_grad, unit_or_zero


@wp.kernel(enable_backward=False)
def interpolate_fk_kernel(
    # In:
    x: wp.array(dtype=float),                            # [K * T * dof] waypoints [rad]
    T: int,
    S: int,                                              # sub-steps per interval
    tree: LinkTree,                                      # kinematics.LinkTree
    # Out:
    q: wp.array2d(dtype=float),                          # [K * P, dof] interpolated configurations [rad]
    link_pose: wp.array2d(dtype=wp.transform),           # [K * P, L] world_from_link
):
    """Row i of the interpolated batch (rollout.interpolated) and its link poses; dim K * P."""
    i = wp.tid()
    for j in range(q.shape[1]):
        q[i, j] = interpolated(x, T, S, q.shape[1], i, j)
    fk_link_tree(q, i, tree, link_pose)


@wp.kernel(enable_backward=False)
def world_sphere_grad_kernel(
    # In:
    link_pose: wp.array2d(dtype=wp.transform),   # [N, L]
    sphere_link: wp.array(dtype=int),            # [Sph]
    sphere_local: wp.array(dtype=wp.vec3),       # [Sph] centre in its link frame [m]
    radii: wp.array(dtype=float),                # [Sph] [m]
    world: Primitives,
    eta: float,                                  # activation distance [m]
    weight: float,                               # cost weight (collision weight x normalized time of a sub-step)
    # Out:
    centres: wp.array2d(dtype=wp.vec3),          # [N, Sph] world centres [m]
    sphere_grad: wp.array2d(dtype=wp.vec3),      # [N, Sph] d cost / d centre [1] (overwritten)
):
    """World-frame centre of sphere s of configuration i and the gradient of its world cost; dim (N, Sph)."""
    i, s = wp.tid()
    c = wp.transform_point(link_pose[i, sphere_link[s]], sphere_local[s])
    r = radii[s]
    g = wp.vec3(0.0)
    for kind in range(PRIMITIVE_KINDS):
        for k in range(primitive_count(world, kind)):
            d, n = primitive_clearance_grad(c, r, world, kind, k)
            g += penetration_slope(d, eta) * n
    centres[i, s] = c
    sphere_grad[i, s] = weight * g


@wp.kernel(enable_backward=False)
def world_link_grad_kernel(
    # In:
    link_pose: wp.array2d(dtype=wp.transform),   # [N, L]
    spheres: RobotSpheres,                       # contiguous per link, with link bounds (collision.RobotSpheres)
    world: Primitives,
    eta: float,                                  # activation distance [m]
    weight: float,                               # cost weight (collision weight x normalized time of a sub-step)
    # Out:
    centres: wp.array2d(dtype=wp.vec3),          # [N, Sph] world centres [m]
    sphere_grad: wp.array2d(dtype=wp.vec3),      # [N, Sph] d cost / d centre [1] (overwritten)
):
    """`world_sphere_grad_kernel` with a link-level broadphase; dim (N, L): one thread per configuration and
    link writes its spheres' centres and gradients, and visits them for a primitive only when the link's
    bounding sphere is closer than eta to it (a sphere inside the bound is then at least as far, so its
    penetration slope is zero: the result is the same)."""
    i, l = wp.tid()
    n_s = spheres.link_count[l]
    if n_s == 0:
        return
    T = link_pose[i, l]
    s0 = spheres.link_start[l]
    for s in range(s0, s0 + n_s):
        centres[i, s] = wp.transform_point(T, spheres.local[s])
        sphere_grad[i, s] = wp.vec3(0.0)
    cb = wp.transform_point(T, spheres.bound_local[l])
    rb = spheres.bound_radius[l]
    for kind in range(PRIMITIVE_KINDS):
        for k in range(primitive_count(world, kind)):
            if bounding_clearance(cb, rb, world, kind, k) < eta and primitive_clearance(cb, rb, world, kind, k) < eta:
                for s in range(s0, s0 + n_s):
                    d, n = primitive_clearance_grad(centres[i, s], spheres.radius[s], world, kind, k)
                    slope = penetration_slope(d, eta)
                    if slope != 0.0:
                        sphere_grad[i, s] = sphere_grad[i, s] + (weight * slope) * n


@wp.kernel(enable_backward=False)
def self_sphere_grad_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),          # [N, Sph] [m]
    link_pose: wp.array2d(dtype=wp.transform),   # [N, L]
    groups: SelfGroups,                          # rollout.SelfGroups: pairs by link pair, bounds, radii
    P: int,                                      # configurations per seed
    stride: int,                                 # every stride-th configuration of a seed is costed
    eta: float,                                  # activation distance [m]
    weight: float,
    # In/Out:
    sphere_grad: wp.array2d(dtype=wp.vec3),      # [N, Sph] gradients of the world cost, plus these
):
    """Gradient of rollout.self_collision_groups_cost_kernel's cost, added to both spheres of each pair;
    dim (K * ((P - 1) / stride + 1), G)."""
    w, g = wp.tid()
    k, i = strided_row(w, P, stride)
    if link_bounds_gap(link_pose, i, groups.group_links[g][0], groups.group_links[g][1], groups.bound_centre,
                       groups.bound_radius) < eta:
        for p in range(groups.group_start[g], groups.group_start[g + 1]):
            a = groups.pairs[p][0]
            b = groups.pairs[p][1]
            v = centres[i, a] - centres[i, b]
            slope = penetration_slope(wp.length(v) - groups.radius[a] - groups.radius[b], eta)
            if slope != 0.0:
                f = (weight * slope) * unit_or_zero(v)
                wp.atomic_add(sphere_grad, i, a, f)
                wp.atomic_sub(sphere_grad, i, b, f)


@wp.kernel(enable_backward=False)
def link_wrench_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),          # [N, Sph] [m]
    sphere_grad: wp.array2d(dtype=wp.vec3),      # [N, Sph] d cost / d centre
    sphere_link: wp.array(dtype=int),            # [Sph] the link of each sphere
    use_runs: int,                               # 1: each link's spheres are the run below; 0: scan them all
    link_start: wp.array(dtype=int),             # [L] first sphere of each link's run (use_runs)
    link_count: wp.array(dtype=int),             # [L] spheres in the run (use_runs)
    # Out:
    force: wp.array2d(dtype=wp.vec3),            # [N, L] sum of the link's sphere gradients
    moment: wp.array2d(dtype=wp.vec3),           # [N, L] sum of c x gradient over them [m]
):
    """Per configuration i and link l, the sums F and M of step 4 (module docstring) over the link's own
    spheres, in registers; dim (N, L). One thread per configuration had summed all its spheres in turn, read
    and written in global memory: on an H100 that was 400 us per trajopt iteration, more than the rest of it.
    Spheres that are not one run per link (a held object's, say) are found by scanning every sphere's link."""
    i, l = wp.tid()
    f = wp.vec3(0.0)
    m = wp.vec3(0.0)
    s0 = int(0)
    s1 = sphere_link.shape[0]
    if use_runs != 0:
        s0 = link_start[l]
        s1 = s0 + link_count[l]
    for s in range(s0, s1):
        if sphere_link[s] == l:
            g = sphere_grad[i, s]
            f += g
            m += wp.cross(centres[i, s], g)
    force[i, l] = f
    moment[i, l] = m


@wp.kernel(enable_backward=False)
def joint_grad_kernel(
    # In:
    link_pose: wp.array2d(dtype=wp.transform),   # [N, L]
    tree: LinkTree,                              # parents before children; joint axes in the child link frame
    # In / scratch:
    force: wp.array2d(dtype=wp.vec3),            # [N, L] per-link sums (link_wrench_kernel), made subtree sums
    moment: wp.array2d(dtype=wp.vec3),           # [N, L] [m]
    # Out:
    q_grad: wp.array2d(dtype=float),             # [N, dof] d cost / d q [1/rad]
):
    """d cost / d q of configuration i from its per-link force and moment sums (module docstring, step 4):
    the sums are pushed from children to parents, then projected on each joint's axis; dim N."""
    i = wp.tid()
    L = tree.parent.shape[0]
    for l in range(L - 1, -1, -1):  # children first: push each subtree sum to the parent
        p = tree.parent[l]
        if p >= 0:
            force[i, p] = force[i, p] + force[i, l]
            moment[i, p] = moment[i, p] + moment[i, l]
    for l in range(L):
        j = tree.q_index[l]
        if j >= 0:
            pose = link_pose[i, l]
            axis = wp.quat_rotate(wp.transform_get_rotation(pose), tree.joint_axis[l])
            value = float(0.0)
            if tree.joint_type[l] == JOINT_REVOLUTE:
                value = wp.dot(axis, moment[i, l] - wp.cross(wp.transform_get_translation(pose), force[i, l]))
            elif tree.joint_type[l] == JOINT_PRISMATIC:
                value = wp.dot(axis, force[i, l])
            q_grad[i, j] = value


@wp.func
def smoothness_limits_grad(x: wp.array(dtype=float), lower: float, upper: float, T: int, dof: int, k: int,
                           t: int, j: int, w_vel: float, w_acc: float, w_jerk: float, w_limit: float,
                           limit_margin: float):
    """d / d x[k, t, j] of rollout.smoothness_limits_kernel's cost (every term in which the element appears)."""
    inv_dt = float(T - 1)
    x0 = xat(x, T, dof, k, t, j)
    g = float(0.0)
    # velocity terms w (x_{c+1} - x_c)^2 / dt for c = 0 .. T - 2
    if t >= 1:
        g += 2.0 * w_vel * (x0 - xat(x, T, dof, k, t - 1, j)) * inv_dt
    if t <= T - 2:
        g -= 2.0 * w_vel * (xat(x, T, dof, k, t + 1, j) - x0) * inv_dt
    # acceleration terms w A_c^2 / dt^3 for c = 1 .. T - 2; x_t has coefficient 1 in A_{t +- 1}, -2 in A_t
    acc_scale = 2.0 * w_acc * inv_dt * inv_dt * inv_dt
    for c in range(wp.max(1, t - 1), wp.min(T - 2, t + 1) + 1):
        coef = 1.0
        if c == t:
            coef = -2.0
        g += acc_scale * coef * second_difference(x, T, dof, k, c, j)
    # jerk terms w J_c^2 / dt^5 for c = 1 .. T - 3; x_t has coefficients 1, -3, 3, -1 in J_{t-2} .. J_{t+1}
    if w_jerk > 0.0:
        jerk_scale = 2.0 * w_jerk * inv_dt * inv_dt * inv_dt * inv_dt * inv_dt
        for c in range(wp.max(1, t - 2), wp.min(T - 3, t + 1) + 1):
            coef = -1.0
            if c == t - 2:
                coef = 1.0
            elif c == t - 1:
                coef = -3.0
            elif c == t:
                coef = 3.0
            g += jerk_scale * coef * third_difference(x, T, dof, k, c, j)
    lo = lower + limit_margin
    hi = upper - limit_margin
    if x0 < lo:
        g -= 2.0 * w_limit * (lo - x0)
    elif x0 > hi:
        g += 2.0 * w_limit * (x0 - hi)
    return g


@wp.kernel(enable_backward=False)
def waypoint_grad_kernel(
    # In:
    x: wp.array(dtype=float),                # [K * T * dof]
    q_grad: wp.array2d(dtype=float),         # [K * P, dof] d cost / d configuration
    lower: wp.array(dtype=float),            # [dof] joint limits [rad]
    upper: wp.array(dtype=float),            # [dof]
    T: int,
    S: int,
    w_vel: float,
    w_acc: float,
    w_jerk: float,
    w_limit: float,
    limit_margin: float,                     # [rad]
    # Out:
    x_grad: wp.array(dtype=float),           # [K * T * dof] d cost / d waypoint (overwritten)
):
    """Configuration gradients gathered onto waypoint t by the interpolation weights (rollout.interpolate_kernel:
    row t S + s is (1 - s / S) x_t + (s / S) x_{t+1}; the seed's last row is x_{T-1}) plus the smoothness / limit
    gradient; dim (K, T, dof)."""
    k, t, j = wp.tid()
    dof = lower.shape[0]
    P = (T - 1) * S + 1
    base = k * P
    inv_S = 1.0 / float(S)
    g = float(0.0)
    if t >= 1:  # rows (t - 1) S + s, s = 1 .. S - 1, put s / S on waypoint t
        for s in range(1, S):
            g += float(s) * inv_S * q_grad[base + (t - 1) * S + s, j]
    if t <= T - 2:  # rows t S + s, s = 0 .. S - 1, put 1 - s / S on it
        for s in range(S):
            g += (1.0 - float(s) * inv_S) * q_grad[base + t * S + s, j]
    else:  # the seed's last row is the final waypoint itself
        g += q_grad[base + P - 1, j]
    g += smoothness_limits_grad(x, lower[j], upper[j], T, dof, k, t, j, w_vel, w_acc, w_jerk, w_limit, limit_margin)
    x_grad[(k * T + t) * dof + j] = g



# ---------------------------------------------------------------------------- launches
def interpolate_fk(x, tree: LinkTree, *, waypoints: int, substeps: int, q, link_pose) -> None:
    """Launch interpolate_fk_kernel over the q.shape[0] interpolated configurations."""
    wp.launch(interpolate_fk_kernel, dim=q.shape[0], device=x.device, inputs=[x, waypoints, substeps, tree],
              outputs=[q, link_pose])


def world_sphere_grad(link_pose, sphere_link, sphere_local, radii, world: Primitives, *, eta: float, weight: float,
                      centres, sphere_grad) -> None:
    """Launch world_sphere_grad_kernel over (N, Sph) = centres.shape."""
    wp.launch(world_sphere_grad_kernel, dim=centres.shape, device=link_pose.device,
              inputs=[link_pose, sphere_link, sphere_local, radii, world, eta, weight], outputs=[centres, sphere_grad])


def world_link_grad(link_pose, spheres: RobotSpheres, world: Primitives, *, eta: float, weight: float, centres,
                    sphere_grad) -> None:
    """Launch world_link_grad_kernel over (N, L) = link_pose.shape (the same outputs as world_sphere_grad)."""
    wp.launch(world_link_grad_kernel, dim=link_pose.shape, device=link_pose.device,
              inputs=[link_pose, spheres, world, eta, weight], outputs=[centres, sphere_grad])


def self_sphere_grad(centres, link_pose, groups: SelfGroups, *, seeds: int, per_seed: int, stride: int, eta: float,
                     weight: float, sphere_grad) -> None:
    """Launch self_sphere_grad_kernel over every stride-th of the per_seed configurations of each seed."""
    rows = seeds * ((per_seed - 1) // stride + 1)
    wp.launch(self_sphere_grad_kernel, dim=(rows, groups.group_links.shape[0]), device=centres.device,
              inputs=[centres, link_pose, groups, per_seed, stride, eta, weight], outputs=[sphere_grad])


def joint_grad(link_pose, centres, sphere_grad, tree: LinkTree, *, runs: RobotSpheres | None, sphere_link,
               force, moment, q_grad) -> None:
    """d cost / d q [N, dof] into q_grad: the per-link sums over (N, L) (link_wrench_kernel, over the per-link
    sphere runs of `runs`, or scanning sphere_link when runs is None), then
    joint_grad_kernel over the N configurations (force, moment: scratch [N, L])."""
    d = link_pose.device
    starts, counts = (runs.link_start, runs.link_count) if runs is not None else (sphere_link, sphere_link)
    wp.launch(link_wrench_kernel, dim=force.shape, device=d,
              inputs=[centres, sphere_grad, sphere_link, int(runs is not None), starts, counts],
              outputs=[force, moment])
    wp.launch(joint_grad_kernel, dim=q_grad.shape[0], device=d, inputs=[link_pose, tree, force, moment],
              outputs=[q_grad])


def waypoint_grad(x, q_grad, lower, upper, *, seeds: int, waypoints: int, substeps: int, w_vel: float, w_acc: float,
                  w_jerk: float, w_limit: float, limit_margin: float, x_grad) -> None:
    """Launch waypoint_grad_kernel over (K, T, dof)."""
    wp.launch(waypoint_grad_kernel, dim=(seeds, waypoints, lower.shape[0]), device=x.device,
              inputs=[x, q_grad, lower, upper, waypoints, substeps, w_vel, w_acc, w_jerk, w_limit, limit_margin],
              outputs=[x_grad])
