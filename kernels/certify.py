"""Certified collision checks of one configuration and of one straight joint-space edge, as `wp.func`s for
planners that run whole searches in one kernel (kernels/rrt_connect.py, kernels/shortcut.py).

The collision model and its traversal are the fused validity kernel's (kernels/validity.py, `clearance_terms`:
FK of the link tree, robot spheres behind per-link bounding spheres against the world's primitives,
self-collision link pairs, and the held object against the world and the links not rigid with the TCP),
called here with the threshold as offset and per-term scales, so the checker and the in-kernel planners run
one traversal. A configuration is in collision when any clearance is <= `threshold` [m], as in the validity
kernel.

Certified radius. Besides validity, `certified_radius` returns a radius r [m] (a lower bound): every
configuration q' with sum_j L_j |q'_j - q_j| < r is collision-free too. L_j [m/rad] is the checker's
per-joint Lipschitz bound (planning/motion/checker.py: no robot or held-object point moves more than
sum_j L_j |dq_j|). A point of link l moves at most kappa_l times that, kappa_l = max_j L_lj / L_j in [0, 1]
with L_lj the same walk's bound for joint j and link l alone (0 for joints that do not move l; kappa of
the fixed base link is 0, of the hand about 0.9), so its clearance d to a fixed obstacle shrinks by at
most kappa_l sum_j L_j |dq_j|. A clearance between two moving parts a, b (self-collision, held object vs
robot) depends only on the joints below their deepest common ancestor link (the others move both rigidly
together) and shrinks by at most kappa_ab times it, kappa_ab = max_j (L_aj + L_bj) / L_j over those
joints (at most 2): r = min(min_world (d - threshold) / kappa_l, min_pairs (d - threshold) / kappa_ab),
capped at `cap` [m] (the kernel only looks closer than `cap`, pruning links by their bounding spheres at
that level). r > 0 if and only if the configuration is
valid. This is conservative advancement (Schwarzer, Saha and Latombe, "Exact collision checking of robot
paths", WAFR 2002, use the same kind of distance-over-motion-bound argument).

Edges. Along an edge a -> b the motion of each term is known, so inside an edge the clearance excess of term T
is divided by its own rate Lambda_T = sum_j L_Tj |b_j - a_j| [m per unit t] (L_Tj: `term_bounds`, the walk's
bound of that clearance per joint) instead of kappa_T sum_j L_j |dq_j|: a configuration at t with such a radius
rho [in t] covers t +- rho; the edge's ends keep their stored radii r, which cover r / Lambda (Lambda = sum_j
L_j |b_j - a_j|). `edge_free` starts from the two ends and splits every interval of t that its ends do not cover
at the middle of the uncovered gap, depth first, until every interval is covered or at most 1 / n long, n =
max(max_j |dq_j| / angular_resolution, Lambda / resolution) being the checker's own sample count; a sample in
the middle of an uncovered gap needs a radius of only half the gap to cover it, so its radius is looked for only
up to that plus one step 1 / n (terms farther away are not opened; the step keeps float32 rounding of t from
leaving an uncovered sliver, which split without end): far from everything an edge costs a few configurations, near
obstacles it is sampled at least as finely as CollisionChecker samples it, and a collision in the middle of an
edge is found by its first configuration.

Link rates. Along an edge the walk's rate of link l's world term is a constant, Lambda_l = sum_j L_lj |dq_j|, with
L_lj the chain length from joint j down to l plus l's reach: the farthest link l could be from joint j's axis.
At a sample the actual distances are known: every point of l's bounding sphere (centre c, radius R) moves at
t at most alpha_l = sum_x |dq_x| (dist(c, axis_x) + R) over l's actuated ancestors x (|dq_x| for a prismatic
x). Farther along the edge the distances grow by at most beta_l per unit t, beta_l = sum_x |dq_x| sum_{y below
x} Lc_ly |dq_y| (Lc_ly = centre_bounds: the largest distance of c from y's axis; joint x itself and the joints
above it do not change c's distance from x's axis), so over s <= level the link moves at most
s (alpha_l + beta_l level / 2). The rate used is the smaller of that and Lambda_l (both bound the motion):
about 0.5-0.9 of Lambda_l for the hand, fingers and wrist links of a Panda, so edges near obstacles need fewer
samples (20 % fewer evaluations on the published problem set). Self-collision and held-object terms keep
their walk rates.

Culled primitives. Inside an edge a sample opens link l's world primitive k only where that primitive's clearance
to l's bounding sphere, less the threshold, is below the sample's level times its rate, which is at most
level_max Lambda_l (level_max = cap / Lambda, Lambda_l the walk's rate). The bound's centre moves at most
M_l = sum_x Lc_lx |dq_x| per unit t (Lc = centre_bounds), and a clearance to a primitive is 1-Lipschitz in the
centre, so from the edge's first sample, at t0, a primitive whose clearance there exceeds level_max Lambda_l +
threshold + max(t0, 1 - t0) M_l (plus 0.1 mm for float32 rounding) is never opened anywhere on the edge: it
is culled for the whole edge (`edge_live`, a bit per primitive, the first 64), the bounding test included.
Self-collision pairs likewise: pair (a, b) is opened only where its bounds' gap less the threshold is below
level times its rate (at most level_max Lambda_ab), and the gap changes by at most M_a + M_b per unit t. The
answers are the same (`cull` 0 turns it off, for tests and comparisons).
"""

from __future__ import annotations

from typing import Any

import warp as wp

from .collision import PRIMITIVE_KINDS, HeldObject, Primitives, RobotSpheres, primitive_clearance, primitive_count
from .kinematics import JOINT_REVOLUTE, LinkTree, fk_link_tree
from .lanes import lanes_or, leads, owns
from .validity import clearance_terms


@wp.struct
class CheckModel:
    """The robot, held object and world of one CollisionChecker, with the level and resolution of checks.

    tree, spheres, self_link_pairs, held, world: the robot, held object and world as kernels/validity.py's
    check_configurations_kernel takes them (the checker's own structs); lipschitz [dof] [m/rad];
    term_bounds [T, dof] [m/rad]: per term (L links vs the world, K self-collision pairs, the held object vs
    the world, V held-object-vs-link pairs) the Lipschitz bound of its clearance per joint; kappa_scale
    [1, T]: 1 / kappa of each term; centre_bounds [L, dof] [m/rad]: the largest distance of link l's
    bounding-sphere centre from joint j's axis over all configurations (1 for a prismatic joint, 0 for joints
    that do not move l); edge_scale [rows, T]: scratch, 1 / each term's motion per unit t along the edge a
    row checks; edge_world [rows, L]: scratch, per link its edge's constant rate, growth (module docstring,
    "Link rates") and bound-centre motion per unit t; edge_live [rows, L + 1]: scratch, per link the world
    primitives its edge can open, then the self-collision pairs it can (module docstring, "Culled
    primitives"); edge_axis [rows, L]: scratch, at an edge sample the world direction of each revolute link's
    joint axis; cull: 1 to cull them, 0 not;
    threshold, cap, resolution [m]; angular_resolution [rad]; evaluations: a counter per scratch row that
    certified_radius increments (one row per thread)."""

    tree: LinkTree
    spheres: RobotSpheres
    self_link_pairs: wp.array(dtype=wp.vec2i)
    held: HeldObject
    world: Primitives
    lipschitz: wp.array(dtype=float)
    term_bounds: wp.array2d(dtype=float)
    kappa_scale: wp.array2d(dtype=float)
    centre_bounds: wp.array2d(dtype=float)
    edge_scale: wp.array2d(dtype=float)
    edge_world: wp.array2d(dtype=wp.vec3)
    edge_live: wp.array2d(dtype=wp.uint64)
    edge_axis: wp.array2d(dtype=wp.vec3)
    cull: int
    threshold: float
    cap: float
    resolution: float
    angular_resolution: float
    evaluations: wp.array(dtype=int)  # [rows] configurations evaluated, per scratch row (statistics)


@wp.func
def certified_radius(m: CheckModel, q: wp.array2d(dtype=float), i: int, link_pose: wp.array2d(dtype=wp.transform),
                     scales: wp.array2d(dtype=float), srow: int, level: float, lanes: Any):
    """Certified radius of configuration row i of q (module docstring): the smallest clearance excess over
    m.threshold of every term t (kernels/validity.py's clearance terms: links vs the world, self-collision
    pairs, held object vs the world and vs links) times scales[srow, t], looked for up to `level`; > 0 if and
    only if the configuration is valid. Writes the link poses of row i to link_pose[i, :] and counts the
    evaluation in m.evaluations[i]. The terms are divided among `lanes` (kernels/lanes.py; the int 0: one
    thread), and every lane gets the radius."""
    if leads(lanes):
        m.evaluations[i] = m.evaluations[i] + 1
    fk_link_tree(q, i, m.tree, link_pose)
    return clearance_terms(i, m.spheres, m.self_link_pairs, m.held, m.world, level, 0.0, level, m.threshold, scales,
                           srow, link_pose, int(0), lanes)


@wp.func
def row_radius(m: CheckModel, src: wp.array2d(dtype=float), row: int, q: wp.array2d(dtype=float), i: int,
               link_pose: wp.array2d(dtype=wp.transform), lanes: Any):
    """certified_radius of configuration src[row] (copied to the scratch row q[i])."""
    for j in range(q.shape[1]):
        q[i, j] = src[row, j]
    return certified_radius(m, q, i, link_pose, m.kappa_scale, 0, m.cap, lanes)


@wp.func
def _link_edge_terms(m: CheckModel, nodes: wp.array2d(dtype=float), ra: int, rb: int, l: int):
    """Edge constants of link l's world term (module docstring, "Link rates"): (the walk's rate Lambda_l =
    sum_j term_bounds[l, j] |dq_j|, the growth beta_l = sum_x |dq_x| sum_{y below x} centre_bounds[l, y]
    |dq_y| over l's actuated ancestors x, y, the bound centre's motion bound M_l = sum_x centre_bounds[l, x]
    |dq_x|) for the edge nodes[ra] -> nodes[rb]."""
    rate = float(0.0)
    for j in range(nodes.shape[1]):
        rate += m.term_bounds[l, j] * wp.abs(nodes[rb, j] - nodes[ra, j])
    beta = float(0.0)
    below = float(0.0)  # sum over the ancestors visited so far (below x) of centre_bounds |dq|
    x = l
    while x >= 0:
        col = m.tree.q_index[x]
        if col >= 0:
            dq = wp.abs(nodes[rb, col] - nodes[ra, col])
            beta += dq * below
            below += m.centre_bounds[l, col] * dq
        x = m.tree.parent[x]
    return wp.vec3(rate, beta, below)


@wp.func
def _joint_axes(m: CheckModel, i: int, link_pose: wp.array2d(dtype=wp.transform)):
    """m.edge_axis[i, x]: the world direction of each actuated revolute link x's joint axis at the configuration
    whose link poses are link_pose[i] (once per sample, for every link below x: `_link_rate_here`)."""
    for x in range(m.edge_axis.shape[1]):
        if m.tree.q_index[x] >= 0 and m.tree.joint_type[x] == JOINT_REVOLUTE:
            m.edge_axis[i, x] = wp.quat_rotate(wp.transform_get_rotation(link_pose[i, x]), m.tree.joint_axis[x])


@wp.func
def _link_rate_here(m: CheckModel, nodes: wp.array2d(dtype=float), ra: int, rb: int, i: int,
                    link_pose: wp.array2d(dtype=wp.transform), l: int):
    """alpha_l [m per unit t]: how fast link l's bounding sphere moves along the edge at the configuration whose
    link poses are link_pose[i] and joint axes m.edge_axis[i] (sum over l's actuated ancestors x of |dq_x| times
    the distance of the bound's centre from x's axis plus the bound's radius; |dq_x| for a prismatic x)."""
    centre = wp.transform_point(link_pose[i, l], m.spheres.bound_local[l])
    radius = m.spheres.bound_radius[l]
    alpha = float(0.0)
    x = l
    while x >= 0:
        col = m.tree.q_index[x]
        if col >= 0:
            dq = wp.abs(nodes[rb, col] - nodes[ra, col])
            if m.tree.joint_type[x] == JOINT_REVOLUTE:
                origin = wp.transform_get_translation(link_pose[i, x])
                alpha += dq * (wp.length(wp.cross(centre - origin, m.edge_axis[i, x])) + radius)
            else:
                alpha += dq
        x = m.tree.parent[x]
    return alpha


CULL_SLACK = 1.0e-4  # [m] float32 rounding of FK and distances between the culling sample and later ones


@wp.func
def _cull_terms(m: CheckModel, i: int, link_pose: wp.array2d(dtype=wp.transform), t: float, level_max: float,
                lanes: Any):
    """m.edge_live[i]: per link, the world primitives that row i's edge can open anywhere, then the
    self-collision pairs it can (module docstring, "Culled primitives"), from the edge's first sample at t,
    whose link poses are link_pose[i]; the tests divided among `lanes` as clearance_terms divides them."""
    every = ~wp.uint64(0)
    for l in range(m.spheres.link_count.shape[0]):
        live = every
        if m.cull != 0 and m.spheres.link_count[l] > 0:
            k = m.edge_world[i, l]
            reach = m.threshold + level_max * wp.max(k[0], 1.0e-9) + wp.max(t, 1.0 - t) * k[2] + CULL_SLACK
            centre = wp.transform_point(link_pose[i, l], m.spheres.bound_local[l])
            radius = m.spheres.bound_radius[l]
            live = wp.uint64(0)
            g = int(0)
            for kind in range(PRIMITIVE_KINDS):
                for p in range(primitive_count(m.world, kind)):
                    if g < 64 and owns(lanes, l + g):
                        if primitive_clearance(centre, radius, m.world, kind, p) < reach:
                            live = live | (wp.uint64(1) << wp.uint64(g))  # past the 64th: always tested
                    g += 1
            live = lanes_or(lanes, live)
        m.edge_live[i, l] = live
    pairs = every
    if m.cull != 0:
        n_links = m.spheres.link_count.shape[0]
        pairs = wp.uint64(0)
        for kp in range(m.self_link_pairs.shape[0]):
            la = m.self_link_pairs[kp][0]
            lb = m.self_link_pairs[kp][1]
            motion = m.edge_world[i, la][2] + m.edge_world[i, lb][2]
            reach = m.threshold + level_max / m.edge_scale[i, n_links + kp] + wp.max(t, 1.0 - t) * motion + CULL_SLACK
            gap = wp.length(wp.transform_point(link_pose[i, la], m.spheres.bound_local[la])
                            - wp.transform_point(link_pose[i, lb], m.spheres.bound_local[lb]))
            if kp < 64 and owns(lanes, kp) and gap - m.spheres.bound_radius[la] - m.spheres.bound_radius[lb] < reach:
                pairs = pairs | (wp.uint64(1) << wp.uint64(kp))
        pairs = lanes_or(lanes, pairs)
    m.edge_live[i, m.edge_live.shape[1] - 1] = pairs


@wp.func
def edge_sample_radius(m: CheckModel, nodes: wp.array2d(dtype=float), ra: int, rb: int,
                       q: wp.array2d(dtype=float), i: int, link_pose: wp.array2d(dtype=wp.transform),
                       level: float, t: float, first: bool, level_max: float, lanes: Any):
    """certified_radius [in units of t] of the edge configuration in q[i] (at t), looked for up to `level`, with
    each link's world-term rate the smaller of the edge constant and the configuration's own (module docstring,
    "Link rates"); the other terms' scales are m.edge_scale[i] as edge_free set them. The edge's `first`
    sample culls its primitives and self pairs for the whole edge (up to level_max: "Culled primitives")."""
    if leads(lanes):
        m.evaluations[i] = m.evaluations[i] + 1
    fk_link_tree(q, i, m.tree, link_pose)
    if first:
        _cull_terms(m, i, link_pose, t, level_max, lanes)
    _joint_axes(m, i, link_pose)
    few = _primitive_total(m.world) <= 64  # then a zero mask culls every primitive of the link
    for l in range(m.spheres.link_count.shape[0]):
        if m.spheres.link_count[l] > 0 and not (few and m.edge_live[i, l] == wp.uint64(0)):  # else: no use for it
            k = m.edge_world[i, l]
            rate = wp.min(k[0], _link_rate_here(m, nodes, ra, rb, i, link_pose, l) + 0.5 * level * k[1])
            m.edge_scale[i, l] = 1.0 / wp.max(rate, 1.0e-9)
    return clearance_terms(i, m.spheres, m.self_link_pairs, m.held, m.world, level, 0.0, level, m.threshold,
                           m.edge_scale, i, link_pose, m.edge_live, lanes)


@wp.func
def _primitive_total(world: Primitives):
    """The world's primitives of every kind."""
    n = int(0)
    for kind in range(PRIMITIVE_KINDS):
        n += primitive_count(world, kind)
    return n


STACK = 32  # pending intervals of a bisection (depth <= log2 of the samples per edge, plus one per level)
_Stack = wp.types.vector(length=STACK, dtype=float)


@wp.func
def edge_free(m: CheckModel, nodes: wp.array2d(dtype=float), ra: int, rb: int, r0: float, r1: float,
              q: wp.array2d(dtype=float), i: int, link_pose: wp.array2d(dtype=wp.transform), lanes: Any):
    """Whether the straight edge nodes[ra] -> nodes[rb] is valid (module docstring), given the certified
    radii r0, r1 > 0 [m] of its ends; scratch row i of q and link_pose; the checks divided among `lanes`.
    Intervals of t whose ends' reaches do not cover them (nor are at most 1 / n long) are split at the middle of
    their uncovered gap, depth first."""
    lam = float(0.0)
    widest = float(0.0)
    for j in range(q.shape[1]):
        dq = wp.abs(nodes[rb, j] - nodes[ra, j])
        lam += m.lipschitz[j] * dq
        widest = wp.max(widest, dq)
    if lam <= 0.0:
        return True
    h = 1.0 / wp.max(1.0, wp.ceil(wp.max(widest / m.angular_resolution, lam / m.resolution) - 1.0e-9))
    n_links = m.spheres.link_count.shape[0]
    for term in range(m.term_bounds.shape[0]):  # each term's motion per unit t along this edge [m]
        if term < n_links:
            m.edge_world[i, term] = _link_edge_terms(m, nodes, ra, rb, term)
        else:
            rate = float(0.0)
            for j in range(q.shape[1]):
                rate += m.term_bounds[term, j] * wp.abs(nodes[rb, j] - nodes[ra, j])
            m.edge_scale[i, term] = 1.0 / wp.max(rate, 1.0e-9)
    level = m.cap / lam
    s_ta = _Stack()
    s_ra = _Stack()
    s_tb = _Stack()
    s_rb = _Stack()
    s_ta[0] = 0.0
    s_ra[0] = r0 / lam
    s_tb[0] = 1.0
    s_rb[0] = r1 / lam
    top = int(1)
    first = bool(True)
    while top > 0:
        top -= 1
        ta = s_ta[top]
        reach_a = s_ra[top]
        tb = s_tb[top]
        reach_b = s_rb[top]
        if tb - ta > wp.max(reach_a + reach_b, h):
            t = 0.5 * (ta + reach_a + tb - reach_b)
            # Half the uncovered gap plus one sampling step h: a radius this large covers the gap with h to spare
            # (float32 rounding of t cannot leave a sliver), so terms farther than that are not opened.
            need = 0.5 * (tb - reach_b - ta - reach_a) + h
            if top + 2 > STACK:  # out of stack: step on from the start side instead
                t = ta + wp.max(reach_a, h)
                need = level
            for j in range(q.shape[1]):
                q[i, j] = nodes[ra, j] + t * (nodes[rb, j] - nodes[ra, j])
            # r in units of t; the edge's first sample culls primitives and self pairs for the rest of it
            r = edge_sample_radius(m, nodes, ra, rb, q, i, link_pose, wp.min(level, need), t, first, level, lanes)
            first = False
            if r <= 0.0:
                return False
            s_ta[top] = t  # [t, tb] stays below [ta, t] on the stack
            s_ra[top] = r
            s_tb[top] = tb
            s_rb[top] = reach_b
            top += 1
            if top < STACK:
                s_ta[top] = ta
                s_ra[top] = reach_a
                s_tb[top] = t
                s_rb[top] = r
                top += 1
    return True


@wp.kernel(enable_backward=False)
def certified_radius_kernel(
    # In:
    m: CheckModel,
    q: wp.array2d(dtype=float),                    # [N, dof] configurations [rad]
    # Scratch:
    link_pose: wp.array2d(dtype=wp.transform),     # [N, L]
    # Out:
    radius: wp.array(dtype=float),                 # [N] certified radius [m]
):
    i = wp.tid()
    radius[i] = certified_radius(m, q, i, link_pose, m.kappa_scale, 0, m.cap, int(0))


@wp.kernel(enable_backward=False)
def edge_free_kernel(
    # In:
    m: CheckModel,
    ends: wp.array2d(dtype=float),                 # [2 E, dof] edge e runs from row 2 e to row 2 e + 1 [rad]
    # Scratch:
    q: wp.array2d(dtype=float),                    # [E, dof]
    link_pose: wp.array2d(dtype=wp.transform),     # [E, L]
    # Out:
    free: wp.array(dtype=int),                     # [E] 1 if the edge is valid
):
    e = wp.tid()
    r0 = row_radius(m, ends, 2 * e, q, e, link_pose, int(0))
    r1 = row_radius(m, ends, 2 * e + 1, q, e, link_pose, int(0))
    free[e] = int(r0 > 0.0 and r1 > 0.0 and edge_free(m, ends, 2 * e, 2 * e + 1, r0, r1, q, e, link_pose, int(0)))


def scratch(model: CheckModel, rows: int) -> None:
    """Gives `model` evaluation counters and edge scratch rows for `rows` threads (new ones if its own are fewer
    or sized for another term count)."""
    terms = model.term_bounds.shape[0]
    if model.evaluations is None or model.evaluations.shape[0] < rows or model.edge_scale.shape[1] != terms:
        device = model.lipschitz.device
        model.evaluations = wp.zeros(rows, dtype=int, device=device)
        model.edge_scale = wp.zeros((rows, terms), dtype=float, device=device)
        model.edge_world = wp.zeros((rows, model.spheres.link_count.shape[0]), dtype=wp.vec3, device=device)
        model.edge_live = wp.zeros((rows, model.spheres.link_count.shape[0] + 1), dtype=wp.uint64, device=device)
        model.edge_axis = wp.zeros((rows, model.tree.parent.shape[0]), dtype=wp.vec3, device=device)


def certified_radii(model: CheckModel, q: wp.array) -> wp.array:
    """Certified radius [m] of each configuration q [N, dof] (a float array [N]), one thread each."""
    n = q.shape[0]
    scratch(model, n)
    radius = wp.empty(n, dtype=float, device=q.device)
    link_pose = wp.empty((n, model.tree.parent.shape[0]), dtype=wp.transform, device=q.device)
    wp.launch(certified_radius_kernel, dim=n, device=q.device, inputs=[model, q, link_pose], outputs=[radius])
    return radius


def edges_free(model: CheckModel, ends: wp.array) -> wp.array:
    """Whether each straight edge ends[2 e] -> ends[2 e + 1] (ends [2 E, dof]) is valid, int array [E] of 0/1."""
    n = ends.shape[0] // 2
    scratch(model, n)
    free = wp.empty(n, dtype=int, device=ends.device)
    q = wp.empty((n, ends.shape[1]), dtype=float, device=ends.device)
    link_pose = wp.empty((n, model.tree.parent.shape[0]), dtype=wp.transform, device=ends.device)
    wp.launch(edge_free_kernel, dim=n, device=ends.device, inputs=[model, ends, q, link_pose], outputs=[free])
    return free
