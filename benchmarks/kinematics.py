"""FK + collision-sphere throughput and batched IK, Warp kernels vs pytorch-kinematics on the same device.

    python benchmarks/kinematics.py [--device cpu|cuda] [--batches 1024 4096] [--ik-seeds 32] [--ik-iters 100]

Prints configurations/s for FK+spheres (all 13 links, every sphere centre) and IK solves/s (one solve = one
target with all its restarts), with success rates, side by side and as ratios, all measured in this run.
Warp figures are kernel time on preallocated device arrays (what a planner pays inside its loop); the
"api" row adds the NumPy round trip of `Robot.spheres`.
"""

import argparse
import time

import numpy as np
import pytorch_kinematics as pk
import torch
import warp as wp

from tiptop_warp.kernels import kinematics as kin
from tiptop_warp.robot import load_robot


def timed(fn, sync, repeats: int) -> float:
    """Median wall time [s] of fn() over repeats, after one warm-up call."""
    fn()
    sync()
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        sync()
        times.append(time.perf_counter() - t)
    return float(np.median(times))


def bench_fk(robot, chain, q: np.ndarray, device: str, repeats: int):
    n, S = q.shape[0], len(robot.sphere_radius)
    q_wp = wp.array(q.astype(np.float32), dtype=float, device=robot.device)
    link_pose = wp.empty((n, len(robot.link_names)), dtype=wp.transform, device=robot.device)
    centres = wp.empty((n, S), dtype=wp.vec3, device=robot.device)

    def warp_fk():
        kin.fk_links(robot.arrays, q_wp, link_pose)
        kin.sphere_centres(robot.arrays, link_pose, centres)

    t_warp = timed(warp_fk, wp.synchronize, repeats)
    t_api = timed(lambda: robot.spheres(q), wp.synchronize, max(1, repeats // 4))

    names = chain.get_joint_parameter_names()
    th = torch.zeros((n, len(names)), device=device)
    for j, name in enumerate(names):
        th[:, j] = torch.as_tensor(q[:, robot.joint_names.index(name)]) if name in robot.joint_names else 0.04
    groups = [(robot.link_names[li], torch.tensor(robot.sphere_local[robot.sphere_link_index == li],
                                                  dtype=torch.float32, device=device))
              for li in np.unique(robot.sphere_link_index)]

    def torch_fk():
        with torch.no_grad():
            poses = chain.forward_kinematics(th)
            return [poses[name].transform_points(local) for name, local in groups]

    sync = torch.cuda.synchronize if device.startswith("cuda") else (lambda: None)
    t_pk = timed(torch_fk, sync, repeats)
    ours = np.concatenate([centres.numpy()[:, robot.sphere_link_index == li] for li in np.unique(robot.sphere_link_index)], 1)
    err = float(np.abs(ours - torch.cat(torch_fk(), 1).cpu().numpy()).max())
    return t_warp, t_api, t_pk, err


def bench_ik(robot, serial, q: np.ndarray, device: str, seeds: int, iters: int):
    targets = robot.tcp_pose(q)
    robot.ik(targets[:8], seed=1, num_seeds=seeds, max_iters=iters)  # warm-up, as for pytorch-kinematics
    wp.synchronize()
    t = time.perf_counter()
    res = robot.ik(targets, seed=0, num_seeds=seeds, max_iters=iters)
    wp.synchronize()
    t_warp = time.perf_counter() - t
    lim = torch.tensor(np.stack([robot.joint_limits.lower, robot.joint_limits.upper], 1), dtype=torch.float32,
                       device=device)
    solver = pk.PseudoInverseIK(serial, max_iterations=iters, num_retries=seeds, joint_limits=lim,
                                early_stopping_any_converged=True, lr=0.2, pos_tolerance=1e-3, rot_tolerance=1e-2)
    goal = pk.Transform3d(matrix=torch.tensor(targets, dtype=torch.float32, device=device), device=device)
    sync = torch.cuda.synchronize if device.startswith("cuda") else (lambda: None)
    solver.solve(pk.Transform3d(matrix=goal.get_matrix()[:8], device=device))  # warm-up (allocations, caches)
    sync()
    t = time.perf_counter()
    sol = solver.solve(goal)
    sync()
    t_pk = time.perf_counter() - t
    return t_warp, float(res.success.mean()), t_pk, float(sol.converged_any.float().mean())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--device", default="cuda" if wp.is_cuda_available() else "cpu")
    ap.add_argument("--batches", type=int, nargs="+", default=[1024, 4096])
    ap.add_argument("--ik-seeds", type=int, default=32)
    ap.add_argument("--ik-iters", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=20)
    args = ap.parse_args()
    wp.config.log_level = wp.LOG_WARNING
    robot = load_robot("franka_panda", device=args.device)
    torch_device = "cuda" if args.device.startswith("cuda") else "cpu"
    urdf = open(robot.config.urdf_path, "rb").read()
    chain = pk.build_chain_from_urdf(urdf).to(device=torch_device)
    serial = pk.build_serial_chain_from_urdf(urdf, robot.config.tcp_link).to(device=torch_device)
    name = torch.cuda.get_device_name() if torch_device == "cuda" else "CPU"
    print(f"device: {args.device} ({name}); warp {wp.__version__}, torch {torch.__version__}; "
          f"{len(robot.link_names)} links, {len(robot.sphere_radius)} spheres")
    robot.ik(robot.tcp_pose(robot.config.q_home), num_seeds=2)  # compile the IK module before timing
    rng = np.random.default_rng(0)
    print(f"{'batch':>6} | {'FK+spheres cfg/s: warp':>22} {'api':>10} {'pk':>10} {'warp/pk':>8} {'max|d|':>8} | "
          f"{'IK solves/s: warp':>17} {'ok':>6} {'pk':>10} {'ok':>6} {'warp/pk':>8}")
    for n in args.batches:
        q = rng.uniform(robot.joint_limits.lower, robot.joint_limits.upper, (n, robot.dof))
        tw, ta, tp, err = bench_fk(robot, chain, q, torch_device, args.repeats)
        iw, ok_w, ip, ok_p = bench_ik(robot, serial, q, torch_device, args.ik_seeds, args.ik_iters)
        print(f"{n:>6} | {n / tw:>22.3g} {n / ta:>10.3g} {n / tp:>10.3g} {tp / tw:>8.1f} {err:>8.1e} | "
              f"{n / iw:>17.3g} {ok_w:>6.3f} {n / ip:>10.3g} {ok_p:>6.3f} {ip / iw:>8.1f}")
    print(f"IK: {args.ik_seeds} restarts x {args.ik_iters} iterations per target, tolerances 1 mm / 0.01 rad")


if __name__ == "__main__":
    main()
