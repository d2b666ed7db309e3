"""Motion planning entry point: `plan_motion` (joint-space goal); see cartesian.py for straight TCP segments.

plan_motion: check the settings (options.MotionOptions) and the endpoints (repairing ones less than
`repair_threshold` in collision), run the planner (or for "auto" the planners of registry.auto_order(device) in
turn), shortcut the path, time it with Ruckig (planning.timing: rest-to-rest, exactly on the polyline; planners
that ask for blending get tiptop_warp.planning.timing's blended timing when its samples validate), and validate
the path and the timed samples (as consecutive edges) at the checker's resolution. A path its planner certified
(PlannerOutput.certified, the kernel rrtc's) is not checked again unless MotionOptions.validate is "dense": its
exact minimum clearance is computed when MotionResult.min_clearance is first read.

Device round trips per query (each a launch plus one download; on a GPU a synchronisation): the two endpoints
in one pass, the planner's path in one, the planner's and shortcutting's own passes, and the shortcut path
with the timed samples in one pass, which also gives the minimum clearance (none of the last for a certified
rest-to-rest path); the TCP path length comes from forward kinematics on the host.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable

import numpy as np

from tiptop_warp.errors import InputError, MotionPlanningError, PlanningTimeoutError
from tiptop_warp.planning.motion.checker import CollisionChecker, PathCheck
from tiptop_warp.planning.motion.endpoints import Repair, endpoint_configuration, ensure_collision_free
from tiptop_warp.planning.motion.host_kinematics import tcp_positions
from tiptop_warp.planning.motion.options import (  # noqa: F401 - check_planner_options: its old home
    PLANNING_BUFFER,
    MotionOptions,
    check_planner_options,
)
from tiptop_warp.planning.motion.problem import MotionProblem, PlannerOutput, path_length
from tiptop_warp.planning.motion.registry import auto_order, get_planner
from tiptop_warp.planning.motion.shortcut import smooth as smooth_path
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.planning.world import PlanningWorld
from tiptop_warp.types import TrajectoryStep

EXACT_BELOW = 0.1  # [m] MotionResult.min_clearance is exact below margin + this, reported as that value above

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
        min_clearance (property): smallest clearance [m] over the final validation's samples: the path (and,
            for blended or planner-timed motions, the straight pieces between the timed samples) at the
            validation resolution, the escape segment of a repaired start excluded; exact below margin +
            EXACT_BELOW (0.1 m), and equal to that where the motion stays farther from everything. For a
            certified path (PlannerOutput.certified) that was not checked again, it is computed on first
            read (one exact check of the path's dense samples, not part of planning_time or timing_time).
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
    clearance: float | Callable[[], float] = dataclasses.field(repr=False)
    repairs: tuple[Repair, ...] = ()
    attempts: tuple[Attempt, ...] = ()
    stats: dict = dataclasses.field(default_factory=dict)

    @property
    def min_clearance(self) -> float:
        """The smallest clearance [m] of the motion (class docstring), computed on first read when deferred."""
        if callable(self.clearance):
            object.__setattr__(self, "clearance", float(self.clearance()))
        return self.clearance

    def __getstate__(self) -> dict:
        """Pickled with the clearance computed (a deferred check holds the checker's device arrays)."""
        self.min_clearance  # noqa: B018 - resolves a deferred clearance
        return dict(self.__dict__)

    @property
    def total_time(self) -> float:
        """planning_time + timing_time [s]."""
        return self.planning_time + self.timing_time

    def reversed(self) -> MotionResult:
        """The same motion backwards (rest-to-rest jerk-limited profiles are valid in reverse)."""
        t = self.trajectory
        traj = TrajectoryStep(t.label, t.dt, t.positions[::-1].copy(), -t.velocities[::-1],
                              t.accelerations[::-1].copy())
        return dataclasses.replace(self, path=self.path[::-1].copy(), trajectory=traj)


# ---------------------------------------------------------------------------- plan_motion
def plan_motion(robot, world: PlanningWorld, q_start, q_goal, request: MotionOptions | None = None, *,
                checker: CollisionChecker | None = None, **options) -> MotionResult:
    """Plan a collision-free, jerk-limited joint trajectory from q_start to q_goal.

    Settings come as a MotionOptions `request`, as keyword options of the same names (`planner="rrtc",
    time_budget=2.0, seed=3, speed_scale, dt, margin, repair_threshold, planning_buffer, smooth, options={...}
    (planner options), label`), or both (the keywords replace the request's fields). All are checked before any
    work starts.

    Args:
        robot: the planning model; world: obstacles and held object.
        q_start, q_goal: joint configurations [rad], shape [dof], inside the joint limits.
        request: the query's settings (MotionOptions; default: its defaults).
        checker: reuse a CollisionChecker of this world (its buffers and compiled launch); its margin is used.
        **options: MotionOptions fields by name.

    Raises:
        JointLimitError: an endpoint outside the joint limits. InputError: bad shapes, an unknown keyword or a
            value out of range (negative margin or seed, a budget that is not > 0, a planner option's value).
        StartInCollisionError / GoalInCollisionError: an endpoint in collision deeper than repair_threshold.
        PlanningTimeoutError: no path within the budget. NoPathError: the planner gave up.
        PlannerUnavailableError: unknown planner, or an explicitly requested one that cannot be imported.
    """
    t0 = time.perf_counter()
    req = MotionOptions.from_keywords(request, **options) if options or request is None else request
    if not isinstance(req, MotionOptions):
        raise InputError(f"request must be a MotionOptions, got {type(req).__name__}")
    if not isinstance(world, PlanningWorld):
        raise InputError(f"world must be a PlanningWorld, got {type(world).__name__}")
    if checker is not None and not isinstance(checker, CollisionChecker):
        raise InputError(f"checker must be a CollisionChecker, got {type(checker).__name__}")
    qs, qg = endpoint_configuration(robot, q_start, "start"), endpoint_configuration(robot, q_goal, "goal")
    check_planner_options(req.planner, req.planner_options, robot.device)
    if checker is None:
        checker = CollisionChecker(robot, world, margin=req.margin)
    rng = np.random.default_rng([req.seed, 7])
    counters0 = checker.launches, checker.checked, checker.transfers
    ends = checker.clearance(np.stack([qs, qg]))  # both endpoints in one pass
    qs_valid, rep_s, cs = ensure_collision_free(robot, world, checker, qs, ends[0], "start", req.repair_threshold,
                                                2 * req.planning_buffer, rng)
    qg_valid, rep_g, cg = ensure_collision_free(robot, world, checker, qg, ends[1], "goal", req.repair_threshold,
                                                2 * req.planning_buffer, rng)
    run = _PlannerRun(robot, world, checker, qs_valid, qg_valid, req, deadline=t0 + req.time_budget)
    stages = run.stages
    stages["endpoints"] = time.perf_counter() - t0
    buffer = _buffer(checker.margin, min(cs, cg), req.planning_buffer)
    for retry in range(3):
        out, path, known = _plan_and_shortcut(run, buffer)
        planning_time = time.perf_counter() - t0
        t1 = time.perf_counter()
        timed, why = _timed_and_validated(robot, checker, out, path, known, req,
                                          certified=_trusted(out, req.smooth, req.validate))
        stages["timing_validation"] += time.perf_counter() - t1
        if timed is not None:
            break
        run.attempts.append(Attempt(run.used, False, time.perf_counter() - t1,
                                    f"{why} (planning buffer {1000 * buffer:.1f} mm)"))
        if time.perf_counter() > run.deadline or retry == 2:
            raise MotionPlanningError(f"{run.used}: {why}")
        buffer = max(2.0 * buffer, 0.002)
    traj = timed.trajectory
    if rep_s is not None:  # start at the requested configuration: escape segment (not validated) first
        escape = time_parameterize(np.stack([qs, qs_valid]), robot.joint_limits, speed_scale=req.speed_scale,
                                   dt=req.dt, label=req.label)
        traj = _concat(escape, traj)
        path = np.concatenate([qs[None], path])
    timing_time = time.perf_counter() - t1
    stats = dict(out.stats, launches=checker.launches - counters0[0],
                 configurations_checked=checker.checked - counters0[1], transfers=checker.transfers - counters0[2],
                 planning_buffer=buffer, stage_times=stages)
    return MotionResult(path, traj, run.used, planning_time, timing_time, path_length(traj.positions),
                        polyline_tcp_length(robot, path) if timed.on_path else tcp_length(robot, traj.positions),
                        timed.min_clearance,
                        tuple(r for r in (rep_s, rep_g) if r is not None), tuple(run.attempts), stats)


def _buffer(margin: float, endpoint_clearance: float, buffer: float) -> float:
    """The planning buffer [m], shrunk to half the endpoints' spare clearance (their smaller clearance [m]
    minus `margin` [m]) so that they stay valid for it."""
    return max(0.0, min(buffer, 0.5 * (endpoint_clearance - margin)))


def _smoothed(out: PlannerOutput, smooth: bool) -> bool:
    """Whether plan_motion shortcuts this planner output."""
    return out.smooth and smooth and len(out.path) > 2


@dataclasses.dataclass
class _PlannerRun:
    """One plan_motion query as the planner loop sees it.

    Attributes:
        robot, world: the query's; checker: the CollisionChecker at the required margin (final validation).
        qs, qg: the collision-free endpoints [rad], shape [dof] (repaired where they were slightly in collision).
        request: the query's MotionOptions; deadline: time.perf_counter() value [s] of the end of the budget.
        attempts: every planner tried so far; used: the planner whose output is the answer.
        stages: seconds per stage (endpoints, planner, shortcut, timing_validation) [s].
    """

    robot: object
    world: PlanningWorld
    checker: CollisionChecker
    qs: np.ndarray
    qg: np.ndarray
    request: MotionOptions
    deadline: float
    attempts: list[Attempt] = dataclasses.field(default_factory=list)
    used: str = ""
    stages: dict = dataclasses.field(
        default_factory=lambda: {"endpoints": 0.0, "planner": 0.0, "shortcut": 0.0, "timing_validation": 0.0})


def _plan_and_shortcut(run: _PlannerRun, buffer: float) -> tuple[PlannerOutput, np.ndarray, PathCheck | None]:
    """Run the planners with `buffer` [m] of extra clearance and shortcut the answer: (output, path, the path's
    check when final as it is, else None); stage times go to run.stages."""
    req = run.request
    plan_checker = run.checker.with_margin(run.checker.margin + buffer)
    ta = time.perf_counter()
    out, known = _run_planners(run, plan_checker)
    run.stages["planner"] += time.perf_counter() - ta
    path = out.path
    if _smoothed(out, req.smooth):
        ta = time.perf_counter()
        path = smooth_path(plan_checker, path, np.random.default_rng([req.seed, 11]), deadline=run.deadline)
        run.stages["shortcut"] += time.perf_counter() - ta
    return out, path, known


def _run_planners(run: _PlannerRun, plan_checker: CollisionChecker) -> tuple[PlannerOutput, PathCheck | None]:
    """The first planner output (of the requested planner, or of auto_order(device) for "auto") whose path
    validates, and the path's check with exact clearance when the path is final as it is (not shortcut, not timed
    by the planner; else None); sets run.used to that planner's name and appends to run.attempts."""
    req = run.request
    names = list(auto_order(run.robot.device)) if req.planner == "auto" else [req.planner]
    last_error = None
    for name in names:
        ta = time.perf_counter()
        try:
            spec = get_planner(name)
            if time.perf_counter() > run.deadline:
                raise PlanningTimeoutError(f"{name}: no time left in the {req.time_budget:g} s budget")
            problem = MotionProblem(run.robot, run.world, plan_checker, run.qs.copy(), run.qg.copy(), run.deadline,
                                    req.seed, req.planner_options)
            out, check = _checked_output(spec.fn(problem), problem, name, run.checker, req.smooth, req.validate)
            run.attempts.append(Attempt(name, True, time.perf_counter() - ta))
            run.used = name
            return out, check
        except MotionPlanningError as e:
            run.attempts.append(Attempt(name, False, time.perf_counter() - ta, str(e)))
            if req.planner != "auto":
                raise
            last_error = e
    raise type(last_error)("auto: every planner failed: "
                           + "; ".join(f"{a.planner}: {a.message}" for a in run.attempts if not a.ok)) from last_error


@dataclasses.dataclass(frozen=True)
class _Timed:
    """A validated trajectory, the smallest clearance [m] over the path's and its samples' checks (or the check
    that gives it, deferred), and whether its samples lie on the path's polyline (a rest-to-rest timing's)."""

    trajectory: TrajectoryStep
    min_clearance: float | Callable[[], float]
    on_path: bool = False


@dataclasses.dataclass(frozen=True)
class _DeferredClearance:
    """The exact minimum clearance [m] of a certified path, as plan_motion's final check would give it, computed
    when called (MotionResult.min_clearance reads it on first use), at the gripper opening [m] the path was
    planned with (the robot's opening is set back for the check if it has changed since, then restored)."""

    checker: CollisionChecker
    path: np.ndarray
    opening: float

    def __call__(self) -> float:
        robot = self.checker.robot
        now = robot.gripper_opening
        if now != self.opening:
            robot.set_gripper_opening(self.opening)
        try:
            return float(self.checker.check_paths([self.path], exact=True, exact_below=EXACT_BELOW).clearance[0])
        finally:
            if now != self.opening:
                robot.set_gripper_opening(now)


def _timed_and_validated(robot, checker: CollisionChecker, out: PlannerOutput, path: np.ndarray,
                         known: PathCheck | None, req: MotionOptions,
                         certified: bool = False) -> tuple[_Timed | None, str | None]:
    """(_Timed, None) when the path (unless the planner timed it) and the timed motion validate at `checker`'s
    margin, else (None, why). A `certified` path (the planner's certified output, not shortcut here, with
    MotionOptions.validate "certified") timed on its polyline needs no check: its clearance is deferred.

    The path is timed first. Rest-to-rest timing (Ruckig, phase-synchronized) moves along the polyline itself,
    so when every timed sample lies on the path (within ON_PATH_TOL) the path's exact check is the motion's.
    Otherwise (blended or planner-timed motions) the path and the timed samples (the straight pieces between
    them) are checked in one pass with exact clearances (the path alone is skipped when `known` already holds
    its check). Blended samples that fail are replaced by rest-to-rest timing on the polyline."""
    def timing(blend: bool) -> TrajectoryStep:
        return time_parameterize(path, robot.joint_limits, speed_scale=req.speed_scale, dt=req.dt, label=req.label,
                                 blend=blend)

    planner_timed = out.trajectory is not None
    traj = out.trajectory if planner_timed else timing(out.blend)
    if not planner_timed and not out.blend and on_polyline(traj.positions, path):
        if known is None and certified:  # nothing left to check: the exact clearance when it is read
            return _Timed(traj, _DeferredClearance(checker, path, robot.gripper_opening), True), None
        path_check = known if known is not None else checker.check_paths([path], exact=True,
                                                                          exact_below=EXACT_BELOW)
        if not path_check.valid[0]:
            return None, "the path failed validation at the checker's resolution"
        return _Timed(traj, float(path_check.clearance[0]), True), None
    check = checker.check_paths([traj.positions] if known is not None else [path, traj.positions], exact=True,
                                exact_below=EXACT_BELOW)
    path_check = known if known is not None else check
    if not planner_timed and not path_check.valid[0]:
        return None, "the path failed validation at the checker's resolution"
    samples_ok, samples_clearance = bool(check.valid[-1]), float(check.clearance[-1])
    if not samples_ok and not planner_timed and out.blend:  # rest-to-rest on the validated polyline
        traj = timing(False)
        if on_polyline(traj.positions, path):
            return _Timed(traj, float(path_check.clearance[0]), True), None
        check = checker.check_paths([traj.positions], exact=True, exact_below=EXACT_BELOW)
        samples_ok, samples_clearance = bool(check.valid[0]), float(check.clearance[0])
    if not samples_ok:
        return None, "the timed trajectory failed validation at the checker's resolution"
    return _Timed(traj, min(float(path_check.clearance[0]), samples_clearance)), None


ON_PATH_TOL = 1e-6  # [rad] largest distance (per joint) of a rest-to-rest sample from the polyline


def on_polyline(samples: np.ndarray, path: np.ndarray, tol: float = ON_PATH_TOL) -> bool:
    """Whether every configuration of `samples` [T, dof] lies within `tol` [rad] (max norm) of one of the straight
    segments of `path` [M, dof]; the samples of a rest-to-rest timing do (they only move along the segments).

    Each sample is first measured against its nearest segment in the Euclidean norm (projections from one
    matrix product); if that segment is within `tol` in the max norm for every sample the answer is True, else
    every segment is measured in the max norm (`_on_polyline_exact`). Samples that move along the path in order
    (a rest-to-rest timing's) are first tested against the segment their travelled distance falls on
    (`_on_polyline_in_order`, linear in the samples): a pass there is an answer, a failure is not."""
    if _on_polyline_in_order(samples, path, tol):
        return True
    a, d = path[:-1], np.diff(path, axis=0)  # [S, dof] segment starts and directions
    dd = np.maximum(np.einsum("sd,sd->s", d, d), 1e-300)
    xd = samples @ d.T - np.einsum("sd,sd->s", a, d)  # [T, S] (x - a_s) . d_s
    u = np.clip(xd / dd, 0.0, 1.0)
    xa = (samples * samples).sum(axis=1)[:, None] - 2.0 * samples @ a.T + (a * a).sum(axis=1)  # |x - a_s|^2
    nearest = np.argmin(xa - 2.0 * u * xd + u * u * dd, axis=1)  # |x - a_s - u d_s|^2 [T, S]
    rows = np.arange(len(samples))
    gap = np.abs(samples - (a[nearest] + u[rows, nearest, None] * d[nearest])).max(axis=1)
    return bool(gap.max() <= tol) or _on_polyline_exact(samples, path, tol)


def _on_polyline_in_order(samples: np.ndarray, path: np.ndarray, tol: float) -> bool:
    """Whether every sample lies within `tol` [rad] (max norm) of the segment of `path` that its distance
    travelled from samples[0] (the sum of the Euclidean steps between samples) falls on, or of either segment
    beside that one. True means on the polyline; False only that the samples do not follow it in order (a test
    of O(T dof) work: one candidate segment per sample instead of every segment). Joints run along the rows
    ([dof, T] arrays): NumPy reduces across 7 long rows far faster than along 7-wide ones."""
    d = np.diff(path, axis=0)
    if len(samples) < 1 or len(d) < 1:
        return False
    x = np.ascontiguousarray(samples.T)
    step = np.diff(x, axis=1)
    travelled = np.concatenate([[0.0], np.cumsum(np.sqrt((step * step).sum(axis=0)))])
    corners = np.concatenate([[0.0], np.cumsum(np.sqrt((d * d).sum(axis=1)))])  # arc length at the waypoints
    seg = np.clip(np.searchsorted(corners, travelled, side="right") - 1, 0, len(d) - 1)
    dd, a, d = np.maximum((d * d).sum(axis=1), 1e-300), path[:-1].T, d.T
    gap = np.full(len(samples), np.inf)
    for k in (seg, np.maximum(seg - 1, 0), np.minimum(seg + 1, d.shape[1] - 1)):
        r = x - a[:, k]
        u = np.clip((r * d[:, k]).sum(axis=0) / dd[k], 0.0, 1.0)
        gap = np.minimum(gap, np.abs(r - u * d[:, k]).max(axis=0))
        if gap.max() <= tol:
            return True
    return False


def _on_polyline_exact(samples: np.ndarray, path: np.ndarray, tol: float) -> bool:
    """on_polyline with every sample measured against every segment in the max norm."""
    a, d = path[:-1], np.diff(path, axis=0)
    dd = np.maximum(np.einsum("sd,sd->s", d, d), 1e-300)
    u = np.clip(np.einsum("tsd,sd->ts", samples[:, None, :] - a[None], d) / dd, 0.0, 1.0)  # [T, S]
    gap = np.abs(samples[:, None, :] - (a[None] + u[..., None] * d[None])).max(axis=2)  # [T, S]
    return bool(gap.min(axis=1).max() <= tol)


def _checked_output(out, problem: MotionProblem, name: str, checker: CollisionChecker, smooth: bool,
                    validate: str = "dense") -> tuple[PlannerOutput, PathCheck | None]:
    """The planner's output with its path snapped to the endpoints and validated (unless the planner timed the
    motion itself: its samples are checked instead, or `_trusted`: it certified the path itself), and the
    path's check with exact clearance when the path is final as it is (not shortcut), else None;
    MotionPlanningError if the path is malformed or invalid. Snapping moves an end by at most 1e-5 rad (a
    float32 round trip), far inside the planning buffer a certified path keeps."""
    if isinstance(out, np.ndarray):
        out = PlannerOutput(out)
    path = np.asarray(out.path, dtype=np.float64)
    if path.ndim != 2 or path.shape[1] != problem.robot.dof or len(path) < 2 or not np.isfinite(path).all():
        raise MotionPlanningError(f"{name}: returned a malformed path of shape {path.shape}")
    if np.abs(path[0] - problem.q_start).max() > 1e-5 or np.abs(path[-1] - problem.q_goal).max() > 1e-5:
        raise MotionPlanningError(f"{name}: the returned path does not join the start and goal")
    path[0], path[-1] = problem.q_start, problem.q_goal
    out = dataclasses.replace(out, path=path)
    if out.trajectory is not None or _trusted(out, smooth, validate):
        return out, None
    final = not _smoothed(out, smooth)  # then its exact clearance is the result's
    check = checker.check_paths([path], exact=final, exact_below=EXACT_BELOW)
    if not check.valid[0]:
        raise MotionPlanningError(f"{name}: the returned path failed validation at the checker's resolution")
    return out, check if final else None


def _trusted(out: PlannerOutput, smooth: bool, validate: str) -> bool:
    """Whether plan_motion takes the planner's certification of its path (PlannerOutput.certified) instead of
    checking it: with validate "certified", for a path that is final as the planner returned it."""
    return validate == "certified" and out.certified and out.trajectory is None and not _smoothed(out, smooth)


def _concat(a: TrajectoryStep, b: TrajectoryStep) -> TrajectoryStep:
    return TrajectoryStep(b.label, b.dt, np.concatenate([a.positions, b.positions[1:]]),
                          np.concatenate([a.velocities, b.velocities[1:]]),
                          np.concatenate([a.accelerations, b.accelerations[1:]]))


POLYLINE_TCP_STEP = 0.05  # [rad] largest joint step of polyline_tcp_length's fine chords


def polyline_tcp_length(robot, path: np.ndarray, max_step: float = POLYLINE_TCP_STEP) -> float:
    """Distance [m] the TCP travels along the straight joint-space segments of `path` [M, dof] (the motion of a
    rest-to-rest timing, which stays on them): each segment cut into an even number n of equal pieces of at
    most `max_step` [rad] in every joint, and the chord sums L_h of the pieces and L_2h of piece pairs
    extrapolated to (4 L_h - L_2h) / 3 (Richardson: a chord sum of a smooth curve falls short of its arc by
    c h^2 + O(h^4); each segment's TCP curve is smooth, its corners lie at the waypoints, which the even counts
    keep at even sample indices, so no chord of either sum crosses one). Host kinematics
    (host_kinematics.tcp_positions) of about |path| / max_step configurations: a fifth of tcp_length's at its
    step, and closer to the arc (about 1e-6 m against 1e-5 m to 1e-4 m over a few metres)."""
    if len(path) < 2:
        return 0.0
    d = np.diff(path, axis=0)
    n = 2 * np.maximum(1, np.ceil(np.abs(d).max(axis=1) / (2.0 * max_step))).astype(int)  # pieces per segment
    seg = np.repeat(np.arange(len(n)), n)
    t = np.arange(len(seg)) - np.repeat(np.cumsum(n) - n, n)  # piece index within its segment
    q = np.concatenate([path[seg] + (t / n[seg])[:, None] * d[seg], path[-1:]])
    p = tcp_positions(robot, q)
    fine = np.linalg.norm(np.diff(p, axis=0), axis=1).sum()
    coarse = np.linalg.norm(np.diff(p[::2], axis=0), axis=1).sum()
    return float((4.0 * fine - coarse) / 3.0)


TCP_LENGTH_STEP = 0.01  # [rad] largest joint step between the samples tcp_length measures chords between


def tcp_length(robot, positions: np.ndarray, max_step: float = TCP_LENGTH_STEP) -> float:
    """Distance [m] the TCP travels through joint positions [T, dof] (the sum of straight pieces between TCP
    positions, from forward kinematics on the host: host_kinematics.tcp_positions, no device round trip).

    Consecutive timed samples move a few milliradians; every stride-th of them (and the last) is used, the
    largest stride whose pieces stay within `max_step` [rad] in every joint: a chord of a TCP curve of radius
    R and length c falls short of its arc by about c^3 / (24 R^2), about 0.2 um for 1 cm at R = 0.5 m, while
    the host kinematics of 1000 samples took a millisecond, as long as Ruckig's timing."""
    if len(positions) < 2:
        return 0.0
    step = float(np.abs(np.diff(positions, axis=0)).max())
    stride = max(1, int(max_step / step)) if step > 0 else len(positions)
    idx = np.arange(0, len(positions), stride)
    if idx[-1] != len(positions) - 1:
        idx = np.append(idx, len(positions) - 1)
    p = tcp_positions(robot, positions[idx])
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
