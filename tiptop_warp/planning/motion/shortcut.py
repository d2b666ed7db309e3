"""Path shortening: random shortcuts checked in batches, then removal of redundant waypoints.

Shortcutting picks `batch` random pairs of points along the path (by arc length, on different segments),
checks all the straight edges between them in one kernel pass, and splices in the valid ones, largest saving
first and never two that overlap. Redundant-waypoint removal checks, for every interior waypoint, the edge
between its neighbours (one pass) and drops a non-adjacent set of waypoints whose bypass is valid, until none
is left. Both keep the path valid at the checker's resolution and are deterministic for a seed.
"""

from __future__ import annotations

import time

import numpy as np

from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.motion.problem import default_batch, path_length
from tiptop_warp.planning.timing import drop_collinear


def shortcut(checker: CollisionChecker, path: np.ndarray, rng: np.random.Generator, *, rounds: int = 20,
             batch: int = 8, patience: int = 6, deadline: float | None = None) -> np.ndarray:
    """Shorten a valid joint path [M, dof] by random shortcuts; returns the new path (endpoints unchanged).

    Args:
        rounds: most batches of shortcut attempts; patience: stop after this many rounds without a gain.
        batch: attempts per round (one kernel pass each round).
        deadline: optional time.perf_counter() value at which to stop early (the path so far is returned).
    """
    path = np.asarray(path, dtype=np.float64)
    idle = 0
    for _ in range(rounds):
        if len(path) <= 2 or idle >= patience or (deadline is not None and time.perf_counter() > deadline):
            break
        seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
        s = np.concatenate([[0.0], np.cumsum(seg)])
        total = s[-1]
        if total <= 1e-9:
            break
        u = np.sort(rng.uniform(0.0, total, (batch, 2)), axis=1)
        ia = np.clip(np.searchsorted(s, u[:, 0], side="right") - 1, 0, len(seg) - 1)
        ib = np.clip(np.searchsorted(s, u[:, 1], side="right") - 1, 0, len(seg) - 1)
        keep = ib > ia  # on the same segment a shortcut saves nothing
        if not keep.any():
            idle += 1
            continue
        u, ia, ib = u[keep], ia[keep], ib[keep]
        pa = _point(path, s, seg, ia, u[:, 0])
        pb = _point(path, s, seg, ib, u[:, 1])
        gain = (u[:, 1] - u[:, 0]) - np.linalg.norm(pb - pa, axis=1)
        ok = checker.edges_valid(pa, pb) & (gain > 1e-6)
        if not ok.any():
            idle += 1
            continue
        idle = 0
        chosen: list[int] = []
        for c in np.flatnonzero(ok)[np.argsort(-gain[ok], kind="stable")]:
            if all(u[c, 1] <= u[o, 0] or u[c, 0] >= u[o, 1] for o in chosen):
                chosen.append(int(c))
        chosen.sort(key=lambda c: u[c, 0])
        pieces, last = [], 0  # rebuild: path[..ia] + pa + pb + path[ib+1..]
        for c in chosen:
            pieces.append(path[last:ia[c] + 1])
            pieces.append(np.stack([pa[c], pb[c]]))
            last = ib[c] + 1
        pieces.append(path[last:])
        path = _dedupe(np.concatenate(pieces))
    return path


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


def remove_redundant(checker: CollisionChecker, path: np.ndarray) -> np.ndarray:
    """Drop interior waypoints whose neighbours see each other (and collinear ones), until none is left."""
    path = drop_collinear(np.asarray(path, dtype=np.float64))
    while len(path) > 2:
        ok = checker.edges_valid(path[:-2], path[2:])  # ok[k]: waypoint k + 1 can go
        if not ok.any():
            break
        drop = np.zeros(len(path), bool)
        for k in np.flatnonzero(ok):
            if not drop[k] and not drop[k + 2]:  # never drop two neighbours in one pass
                drop[k + 1] = True
        path = path[~drop]
    return path


def smooth(checker: CollisionChecker, path: np.ndarray, rng: np.random.Generator, *,
           deadline: float | None = None, batch: int | None = None, rounds: int = 20) -> np.ndarray:
    """Redundant-waypoint removal, shortcutting, and removal again; never longer than the input.

    `batch` defaults to 8 shortcut attempts per kernel pass on the CPU and 64 on a GPU (20 rounds on the CPU
    took the median path length on the benchmark set within 0.2 % of 40 rounds, in 70 % of the time)."""
    if batch is None:
        batch = default_batch(checker.device, 8, 64)
    before = path_length(path)
    out = remove_redundant(checker, path)
    out = shortcut(checker, out, rng, deadline=deadline, batch=batch, rounds=rounds)
    out = remove_redundant(checker, out)
    return out if path_length(out) <= before + 1e-9 else np.asarray(path, dtype=np.float64)
