"""Batched inverse kinematics: Levenberg-Marquardt on the TCP pose error, many restarts per target.

One thread runs one restart of one target entirely in registers: FK along the base-to-TCP chain, the
geometric Jacobian J (6 x dof; column j = [a_j x (p_tcp - o_j); a_j] for a revolute joint with world axis
a_j through o_j), and the damped step dq = J^T (J J^T + lambda I)^-1 e with e = [position error; rotation
error as a rotation vector]. A step that lowers |e| is kept and lambda shrinks; otherwise the thread
returns to its best point and lambda grows (Levenberg 1944, Marquardt 1963; Nakamura & Hanafusa 1986 for
damped least squares in IK). Joints are clamped to their limits after every step. A second kernel picks
one answer per target.
"""


import dataclasses
import functools
import typing

import numpy as np
import warp as wp

from .kinematics import JOINT_REVOLUTE, FoldedChain, KinematicArrays, joint_motion
from .poses import matrix_to_transform

STOP_ITERATIONS, STOP_CONVERGED, STOP_EARLY, STOP_STALLED = 0, 1, 2, 3  # why a restart stopped
mat66 = wp.types.matrix(shape=(6, 6), dtype=float)
vec6 = wp.types.vector(length=6, dtype=float)


@wp.func
def cholesky_solve6(A: mat66, b: vec6):
    """Solve A x = b for a symmetric positive definite 6x6 A (Cholesky, then two triangular solves)."""
    L = mat66()
    for i in range(6):
        for j in range(i + 1):
            s = A[i, j]
            for k in range(j):
                s -= L[i, k] * L[j, k]
            if i == j:
                L[i, i] = wp.sqrt(wp.max(s, 1e-12))
            else:
                L[i, j] = s / L[j, j]
    y = vec6()
    for i in range(6):
        s = b[i]
        for k in range(i):
            s -= L[i, k] * y[k]
        y[i] = s / L[i, i]
    x = vec6()
    for ii in range(6):
        i = 5 - ii
        s = y[i]
        for k in range(i + 1, 6):
            s -= L[k, i] * x[k]
        x[i] = s / L[i, i]
    return x


@wp.func
def rotation_error(target: wp.quat, current: wp.quat):
    """Rotation vector [rad] of target * current^-1 (world frame), shortest way round."""
    dq = target * wp.quat_inverse(current)
    if dq[3] < 0.0:
        dq = -dq
    v = wp.vec3(dq[0], dq[1], dq[2])
    s = wp.length(v)
    if s < 1e-9:
        return 2.0 * v
    return v * (2.0 * wp.atan2(s, dq[3]) / s)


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


@functools.cache
def ik_kernels(dof: int):
    """Compile-time specialisation on the number of actuated joints (the Jacobian is 6 x dof)."""
    vecD = wp.types.vector(length=dof, dtype=float)
    mat6D = wp.types.matrix(shape=(6, dof), dtype=float)

    @wp.func
    def chain_fk(q: vecD, base_pose: wp.transform, joint_from_previous: wp.array(dtype=wp.transform),
                 joint_axis: wp.array(dtype=wp.vec3), joint_type: wp.array(dtype=int), tip: wp.transform,
                 target: wp.transform):
        """TCP pose error (position [m], rotation vector [rad]) and geometric Jacobian at q."""
        X = base_pose
        axes = mat6D()  # rows 0-2: world axis, rows 3-5: world origin of each joint
        for j in range(dof):  # constant trip count: unrolled, constant indices
            Xj = X * joint_from_previous[j]
            a = wp.quat_rotate(wp.transform_get_rotation(Xj), joint_axis[j])
            o = wp.transform_get_translation(Xj)
            for r in range(3):
                axes[r, j] = a[r]
                axes[r + 3, j] = o[r]
            X = Xj * joint_motion(joint_type[j], joint_axis[j], q[j])
        X = X * tip
        p = wp.transform_get_translation(X)
        J = mat6D()
        for j in range(dof):
            a = wp.vec3(axes[0, j], axes[1, j], axes[2, j])
            lin = a
            ang = wp.vec3(0.0)
            if joint_type[j] == JOINT_REVOLUTE:
                lin = wp.cross(a, p - wp.vec3(axes[3, j], axes[4, j], axes[5, j]))
                ang = a
            for r in range(3):
                J[r, j] = lin[r]
                J[r + 3, j] = ang[r]
        ep = wp.transform_get_translation(target) - p
        er = rotation_error(wp.transform_get_rotation(target), wp.transform_get_rotation(X))
        return vec6(ep[0], ep[1], ep[2], er[0], er[1], er[2]), J

    @wp.kernel(enable_backward=False, module="unique")
    def lm_kernel(
        # In:
        targets: wp.array(dtype=wp.transform),        # [T] world_from_tcp
        rows: wp.array(dtype=int),                     # [M] the targets this round works on
        k0: int,                                       # first restart index of this round
        k_round: int,                                  # restarts per target in this round
        num_seeds: int,                                # K, restarts per target over all rounds
        seed: int,
        q_init: wp.array2d(dtype=float),               # [T, dof] restart 0 when use_q_init == 1
        use_q_init: int,
        base_pose: wp.transform,
        joint_from_previous: wp.array(dtype=wp.transform),  # [dof] JointChain
        joint_axis: wp.array(dtype=wp.vec3),
        joint_type: wp.array(dtype=int),
        tip: wp.transform,
        lower: vecD,                                   # [rad]
        upper: vecD,
        max_iters: int,
        pos_tol: float,                                # [m]
        rot_tol: float,                                # [rad]
        early_stop: int,                               # 1: stop every restart of a target once one converged
        stall_window: int,                             # W > 0: stop when W iterations cut the cost by < 1 - ratio
        stall_ratio: float,
        trace_on: int,                                 # 1: write the best cost of every iteration to trace
        # Out:
        solved: wp.array(dtype=wp.int32),              # [T] set to 1 when a restart of the target converged
        q_out: wp.array2d(dtype=float),                # [T * K, dof]
        pos_err: wp.array(dtype=float),                # [T * K] [m]
        rot_err: wp.array(dtype=float),                # [T * K] [rad]
        iterations: wp.array(dtype=wp.int32),          # [T * K] LM iterations run
        stop: wp.array(dtype=wp.int32),                # [T * K] STOP_* reason
        trace: wp.array2d(dtype=float),                # [T * K, max_iters] |e|^2 before each iteration
    ):
        tid = wp.tid()
        t = rows[tid // k_round]
        k = k0 + tid % k_round
        slot = t * num_seeds + k
        target = targets[t]
        q = vecD()
        if use_q_init == 1 and k == 0:
            for j in range(dof):
                q[j] = q_init[t, j]
        else:
            state = wp.rand_init(seed, slot)
            for j in range(dof):
                q[j] = lower[j] + (upper[j] - lower[j]) * wp.randf(state)
        e, J = chain_fk(q, base_pose, joint_from_previous, joint_axis, joint_type, tip, target)
        best_q, best_e, best_J = q, e, J
        best_cost = wp.dot(e, e)
        checkpoint = best_cost
        lam = float(1e-3)
        it = int(0)
        reason = int(STOP_ITERATIONS)
        while it < max_iters:
            if trace_on == 1:
                trace[slot, it] = best_cost
            ep = wp.vec3(best_e[0], best_e[1], best_e[2])
            er = wp.vec3(best_e[3], best_e[4], best_e[5])
            if wp.length(ep) < 0.1 * pos_tol and wp.length(er) < 0.1 * rot_tol:
                solved[t] = 1  # benign race: every writer writes 1
                reason = STOP_CONVERGED
                break
            if early_stop == 1 and solved[t] == 1:
                reason = STOP_EARLY
                break
            if stall_window > 0 and it > 0 and it % stall_window == 0:
                if best_cost > stall_ratio * checkpoint:
                    reason = STOP_STALLED
                    break
                checkpoint = best_cost
            A = mat66()  # J J^T + lambda I, lower triangle computed, mirrored
            for r in range(6):
                for c in range(r + 1):
                    s = float(0.0)
                    for j in range(dof):
                        s += best_J[r, j] * best_J[c, j]
                    A[r, c] = s
                    A[c, r] = s
                A[r, r] += lam
            dq = wp.transpose(best_J) * cholesky_solve6(A, best_e)
            q = wp.min(wp.max(best_q + dq, lower), upper)
            e, J = chain_fk(q, base_pose, joint_from_previous, joint_axis, joint_type, tip, target)
            cost = wp.dot(e, e)
            if cost < best_cost:
                best_q, best_e, best_J, best_cost = q, e, J, cost
                lam = wp.max(lam * 0.3, 1e-6)
            else:
                lam = wp.min(lam * 10.0, 1e3)
            it += 1
        for j in range(dof):
            q_out[slot, j] = best_q[j]
        pos_err[slot] = wp.length(wp.vec3(best_e[0], best_e[1], best_e[2]))
        rot_err[slot] = wp.length(wp.vec3(best_e[3], best_e[4], best_e[5]))
        iterations[slot] = it
        stop[slot] = reason

    @wp.kernel(enable_backward=False, module="unique")
    def select_kernel(
        # In:
        q_all: wp.array2d(dtype=float),       # [T * K, dof]
        pos_err: wp.array(dtype=float),       # [T * K]
        rot_err: wp.array(dtype=float),       # [T * K]
        q_ref: wp.array2d(dtype=float),       # [T, dof] reference for "closest", unused if use_ref == 0
        use_ref: int,
        num_seeds: int,
        pos_tol: float,
        rot_tol: float,
        # Out:
        q_best: wp.array2d(dtype=float),      # [T, dof]
        success: wp.array(dtype=wp.int32),    # [T]
        pos_best: wp.array(dtype=float),      # [T]
        rot_best: wp.array(dtype=float),      # [T]
    ):
        t = wp.tid()
        best = int(-1)
        best_ok = int(0)
        best_score = float(1e30)
        for k in range(num_seeds):
            i = t * num_seeds + k
            ok = int(0)
            if pos_err[i] <= pos_tol and rot_err[i] <= rot_tol:
                ok = 1
            score = pos_err[i] / pos_tol + rot_err[i] / rot_tol
            if ok == 1 and use_ref == 1:
                score = float(0.0)
                for j in range(dof):
                    d = q_all[i, j] - q_ref[t, j]
                    score += d * d
            if ok > best_ok or (ok == best_ok and score < best_score):
                best, best_ok, best_score = i, ok, score
        for j in range(dof):
            q_best[t, j] = q_all[best, j]
        success[t] = best_ok
        pos_best[t] = pos_err[best]
        rot_best[t] = rot_err[best]

    return vecD, lm_kernel, select_kernel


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
          trace: wp.array | None = None) -> IKSolve:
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
                          int(early_stop), stall_window, stall_ratio, int(trace is not None)],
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
