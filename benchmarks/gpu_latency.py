"""Latency of one collision check inside a search kernel: one thread vs a block of lanes (kernels/lanes.py).

A tree search runs its checks one after another, so what matters on a GPU is how long one check takes in one
thread (latency), not how many checks a launch gets through (throughput). For configurations along the
published problems' straight start -> goal lines, one launch of `--pairs` x lanes threads where every pair runs
`--count` checks one after another, timed by CUDA events (the least of `--repeats`), divided by the count:

- radius: kernels/certify.py's certified radius of a configuration (every term looked for up to the cap), one
  thread (lanes 1) and `--lanes` lanes dividing the terms;
- valid: the same walk looked for only up to 0.1 mm past the threshold (a validity check: farther terms are
  pruned), one thread;
- edge: kernels/certify.py's certified edge from each configuration to the one about `--edge` [rad] farther
  along the line (radii given; RRT-Connect's steps are 0.6 rad), one thread and `--lanes` lanes.

    python3 benchmarks/gpu_latency.py out/mbm/problems --device cuda
"""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np
import warp as wp

from tiptop_warp.kernels.certify import CheckModel, certified_radii, certified_radius, edge_free
from tiptop_warp.kernels.lanes import lane_of
from tiptop_warp.planning.motion import CollisionChecker, bench
from tiptop_warp.planning.motion.rrt_kernel import check_model
from tiptop_warp.robot import load_robot


@wp.kernel(enable_backward=False)
def _radii_kernel(m: CheckModel, q: wp.array2d(dtype=float), count: int, level: float, team: Any,
                  scratch: wp.array2d(dtype=float), link_pose: wp.array2d(dtype=wp.transform),
                  out: wp.array(dtype=float)):
    p, lane = wp.tid()
    lanes = lane_of(team, lane)
    total = float(0.0)
    for k in range(count):
        for j in range(q.shape[1]):
            scratch[p, j] = q[k, j]
        total += certified_radius(m, scratch, p, link_pose, m.kappa_scale, 0, level, lanes)
    if lane == 0:
        out[p] = total


@wp.kernel(enable_backward=False)
def _edges_kernel(m: CheckModel, q: wp.array2d(dtype=float), radius: wp.array(dtype=float), count: int, stride: int,
                  team: Any,
                  scratch: wp.array2d(dtype=float), link_pose: wp.array2d(dtype=wp.transform),
                  out: wp.array(dtype=float)):
    p, lane = wp.tid()
    lanes = lane_of(team, lane)
    free = float(0.0)
    for k in range(count):
        if radius[k] > 0.0 and radius[k + stride] > 0.0:
            if edge_free(m, q, k, k + stride, radius[k], radius[k + stride], scratch, p, link_pose, lanes):
                free += 1.0
    if lane == 0:
        out[p] = free


for _team in (int, wp.vec2i):
    wp.overload(_radii_kernel, {"team": _team})
    wp.overload(_edges_kernel, {"team": _team})


def _timed(kernel, dim, block, inputs, device, repeats: int) -> float:
    """The least of `repeats` launch times [s] (CUDA events; wall time on the CPU)."""
    best = np.inf
    for _ in range(repeats + 1):  # the first launch loads the module
        with wp.ScopedTimer("", print=False, synchronize=True) as t:
            wp.launch(kernel, dim=dim, block_dim=block, inputs=inputs, device=device)
        best = min(best, t.elapsed / 1000.0)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--device", default="cuda")
    ap.add_argument("--problems", type=int, default=7, help="problems (the first of each family)")
    ap.add_argument("--count", type=int, default=64, help="checks per pair, one after another")
    ap.add_argument("--pairs", type=int, default=1)
    ap.add_argument("--lanes", type=int, default=32)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--edge", type=float, default=0.6, help="edge length [rad]")
    args = ap.parse_args()
    robot = load_robot("franka_panda", device=args.device)
    device = wp.get_device(args.device)
    first = {}
    for p in bench.find_problems(args.folder):
        first.setdefault(p["name"].split("/")[0], p)
    rows = []
    for name, p in list(first.items())[:args.problems]:
        world, qs, qg = bench.load_problem(robot, p)
        checker = CollisionChecker(robot, world)
        m = check_model(checker, rows=max(args.count + 1, args.pairs))  # scratch rows: one per thread
        t = np.linspace(0.0, 1.0, args.count + 1)[:, None]
        q = wp.array((qs + t * (qg - qs)).astype(np.float32), dtype=float, device=device)
        n = q.shape[0]
        scratch = wp.zeros((max(n, args.pairs), robot.dof), dtype=float, device=device)
        link_pose = wp.zeros((max(n, args.pairs), m.tree.parent.shape[0]), dtype=wp.transform, device=device)
        radius = certified_radii(m, q)  # the edges' end radii
        out = wp.zeros(args.pairs, dtype=float, device=device)
        stride = int(np.clip(round(args.edge / (np.linalg.norm(qg - qs) / args.count)), 1, args.count // 2))
        edges = args.count + 1 - stride
        row = {"problem": name, "valid": int((radius.numpy() > 0).sum()), "stride": stride}
        for label, team, dim, block in (("1", int(0), (args.pairs, 1), 1 if not device.is_cuda else 64),
                                        (str(args.lanes), wp.vec2i(0, args.lanes), (args.pairs, args.lanes),
                                         args.lanes)):
            if label != "1" and not device.is_cuda:
                continue
            for what, level in (("radius", m.cap), ("valid", 1.0e-4)):
                if what == "valid" and label != "1":
                    continue
                s = _timed(_radii_kernel, dim, block, [m, q, args.count, level, team, scratch, link_pose, out], device,
                           args.repeats)
                row[f"{what} x{label}"] = 1e6 * s / args.count
            s = _timed(_edges_kernel, dim, block, [m, q, radius, edges, stride, team, scratch, link_pose, out],
                       device, args.repeats)
            row[f"edge x{label}"] = 1e6 * s / edges
        rows.append(row)
    keys = [k for k in rows[0] if k not in ("problem", "valid", "stride")]
    print(f"us per check, {args.pairs} pair(s), {args.count} checks per pair ({device})")
    print(f"{'problem':28s} {'valid':>5s} " + " ".join(f"{k:>10s}" for k in keys))
    for r in rows:
        print(f"{r['problem']:28s} {r['valid']:5d} " + " ".join(f"{r[k]:10.1f}" for k in keys))
    print(f"{'median':28s} {'':5s} " + " ".join(f"{np.median([r[k] for r in rows]):10.1f}" for k in keys))


if __name__ == "__main__":
    main()
