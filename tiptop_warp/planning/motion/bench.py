"""`tiptop-warp motion-bench`: run plan_motion on every problem of a MoveIt-format problem set and report.

A problem set is a folder with index.yaml (benchmarks/generate_motion_problems.py) or, MotionBenchMaker style,
sceneNNNN.yaml + requestNNNN.yaml pairs anywhere below it. Per problem: success, the error if any, world setup
time (building the scene's CollisionChecker: world upload, held object, recorded launch), planning time
(endpoint checks + search + shortcut), time per timed trajectory (planning + Ruckig timing + validation of the
path and the timed samples), joint-space and TCP path length, minimum clearance, trajectory duration, and the
largest velocity, acceleration and jerk (finite differences of the samples) as fractions of the limits, and
the collision checker's kernel passes and host-device copies per query (on a GPU each pass is a launch, a
read back and a synchronisation: they predict the host overhead there).

The world is set up before the timed plan_motion call and reported as its own figure, so that the time per
timed trajectory is what a planner sees after a world update (as cuRobo reports its planning times) while
the setup cost stays visible.
"""

from __future__ import annotations

import glob
import json
import os
import re
import time

import numpy as np
import yaml

from tiptop_warp.errors import InputError, TiptopError
from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.moveit_yaml import load_motion_plan_request, load_planning_scene


def find_problems(folder: str) -> list[dict]:
    """Problems of a set: dicts with name, scene and request paths (sorted by name).

    Raises:
        InputError: `folder` is no folder, holds no problems, or its index.yaml is unreadable or malformed (the
            message names the file and the entry).
    """
    if not os.path.isdir(folder):
        raise InputError(f"{folder} is not a folder" if os.path.exists(folder) else f"no folder {folder}")
    index = os.path.join(folder, "index.yaml")
    if os.path.exists(index):
        return _indexed_problems(folder, index)
    out = []
    for scene in sorted(glob.glob(os.path.join(folder, "**", "scene*.yaml"), recursive=True)):
        m = re.fullmatch(r"scene(.*)\.yaml", os.path.basename(scene))
        request = os.path.join(os.path.dirname(scene), f"request{m.group(1)}.yaml")
        if os.path.exists(request):
            rel = os.path.relpath(os.path.dirname(scene), folder)
            out.append({"name": os.path.normpath(os.path.join(rel, m.group(1))), "scene": scene, "request": request})
    if not out:
        raise InputError(f"no problems in {folder}: expected index.yaml or sceneNNNN.yaml + requestNNNN.yaml pairs")
    return out


def _indexed_problems(folder: str, index: str) -> list[dict]:
    """The problems an index.yaml lists ({"problems": [{"name", "scene", "request"}, ...]}, paths relative to it)."""
    try:
        with open(index, encoding="utf-8") as f:
            data = yaml.safe_load(f)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
        raise InputError(f"{index}: cannot read it ({type(e).__name__})") from None
    entries = data.get("problems") if isinstance(data, dict) else None
    if not isinstance(entries, list) or not entries:
        raise InputError(f"{index}: expected a non-empty list under 'problems'")
    out = []
    for k, p in enumerate(entries):
        if not isinstance(p, dict) or not all(isinstance(p.get(key), str) and p[key] for key in
                                              ("name", "scene", "request")):
            raise InputError(f"{index}: problem {k} needs name, scene and request strings")
        out.append({"name": p["name"], "scene": os.path.join(folder, p["scene"]),
                    "request": os.path.join(folder, p["request"])})
    return out


def load_problem(robot, problem: dict):
    """(world, q_start, q_goal) of a problem of `find_problems`; sets the robot's gripper opening to the request's
    start state (its default where the request names no finger joint)."""
    world = load_planning_scene(problem["scene"])
    request = load_motion_plan_request(problem["request"], robot)
    opening = request.gripper_opening
    robot.set_gripper_opening(robot.config.gripper_default_opening if opening is None else opening)
    return world, request.q_start, request.q_goal


def trajectory_limits(robot, traj) -> dict:
    """Largest |velocity|, |acceleration|, |jerk| of a TrajectoryStep from finite differences of its samples,
    absolute [rad/s, rad/s^2, rad/s^3] and as fractions of the robot's limits."""
    lim, dt, p = robot.joint_limits, traj.dt, traj.positions
    if len(p) < 4:
        return {"max_velocity_ratio": 0.0, "max_acceleration_ratio": 0.0, "max_jerk_ratio": 0.0, "max_jerk": 0.0}
    v = np.diff(p, axis=0) / dt
    a = np.diff(v, axis=0) / dt
    j = np.diff(traj.accelerations, axis=0) / dt  # from the sampled accelerations: finite differences of
    # positions amplify float noise by 1/dt^3
    return {"max_velocity_ratio": float((np.abs(v) / lim.velocity).max()),
            "max_acceleration_ratio": float((np.abs(a) / lim.acceleration).max()),
            "max_jerk_ratio": float((np.abs(j) / lim.jerk).max()),
            "max_jerk": float(np.abs(j).max())}


STAGE_KEYS = ("stage_endpoints_time", "stage_planner_time", "stage_shortcut_time", "stage_timing_validation_time")
"""Per-problem record keys of plan_motion's stage times (MotionResult.stats["stage_times"]) [s]."""


def run_problem(robot, problem: dict, *, planner: str, time_budget: float, seed: int, margin: float,
                options: dict | None = None, validate: str = "certified") -> dict:
    """Load one problem, set its world up (timed alone), plan and time it; the record of `summarize`."""
    from tiptop_warp.planning.motion import plan_motion

    rec = {"name": problem["name"], "success": False}
    t0 = time.perf_counter()
    try:
        world, qs, qg = load_problem(robot, problem)
        t1 = time.perf_counter()
        checker = CollisionChecker(robot, world, margin=margin)
        rec["world_setup_time"] = time.perf_counter() - t1
        res = plan_motion(robot, world, qs, qg, planner=planner, time_budget=time_budget, seed=seed,
                          checker=checker, options=options, validate=validate)
    except TiptopError as e:
        rec.update(error=type(e).__name__, message=str(e)[:500], wall_time=time.perf_counter() - t0)
        return rec
    except Exception as e:  # a bug, not bad input: recorded, and the benchmark goes on with the next problem
        rec.update(error=f"internal {type(e).__name__}", message=str(e)[:500], wall_time=time.perf_counter() - t0)
        return rec
    tr = res.trajectory
    rec.update(success=True, planner=res.planner, planning_time=res.planning_time, timing_time=res.timing_time,
               total_time=res.total_time, path_length=res.path_length, tcp_path_length=res.tcp_path_length,
               min_clearance=res.min_clearance, duration=tr.duration, waypoints=len(res.path),
               start_error=float(np.abs(tr.positions[0] - qs).max()),
               goal_error=float(np.abs(tr.positions[-1] - qg).max()),
               repairs=[r.which for r in res.repairs], wall_time=time.perf_counter() - t0,
               checker_launches=res.stats["launches"], checker_transfers=res.stats["transfers"],
               planner_stats={k: v for k, v in res.stats.items() if isinstance(v, (bool, int, float))},
               **{f"stage_{k}_time": v for k, v in res.stats["stage_times"].items()},
               **trajectory_limits(robot, tr))
    return rec


INVALID_ENDPOINT_ERRORS = ("StartInCollisionError", "GoalInCollisionError", "JointLimitError")
"""Failures that say the problem itself is invalid under the robot model (an endpoint in collision or outside
the joint limits), not that the planner failed: the success rate over valid problems leaves them out."""


def summarize(records: list[dict]) -> dict:
    ok = [r for r in records if r["success"]]

    def stats(key):
        x = np.array([r[key] for r in ok], dtype=float)
        if not len(x):
            return None
        return {"median": float(np.median(x)), "p95": float(np.percentile(x, 95)), "max": float(x.max()),
                "mean": float(x.mean()), "min": float(x.min())}

    failures: dict[str, int] = {}
    for r in records:
        if not r["success"]:
            failures[r["error"]] = failures.get(r["error"], 0) + 1
    invalid = sum(1 for r in records if not r["success"] and r.get("error") in INVALID_ENDPOINT_ERRORS)
    valid = len(records) - invalid
    return {"problems": len(records), "solved": len(ok), "success_rate": len(ok) / max(1, len(records)),
            "invalid_endpoints": invalid, "success_rate_valid": len(ok) / max(1, valid), "failures": failures,
            **{k: stats(k) for k in ("world_setup_time", "planning_time", "timing_time", "total_time",
                                     "path_length", "tcp_path_length", "min_clearance", "duration", "max_jerk",
                                     "max_jerk_ratio", "max_acceleration_ratio", "max_velocity_ratio",
                                     "checker_launches", "checker_transfers", *STAGE_KEYS)}}


def run_bench(folder: str, *, planner: str = "auto", device: str = "cpu", limit: int | None = None,
              time_budget: float = 5.0, seed: int = 0, margin: float = 0.0, options: dict | None = None,
              validate: str = "certified", progress=None) -> dict:
    """Run every problem (the first `limit`) with planner `options` and plan_motion's `validate` mode
    (MotionOptions.validate: "certified" trusts the kernel rrtc's certified paths, "dense" checks every path).

    Every argument is checked before anything loads (InputError: a limit < 1, a negative margin or seed, a
    budget that is not > 0, a planner option unknown to the planner or of the wrong type or range).

    Returns:
        {"settings", "total" (`summarize`), "families" (`by_family`), "problems" (one record per problem)}.
    """
    from tiptop_warp.kernels.warmup import compile_all
    from tiptop_warp.planning.motion.options import MotionOptions, check_int, check_planner_options
    from tiptop_warp.robot import load_robot

    if limit is not None:
        check_int("limit", limit, least=1)
    request = MotionOptions(planner=planner, time_budget=time_budget, seed=seed, margin=margin, options=options,
                            validate=validate)
    options = request.planner_options
    check_planner_options(planner, options, device)  # an unknown planner or option fails now, not per problem
    problems = find_problems(folder)[:limit]
    robot = load_robot("franka_panda", device=device)
    compile_all(robot.device)
    if problems:  # warm-up: load every module the planner uses before anything is timed
        run_problem(robot, problems[0], planner=planner, time_budget=time_budget, seed=seed, margin=margin,
                    options=options, validate=validate)
    records = []
    for k, p in enumerate(problems):
        rec = run_problem(robot, p, planner=planner, time_budget=time_budget, seed=seed, margin=margin,
                          options=options, validate=validate)
        records.append(rec)
        if progress:
            progress(k, len(problems), rec)
    settings = {"folder": folder, "planner": planner, "device": robot.device, "time_budget": time_budget,
                "seed": seed, "margin": margin, "options": options, "validate": validate}
    return {"settings": settings, "total": summarize(records), "families": by_family(records), "problems": records}


def all_solved(total: dict) -> bool:
    """Whether a run succeeded as a whole (`summarize`'s dict): at least one problem solved and every problem with
    valid endpoints solved (an endpoint in collision or outside the joint limits is the problem's fault)."""
    return total["solved"] > 0 and total["solved"] == total["problems"] - total["invalid_endpoints"]


def by_family(records: list[dict]) -> dict:
    """Per problem family (the name before its last "/", e.g. "shelf"): problems, solved, and the median and
    p95 time per timed trajectory [s] of the solved ones."""
    families: dict[str, list[dict]] = {}
    for r in records:
        families.setdefault(r["name"].rsplit("/", 1)[0] if "/" in r["name"] else "", []).append(r)
    out = {}
    for name, recs in sorted(families.items()):
        t = np.array([r["total_time"] for r in recs if r["success"]], dtype=float)
        invalid = sum(1 for r in recs if not r["success"] and r.get("error") in INVALID_ENDPOINT_ERRORS)
        out[name] = {"problems": len(recs), "solved": int(len(t)), "invalid_endpoints": invalid,
                     "median_total_time": float(np.median(t)) if len(t) else None,
                     "p95_total_time": float(np.percentile(t, 95)) if len(t) else None}
    return out


def format_report(result: dict) -> str:
    t, s = result["total"], result["settings"]
    lines = [f"motion-bench: {t['solved']}/{t['problems']} solved ({100 * t['success_rate']:.1f} %), planner "
             f"{s['planner']} on {s['device']}, budget {s['time_budget']:g} s, seed {s['seed']}"
             + "".join(f", {k}={v}" for k, v in sorted(s.get("options", {}).items()))
             + (f", validate={s['validate']}" if s.get("validate", "certified") != "certified" else "")]
    if t.get("invalid_endpoints"):
        valid = t["problems"] - t["invalid_endpoints"]
        lines.append(f"  of the {valid} problems with valid endpoints: {t['solved']}/{valid} solved "
                     f"({100 * t['success_rate_valid']:.1f} %); {t['invalid_endpoints']} have an endpoint in "
                     f"collision or outside the joint limits")
    if t["failures"]:
        lines.append("  failures: " + ", ".join(f"{k} x{v}" for k, v in sorted(t["failures"].items())))
    rows = [("world setup [ms]", "world_setup_time", 1e3), ("planning time [ms]", "planning_time", 1e3),
            ("time per timed trajectory [ms]", "total_time", 1e3),
            ("  of which Ruckig + validation [ms]", "timing_time", 1e3),
            *((f"  stage: {k[6:-5]} [ms]", k, 1e3) for k in STAGE_KEYS[:3]),  # the 4th is the row above
            ("path length, joints [rad]", "path_length", 1),
            ("path length, TCP [m]", "tcp_path_length", 1), ("min clearance [mm]", "min_clearance", 1e3),
            ("trajectory duration [s]", "duration", 1), ("max jerk [rad/s^3]", "max_jerk", 1),
            ("max jerk / limit", "max_jerk_ratio", 1), ("max acceleration / limit", "max_acceleration_ratio", 1),
            ("max velocity / limit", "max_velocity_ratio", 1),
            ("collision-checker passes per query", "checker_launches", 1),
            ("host-device copies per query", "checker_transfers", 1)]
    lines.append(f"  {'':36s} {'median':>10s} {'p95':>10s} {'max':>10s} {'min':>10s}")
    for label, key, scale in rows:
        v = t.get(key)
        if v:
            lines.append(f"  {label:36s} {v['median'] * scale:10.3f} {v['p95'] * scale:10.3f} {v['max'] * scale:10.3f} "
                         f"{v['min'] * scale:10.3f}")
    families = result.get("families") or {}
    if len(families) > 1:
        lines.append("  per family: " + "; ".join(
            f"{name or '(top)'} {f['solved']}/{f['problems']}"
            + (f", median {f['median_total_time'] * 1e3:.1f} ms" if f["solved"] else "")
            for name, f in families.items()))
    return "\n".join(lines)


def write_json(result: dict, path: str) -> None:
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        json.dump(result, f, indent=1)
