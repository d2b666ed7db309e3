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

from .collision import PRIMITIVE_KINDS, HeldObject, Primitives, RobotSpheres, primitive_clearance, primitive_count
from .kinematics import LinkTree, fk_link_tree

NO_FAILURE = wp.constant(2147483647)
"""group_fail value of a group without a failing edge."""
BIG = wp.constant(1.0e30)


@wp.func
def robot_world_clearance(m: int, link_pose: wp.array2d(dtype=wp.transform), spheres: RobotSpheres,
                          world: Primitives, best: float, threshold: float, cutoff: float):
    """Smallest of `best` and the robot spheres' clearances [m] to the world at configuration row m (poses in
    link_pose[m]); each link's bound first; stops once <= threshold; links whose bound cannot beat
    min(best, cutoff) are skipped."""
    for l in range(spheres.link_count.shape[0]):
        n_s = spheres.link_count[l]
        if n_s > 0 and best > threshold:
            T = link_pose[m, l]
            cb = wp.transform_point(T, spheres.bound_local[l])
            rb = spheres.bound_radius[l]
            s0 = spheres.link_start[l]
            for kind in range(PRIMITIVE_KINDS):
                for k in range(primitive_count(world, kind)):
                    if best > threshold:
                        if primitive_clearance(cb, rb, world, kind, k) < wp.min(best, cutoff):
                            for s in range(s0, s0 + n_s):
                                d = primitive_clearance(wp.transform_point(T, spheres.local[s]), spheres.radius[s],
                                                        world, kind, k)
                                best = wp.min(best, d)
    return best


@wp.func
def robot_self_clearance(m: int, link_pose: wp.array2d(dtype=wp.transform), spheres: RobotSpheres,
                         self_link_pairs: wp.array(dtype=wp.vec2i), best: float, threshold: float, cutoff: float):
    """Smallest of `best` and the self-collision clearances [m] of configuration row m, link pair by link pair
    (pair bound, then each sphere against the other link's bound); stops once <= threshold."""
    for kp in range(self_link_pairs.shape[0]):
        if best > threshold:
            la = self_link_pairs[kp][0]
            lb = self_link_pairs[kp][1]
            Ta = link_pose[m, la]
            Tb = link_pose[m, lb]
            cb = wp.transform_point(Tb, spheres.bound_local[lb])
            rb = spheres.bound_radius[lb]
            db = wp.length(wp.transform_point(Ta, spheres.bound_local[la]) - cb) - spheres.bound_radius[la] - rb
            if db < wp.min(best, cutoff):
                sb0 = spheres.link_start[lb]
                for sa in range(spheres.link_start[la], spheres.link_start[la] + spheres.link_count[la]):
                    ca = wp.transform_point(Ta, spheres.local[sa])
                    ra = spheres.radius[sa]
                    if wp.length(ca - cb) - ra - rb < wp.min(best, cutoff):
                        for sb in range(sb0, sb0 + spheres.link_count[lb]):
                            d = wp.length(ca - wp.transform_point(Tb, spheres.local[sb])) - ra - spheres.radius[sb]
                            best = wp.min(best, d)
    return best


@wp.func
def held_clearance(m: int, link_pose: wp.array2d(dtype=wp.transform), spheres: RobotSpheres, held: HeldObject,
                   world: Primitives, best: float, threshold: float, cutoff: float):
    """Smallest of `best` and the held object's clearances [m] to the world and to the links held.vs_links at
    configuration row m (bounds first); stops once <= threshold."""
    n_a = held.local.shape[0]
    if n_a == 0 or best <= threshold:
        return best
    Th = link_pose[m, held.link]
    cb = wp.transform_point(Th, held.bound_local)
    for kind in range(PRIMITIVE_KINDS):
        for k in range(primitive_count(world, kind)):
            if best > threshold:
                if primitive_clearance(cb, held.bound_radius, world, kind, k) < wp.min(best, cutoff):
                    for a in range(n_a):
                        d = primitive_clearance(wp.transform_point(Th, held.local[a]), held.radius[a], world, kind, k)
                        best = wp.min(best, d)
    for v in range(held.vs_links.shape[0]):
        if best > threshold:
            l = held.vs_links[v]
            T = link_pose[m, l]
            db = (wp.length(cb - wp.transform_point(T, spheres.bound_local[l])) - held.bound_radius
                  - spheres.bound_radius[l])
            if db < wp.min(best, cutoff):
                s0 = spheres.link_start[l]
                for s in range(s0, s0 + spheres.link_count[l]):
                    cs = wp.transform_point(T, spheres.local[s])
                    for a in range(n_a):
                        d = wp.length(cs - wp.transform_point(Th, held.local[a])) - spheres.radius[s] - held.radius[a]
                        best = wp.min(best, d)
    return best


@wp.func
def configuration_clearance(q: wp.array2d(dtype=float), m: int, tree: LinkTree, spheres: RobotSpheres,
                            self_link_pairs: wp.array(dtype=wp.vec2i), held: HeldObject, world: Primitives,
                            threshold: float, cutoff: float, link_pose: wp.array2d(dtype=wp.transform)):
    """Clearance [m] of configuration row m of q (module docstring: exact with cutoff = BIG, else only its
    comparison with threshold counts): FK into link_pose[m], then world, self and held-object pairs."""
    fk_link_tree(q, m, tree, link_pose)
    best = robot_world_clearance(m, link_pose, spheres, world, float(BIG), threshold, cutoff)
    best = robot_self_clearance(m, link_pose, spheres, self_link_pairs, best, threshold, cutoff)
    return held_clearance(m, link_pose, spheres, held, world, best, threshold, cutoff)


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
    # In: robot, held object, world
    tree: LinkTree,                                      # kernels/kinematics.py
    spheres: RobotSpheres,                               # contiguous per link, with link bounds
    self_link_pairs: wp.array(dtype=wp.vec2i),           # [K] link pairs checked for self-collision
    held: HeldObject,                                    # spheres on link held.link (none: empty arrays)
    world: Primitives,                                   # kernels/collision.py CollisionWorld.primitives()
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
    best = configuration_clearance(q, m, tree, spheres, self_link_pairs, held, world, threshold, cutoff, link_pose)
    clearance[m] = best
    if best <= threshold and mode == 1:
        wp.atomic_min(group_fail, g, e)


class RecordedCheck:
    """check_configurations_kernel recorded once over fixed buffers (wp.launch record_cmd); a launch repacks
    only the scalars that changed and the thread count.

    Args:
        device: Warp device; args: every kernel argument by name (the SCALARS are their first values).
    """

    SCALARS = ("mode", "edge_first", "edge_last", "threshold", "cutoff")

    def __init__(self, device, args: dict):
        labels = [a.label for a in check_configurations_kernel.adj.args]
        missing = set(labels) - set(args)
        if missing:
            raise ValueError(f"check_configurations_kernel arguments missing: {sorted(missing)}")
        self.cmd = wp.launch(check_configurations_kernel, dim=1, device=device, record_cmd=True,
                             inputs=[args[k] for k in labels])
        self.index = {k: labels.index(k) for k in self.SCALARS}
        self.values = {k: args[k] for k in self.SCALARS}
        self.dim = 1

    def __call__(self, m: int, **scalars) -> None:
        """Launch over m configurations with the given scalar arguments (mode, edge_first, ...)."""
        for k, v in scalars.items():
            if self.values[k] != v:
                self.cmd.set_param_at_index(self.index[k], v)
                self.values[k] = v
        if m != self.dim:
            self.cmd.set_dim(m)
            self.dim = m
        self.cmd.launch()
