"""Certification of a densely sampled path whose samples are free but too sparse for the Lipschitz bound:
the segments whose bound falls below the margin are subdivided, a few batched passes."""

from __future__ import annotations

import numpy as np

from tiptop_warp.planning.motion.trajopt.seeding import ClearancesOf

REFINE_ROUNDS = 5
"""Subdivision passes of the dense check of a seed whose samples are free but too sparse to certify (3 left a
guide to a goal 8 um from the cage uncertified, cage_panda/0085 of the published set; 5 certify it)."""
REFINE_MAX_SAMPLES = 20000
"""Most samples one refinement holds: a pass that would exceed it is not run (the seed stays uncertified)."""
REFINE_MAX_PIECES = 32
"""Most pieces one segment is split into per pass."""
REFINE_SEEDS = 3
"""Seeds free at their samples (cheapest first) that get the refinement after a block in which none is
certified."""


def certified_clearance(q: np.ndarray, world: np.ndarray, own: np.ndarray,
                        lipschitz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """NumPy twin of rollout.certified_seed_min_kernel for paths of dense samples q [..., P, dof] with their world
    / self clearances [..., P] [m]: the certified clearance [...] [m] (the smallest segment bound, world
    (c_a + c_b - d) / 2 and self (c_a + c_b - 2 d) / 2 with d = |q_b - q_a| @ lipschitz, and the samples'
    own clearances) and the smallest clearance at the samples [...]."""
    d = np.abs(np.diff(q, axis=-2)) @ lipschitz
    bound = np.minimum(0.5 * (world[..., :-1] + world[..., 1:] - d), 0.5 * (own[..., :-1] + own[..., 1:] - 2.0 * d))
    at_samples = np.minimum(world, own).min(axis=-1)
    return np.minimum(at_samples, bound.min(axis=-1)), at_samples


def refine_clearance(q: np.ndarray, world: np.ndarray, own: np.ndarray, margin: float, lipschitz: np.ndarray,
                     clearances_of: ClearancesOf) -> float:
    """Certified clearance [m] of one path's dense samples q [P, dof] (with their world / self clearances [P]),
    subdividing the segments whose motion bound (`lipschitz` [dof] [m/rad]) is too coarse to certify them, up
    to REFINE_ROUNDS times."""
    L = lipschitz
    for round_ in range(REFINE_ROUNDS + 1):
        d = np.abs(np.diff(q, axis=0)) @ L
        bound = np.minimum(0.5 * (world[:-1] + world[1:] - d), 0.5 * (own[:-1] + own[1:] - 2.0 * d))
        raw = min(world.min(), own.min())
        bad = bound < margin
        if raw < margin or not bad.any() or round_ == REFINE_ROUNDS:
            return float(min(raw, bound.min()))
        slack = np.minimum(np.minimum(world[:-1], world[1:]), 0.5 * np.minimum(own[:-1], own[1:])) - margin
        pieces = np.clip(np.ceil(d / np.maximum(slack, 1e-4)), 2, REFINE_MAX_PIECES).astype(int)
        pieces[~bad] = 1
        if len(q) + int((pieces - 1).sum()) > REFINE_MAX_SAMPLES:  # a long grazing stretch: give up
            return float(min(raw, bound.min()))
        q, world, own = _subdivided(q, world, own, pieces, clearances_of)
    return float("nan")  # not reached


def _subdivided(q: np.ndarray, world: np.ndarray, own: np.ndarray, pieces: np.ndarray,
                clearances_of: ClearancesOf) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The samples q [P, dof] with segment i split into pieces[i] equal parts (pieces [P - 1] >= 1), in order
    along the path, and their world / self clearances (the old samples keep theirs; the new ones come from one
    `clearances_of` pass)."""
    extra = pieces - 1
    before = np.concatenate([[0], np.cumsum(extra)])  # new samples ahead of each old sample
    seg = np.repeat(np.arange(len(extra)), extra)
    k = np.arange(len(seg)) - np.repeat(before[:-1], extra) + 1  # 1 .. pieces - 1 within each segment
    t = (k / pieces[seg])[:, None]
    new = q[seg] + t * (q[seg + 1] - q[seg])
    new_world, new_own = clearances_of(new)
    old_at = np.arange(len(q)) + before
    new_at = old_at[seg] + k
    out = []
    for old, fresh in ((q, new), (world, new_world), (own, new_own)):
        merged = np.empty((len(q) + len(seg),) + old.shape[1:])
        merged[old_at], merged[new_at] = old, fresh
        out.append(merged)
    return tuple(out)
