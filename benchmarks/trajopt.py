"""Batched trajectory optimization: milliseconds per Adam iteration and per query at a few (K, T) settings.

    python benchmarks/trajopt.py [--device cpu|cuda] [--settings 8x12 32x32 64x48] [--iterations 100]
                                 [--scene post|shelf] [--repeats 5] [--no-graph-compare]

Scenes: "post", a top-down Franka move 60 cm across a table, left to right of a 30 cm post that the straight
line hits (so every query optimizes); "shelf", from a top-down pose over the table into a cubby (five
walls) with a horizontal grasp. Per setting it prints the first query (kernel loading, and on CUDA
the graph captures), the median query time, the per-iteration time ((query with M iterations - query with
0 iterations) / M, both medians) and whether the answer is collision-free. Every setting runs with the
analytic gradient (kernels/trajopt_grad.py) and with wp.Tape through the forward kernels, side by side; on
CUDA both with CUDA graphs and, unless --no-graph-compare, the analytic one again with plain launches.
"""

import argparse
import time

import numpy as np
import warp as wp

from tiptop_warp.kernels import collision as col
from tiptop_warp.planning.motion.trajopt import TrajectoryOptimizer, TrajOptConfig
from tiptop_warp.robot import load_robot

TABLE = ((0.6, 0.0, -0.02), (0.4, 0.5, 0.02))  # (centre, half extents) [m]: top face at z = 0
SCENES = {
    "post": dict(boxes=[TABLE, ((0.5, 0.0, 0.15), (0.06, 0.06, 0.15))],
                 start=(0.5, -0.3, 0.15), goal=(0.5, 0.3, 0.15), goal_rotation=np.diag([1.0, -1.0, -1.0])),
    "shelf": dict(boxes=[TABLE, ((0.70, 0.0, 0.575), (0.15, 0.22, 0.025)), ((0.70, 0.0, 0.225), (0.15, 0.22, 0.025)),
                         ((0.70, -0.21, 0.4), (0.15, 0.01, 0.15)), ((0.70, 0.21, 0.4), (0.15, 0.01, 0.15)),
                         ((0.86, 0.0, 0.4), (0.01, 0.22, 0.15))],
                  start=(0.463, -0.398, 0.271), goal=(0.726, 0.007, 0.442),
                  goal_rotation=np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])),
}


def scene(robot, name: str):
    """Endpoints (IK of the scene's TCP poses) and its CollisionWorld."""
    spec = SCENES[name]
    targets = np.stack([np.eye(4), np.eye(4)])
    targets[0, :3, :3], targets[1, :3, :3] = np.diag([1.0, -1.0, -1.0]), spec["goal_rotation"]
    targets[0, :3, 3], targets[1, :3, 3] = spec["start"], spec["goal"]
    for seed in range(50):
        ik = robot.ik(targets, q_init=robot.config.q_home, seed=seed, num_seeds=64)
        if ik.success.all():
            break
    else:
        raise RuntimeError(f"scene {name}: IK failed for the endpoints")
    boxes = (np.array([[*c, 0, 0, 0, 1] for c, _ in spec["boxes"]]), np.array([h for _, h in spec["boxes"]]))
    return ik.q[0], ik.q[1], col.CollisionWorld.from_numpy(boxes=boxes, device=robot.device)


def query_times(opt, qs, qg, repeats: int) -> tuple[float, float, object]:
    """(first query [s], median of the next `repeats` [s], last result)."""
    t = time.perf_counter()
    res = opt.optimize(qs, qg, seed=0)
    wp.synchronize()
    first = time.perf_counter() - t
    times = []
    for i in range(repeats):
        t = time.perf_counter()
        res = opt.optimize(qs, qg, seed=i)
        times.append(time.perf_counter() - t)
    return first, float(np.median(times)), res


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--device", default="cuda" if wp.is_cuda_available() else "cpu")
    parser.add_argument("--settings", nargs="+", default=None, help="KxT pairs (seeds x waypoints)")
    parser.add_argument("--iterations", type=int, default=None, help="Adam iterations (default: the config's)")
    parser.add_argument("--substeps", type=int, default=None)
    parser.add_argument("--scene", choices=sorted(SCENES), default="post")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--no-graph-compare", action="store_true", help="on CUDA, skip the plain-launch runs")
    args = parser.parse_args()

    wp.config.log_level = wp.LOG_WARNING
    robot = load_robot("franka_panda", device=args.device)
    cuda = wp.get_device(args.device).is_cuda
    settings = args.settings or (["16x24", "32x24", "32x32", "64x48"] if cuda else ["4x12", "8x12", "8x16"])
    qs, qg, world = scene(robot, args.scene)
    modes = [("analytic", True), ("tape", True)] + ([("analytic", False)] if cuda and not args.no_graph_compare else [])
    line = qs + np.linspace(0, 1, 500)[:, None] * (qg - qs)
    print(f"scene {args.scene}: straight-line clearance {1e3 * robot.world_collision(line, world)[1].min():.1f} mm")
    print(f"device {wp.get_device(args.device)}  ({robot.dof} dof, {len(robot.sphere_radius)} spheres, "
          f"{len(robot.self_collision_pairs)} self pairs)")
    print(f"{'K x T':>8} {'S':>3} {'M':>4} {'gradient':>8} {'graph':>5} {'first [ms]':>11} {'query [ms]':>11} {'iter [ms]':>10} "
          f"{'rest [ms]':>10} {'ok':>3} {'clear [mm]':>10}")
    for setting in settings:
        K, T = (int(v) for v in setting.lower().split("x"))
        for gradient, graph in modes:
            over = dict(seeds=K, waypoints=T, use_graph=graph, gradient=gradient)
            if args.iterations is not None:
                over["iterations"] = args.iterations
            if args.substeps is not None:
                over["substeps"] = args.substeps
            config = TrajOptConfig.for_device(args.device, **over)
            opt = TrajectoryOptimizer(robot, config, world=world)
            first, query, res = query_times(opt, qs, qg, args.repeats)
            base = TrajectoryOptimizer(robot, TrajOptConfig.for_device(args.device, **{**over, "iterations": 0}),
                                       world=world)
            _, rest, _ = query_times(base, qs, qg, args.repeats)
            per_iter = (query - rest) / max(1, config.iterations)
            print(f"{K:>3} x {T:<3} {config.substeps:>3} {config.iterations:>4} {gradient:>8} "
                  f"{'yes' if opt.use_graph else 'no':>5} "
                  f"{first * 1e3:>11.1f} {query * 1e3:>11.2f} {per_iter * 1e3:>10.3f} {rest * 1e3:>10.2f} "
                  f"{'yes' if res.success else 'NO':>3} {res.min_clearance * 1e3:>10.1f}")


if __name__ == "__main__":
    main()
