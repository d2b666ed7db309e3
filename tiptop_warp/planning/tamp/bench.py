"""tamp-bench: plan every problem file of a folder and report, per problem, success, the time to the first
satisfying particle, the total time, the skeletons tried and the failure reason (JSON-ready dicts)."""

from __future__ import annotations

import glob
import os
import time

import numpy as np

from tiptop_warp.errors import InputError, TiptopError
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.planner import TampResult, plan_tamp
from tiptop_warp.planning.tamp.problem import TampProblem, load_problem


def problem_files(folder: str) -> list[str]:
    """The *.yaml / *.yml files of `folder`, sorted; InputError when there are none."""
    if not os.path.isdir(folder):
        raise InputError(f"{folder!r} is not a folder of problem files")
    files = sorted(glob.glob(os.path.join(folder, "*.yaml")) + glob.glob(os.path.join(folder, "*.yml")))
    if not files:
        raise InputError(f"{folder!r} holds no problem files (*.yaml)")
    return files


def result_record(problem: TampProblem, res: TampResult | None, error: TiptopError | None, wall: float) -> dict:
    """One problem's line of the report."""
    rec = {"problem": problem.name or os.path.basename(problem.source), "success": res is not None,
           "total_s": round(wall, 4), "failure": "" if error is None else f"{type(error).__name__}: {error}"}
    if res is not None:
        rec.update(first_satisfied_s=round(res.first_satisfied_s, 4), skeletons_tried=len(res.attempts),
                   moves=[f"{m.obj}->{m.support}" for m in res.skeleton.moves], plan_duration_s=res.plan.duration,
                   attempts=[a.summary() for a in res.attempts])
    return rec


def execute_in_sim(problem: TampProblem, res: TampResult, robot) -> dict:
    """Execute the plan in Newton (pipeline.run_episode with the plan given) and check every goal atom in the
    simulated final state."""
    from tiptop_warp.pipeline import run_episode

    ep = run_episode(problem.scene, problem.goal, robot=robot, plan=res.plan)
    o = ep.outcome
    return {"executed": True, "goal_holds": {str(a): bool(s) for a, s in zip(o.goal, o.satisfied)},
            "execution_success": o.success, "execution_failure": o.failure_reason}


def run_tamp_bench(folder: str, robot, *, config: TampConfig | None = None, seed: int = 0,
                   execute: bool = False, progress=None) -> dict:
    """Plan (and with `execute`, simulate) every problem file in `folder`; every file is loaded and checked
    before any planning starts."""
    config = config or TampConfig()
    problems = [load_problem(path) for path in problem_files(folder)]
    records = []
    for k, problem in enumerate(problems):
        t0, res, err = time.perf_counter(), None, None
        try:
            res = plan_tamp(problem, robot, config=config, seed=seed)
        except TiptopError as e:
            err = e
        rec = result_record(problem, res, err, time.perf_counter() - t0)
        if execute and res is not None:
            rec.update(execute_in_sim(problem, res, robot))
            rec["success"] = rec["execution_success"]
        records.append(rec)
        if progress:
            progress(k, len(problems), rec)
    solved = [r for r in records if r["success"]]
    return {"folder": folder, "device": robot.device, "seed": seed, "particles": config.particles,
            "problems": len(records), "solved": len(solved),
            "median_total_s": float(np.median([r["total_s"] for r in solved])) if solved else None,
            "records": records}
