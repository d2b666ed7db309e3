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

import numpy as np
import warp as wp

from .kinematics import JOINT_REVOLUTE, FoldedChain, KinematicArrays, joint_motion
from .poses import matrix_to_transform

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
        q_start: wp.array2d(dtype=float),              # [T * K, dof] restart configurations
        base_pose: wp.transform,
        joint_from_previous: wp.array(dtype=wp.transform),  # [dof] JointChain
        joint_axis: wp.array(dtype=wp.vec3),
        joint_type: wp.array(dtype=int),
        tip: wp.transform,
        lower: vecD,                                   # [rad]
        upper: vecD,
        num_seeds: int,
        max_iters: int,
        pos_tol: float,                                # [m]
        rot_tol: float,                                # [rad]
        early_stop: int,                               # 1: stop every restart of a target once one converged
        # Out:
        solved: wp.array(dtype=wp.int32),              # [T] set to 1 when a restart of the target converged
        q_out: wp.array2d(dtype=float),                # [T * K, dof]
        pos_err: wp.array(dtype=float),                # [T * K] [m]
        rot_err: wp.array(dtype=float),                # [T * K] [rad]
    ):
        tid = wp.tid()
        t = tid // num_seeds
        target = targets[t]
        q = vecD()
        for j in range(dof):
            q[j] = q_start[tid, j]
        e, J = chain_fk(q, base_pose, joint_from_previous, joint_axis, joint_type, tip, target)
        best_q, best_e, best_J = q, e, J
        best_cost = wp.dot(e, e)
        lam = float(1e-3)
        for _ in range(max_iters):
            ep = wp.vec3(best_e[0], best_e[1], best_e[2])
            er = wp.vec3(best_e[3], best_e[4], best_e[5])
            if wp.length(ep) < 0.1 * pos_tol and wp.length(er) < 0.1 * rot_tol:
                solved[t] = 1  # benign race: every writer writes 1
                break
            if early_stop == 1 and solved[t] == 1:
                break
            A = best_J * wp.transpose(best_J)
            for r in range(6):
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
        for j in range(dof):
            q_out[tid, j] = best_q[j]
        pos_err[tid] = wp.length(wp.vec3(best_e[0], best_e[1], best_e[2]))
        rot_err[tid] = wp.length(wp.vec3(best_e[3], best_e[4], best_e[5]))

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


def restart_configurations(lower: np.ndarray, upper: np.ndarray, n_targets: int, num_seeds: int, seed: int,
                           q_init: np.ndarray | None) -> np.ndarray:
    """Restart configurations [T * K, dof]: uniform within limits; restart 0 of each target is q_init."""
    rng = np.random.default_rng(seed)
    q0 = rng.uniform(lower, upper, size=(n_targets, num_seeds, len(lower)))
    if q_init is not None:
        q0[:, 0] = q_init
    return q0.reshape(n_targets * num_seeds, len(lower)).astype(np.float32)


def solve(arrays: KinematicArrays, chain: JointChain, targets: wp.array, *, lower, upper, q_init,
          seed: int, num_seeds: int, max_iters: int, pos_tol: float, rot_tol: float, early_stop: bool = True):
    """Run batched IK. Returns NumPy (q [T, dof], success [T] bool, pos_err [T] m, rot_err [T] rad).

    With `early_stop`, all restarts of a target stop once one of them converged (most of the work is in
    restarts that never converge); without it every restart runs to its own end, which is what choosing
    the solution closest to `q_init` needs."""
    dof, device, n = len(lower), arrays.device, targets.shape[0]
    vecD, lm_kernel, select_kernel = ik_kernels(dof)
    q_start = wp.array(restart_configurations(lower, upper, n, num_seeds, seed, q_init), dtype=float, device=device)
    q_all = wp.empty_like(q_start)
    pe, re = (wp.empty(n * num_seeds, dtype=float, device=device) for _ in range(2))
    lo, hi = vecD(*lower.astype(np.float32)), vecD(*upper.astype(np.float32))
    solved = wp.zeros(n, dtype=wp.int32, device=device)
    wp.launch(lm_kernel, dim=n * num_seeds, device=device,
              inputs=[targets, q_start, arrays.base_pose, chain.joint_from_previous, chain.joint_axis,
                      chain.joint_type, chain.tip, lo, hi, num_seeds, max_iters, pos_tol, rot_tol, int(early_stop)],
              outputs=[solved, q_all, pe, re])
    q_ref = wp.array(q_init if q_init is not None else np.zeros((1, dof)), dtype=float, device=device)
    q_best = wp.empty((n, dof), dtype=float, device=device)
    success = wp.empty(n, dtype=wp.int32, device=device)
    pb, rb = (wp.empty(n, dtype=float, device=device) for _ in range(2))
    wp.launch(select_kernel, dim=n, device=device,
              inputs=[q_all, pe, re, q_ref, int(q_init is not None), num_seeds, pos_tol, rot_tol],
              outputs=[q_best, success, pb, rb])
    return q_best.numpy(), success.numpy().astype(bool), pb.numpy(), rb.numpy()
