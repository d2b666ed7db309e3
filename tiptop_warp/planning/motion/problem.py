"""What every motion planner gets and returns: a MotionProblem in, a PlannerOutput out.

A planner is a function `plan(problem: MotionProblem) -> PlannerOutput` registered under a name in
tiptop_warp.planning.motion.registry. It must return a joint path from `problem.q_start` to `problem.q_goal`
(both already checked collision-free, and repaired if they were slightly in collision), must stop and raise
PlanningTimeoutError once `problem.deadline` has passed, and must be deterministic for `problem.seed`.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from tiptop_warp.errors import PlanningTimeoutError
from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.world import PlanningWorld
from tiptop_warp.types import TrajectoryStep


@dataclasses.dataclass
class MotionProblem:
    """One planning query.

    Attributes:
        robot: the planning model; world: the PlanningWorld; checker: a CollisionChecker for both.
        q_start, q_goal: joint configurations [rad], shape [dof], valid under `checker`.
        deadline: time.perf_counter() value [s] by which the planner must return or raise.
        seed: random seed; options: planner-specific keyword options (e.g. {"range": 0.5}).
    """

    robot: object
    world: PlanningWorld
    checker: CollisionChecker
    q_start: np.ndarray
    q_goal: np.ndarray
    deadline: float
    seed: int = 0
    options: dict = dataclasses.field(default_factory=dict)

    def time_left(self) -> float:
        """Seconds until the deadline (negative once passed)."""
        return self.deadline - time.perf_counter()

    def check_deadline(self, planner: str, detail: str = "") -> None:
        """Raise PlanningTimeoutError if the deadline has passed."""
        if time.perf_counter() > self.deadline:
            raise PlanningTimeoutError(f"{planner}: time budget ran out before a path was found"
                                       + (f" ({detail})" if detail else ""))

    def option(self, name: str, default):
        return self.options.get(name, default)

    def rng(self, salt: int = 0) -> np.random.Generator:
        return np.random.default_rng([self.seed, salt])


@dataclasses.dataclass
class PlannerOutput:
    """What a planner returns.

    Attributes:
        path: joint waypoints [rad], shape [M >= 2, dof], path[0] = q_start and path[-1] = q_goal; the straight
            segments between them are what gets validated and (unless `trajectory` is given) timed.
        trajectory: optional, an already timed trajectory (e.g. from trajectory optimization); its samples are
            validated instead of timing `path` with Ruckig.
        smooth: whether the caller should shortcut the path (sampling planners: yes).
        blend: time the path with blended (non-stop) waypoints; if the timed samples then fail validation the
            path is timed rest-to-rest instead.
        certified: every straight edge of `path` was certified collision-free by kernels/certify.py at the
            problem checker's margin, never more coarsely than its resolution (the kernel RRT-Connect's paths):
            with MotionOptions.validate "certified", plan_motion does not check such a path again.
        stats: free-form numbers for reports (nodes, iterations, ...).
    """

    path: np.ndarray
    trajectory: TrajectoryStep | None = None
    smooth: bool = True
    blend: bool = False
    certified: bool = False
    stats: dict = dataclasses.field(default_factory=dict)


def path_length(path: np.ndarray) -> float:
    """Joint-space length [rad] of a polyline [M, dof] (sum of Euclidean segment lengths)."""
    path = np.asarray(path)
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if len(path) > 1 else 0.0


def uniform_samples(robot, rng: np.random.Generator, n: int) -> np.ndarray:
    """n configurations uniform in the joint limits, shape [n, dof]."""
    lim = robot.joint_limits
    return rng.uniform(lim.lower, lim.upper, size=(n, robot.dof))


class ValidSampler:
    """Valid configurations, `batch` drawn per kernel launch and handed out one block at a time.

    A fraction `local` of each batch is drawn around the start and goal (normal, `sigma` [rad] per joint,
    clipped to the limits), the rest uniformly in the limits: start and goal often sit in narrow places
    (inside a shelf or a cage) that uniform samples rarely reach."""

    def __init__(self, problem: MotionProblem, rng: np.random.Generator, batch: int, *, local: float = 0.0,
                 sigma: float = 0.4):
        self.problem, self.rng, self.batch = problem, rng, batch
        self.local, self.sigma = local, sigma
        self._pool = np.zeros((0, problem.robot.dof))
        self.drawn = 0

    def take(self, n: int, planner: str) -> np.ndarray:
        """n valid samples [n, dof] (raises PlanningTimeoutError if the deadline passes meanwhile)."""
        while len(self._pool) < n:
            self.problem.check_deadline(planner, f"drawing samples, {self.drawn} drawn so far")
            q = uniform_samples(self.problem.robot, self.rng, max(self.batch, n - len(self._pool)))
            n_local = int(round(self.local * len(q)))
            if n_local:
                lim = self.problem.robot.joint_limits
                ends = np.stack([self.problem.q_start, self.problem.q_goal])[self.rng.integers(0, 2, n_local)]
                q[:n_local] = np.clip(ends + self.rng.normal(0.0, self.sigma, ends.shape), lim.lower, lim.upper)
            self.drawn += len(q)
            self._pool = np.concatenate([self._pool, q[self.problem.checker.valid(q)]])
        out, self._pool = self._pool[:n], self._pool[n:]
        return out


def default_batch(device: str, cpu: int, gpu: int) -> int:
    """Batch sizes: small on the CPU (one thread runs every kernel), wide on a GPU."""
    return gpu if str(device).startswith("cuda") else cpu
