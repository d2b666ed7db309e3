"""Motion planning entry point: `plan_motion` (joint-space goal); see cartesian.py for straight TCP segments.

plan_motion: check the endpoints (repairing ones less than `repair_threshold` in collision), run the planner
(or for "auto" the planners of registry.auto_order(device) in turn), shortcut the path, time it with Ruckig
(planning.timing: rest-to-rest, exactly on the polyline; planners that ask for blending get
tiptop_warp.planning.timing's blended timing when its samples validate), and validate the path and the timed
samples (as consecutive edges) at the checker's resolution.

Device round trips per query (each a launch plus one download; on a GPU a synchronisation): the two endpoints
in one pass, the planner's path in one, the planner's and shortcutting's own passes, and the shortcut path
with the timed samples in one pass, which also gives the minimum clearance; the TCP path length comes from
forward kinematics on the host.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from tiptop_warp.errors import InputError, MotionPlanningError, PlannerUnavailableError, PlanningTimeoutError
from tiptop_warp.planning.motion.checker import CollisionChecker, PathCheck
from tiptop_warp.planning.motion.endpoints import (
    REPAIR_THRESHOLD,
    Repair,
    endpoint_configuration,
    ensure_collision_free,
)
from tiptop_warp.planning.motion.host_kinematics import tcp_positions
from tiptop_warp.planning.motion.problem import MotionProblem, PlannerOutput, path_length
from tiptop_warp.planning.motion.registry import auto_order, get_planner
from tiptop_warp.planning.motion.shortcut import smooth as smooth_path
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.planning.world import PlanningWorld
from tiptop_warp.types import TrajectoryStep

PLANNING_BUFFER = 0.002  # [m] extra clearance while planning (see plan_motion)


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
        planning_time: seconds from the call to a shortcut path [s] (the planner's own path validated).
        timing_time: seconds of Ruckig timing plus the final validation of the path and the timed samples [s].
        path_length: joint-space length of the timed motion [rad]; tcp_path_length: TCP distance travelled [m].
        min_clearance: smallest clearance [m] over the final validation's samples: the path and the straight
            pieces between the timed samples at the validation resolution (the escape segment of a repaired
            start excluded).
        repairs: endpoints moved out of collision; attempts: every planner tried, in order.
        stats: planner numbers (iterations, nodes, ...) plus the checker's kernel passes (launches),
            configurations checked and host-device copies (transfers) of this call.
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
        planner: a registered name ("rrtc", "rrtstar", "prm", "trajopt") or "auto" (registry.auto_order of the
            robot's device in turn).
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
    qs, qg = endpoint_configuration(robot, q_start, "start"), endpoint_configuration(robot, q_goal, "goal")
    check_planner_options(planner, options or {}, robot.device)
    deadline = t0 + time_budget
    if checker is None:
        checker = CollisionChecker(robot, world, margin=margin)
    rng = np.random.default_rng([seed, 7])
    launches0, checked0, transfers0 = checker.launches, checker.checked, checker.transfers
    ends = checker.clearance(np.stack([qs, qg]))  # both endpoints in one pass
    qs_valid, rep_s, cs = ensure_collision_free(robot, world, checker, qs, ends[0], "start", repair_threshold,
                                        2 * planning_buffer, rng)
    qg_valid, rep_g, cg = ensure_collision_free(robot, world, checker, qg, ends[1], "goal", repair_threshold,
                                        2 * planning_buffer, rng)
    repairs = tuple(r for r in (rep_s, rep_g) if r is not None)
    buffer = _buffer(checker.margin, min(cs, cg), planning_buffer)
    attempts: list[Attempt] = []
    stages = {"endpoints": time.perf_counter() - t0, "planner": 0.0, "shortcut": 0.0, "timing_validation": 0.0}
    for retry in range(3):
        plan_checker = checker.with_margin(checker.margin + buffer)
        ta = time.perf_counter()
        out, used, known = _run_planners(robot, world, plan_checker, checker, qs_valid, qg_valid, planner, deadline,
                                         time_budget, seed, options, attempts, smooth)
        stages["planner"] += time.perf_counter() - ta
        path = out.path
        if _smoothed(out, smooth):
            ta = time.perf_counter()
            path = smooth_path(plan_checker, path, np.random.default_rng([seed, 11]), deadline=deadline)
            stages["shortcut"] += time.perf_counter() - ta
        planning_time = time.perf_counter() - t0
        t1 = time.perf_counter()
        timed, why = _timed_and_validated(robot, checker, out, path, known, speed_scale, dt, label)
        stages["timing_validation"] += time.perf_counter() - t1
        if timed is not None:
            break
        attempts.append(Attempt(used, False, time.perf_counter() - t1, f"{why} (planning buffer {1000 * buffer:.1f} mm)"))
        if time.perf_counter() > deadline or retry == 2:
            raise MotionPlanningError(f"{used}: {why}")
        buffer = max(2.0 * buffer, 0.002)
    traj, min_clearance = timed.trajectory, timed.min_clearance
    if rep_s is not None:  # start at the requested configuration: escape segment (not validated) first
        escape = time_parameterize(np.stack([qs, qs_valid]), robot.joint_limits, speed_scale=speed_scale, dt=dt,
                               label=label)
        traj = _concat(escape, traj)
        path = np.concatenate([qs[None], path])
    timing_time = time.perf_counter() - t1
    stats = dict(out.stats, launches=checker.launches - launches0, configurations_checked=checker.checked - checked0,
                 transfers=checker.transfers - transfers0, planning_buffer=buffer, stage_times=stages)
    return MotionResult(path, traj, used, planning_time, timing_time, path_length(traj.positions),
                        tcp_length(robot, traj.positions), min_clearance, repairs, tuple(attempts), stats)


def _buffer(margin: float, endpoint_clearance: float, buffer: float) -> float:
    """The planning buffer [m], shrunk to half the endpoints' spare clearance (their smaller clearance [m]
    minus `margin` [m]) so that they stay valid for it."""
    return max(0.0, min(buffer, 0.5 * (endpoint_clearance - margin)))


def _smoothed(out: PlannerOutput, smooth: bool) -> bool:
    """Whether plan_motion shortcuts this planner output."""
    return out.smooth and smooth and len(out.path) > 2


def check_planner_options(planner: str, options: dict, device) -> None:
    """InputError for an option that no planner to be tried reads (PlannerUnavailableError for an unknown
    planner); "auto" passes its options to each planner of its order, so any of theirs is accepted."""
    if planner != "auto":
        get_planner(planner).check_options(options)
        return
    accepted: set[str] = set()
    for name in auto_order(device):
        try:
            spec = get_planner(name)
        except PlannerUnavailableError:
            continue
        if spec.options is None:
            return
        accepted |= spec.options
    unknown = sorted(set(options) - accepted)
    if unknown:
        raise InputError(f"no planner that 'auto' tries ({', '.join(auto_order(device))}) has option "
                         f"{', '.join(map(repr, unknown))}")


def _run_planners(robot, world, plan_checker, checker, qs, qg, planner, deadline, time_budget, seed, options,
                  attempts: list, smooth: bool) -> tuple[PlannerOutput, str, PathCheck | None]:
    """The first planner output (of `planner`, or of auto_order(device) for "auto") whose path validates, its
    name, and the path's check with exact clearance when the path is final as it is (not shortcut, not timed
    by the planner; else None)."""
    names = list(auto_order(robot.device)) if planner == "auto" else [planner]
    last_error = None
    for name in names:
        ta = time.perf_counter()
        try:
            spec = get_planner(name)
            if time.perf_counter() > deadline:
                raise PlanningTimeoutError(f"{name}: no time left in the {time_budget:g} s budget")
            problem = MotionProblem(robot, world, plan_checker, qs.copy(), qg.copy(), deadline, seed, dict(options or {}))
            out, check = _checked_output(spec.fn(problem), problem, name, checker, smooth)
            attempts.append(Attempt(name, True, time.perf_counter() - ta))
            return out, name, check
        except MotionPlanningError as e:
            attempts.append(Attempt(name, False, time.perf_counter() - ta, str(e)))
            if planner != "auto":
                raise
            last_error = e
    raise type(last_error)("auto: every planner failed: "
                           + "; ".join(f"{a.planner}: {a.message}" for a in attempts if not a.ok)) from last_error


@dataclasses.dataclass(frozen=True)
class _Timed:
    """A validated trajectory and the smallest clearance [m] over the path's and its samples' checks."""

    trajectory: TrajectoryStep
    min_clearance: float


def _timed_and_validated(robot, checker: CollisionChecker, out: PlannerOutput, path: np.ndarray,
                         known: PathCheck | None, speed_scale, dt, label) -> tuple[_Timed | None, str | None]:
    """(_Timed, None) when the path (unless the planner timed it) and the timed samples validate at `checker`'s
    margin, else (None, why).

    The path is timed first, then the path and the timed samples (the straight pieces between them) are
    checked in one pass with exact clearances (the path alone is skipped when `known` already holds its
    check). Blended samples that fail are replaced by rest-to-rest timing on the polyline, checked again."""
    def timing(blend: bool) -> TrajectoryStep:
        return time_parameterize(path, robot.joint_limits, speed_scale=speed_scale, dt=dt, label=label, blend=blend)

    traj = out.trajectory if out.trajectory is not None else timing(out.blend)
    check = checker.check_paths([traj.positions] if known is not None else [path, traj.positions], exact=True)
    path_check = known if known is not None else check
    if out.trajectory is None and not path_check.valid[0]:
        return None, "the path failed validation at the checker's resolution"
    samples_ok, samples_clearance = bool(check.valid[-1]), float(check.clearance[-1])
    if not samples_ok and out.trajectory is None and out.blend:  # rest-to-rest on the validated polyline
        traj = timing(False)
        check = checker.check_paths([traj.positions], exact=True)
        samples_ok, samples_clearance = bool(check.valid[0]), float(check.clearance[0])
    if not samples_ok:
        return None, "the timed trajectory failed validation at the checker's resolution"
    return _Timed(traj, min(float(path_check.clearance[0]), samples_clearance)), None


def _checked_output(out, problem: MotionProblem, name: str, checker: CollisionChecker,
                    smooth: bool) -> tuple[PlannerOutput, PathCheck | None]:
    """The planner's output with its path snapped to the endpoints and validated (unless the planner timed the
    motion itself: its samples are checked instead), and the path's check with exact clearance when the path
    is final as it is (not shortcut), else None; MotionPlanningError if the path is malformed or invalid."""
    if isinstance(out, np.ndarray):
        out = PlannerOutput(out)
    path = np.asarray(out.path, dtype=np.float64)
    if path.ndim != 2 or path.shape[1] != problem.robot.dof or len(path) < 2 or not np.isfinite(path).all():
        raise MotionPlanningError(f"{name}: returned a malformed path of shape {path.shape}")
    if np.abs(path[0] - problem.q_start).max() > 1e-5 or np.abs(path[-1] - problem.q_goal).max() > 1e-5:
        raise MotionPlanningError(f"{name}: the returned path does not join the start and goal")
    path[0], path[-1] = problem.q_start, problem.q_goal
    out = dataclasses.replace(out, path=path)
    if out.trajectory is not None:
        return out, None
    final = not _smoothed(out, smooth)  # then its exact clearance is the result's
    check = checker.check_paths([path], exact=final)
    if not check.valid[0]:
        raise MotionPlanningError(f"{name}: the returned path failed validation at the checker's resolution")
    return out, check if final else None


def _concat(a: TrajectoryStep, b: TrajectoryStep) -> TrajectoryStep:
    return TrajectoryStep(b.label, b.dt, np.concatenate([a.positions, b.positions[1:]]),
                          np.concatenate([a.velocities, b.velocities[1:]]),
                          np.concatenate([a.accelerations, b.accelerations[1:]]))


def tcp_length(robot, positions: np.ndarray) -> float:
    """Distance [m] the TCP travels through joint positions [T, dof] (sum of straight pieces), from forward
    kinematics on the host (host_kinematics.tcp_positions: no device round trip)."""
    if len(positions) < 2:
        return 0.0
    p = tcp_positions(robot, positions)
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
