"""RRT-Connect on the host (registered as "rrtc_host": the reference of the in-kernel "rrtc" of
rrt_kernel.py) and RRT*, with batched collision checks.

Both grow trees of joint configurations on the host (NumPy) and hand every edge check to the batched
CollisionChecker. RRT-Connect extends `batch` random samples per iteration and checks, in one kernel pass,
all the extensions together with the connect attempts of the other tree towards every new node (each a
chain of `range`-long edges checked in order; the first iteration's pass also holds the direct edge from
start to goal): an iteration is one launch and one read back. Connect attempts towards extensions that turn
out invalid are checked for nothing, but the tree grows exactly as if they had been checked after the
extensions, so the path is the same as with two passes per iteration. RRT* (bidirectional, RRT*-Connect)
checks all the edges to a new node's k nearest neighbours in one pass and rewires with them (a straight
joint-space edge is valid in both directions). Deterministic for a seed.

Options (MotionProblem.options): range [rad] (longest tree edge, default 0.6), batch (RRT-Connect samples
per iteration, default 4 on the CPU and 64 on a GPU), max_nodes; RRT* also k_max (neighbours, 12) and
refine_iterations after the first solution (200).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import NoPathError
from tiptop_warp.planning.motion.problem import MotionProblem, PlannerOutput, default_batch, uniform_samples

RRT_CONNECT_OPTIONS = ("range", "batch", "max_nodes")  # the problem options rrt_connect reads (docstring)
RRT_STAR_OPTIONS = ("range", "k_max", "refine_iterations", "max_nodes")

RANGE = 0.6  # [rad] longest tree edge


class Tree:
    """Configurations [n, dof] with parent indices (-1 for the root), growable."""

    def __init__(self, root: np.ndarray, capacity: int = 1024):
        self.nodes = np.empty((capacity, len(root)))
        self.parent = np.empty(capacity, np.int64)
        self.nodes[0], self.parent[0], self.n = root, -1, 1

    def add(self, q: np.ndarray, parents: np.ndarray) -> np.ndarray:
        q = np.atleast_2d(q)
        k = len(q)
        if self.n + k > len(self.nodes):
            cap = max(2 * len(self.nodes), self.n + k)
            self.nodes = np.concatenate([self.nodes, np.empty((cap - len(self.nodes), self.nodes.shape[1]))])
            self.parent = np.concatenate([self.parent, np.empty(cap - len(self.parent), np.int64)])
        idx = np.arange(self.n, self.n + k)
        self.nodes[idx], self.parent[idx] = q, parents
        self.n += k
        return idx

    def nearest(self, q: np.ndarray) -> np.ndarray:
        """Index of the nearest node (Euclidean in joint space) to each row of q [K, dof]."""
        nodes = self.nodes[:self.n]
        d = (q * q).sum(1)[:, None] - 2.0 * q @ nodes.T + (nodes * nodes).sum(1)[None]
        return d.argmin(axis=1)

    def path_to(self, i: int) -> np.ndarray:
        """Nodes from the root to node i, shape [k, dof]."""
        chain = []
        while i >= 0:
            chain.append(i)
            i = int(self.parent[i])
        return self.nodes[chain[::-1]]


def steer(a: np.ndarray, b: np.ndarray, step: float) -> np.ndarray:
    """Move from rows of a towards rows of b by at most `step` [rad] (Euclidean)."""
    d = b - a
    length = np.linalg.norm(d, axis=1, keepdims=True)
    return np.where(length > step, a + d * (step / np.maximum(length, 1e-12)), b)


def direct_path(problem: MotionProblem) -> np.ndarray | None:
    """[q_start, q_goal] if the straight edge between them is valid, else None."""
    ok = problem.checker.edges_valid(problem.q_start[None], problem.q_goal[None])[0]
    return np.stack([problem.q_start, problem.q_goal]) if ok else None


def rrt_connect(problem: MotionProblem) -> PlannerOutput:
    """Bidirectional RRT-Connect (Kuffner and LaValle 2000), `batch` extensions per iteration, each iteration
    (extensions and connect attempts, and in the first the direct edge) one kernel pass."""
    step = float(problem.option("range", RANGE))
    batch = int(problem.option("batch", default_batch(problem.robot.device, 4, 64)))
    max_nodes = int(problem.option("max_nodes", 200_000))
    rng = problem.rng(1)
    trees = [Tree(problem.q_start), Tree(problem.q_goal)]  # trees[0] grows from the start
    a = 0  # the tree that extends this iteration; the other connects towards its new nodes
    it = 0
    while True:
        it += 1
        problem.check_deadline("rrtc_host", f"{it} iterations, {trees[0].n} + {trees[1].n} nodes")
        if trees[0].n + trees[1].n > max_nodes:
            raise NoPathError(f"rrtc_host: no path within {max_nodes} tree nodes ({it} iterations)")
        ta, tb = trees[a], trees[1 - a]
        q_rand = uniform_samples(problem.robot, rng, batch)
        near = ta.nearest(q_rand)
        q_new = steer(ta.nodes[near], q_rand, step)
        chains = _chains(tb, q_new, step)
        ok, chain_ok, direct_ok = _check_iteration(problem, ta.nodes[near], q_new, chains, direct=it == 1)
        if direct_ok:
            return PlannerOutput(np.stack([problem.q_start, problem.q_goal]),
                                 stats={"iterations": 0, "nodes": 2, "direct": True})
        if ok.any():
            new_idx = ta.add(q_new[ok], near[ok])
            hit = _grow(tb, [c for c, good in zip(chains, ok) if good], chain_ok[ok])
            if hit is not None:
                k, tip = hit
                pa, pb = ta.path_to(int(new_idx[k])), tb.path_to(tip)
                path = np.concatenate([pa, pb[::-1][1:]]) if a == 0 else np.concatenate([pb, pa[::-1][1:]])
                return PlannerOutput(path, stats={"iterations": it, "nodes": trees[0].n + trees[1].n})
        a = 1 - a


@dataclasses.dataclass(frozen=True)
class _Chain:
    """A connect attempt: straight edges of at most `step` [rad] from tree node `root` to a target, points
    [n + 1, dof] (the root's configuration first, the target last)."""

    root: int
    points: np.ndarray


def _chains(tree: Tree, targets: np.ndarray, step: float) -> list[_Chain]:
    """From the nearest node of `tree` to each target [K, dof], n = ceil(distance / step) equal edges to it
    (all chains built at once; point i of a chain is root + (i * (1 / n)) (target - root), the target exact)."""
    roots = tree.nearest(targets)
    a, d = tree.nodes[roots], targets - tree.nodes[roots]
    n = np.maximum(1, np.ceil(np.linalg.norm(d, axis=1) / step)).astype(np.int64)
    k = n + 1
    c = np.repeat(np.arange(len(n)), k)
    i = np.arange(k.sum()) - np.repeat(np.cumsum(k) - k, k)
    pts = a[c] + (i * (1.0 / n[c]))[:, None] * d[c]
    last = i == n[c]
    pts[last] = targets
    return [_Chain(int(r), p) for r, p in zip(roots, np.split(pts, np.cumsum(k)[:-1]))]


def _check_iteration(problem: MotionProblem, qa: np.ndarray, qb: np.ndarray, chains: list[_Chain], direct: bool):
    """One kernel pass over the extensions qa[k] -> qb[k], every chain (edges checked in order) and optionally
    the direct edge start -> goal. Returns (extension valid [K], per chain the number of valid edges from its
    root [K], direct edge valid)."""
    k = len(qa)
    starts = [qa] + [c.points[:-1] for c in chains]
    ends = [qb] + [c.points[1:] for c in chains]
    groups = [np.arange(k)] + [np.full(len(c.points) - 1, k + j) for j, c in enumerate(chains)]
    if direct:
        starts, ends = starts + [problem.q_start[None]], ends + [problem.q_goal[None]]
        groups.append(np.array([k + len(chains)]))
    ok = problem.checker.edges_valid(np.concatenate(starts), np.concatenate(ends), groups=np.concatenate(groups))
    sizes = np.array([len(c.points) - 1 for c in chains], np.int64)
    chain_ok = np.add.reduceat(ok[k:k + sizes.sum()], np.concatenate([[0], np.cumsum(sizes)[:-1]]))
    return ok[:k], chain_ok, bool(direct and ok[-1])


def _grow(tree: Tree, chains: list[_Chain], good: np.ndarray):
    """Add each chain's valid prefix (good[k] edges; edges of a chain are checked in order) to `tree`.
    Returns (chain index, tree node at its target) for the first chain that reached its target, else None."""
    hit = None
    for k, (chain, g) in enumerate(zip(chains, good)):
        g, n = int(g), len(chain.points) - 1
        if g:
            idx = tree.add(chain.points[1:g + 1], np.concatenate([[chain.root], np.arange(tree.n, tree.n + g - 1)]))
            if g == n and hit is None:
                hit = (k, int(idx[-1]))
    return hit


class StarTree(Tree):
    """A tree with path costs [rad] and child lists, grown by RRT* insertion (choose parent, rewire)."""

    def __init__(self, root: np.ndarray):
        super().__init__(root)
        self.cost = np.zeros(len(self.nodes))
        self.children: list[list[int]] = [[]]

    def insert(self, problem: MotionProblem, target: np.ndarray, step: float, k_max: int) -> int | None:
        """Steer from the nearest node towards `target`, link the new node to the cheapest of its k nearest
        neighbours whose edge is valid (all checked in one pass) and rewire the others through it."""
        nn = int(self.nearest(target[None])[0])
        q_new = steer(self.nodes[nn][None], target[None], step)[0]
        nodes = self.nodes[:self.n]
        dist = np.linalg.norm(nodes - q_new, axis=1)
        if dist[nn] <= 1e-9:
            return None
        dof = len(q_new)
        k = min(self.n, k_max, int(np.ceil(np.e * (1.0 + 1.0 / dof) * np.log(self.n + 1))) + 1)
        near = np.argsort(dist, kind="stable")[:k]
        near = near[dist[near] <= 2.0 * step]
        if nn not in near:
            near = np.concatenate([[nn], near])
        ok = problem.checker.edges_valid(nodes[near], np.repeat(q_new[None], len(near), 0))
        if not ok.any():
            return None
        via = self.cost[near] + dist[near]
        via[~ok] = np.inf
        parent = int(near[np.argmin(via)])
        i = int(self.add(q_new, np.array([parent]))[0])
        if i >= len(self.cost):
            self.cost = np.concatenate([self.cost, np.zeros(len(self.nodes) - len(self.cost))])
        self.cost[i] = via.min()
        self.children.append([])
        self.children[parent].append(i)
        for j, d, good in zip(near, dist[near], ok):  # an edge is valid both ways: rewire needs no check
            j = int(j)
            if good and j != parent and self.cost[i] + d < self.cost[j] - 1e-12:
                self.children[int(self.parent[j])].remove(j)
                self.parent[j] = i
                self.children[i].append(j)
                self._propagate(j, self.cost[i] + d - self.cost[j])
        return i

    def _propagate(self, root: int, delta: float) -> None:
        """Add `delta` to the cost of `root` and of its whole subtree."""
        stack = [root]
        while stack:
            j = stack.pop()
            self.cost[j] += delta
            stack.extend(self.children[j])


def rrt_star(problem: MotionProblem) -> PlannerOutput:
    """RRT*-Connect (Klemm et al. 2015): two RRT* trees (k-nearest choose-parent and rewiring), the start tree
    extending towards a random sample and the goal tree towards the new node, then swapping roles; a valid
    edge between the two new nodes joins the trees. Returns the cheapest joined path after
    `refine_iterations` iterations past the first one (or at the deadline, once one exists)."""
    path = direct_path(problem)
    if path is not None:
        return PlannerOutput(path, stats={"iterations": 0, "nodes": 2, "direct": True})
    step = float(problem.option("range", RANGE))
    k_max = int(problem.option("k_max", 12))
    refine = int(problem.option("refine_iterations", 200))
    max_nodes = int(problem.option("max_nodes", 50_000))
    rng = problem.rng(2)
    trees = [StarTree(problem.q_start), StarTree(problem.q_goal)]
    joins: list[tuple[int, int]] = []  # (start-tree node, goal-tree node) with a valid edge between them
    first, it, a = None, 0, 0
    samples = np.zeros((0, problem.robot.dof))
    while first is None or it - first < refine:
        it += 1
        if problem.time_left() < 0 or trees[0].n + trees[1].n >= max_nodes:
            if joins:
                break
            problem.check_deadline("rrtstar", f"{it} iterations, {trees[0].n} + {trees[1].n} nodes")
            raise NoPathError(f"rrtstar: no path within {max_nodes} tree nodes")
        if len(samples) == 0:
            samples = uniform_samples(problem.robot, rng, 256)
        q_rand, samples = samples[0], samples[1:]
        ta, tb = trees[a], trees[1 - a]
        i = ta.insert(problem, q_rand, step, k_max)
        if i is not None:
            j = tb.insert(problem, ta.nodes[i], step, k_max)
            if j is not None:
                gap = np.linalg.norm(ta.nodes[i] - tb.nodes[j])
                if gap <= 1e-9 or problem.checker.edges_valid(ta.nodes[i][None], tb.nodes[j][None])[0]:
                    joins.append((i, j) if a == 0 else (j, i))
                    first = it if first is None else first
        a = 1 - a
    costs = [trees[0].cost[i] + trees[1].cost[j] + np.linalg.norm(trees[0].nodes[i] - trees[1].nodes[j])
             for i, j in joins]
    i, j = joins[int(np.argmin(costs))]
    path = _dedupe_rows(np.concatenate([trees[0].path_to(i), trees[1].path_to(j)[::-1]]))
    return PlannerOutput(path, stats={"iterations": it, "nodes": trees[0].n + trees[1].n, "cost": float(min(costs)),
                                      "first_solution_iteration": first, "joins": len(joins)})


def _dedupe_rows(path: np.ndarray) -> np.ndarray:
    keep = np.concatenate([[True], np.abs(np.diff(path, axis=0)).max(axis=1) > 1e-12])
    return path[keep]
