"""Path shortening: rounds of random shortcuts and waypoint bypasses, each round one kernel pass.

A round picks `batch` random pairs of points along the path (by arc length, on different segments) and, for
every interior waypoint, the pair of its neighbours (the bypass that drops it); all the straight edges
between them that would shorten the path are checked in one kernel pass, and the valid ones are spliced in,
largest saving first and never two that overlap; waypoints on the line through their neighbours are dropped.
Rounds stop after `patience` rounds without a gain. Folding the bypasses into every round replaces separate
redundant-waypoint passes before and after shortcutting (the last round without a gain has checked every
bypass of the final path), and the rounds' work per pass is set per device (`SmoothSettings.for_device`):
few attempts per pass on the CPU, where each checked configuration costs, and many in few passes on a GPU,
where each pass (launch, read back, synchronisation) costs. The result stays valid at the checker's
resolution and is deterministic for a seed.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.motion.problem import path_length
from tiptop_warp.planning.timing import drop_collinear


@dataclasses.dataclass(frozen=True)
class SmoothSettings:
    """How `smooth` works: `batch` random shortcut attempts per round (plus a bypass of every interior
    waypoint; one kernel pass per round), at most `rounds` rounds, stopping after `patience` rounds without a
    gain.

    On the first 40 problems of benchmarks/motion_problems (rrtc paths, run on the CPU) the CPU setting took
    18 passes and 13 ms per path for a median length of 2.140 rad (mean 2.162 rad; the former 20 rounds of 8
    with separate redundant-waypoint passes: 25 passes, 18 ms, 2.140 / 2.157 rad), and the GPU setting took
    4 passes for 2.141 rad (mean 2.154 rad; 20 rounds of 64 with the separate passes: 24 passes, 2.140 /
    2.149 rad)."""

    batch: int
    rounds: int
    patience: int

    @classmethod
    def for_device(cls, device) -> SmoothSettings:
        """Few attempts per pass on the CPU (8, 20 rounds, patience 6), many in few passes on CUDA (256, 4, 1)."""
        return cls(256, 4, 1) if str(device).startswith("cuda") else cls(8, 20, 6)


def shortcut(checker: CollisionChecker, path: np.ndarray, rng: np.random.Generator, *, rounds: int = 20,
             batch: int = 8, patience: int = 6, deadline: float | None = None) -> np.ndarray:
    """Shorten a valid joint path [M, dof] by rounds of random shortcuts and waypoint bypasses; returns the new
    path (endpoints unchanged).

    Args:
        rounds: most rounds; patience: stop after this many rounds without a gain.
        batch: random attempts per round (one kernel pass each round, with the bypasses).
        deadline: optional time.perf_counter() value at which to stop early (the path so far is returned).
    """
    path = drop_collinear(np.asarray(path, dtype=np.float64))
    idle = 0
    for _ in range(rounds):
        if len(path) <= 2 or idle >= patience or (deadline is not None and time.perf_counter() > deadline):
            break
        shorter = _round(checker, path, rng, batch)
        if shorter is None:
            idle += 1
        else:
            path, idle = drop_collinear(shorter), 0
    return path


def remove_redundant(checker: CollisionChecker, path: np.ndarray) -> np.ndarray:
    """Drop interior waypoints whose neighbours see each other (and collinear ones), until none is left."""
    return shortcut(checker, path, np.random.default_rng(0), rounds=len(path), batch=0, patience=1)


def smooth(checker: CollisionChecker, path: np.ndarray, rng: np.random.Generator, *,
           deadline: float | None = None, settings: SmoothSettings | None = None) -> np.ndarray:
    """Shortcut rounds (`SmoothSettings.for_device(checker.device)` unless given); never longer than the input."""
    s = settings if settings is not None else SmoothSettings.for_device(checker.device)
    out = shortcut(checker, path, rng, rounds=s.rounds, batch=s.batch, patience=s.patience, deadline=deadline)
    return out if path_length(out) <= path_length(path) + 1e-9 else np.asarray(path, dtype=np.float64)


@dataclasses.dataclass(frozen=True)
class _Candidates:
    """Shortcut candidates: arc-length positions u [K, 2] (u0 < u1) [rad], the segments they lie on (ia, ib),
    their points pa, pb [K, dof] and the path length each saves, gain [K] [rad]."""

    u: np.ndarray
    ia: np.ndarray
    ib: np.ndarray
    pa: np.ndarray
    pb: np.ndarray
    gain: np.ndarray


def _candidates(path: np.ndarray, rng: np.random.Generator, batch: int) -> _Candidates | None:
    """`batch` random pairs of points on different segments and the bypass of every interior waypoint, those
    that save more than 1e-6 rad; None if there is none."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] <= 1e-9:
        return None
    u = np.sort(rng.uniform(0.0, s[-1], (batch, 2)), axis=1)
    u = np.concatenate([u, np.stack([s[:-2], s[2:]], axis=1)])  # bypass of waypoint k: from k - 1 to k + 1
    ia = np.clip(np.searchsorted(s, u[:, 0], side="right") - 1, 0, len(seg) - 1)
    ib = np.clip(np.searchsorted(s, u[:, 1], side="right") - 1, 0, len(seg) - 1)
    pa, pb = _point(path, s, seg, ia, u[:, 0]), _point(path, s, seg, ib, u[:, 1])
    gain = (u[:, 1] - u[:, 0]) - np.linalg.norm(pb - pa, axis=1)
    keep = (ib > ia) & (gain > 1e-6)  # on the same segment a shortcut saves nothing
    if not keep.any():
        return None
    return _Candidates(u[keep], ia[keep], ib[keep], pa[keep], pb[keep], gain[keep])


def _round(checker: CollisionChecker, path: np.ndarray, rng: np.random.Generator, batch: int) -> np.ndarray | None:
    """One round (one kernel pass): the path with the valid candidates spliced in, or None without a gain."""
    c = _candidates(path, rng, batch)
    if c is None:
        return None
    ok = checker.edges_valid(c.pa, c.pb)
    if not ok.any():
        return None
    chosen: list[int] = []
    for k in np.flatnonzero(ok)[np.argsort(-c.gain[ok], kind="stable")]:
        if all(c.u[k, 1] <= c.u[o, 0] or c.u[k, 0] >= c.u[o, 1] for o in chosen):
            chosen.append(int(k))
    chosen.sort(key=lambda k: c.u[k, 0])
    pieces, last = [], 0  # rebuild: path[..ia] + pa + pb + path[ib+1..]
    for k in chosen:
        pieces.append(path[last:c.ia[k] + 1])
        pieces.append(np.stack([c.pa[k], c.pb[k]]))
        last = c.ib[k] + 1
    pieces.append(path[last:])
    return _dedupe(np.concatenate(pieces))


def _point(path, s, seg, i, u):
    t = (u - s[i]) / np.maximum(seg[i], 1e-12)
    return path[i] + t[:, None] * (path[i + 1] - path[i])


def _dedupe(path: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    keep = np.concatenate([[True], np.abs(np.diff(path, axis=0)).max(axis=1) > tol])
    keep[-1] = True
    out = path[keep]
    if len(out) >= 2 and np.abs(out[-1] - out[-2]).max() <= tol:
        out = np.concatenate([out[:-2], out[-1:]])
    return out
