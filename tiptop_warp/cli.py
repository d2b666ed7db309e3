"""`tiptop-warp` command line.

    tiptop-warp run SCENARIO [--seed N] [--html OUT.html] [--json OUT.json] [--save-plan PLAN.json]
    tiptop-warp replay PLAN.json [--scene SCENARIO] [--json OUT.json] [--html OUT.html]
    tiptop-warp demo [--device cpu|cuda] [--out out/demo.html]
    tiptop-warp motion-view PROBLEMS_DIR NAME [--planner P] [--html OUT.html]
    tiptop-warp motion-bench PROBLEMS_DIR [--planner trajopt|rrtc|rrtstar|prm|auto] [--device cpu|cuda]
                             [--json OUT] [--limit N] [--time-budget S] [--seed K] [--margin M]
                             [--option NAME=VALUE ...] [-v]
"""

from __future__ import annotations

import argparse
import sys

from tiptop_warp.errors import TiptopError


def _demo(args) -> int:
    from tiptop_warp.demo import run_demo

    run_demo(device=args.device, out_html=None if args.no_html else args.out, seed=args.seed)
    return 0


def _run(args) -> int:
    from tiptop_warp.scenario import run_scenario

    rep = run_scenario(args.scenario, seed=args.seed, html=args.html, json_out=args.json, plan_out=args.save_plan)
    return 0 if rep["success"] else 1


def _replay(args) -> int:
    from tiptop_warp.scenario import replay_plan

    rep = replay_plan(args.plan, scene=args.scene, seed=args.seed, json_out=args.json, html=args.html)
    return 0 if not rep["failure_stage"] else 1


def _motion_bench(args) -> int:
    from tiptop_warp.planning.motion import bench

    def progress(k, n, rec):
        if args.verbose:
            what = (f"world setup {rec['world_setup_time'] * 1e3:6.1f} ms, planning {rec['planning_time'] * 1e3:8.1f} ms, "
                    f"per trajectory {rec['total_time'] * 1e3:8.1f} ms" if rec["success"]
                    else f"FAILED {rec['error']}: {rec['message']}")
            print(f"[{k + 1}/{n}] {rec['name']}: {what}", file=sys.stderr)

    result = bench.run_bench(args.problems, planner=args.planner, device=args.device, limit=args.limit,
                             time_budget=args.time_budget, seed=args.seed, margin=args.margin,
                             options=_planner_options(args.option), progress=progress)
    print(bench.format_report(result))
    if args.json:
        bench.write_json(result, args.json)
        print(f"wrote {args.json}")
    return 0


def _planner_options(pairs: list[str] | None) -> dict:
    """--option NAME=VALUE pairs as a dict (values read as YAML scalars: 0.3, 12, true, retry)."""
    import yaml

    from tiptop_warp.errors import InputError

    options = {}
    for pair in pairs or []:
        name, sep, value = pair.partition("=")
        if not sep or not name.strip():
            raise InputError(f"--option wants NAME=VALUE, got {pair!r}")
        options[name.strip()] = yaml.safe_load(value)
    return options


def _motion_view(args) -> int:
    from tiptop_warp.errors import InputError
    from tiptop_warp.planning.motion import bench, plan_motion
    from tiptop_warp.robot import load_robot
    from tiptop_warp.viz.motion import write_motion_html

    problems = {p["name"]: p for p in bench.find_problems(args.problems)}
    if args.name not in problems:
        first = {}  # the first problem of each family (the part of the name before "/")
        for name in sorted(problems):
            first.setdefault(name.split("/")[0], name)
        raise InputError(f"no problem {args.name!r} in {args.problems} ({len(problems)} problems, e.g. "
                         f"{', '.join(first.values())})")
    problem = problems[args.name]
    robot = load_robot("franka_panda", device=args.device)
    world, qs, qg = bench.load_problem(robot, problem)
    res = plan_motion(robot, world, qs, qg, planner=args.planner, time_budget=args.time_budget, seed=args.seed,
                      options=_planner_options(args.option))
    traj = res.trajectory
    print(f"{args.name}: {res.planner}, planned in {res.planning_time * 1e3:.1f} ms (+{res.timing_time * 1e3:.1f} ms "
          f"timing and validation); {traj.duration:.2f} s long, TCP path {res.tcp_path_length:.2f} m, "
          f"min clearance {res.min_clearance * 1e3:.1f} mm")
    size = write_motion_html(robot, world, traj.positions, traj.dt, args.html, show_spheres=args.spheres)
    print(f"wrote {args.html} ({size / 1e6:.1f} MB)")
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="tiptop-warp", description="Table-top TAMP on Warp kernels.")
    sub = ap.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="kinematics + collision demo with a Meshcat HTML replay")
    demo.add_argument("--device", default="cpu", help="Warp device: cpu (default) or cuda")
    demo.add_argument("--out", default="out/demo.html", help="where to write the Meshcat HTML replay")
    demo.add_argument("--no-html", action="store_true", help="skip the HTML replay")
    demo.add_argument("--seed", type=int, default=0)
    demo.set_defaults(func=_demo)

    from tiptop_warp.scenario import add_run_arguments

    run = sub.add_parser("run", help="run a scenario (scenarios/NAME.py) end to end in simulation")
    run.add_argument("scenario", help="scenario name (e.g. box_to_tray) or path to a scenario .py file")
    add_run_arguments(run)
    run.set_defaults(func=_run)

    replay = sub.add_parser("replay", help="execute a TiPToP plan JSON in simulation and report tracking")
    replay.add_argument("plan", help="plan file (TiPToP plan JSON v1.0.0)")
    replay.add_argument("--scene", default=None, help="scenario whose scene to execute in (default: empty table)")
    replay.add_argument("--seed", type=int, default=0)
    replay.add_argument("--json", default=None, help="write the report as JSON here")
    replay.add_argument("--html", default=None, help="write a Meshcat HTML replay here")
    replay.set_defaults(func=_replay)

    mb = sub.add_parser("motion-bench", help="run the motion planner on a MoveIt-format problem set")
    mb.add_argument("problems", metavar="PROBLEMS_DIR", help="folder with index.yaml or sceneNNNN/requestNNNN.yaml")
    mb.add_argument("--planner", default="rrtc", help="trajopt, rrtc (default), rrtstar, prm or auto")
    mb.add_argument("--device", default="cpu", help="Warp device: cpu (default) or cuda")
    mb.add_argument("--json", default=None, metavar="OUT", help="write per-problem and total figures as JSON")
    mb.add_argument("--limit", type=int, default=None, metavar="N", help="only the first N problems")
    mb.add_argument("--time-budget", type=float, default=5.0, metavar="S", help="planning budget per problem [s]")
    mb.add_argument("--seed", type=int, default=0)
    mb.add_argument("--margin", type=float, default=0.0, metavar="M", help="required clearance [m]")
    mb.add_argument("--option", action="append", metavar="NAME=VALUE",
                    help="a planner option, e.g. iterations=30 or range=0.4 (repeatable)")
    mb.add_argument("-v", "--verbose", action="store_true", help="one line per problem on stderr")
    mb.set_defaults(func=_motion_bench)

    mv = sub.add_parser("motion-view", help="plan one MoveIt-format problem and write a Meshcat HTML replay")
    mv.add_argument("problems", metavar="PROBLEMS_DIR", help="folder with index.yaml or sceneNNNN/requestNNNN.yaml")
    mv.add_argument("name", metavar="NAME", help="problem name, as motion-bench -v lists them")
    mv.add_argument("--planner", default="auto", help="trajopt, rrtc, rrtstar, prm or auto (default)")
    mv.add_argument("--device", default="cpu", help="Warp device: cpu (default) or cuda")
    mv.add_argument("--time-budget", type=float, default=5.0, metavar="S", help="planning budget [s]")
    mv.add_argument("--seed", type=int, default=0)
    mv.add_argument("--option", action="append", metavar="NAME=VALUE",
                    help="a planner option, e.g. iterations=30 or range=0.4 (repeatable)")
    mv.add_argument("--spheres", action="store_true", help="also draw the robot's collision spheres")
    mv.add_argument("--html", default="out/motion.html", help="where to write the page (default out/motion.html)")
    mv.set_defaults(func=_motion_view)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    import warp as wp

    wp.config.log_level = wp.LOG_WARNING
    try:
        return args.func(args)
    except TiptopError as e:
        print(f"tiptop-warp {args.command}: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
