"""Jerk-limited time-parameterization of joint-space paths with Ruckig (community edition).

Ruckig's intermediate-waypoint input calls a cloud service, so a path is timed as a chain of state-to-state
segments, one per waypoint pair:
- `blend=False` (default): every segment is rest-to-rest and timed as a one-DoF Ruckig problem in the path
  parameter s in [0, 1] (q = a + s (b - a)) under the tightest of the joints' limits (v_s = min_j v_j /
  |b_j - a_j|, likewise for acceleration and jerk), so the timed motion stays exactly on the straight
  joint-space line between waypoints: a path whose polyline was collision-checked stays checked. (7-DoF
  phase synchronization is not enough: when the joint that limits the duration by velocity is not the one
  that limits it by acceleration or jerk, Ruckig silently falls back to time synchronization, which leaves
  the line - seen on a Panda path, 0.065 rad off a 1.5 rad segment.) Interior waypoints that lie on the line
  through their neighbours are dropped first, so a densely sampled straight stretch does not stop at every
  sample.
- `blend=True`: interior waypoints are passed with a non-zero velocity (faster, smoother), which leaves
  the polyline; the caller must collision-check the timed samples.
Speed scale s scales velocity, acceleration and jerk limits by s, s^2 and s^3: the same motion in 1/s the time.

Sampling evaluates the Ruckig profiles in closed form, vectorized over all samples: every profile is a chain of
constant-jerk phases (a 2-phase brake pre-trajectory, the 7 phases, then a hold at the final acceleration),
laid out as one table of phase start times and states per coordinate; a sample finds its phase with one
searchsorted and integrates p + v tau + a tau^2 / 2 + j tau^3 / 6 from the phase start (planning/profile_sampling.py,
whose samplers are re-exported here). The rest-to-rest
segments are solved in one Ruckig call, one independent DoF (Synchronization.No) per segment, which gives
each segment the profile a one-DoF solve gives it. `time_parameterize(..., reference=True)` keeps the
original per-segment solves and the per-sample `Trajectory.at_time` loop (`sample_reference`), the ground
truth for the tests and `benchmarks/timing.py`.
"""

from __future__ import annotations

import numpy as np
from ruckig import InputParameter, Result, Ruckig, Synchronization, Trajectory

from tiptop_warp.errors import InputError, TimingError
from tiptop_warp.planning.profile_sampling import sample_lines, sample_reference, sample_trajectories  # noqa: F401
from tiptop_warp.robot.config import JointLimits
from tiptop_warp.types import TrajectoryStep

COLLINEAR_TOL = 1e-6  # [rad] distance from the neighbours' line under which a waypoint is dropped
_SOLVED = (Result.Working, Result.Finished)


def time_parameterize(waypoints, limits: JointLimits, *, speed_scale: float = 1.0, dt: float = 0.002,
                      label: str = "", blend: bool = False, reference: bool = False) -> TrajectoryStep:
    """Time a joint path under velocity, acceleration and jerk limits and sample it every dt.

    Args:
        waypoints: joint positions [rad], shape [M, dof], M >= 1, inside the position limits.
        limits: the robot's JointLimits.
        speed_scale: fraction of the limits to use, in (0, 1].
        dt: sample period [s] of the returned trajectory.
        label: label of the returned TrajectoryStep.
        blend: pass interior waypoints without stopping (see the module docstring).
        reference: one Ruckig solve per segment and one `Trajectory.at_time` call per sample (the original
            implementation: the same samples to ~1e-12, several times slower; for tests and benchmarks).

    Returns:
        TrajectoryStep starting and ending at rest on the first and last waypoint.
    """
    path = _check_waypoints(waypoints, limits)
    if not 0.0 < speed_scale <= 1.0:
        raise InputError(f"speed_scale must be in (0, 1], got {speed_scale}")
    if not dt > 0.0:
        raise InputError(f"dt must be > 0, got {dt}")
    path = drop_collinear(path)
    vmax = limits.velocity * speed_scale
    amax = limits.acceleration * speed_scale**2
    jmax = limits.jerk * speed_scale**3
    segments = _blended(path, vmax, amax, jmax, limits) if blend else None  # None: rest-to-rest
    if reference:
        if segments is None:
            segments = [LineSegment(a, b, vmax, amax, jmax) for a, b in zip(path[:-1], path[1:])]
        return sample_reference(segments, path[-1], dt, label)
    if segments is not None:
        return sample_trajectories(segments, path[-1], dt, label)
    profiles, durations = line_profiles(path, vmax, amax, jmax)
    return sample_lines(path, profiles, durations, dt, label)


class LineSegment:
    """Rest-to-rest motion along the straight joint-space line a -> b: a one-DoF jerk-limited profile s(t)
    in [0, 1] under the tightest joint limits. Same `duration` / `at_time` interface as ruckig.Trajectory.
    The reference path's segment; `line_profiles` solves the same profiles for all segments at once."""

    def __init__(self, a: np.ndarray, b: np.ndarray, vmax: np.ndarray, amax: np.ndarray, jmax: np.ndarray):
        self.a, self.d = a, b - a
        moving = np.abs(self.d) > 1e-12
        self.traj = None
        self.duration = 0.0
        if moving.any():
            scale = np.abs(self.d[moving])
            inp = InputParameter(1)
            inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0], [0.0], [0.0]
            inp.target_position, inp.target_velocity, inp.target_acceleration = [1.0], [0.0], [0.0]
            inp.max_velocity = [float((vmax[moving] / scale).min())]
            inp.max_acceleration = [float((amax[moving] / scale).min())]
            inp.max_jerk = [float((jmax[moving] / scale).min())]
            self.traj = Trajectory(1)
            result = Ruckig(1).calculate(inp, self.traj)
            if result not in _SOLVED:
                raise TimingError(f"Ruckig could not time the segment {np.round(a, 4)} -> {np.round(b, 4)}: {result}")
            self.duration = self.traj.duration

    def at_time(self, t: float):
        """Joint position [rad], velocity [rad/s] and acceleration [rad/s^2] at time t [s] into the segment."""
        if self.traj is None:
            return self.a, np.zeros_like(self.a), np.zeros_like(self.a)
        s, sd, sdd = self.traj.at_time(t)
        return self.a + s[0] * self.d, sd[0] * self.d, sdd[0] * self.d


def line_profiles(path: np.ndarray, vmax: np.ndarray, amax: np.ndarray, jmax: np.ndarray):
    """The `LineSegment` profiles s(t), 0 -> 1 at rest, of every segment path[k] -> path[k + 1], solved in one
    Ruckig call with one independent DoF (Synchronization.No) per moving segment.

    Args:
        path: waypoints [rad], shape [M, dof].
        vmax, amax, jmax: joint limits [rad/s], [rad/s^2], [rad/s^3], shape [dof].

    Returns:
        profiles: a ruckig.Profile of s per segment, None where the segment does not move.
        durations: segment durations [s], shape [M - 1].
    """
    dist = np.abs(np.diff(path, axis=0))
    moving = dist > 1e-12
    seg = np.flatnonzero(moving.any(axis=1))
    profiles, durations = [None] * len(dist), np.zeros(len(dist))
    if len(seg) == 0:
        return profiles, durations
    m = moving[seg]
    d = np.where(m, dist[seg], 1.0)  # joints that do not move get no limit (inf below), not a division by 0
    n = len(seg)
    inp = InputParameter(n)
    zeros = [0.0] * n
    inp.current_position, inp.current_velocity, inp.current_acceleration = zeros, zeros, zeros
    inp.target_position, inp.target_velocity, inp.target_acceleration = [1.0] * n, zeros, zeros
    inp.max_velocity = np.where(m, vmax / d, np.inf).min(axis=1).tolist()
    inp.max_acceleration = np.where(m, amax / d, np.inf).min(axis=1).tolist()
    inp.max_jerk = np.where(m, jmax / d, np.inf).min(axis=1).tolist()
    inp.synchronization = Synchronization.No
    traj = Trajectory(n)
    if Ruckig(n).calculate(inp, traj) not in _SOLVED:
        for k in seg:  # raises the one-segment error that names the segment
            LineSegment(path[k], path[k + 1], vmax, amax, jmax)
        raise TimingError(f"Ruckig could not time the {n} rest-to-rest segments together")
    for k, profile, duration in zip(seg, traj.profiles[0], traj.independent_min_durations):
        profiles[k], durations[k] = profile, duration
    return profiles, durations


def drop_collinear(path: np.ndarray, tol: float = COLLINEAR_TOL) -> np.ndarray:
    """Remove repeated waypoints and waypoints lying on the segment between their kept neighbours (within
    tol [rad]). A vectorized test first returns paths that lose nothing without running the loop."""
    if len(path) >= 2 and not _may_drop(path, tol):
        return path.copy()
    return drop_collinear_loop(path, tol)


def drop_collinear_loop(path: np.ndarray, tol: float = COLLINEAR_TOL) -> np.ndarray:
    """`drop_collinear` one waypoint at a time: each one is tested against the last kept ones."""
    keep = [path[0]]
    for p in path[1:]:
        if np.abs(p - keep[-1]).max() <= tol:
            continue
        if len(keep) >= 2 and _on_segment(keep[-1], keep[-2], p, tol):
            keep[-1] = p  # the last kept point lies on keep[-2] -> p: extend that segment instead
        else:
            keep.append(p)
    if len(keep) == 1:
        keep.append(keep[0])
    return np.asarray(keep)


def _may_drop(path: np.ndarray, tol: float) -> bool:
    """False only if drop_collinear keeps every waypoint: no step of max-norm <= tol [rad] and no interior
    waypoint within 2 tol of the line through its neighbours (twice the loop's own test, so rounding in this
    vectorized version can only send a path to the exact loop, never past it)."""
    if (np.abs(np.diff(path, axis=0)).max(axis=1) <= tol).any():
        return True
    a, x, b = path[:-2], path[1:-1], path[2:]
    d = b - a
    t = np.einsum("ij,ij->i", x - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    return bool((np.linalg.norm(a + t[:, None] * d - x, axis=1) <= 2.0 * tol).any())


def _on_segment(x: np.ndarray, a: np.ndarray, b: np.ndarray, tol: float) -> bool:
    d = b - a
    dd = float(np.dot(d, d))
    if dd <= tol * tol:  # a and b coincide (the path turns back): x is not between them
        return False
    t = float(np.dot(x - a, d) / dd)
    return 0.0 < t < 1.0 and np.linalg.norm(a + t * d - x) <= tol


def pass_through_velocities(path: np.ndarray, vmax: np.ndarray, amax: np.ndarray) -> np.ndarray:
    """Velocities at the waypoints for blending: zero at both ends; inside, per joint, zero where the joint
    reverses and otherwise the smaller neighbouring segment's mean speed, capped so the joint can still stop
    within the shorter neighbouring segment."""
    v = np.zeros_like(path)
    if len(path) < 3:
        return v
    d0, d1 = path[1:-1] - path[:-2], path[2:] - path[1:-1]
    t0 = np.maximum(np.max(np.abs(d0) / vmax, axis=1), 1e-9)[:, None]
    t1 = np.maximum(np.max(np.abs(d1) / vmax, axis=1), 1e-9)[:, None]
    same = np.sign(d0) == np.sign(d1)
    speed = np.minimum(np.abs(d0) / t0, np.abs(d1) / t1)
    stop_cap = np.sqrt(amax * np.minimum(np.abs(d0), np.abs(d1)))
    v[1:-1] = np.where(same, np.sign(d1) * np.minimum(0.5 * speed, np.minimum(stop_cap, vmax)), 0.0)
    return v


def _blended(path, vmax, amax, jmax, limits: JointLimits) -> list[Trajectory] | None:
    """Segments passing the interior waypoints at `pass_through_velocities`; None if one has no solution."""
    through = pass_through_velocities(path, vmax, amax)
    dof = path.shape[1]
    otg, inp = Ruckig(dof), InputParameter(dof)
    inp.current_acceleration, inp.target_acceleration = np.zeros(dof), np.zeros(dof)
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = vmax, amax, jmax
    inp.min_position, inp.max_position = limits.lower, limits.upper
    inp.synchronization = Synchronization.TimeIfNecessary
    segments = []
    for k in range(len(path) - 1):
        inp.current_position, inp.current_velocity = path[k], through[k]
        inp.target_position, inp.target_velocity = path[k + 1], through[k + 1]
        traj = Trajectory(dof)
        if otg.calculate(inp, traj) not in _SOLVED:
            return None
        segments.append(traj)
    return segments


def _check_waypoints(waypoints, limits: JointLimits) -> np.ndarray:
    path = np.asarray(waypoints, dtype=np.float64)
    dof = len(limits.lower)
    if path.ndim != 2 or path.shape[1] != dof or path.shape[0] < 1:
        raise InputError(f"waypoints must have shape (M >= 1, {dof}), got {path.shape}")
    if not np.isfinite(path).all():
        raise InputError("waypoints contain NaN or infinite values")
    outside = (path < limits.lower - 1e-6) | (path > limits.upper + 1e-6)
    if outside.any():
        k, j = np.argwhere(outside)[0]
        raise InputError(f"waypoint {k}: joint {j + 1} = {path[k, j]:.4f} rad is outside its limits "
                         f"[{limits.lower[j]:.4f}, {limits.upper[j]:.4f}]")
    return path
