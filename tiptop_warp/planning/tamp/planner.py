"""plan_tamp: skeletons -> particles -> refinement, within one time budget.

For each plan skeleton (breadth first, shortest first, direct before those that clear the way) a batch of
particles is initialized; skeletons are then tried in the order of a cheap feasibility check of that
initialization (the best initial loss, within each tier of clear moves). A skeleton's particles are
optimized until enough satisfy every cost; its satisfying particles, best grasp score first and then
shortest joint-space path, are refined into motions, falling through to the next particle and then to the
next skeleton when refinement fails.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from tiptop_warp.errors import MotionPlanningError
from tiptop_warp.kernels.particles import TERM_NAMES
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.grasps import GripperModel
from tiptop_warp.planning.tamp.optimizer import ParticleOptimizer
from tiptop_warp.planning.tamp.particles import build_model, initialize
from tiptop_warp.planning.tamp.problem import TampProblem
from tiptop_warp.planning.tamp.refine import RELEASE_CLEARANCE, RefinementError, refine
from tiptop_warp.planning.tamp.scene_model import TampScene, TampSceneError, build_scene
from tiptop_warp.planning.tamp.skeleton import Skeleton, plan_skeletons
from tiptop_warp.types import Plan


class TampPlanningError(MotionPlanningError):
    """No skeleton gave a satisfying, refinable particle within the budget; the message says, per skeleton,
    how far it got (the term that stayed unsatisfied, or the refinement that failed)."""


@dataclasses.dataclass
class SkeletonAttempt:
    """What happened to one skeleton: particles satisfying every cost, optimization steps and seconds,
    refinements tried, and why it failed ("" when it produced the plan)."""

    skeleton: Skeleton
    satisfied: int = 0
    particles: int = 0
    steps: int = 0
    optimize_s: float = 0.0
    refine_s: float = 0.0
    refined: int = 0
    failure: str = ""

    def summary(self) -> dict:
        return {"moves": [f"{m.obj}->{m.support}" for m in self.skeleton.moves], "satisfied": self.satisfied,
                "particles": self.particles, "steps": self.steps, "optimize_s": round(self.optimize_s, 4),
                "refine_s": round(self.refine_s, 4), "refined": self.refined, "failure": self.failure}


@dataclasses.dataclass
class TampResult:
    """The plan, the skeleton it follows, per-skeleton attempts and wall times [s] (`first_satisfied_s`:
    from the call to the first skeleton with a satisfying particle)."""

    plan: Plan
    skeleton: Skeleton
    attempts: list
    total_s: float
    first_satisfied_s: float


class _Candidate:
    """A skeleton with its device model and initialized batch, ranked by its best initial loss."""

    def __init__(self, robot, scene: TampScene, skeleton: Skeleton, config: TampConfig, seed: int):
        self.skeleton, self.attempt = skeleton, SkeletonAttempt(skeleton, particles=config.particles)
        self.model = build_model(robot, scene, skeleton, config)
        self.data = initialize(robot, scene, skeleton, self.model, config.particles, seed=seed, config=config)
        self.optimizer = ParticleOptimizer(self.model, self.data, config)
        self.optimizer.terms()
        self.rank = (skeleton.clear_moves, float(np.min(self.data.terms.numpy().T @ np.asarray(config.weights))))


def _order(candidates: list[_Candidate]) -> list[_Candidate]:
    return sorted(candidates, key=lambda c: c.rank)


def _lazy(ranked, rest, robot, scene, config, seed, attempts):
    """The ranked candidates, then the remaining skeletons in search order, initialized only when reached."""
    yield from ranked
    for k, skeleton in enumerate(rest):
        try:
            yield _Candidate(robot, scene, skeleton, config, seed + config.ranked_skeletons + k)
        except TampSceneError as e:
            attempts.append(SkeletonAttempt(skeleton, failure=str(e)))


def _unsatisfied(terms: np.ndarray, config: TampConfig) -> str:
    """Why no particle satisfied everything: the term most often over tolerance, with its best value, and the terms
    that the nearest particle (fewest terms over, then least summed excess over tolerance) still fails."""
    tolerance = config.tolerance_array()
    over = terms > tolerance
    k = int(np.argmax(over.sum(axis=1)))
    excess = np.where(over, terms / np.maximum(tolerance, 1e-12), 0.0).sum(axis=0)
    nearest = int(np.lexsort((excess, over.sum(axis=0)))[0])
    fails = ", ".join(f"'{TERM_NAMES[t]}' {terms[t, nearest]:.3g}" for t in np.flatnonzero(over[:, nearest]))
    return (f"no particle satisfied every cost; '{TERM_NAMES[k]}' was over its tolerance {config.tolerances[k]:.3g} "
            f"in {int(over[k].sum())} of {terms.shape[1]} (best {terms[k].min():.3g}); the nearest particle "
            f"fails {fails}")


def _ranked_particles(c: _Candidate, ok: np.ndarray, scene: TampScene) -> np.ndarray:
    """Satisfying particles, best summed grasp score first, then shortest joint path through the configs."""
    M = len(c.skeleton.moves)
    idx = np.flatnonzero(ok)
    grasp = c.data.grasp.numpy().reshape(-1, M)[idx]
    q = c.data.q.numpy().reshape(-1, 2 * M, c.data.q.shape[1])[idx]
    score = sum(scene.movable[scene.index(mv.obj)].grasps.score[grasp[:, k]] for k, mv in enumerate(c.skeleton.moves))
    length = np.linalg.norm(np.diff(q, axis=1), axis=2).sum(axis=1)
    return idx[np.lexsort((length, -np.round(score, 6)))]


def _try_refine(robot, scene: TampScene, c: _Candidate, ok: np.ndarray, q_start, config: TampConfig,
                seed: int) -> Plan | None:
    M, dof = len(c.skeleton.moves), c.data.q.shape[1]
    q_all = c.data.q.numpy().astype(np.float64).reshape(-1, 2 * M, dof)
    place = c.data.place.numpy().astype(np.float64).reshape(-1, M, 4)
    grasp = c.data.grasp.numpy().reshape(-1, M)
    reasons = []
    ranked = _ranked_particles(c, ok, scene)[:config.refine_candidates]
    for clearance in (RELEASE_CLEARANCE, 0.0):  # the candidates whose retreats keep clear first, then any
        for i in ranked:
            c.attempt.refined += 1
            try:
                return refine(robot, scene, c.skeleton, q_all[i], place[i], grasp[i], q_start, config, seed=seed,
                              release_clearance=clearance)
            except RefinementError as e:
                reasons.append(str(e))
    c.attempt.failure = f"{c.attempt.refined} satisfying particle(s) failed refinement, first: {reasons[0]}"
    return None


def plan_tamp(problem: TampProblem, robot, *, config: TampConfig | None = None, seed: int = 0) -> TampResult:
    """Plan every pick-and-place of the problem's goal with particles; the plan starts at problem.q_start
    (the robot's home when None).

    Raises:
        SkeletonError / ProblemFileError: the goal cannot be reached by any skeleton (named at once).
        TampPlanningError: no skeleton produced a refinable satisfying particle within config.time_budget.
    """
    config = config or TampConfig()
    t0 = time.perf_counter()
    deadline = t0 + config.time_budget
    q_start = robot.config.q_home if problem.q_start is None else problem.q_start
    q_start = np.asarray(q_start, dtype=float)
    skeletons = plan_skeletons(problem.scene, problem.goal, max_skeletons=config.max_skeletons)
    if skeletons and not skeletons[0].moves:
        return TampResult(Plan(q_start, ()), skeletons[0], [], time.perf_counter() - t0, 0.0)
    scene = build_scene(problem.scene, GripperModel.from_robot(robot), problem.grasps)
    candidates, attempts = [], []
    for k, skeleton in enumerate(skeletons[:config.ranked_skeletons]):
        try:
            candidates.append(_Candidate(robot, scene, skeleton, config, seed + k))
        except TampSceneError as e:
            attempts.append(SkeletonAttempt(skeleton, failure=str(e)))
    first = None
    for c in _lazy(_order(candidates), skeletons[config.ranked_skeletons:], robot, scene, config, seed, attempts):
        if time.perf_counter() > deadline:
            c.attempt.failure = "not tried: the time budget ran out"
            attempts.append(c.attempt)
            continue
        attempts.append(c.attempt)
        res = c.optimizer.run(deadline=deadline)
        a = c.attempt
        a.satisfied, a.steps, a.optimize_s = int(res.satisfied.sum()), res.steps, res.seconds
        if not res.satisfied.any():
            a.failure = _unsatisfied(res.terms, config)
            continue
        first = first if first is not None else time.perf_counter() - t0
        t1 = time.perf_counter()
        plan = _try_refine(robot, scene, c, res.satisfied, q_start, config, seed)
        a.refine_s = time.perf_counter() - t1
        if plan is not None:
            return TampResult(plan, c.skeleton, attempts, time.perf_counter() - t0, first)
    lines = "; ".join(f"[{' '.join(f'{m.obj}->{m.support}' for m in a.skeleton.moves)}] {a.failure}" for a in attempts)
    raise TampPlanningError(f"no plan for {', '.join(map(str, problem.goal))} within {config.time_budget:g} s "
                            f"({len(attempts)} skeleton(s) tried): {lines[:1500]}")

