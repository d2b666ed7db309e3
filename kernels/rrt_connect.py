"""RRT-Connect (Kuffner and LaValle, ICRA 2000) with its whole extend / connect / nearest loop in one kernel.

One thread per tree pair: each pair grows a tree from the start and one from the goal in fixed-capacity
node arrays. An iteration draws a uniform sample (Warp's counter-based RNG, seeded from the problem seed and
the pair), extends the nearest node of one tree (brute-force nearest neighbour, Euclidean in joint space)
by at most `step` [rad] towards it, and if that edge is valid the other tree connects to the new node
greedily, `step` at a time, until it reaches it (a path) or an edge fails; the trees swap roles every
iteration. Configurations and edges are checked by kernels/certify.py (the validity kernel's collision
model, certified radii). The first iteration of a pair checks the direct edge start -> goal first.

Lanes. On a GPU one thread runs this serial code about 18 times slower than a CPU core, so a pair may be given a
block of B threads instead (`team` = wp.vec2i(0, B), launched with block_dim B): every lane runs the pair's
whole search on the same data and takes the same branches, and only the work inside a step is divided, each
configuration's collision terms (link x world primitive, self-collision pair, held-object term) and the
nearest-neighbour scan, combined by tile reductions (kernels/lanes.py, which also gives the rules such shared
code keeps). The answer is the one thread's (tests/test_rrt_kernel.py runs both on Warp's CPU blocks). `team`
= the int 0 compiles to one thread per pair, the CPU's layout. The two layouts are two kernels of one body, each
in a Warp module of its own (`search_kernel`), so a device builds only the one it runs.

A launch runs at most `iterations` iterations per pair and keeps all state (nodes, parents, certified
radii, node counts, iteration counts, RNG states) in device arrays, so the host can launch again until a
pair connects or its deadline passes; the result does not depend on how iterations are split among
launches. A pair that connects stores its ends and lowers `found` to its index (atomic min); the other
pairs stop at their next iteration (on a GPU many pairs race and the first connection wins; on the CPU the
threads run one after another, each its whole launch, so the first pair in index order that connects within
a launch wins, and a seed gives one result).

Node rows: pair p, tree t (0 grows from the start, 1 from the goal), node k is row (2 p + t) capacity + k
of `nodes` [pairs * 2 * capacity, dof]; tree roots (k = 0) are set by the host (`reset`).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import warp as wp

from .certify import CheckModel, edge_free, row_radius
from .lanes import lane_count, lane_index, lane_of, lanes_argmin, lanes_min, lanes_sync

RUNNING = wp.constant(0)
CONNECTED = wp.constant(1)
FULL = wp.constant(2)
BLOCKED = wp.constant(3)  # the start or the goal is in collision at the model's threshold
NO_PAIR = wp.constant(2147483647)


@wp.func
def _nearest(nodes: wp.array2d(dtype=float), base: int, n: int, target: wp.array2d(dtype=float), row: int,
             lanes: Any):
    """Index k < n of the node row base + k nearest to target[row] (squared Euclidean distance); the rows divided
    among the lanes."""
    best = int(0)
    best_d = float(1.0e30)
    for k in range(lane_index(lanes), n, lane_count(lanes)):
        d = float(0.0)
        for j in range(nodes.shape[1]):
            x = nodes[base + k, j] - target[row, j]
            d += x * x
        if d < best_d:
            best_d = d
            best = k
    return lanes_argmin(lanes, best_d, best)


@wp.func
def _steer(nodes: wp.array2d(dtype=float), src: int, target: wp.array2d(dtype=float), row: int, out: int,
           step: float, lanes: Any):
    """nodes[out] = nodes[src] moved towards target[row] by at most `step` [rad] (out is another row than both);
    whether it reached target[row]. Every lane has read target[row] when this returns."""
    d = float(0.0)
    for j in range(nodes.shape[1]):
        x = target[row, j] - nodes[src, j]
        d += x * x
    d = wp.sqrt(d)
    s = float(1.0)
    if d > step:
        s = step / d
    for j in range(nodes.shape[1]):
        nodes[out, j] = nodes[src, j] + s * (target[row, j] - nodes[src, j])
    lanes_sync(lanes)
    return d <= step


def _rrt_connect(
    # In:
    m: CheckModel,
    lower: wp.array(dtype=float),                  # [dof] joint limits [rad]
    upper: wp.array(dtype=float),                  # [dof]
    seed: int,                                     # RNG seed (pair p draws from stream (seed, p))
    step: float,                                   # longest tree edge [rad]
    local: float,                                  # fraction of samples drawn around the extending tree's root
    sigma: float,                                  # their standard deviation per joint [rad]
    capacity: int,                                 # nodes per tree
    iterations: int,                               # most iterations per pair in this launch
    team: Any,                                     # int 0: a thread per pair; wp.vec2i(0, B): B lanes per pair
    # In/out: search state
    nodes: wp.array2d(dtype=float),                # [pairs * 2 * capacity, dof]
    parent: wp.array(dtype=int),                   # [pairs * 2 * capacity] parent node index, -1 at a root
    radius: wp.array(dtype=float),                 # [pairs * 2 * capacity] certified radius [m]
    count: wp.array2d(dtype=int),                  # [pairs, 2] nodes per tree
    iteration: wp.array(dtype=int),                # [pairs] iterations done
    rng: wp.array(dtype=wp.uint32),                # [pairs] RNG state (set in a pair's first iteration)
    status: wp.array2d(dtype=int),                 # [pairs, 3] RUNNING/CONNECTED/FULL/BLOCKED, start-, goal-tree node
    found: wp.array(dtype=int),                    # [1] lowest pair index that connected, NO_PAIR before
    # Scratch:
    q: wp.array2d(dtype=float),                    # [pairs, dof]
    link_pose: wp.array2d(dtype=wp.transform),     # [pairs, L]
):
    p, lane = wp.tid()
    lanes = lane_of(team, lane)  # kernels/lanes.py: every lane runs the pair's search, dividing the checks
    if status[p, 0] != RUNNING:
        return
    state = rng[p]
    it = iteration[p]
    n = wp.vec2i(count[p, 0], count[p, 1])  # nodes per tree (the lanes' own copy: see kernels/lanes.py)
    root0 = 2 * p * capacity
    root1 = root0 + capacity
    for _ in range(iterations):
        if lanes_min(lanes, found[0]) != NO_PAIR:  # every lane stops at the same iteration
            break
        it += 1
        if it == 1:  # the RNG, the roots' radii and the direct edge
            state = wp.rand_init(seed, p)
            r0 = row_radius(m, nodes, root0, q, p, link_pose, lanes)
            r1 = row_radius(m, nodes, root1, q, p, link_pose, lanes)
            radius[root0] = r0
            radius[root1] = r1
            if r0 <= 0.0 or r1 <= 0.0:
                status[p, 0] = BLOCKED
                break
            if edge_free(m, nodes, root0, root1, r0, r1, q, p, link_pose, lanes):
                status[p, 0] = CONNECTED
                status[p, 1] = -1  # the direct edge
                wp.atomic_min(found, 0, p)
                break
        ta = (it - 1) % 2
        tb = 1 - ta
        base_a = (2 * p + ta) * capacity
        base_b = (2 * p + tb) * capacity
        na = n[ta]
        if na >= capacity or n[tb] >= capacity:
            status[p, 0] = FULL
            break
        new = base_a + na  # extend: the sample (in the scratch row q[p]) steered into the free row
        around_root = wp.randf(state) < local
        for j in range(nodes.shape[1]):
            x = wp.randf(state, lower[j], upper[j])
            if around_root:
                x = wp.clamp(nodes[base_a, j] + sigma * wp.randn(state), lower[j], upper[j])
            q[p, j] = x
        near = _nearest(nodes, base_a, na, q, p, lanes)
        _steer(nodes, base_a + near, q, p, new, step, lanes)
        r_new = row_radius(m, nodes, new, q, p, link_pose, lanes)
        if r_new > 0.0 and edge_free(m, nodes, base_a + near, new, radius[base_a + near], r_new, q, p, link_pose,
                                     lanes):
            radius[new] = r_new
            parent[new] = near
            n[ta] = na + 1
            count[p, ta] = na + 1
            cur = _nearest(nodes, base_b, n[tb], nodes, new, lanes)  # connect the other tree, step by step
            connected = bool(False)
            while n[tb] < capacity:
                nb = n[tb]
                row = base_b + nb
                reached = _steer(nodes, base_b + cur, nodes, new, row, step, lanes)
                r = r_new
                if not reached:
                    r = row_radius(m, nodes, row, q, p, link_pose, lanes)
                if r <= 0.0 or not edge_free(m, nodes, base_b + cur, row, radius[base_b + cur], r, q, p, link_pose,
                                             lanes):
                    break
                radius[row] = r
                parent[row] = cur
                n[tb] = nb + 1
                count[p, tb] = nb + 1
                cur = nb
                if reached:
                    status[p, 0] = CONNECTED
                    status[p, 1 + ta] = na
                    status[p, 1 + tb] = nb
                    wp.atomic_min(found, 0, p)
                    connected = True
                    break
            if connected:
                break
    iteration[p] = it
    rng[p] = state


LANES = 32  # lanes per tree pair on a GPU (the planner's default, kernels/lanes.py)
_KERNELS: dict = {}  # whether lanes -> the search kernel of that layout


def search_kernel(lanes: bool) -> wp.Kernel:
    """The search kernel for one thread per pair (`team` int) or for lanes (`team` wp.vec2i), each in a Warp module
    of its own, made at first use: a device builds only the variant it launches (a GPU the lanes, the CPU the one
    thread), and the lanes variant only at the block size of its launches (Warp builds a module once per block
    size, `warmup.compile_all` at LANES): one module with both had been built twice over on a GPU, at the default
    block size and then at the lanes', four variant builds of minutes each."""
    kernel = _KERNELS.get(lanes)
    if kernel is None:
        name = "rrt_connect_lanes_kernel" if lanes else "rrt_connect_kernel"
        kernel = _KERNELS[lanes] = wp.kernel(_rrt_connect, enable_backward=False, name=name,
                                             module=f"{__name__}.{name}")
        wp.overload(kernel, {"team": wp.vec2i if lanes else int})
    return kernel


@dataclasses.dataclass(eq=False)  # identity: recorded launches are cached per state
class RRTConnectState:
    """Device arrays of a search of `pairs` tree pairs with `capacity` nodes per tree (`search_kernel`)."""

    pairs: int
    capacity: int
    nodes: wp.array
    parent: wp.array
    radius: wp.array
    count: wp.array
    iteration: wp.array
    rng: wp.array
    status: wp.array
    found: wp.array
    q: wp.array
    link_pose: wp.array
    ends: wp.array = None  # [2, dof] start and goal of the current search (reset)
    reset_cmd: object = None  # reset_kernel's recorded launch over these arrays

    @classmethod
    def allocate(cls, *, pairs: int, capacity: int, dof: int, links: int, device) -> RRTConnectState:
        rows = 2 * pairs * capacity
        return cls(pairs, capacity, wp.zeros((rows, dof), dtype=float, device=device),
                   wp.full(rows, -1, dtype=int, device=device), wp.zeros(rows, dtype=float, device=device),
                   wp.zeros((pairs, 2), dtype=int, device=device), wp.zeros(pairs, dtype=int, device=device),
                   wp.zeros(pairs, dtype=wp.uint32, device=device), wp.zeros((pairs, 3), dtype=int, device=device),
                   wp.zeros(1, dtype=int, device=device), wp.zeros((pairs, dof), dtype=float, device=device),
                   wp.zeros((pairs, links), dtype=wp.transform, device=device))


@wp.kernel(enable_backward=False)
def reset_kernel(
    # In:
    ends: wp.array2d(dtype=float),                 # [2, dof] start, goal [rad]
    capacity: int,
    # Out:
    nodes: wp.array2d(dtype=float),                # [pairs * 2 * capacity, dof]
    count: wp.array2d(dtype=int),                  # [pairs, 2]
    iteration: wp.array(dtype=int),                # [pairs]
    status: wp.array2d(dtype=int),                 # [pairs, 3]
    found: wp.array(dtype=int),                    # [1]
):
    p, t = wp.tid()  # pair p, tree t: its root, node count and (once per pair) the pair's counters
    for j in range(nodes.shape[1]):
        nodes[(2 * p + t) * capacity, j] = ends[t, j]
    count[p, t] = 1
    if t == 0:
        iteration[p] = 0
        for k in range(3):
            status[p, k] = 0
        if p == 0:
            found[0] = NO_PAIR


def reset(state: RRTConnectState, q_start: np.ndarray, q_goal: np.ndarray) -> None:
    """Trees of one root each (start, goal) in every pair, nothing searched yet (one upload and one launch,
    recorded once per state)."""
    dof = len(q_start)
    if state.ends is None:
        state.ends = wp.empty((2, dof), dtype=float, device=state.nodes.device)
        state.reset_cmd = wp.launch(reset_kernel, dim=(state.pairs, 2), device=state.nodes.device, record_cmd=True,
                                    inputs=[state.ends, state.capacity],
                                    outputs=[state.nodes, state.count, state.iteration, state.status, state.found])
    state.ends.assign(np.stack([q_start, q_goal]).astype(np.float32))
    state.reset_cmd.launch()


def run(state: RRTConnectState, model: CheckModel, lower: wp.array, upper: wp.array, *, seed: int, step: float,
        iterations: int, local: float = 0.0, sigma: float = 0.3, lanes: int = 1) -> None:
    """Launch `iterations` more iterations of every running pair (one kernel launch; `lanes` threads per pair on a
    GPU, kernels/lanes.py)."""
    RecordedSearch(state, model, lower, upper, seed=seed, step=step, local=local, sigma=sigma,
                   lanes=lanes)(iterations)


class RecordedSearch:
    """The search kernel recorded once for a search (wp.launch record_cmd): later launches set only the
    iteration count, so the CheckModel struct and the state arrays are packed once per search, not per launch.

    Args: as `run`, less the iteration count; calling it with `iterations` launches them."""

    def __init__(self, state: RRTConnectState, model: CheckModel, lower: wp.array, upper: wp.array, *, seed: int,
                 step: float, local: float = 0.0, sigma: float = 0.3, lanes: int = 1):
        self.iterations = 1
        team = int(0) if lanes == 1 else wp.vec2i(0, lanes)
        device = wp.get_device(state.nodes.device)
        block = lanes if lanes > 1 else (256 if device.is_cuda else 1)  # the CPU: pairs one after another
        kernel = search_kernel(lanes > 1)
        self.cmd = wp.launch(kernel, dim=(state.pairs, lanes), block_dim=block,
                             device=state.nodes.device, record_cmd=True,
                             inputs=[model, lower, upper, int(seed) & 0x7FFFFFFF, float(step), float(local),
                                     float(sigma), state.capacity, self.iterations, team],
                             outputs=[state.nodes, state.parent, state.radius, state.count, state.iteration,
                                      state.rng, state.status, state.found, state.q, state.link_pose])
        self.labels = [a.label for a in kernel.adj.args]
        self.index = self.labels.index("iterations")

    def configure(self, model: CheckModel, *, seed: int, step: float, local: float, sigma: float) -> None:
        """Points the recorded launch at `model` (its current field values) and these search settings: a
        search reuses the launch of an earlier one over the same state (recording packs every argument)."""
        for name, value in (("m", model), ("seed", int(seed) & 0x7FFFFFFF), ("step", float(step)),
                            ("local", float(local)), ("sigma", float(sigma))):
            self.cmd.set_param_at_index(self.labels.index(name), value)

    def __call__(self, iterations: int) -> None:
        if int(iterations) != self.iterations:
            self.iterations = int(iterations)
            self.cmd.set_param_at_index(self.index, self.iterations)
        self.cmd.launch()
