"""The particle planner's commands: `tiptop-warp plan PROBLEM.yaml` and `tiptop-warp tamp-bench DIR`.

    tiptop-warp plan PROBLEM.yaml [--plan-out PLAN.json] [--json OUT] [--html OUT] [--device D] [--particles N]
                     [--budget S] [--seed K]
    tiptop-warp tamp-bench DIR [--device D] [--particles N] [--budget S] [--seed K] [--execute] [--json OUT] [-v]
"""

from __future__ import annotations

import json
import os
import sys

from tiptop_warp import cli_checks as chk

MAX_PARTICLES = 65536
FAILURES = {
    "plan": "no plan was found within the budget",
    "tamp-bench": "a problem was not solved (or, with --execute, its goal did not hold in simulation)",
}


def _config(args):
    from tiptop_warp.errors import InputError
    from tiptop_warp.planning.tamp.config import TampConfig

    chk.check_seed(args.seed)
    chk.check_device(args.device)
    budget = chk.check_number("--budget", args.budget, positive=True, most=chk.MAX_TIME_BUDGET, unit="s")
    if not 1 <= args.particles <= MAX_PARTICLES:
        raise InputError(f"--particles must be in [1, {MAX_PARTICLES}], got {args.particles}")
    return TampConfig(particles=args.particles, time_budget=budget)


def _write_json(path: str, data: dict) -> None:
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        json.dump(data, f, indent=2)


def _plan(args) -> int:
    from tiptop_warp.errors import TiptopError
    from tiptop_warp.planning.tamp.bench import result_record
    from tiptop_warp.planning.tamp.planner import plan_tamp
    from tiptop_warp.planning.tamp.problem import load_problem
    from tiptop_warp.robot import load_robot

    config = _config(args)
    for option in ("plan_out", "json", "html"):
        if getattr(args, option):
            chk.check_writable(getattr(args, option), "--" + option.replace("_", "-"))
    problem = load_problem(args.problem)
    robot = load_robot("franka_panda", device=args.device)
    import time

    t0 = time.perf_counter()
    try:
        res, err = plan_tamp(problem, robot, config=config, seed=args.seed), None
    except TiptopError as e:
        if not args.json:
            raise
        res, err = None, e
    rec = result_record(problem, res, err, time.perf_counter() - t0)
    if res is not None:
        print(f"plan for {', '.join(map(str, problem.goal))}: {len(res.skeleton.moves)} move(s) "
              f"[{', '.join(rec['moves'])}], {res.plan.duration:.1f} s of motion; first satisfying particle after "
              f"{res.first_satisfied_s:.2f} s, total {res.total_s:.2f} s, {len(res.attempts)} skeleton(s) tried")
        if args.plan_out:
            from tiptop_warp.plan_json import save_plan

            save_plan(res.plan, args.plan_out)
        if args.html:
            _write_html(robot, problem, res, args.html)
    else:
        print(f"tiptop-warp plan: {rec['failure']}", file=sys.stderr)
    if args.json:
        _write_json(args.json, rec)
    return 0 if res is not None else 1


def _write_html(robot, problem, res, path: str) -> None:
    from tiptop_warp.planning.tamp.grasps import GripperModel
    from tiptop_warp.planning.tamp.scene_model import build_scene
    from tiptop_warp.viz.plan_replay import write_plan_html

    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    size = write_plan_html(robot, build_scene(problem.scene, GripperModel.from_robot(robot)), res.plan, path)
    print(f"wrote {path} ({size / 1e6:.1f} MB: the plan replayed by forward kinematics, objects carried)")


def _tamp_bench(args) -> int:
    from tiptop_warp.planning.tamp.bench import run_tamp_bench
    from tiptop_warp.robot import load_robot

    config = _config(args)
    if args.json:
        chk.check_writable(args.json, "--json")
    robot = load_robot("franka_panda", device=args.device)

    def progress(k, n, rec):
        if args.verbose:
            status = "ok" if rec["success"] else f"FAILED: {rec['failure'][:160]}"
            print(f"[{k + 1}/{n}] {rec['problem']}: {rec['total_s']:.2f} s {status}", file=sys.stderr, flush=True)

    report = run_tamp_bench(args.problems, robot, config=config, seed=args.seed, execute=args.execute,
                            progress=progress)
    for r in report["records"]:
        first = f"first {r['first_satisfied_s']:.2f} s, " if r.get("first_satisfied_s") is not None else ""
        print(f"{r['problem']:24s} {'ok    ' if r['success'] else 'FAILED'} {first}total {r['total_s']:.2f} s"
              + (f", {r['skeletons_tried']} skeleton(s)" if r["success"] else f": {r['failure'][:120]}"))
    print(f"solved {report['solved']}/{report['problems']} on {report['device']} with {config.particles} particles")
    if args.json:
        _write_json(args.json, report)
    return 0 if report["solved"] == report["problems"] else 1


def add_commands(sub, subparser) -> None:
    """Register `plan` and `tamp-bench` with the main parser's subparsers (`subparser(sub, name, help)`)."""
    def common(ap):
        ap.add_argument("--device", default="cpu", help="Warp device: cpu (default), cuda or cuda:N")
        ap.add_argument("--particles", type=int, default=256, metavar="N", help="particles per skeleton (default 256)")
        ap.add_argument("--budget", type=float, default=60.0, metavar="S", help="time budget per problem [s] (60)")
        ap.add_argument("--seed", type=int, default=0, metavar="K",
                        help="random seed (0 .. 2**32-1): the same seed gives the same plan on the CPU")

    plan = subparser(sub, "plan", "plan a problem file (YAML v1) with the particle planner")
    plan.add_argument("problem", metavar="PROBLEM.yaml", help="problem file (see README, Problem files)")
    common(plan)
    plan.add_argument("--plan-out", default=None, metavar="PLAN.json", help="write the plan (TiPToP JSON v1.0.0)")
    plan.add_argument("--json", default=None, metavar="OUT", help="write the figures and the skeletons tried as JSON")
    plan.add_argument("--html", default=None, metavar="OUT", help="write a Meshcat HTML replay of the arm's motion")
    plan.set_defaults(func=_plan)

    bench = subparser(sub, "tamp-bench", "plan every problem file of a folder and report per problem")
    bench.add_argument("problems", metavar="DIR", help="folder of problem files (*.yaml)")
    common(bench)
    bench.add_argument("--execute", action="store_true", help="also execute each plan in Newton and check the goal")
    bench.add_argument("--json", default=None, metavar="OUT", help="write per-problem figures as JSON")
    bench.add_argument("-v", "--verbose", action="store_true", help="one line per problem on stderr as it ends")
    bench.set_defaults(func=_tamp_bench)
