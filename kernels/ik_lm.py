"""Batched inverse kinematics kernels: Levenberg-Marquardt on the TCP pose error, one thread per restart.

One thread runs one restart of one target entirely in registers: FK along the base-to-TCP chain, the
geometric Jacobian J (6 x dof; column j = [a_j x (p_tcp - o_j); a_j] for a revolute joint with world axis
a_j through o_j), and the damped step dq = J^T (J J^T + lambda I)^-1 e with e = [position error; rotation
error as a rotation vector]. A step that lowers |e| is kept and lambda shrinks; otherwise the thread
returns to its best point and lambda grows (Levenberg 1944, Marquardt 1963; Nakamura & Hanafusa 1986 for
damped least squares in IK). Joints are clamped to their limits after every step. A restart stops when it
converged, when another restart of its target did (early stop), or when it stalls (the squared error fell
by less than a given factor over a window of iterations). A second kernel picks one answer per target.
`ik.solve` runs them.
"""

import functools

import warp as wp

from .kinematics import JOINT_REVOLUTE, joint_motion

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
        damping: float,                                # initial LM damping lambda [m^2 + rad^2]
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
        lam = damping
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
