"""Side by side, problem by problem: the host RRT-Connect ("rrtc_host") against the in-kernel one ("rrtc")
through plan_motion, and where the time per timed trajectory goes after planning.

For each problem both planners run back to back on the same warm robot (interleaved, so machine load hits
both alike); the ratio of their medians is the figure to quote. For the kernel planner's final path it then
times the pieces of plan_motion's timing stage one by one: Ruckig timing + sampling (time_parameterize), the
exact check of the path and of the timed samples (CollisionChecker.check_paths, exact=True, as plan_motion
runs them), the same checks without exact clearances, and the certified check of the path's edges
(kernels/certify.py, what rrtc's kernels use), with the configurations each checks.

    .venv/bin/python benchmarks/rrtc_kernel.py /work/main/out/mbm/problems --per-family 5
"""

from __future__ import annotations

import argparse
import collections
import time

import numpy as np
import warp as wp

from tiptop_warp.kernels import certify
from tiptop_warp.planning.motion import CollisionChecker, plan_motion
from tiptop_warp.planning.motion.bench import find_problems, load_problem
from tiptop_warp.planning.motion.rrt_kernel import check_model
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.robot import load_robot


def pick(folder: str, per_family: int) -> list[dict]:
    """The first `per_family` problems of every family (folder) of a problem set."""
    by_family = collections.defaultdict(list)
    for p in find_problems(folder):
        by_family[p["name"].rsplit("/", 1)[0]].append(p)
    return [p for fam in sorted(by_family) for p in by_family[fam][:per_family]]


def plan(robot, world, qs, qg, planner: str, budget: float):
    checker = CollisionChecker(robot, world)
    try:
        return plan_motion(robot, world, qs, qg, planner=planner, time_budget=budget, checker=checker), checker
    except Exception as e:  # noqa: BLE001 - a failure is counted, the benchmark goes on
        return type(e).__name__, checker


def timed(fn, repeat: int = 3) -> float:
    """Best of `repeat` wall times [s] of fn()."""
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def timing_stage(robot, checker, res) -> dict:
    """The pieces of plan_motion's timing stage for a result's path, timed alone [s], and their sizes."""
    path, lim = res.path, robot.joint_limits
    traj = time_parameterize(path, lim, dt=res.trajectory.dt)
    model = check_model(checker)
    ends = wp.array(np.stack([path[:-1], path[1:]], 1).reshape(-1, path.shape[1]).astype(np.float32), dtype=float)
    certify.edges_free(model, ends)
    evaluations = int(model.evaluations.numpy().sum())
    return {"ruckig": timed(lambda: time_parameterize(path, lim, dt=res.trajectory.dt)),
            "path_certified": timed(lambda: certify.edges_free(model, ends).numpy()),
            "path_certified_configurations": evaluations,
            "path_exact": timed(lambda: checker.check_paths([path], exact=True)),
            "samples_exact": timed(lambda: checker.check_paths([traj.positions], exact=True)),
            "path_valid": timed(lambda: checker.check_paths([path])),
            "samples_valid": timed(lambda: checker.check_paths([traj.positions])),
            "path_configurations": len(checker.dense_samples(path)),
            "sample_configurations": len(checker.dense_samples(traj.positions)), "samples": len(traj.positions)}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--per-family", type=int, default=5, help="problems per family")
    ap.add_argument("--time-budget", type=float, default=5.0, help="[s] per problem and planner")
    args = ap.parse_args(argv)
    robot = load_robot("franka_panda", device="cpu")
    problems = pick(args.folder, args.per_family)
    rows, failures, stages = [], collections.Counter(), collections.defaultdict(list)
    for k, p in enumerate(problems):
        try:
            world, qs, qg = load_problem(robot, p)
        except Exception:  # noqa: BLE001 - an unreadable problem is skipped
            continue
        out = {}
        for name in ("rrtc_host", "rrtc") if k % 2 else ("rrtc", "rrtc_host"):  # alternate who goes first
            out[name] = plan(robot, world, qs, qg, name, args.time_budget)
        if k == 0:
            continue  # warm-up (module loads)
        ok = {n: not isinstance(r, str) for n, (r, _) in out.items()}
        for n, (r, _) in out.items():
            if not ok[n]:
                failures[(n, r)] += 1
        if all(ok.values()):
            h, kr = out["rrtc_host"][0], out["rrtc"][0]
            rows.append((h.total_time, kr.total_time, h.path_length, kr.path_length,
                         h.stats["configurations_checked"], kr.stats["configurations_checked"]))
            for key, v in timing_stage(robot, out["rrtc"][1], kr).items():
                stages[key].append(v)
            stages["kernel_search"].append(kr.stats["search_time"])
            stages["kernel_shortcut"].append(kr.stats["shortcut_time"])
            stages["kernel_planner_stage"].append(kr.stats["stage_times"]["planner"])
            stages["kernel_timing_validation_stage"].append(kr.stats["stage_times"]["timing_validation"])
    a = np.array(rows)
    med = np.median(a, axis=0)
    print(f"{len(a)} problems solved by both (of {len(problems) - 1}); failures: {dict(failures) or 'none'}")
    print(f"time per timed trajectory, median [ms]: rrtc_host {1e3 * med[0]:.1f}, rrtc {1e3 * med[1]:.1f}: "
          f"{med[0] / med[1]:.1f}x (median of per-problem ratios {np.median(a[:, 0] / a[:, 1]):.1f}x)")
    print(f"path length, median [rad]: rrtc_host {med[2]:.3f}, rrtc {med[3]:.3f}")
    print(f"configurations checked per query, median: rrtc_host {med[4]:.0f}, rrtc {med[5]:.0f} (the checker's "
          f"only; rrtc's own kernels evaluate theirs apart)")
    print("rrtc, stage by stage, median:")
    for key, v in stages.items():
        scale, unit = (1e3, "ms") if not key.endswith(("configurations", "samples")) else (1, "")
        print(f"  {key:34s} {scale * np.median(v):10.2f} {unit}")


if __name__ == "__main__":
    main()
