"""The particle planner's figures (issue 11, "Benchmarks"): optimization step, the torch twin's step, batched IK,
and whole solves of the example problems, all in one run on one device.

    python benchmarks/tamp.py [--device cpu|cuda] [--quick] [--particles 256 512 1024] [--moves 1 3 5]
                              [--steps 50] [--ik-batches 1024 4096] [--ik-seeds 32] [--solve-particles 256]
                              [--problems pick_place ...] [--skip-step] [--skip-ik] [--skip-solve]

(a) ms per optimization step, `ParticleOptimizer.step` (FK, every cost, tape gradients, projected Adam; on CUDA
    the replay of its captured graph), at each particle count for blocks_5.yaml's first skeleton cut to 1, 3 and
    5 pick-places, and `TwinOptimizer.step` (the same costs in plain PyTorch autograd, float32, torch Adam) on
    the same device in the same run, with the ratio twin / kernel. The clock is read after a device synchronize;
    each figure is the median over --steps steps (after warm-up steps, which include the graph capture). The
    batch is initialized as the planner does it (IK seeding with 4 restarts, not timed).
(b) batched IK: `Robot.ik` on TCP targets FK'd from uniform random configurations within the limits, solves/s
    (targets / wall time, synchronized) and success rate at each batch.
(c) `plan_tamp` wall time of every example problem (benchmarks/tamp_problems) at --solve-particles particles:
    success, time to the first satisfying skeleton, total; the failure when there is one.

--quick is a CPU smoke run: 16 and 32 particles, 1 and 3 moves, 3 steps, IK at 64, pick_place solved with 16
particles.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import time

import numpy as np
import torch
import warp as wp

from tiptop_warp.errors import TiptopError
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.grasps import GripperModel
from tiptop_warp.planning.tamp.optimizer import ParticleOptimizer
from tiptop_warp.planning.tamp.particles import build_model, initialize
from tiptop_warp.planning.tamp.planner import plan_tamp
from tiptop_warp.planning.tamp.problem import load_problem
from tiptop_warp.planning.tamp.scene_model import build_scene
from tiptop_warp.planning.tamp.skeleton import Skeleton, plan_skeletons

try:  # the twin needs pytorch-kinematics (and its scipy / matplotlib); without them the kernel figures still run
    from tiptop_warp.planning.tamp.torch_twin import TorchTwin, TwinOptimizer
except ImportError as e:
    TorchTwin = TwinOptimizer = None
    print(f"torch twin unavailable ({e}): kernel figures only")
from tiptop_warp.robot import load_robot

PROBLEMS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tamp_problems")
SOLVE_PROBLEMS = ("pick_place", "two_trays", "stack_3", "blocked_grasp", "occupied_region", "pack_4", "blocks_5")


def device_name(device: str) -> str:
    if device.startswith("cuda"):
        return f"{wp.get_device(device).name} (Warp {wp.__version__}, torch {torch.__version__})"
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"CPU {model}, {os.cpu_count()} cores (Warp {wp.__version__}: one thread; torch {torch.__version__}, " \
           f"{torch.get_num_threads()} threads)"


def _sync(device: str):
    def sync():
        wp.synchronize_device(device)
        if device.startswith("cuda"):
            torch.cuda.synchronize()
    return sync


def median_ms(step, sync, steps: int, warmup: int) -> float:
    for _ in range(warmup):
        step()
    sync()
    times = []
    for _ in range(steps):
        t = time.perf_counter()
        step()
        sync()
        times.append(time.perf_counter() - t)
    return 1e3 * float(np.median(times))


def bench_steps(robot, particles, moves, steps: int, device: str):
    """Rows (moves, particles, kernel ms, twin ms) for blocks_5's first skeleton cut to each move count."""
    problem = load_problem(os.path.join(PROBLEMS, "blocks_5.yaml"))
    scene = build_scene(problem.scene, GripperModel.from_robot(robot))
    full = plan_skeletons(problem.scene, problem.goal)[0]
    sync, rows = _sync(device), []
    for m in moves:
        skeleton = Skeleton(moves=full.moves[:m])
        for n in particles:
            config = TampConfig(particles=n, ik_seeds=4)
            model = build_model(robot, scene, skeleton, config)
            data = initialize(robot, scene, skeleton, model, n, seed=0, config=config)
            q, place, grasp = data.q.numpy(), data.place.numpy(), data.grasp.numpy()
            kernel = median_ms(ParticleOptimizer(model, data, config).step, sync, steps, warmup=3)
            twin_ms = float("nan")
            if TorchTwin is not None:
                twin = TorchTwin(robot, model, device="cuda" if device.startswith("cuda") else "cpu",
                                 dtype=torch.float32)
                twin_opt = TwinOptimizer(twin, q, place, grasp, config)
                twin_ms = median_ms(twin_opt.step, sync, steps, warmup=2)
            rows.append((m, n, kernel, twin_ms))
            print(f"  {m:5d} {n:9d} {kernel:11.3f} {twin_ms:11.3f} {twin_ms / kernel:8.1f}x", flush=True)
    return rows


def bench_ik(robot, batches, seeds: int, device: str):
    rng = np.random.default_rng(0)
    lo, hi = robot.joint_limits.lower, robot.joint_limits.upper
    robot.ik(robot.tcp_pose(rng.uniform(lo, hi, (8, robot.dof))), seed=1, num_seeds=seeds)  # warm-up (loading)
    for b in batches:
        targets = robot.tcp_pose(rng.uniform(lo, hi, (b, robot.dof)))
        wp.synchronize_device(device)
        t = time.perf_counter()
        res = robot.ik(targets, seed=0, num_seeds=seeds)
        wp.synchronize_device(device)
        wall = time.perf_counter() - t
        print(f"  {b:6d} {seeds:6d} {b / wall:12.4g} {100 * res.success.mean():8.1f} % {1e3 * wall:10.1f}", flush=True)


def bench_solves(robot, names, particles: int, budget: float):
    for name in names:
        problem = load_problem(os.path.join(PROBLEMS, f"{name}.yaml"))
        config = TampConfig(particles=particles, time_budget=budget)
        t = time.perf_counter()
        try:
            res = plan_tamp(problem, robot, config=config, seed=0)
            wall = time.perf_counter() - t
            moves = " ".join(f"{m.obj}->{m.support}" for m in res.skeleton.moves)
            print(f"  {name:16s} {'yes':>4s} {res.first_satisfied_s:9.3f} {wall:9.3f}  {len(res.attempts)}  {moves}",
                  flush=True)
        except TiptopError as e:
            wall = time.perf_counter() - t
            print(f"  {name:16s} {'no':>4s} {'-':>9s} {wall:9.3f}  {type(e).__name__}: {str(e)[:120]}", flush=True)


@dataclasses.dataclass
class Plan:
    particles: list
    moves: list
    steps: int
    ik_batches: list
    solve_particles: int
    problems: list


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--device", default="cuda" if wp.is_cuda_available() else "cpu")
    ap.add_argument("--quick", action="store_true", help="CPU smoke run (small counts)")
    ap.add_argument("--particles", type=int, nargs="+")
    ap.add_argument("--moves", type=int, nargs="+")
    ap.add_argument("--steps", type=int)
    ap.add_argument("--ik-batches", type=int, nargs="+")
    ap.add_argument("--ik-seeds", type=int, default=32)
    ap.add_argument("--solve-particles", type=int)
    ap.add_argument("--budget", type=float, default=60.0, help="time budget [s] of each whole solve")
    ap.add_argument("--problems", nargs="+")
    for part in ("step", "ik", "solve"):
        ap.add_argument(f"--skip-{part}", action="store_true")
    a = ap.parse_args(argv)
    quick = Plan([16, 32], [1, 3], 3, [64], 16, ["pick_place"])
    full = Plan([256, 512, 1024], [1, 3, 5], 50 if a.device.startswith("cuda") else 5, [1024, 4096], 256,
                list(SOLVE_PROBLEMS))
    p = quick if a.quick else full
    p = Plan(a.particles or p.particles, a.moves or p.moves, a.steps or p.steps, a.ik_batches or p.ik_batches,
             a.solve_particles or p.solve_particles, a.problems or p.problems)
    wp.config.quiet = True
    robot = load_robot("franka_panda", device=a.device)
    print(f"device: {device_name(a.device)}")
    if not a.skip_step:
        print(f"\n(a) optimization step, blocks_5 cut to M moves, median of {p.steps} steps [ms]")
        print(f"  {'moves':>5s} {'particles':>9s} {'kernel ms':>11s} {'torch ms':>11s} {'ratio':>9s}")
        bench_steps(robot, p.particles, p.moves, p.steps, a.device)
    if not a.skip_ik:
        print(f"\n(b) batched IK (Robot.ik, {a.ik_seeds} restarts, 100 iterations, 1 mm / 0.01 rad)")
        print(f"  {'batch':>6s} {'seeds':>6s} {'solves/s':>12s} {'success':>10s} {'wall ms':>10s}")
        bench_ik(robot, p.ik_batches, a.ik_seeds, a.device)
    if not a.skip_solve:
        print(f"\n(c) plan_tamp, {p.solve_particles} particles, budget {a.budget:g} s (wall times [s])")
        print(f"  {'problem':16s} {'ok':>4s} {'first':>9s} {'total':>9s}  skeletons tried, plan")
        bench_solves(robot, p.problems, p.solve_particles, a.budget)


if __name__ == "__main__":
    main()
