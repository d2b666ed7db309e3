"""Fused validity checking for sampling-based motion planning: FK + collision spheres + world, self and
held-object collision in one thread per configuration, and straight joint-space edges interpolated on the
device.

One thread per configuration runs the link loop of kernels/kinematics.py, then tests each link's bounding
sphere before its spheres (a 1-Lipschitz signed distance can only grow by the bounding radius), so far-away
links cost one distance each. Two modes, set by `cutoff`:
- exact clearance (`cutoff` = +inf): the minimum signed clearance [m] over every world primitive, every
  self-collision pair and the held object; a link is skipped only when its bound cannot beat the minimum
  found so far, so the answer is exact.
- validity (`cutoff` = threshold): stops at the first clearance <= threshold and skips links whose bound
  stays above it; the clearance it reports is then only meaningful against the threshold.

Edges are interpolated in the same kernel: an edge with n >= 2 samples is checked at t = i / (n - 1),
i = 0 .. n - 1, thread k of the edge taking i = (n/2 + k * stride) mod n with a per-edge `stride` coprime with n,
so the samples of one edge are visited middle first and spread out (a collision is usually hit early). Every edge belongs to a group (a chain of consecutive edges,
or just itself); once an edge fails, the group's first failing edge index is recorded and every sample of that
edge or of a later edge of its group returns at once. On the CPU (threads in order) this is early termination;
on the GPU it only saves work, the answer is the same.

Not differentiable (no adjoint is generated); lengths in metres, angles in radians.
"""

from __future__ import annotations

import warp as wp

from .collision import PRIMITIVE_KINDS, Primitives, primitive_clearance, primitive_count
from .kinematics import fk_tree

NO_FAILURE = wp.constant(2147483647)
"""group_fail value of a group without a failing edge."""
BIG = wp.constant(1.0e30)


@wp.kernel(enable_backward=False)
def check_configurations_kernel(
    # In: configurations (mode 0) or straight edges (mode 1)
    mode: int,                                           # 0: check q; 1: interpolate the edges into q, check
    q: wp.array2d(dtype=float),                          # [>= M, dof] mode 0: input; mode 1: written here
    edge_qa: wp.array2d(dtype=float),                    # [E, dof] edge starts
    edge_qb: wp.array2d(dtype=float),                    # [E, dof] edge ends
    edge_offsets: wp.array(dtype=int),                   # [E + 1] first sample of each edge; offsets[E] = total
    edge_strides: wp.array(dtype=int),                   # [E] visiting stride, coprime with the sample count
    edge_group: wp.array(dtype=int),                     # [E] group of each edge
    edge_first: int,                                     # this launch covers edges [edge_first, edge_last)
    edge_last: int,
    # In: kinematics (kernels/kinematics.py)
    base_pose: wp.transform,
    link_parent: wp.array(dtype=int),                    # [L]
    link_parent_from_joint: wp.array(dtype=wp.transform),  # [L]
    link_joint_type: wp.array(dtype=int),                # [L]
    link_joint_axis: wp.array(dtype=wp.vec3),            # [L]
    link_q_index: wp.array(dtype=int),                   # [L]
    link_q_fixed: wp.array(dtype=float),                 # [L]
    # In: robot spheres, contiguous per link
    sphere_local: wp.array(dtype=wp.vec3),               # [S] centre in its link frame [m]
    sphere_radius: wp.array(dtype=float),                # [S] [m]
    link_sphere_start: wp.array(dtype=int),              # [L] first sphere of each link
    link_sphere_count: wp.array(dtype=int),              # [L] sphere count of each link (0: none)
    link_bound_local: wp.array(dtype=wp.vec3),           # [L] bounding-sphere centre, link frame [m]
    link_bound_radius: wp.array(dtype=float),            # [L] bounding-sphere radius [m]
    self_link_pairs: wp.array(dtype=wp.vec2i),           # [K] link pairs checked for self-collision
    # In: held object (spheres in the frame of link `attach_link`)
    attach_link: int,
    attached_local: wp.array(dtype=wp.vec3),             # [A] [m]
    attached_radius: wp.array(dtype=float),              # [A] [m]
    attached_bound_local: wp.vec3,
    attached_bound_radius: float,
    attached_vs_links: wp.array(dtype=int),              # [V] links the held object must not touch
    # In: world (kernels/collision.py CollisionWorld.primitives())
    world: Primitives,
    # In: mode
    threshold: float,                                    # a clearance <= threshold fails the configuration
    cutoff: float,                                       # pruning level: threshold (validity) or BIG (exact)
    # Scratch:
    link_pose: wp.array2d(dtype=wp.transform),           # [M, L] world_from_link
    # Out:
    clearance: wp.array(dtype=float),                    # [M] [m] (see the module docstring); BIG if skipped
    group_fail: wp.array(dtype=int),                     # [G] first failing edge per group, preset NO_FAILURE
):
    m = wp.tid()
    e = int(-1)
    g = int(-1)
    if mode == 1:
        e = edge_first  # binary search: edge_offsets[e] <= sample < edge_offsets[hi]
        hi = edge_last
        sample = m + edge_offsets[edge_first]
        while hi - e > 1:
            mid = (e + hi) // 2
            if edge_offsets[mid] <= sample:
                e = mid
            else:
                hi = mid
        g = edge_group[e]
        if group_fail[g] <= e:
            clearance[m] = BIG
            return
        n = edge_offsets[e + 1] - edge_offsets[e]
        k = (n // 2 + (sample - edge_offsets[e]) * edge_strides[e]) % n  # middle first, then spread out
        t = float(k) / float(wp.max(n - 1, 1))
        for j in range(q.shape[1]):
            q[m, j] = edge_qa[e, j] + t * (edge_qb[e, j] - edge_qa[e, j])
    fk_tree(q, m, base_pose, link_parent, link_parent_from_joint, link_joint_type, link_joint_axis, link_q_index,
            link_q_fixed, link_pose)
    best = float(BIG)
    failed = bool(False)
    # robot spheres against the world
    for l in range(link_parent.shape[0]):
        n_s = link_sphere_count[l]
        if n_s > 0 and not failed:
            T = link_pose[m, l]
            cb = wp.transform_point(T, link_bound_local[l])
            rb = link_bound_radius[l]
            s0 = link_sphere_start[l]
            for kind in range(PRIMITIVE_KINDS):
                for k in range(primitive_count(world, kind)):
                    if not failed:
                        db = primitive_clearance(cb, rb, world, kind, k)
                        if db < wp.min(best, cutoff):
                            for s in range(s0, s0 + n_s):
                                d = primitive_clearance(wp.transform_point(T, sphere_local[s]), sphere_radius[s],
                                                        world, kind, k)
                                best = wp.min(best, d)
                            if best <= threshold:
                                failed = True
    # self-collision, link pair by link pair
    for kp in range(self_link_pairs.shape[0]):
        if not failed:
            la = self_link_pairs[kp][0]
            lb = self_link_pairs[kp][1]
            Ta = link_pose[m, la]
            Tb = link_pose[m, lb]
            db = (wp.length(wp.transform_point(Ta, link_bound_local[la]) - wp.transform_point(Tb, link_bound_local[lb]))
                  - link_bound_radius[la] - link_bound_radius[lb])
            if db < wp.min(best, cutoff):
                sa0 = link_sphere_start[la]
                sb0 = link_sphere_start[lb]
                cb = wp.transform_point(Tb, link_bound_local[lb])
                for sa in range(sa0, sa0 + link_sphere_count[la]):
                    ca = wp.transform_point(Ta, sphere_local[sa])
                    ra = sphere_radius[sa]
                    # this sphere against link b's bound first
                    if wp.length(ca - cb) - ra - link_bound_radius[lb] < wp.min(best, cutoff):
                        for sb in range(sb0, sb0 + link_sphere_count[lb]):
                            d = wp.length(ca - wp.transform_point(Tb, sphere_local[sb])) - ra - sphere_radius[sb]
                            best = wp.min(best, d)
                if best <= threshold:
                    failed = True
    # held object against the world and against the arm
    n_a = attached_local.shape[0]
    if n_a > 0 and not failed:
        Th = link_pose[m, attach_link]
        cb = wp.transform_point(Th, attached_bound_local)
        for kind in range(PRIMITIVE_KINDS):
            for k in range(primitive_count(world, kind)):
                if not failed:
                    db = primitive_clearance(cb, attached_bound_radius, world, kind, k)
                    if db < wp.min(best, cutoff):
                        for a in range(n_a):
                            d = primitive_clearance(wp.transform_point(Th, attached_local[a]), attached_radius[a],
                                                    world, kind, k)
                            best = wp.min(best, d)
                        if best <= threshold:
                            failed = True
        for v in range(attached_vs_links.shape[0]):
            if not failed:
                l = attached_vs_links[v]
                T = link_pose[m, l]
                db = (wp.length(cb - wp.transform_point(T, link_bound_local[l])) - attached_bound_radius
                      - link_bound_radius[l])
                if db < wp.min(best, cutoff):
                    s0 = link_sphere_start[l]
                    for s in range(s0, s0 + link_sphere_count[l]):
                        cs = wp.transform_point(T, sphere_local[s])
                        for a in range(n_a):
                            d = (wp.length(cs - wp.transform_point(Th, attached_local[a])) - sphere_radius[s]
                                 - attached_radius[a])
                            best = wp.min(best, d)
                    if best <= threshold:
                        failed = True
    clearance[m] = best
    if failed and mode == 1:
        wp.atomic_min(group_fail, g, e)
