"""Planner-registry adapter of the trajectory optimizer: `plan_trajopt(problem)` (registry name "trajopt")."""

from __future__ import annotations

import dataclasses

from tiptop_warp.kernels import collision as col
from tiptop_warp.planning.motion.trajopt.config import TrajOptConfig
from tiptop_warp.planning.motion.registry import PlannerSpec
from tiptop_warp.planning.motion.trajopt.optimizer import TrajectoryOptimizer

_OPTIMIZERS: dict[tuple[int, TrajOptConfig], tuple[object, TrajectoryOptimizer]] = {}


def plan_trajopt(problem):
    """Planner-registry entry ("trajopt"): `plan(problem: MotionProblem) -> PlannerOutput`.

    One TrajectoryOptimizer (buffers, CUDA graphs) is kept per robot and config. `problem.options` may
    override TrajOptConfig fields; success requires the checker's margin, and eta is raised to at least
    margin + 2 cm so that the cost pushes past it.

    Raises:
        NoPathError: no seed is collision-free at its dense check after every round.
        PlanningTimeoutError: the deadline passed before a seed was certified (no further round was started).
    """
    from tiptop_warp.errors import NoPathError
    from tiptop_warp.planning.motion.problem import PlannerOutput

    problem.check_deadline("trajopt")
    names = {f.name for f in dataclasses.fields(TrajOptConfig)}
    overrides = {k: v for k, v in problem.options.items() if k in names}
    margin = float(getattr(problem.checker, "margin", 0.0))
    config = TrajOptConfig.for_device(problem.robot.device, **overrides)
    if config.eta < margin + 0.02:
        config = dataclasses.replace(config, eta=margin + 0.02)
    key = (id(problem.robot), config)
    entry = _OPTIMIZERS.get(key)
    if entry is None or entry[0] is not problem.robot:
        entry = _OPTIMIZERS[key] = (problem.robot, TrajectoryOptimizer(problem.robot, config))
    opt = entry[1]
    attached = problem.world.attached
    opt.set_attached(None if attached is None else attached.centres, None if attached is None else attached.radii)
    world = getattr(problem.checker, "collision_world", None)  # already on the device
    opt.set_world(world if isinstance(world, col.CollisionWorld) else problem.world.collision_world(str(opt.device)))
    res = opt.optimize(problem.q_start, problem.q_goal, seed=problem.seed, margin=max(0.0, margin),
                       deadline=problem.deadline)
    if not res.success:
        problem.check_deadline("trajopt", f"best clearance {1000 * res.min_clearance:.1f} mm")
        raise NoPathError(f"trajopt: no seed is collision-free at its dense check (best clearance "
                          f"{1000 * res.min_clearance:.1f} mm, margin {1000 * margin:.1f} mm)")
    return PlannerOutput(res.path, smooth=False, blend=True,
                         stats={"iterations": int(res.iterations), "cost": float(res.cost),
                                "trajopt_time": float(res.wall_time), "best_seed": int(res.best_seed)})


PLANNER = PlannerSpec("trajopt", plan_trajopt, "batched trajectory optimization in Warp kernels",
                      frozenset(f.name for f in dataclasses.fields(TrajOptConfig)))
"""The registry entry (registry.get_planner finds it): its options are TrajOptConfig's fields."""
