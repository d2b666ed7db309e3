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
"""

from __future__ import annotations

import numpy as np
from ruckig import InputParameter, Result, Ruckig, Synchronization, Trajectory

from tiptop_warp.errors import InputError, TimingError
from tiptop_warp.robot.config import JointLimits
from tiptop_warp.types import TrajectoryStep

COLLINEAR_TOL = 1e-6  # [rad] distance from the neighbours' line under which a waypoint is dropped


def time_parameterize(waypoints, limits: JointLimits, *, speed_scale: float = 1.0, dt: float = 0.002,
                      label: str = "", blend: bool = False) -> TrajectoryStep:
    """Time a joint path under velocity, acceleration and jerk limits and sample it every dt.

    Args:
        waypoints: joint positions [rad], shape [M, dof], M >= 1, inside the position limits.
        limits: the robot's JointLimits.
        speed_scale: fraction of the limits to use, in (0, 1].
        dt: sample period [s] of the returned trajectory.
        label: label of the returned TrajectoryStep.
        blend: pass interior waypoints without stopping (see the module docstring).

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
    segments = _blended(path, vmax, amax, jmax, limits) if blend else None
    if segments is None:  # rest-to-rest (also when a blended segment has no solution)
        segments = [LineSegment(a, b, vmax, amax, jmax) for a, b in zip(path[:-1], path[1:])]
    return _sample(segments, path[-1], dt, label)


class LineSegment:
    """Rest-to-rest motion along the straight joint-space line a -> b: a one-DoF jerk-limited profile s(t)
    in [0, 1] under the tightest joint limits. Same `duration` / `at_time` interface as ruckig.Trajectory."""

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
            if result not in (Result.Working, Result.Finished):
                raise TimingError(f"Ruckig could not time the segment {np.round(a, 4)} -> {np.round(b, 4)}: {result}")
            self.duration = self.traj.duration

    def at_time(self, t: float):
        if self.traj is None:
            return self.a, np.zeros_like(self.a), np.zeros_like(self.a)
        s, sd, sdd = self.traj.at_time(t)
        return self.a + s[0] * self.d, sd[0] * self.d, sdd[0] * self.d


def drop_collinear(path: np.ndarray, tol: float = COLLINEAR_TOL) -> np.ndarray:
    """Remove repeated waypoints and waypoints lying on the segment between their kept neighbours."""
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
    for k in range(1, len(path) - 1):
        d0, d1 = path[k] - path[k - 1], path[k + 1] - path[k]
        t0 = np.max(np.abs(d0) / vmax)
        t1 = np.max(np.abs(d1) / vmax)
        same = np.sign(d0) == np.sign(d1)
        speed = np.minimum(np.abs(d0) / max(t0, 1e-9), np.abs(d1) / max(t1, 1e-9))
        stop_cap = np.sqrt(amax * np.minimum(np.abs(d0), np.abs(d1)))
        v[k] = np.where(same, np.sign(d1) * np.minimum(0.5 * speed, np.minimum(stop_cap, vmax)), 0.0)
    return v


def _blended(path, vmax, amax, jmax, limits: JointLimits) -> list[Trajectory] | None:
    """Segments passing the interior waypoints at `pass_through_velocities`; None if one has no solution."""
    through = pass_through_velocities(path, vmax, amax)
    segments = []
    for k in range(len(path) - 1):
        traj = _segment(path[k], through[k], path[k + 1], through[k + 1], vmax, amax, jmax, limits)
        if traj is None:
            return None
        segments.append(traj)
    return segments


def _segment(p0, v0, p1, v1, vmax, amax, jmax, limits: JointLimits) -> Trajectory | None:
    dof = len(p0)
    inp = InputParameter(dof)
    inp.current_position, inp.current_velocity, inp.current_acceleration = p0, v0, np.zeros(dof)
    inp.target_position, inp.target_velocity, inp.target_acceleration = p1, v1, np.zeros(dof)
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = vmax, amax, jmax
    inp.min_position, inp.max_position = limits.lower, limits.upper
    inp.synchronization = Synchronization.TimeIfNecessary
    traj = Trajectory(dof)
    result = Ruckig(dof).calculate(inp, traj)
    return traj if result in (Result.Working, Result.Finished) else None


def _sample(segments: list, end: np.ndarray, dt: float, label: str) -> TrajectoryStep:
    dof = len(end)
    durations = np.array([s.duration for s in segments])
    starts = np.concatenate([[0.0], np.cumsum(durations)])
    n = int(np.ceil(starts[-1] / dt - 1e-9)) + 1
    pos, vel, acc = np.empty((n, dof)), np.zeros((n, dof)), np.zeros((n, dof))
    for k in range(n):
        t = k * dt
        i = int(np.searchsorted(starts, t, side="right")) - 1
        if i >= len(segments):
            pos[k] = end
            continue
        p, v, a = segments[i].at_time(min(t - starts[i], durations[i]))
        pos[k], vel[k], acc[k] = p, v, a
    pos[-1], vel[-1], acc[-1] = end, 0.0, 0.0
    return TrajectoryStep(label, dt, pos, vel, acc)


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
