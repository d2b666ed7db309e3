"""Sampling of chained Ruckig profiles every dt, in closed form and vectorized over all samples (used by
planning/timing.py).

Every profile is a chain of constant-jerk phases (a 2-phase brake pre-trajectory, the 7 phases, then a hold at
the final acceleration), laid out as one table of phase start times and states per coordinate
(`_phase_table`); a sample finds its phase with one searchsorted and integrates
p + v tau + a tau^2 / 2 + j tau^3 / 6 from the phase start (`_evaluate`). `sample_reference` is the per-sample
`Trajectory.at_time` loop, the ground truth for the tests and benchmarks/timing.py.
"""

from __future__ import annotations

import numpy as np
from ruckig import Trajectory

from tiptop_warp.types import TrajectoryStep

ROWS_PER_PROFILE = 10  # phase-table rows of one profile: 2 brake phases, the 7 phases, the hold after them


def sample_reference(segments: list, end: np.ndarray, dt: float, label: str = "") -> TrajectoryStep:
    """Sample chained segments every dt [s] with one `at_time` call per sample: the ground truth for the
    vectorized samplers. Segment k starts when segment k - 1 ends; its local time is clamped to its duration.

    Args:
        segments: objects with `duration` [s] and `at_time(t)` -> joint position [rad], velocity [rad/s],
            acceleration [rad/s^2] (ruckig.Trajectory, LineSegment).
        end: the final joint position [rad], shape [dof]; the last sample is exactly there, at rest.
        dt: sample period [s].
        label: label of the returned TrajectoryStep.
    """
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


def sample_lines(path: np.ndarray, profiles: list, durations: np.ndarray, dt: float,
                 label: str = "") -> TrajectoryStep:
    """Sample the rest-to-rest segments path[k] -> path[k + 1] (q = path[k] + s(t) (path[k + 1] - path[k]))
    every dt [s], all samples at once; the samples `sample_reference` gives for the `LineSegment`s.

    Args:
        path: waypoints [rad], shape [M, dof].
        profiles, durations: `line_profiles(path, ...)`: a ruckig.Profile of s per segment (None: not moving)
            and the segment durations [s].
        dt: sample period [s].
        label: label of the returned TrajectoryStep.
    """
    starts = np.concatenate([[0.0], np.cumsum(durations)])
    t = _sample_times(starts[-1], dt)
    moving = np.array([k for k, p in enumerate(profiles) if p is not None], dtype=int)
    if len(moving) == 0:
        pos = np.empty((len(t), path.shape[1]))
        return _at_rest_after(starts[-1], t, path[-1], pos, np.zeros_like(pos), np.zeros_like(pos), dt, label)
    phase_start, state = _phase_table([[profiles[k]] for k in moving], starts[moving], starts[moving + 1])
    s, sd, sdd, row = (x[:, 0] for x in _evaluate(phase_start, state, t))
    seg = moving.take(row // ROWS_PER_PROFILE)
    delta = np.diff(path, axis=0).take(seg, axis=0)
    pos = np.multiply(delta, s[:, None])
    pos += path.take(seg, axis=0)
    vel, acc = np.multiply(delta, sd[:, None]), np.multiply(delta, sdd[:, None])
    return _at_rest_after(starts[-1], t, path[-1], pos, vel, acc, dt, label)


def sample_trajectories(segments: list[Trajectory], end: np.ndarray, dt: float, label: str = "") -> TrajectoryStep:
    """Sample chained one-section ruckig.Trajectory segments every dt [s], all samples at once per joint; the
    samples `sample_reference` gives for them.

    Args:
        segments: ruckig.Trajectory per segment, each with end.shape[0] DoFs.
        end: the final joint position [rad], shape [dof]; the last sample is exactly there, at rest.
        dt: sample period [s].
        label: label of the returned TrajectoryStep.
    """
    starts = np.concatenate([[0.0], np.cumsum([s.duration for s in segments])])
    t = _sample_times(starts[-1], dt)
    phase_start, state = _phase_table([s.profiles[0] for s in segments], starts[:-1], starts[1:])
    pos, vel, acc, _ = _evaluate(phase_start, state, t)
    return _at_rest_after(starts[-1], t, end, pos, vel, acc, dt, label)


def _sample_times(duration: float, dt: float) -> np.ndarray:
    """Sample times k dt [s], k = 0 .. ceil(duration / dt): the last one at or just past the duration [s]."""
    return np.arange(int(np.ceil(duration / dt - 1e-9)) + 1) * dt


def _phase_table(profiles: list[list], seg_start: np.ndarray, seg_end: np.ndarray):
    """Constant-jerk phases of chained profiles as one time-sorted table per coordinate.

    Profile profiles[k][c] moves coordinate c from seg_start[k] [s]: its brake pre-trajectory (2 phases, zero
    length without one), its 7 phases, then a hold at its final acceleration (jerk 0) until seg_end[k] [s],
    as `Trajectory.at_time` evaluates it (which also ignores the `accel` post-trajectory: the hold covers
    that time). Row starts are clipped to seg_end[k], so at equal starts the last row is the one that runs.

    Returns:
        start: row start times [s], shape [C, K], K = ROWS_PER_PROFILE * len(profiles), sorted along K.
        state: position, velocity, acceleration at the row start and the row's jerk, shape [4, C, K].
    """
    S, C, R = len(profiles), len(profiles[0]), ROWS_PER_PROFILE
    flat = [p for seg in profiles for p in seg]
    # per profile: t [7] (phase durations [s]), j [7], then p, v, a [8] (the states between the phases)
    table = np.array([p.t + p.j + p.p + p.v + p.a for p in flat]).reshape(S, C, 38).transpose(1, 0, 2)
    state = np.empty((4, C, S, R))
    for q, col in enumerate((14, 22, 30)):  # p, v, a at the 7 phase starts and at the profile end (the hold)
        state[q, :, :, 2:] = table[:, :, col:col + 8]
    state[3, :, :, 2:9], state[3, :, :, 9] = table[:, :, 7:14], 0.0
    state[:, :, :, 0:2] = state[:, :, :, 2:3]  # without a brake: two zero-length rows
    start = np.empty((C, S, R))
    start[:, :, 0:3] = seg_start[None, :, None]
    start[:, :, 3:] = np.cumsum(table[:, :, 0:7], axis=-1)
    start[:, :, 3:] += seg_start[None, :, None]
    for i, p in enumerate(flat):
        if p.brake.duration > 0.0:
            _brake_rows(p, *divmod(i, C), seg_start, start, state)
    np.minimum(start, seg_end[None, :, None], out=start)
    return start.reshape(C, S * R), state.reshape(4, C, S * R)


def _brake_rows(profile, k: int, c: int, seg_start: np.ndarray, start: np.ndarray, state: np.ndarray) -> None:
    """Fill the two brake rows of profile k of coordinate c and delay its 7 phases by the brake duration [s]."""
    brake = profile.brake
    base = seg_start[k] + brake.duration
    start[c, k, 1] = seg_start[k] + brake.t[0]
    start[c, k, 2] = base
    start[c, k, 3:] = base + np.cumsum(profile.t)
    state[:, c, k, 0:2] = np.array([brake.p, brake.v, brake.a, brake.j])


def _evaluate(start: np.ndarray, state: np.ndarray, t: np.ndarray):
    """Evaluate phase tables (`_phase_table`: start [C, K] [s], state [4, C, K]) at the sorted times t [s],
    t[0] >= start[:, 0].

    Returns:
        position, velocity, acceleration of each coordinate, shape [n, C], and the row each time falls in (the
        last one starting at or before it) plus K c for coordinate c, shape [n, C].
    """
    C, K = start.shape
    n = len(t)
    first = np.searchsorted(t, start, side="left")  # the first sample in or after each row
    first += (n + 1) * np.arange(C)[:, None]  # rows of coordinate c counted in block c of n + 1 bins
    begun = np.bincount(first.ravel(), minlength=C * (n + 1)).cumsum()  # K c + rows of c begun, up to a bin
    row = np.ascontiguousarray(begun.reshape(C, n + 1)[:, :n].T) - 1
    tau = t[:, None] - start.take(row)
    p0, v0, a0, jerk = (x.take(row) for x in state.reshape(4, C * K))
    tj = tau * jerk
    acc = a0 + tj
    vel = 0.5 * tj
    vel += a0
    vel *= tau
    vel += v0
    pos = tj
    pos /= 6.0
    a0 *= 0.5
    pos += a0
    pos *= tau
    pos += v0
    pos *= tau
    pos += p0
    return pos, vel, acc, row


def _at_rest_after(duration, t, end, pos, vel, acc, dt, label) -> TrajectoryStep:
    """The samples at or after the duration [s] (the last one at least) at rest on `end` [rad]."""
    after = min(int(np.searchsorted(t, duration, side="left")), len(t) - 1)
    pos[after:], vel[after:], acc[after:] = end, 0.0, 0.0
    return TrajectoryStep(label, dt, pos, vel, acc)
