"""`TrajectoryOptimizer`: one query = seed, Adam iterations, certified dense check, and retry rounds with
clearance-chosen seeds while no seed is certified."""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import warp as wp

from tiptop_warp.errors import InputError
from tiptop_warp.planning.motion.trajopt.certify import REFINE_SEEDS, certified_clearance, refine_clearance
from tiptop_warp.planning.motion.trajopt.config import TrajOptResult
from tiptop_warp.planning.motion.trajopt.pipeline import TrajOptPipeline
from tiptop_warp.planning.motion.trajopt.seeding import (
    endpoint_retracts,
    guide_seed_paths,
    random_via_points,
    retry_seed_paths,
)


@dataclasses.dataclass(frozen=True)
class _Round:
    """What one optimization round ended with: waypoints [K, T, dof] [rad], costs [K], certified clearances
    [K] [m], ok [K] (finite, within limits, certified with the margin) and the Adam iterations it ran."""

    x: np.ndarray
    costs: np.ndarray
    clearance: np.ndarray
    ok: np.ndarray
    iterations: int


class TrajectoryOptimizer(TrajOptPipeline):
    """Allocates every buffer once for a robot and a config; `set_world`, then `optimize` per query.

    Args:
        robot: the planning model (`tiptop_warp.robot.load_robot`); its device runs the kernels.
        config: settings; None for `TrajOptConfig.for_device(robot.device)`.
        world: obstacles on the robot's device; None for free space (self-collision only).
    """

    def _endpoint(self, q, name: str) -> np.ndarray:
        q = np.asarray(q)
        if q.shape != (self.robot.dof,):
            raise InputError(f"{name} must have shape ({self.robot.dof},), got {q.shape}")
        self.robot.check_configurations(q)  # InputError on NaN, JointLimitError outside the limits
        return q.astype(np.float64)

    def _set_query(self, qs: np.ndarray, qg: np.ndarray, offsets: np.ndarray, u: np.ndarray) -> None:
        self.query.assign(np.concatenate([qs, qg, offsets.ravel(), u]).astype(np.float32))

    def optimize(self, q_start, q_goal, *, seed: int = 0, margin: float = 0.0, deadline: float | None = None,
                 retries: int | None = None) -> TrajOptResult:
        """Plan a trajectory from q_start to q_goal (each [dof] rad, inside the limits) in the current world.

        Args:
            q_start, q_goal: endpoint configurations, shape [dof].
            seed: random seed of the via-point seeds (same seed, same answer on the CPU).
            margin: clearance [m] the dense check requires for success (keep it below `config.eta`).
            deadline: time.perf_counter() value [s] after which no further block or retry round starts; the
                best seed so far is returned (success False when none is certified).

        Raises:
            InputError: wrong shape, NaN / infinite values. JointLimitError: an endpoint outside the limits.
        """
        t0 = time.perf_counter()
        c, K, T = self.config, self.config.seeds, self.config.waypoints
        qs, qg = self._endpoint(q_start, "q_start"), self._endpoint(q_goal, "q_goal")
        if not np.isfinite(margin):
            raise InputError(f"margin must be finite, got {margin}")
        self._set_query(qs, qg, *random_via_points(self.robot, c, qs, qg, np.random.default_rng(seed)))
        if c.sampling != "off" and c.sampling_iterations > 0:
            self.sample_counter.assign(np.array([seed % (1 << 31), 0], np.int32))  # this query's noise

        if c.straight_line_first:
            line = qs + np.linspace(0.0, 1.0, T)[:, None] * (qg - qs)
            line[-1] = qg
            clearance = self._straight_line_clearance(margin)
            if clearance >= margin:
                nan = np.full(K, np.nan)
                return TrajOptResult(line, True, clearance, float("nan"), 0, time.perf_counter() - t0, 0,
                                     nan, nan.copy())
        else:
            self._run("seed", self._seed)

        deadline = float("inf") if deadline is None else float(deadline)
        best = self._optimize_round(margin, sample=c.sampling == "always", deadline=deadline)
        iterations, retracts = best.iterations, None
        for round_ in range(1, (c.retries if retries is None else retries) + 1):  # between rounds only
            if best.ok.any() or time.perf_counter() > deadline:
                break
            rng = np.random.default_rng([seed, round_])
            retracts = retracts if retracts is not None else endpoint_retracts(self.robot, qs, qg)
            seeds = retry_seed_paths(self.robot, c, qs, qg, rng, self._clearances_of, retracts)
            self._run("seed", self._seed)  # bounds and Adam state; then the waypoints from the host
            self.x.assign(seeds.ravel().astype(np.float32))
            candidate = self._optimize_round(margin, sample=c.sampling != "off", deadline=deadline)
            iterations += candidate.iterations
            if candidate.ok.any() or np.nanmax(candidate.clearance) > np.nanmax(best.clearance):
                best = candidate
        return self._result(best, qs, qg, iterations, t0)

    def optimize_guided(self, q_start, q_goal, guide, *, seed: int = 0, margin: float = 0.0,
                        deadline: float | None = None) -> TrajOptResult:
        """One optimization round from seeds around a guide path (`seeding.guide_seed_paths`), e.g. the path of a
        sampling planner where the seeds of `optimize` found no way: the cost then smooths a path that already
        passes, and success is certified by the same dense check. The seeds are checked before the first Adam
        iteration too: when one is, the round runs one block only, and where no seed is certified after it (the
        smoothness energy of a long guide can outweigh the collision cost of a thin passage), that one is the
        answer.

        Args:
            q_start, q_goal: endpoint configurations, shape [dof] [rad].
            guide: joint path [M, dof] [rad] from q_start to q_goal (M >= 2).
            seed, margin, deadline: as for `optimize`.

        Raises:
            InputError: wrong shapes, NaN values, or a guide that does not join q_start to q_goal.
        """
        t0 = time.perf_counter()
        qs, qg = self._endpoint(q_start, "q_start"), self._endpoint(q_goal, "q_goal")
        guide = np.asarray(guide, dtype=np.float64)
        if guide.ndim != 2 or guide.shape[0] < 2 or guide.shape[1] != self.robot.dof or not np.isfinite(guide).all():
            raise InputError(f"guide must be a finite path of shape [M >= 2, {self.robot.dof}], got {guide.shape}")
        if np.abs(guide[0] - qs).max() > 1e-6 or np.abs(guide[-1] - qg).max() > 1e-6:
            raise InputError("guide must start at q_start and end at q_goal")
        c = self.config
        self._set_query(qs, qg, *random_via_points(self.robot, c, qs, qg, np.random.default_rng(seed)))
        self._run("seed", self._seed)  # bounds and Adam state; then the waypoints from the host
        seeds = guide_seed_paths(self.robot, c, guide, np.random.default_rng([seed, 1 << 20]))
        self.x.assign(seeds.ravel().astype(np.float32))
        deadline = float("inf") if deadline is None else float(deadline)
        first = self._evaluate(margin)
        best = self._optimize_round(margin, deadline=deadline,  # one block when the guide is certified already
                                    iterations=c.check_every if first[3].any() else None)
        if not best.ok.any() and first[3].any():  # the optimization lost what the guide had: keep the guide
            best = _Round(*first, best.iterations)
        return self._result(best, qs, qg, best.iterations, t0)

    def _result(self, best: _Round, qs: np.ndarray, qg: np.ndarray, iterations: int, t0: float) -> TrajOptResult:
        """The answer of a query from its best round: the cheapest certified seed, else the least penetrating."""
        if best.ok.any():
            k = int(np.flatnonzero(best.ok)[np.argmin(best.costs[best.ok])])
        else:  # nothing free: report the least penetrating seed
            k = int(np.nanargmax(np.where(np.isfinite(best.clearance), best.clearance, -np.inf)))
        path = best.x[k].copy()
        path[0], path[-1] = qs, qg
        return TrajOptResult(path, bool(best.ok[k]), float(best.clearance[k]), float(best.costs[k]),
                             iterations, time.perf_counter() - t0, k, best.costs, best.clearance)

    def _straight_line_clearance(self, margin: float) -> float:
        """Seeds, then the certified clearance [m] of seed 0 (the straight line), refined where needed."""
        def seed_and_check():
            self._seed()
            self._check(1)
        self._run("seed_check", seed_and_check)
        minima = self._seed_minima.numpy()
        K, P = self.config.seeds, self.Pc
        clearance, at_samples = float(minima[0]), float(minima[K])
        if clearance < margin <= at_samples:  # free samples may only be too sparse to certify
            clearance = refine_clearance(self.qc.numpy()[:P].astype(np.float64),
                                         self.check_world_min.numpy()[:P].astype(np.float64),
                                         self.check_self_min.numpy()[:P].astype(np.float64), margin,
                                         self._lipschitz_host, self._clearances_of)
        return clearance

    def _optimize_round(self, margin: float, *, sample: bool = False, deadline: float = float("inf"),
                        iterations: int | None = None) -> _Round:
        """With `sample`, `config.sampling_iterations` sampling updates first; then Adam iterations from the
        seeded buffers in blocks of `config.check_every`, each followed by the dense check of every seed; stops
        at the first block after which a seed is certified, after `iterations` (None: `config.iterations`), or once
        `deadline` (time.perf_counter) has passed."""
        c = self.config
        if sample and c.sampling_iterations > 0:
            self._sampler()  # allocate the rollout pipeline outside any graph capture
            for _ in range(c.sampling_iterations):
                self._run("sample", self._sample)
        done = 0
        total = c.iterations if iterations is None else min(iterations, c.iterations)
        while True:
            block = min(c.check_every, total - done)
            self._iterations(block)
            done += block
            last = done >= total or time.perf_counter() > deadline
            x, costs, clearance, ok = self._evaluate(margin)
            if ok.any() or last:
                return _Round(x, costs, clearance, ok, done)

    def _iterations(self, n: int) -> None:
        """n Adam iterations, on CUDA as replays of a captured graph of the largest chunk dividing n."""
        if n <= 0:
            return
        chunk = max(k for k in range(1, min(self.config.graph_chunk, n) + 1) if n % k == 0) if self.use_graph else 1

        def iterate_chunk():
            for _ in range(chunk):
                self._iterate()
        for _ in range(n // chunk):
            self._run(f"iterate{chunk}", iterate_chunk)

    def _evaluate(self, margin: float):
        """Costs and certified dense-check clearances of every seed, and which are certified (ok). With
        `config.dense_check` "all" every seed is checked on the device (one device-to-host copy); with
        "candidates" only the seeds whose cost samples are all free are (`_evaluate_candidates`). When no seed is
        certified but some are free at their samples (the samples too sparse for the Lipschitz bound, e.g. past
        thin boards), the cheapest of those are re-checked more finely (`certify.refine_clearance`)."""
        if self.config.dense_check == "candidates":
            return self._evaluate_candidates(margin)
        K, T, dof = self.config.seeds, self.config.waypoints, self.robot.dof
        n = K * T * dof

        def evaluate():
            self._forward()
            self._check(K)
            wp.copy(self._answer, self.x, dest_offset=0, count=n)
            wp.copy(self._answer, self.seed_cost, dest_offset=n, count=K)
            wp.copy(self._answer, self._seed_minima, dest_offset=n + K, count=2 * K)
        self._run("evaluate", evaluate)
        answer = self._answer.numpy().astype(np.float64)
        x, costs = answer[:n].reshape(K, T, dof), answer[n:n + K]
        clearance, at_samples = answer[n + K:n + 2 * K], answer[n + 2 * K:]
        ok = self._usable(x, costs)
        free = ok & (at_samples >= margin)
        if free.any() and not (ok & (clearance >= margin)).any():
            P = self.Pc
            qc = self.qc.numpy()[:K * P].astype(np.float64).reshape(K, P, dof)
            world = self.check_world_min.numpy()[:K * P].astype(np.float64).reshape(K, P)
            own = self.check_self_min.numpy()[:K * P].astype(np.float64).reshape(K, P)
            self._refine(free, costs, qc, world, own, margin, clearance)
        ok &= clearance >= margin
        return x, costs, clearance, ok

    def _usable(self, x: np.ndarray, costs: np.ndarray) -> np.ndarray:
        """Seeds [K] whose cost and waypoints x [K, T, dof] are finite and within the joint limits."""
        K, T, dof = x.shape
        ok = np.isfinite(costs) & np.isfinite(x).all(axis=(1, 2))
        return ok & self.robot.within_limits(x.reshape(-1, dof)).reshape(K, T).all(axis=1)

    def _refine(self, free, costs, qc, world, own, margin: float, clearance: np.ndarray) -> None:
        """Refined certified clearance into clearance[k] of the REFINE_SEEDS cheapest seeds free at their dense
        samples qc [K, Pc, dof] (world / self clearances [K, Pc]), until one is certified."""
        for k in np.flatnonzero(free)[np.argsort(costs[free])][:REFINE_SEEDS]:
            clearance[k] = refine_clearance(qc[k], world[k], own[k], margin, self._lipschitz_host, self._clearances_of)
            if clearance[k] >= margin:
                break

    def _evaluate_candidates(self, margin: float):
        """`_evaluate` for the seeds that can pass: the cost pass gives every seed's world clearance at its cost
        samples (S per interval), points of the continuous path, so a seed in collision there cannot be
        certified (the certified clearance is a lower bound of the path's). Only the usable seeds free there
        are checked densely, in one batch, and certified on the host by the same Lipschitz bound as
        rollout.certified_seed_min_kernel; the others keep their sample minimum as clearance (an upper bound
        of what the check would certify). On the CPU, where the dense check of all seeds costs about as much
        as ten iterations, this skips most of it."""
        c, K, T, dof = self.config, self.config.seeds, self.config.waypoints, self.robot.dof
        self._forward()
        x = self.x.numpy().astype(np.float64).reshape(K, T, dof)
        costs = self.seed_cost.numpy().astype(np.float64)
        clearance = self.world_min.numpy().astype(np.float64).reshape(K, self.P).min(axis=1)
        ok = self._usable(x, costs)
        idx = np.flatnonzero(ok & (clearance >= margin))
        if len(idx):
            S, P = c.check_substeps, self.Pc
            a = (np.arange(P - 1) % S / S)[None, :, None]
            qc = np.concatenate([(1.0 - a) * np.repeat(x[idx, :-1], S, axis=1)
                                 + a * np.repeat(x[idx, 1:], S, axis=1), x[idx, -1:]], axis=1)
            world, own = (v.reshape(len(idx), P) for v in self._clearances_of(qc.reshape(-1, dof)))
            clearance[idx], at_samples = certified_clearance(qc, world, own, self._lipschitz_host)
            free = np.zeros(K, bool)
            free[idx] = at_samples >= margin
            if free.any() and not (clearance[idx] >= margin).any():
                full = lambda v: np.zeros((K,) + v.shape[1:]) + np.nan  # noqa: E731
                qk, wk, ok_ = full(qc), full(world), full(own)
                qk[idx], wk[idx], ok_[idx] = qc, world, own
                self._refine(free, costs, qk, wk, ok_, margin, clearance)
        ok &= clearance >= margin
        return x, costs, clearance, ok
