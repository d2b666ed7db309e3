"""Lazy PRM (Bohlin and Kavraki 2000) with batched sampling and batched edge checks.

Valid samples are drawn `batch` per kernel pass; each node is linked to its k nearest neighbours without
checking. The planner then repeats: shortest start-goal path in the graph (Dijkstra), check all its unchecked
edges in one pass, drop the invalid ones; a path whose edges all check out is the answer. When start and goal
are not connected, the roadmap grows by `grow` valid samples. Deterministic for a seed.

Options: samples (initial valid samples, default 200), grow (100), k (10 neighbours), batch (sample batch,
256 on the CPU, 4096 on a GPU), max_samples (20000), local (fraction of samples drawn around the start and
goal, 0.3) and sigma (their spread per joint, 0.4 rad).
"""

from __future__ import annotations

import heapq

import numpy as np

from tiptop_warp.errors import NoPathError
from tiptop_warp.planning.motion.problem import MotionProblem, PlannerOutput, ValidSampler, default_batch
from tiptop_warp.planning.motion.rrt import direct_path

PRM_OPTIONS = ("samples", "grow", "k", "batch", "max_samples", "local", "sigma")  # what lazy_prm reads

UNKNOWN, VALID, INVALID = 0, 1, 2


class Roadmap:
    """Undirected graph over configurations; edge status UNKNOWN until checked."""

    def __init__(self, dof: int):
        self.nodes = np.zeros((0, dof))
        self.adj: list[dict[int, int]] = []  # neighbour -> edge id
        self.edges: list[tuple[int, int]] = []
        self.status: list[int] = []

    def add_nodes(self, q: np.ndarray, k: int) -> None:
        """Add nodes and link each new node to its k nearest nodes (old and new)."""
        first = len(self.nodes)
        self.nodes = np.concatenate([self.nodes, q])
        self.adj.extend({} for _ in range(len(q)))
        n = len(self.nodes)
        kk = min(k, n - 1)
        if kk <= 0:
            return
        a = self.nodes
        for s in range(first, n, 512):
            b = a[s:min(n, s + 512)]
            d = (b * b).sum(1)[:, None] - 2.0 * b @ a.T + (a * a).sum(1)[None]
            d[np.arange(len(b)), np.arange(s, s + len(b))] = np.inf
            nearest = np.argsort(d, axis=1, kind="stable")[:, :kk]
            for r, row in enumerate(nearest):
                for j in row:
                    self._link(s + r, int(j))

    def _link(self, i: int, j: int) -> None:
        if j in self.adj[i]:
            return
        e = len(self.edges)
        self.edges.append((i, j))
        self.status.append(UNKNOWN)
        self.adj[i][j] = e
        self.adj[j][i] = e

    def shortest_path(self, s: int, g: int) -> list[int] | None:
        """Dijkstra over edges not known to be invalid; node list from s to g, or None."""
        dist = {s: 0.0}
        prev = {}
        heap = [(0.0, s)]
        while heap:
            d, i = heapq.heappop(heap)
            if i == g:
                break
            if d > dist[i]:
                continue
            for j, e in self.adj[i].items():
                if self.status[e] == INVALID:
                    continue
                nd = d + float(np.linalg.norm(self.nodes[i] - self.nodes[j]))
                if nd < dist.get(j, np.inf):
                    dist[j], prev[j] = nd, i
                    heapq.heappush(heap, (nd, j))
        if g not in dist:
            return None
        path = [g]
        while path[-1] != s:
            path.append(prev[path[-1]])
        return path[::-1]


def lazy_prm(problem: MotionProblem) -> PlannerOutput:
    path = direct_path(problem)
    if path is not None:
        return PlannerOutput(path, stats={"nodes": 2, "direct": True})
    k = int(problem.option("k", 10))
    batch = int(problem.option("batch", default_batch(problem.robot.device, 256, 4096)))
    grow = int(problem.option("grow", 100))
    max_samples = int(problem.option("max_samples", 20_000))
    sampler = ValidSampler(problem, problem.rng(3), batch, local=float(problem.option("local", 0.3)),
                           sigma=float(problem.option("sigma", 0.4)))
    graph = Roadmap(problem.robot.dof)
    graph.add_nodes(np.stack([problem.q_start, problem.q_goal]), k)
    graph.add_nodes(sampler.take(int(problem.option("samples", 200)), "prm"), k)
    rounds = 0
    while True:
        rounds += 1
        problem.check_deadline("prm", f"{len(graph.nodes)} nodes, {len(graph.edges)} edges")
        nodes = graph.shortest_path(0, 1)
        if nodes is None:
            if len(graph.nodes) >= max_samples:
                raise NoPathError(f"prm: start and goal not connected with {len(graph.nodes)} samples")
            graph.add_nodes(sampler.take(grow, "prm"), k)
            continue
        edges = [graph.adj[i][j] for i, j in zip(nodes[:-1], nodes[1:])]
        todo = [e for e in edges if graph.status[e] == UNKNOWN]
        if todo:
            ij = np.array([graph.edges[e] for e in todo])
            ok = problem.checker.edges_valid(graph.nodes[ij[:, 0]], graph.nodes[ij[:, 1]])
            for e, good in zip(todo, ok):
                graph.status[e] = VALID if good else INVALID
        if all(graph.status[e] == VALID for e in edges):
            return PlannerOutput(graph.nodes[nodes], stats={"nodes": len(graph.nodes), "edges": len(graph.edges),
                                                            "rounds": rounds, "samples_drawn": sampler.drawn})
