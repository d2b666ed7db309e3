"""Batched inverse kinematics on the host side: the joint chain the kernels walk, restart rounds, `solve`.

The Levenberg-Marquardt kernels are in `ik_lm`. Restarts run in rounds (a few per target first, the next
ones only for targets still unsolved) and stop when they stall: profiled over 2048 reachable targets x 32
restarts, two thirds of the restarts never converge and ran all their iterations, 92 % of the work.
"""

import dataclasses
import typing

import numpy as np
import warp as wp

from .ik_lm import STOP_CONVERGED, STOP_EARLY, STOP_ITERATIONS, STOP_STALLED, ik_kernels
from .kinematics import FoldedChain, KinematicArrays
from .poses import matrix_to_transform

__all__ = ["STOP_CONVERGED", "STOP_EARLY", "STOP_ITERATIONS", "STOP_STALLED", "NOT_RUN", "IKSolve", "JointChain",
           "ik_kernels", "joint_chain", "restart_rounds", "solve"]


@dataclasses.dataclass(frozen=True)
class JointChain:
    """The base-to-TCP chain reduced to its actuated joints, in q order (`joint_chain` builds it).

    FK along it is X = base; X = X * joint_from_previous[j] * motion(joint_type[j], joint_axis[j], q[j]) for
    j = 0..dof-1; X = X * tip. Every fixed transform (and every joint held at a fixed value) between two
    actuated joints is folded into `joint_from_previous`, so the kernel's joint loop has a compile-time trip
    count and indexes its 6 x dof Jacobian with constants (registers, not local memory, on a GPU).

    Attributes:
        joint_from_previous: joint j's frame in the child frame of joint j - 1 (the base frame for j = 0),
            shape [dof].
        joint_axis: unit axis of joint j in its joint frame, shape [dof].
        joint_type: JOINT_REVOLUTE or JOINT_PRISMATIC, shape [dof].
        tip: TCP frame in the child frame of the last actuated joint.
    """

    joint_from_previous: wp.array
    joint_axis: wp.array
    joint_type: wp.array
    tip: wp.transform


def joint_chain(folded: FoldedChain, dof: int, device) -> JointChain:
    """The IK kernel's `JointChain` on `device` from the base-to-TCP chain folded onto its actuated joints
    (`kinematics.fold_chain`).

    Raises:
        ValueError: the chain's actuated joints are not q columns 0..dof-1 in this order.
    """
    if folded.q_column.tolist() != list(range(dof)):
        raise ValueError(f"the IK chain must actuate q columns 0..{dof - 1} in order, got {folded.q_column.tolist()}")
    return JointChain(wp.array([matrix_to_transform(T) for T in folded.joint_from_previous], dtype=wp.transform,
                               device=device),
                      wp.array(folded.joint_axis.astype(np.float32), dtype=wp.vec3, device=device),
                      wp.array(folded.joint_type, dtype=int, device=device), matrix_to_transform(folded.tip))


NOT_RUN = -1  # `IKSolve.iterations` of a restart that no round ran (its target was solved before)


class IKSolve(typing.NamedTuple):
    """What `solve` returns (NumPy); unpacks as (q, success, pos_err, rot_err, iterations, stop).

    Attributes:
        q: chosen configuration per target [rad], shape [T, dof].
        success: whether it meets both tolerances, shape [T].
        pos_err: its TCP position error [m], shape [T]; rot_err: its rotation error [rad], shape [T].
        iterations: LM iterations each restart ran, NOT_RUN if no round ran it, shape [T, K].
        stop: why each restart stopped (STOP_*), shape [T, K], meaningless where iterations is NOT_RUN.
    """

    q: np.ndarray
    success: np.ndarray
    pos_err: np.ndarray
    rot_err: np.ndarray
    iterations: np.ndarray
    stop: np.ndarray


def restart_rounds(num_seeds: int, first: int = 4) -> tuple[int, ...]:
    """Restarts per round: `first`, then doubling, the last one cut to make `num_seeds` in all."""
    rounds, k = [], min(first, num_seeds)
    while sum(rounds) < num_seeds:
        rounds.append(min(k, num_seeds - sum(rounds)))
        k *= 2
    return tuple(rounds)


def solve(arrays: KinematicArrays, chain: JointChain, targets: wp.array, *, lower, upper, q_init,
          seed: int, num_seeds: int, max_iters: int, pos_tol: float, rot_tol: float, early_stop: bool = True,
          rounds: tuple[int, ...] | None = None, stall_window: int = 5, stall_ratio: float = 0.9,
          damping: float = 1e-3, trace: wp.array | None = None) -> IKSolve:
    """Run batched IK on `targets` [T] (world_from_tcp) with `num_seeds` restarts each.

    Restart k of target t starts at q_init[t] when k == 0 and q_init is given, else at a configuration
    uniform within [lower, upper] drawn from Warp's PCG stream (seed, t * num_seeds + k): the same restart
    whatever round runs it. With `early_stop`, the restarts run in `rounds`: each round runs the next restarts
    of only the targets no earlier round solved, and a target's restarts stop once one of them converged.
    By default a CPU (one thread, restarts in order: total work is its time) uses `restart_rounds`, and the
    answers are the same as with one round; a GPU runs all restarts in one round (they run side by side,
    a target's 32 in one warp, and every extra round adds its own slowest restart to the latency).
    Without it (choosing the solution closest to `q_init` needs every restart), one round runs them all to
    their own end. A restart also stops when `stall_window` iterations lowered its
    squared error |e|^2 [m^2 + rad^2] by less than a factor `stall_ratio` (0 disables this).

    Args:
        lower, upper: joint limits [rad], shape [dof]. q_init: restart 0 per target, shape [T, dof], or None.
        damping: initial LM damping lambda. 0.1 converges in 14 instead of 17 iterations (mean) and saves 15 %
            of the iterations, but solved fewer targets (4081 instead of 4090 of 4096): 1e-3 it stays.
        trace: optional [T * K, max_iters] float array, given |e|^2 before each iteration (profiling).

    Raises:
        ValueError: `rounds` does not add up to `num_seeds` or has a round below 1.
    """
    dof, device, n = len(lower), arrays.device, targets.shape[0]
    vecD, lm_kernel, select_kernel = ik_kernels(dof)
    if not early_stop or (rounds is None and wp.get_device(device).is_cuda):
        rounds = (num_seeds,)  # a GPU runs a target's restarts side by side: one round has the shortest tail
    rounds = tuple(rounds or restart_rounds(num_seeds))
    if sum(rounds) != num_seeds or min(rounds) < 1:
        raise ValueError(f"restart rounds {rounds} must be >= 1 each and add up to num_seeds = {num_seeds}")
    lo, hi = vecD(*lower.astype(np.float32)), vecD(*upper.astype(np.float32))
    q_init_wp = wp.array(q_init if q_init is not None else np.zeros((1, dof)), dtype=float, device=device)
    q_all = wp.zeros((n * num_seeds, dof), dtype=float, device=device)
    pe, re = (wp.full(n * num_seeds, 1e30, dtype=float, device=device) for _ in range(2))
    iterations = wp.full(n * num_seeds, NOT_RUN, dtype=wp.int32, device=device)
    stop = wp.zeros(n * num_seeds, dtype=wp.int32, device=device)
    trace_out = trace if trace is not None else wp.empty((1, 1), dtype=float, device=device)
    solved = wp.zeros(n, dtype=wp.int32, device=device)
    rows, k0 = np.arange(n, dtype=np.int32), 0
    seed32 = int(np.uint32(seed).view(np.int32))
    for k_round in rounds:
        if k0 > 0:
            rows = rows[solved.numpy()[rows] == 0]
            if rows.size == 0:
                break
        wp.launch(lm_kernel, dim=rows.size * k_round, device=device,
                  inputs=[targets, wp.array(rows, dtype=int, device=device), k0, k_round, num_seeds, seed32,
                          q_init_wp, int(q_init is not None), arrays.base_pose, chain.joint_from_previous,
                          chain.joint_axis, chain.joint_type, chain.tip, lo, hi, max_iters, pos_tol, rot_tol,
                          int(early_stop), stall_window, stall_ratio, damping, int(trace is not None)],
                  outputs=[solved, q_all, pe, re, iterations, stop, trace_out])
        k0 += k_round
    q_best = wp.empty((n, dof), dtype=float, device=device)
    success = wp.empty(n, dtype=wp.int32, device=device)
    pb, rb = (wp.empty(n, dtype=float, device=device) for _ in range(2))
    wp.launch(select_kernel, dim=n, device=device,
              inputs=[q_all, pe, re, q_init_wp, int(q_init is not None), num_seeds, pos_tol, rot_tol],
              outputs=[q_best, success, pb, rb])
    return IKSolve(q_best.numpy(), success.numpy().astype(bool), pb.numpy(), rb.numpy(),
                   iterations.numpy().reshape(n, num_seeds), stop.numpy().reshape(n, num_seeds))
