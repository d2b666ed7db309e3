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

Running minimum (mode 2, configurations): the smallest clearance of a set (a path's samples) is exact with
`cutoff` lowered, per configuration, to the smallest clearance found so far (`running`, lowered atomically):
a link that cannot come closer than that cannot change the minimum, so it is not opened. Each configuration's
own value is then exact only below the running minimum it saw (a lower bound of nothing above it), the
minimum over the set is exact below `cutoff`. On the CPU the samples of a path near an obstacle soon set a
low running minimum and the rest cost about a validity check; on the GPU it only saves work.

Clearance terms. The per-configuration functions (`clearance_terms` and the three it calls) are the one
collision traversal of the robot model: this kernel and the certified checks of kernels/certify.py (the
in-kernel planners) both call them. They lower a running value `best` by scale_t * (d - offset) over the
clearances d [m] of each term t: t = l < L the spheres of link l against the world, L + k self-collision link
pair k, L + K the held object against the world, L + K + 1 + v the held object against link held.vs_links[v];
scale_t = term_scale(scales, row, t) (a float for every term, or a [rows, T] array). A bound (link or held
object bounding sphere) is opened only when its own scaled excess is below min(best, cutoff), and the walk
stops once best <= stop. This kernel passes offset 0 and scale 1.0, so `best` is the clearance itself
(stop = threshold); certify passes its threshold as the offset and per-term motion scales, stop 0.
A link's world primitives and the self-collision pairs can also be culled beforehand: `primitive_live(live,
row, l, g)` and `pair_live(live, row, k)` (an int: everything; a [rows, L + 1] uint64 array: bit g of
live[row, l] for link l's g-th primitive in kind order, bit k of live[row, L] for pair k, the first 64 of
each only) say which are tested at all; certify culls those an edge never brings within its levels. The terms
can also be divided among the lanes of a block (`lanes`, kernels/lanes.py: world work item l + g for link l's
primitive g, pair k, held-object items after them); `clearance_terms` then returns the minimum over the lanes
to every lane. This kernel passes the int 0: one thread does every term.

Not differentiable (no adjoint is generated); lengths in metres, angles in radians.
"""

from __future__ import annotations

from typing import Any

import warp as wp

from .collision import (
    PRIMITIVE_KINDS,
    HeldObject,
    Primitives,
    RobotSpheres,
    bounding_clearance,
    primitive_clearance,
    primitive_count,
    sdf_box_local,
)
from .kinematics import LinkTree, fk_link_tree
from .lanes import lanes_min, owns

NO_FAILURE = wp.constant(2147483647)
"""group_fail value of a group without a failing edge."""
BIG = wp.constant(1.0e30)


@wp.func
def term_scale(scales: wp.array2d(dtype=float), row: int, t: int):
    """Scale of clearance term t: scales[row, t] (kernels/certify.py's per-term motion scales)."""
    return scales[row, t]


@wp.func
def term_scale(scales: float, row: int, t: int):  # noqa: F811 - a Warp overload, chosen by argument type
    """Scale of every clearance term: `scales` itself (1.0 for plain clearances)."""
    return scales


@wp.func
def primitive_live(live: wp.array2d(dtype=wp.uint64), row: int, l: int, g: int):
    """Whether link l's g-th world primitive (kind order) is tested in scratch row `row`: bit g of live[row, l]
    (primitives past the 64th always are)."""
    if g >= 64:
        return True
    return ((live[row, l] >> wp.uint64(g)) & wp.uint64(1)) != wp.uint64(0)


@wp.func
def primitive_live(live: int, row: int, l: int, g: int):  # noqa: F811 - a Warp overload, chosen by argument type
    """Every primitive is tested (no culling)."""
    return True


@wp.func
def pair_live(live: wp.array2d(dtype=wp.uint64), row: int, k: int):
    """Whether self-collision pair k is tested in scratch row `row`: bit k of the row's last column (pairs past
    the 64th always are)."""
    if k >= 64:
        return True
    return ((live[row, live.shape[1] - 1] >> wp.uint64(k)) & wp.uint64(1)) != wp.uint64(0)


@wp.func
def pair_live(live: int, row: int, k: int):  # noqa: F811 - a Warp overload, chosen by argument type
    """Every pair is tested (no culling)."""
    return True


@wp.func
def spheres_world(T: wp.transform, local: wp.array(dtype=wp.vec3), radius: wp.array(dtype=float), s0: int, n: int,
                  cb: wp.vec3, rb: float, world: Primitives, best: float, stop: float, cutoff: float, offset: float,
                  scale: float, live: Any, row: int, l: int, lanes: Any, item0: int):
    """`best` lowered by scale * (d - offset) for the clearance d [m] of spheres s0 .. s0 + n (centres `local`
    in frame T) to each world primitive whose clearance to their bound (world centre cb, radius rb) gives a
    value below min(best, cutoff) (tested after `bounding_clearance`, which rules out most far primitives
    without a rotation: 15 % of a validity check on the published set); stops once best <= stop. The spheres
    of a bound opened to a box go straight from frame T into the box frame (one matrix per link and box, one
    product per sphere: 12 % of a certified check). Primitives that `primitive_live(live, row, l, g)` culls are
    skipped; primitive g is this lane's work item item0 + g (kernels/lanes.py)."""
    g = int(0)
    for kind in range(PRIMITIVE_KINDS):
        for k in range(primitive_count(world, kind)):
            live_k = primitive_live(live, row, l, g) and owns(lanes, item0 + g)
            g += 1
            if best > stop and live_k:
                level = wp.min(best, cutoff)
                if scale * (bounding_clearance(cb, rb, world, kind, k) - offset) < level:
                    if scale * (primitive_clearance(cb, rb, world, kind, k) - offset) < level:
                        if kind == 0:  # a box: the spheres straight into its frame, one matrix product each
                            rel = wp.transform_inverse(world.box_world_from_box[k]) * T
                            rot = wp.quat_to_matrix(wp.transform_get_rotation(rel))
                            pos = wp.transform_get_translation(rel)
                            half = world.box_half_extents[k]
                            for s in range(s0, s0 + n):
                                d = sdf_box_local(rot * local[s] + pos, half) - radius[s]
                                best = wp.min(best, scale * (d - offset))
                        else:
                            for s in range(s0, s0 + n):
                                d = primitive_clearance(wp.transform_point(T, local[s]), radius[s], world, kind, k)
                                best = wp.min(best, scale * (d - offset))
    return best


@wp.func
def spheres_pair(Ta: wp.transform, local_a: wp.array(dtype=wp.vec3), radius_a: wp.array(dtype=float), a0: int,
                 n_a: int, ca: wp.vec3, ra: float, Tb: wp.transform, local_b: wp.array(dtype=wp.vec3),
                 radius_b: wp.array(dtype=float), b0: int, n_b: int, cb: wp.vec3, rb: float, best: float,
                 stop: float, cutoff: float, offset: float, scale: float):
    """`best` lowered by scale * (d - offset) for the clearances d [m] between two moving sphere sets (a0 ..
    a0 + n_a of a in frame Ta, b0 .. of b in frame Tb) behind their bounds (world centres ca, cb, radii ra,
    rb): the two bounds, then each sphere of a against b's bound, then against b's spheres, all in b's frame
    (one matrix product per sphere of a); values not below min(best, cutoff) are skipped; nothing is done
    once best <= stop."""
    if best <= stop or scale * (wp.length(ca - cb) - ra - rb - offset) >= wp.min(best, cutoff):
        return best
    b_from_a = wp.transform_inverse(Tb) * Ta
    rot = wp.quat_to_matrix(wp.transform_get_rotation(b_from_a))
    pos = wp.transform_get_translation(b_from_a)
    cb_b = wp.transform_point(wp.transform_inverse(Tb), cb)  # b's bound centre in b's frame
    for u in range(a0, a0 + n_a):
        ru = radius_a[u]
        cu = rot * local_a[u] + pos
        if scale * (wp.length(cu - cb_b) - ru - rb - offset) < wp.min(best, cutoff):
            for v in range(b0, b0 + n_b):
                d = wp.length(cu - local_b[v]) - ru - radius_b[v]
                best = wp.min(best, scale * (d - offset))
    return best


@wp.func
def robot_world_clearance(m: int, link_pose: wp.array2d(dtype=wp.transform), spheres: RobotSpheres,
                          world: Primitives, best: float, stop: float, cutoff: float, offset: float, scales: Any,
                          srow: int, live: Any, lanes: Any):
    """Smallest of `best` and the robot spheres' scaled clearance excesses to the world at configuration row m
    (poses in link_pose[m]; module docstring, "Clearance terms": term l is link l); each link's bound first,
    its primitives culled by `live` (row srow); link l's primitive g is work item l + g of the lanes."""
    for l in range(spheres.link_count.shape[0]):
        n_s = spheres.link_count[l]
        if n_s > 0 and best > stop:
            T = link_pose[m, l]
            best = spheres_world(T, spheres.local, spheres.radius, spheres.link_start[l], n_s,
                                 wp.transform_point(T, spheres.bound_local[l]), spheres.bound_radius[l], world, best,
                                 stop, cutoff, offset, term_scale(scales, srow, l), live, srow, l, lanes, l)
    return best


@wp.func
def robot_self_clearance(m: int, link_pose: wp.array2d(dtype=wp.transform), spheres: RobotSpheres,
                         self_link_pairs: wp.array(dtype=wp.vec2i), best: float, stop: float, cutoff: float,
                         offset: float, scales: Any, srow: int, live: Any, lanes: Any):
    """Smallest of `best` and the scaled self-collision clearance excesses of configuration row m, link pair by
    link pair (term L + k is pair k, work item k of the lanes; pair bound, then each sphere against the other
    link's bound), the pairs that `live` culls (row srow) left out."""
    n_l = spheres.link_count.shape[0]
    prev = int(-1)  # pairs come sorted by their first link: its pose and bound centre are reused
    Ta = wp.transform_identity()
    ca = wp.vec3()
    for kp in range(self_link_pairs.shape[0]):
        if not (pair_live(live, srow, kp) and owns(lanes, kp)):
            continue
        la = self_link_pairs[kp][0]
        lb = self_link_pairs[kp][1]
        if la != prev:
            Ta = link_pose[m, la]
            ca = wp.transform_point(Ta, spheres.bound_local[la])
            prev = la
        Tb = link_pose[m, lb]
        best = spheres_pair(Ta, spheres.local, spheres.radius, spheres.link_start[la], spheres.link_count[la],
                            ca, spheres.bound_radius[la], Tb, spheres.local, spheres.radius, spheres.link_start[lb],
                            spheres.link_count[lb], wp.transform_point(Tb, spheres.bound_local[lb]),
                            spheres.bound_radius[lb], best, stop, cutoff, offset, term_scale(scales, srow, n_l + kp))
    return best


@wp.func
def held_clearance(m: int, link_pose: wp.array2d(dtype=wp.transform), spheres: RobotSpheres, held: HeldObject,
                   world: Primitives, best: float, stop: float, cutoff: float, offset: float, scales: Any,
                   srow: int, t0: int, lanes: Any):
    """Smallest of `best` and the held object's scaled clearance excesses to the world (term t0) and to the
    links held.vs_links (term t0 + 1 + v, each link's spheres against the held object's bound first) at
    configuration row m; world primitive g is work item t0 + g of the lanes, link v item v."""
    n_a = held.local.shape[0]
    if n_a == 0 or best <= stop:
        return best
    Th = link_pose[m, held.link]
    ch = wp.transform_point(Th, held.bound_local)
    best = spheres_world(Th, held.local, held.radius, 0, n_a, ch, held.bound_radius, world, best, stop, cutoff,
                         offset, term_scale(scales, srow, t0), int(0), 0, 0, lanes, t0)
    for v in range(held.vs_links.shape[0]):
        if not owns(lanes, v):
            continue
        l = held.vs_links[v]
        T = link_pose[m, l]
        best = spheres_pair(T, spheres.local, spheres.radius, spheres.link_start[l], spheres.link_count[l],
                            wp.transform_point(T, spheres.bound_local[l]), spheres.bound_radius[l], Th, held.local,
                            held.radius, 0, n_a, ch, held.bound_radius, best, stop, cutoff, offset,
                            term_scale(scales, srow, t0 + 1 + v))
    return best


@wp.func
def clearance_terms(m: int, spheres: RobotSpheres, self_link_pairs: wp.array(dtype=wp.vec2i), held: HeldObject,
                    world: Primitives, best: float, stop: float, cutoff: float, offset: float,
                    scales: Any, srow: int, link_pose: wp.array2d(dtype=wp.transform), live: Any, lanes: Any):
    """Smallest of `best` and every term's scaled clearance excess (module docstring, "Clearance terms") of
    configuration row m, whose link poses are in link_pose[m]: world (its primitives culled by `live`), self and
    held-object terms in order; the terms divided among `lanes` (kernels/lanes.py: the int 0 for one thread),
    their minimum given to every lane."""
    best = robot_world_clearance(m, link_pose, spheres, world, best, stop, cutoff, offset, scales, srow, live, lanes)
    best = robot_self_clearance(m, link_pose, spheres, self_link_pairs, best, stop, cutoff, offset, scales, srow,
                                live, lanes)
    best = held_clearance(m, link_pose, spheres, held, world, best, stop, cutoff, offset, scales, srow,
                          spheres.link_count.shape[0] + self_link_pairs.shape[0], lanes)
    return lanes_min(lanes, best)


@wp.func
def configuration_clearance(q: wp.array2d(dtype=float), m: int, tree: LinkTree, spheres: RobotSpheres,
                            self_link_pairs: wp.array(dtype=wp.vec2i), held: HeldObject, world: Primitives,
                            threshold: float, cutoff: float, link_pose: wp.array2d(dtype=wp.transform)):
    """Clearance [m] of configuration row m of q (module docstring: exact with cutoff = BIG, else only its
    comparison with threshold counts): FK into link_pose[m], then world, self and held-object pairs."""
    fk_link_tree(q, m, tree, link_pose)
    return clearance_terms(m, spheres, self_link_pairs, held, world, float(BIG), threshold, cutoff, 0.0, 1.0, 0,
                           link_pose, int(0), int(0))


@wp.kernel(enable_backward=False)
def check_configurations_kernel(
    # In: configurations (mode 0, 2) or straight edges (mode 1)
    mode: int,                                           # 0: check q; 1: interpolate the edges into q, check;
                                                         # 2: as 0, pruned at the running minimum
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
    running: wp.array(dtype=float),                      # [1] mode 2: smallest clearance so far, preset cutoff
):
    m = wp.tid()
    level = cutoff
    if mode == 2:
        level = wp.min(cutoff, running[0])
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
    best = configuration_clearance(q, m, tree, spheres, self_link_pairs, held, world, threshold, level, link_pose)
    clearance[m] = best
    if best <= threshold and mode == 1:
        wp.atomic_min(group_fail, g, e)
    if mode == 2 and best < level:
        wp.atomic_min(running, 0, best)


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
