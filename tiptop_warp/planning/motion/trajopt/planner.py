"""Planner-registry adapter of the trajectory optimizer: `plan_trajopt(problem)` (registry name "trajopt").

Where the optimizer's own seeds find no certified path within `TrajOptConfig.guide_after` retry rounds, and
`TrajOptConfig.guide` is "rrtc", RRT-Connect (planning.motion.rrt_kernel, on the same checker and deadline, rooted at
chains of retracts of the endpoints: `guide_path`) finds a geometric path, shortcutting shortens it, and one
more optimization round starts from seeds around it (`TrajectoryOptimizer.optimize_guided`); the answer is
certified by trajopt's own dense check like any other, and its stats say that it was guided (`guided`,
`guide_time`, `guide_waypoints`). cuRobo's MotionGen does the same: it "fall[s] back to using a graph planner
when linear interpolated trajectory optimization seeds are not successful" and optimizes from the graph
planner's seeds (curobo.wrap.reacher.motion_gen documentation).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from tiptop_warp.kernels import collision as col
from tiptop_warp.planning.motion.registry import PlannerSpec
from tiptop_warp.planning.motion.trajopt.config import TrajOptConfig
from tiptop_warp.planning.motion.trajopt.optimizer import TrajectoryOptimizer
from tiptop_warp.planning.motion.trajopt.seeding import retract_configurations

_CACHE_ATTRIBUTE = "_trajopt_optimizers"
"""Attribute of a robot that holds its optimizers {TrajOptConfig: TrajectoryOptimizer}: they live and die with
the robot (a global table keyed by id(robot) could hand one robot's buffers to another that reused the id)."""


def optimizer_for(robot, config: TrajOptConfig) -> TrajectoryOptimizer:
    """The TrajectoryOptimizer (buffers, CUDA graphs) of this robot and config, made on first use and kept on
    the robot (`vars(robot)`), so that it is freed with it."""
    cache = vars(robot).setdefault(_CACHE_ATTRIBUTE, {})
    opt = cache.get(config)
    if opt is None:
        opt = cache[config] = TrajectoryOptimizer(robot, config)
    return opt


def plan_trajopt(problem):
    """Planner-registry entry ("trajopt"): `plan(problem: MotionProblem) -> PlannerOutput`.

    One TrajectoryOptimizer (buffers, CUDA graphs) is kept per robot and config. `problem.options` may
    override TrajOptConfig fields; success requires the checker's margin, and eta is raised to at least
    margin + 2 cm so that the cost pushes past it.

    Raises:
        NoPathError: no seed is collision-free at its dense check after every round (or the guide planner
            gave up).
        PlanningTimeoutError: the deadline passed before a seed was certified (no further round was started),
            or while the guide planner searched.
    """
    from tiptop_warp.errors import MotionPlanningError, NoPathError
    from tiptop_warp.planning.motion.problem import PlannerOutput

    problem.check_deadline("trajopt")
    names = {f.name for f in dataclasses.fields(TrajOptConfig)}
    overrides = {k: v for k, v in problem.options.items() if k in names}
    margin = float(getattr(problem.checker, "margin", 0.0))
    config = TrajOptConfig.for_device(problem.robot.device, **overrides)
    if config.eta < margin + 0.02:
        config = dataclasses.replace(config, eta=margin + 0.02)
    opt = _prepared(problem, config)
    margin = max(0.0, margin)
    guided = config.guide == "rrtc"
    res = opt.optimize(problem.q_start, problem.q_goal, seed=problem.seed, margin=margin, deadline=problem.deadline,
                       retries=min(config.retries, config.guide_after) if guided else None)
    stats = {}
    if not res.success and guided:
        problem.check_deadline("trajopt", f"best clearance {1000 * res.min_clearance:.1f} mm, before its guide")
        iterations, t_guide = res.iterations, time.perf_counter()
        try:
            guide = guide_path(problem)
        except MotionPlanningError as e:  # rrtc's timeout or give-up, named as trajopt's
            raise type(e)(f"trajopt: no certified seed, and its guide found no path ({e})") from e
        stats = {"guided": True, "guide_time": time.perf_counter() - t_guide, "guide_waypoints": len(guide)}
        if len(guide) > config.waypoints:  # room for every vertex of the guide: waypoints in steps of 4
            opt = _prepared(problem, dataclasses.replace(config, waypoints=-(-len(guide) // 4) * 4))
        res = opt.optimize_guided(problem.q_start, problem.q_goal, guide, seed=problem.seed, margin=margin,
                                  deadline=problem.deadline)
        res = dataclasses.replace(res, iterations=iterations + res.iterations)
    if not res.success:
        problem.check_deadline("trajopt", f"best clearance {1000 * res.min_clearance:.1f} mm")
        raise NoPathError(f"trajopt: no seed is collision-free at its dense check (best clearance "
                          f"{1000 * res.min_clearance:.1f} mm, margin {1000 * margin:.1f} mm"
                          + (", guided by rrtc)" if guided else ")"))
    return PlannerOutput(res.path, smooth=False, blend=True,
                         stats={"iterations": int(res.iterations), "cost": float(res.cost),
                                "trajopt_time": float(res.wall_time), "best_seed": int(res.best_seed), **stats})


def _prepared(problem, config: TrajOptConfig) -> TrajectoryOptimizer:
    """The robot's optimizer of this config (`optimizer_for`) with the problem's world and held object set."""
    opt = optimizer_for(problem.robot, config)
    attached = problem.world.attached
    opt.set_attached(None if attached is None else attached.centres, None if attached is None else attached.radii)
    world = getattr(problem.checker, "collision_world", None)  # already on the device
    opt.set_world(world if isinstance(world, col.CollisionWorld) else problem.world.collision_world(str(opt.device)))
    return opt


GUIDE_RETRACTS = (0.03, 0.08, 0.15, 0.3)
"""[m] how far the TCP backs out of each endpoint, in steps, along each retract direction of `root_chain`."""
GUIDE_SLACK = 0.003
"""[m] extra clearance the guide keeps between its retract chains where their ends allow it: a path that grazes
the margin is valid at the checker's resolution but seldom certifiable by the Lipschitz-bounded dense check."""


def guide_path(problem) -> np.ndarray:
    """A collision-free joint path [M, dof] [rad] of the problem (the guide of `optimize_guided`): RRT-Connect
    between the ends of the endpoints' `root_chain`s (with GUIDE_SLACK more margin where they allow it), the
    chains before and after it, then shortcut, and vertices whose neighbours see each other dropped. An
    endpoint deep in a shelf compartment or under a table leaves RRT-Connect's tree there almost no room to
    grow; its retract chain does. Raises what rrtc raises (PlanningTimeoutError, NoPathError)."""
    from tiptop_warp.planning.motion.rrt_kernel import rrt_connect_kernel
    from tiptop_warp.planning.motion.shortcut import remove_redundant, smooth

    qs, qg, checker = problem.q_start, problem.q_goal, problem.checker
    head, tail = root_chain(checker, problem.robot, qs), root_chain(checker, problem.robot, qg)
    roomy = checker.with_margin(checker.margin + GUIDE_SLACK)
    if (checker.clearance(np.stack([head[-1], tail[-1]])) >= roomy.margin).all():
        checker = roomy  # the roots have room for it: RRT-Connect and shortcuts keep the slack
    sub = dataclasses.replace(problem, checker=checker, q_start=head[-1], q_goal=tail[-1], options={})
    middle = rrt_connect_kernel(sub).path  # rrtc (the kernel planner) with its own defaults, not trajopt's options
    path = np.concatenate([head, middle[1:-1], tail[::-1]])
    if len(path) > 2:  # shortcuts check only their new edges: the retract chains may stay at the margin
        path = smooth(checker, path, np.random.default_rng([problem.seed, 13]), deadline=problem.deadline)
        path = remove_redundant(checker, path)  # vertices (of the chains too) whose neighbours see each other
    return np.asarray(path, dtype=np.float64)


def root_chain(checker, robot, q: np.ndarray) -> np.ndarray:
    """q [dof] and the retracts (`seeding.retract_configurations` at GUIDE_RETRACTS) of one direction that
    follow it by valid edges, each valid: shape [1 + k, dof]. The direction reaching farthest wins, then the
    one whose last retract has the larger clearance; [q] where no retract is reachable."""
    D, dof = len(GUIDE_RETRACTS), robot.dof
    r = retract_configurations(robot, q, GUIDE_RETRACTS).reshape(-1, D, dof)
    prev = np.concatenate([np.repeat(q[None, None], len(r), axis=0), r[:, :-1]], axis=1)
    clearance = checker.clearance(r.reshape(-1, dof)).reshape(-1, D)
    edges = checker.edges_valid(prev.reshape(-1, dof), r.reshape(-1, dof)).reshape(-1, D)
    reach = np.cumprod(edges & (clearance >= checker.margin), axis=1).sum(axis=1)
    if not reach.any():
        return q[None].copy()
    last = np.where(reach > 0, clearance[np.arange(len(r)), np.maximum(reach - 1, 0)], -np.inf)
    i = int(np.lexsort((-last, -reach))[0])
    return np.concatenate([q[None], r[i, :reach[i]]])


PLANNER = PlannerSpec("trajopt", plan_trajopt, "batched trajectory optimization in Warp kernels",
                      frozenset(f.name for f in dataclasses.fields(TrajOptConfig)))
"""The registry entry (registry.get_planner finds it): its options are TrajOptConfig's fields."""
