"""Where plan_motion's time goes on a GPU: wall time per query and the GPU time of every kernel, graph and copy.

For each planner, the first problems of each family of a problem set are planned three times: once for wall
time per query and its stages (plan_motion's stage_times), once under wp.timing (CUDA events around every
kernel launch, graph replay and memcpy), whose totals per query are listed largest first. Graph replays are
one entry each; pass `--options '{"use_graph": false}'` to see the kernels inside trajopt's iterations.
On the CPU only the wall times are printed. `--cprofile` adds the host functions that took longest (own time).

    python benchmarks/motion_gpu_profile.py out/mbm/problems --device cuda --per-family 3 --planners trajopt,rrtc
"""

from __future__ import annotations

import argparse
import cProfile
import io
import json
import os
import pstats
import time

import numpy as np
import warp as wp

from tiptop_warp.errors import TiptopError
from tiptop_warp.kernels.warmup import compile_all
from tiptop_warp.planning.motion import CollisionChecker, bench, plan_motion
from tiptop_warp.robot import load_robot


def _problems(folder: str, per_family: int) -> list[dict]:
    families = sorted(d for d in os.listdir(folder) if os.path.isdir(os.path.join(folder, d)))
    if not families:
        return bench.find_problems(folder)[:per_family]
    return [dict(p, name=f"{f}/{p['name']}") for f in families
            for p in bench.find_problems(os.path.join(folder, f))[:per_family]]


def _plan_all(robot, cases, planner: str, options: dict, verbose: bool) -> list[float]:
    """Wall time [ms] of each solved query (failures are printed and skipped)."""
    walls = []
    for name, world, qs, qg, checker in cases:
        t = time.perf_counter()
        try:
            res = plan_motion(robot, world, qs, qg, planner=planner, time_budget=5.0, seed=0, checker=checker,
                              options=options)
        except TiptopError as e:
            if verbose:
                print(f"  {name}: {type(e).__name__}")
            continue
        walls.append((time.perf_counter() - t) * 1e3)
        if verbose:
            stages = {k: round(v * 1e3, 2) for k, v in res.stats["stage_times"].items()}
            print(f"  {name}: {walls[-1]:.1f} ms, iterations {res.stats.get('iterations')}, stages [ms] {stages}")
    return walls


def _gpu_times(robot, cases, planner: str, options: dict) -> None:
    """Per query, the GPU time of every kernel / graph / copy name under wp.timing, largest first."""
    wp.timing_begin(cuda_filter=wp.TIMING_ALL)
    _plan_all(robot, cases, planner, options, verbose=False)
    totals: dict = {}
    for r in wp.timing_end():
        entry = totals.setdefault(r.name[:72], [0, 0.0])
        entry[0] += 1
        entry[1] += r.elapsed
    n = len(cases)
    print(f"  GPU time per query: {sum(v[1] for v in totals.values()) / n:.2f} ms")
    for name, (calls, ms) in sorted(totals.items(), key=lambda kv: -kv[1][1])[:25]:
        print(f"    {ms / n:8.3f} ms {calls / n:7.1f} calls  {name}")


def _host_profile(robot, cases, planner: str, options: dict) -> None:
    """The host functions that took the most time of the queries (cProfile: own time, then cumulative)."""
    prof = cProfile.Profile()
    prof.enable()
    _plan_all(robot, cases, planner, options, verbose=False)
    prof.disable()
    out = io.StringIO()
    stats = pstats.Stats(prof, stream=out)
    stats.sort_stats("tottime").print_stats(12)
    stats.sort_stats("cumulative").print_stats("tiptop_warp", 25)
    print("  host profile (cProfile, all queries: own time, then this project's functions by cumulative time):")
    print("\n".join("    " + line for line in out.getvalue().splitlines()[6:]))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--device", default="cuda")
    ap.add_argument("--per-family", type=int, default=3)
    ap.add_argument("--planners", default="trajopt,rrtc", help="comma-separated planner names")
    ap.add_argument("--cprofile", action="store_true", help="also print the host functions that took longest")
    ap.add_argument("--options", default="{}", help="planner options as JSON, e.g. '{\"use_graph\": false}'")
    args = ap.parse_args()
    options = json.loads(args.options)
    robot = load_robot("franka_panda", device=args.device)
    compile_all(robot.device)
    problems = _problems(args.folder, args.per_family)
    for planner in args.planners.split(","):
        for p in problems[:3]:  # warm-up: graphs captured, buffers allocated
            try:
                bench.run_problem(robot, p, planner=planner, time_budget=5.0, seed=0, margin=0.0)
            except TiptopError:
                pass
        cases = []
        for p in problems:
            world, qs, qg = bench.load_problem(robot, p)
            cases.append((p["name"], world, qs, qg, CollisionChecker(robot, world, margin=0.0)))
        print(f"{planner} on {args.device}:")
        walls = _plan_all(robot, cases, planner, options, verbose=True)
        print(f"  wall time per solved query: median {np.median(walls):.2f} ms, p95 {np.percentile(walls, 95):.2f} ms"
              f" ({len(walls)} solved)")
        if wp.get_device(args.device).is_cuda:
            _gpu_times(robot, cases, planner, options)
        if args.cprofile:
            _host_profile(robot, cases, planner, options)


if __name__ == "__main__":
    main()
