"""Batched IK before and after the restart rounds, the stall stop and the vectorized target conversion, on the
same targets with the same seed, in one run.

    python benchmarks/ik.py [--device cpu|cuda] [--batches 1024 4096] [--seeds 32] [--iters 100]

Targets are FK of uniform random in-limit configurations (all reachable). Rows per batch:
- "old": the previous `Robot.ik`: targets converted one by one in Python, one round of all restarts, no stall
  stop (the same kernel with `rounds=(K,)`, `stall_window=0`; the old host-side restart RNG is not
  counted).
- "new": `Robot.ik` as it is now (CPU: rounds 4, 8, 16, 4; GPU: one round; both: stall stop).
- "kernel old/new": `ik.solve` alone on device-resident targets, the IK kernels' own time.
Each row gives solves/s (a solve = one target with all its restarts), the success rate, and the LM
iterations run per target (all restarts), the work a one-thread CPU pays.
"""

import argparse
import time

import numpy as np
import warp as wp

from tiptop_warp.kernels import ik, poses
from tiptop_warp.robot import load_robot

TOL = dict(pos_tol=1e-3, rot_tol=1e-2)


def timed(fn) -> tuple[float, object]:
    """Wall time [s] of one call of fn() (kernels synchronized) and its result."""
    wp.synchronize()
    t = time.perf_counter()
    out = fn()
    wp.synchronize()
    return time.perf_counter() - t, out


def old_ik(robot, T: np.ndarray, seeds: int, iters: int, seed: int) -> ik.IKSolve:
    """The previous Robot.ik path: per-target conversion loop, one round, no stall stop."""
    targets = wp.array([poses.matrix_to_transform(t) for t in T], dtype=wp.transform, device=robot.device)
    return solve(robot, targets, seeds, iters, seed, rounds=(seeds,), stall_window=0)


def solve(robot, targets: wp.array, seeds: int, iters: int, seed: int, **kw) -> ik.IKSolve:
    lim = robot.joint_limits
    return ik.solve(robot.arrays, robot._ik_chain, targets, lower=lim.lower, upper=lim.upper, q_init=None,
                    seed=seed, num_seeds=seeds, max_iters=iters, **TOL, **kw)


def work(res: ik.IKSolve) -> float:
    """LM iterations run per target, over all its restarts."""
    return float(np.where(res.iterations > 0, res.iterations, 0).sum(1).mean())


def bench_batch(robot, T: np.ndarray, args) -> None:
    """Print the four rows for targets T [n, 4, 4]."""
    n = T.shape[0]
    targets = wp.array(poses.matrix_to_pose7(T).astype(np.float32), dtype=wp.transform, device=args.device)
    rows = [("old", lambda: old_ik(robot, T, args.seeds, args.iters, args.seed), True),
            ("new", lambda: robot.ik(T, seed=args.seed, num_seeds=args.seeds, max_iters=args.iters), False),
            ("kernel old", lambda: solve(robot, targets, args.seeds, args.iters, args.seed,
                                         rounds=(args.seeds,), stall_window=0), True),
            ("kernel new", lambda: solve(robot, targets, args.seeds, args.iters, args.seed), True)]
    for label, fn, has_work in rows:
        dt, res = timed(fn)
        w = f"{work(res):>13.1f}" if has_work else f"{'':>13}"
        print(f"{n:>6} {label:>11} {n / dt:>10.4g} {res.success.mean():>7.4f} {w}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--device", default="cuda" if wp.is_cuda_available() else "cpu")
    ap.add_argument("--batches", type=int, nargs="+", default=[1024, 4096])
    ap.add_argument("--seeds", type=int, default=32)
    ap.add_argument("--iters", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    wp.config.log_level = wp.LOG_WARNING
    robot = load_robot("franka_panda", device=args.device)
    name = wp.get_device(args.device).name
    print(f"device: {args.device} ({name}); warp {wp.__version__}; {args.seeds} restarts x {args.iters} iterations, "
          f"tolerances 1 mm / 0.01 rad; targets = FK of uniform random in-limit configurations")
    rng = np.random.default_rng(args.seed)
    T_warm = robot.tcp_pose(rng.uniform(robot.joint_limits.lower, robot.joint_limits.upper, (8, robot.dof)))
    old_ik(robot, T_warm, args.seeds, args.iters, 1)  # compile and warm up both paths
    robot.ik(T_warm, seed=1, num_seeds=args.seeds, max_iters=args.iters)
    print(f"{'batch':>6} {'row':>11} {'solves/s':>10} {'ok':>7} {'iters/target':>13}")
    for n in args.batches:
        T = robot.tcp_pose(rng.uniform(robot.joint_limits.lower, robot.joint_limits.upper, (n, robot.dof)))
        bench_batch(robot, T, args)

if __name__ == "__main__":
    main()
