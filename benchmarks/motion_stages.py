"""Where plan_motion's time goes on the CPU, stage by stage, and what one collision check costs.

Part 1: plan_motion over the first problems of each family of a problem set, with the pieces of a query timed
by CPU thread time (time.thread_time: on a shared machine it moves less with the other processes' load than
wall time): the search kernel launches, the shortcut kernel, the collision checker's passes (endpoint
clearances and the final exact check of the path), Ruckig timing, the on-polyline test, the TCP path length,
the CheckModel build, trajopt's straight-line check, Adam iterations, dense checks of its seeds, retry seeding
and rrtc guide, and the rest (Python and host work), with medians and means per query and the kernels'
evaluation counts (deterministic for a seed: they compare versions without timing noise). A stage called inside
another (the guide's search kernel) counts in the outer one only. With `--device cuda` the stages are wall
times that end with a device synchronization (a GPU's work is waited for where it is launched), and part 2 is
skipped.

Part 2: the CPU cost of one configuration of the final paths' dense samples in each check mode: validity
(stop at the margin), exact clearance below margin + 10 cm (plan_motion's final check, per configuration and
with the running minimum of a single path) and the certified radius of kernels/certify.py (the in-kernel
planners' check), the least of `--repeats` passes. Part 3: the cost of one certified edge with certify's
culling of primitives and pairs off and on, side by side.

    .venv/bin/python benchmarks/motion_stages.py /tmp/mb/problems --per-family 5 --planner rrtc
"""

from __future__ import annotations

import argparse
import collections
import functools
import json
import os
import time

import numpy as np
import warp as wp

from tiptop_warp.kernels import certify, rrt_connect
from tiptop_warp.kernels import shortcut as kshortcut
from tiptop_warp.kernels.warmup import compile_all
from tiptop_warp.planning.motion import CollisionChecker, api, bench, plan_motion, rrt_kernel
from tiptop_warp.planning.motion.trajopt import optimizer
from tiptop_warp.planning.motion.trajopt import planner as trajopt_planner
from tiptop_warp.planning.motion.trajopt.optimizer import TrajectoryOptimizer
from tiptop_warp.robot import load_robot

OPTIONS: dict = {}  # planner options (--options)
STAGES = ("check_model", "search_kernel", "shortcut_kernel", "checker_passes", "ruckig", "on_polyline",
          "tcp_length", "trajopt_line", "trajopt_iterations", "trajopt_evaluate", "trajopt_seeding", "guide")
CLOCK = {"now": time.thread_time, "sync": lambda: None}  # wall time and device synchronization on a GPU
_DEPTH = [0]  # timed calls open: only the outermost one counts


def _timed(acc: dict, owner, name: str, key: str) -> None:
    """Wrap owner.name so that its time (CLOCK) adds up in acc[key], unless another timed call encloses it."""
    fn = getattr(owner, name)

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        _DEPTH[0] += 1
        t = CLOCK["now"]()
        try:
            return fn(*args, **kwargs)
        finally:
            _DEPTH[0] -= 1
            if _DEPTH[0] == 0:
                CLOCK["sync"]()
                acc[key] += CLOCK["now"]() - t

    setattr(owner, name, wrapper)


def _problems(folder: str, per_family: int) -> list[dict]:
    families = sorted(d for d in os.listdir(folder) if os.path.isdir(os.path.join(folder, d)))
    if not families:
        return bench.find_problems(folder)[:per_family]
    return [p for f in families for p in bench.find_problems(os.path.join(folder, f))[:per_family]]


def stages(robot, problems: list[dict], planner: str) -> list:
    """Part 1: per solved problem, its (name, checker, final path, {stage: s}, stats)."""
    acc: dict = collections.defaultdict(float)
    _timed(acc, rrt_kernel, "check_model", "check_model")
    _timed(acc, rrt_connect.RecordedSearch, "__call__", "search_kernel")
    _timed(acc, kshortcut, "shortcut", "shortcut_kernel")
    _timed(acc, CollisionChecker, "_check", "checker_passes")
    _timed(acc, api, "time_parameterize", "ruckig")
    _timed(acc, api, "on_polyline", "on_polyline")
    _timed(acc, api, "tcp_length", "tcp_length")
    _timed(acc, TrajectoryOptimizer, "_straight_line_clearance", "trajopt_line")
    _timed(acc, TrajectoryOptimizer, "_iterations", "trajopt_iterations")
    _timed(acc, TrajectoryOptimizer, "_evaluate", "trajopt_evaluate")
    _timed(acc, optimizer, "retry_seed_paths", "trajopt_seeding")
    _timed(acc, trajopt_planner, "guide_path", "guide")
    bench.run_problem(robot, problems[0], planner=planner, time_budget=5.0, seed=0, margin=0.0)  # warm-up
    out = []
    for p in problems:
        world, qs, qg = bench.load_problem(robot, p)
        checker = CollisionChecker(robot, world, margin=0.0)
        acc.clear()
        t = CLOCK["now"]()
        try:
            res = plan_motion(robot, world, qs, qg, planner=planner, time_budget=5.0, seed=0, checker=checker,
                              options=OPTIONS)
        except Exception as e:  # noqa: BLE001 - a failed problem is reported and skipped
            print(f"  {p['name']}: {type(e).__name__}")
            continue
        row = {k: acc[k] for k in STAGES}
        row["total"] = CLOCK["now"]() - t
        row["rest"] = row["total"] - sum(row[k] for k in STAGES)
        out.append((p["name"], checker, res.path, robot.gripper_opening, row, res.stats))
    return out


def check_costs(robot, solved: list, repeats: int) -> dict:
    """Part 2: least CPU time per configuration [s] of each check mode over the final paths' dense samples."""
    cases = [(checker, checker.dense_samples(path), opening) for _, checker, path, opening, _, _ in solved]
    best: dict = {}
    for _ in range(repeats):
        times: dict = collections.defaultdict(float)
        for checker, q, opening in cases:
            robot.set_gripper_opening(opening)
            model = rrt_kernel.check_model(checker, rows=len(q))
            dq = wp.array(q.astype(np.float32), dtype=float, device=robot.device)
            runs = (("validity", checker._check, dict(q=q, threshold=0.0, cutoff=0.0)),
                    ("exact below 10 cm", checker._check, dict(q=q, threshold=-1e30, cutoff=0.1)),
                    ("exact below 10 cm, running minimum", checker._check,
                     dict(q=q, threshold=-1e30, cutoff=0.1, running=True)),
                    ("certified radius", certify.certified_radii, dict(model=model, q=dq)))
            for name, fn, kwargs in runs:
                t = time.thread_time()
                np.asarray(fn(**kwargs).numpy() if fn is certify.certified_radii else fn(**kwargs))
                times[name] += time.thread_time() - t
        n = sum(len(q) for _, q, _ in cases)
        for k, v in times.items():
            best[k] = min(best.get(k, np.inf), v / n)
    return best


def edge_costs(robot, solved: list, repeats: int) -> dict:
    """Part 3: least CPU time per certified edge [s] (kernels/certify.py's edges_free) with the culling of world
    primitives and self-collision pairs off and on, over each final path's edges and 20 chords between random
    pairs of its waypoints (like shortcut attempts); the answers are checked to be the same."""
    rng = np.random.default_rng(0)
    cases = []
    for _, checker, path, opening, _, _ in solved:
        i, j = rng.integers(0, len(path), (2, 20))
        ends = np.concatenate([np.stack([path[:-1], path[1:]], 1), np.stack([path[i], path[j]], 1)])
        ends = ends.reshape(-1, robot.dof)
        cases.append((checker, wp.array(ends.astype(np.float32), dtype=float, device=robot.device), opening))
    best, answers = {}, {}
    for rep in range(repeats):
        for cull in (0, 1) if rep % 2 == 0 else (1, 0):  # alternate the order: drift hits both alike
            total, out = 0.0, []
            for checker, ends, opening in cases:
                robot.set_gripper_opening(opening)
                model = rrt_kernel.check_model(checker, rows=ends.shape[0] // 2)
                model.cull = cull
                t = time.thread_time()
                out.append(certify.edges_free(model, ends).numpy().copy())
                total += time.thread_time() - t
            best[cull] = min(best.get(cull, np.inf), total / sum(e.shape[0] // 2 for _, e, _ in cases))
            answers[cull] = out
    if not all(np.array_equal(a, b) for a, b in zip(answers[0], answers[1])):
        raise AssertionError("culling changed an edge's answer")
    return {"culling off": best[0], "culling on": best[1]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--per-family", type=int, default=5)
    ap.add_argument("--planner", default="rrtc")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--options", default="{}", help="planner options as JSON, e.g. '{\"certify\": 0.1}'")
    ap.add_argument("--device", default="cpu", help="cpu (thread times, and part 2) or cuda (wall times)")
    args = ap.parse_args()
    OPTIONS.update(json.loads(args.options))
    robot = load_robot("franka_panda", device=args.device)
    compile_all(robot.device)
    cuda = wp.get_device(robot.device).is_cuda
    if cuda:
        CLOCK.update(now=time.perf_counter, sync=lambda: wp.synchronize_device(robot.device))
    solved = stages(robot, _problems(args.folder, args.per_family), args.planner)
    rows = np.array([[r[k] for k in ("total", *STAGES, "rest")] for *_, r, _ in solved]) * 1e3
    clock = "wall time" if cuda else "CPU thread time"
    print(f"{args.planner} on {robot.device}: {len(solved)} problems solved; {clock} per query [ms]")
    for k, med, mean in zip(("total", *STAGES, "rest"), np.median(rows, 0), rows.mean(0)):
        print(f"  {k:18s} median {med:7.2f}  mean {mean:7.2f}")
    for key in ("search_evaluations", "shortcut_evaluations", "configurations_checked"):
        v = [s.get(key, 0) for *_, s in solved]
        print(f"  {key:24s} median {np.median(v):7.0f}  mean {np.mean(v):7.0f}")
    if cuda:
        return
    print("CPU time per configuration of the final paths' dense samples [us]:")
    for k, v in check_costs(robot, solved, args.repeats).items():
        print(f"  {k:36s} {v * 1e6:6.2f}")
    print("CPU time per certified edge of the final paths and of chords between their waypoints [us]:")
    for k, v in edge_costs(robot, solved, args.repeats).items():
        print(f"  {k:36s} {v * 1e6:6.1f}")


if __name__ == "__main__":
    main()
