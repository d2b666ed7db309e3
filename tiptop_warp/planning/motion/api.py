"""Motion planning entry point: `plan_motion` (joint-space goal); see cartesian.py for straight TCP segments.

plan_motion: check the endpoints (repairing ones less than `repair_threshold` in collision), run the planner
(or for "auto" the planners of registry.AUTO_ORDER in turn), shortcut the path, validate it at the checker's
resolution, time it with Ruckig (planning.timing: rest-to-rest, exactly on the validated polyline; planners that
ask for blending get tiptop_warp.planning.timing's blended timing when its samples validate) and validate the
timed samples again, as consecutive edges at the same resolution.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from tiptop_warp.errors import (GoalInCollisionError, InputError, JointLimitError, MotionPlanningError,
                                PlanningTimeoutError, StartInCollisionError)
from tiptop_warp.planning.motion import reference
from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.motion.problem import MotionProblem, PlannerOutput, path_length
from tiptop_warp.planning.motion.registry import AUTO_ORDER, get_planner
from tiptop_warp.planning.motion.shortcut import smooth as smooth_path
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.planning.world import PlanningWorld
from tiptop_warp.types import TrajectoryStep

REPAIR_THRESHOLD = 0.01  # [m] endpoints penetrating less than this are moved out of collision
REPAIR_RADII = (0.002, 0.005, 0.01, 0.02, 0.04, 0.08)  # [rad] local-search radii, tried in order
REPAIR_SAMPLES = 128  # perturbations per radius (one kernel pass)
PLANNING_BUFFER = 0.002  # [m] extra clearance while planning (see plan_motion)


@dataclasses.dataclass(frozen=True)
class Repair:
    """An endpoint that was slightly in collision and was moved out.

    Attributes:
        which: "start" or "goal"; q_requested / q_repaired [rad], shape [dof].
        penetration: how far the requested configuration was inside (margin - clearance) [m].
        clearance: clearance of the repaired configuration [m]; detail: what the requested one touched.
    """

    which: str
    q_requested: np.ndarray
    q_repaired: np.ndarray
    penetration: float
    clearance: float
    detail: str


@dataclasses.dataclass(frozen=True)
class Attempt:
    """One planner tried: name, whether it produced the answer, seconds spent, why it failed."""

    planner: str
    ok: bool
    seconds: float
    message: str = ""


@dataclasses.dataclass(frozen=True)
class MotionResult:
    """A planned, timed, validated motion.

    Attributes:
        path: joint waypoints [rad], shape [M, dof] (what was timed; starts at the requested start).
        trajectory: the Ruckig-timed TrajectoryStep (positions, velocities, accelerations every dt).
        planner: the planner that produced it ("rrtc", "rrtstar", "prm", "trajopt", "cartesian", ...).
        planning_time: seconds from the call to a validated, shortcut path [s].
        timing_time: seconds of Ruckig timing plus validation of the timed samples [s].
        path_length: joint-space length of the timed motion [rad]; tcp_path_length: TCP distance travelled [m].
        min_clearance: smallest clearance along the path at the validation resolution [m] (the escape segment
            of a repaired start excluded).
        repairs: endpoints moved out of collision; attempts: every planner tried, in order.
        stats: planner numbers (iterations, nodes, ...) plus the checker's launches / configurations checked.
    """

    path: np.ndarray
    trajectory: TrajectoryStep
    planner: str
    planning_time: float
    timing_time: float
    path_length: float
    tcp_path_length: float
    min_clearance: float
    repairs: tuple[Repair, ...] = ()
    attempts: tuple[Attempt, ...] = ()
    stats: dict = dataclasses.field(default_factory=dict)

    @property
    def total_time(self) -> float:
        """planning_time + timing_time [s]."""
        return self.planning_time + self.timing_time

    def reversed(self) -> MotionResult:
        """The same motion backwards (rest-to-rest jerk-limited profiles are valid in reverse)."""
        t = self.trajectory
        traj = TrajectoryStep(t.label, t.dt, t.positions[::-1].copy(), -t.velocities[::-1], t.accelerations[::-1].copy())
        return dataclasses.replace(self, path=self.path[::-1].copy(), trajectory=traj)


# ---------------------------------------------------------------------------- plan_motion
def plan_motion(robot, world: PlanningWorld, q_start, q_goal, *, planner: str = "auto", time_budget: float = 5.0,
                seed: int = 0, speed_scale: float = 1.0, dt: float = 0.002, margin: float = 0.0,
                repair_threshold: float = REPAIR_THRESHOLD, planning_buffer: float = PLANNING_BUFFER,
                smooth: bool = True, options: dict | None = None, checker: CollisionChecker | None = None,
                label: str = "motion") -> MotionResult:
    """Plan a collision-free, jerk-limited joint trajectory from q_start to q_goal.

    Args:
        robot: the planning model; world: obstacles and held object.
        q_start, q_goal: joint configurations [rad], shape [dof], inside the joint limits.
        planner: a registered name ("rrtc", "rrtstar", "prm", "trajopt") or "auto" (AUTO_ORDER in turn).
        time_budget: seconds for endpoint checks, search and shortcutting; the planner raises at the deadline.
        seed: random seed (same seed, same path on the same device).
        speed_scale: fraction of the velocity limit (acceleration and jerk scale by its square and cube).
        dt: sample period of the returned trajectory [s].
        margin: required clearance [m]; repair_threshold: endpoints closer than margin by less than this [m]
            are moved out of collision by a local search (reported in `repairs`), deeper ones raise.
        planning_buffer: extra clearance [m] the planner and shortcutting require (halved down to the spare
            clearance of the endpoints), so that the final validation, whose samples fall elsewhere on the same
            segments, does not meet sub-millimetre penetrations between the planner's samples; doubled and
            replanned (up to twice) if the final validation fails anyway.
        smooth: shortcut the planner's path (sampling planners only).
        options: planner options (see each planner's module).
        checker: reuse a CollisionChecker of this world (its buffers and compiled launch); its margin is used.

    Raises:
        JointLimitError: an endpoint outside the joint limits. InputError: bad shapes or arguments.
        StartInCollisionError / GoalInCollisionError: an endpoint in collision deeper than repair_threshold.
        PlanningTimeoutError: no path within the budget. NoPathError: the planner gave up.
        PlannerUnavailableError: unknown planner, or an explicitly requested one that cannot be imported.
    """
    t0 = time.perf_counter()
    if not time_budget > 0:
        raise InputError(f"time_budget must be > 0 s, got {time_budget}")
    if repair_threshold < 0:
        raise InputError(f"repair_threshold must be >= 0, got {repair_threshold}")
    qs, qg = _endpoint(robot, q_start, "start"), _endpoint(robot, q_goal, "goal")
    deadline = t0 + time_budget
    if checker is None:
        checker = CollisionChecker(robot, world, margin=margin)
    rng = np.random.default_rng([seed, 7])
    qs_valid, rep_s = _ensure_valid(robot, world, checker, qs, "start", repair_threshold, 2 * planning_buffer, rng)
    qg_valid, rep_g = _ensure_valid(robot, world, checker, qg, "goal", repair_threshold, 2 * planning_buffer, rng)
    repairs = tuple(r for r in (rep_s, rep_g) if r is not None)
    launches0, checked0 = checker.launches, checker.checked
    buffer = _buffer(checker, np.stack([qs_valid, qg_valid]), planning_buffer)
    attempts: list[Attempt] = []
    for retry in range(3):
        plan_checker = checker.with_margin(checker.margin + buffer)
        out, used = _run_planners(robot, world, plan_checker, checker, qs_valid, qg_valid, planner, deadline,
                                  time_budget, seed, options, attempts)
        path = out.path
        if out.smooth and smooth and len(path) > 2:
            path = smooth_path(plan_checker, path, np.random.default_rng([seed, 11]), deadline=deadline)
        planning_time = time.perf_counter() - t0
        t1 = time.perf_counter()
        traj, why = _timed_and_validated(robot, checker, out, path, speed_scale, dt, label)
        if traj is not None:
            break
        attempts.append(Attempt(used, False, time.perf_counter() - t1, f"{why} (planning buffer {1000 * buffer:.1f} mm)"))
        if time.perf_counter() > deadline or retry == 2:
            raise MotionPlanningError(f"{used}: {why}")
        buffer = max(2.0 * buffer, 0.002)
    min_clearance = checker.path_clearance(path)  # the rest-to-rest samples lie on this polyline
    if out.trajectory is not None or out.blend:
        min_clearance = min(min_clearance, float(checker.clearance(traj.positions).min()))
    if rep_s is not None:  # start at the requested configuration: escape segment (not validated) first
        escape = time_parameterize(np.stack([qs, qs_valid]), robot.joint_limits, speed_scale=speed_scale, dt=dt,
                               label=label)
        traj = _concat(escape, traj)
        path = np.concatenate([qs[None], path])
    timing_time = time.perf_counter() - t1
    stats = dict(out.stats, launches=checker.launches - launches0, configurations_checked=checker.checked - checked0,
                 planning_buffer=buffer)
    return MotionResult(path, traj, used, planning_time, timing_time, path_length(traj.positions),
                        tcp_length(robot, traj.positions), min_clearance, repairs, tuple(attempts), stats)


def _buffer(checker: CollisionChecker, endpoints: np.ndarray, buffer: float) -> float:
    """The planning buffer [m], shrunk to half the endpoints' spare clearance so that they stay valid for it."""
    spare = float(checker.clearance(endpoints).min()) - checker.margin
    return max(0.0, min(buffer, 0.5 * spare))


def _run_planners(robot, world, plan_checker, checker, qs, qg, planner, deadline, time_budget, seed, options,
                  attempts: list) -> tuple[PlannerOutput, str]:
    """The first planner output (of `planner`, or of AUTO_ORDER for "auto") whose path validates."""
    names = list(AUTO_ORDER) if planner == "auto" else [planner]
    last_error = None
    for name in names:
        ta = time.perf_counter()
        try:
            spec = get_planner(name)
            if time.perf_counter() > deadline:
                raise PlanningTimeoutError(f"{name}: no time left in the {time_budget:g} s budget")
            problem = MotionProblem(robot, world, plan_checker, qs.copy(), qg.copy(), deadline, seed, dict(options or {}))
            out = _checked_output(spec.fn(problem), problem, name, checker)
            attempts.append(Attempt(name, True, time.perf_counter() - ta))
            return out, name
        except MotionPlanningError as e:
            attempts.append(Attempt(name, False, time.perf_counter() - ta, str(e)))
            if planner != "auto":
                raise
            last_error = e
    raise type(last_error)("auto: every planner failed: "
                           + "; ".join(f"{a.planner}: {a.message}" for a in attempts if not a.ok)) from last_error


def _timed_and_validated(robot, checker, out: PlannerOutput, path, speed_scale, dt, label):
    """(trajectory, None) when the path and its timed samples validate at `checker`'s margin, else (None, why)."""
    if out.trajectory is None and not checker.path_valid(path):
        return None, "the path failed validation at the checker's resolution"
    traj = out.trajectory
    if traj is None and out.blend:
        traj = time_parameterize(path, robot.joint_limits, speed_scale=speed_scale, dt=dt, label=label, blend=True)
    if traj is None or (out.trajectory is None and not _samples_valid(checker, traj.positions)):
        # rest-to-rest on the validated polyline (also when blending left it)
        traj = time_parameterize(path, robot.joint_limits, speed_scale=speed_scale, dt=dt, label=label)
    if not _samples_valid(checker, traj.positions):
        return None, "the timed trajectory failed validation at the checker's resolution"
    return traj, None


def _endpoint(robot, q, which: str) -> np.ndarray:
    q = np.asarray(q, dtype=np.float64)
    if q.shape != (robot.dof,) or not np.isfinite(q).all():
        raise InputError(f"{which} configuration must be {robot.dof} finite numbers, got shape {q.shape}")
    lim = robot.joint_limits
    out = (q < lim.lower - 1e-6) | (q > lim.upper + 1e-6)
    if out.any():
        j = int(np.flatnonzero(out)[0])
        raise JointLimitError(f"{which} configuration is outside the joint limits: {robot.joint_names[j]} = "
                              f"{q[j]:.4f} rad not in [{lim.lower[j]:.4f}, {lim.upper[j]:.4f}]")
    return np.clip(q, lim.lower, lim.upper)


def _ensure_valid(robot, world, checker: CollisionChecker, q: np.ndarray, which: str, threshold: float,
                  spare: float, rng: np.random.Generator) -> tuple[np.ndarray, Repair | None]:
    """q itself if valid; else the nearest of random perturbations (growing radii, one kernel pass each) with
    clearance > margin + spare [m], when the penetration is below `threshold`; else Start/GoalInCollisionError
    naming what q touches."""
    clearance = float(checker.clearance(q)[0])
    if clearance > checker.margin:
        return q, None
    penetration = checker.margin - clearance
    detail = reference.explain(robot, world, q, checker.margin, rigid_with_tcp=checker.rigid_with_tcp)
    error = StartInCollisionError if which == "start" else GoalInCollisionError
    if penetration > threshold:
        raise error(f"{which} configuration is in collision by {1000 * penetration:.1f} mm ({detail}); only "
                    f"penetrations below {1000 * threshold:.1f} mm are repaired")
    lim = robot.joint_limits
    for radius in REPAIR_RADII:
        cand = np.clip(q + rng.uniform(-radius, radius, (REPAIR_SAMPLES, robot.dof)), lim.lower, lim.upper)
        c = checker.clearance(cand)
        ok = c > checker.margin + max(spare, 1e-4)
        if ok.any():
            best = np.flatnonzero(ok)[np.argmin(np.linalg.norm(cand[ok] - q, axis=1))]
            # the short escape segment itself is not validated: it starts in collision by construction
            return cand[best], Repair(which, q.copy(), cand[best], penetration, float(c[best]), detail)
    raise error(f"{which} configuration is in collision by {1000 * penetration:.1f} mm ({detail}) and no "
                f"configuration within {REPAIR_RADII[-1]} rad of it is free")


def _checked_output(out, problem: MotionProblem, name: str, checker: CollisionChecker) -> PlannerOutput:
    if isinstance(out, np.ndarray):
        out = PlannerOutput(out)
    path = np.asarray(out.path, dtype=np.float64)
    if path.ndim != 2 or path.shape[1] != problem.robot.dof or len(path) < 2 or not np.isfinite(path).all():
        raise MotionPlanningError(f"{name}: returned a malformed path of shape {path.shape}")
    if np.abs(path[0] - problem.q_start).max() > 1e-5 or np.abs(path[-1] - problem.q_goal).max() > 1e-5:
        raise MotionPlanningError(f"{name}: the returned path does not join the start and goal")
    path[0], path[-1] = problem.q_start, problem.q_goal
    if out.trajectory is None and not checker.path_valid(path):
        raise MotionPlanningError(f"{name}: the returned path failed validation at the checker's resolution")
    return dataclasses.replace(out, path=path)


def _samples_valid(checker: CollisionChecker, positions: np.ndarray) -> bool:
    """Timed samples inside the limits and every straight piece between consecutive samples valid."""
    if not checker.robot.within_limits(positions).all():
        return False
    if len(positions) == 1:
        return bool(checker.valid(positions)[0])
    return bool(checker.edges_valid(positions[:-1], positions[1:], groups=np.zeros(len(positions) - 1)).all())


def _concat(a: TrajectoryStep, b: TrajectoryStep) -> TrajectoryStep:
    return TrajectoryStep(b.label, b.dt, np.concatenate([a.positions, b.positions[1:]]),
                          np.concatenate([a.velocities, b.velocities[1:]]),
                          np.concatenate([a.accelerations, b.accelerations[1:]]))


def tcp_length(robot, positions: np.ndarray) -> float:
    """Distance [m] the TCP travels through joint positions [T, dof] (sum of straight pieces)."""
    if len(positions) < 2:
        return 0.0
    p = robot.tcp_pose(positions, check_limits=False)[:, :3, 3]
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
