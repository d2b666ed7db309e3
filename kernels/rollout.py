"""Trajectory rollout kernels: seed trajectories, dense interpolation, smoothness / joint-limit costs,
per-seed reductions of per-configuration collision costs, self-collision with a link-level broadphase, and
the certified (Lipschitz-bounded) per-seed clearance of a densely sampled path.

A batch of K trajectories of T waypoints in `dof` joints is one flat buffer `x` [K * T * dof]; waypoint t of
seed k, joint j is x[(k * T + t) * dof + j]. Time runs over [0, 1] with dt = 1 / (T - 1) between waypoints.
Each interval between consecutive waypoints is split into `substeps` (S) linear sub-steps, so a seed has
P = (T - 1) * S + 1 interpolated configurations (both endpoints included) and the batch N = K * P; row
k * P + t * S + s of the interpolated buffer is (1 - s / S) x_t + (s / S) x_{t+1} of seed k.

Every cost kernel adds into `seed_cost` [K] and the scalar `total` [1] (the loss that wp.Tape
differentiates); the caller zeroes both. All kernels here are differentiable with wp.Tape (atomics stay in
kernel bodies, no loop-carried state), apart from the `enable_backward=False` ones.
"""

from __future__ import annotations

import warp as wp

from .collision import penetration_cost

HALF_PI = wp.constant(1.5707963267948966)


@wp.func
def xat(x: wp.array(dtype=float), T: int, dof: int, k: int, t: int, j: int):
    """Joint j of waypoint t of seed k in the flat buffer."""
    return x[(k * T + t) * dof + j]


@wp.func
def interpolated(x: wp.array(dtype=float), T: int, S: int, dof: int, i: int, j: int):
    """Joint j of row i of the interpolated batch: row k * P + t * S + s is (1 - s / S) x_t + (s / S) x_{t+1} of
    seed k, the seed's last row (t = T - 1) its final waypoint (module docstring)."""
    P = (T - 1) * S + 1
    k = i // P
    r = i - k * P
    t = wp.min(r // S, T - 2)
    a = float(r - t * S) / float(S)
    return (1.0 - a) * xat(x, T, dof, k, t, j) + a * xat(x, T, dof, k, t + 1, j)


@wp.func
def second_difference(x: wp.array(dtype=float), T: int, dof: int, k: int, c: int, j: int):
    """x_{c+1} - 2 x_c + x_{c-1} of joint j, seed k."""
    return xat(x, T, dof, k, c + 1, j) - 2.0 * xat(x, T, dof, k, c, j) + xat(x, T, dof, k, c - 1, j)


@wp.func
def third_difference(x: wp.array(dtype=float), T: int, dof: int, k: int, c: int, j: int):
    """x_{c+2} - 3 x_{c+1} + 3 x_c - x_{c-1} of joint j, seed k."""
    return (xat(x, T, dof, k, c + 2, j) - 3.0 * xat(x, T, dof, k, c + 1, j) + 3.0 * xat(x, T, dof, k, c, j)
            - xat(x, T, dof, k, c - 1, j))


@wp.func
def via_bump(s: float, u: float):
    """Smooth bump on [0, 1]: 0 at both ends, 1 with zero slope at s = u (two half sine-squared lobes)."""
    b = float(0.0)
    if s < u:
        b = wp.sin(HALF_PI * s / u)
    else:
        b = wp.sin(HALF_PI * (1.0 - s) / (1.0 - u))
    return b * b


@wp.kernel(enable_backward=False)
def seed_trajectories_kernel(
    # In:
    q_start: wp.array(dtype=float),       # [dof] [rad]
    q_goal: wp.array(dtype=float),        # [dof] [rad]
    via_offset: wp.array2d(dtype=float),  # [K, dof] via configuration minus the straight line at via_u [rad]
    via_u: wp.array(dtype=float),         # [K] normalized time of the via point, in (0, 1)
    lower: wp.array(dtype=float),         # [dof] joint limits [rad]
    upper: wp.array(dtype=float),         # [dof]
    T: int,
    # Out:
    x: wp.array(dtype=float),             # [K * T * dof] waypoints
    x_lower: wp.array(dtype=float),       # [K * T * dof] per-element bounds (pinned at the endpoints)
    x_upper: wp.array(dtype=float),       # [K * T * dof]
    adam_m: wp.array(dtype=float),        # [K * T * dof] zeroed
    adam_v: wp.array(dtype=float),        # [K * T * dof] zeroed
    adam_step: wp.array(dtype=int),       # [1] zeroed
):
    """x_t = line(s) + bump(s, u_k) * via_offset_k clamped to the limits, s = t / (T - 1); dim (K, T, dof)."""
    k, t, j = wp.tid()
    dof = q_start.shape[0]
    i = (k * T + t) * dof + j
    s = float(t) / float(T - 1)
    lo = lower[j]
    hi = upper[j]
    value = float(0.0)
    if t == 0:
        value = q_start[j]
        lo = value
        hi = value
    elif t == T - 1:
        value = q_goal[j]
        lo = value
        hi = value
    else:
        value = (1.0 - s) * q_start[j] + s * q_goal[j] + via_bump(s, via_u[k]) * via_offset[k, j]
        value = wp.clamp(value, lo, hi)
    x[i] = value
    x_lower[i] = lo
    x_upper[i] = hi
    adam_m[i] = 0.0
    adam_v[i] = 0.0
    if i == 0:
        adam_step[0] = 0


@wp.kernel
def interpolate_kernel(
    # In:
    x: wp.array(dtype=float),             # [K * T * dof] waypoints
    T: int,
    S: int,                               # sub-steps per interval
    # Out:
    q: wp.array2d(dtype=float),           # [K * P, dof] interpolated configurations, P = (T - 1) * S + 1
):
    """Linear interpolation of every interval into S sub-steps plus the final waypoint; dim (K * P, dof)."""
    i, j = wp.tid()
    q[i, j] = interpolated(x, T, S, q.shape[1], i, j)


@wp.kernel
def smoothness_limits_kernel(
    # In:
    x: wp.array(dtype=float),             # [K * T * dof]
    lower: wp.array(dtype=float),         # [dof] joint limits [rad]
    upper: wp.array(dtype=float),         # [dof]
    T: int,
    w_vel: float,                         # weight of the integral of |dq/ds|^2
    w_acc: float,                         # weight of the integral of |d2q/ds2|^2
    w_jerk: float,                        # weight of the integral of |d3q/ds3|^2
    w_limit: float,                       # weight of the squared distance past the soft limits
    limit_margin: float,                  # [rad] soft limits sit this far inside the hard ones
    # Out:
    seed_cost: wp.array(dtype=float),     # [K]
    total: wp.array(dtype=float),         # [1]
):
    """Finite-difference velocity / acceleration / jerk energies and a squared hinge inside the joint
    limits, integrated over normalized time s in [0, 1]; dim (K, T, dof)."""
    k, t, j = wp.tid()
    dof = lower.shape[0]
    inv_dt = float(T - 1)
    dt = 1.0 / inv_dt
    x0 = xat(x, T, dof, k, t, j)
    c = float(0.0)
    if t < T - 1:
        vel = (xat(x, T, dof, k, t + 1, j) - x0) * inv_dt
        c += w_vel * vel * vel * dt
    if t >= 1 and t < T - 1:
        acc = second_difference(x, T, dof, k, t, j) * inv_dt * inv_dt
        c += w_acc * acc * acc * dt
    if t >= 1 and t < T - 2:
        jerk = third_difference(x, T, dof, k, t, j) * inv_dt * inv_dt * inv_dt
        c += w_jerk * jerk * jerk * dt
    lo = lower[j] + limit_margin
    hi = upper[j] - limit_margin
    if x0 < lo:
        c += w_limit * (lo - x0) * (lo - x0)
    elif x0 > hi:
        c += w_limit * (x0 - hi) * (x0 - hi)
    wp.atomic_add(seed_cost, k, c)
    wp.atomic_add(total, 0, c)


@wp.kernel
def config_cost_kernel(
    # In:
    cost: wp.array(dtype=float),          # [K * P] per-configuration cost
    P: int,                               # configurations per seed
    weight: float,                        # multiplier (e.g. the time step of one configuration)
    # Out:
    seed_cost: wp.array(dtype=float),     # [K]
    total: wp.array(dtype=float),         # [1]
):
    """seed_cost[k] += weight * sum of cost over the seed's P configurations; dim K * P."""
    i = wp.tid()
    c = cost[i]
    if c != 0.0:
        wp.atomic_add(seed_cost, i // P, weight * c)
        wp.atomic_add(total, 0, weight * c)


@wp.func
def strided_row(w: int, P: int, stride: int):
    """Row of the w-th visited configuration when every stride-th of each seed's P is visited: (seed, row)."""
    per_seed = (P - 1) // stride + 1
    k = w // per_seed
    return k, k * P + (w - k * per_seed) * stride


@wp.struct
class SelfGroups:
    """Self-collision sphere pairs grouped by link pair, with the link bounds of the broadphase: one kernel
    argument (trajopt/spheres.py self_collision_groups builds the tables, `self_groups` the struct)."""

    radius: wp.array(dtype=float)            # [Sph] sphere radii [m]
    bound_centre: wp.array(dtype=wp.vec3)    # [L] centre of a sphere enclosing each link's spheres, link frame [m]
    bound_radius: wp.array(dtype=float)      # [L] its radius [m]
    group_links: wp.array(dtype=wp.vec2i)    # [G] link pair of each group
    group_start: wp.array(dtype=int)         # [G + 1] first pair of each group in `pairs`
    pairs: wp.array(dtype=wp.vec2i)          # [Q] sphere index pairs, sorted by group


def self_groups(radius, bound_centre, bound_radius, group_links, group_start, pairs) -> SelfGroups:
    """A SelfGroups over existing device arrays (not copied)."""
    out = SelfGroups()
    out.radius, out.bound_centre, out.bound_radius = radius, bound_centre, bound_radius
    out.group_links, out.group_start, out.pairs = group_links, group_start, pairs
    return out


@wp.func
def link_bounds_gap(link_pose: wp.array2d(dtype=wp.transform), i: int, la: int, lb: int,
                    bound_centre: wp.array(dtype=wp.vec3), bound_radius: wp.array(dtype=float)):
    """Distance [m] between the bounding spheres of links la and lb in configuration row i: a lower bound on
    the clearance of every sphere pair between them (the self-collision broadphase)."""
    ca = wp.transform_point(link_pose[i, la], bound_centre[la])
    cb = wp.transform_point(link_pose[i, lb], bound_centre[lb])
    return wp.length(ca - cb) - bound_radius[la] - bound_radius[lb]


@wp.kernel
def self_collision_groups_cost_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),      # [K * P, Sph] sphere centres [m]
    link_pose: wp.array2d(dtype=wp.transform),  # [K * P, L] world_from_link (read only for the broadphase)
    groups: SelfGroups,                      # pairs by link pair, link bounds, radii
    P: int,                                  # configurations per seed
    stride: int,                             # every stride-th configuration of a seed is checked
    eta: float,                              # activation distance [m]
    weight: float,
    # Out:
    seed_cost: wp.array(dtype=float),        # [K]
    total: wp.array(dtype=float),            # [1]
):
    """Self-collision penetration cost with a link-level broadphase: the sphere pairs of a link pair are
    visited only when the links' bounding spheres are closer than eta (no pair can cost anything otherwise).
    Configurations 0, stride, 2 stride, ... of each seed; dim (K * ((P - 1) / stride + 1), G). Pass a
    `link_pose` without requires_grad: the broadphase is not differentiated."""
    w, g = wp.tid()
    k, i = strided_row(w, P, stride)
    la = groups.group_links[g][0]
    lb = groups.group_links[g][1]
    if link_bounds_gap(link_pose, i, la, lb, groups.bound_centre, groups.bound_radius) < eta:
        for p in range(groups.group_start[g], groups.group_start[g + 1]):
            a = groups.pairs[p][0]
            b = groups.pairs[p][1]
            d = wp.length(centres[i, a] - centres[i, b]) - groups.radius[a] - groups.radius[b]
            pen = penetration_cost(d, eta)
            if pen > 0.0:
                wp.atomic_add(seed_cost, k, weight * pen)
                wp.atomic_add(total, 0, weight * pen)


@wp.kernel(enable_backward=False)
def self_clearance_groups_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),      # [N, Sph] [m]
    link_pose: wp.array2d(dtype=wp.transform),  # [N, L]
    groups: SelfGroups,
    exact_below: float,                      # [m] groups whose bounds are closer than this are checked pair by pair
    # Out:
    min_clearance: wp.array(dtype=float),    # [N] [m] preset to a large value by the caller
):
    """Minimum self clearance per configuration with a link-level broadphase; dim (N, G). A group whose
    bounding spheres are `exact_below` or more apart contributes their distance, a lower bound of its
    pairs' clearances, so the result is exact wherever it is below `exact_below` and never above the truth."""
    i, g = wp.tid()
    m = link_bounds_gap(link_pose, i, groups.group_links[g][0], groups.group_links[g][1], groups.bound_centre,
                        groups.bound_radius)
    if m < exact_below:
        m = float(1.0e6)
        for p in range(groups.group_start[g], groups.group_start[g + 1]):
            a = groups.pairs[p][0]
            b = groups.pairs[p][1]
            m = wp.min(m, wp.length(centres[i, a] - centres[i, b]) - groups.radius[a] - groups.radius[b])
    wp.atomic_min(min_clearance, i, m)


@wp.func
def motion_bound(q: wp.array2d(dtype=float), lipschitz: wp.array(dtype=float), a: int, b: int):
    """Upper bound [m] on how far any sphere centre moves along the straight segment q[a] -> q[b]."""
    m = float(0.0)
    for j in range(q.shape[1]):
        m += lipschitz[j] * wp.abs(q[b, j] - q[a, j])
    return m


@wp.kernel(enable_backward=False)
def certified_seed_min_kernel(
    # In:
    world_min: wp.array(dtype=float),     # [K * P] world clearance of each configuration [m]
    self_min: wp.array(dtype=float),      # [K * P] self clearance [m]
    q: wp.array2d(dtype=float),           # [K * P, dof] the configurations (P per seed, in path order)
    lipschitz: wp.array(dtype=float),     # [dof] [m/rad] bound on any sphere centre's speed per joint
    P: int,
    # Out:
    seed_min: wp.array(dtype=float),      # [K] [m] certified clearance, preset to a large value by the caller
    sample_min: wp.array(dtype=float),    # [K] [m] smallest clearance at the samples themselves, preset too
):
    """seed_min[k] = min over the seed's segments of segment_lower_bound (below); dim K * P (the last
    configuration of each seed has no segment and only contributes its own clearances). sample_min[k] is the
    smallest clearance at the seed's samples: a seed with sample_min >= margin > seed_min is free where it was
    sampled and only needs a finer check between the samples (trajopt/certify.py).

    Along a straight segment a -> b on which no sphere centre moves more than d, a sphere's world clearance
    changes at most by the distance moved (signed distances are 1-Lipschitz) and a self pair's by twice it,
    so the clearance anywhere on the segment is at least (c_a + c_b - d) / 2 (world) and (c_a + c_b - 2 d) / 2
    (self): seed_min >= 0 certifies the continuous path for the sphere model, not just its samples."""
    i = wp.tid()
    r = i - (i // P) * P
    c = wp.min(world_min[i], self_min[i])
    wp.atomic_min(sample_min, i // P, c)
    if r < P - 1:
        d = motion_bound(q, lipschitz, i, i + 1)
        c = wp.min(0.5 * (world_min[i] + world_min[i + 1] - d), 0.5 * (self_min[i] + self_min[i + 1] - 2.0 * d))
    wp.atomic_min(seed_min, i // P, c)


def interpolate(x: wp.array, T: int, substeps: int, q: wp.array, *, seeds: int | None = None) -> None:
    """Launch: waypoints x [K * T * dof] -> interpolated configurations q [K * P, dof] of the first
    `seeds` seeds (all K when None)."""
    P = (T - 1) * substeps + 1
    n = q.shape[0] if seeds is None else seeds * P
    wp.launch(interpolate_kernel, dim=(n, q.shape[1]), inputs=[x, T, substeps], outputs=[q], device=x.device)


# ---------------------------------------------------------------------------- launches
def seed_trajectories(q_start, q_goal, via_offset, via_u, lower, upper, *, waypoints: int, x, x_lower, x_upper,
                      adam_m, adam_v, adam_step) -> None:
    """Launch seed_trajectories_kernel over K = via_u.shape[0] seeds of `waypoints` waypoints (its arguments)."""
    wp.launch(seed_trajectories_kernel, dim=(via_u.shape[0], waypoints, q_start.shape[0]), device=x.device,
              inputs=[q_start, q_goal, via_offset, via_u, lower, upper, waypoints],
              outputs=[x, x_lower, x_upper, adam_m, adam_v, adam_step])


def config_cost(cost, *, per_seed: int, weight: float, seed_cost, total) -> None:
    """Launch config_cost_kernel: weight x the per-configuration cost [K * P] summed per seed and in total."""
    wp.launch(config_cost_kernel, dim=cost.shape[0], device=cost.device, inputs=[cost, per_seed, weight],
              outputs=[seed_cost, total])


def self_collision_groups_cost(centres, link_pose, groups: SelfGroups, *, seeds: int, per_seed: int, stride: int,
                               eta: float, weight: float, seed_cost, total) -> None:
    """Launch self_collision_groups_cost_kernel over every stride-th of the per_seed configurations of each seed."""
    rows = seeds * ((per_seed - 1) // stride + 1)
    wp.launch(self_collision_groups_cost_kernel, dim=(rows, groups.group_links.shape[0]), device=centres.device,
              inputs=[centres, link_pose, groups, per_seed, stride, eta, weight], outputs=[seed_cost, total])


def smoothness_limits(x, lower, upper, *, seeds: int, waypoints: int, w_vel: float, w_acc: float, w_jerk: float,
                      w_limit: float, limit_margin: float, seed_cost, total) -> None:
    """Launch smoothness_limits_kernel over (K, T, dof)."""
    wp.launch(smoothness_limits_kernel, dim=(seeds, waypoints, lower.shape[0]), device=x.device,
              inputs=[x, lower, upper, waypoints, w_vel, w_acc, w_jerk, w_limit, limit_margin],
              outputs=[seed_cost, total])


def self_clearance_groups(centres, link_pose, groups: SelfGroups, *, exact_below: float, min_clearance) -> None:
    """Launch self_clearance_groups_kernel over (N = centres.shape[0], G); min_clearance preset by the caller."""
    wp.launch(self_clearance_groups_kernel, dim=(centres.shape[0], groups.group_links.shape[0]),
              device=centres.device, inputs=[centres, link_pose, groups, exact_below], outputs=[min_clearance])


def certified_seed_min(world_min, self_min, q, lipschitz, *, per_seed: int, seed_min, sample_min) -> None:
    """Launch certified_seed_min_kernel over the q.shape[0] configurations (per_seed a seed)."""
    wp.launch(certified_seed_min_kernel, dim=q.shape[0], device=q.device,
              inputs=[world_min, self_min, q, lipschitz, per_seed], outputs=[seed_min, sample_min])
