"""`tiptop-warp` command line.

    tiptop-warp run [SCENARIO|PROBLEM.yaml] [--seed N] [--perception MODE] [--instruction TEXT] [--device D]
                    [--html OUT.html] [--view] [--json OUT.json] [--plan-out PLAN.json]
    tiptop-warp eval [--category C ...] [--trials N] [--seed N] [--jobs N] [--ray ADDRESS] [--report DIR] [--resume]
    tiptop-warp profile [--device D] [--particles N] [--json OUT] [--trace OUT.json]
    tiptop-warp replay PLAN.json [--scene SCENARIO] [--seed N] [--json OUT.json] [--html OUT.html]
    tiptop-warp plan PROBLEM.yaml [--plan-out PLAN.json] [--json OUT] [--html OUT] [--device D] [--particles N]
                     [--budget S] [--seed K]
    tiptop-warp tamp-bench DIR [--device D] [--particles N] [--budget S] [--seed K] [--execute] [--json OUT] [-v]
    tiptop-warp perceive SCENE [--seed N] [--instruction TEXT] [--mode stereo|depth|segmented|known] [--json OUT]
                         [--html OUT]
    tiptop-warp demo [--device cpu|cuda] [--out out/demo.html] [--no-html] [--seed N]
    tiptop-warp motion-view PROBLEMS_DIR NAME [--planner P] [--device D] [--time-budget S] [--seed K]
                            [--option NAME=VALUE ...] [--spheres] [--html OUT.html]
    tiptop-warp motion-bench PROBLEMS_DIR [--planner auto|trajopt|rrtc|rrtstar|prm] [--device cpu|cuda]
                             [--json OUT] [--limit N] [--time-budget S] [--seed K] [--margin M]
                             [--option NAME=VALUE ...] [--validate certified|dense] [-v]

Every argument is checked before any work starts (output paths writable, numbers in range, planner options
known and of the right type). Exit codes (EXIT_CODES): 0 done and everything succeeded, 1 ran but something
failed, 2 bad input.
"""

from __future__ import annotations

import argparse
import sys
import time

from tiptop_warp import cli_checks as chk
from tiptop_warp import cli_eval, cli_perceive, cli_profile, cli_tamp
from tiptop_warp.errors import MotionPlanningError, PlannerUnavailableError, SimulationError, TimingError, TiptopError

OK, FAILED, BAD_INPUT = 0, 1, 2
EXIT_CODES = """exit codes:
  0  done, and everything succeeded
  1  ran, but something failed (%s)
  2  bad input: a named error before any work (bad argument, unreadable or malformed file, unwritable output)"""
FAILURES = {
    "run": "the goal does not hold at the end, or planning or execution failed",
    "replay": "the plan failed during execution",
    "demo": "an IK target of the grid or the circle was not solved",
    "motion-view": "no motion was found (an endpoint in collision, no path, out of time)",
    "motion-bench": "a problem with valid endpoints was not solved, or none was; problems whose start or goal "
                    "is in collision or outside the joint limits are counted apart",
}
PLANNERS = "auto (default: rrtc then trajopt on the CPU, trajopt then rrtc on a GPU), trajopt, rrtc, rrtstar or prm"
FAILURES.update(cli_tamp.FAILURES)
FAILURES.update(cli_perceive.FAILURES)
FAILURES.update(cli_eval.FAILURES)
FAILURES.update(cli_profile.FAILURES)
RUN_FAILURES = (MotionPlanningError, SimulationError, TimingError)  # raised by the work, not by a check before it


def _demo(args) -> int:
    from tiptop_warp.demo import run_demo

    chk.check_seed(args.seed)
    chk.check_device(args.device)
    if not args.no_html:
        chk.check_writable(args.out, "--out")
    figures = run_demo(device=args.device, out_html=None if args.no_html else args.out, seed=args.seed)
    solved = figures["ik_solved"] == figures["ik_targets"] and figures["circle_solved"] == figures["circle_points"]
    return OK if solved else FAILED


def _check_outputs(args, *names: str) -> None:
    for name in names:
        path = getattr(args, name.replace("-", "_"))
        if path:
            chk.check_writable(path, f"--{name}")


def _run(args) -> int:
    from tiptop_warp.scenario import run_options, run_scenario

    chk.check_seed(args.seed)
    chk.check_device(args.device)
    _check_outputs(args, "html", "json", "plan-out")
    rep = run_scenario(args.scenario, **run_options(args))
    return OK if rep["success"] else FAILED


def _replay(args) -> int:
    from tiptop_warp.scenario import replay_plan

    chk.check_seed(args.seed)
    _check_outputs(args, "json", "html")
    rep = replay_plan(args.plan, scene=args.scene, seed=args.seed, json_out=args.json, html=args.html)
    return OK if not rep["failure_stage"] else FAILED


class _Progress:
    """motion-bench progress on stderr: every problem with -v, else a line every `every` seconds [s]."""

    def __init__(self, verbose: bool, every: float = 10.0):
        self.verbose, self.every, self.last = verbose, every, time.perf_counter()

    def __call__(self, k: int, n: int, rec: dict) -> None:
        if self.verbose:
            print(f"[{k + 1}/{n}] {rec['name']}: {self._line(rec)}", file=sys.stderr)
        elif time.perf_counter() - self.last > self.every:
            self.last = time.perf_counter()
            print(f"[{k + 1}/{n}] problems done", file=sys.stderr)

    @staticmethod
    def _line(rec: dict) -> str:
        if not rec["success"]:
            return f"FAILED {rec['error']}: {rec['message']}"
        return (f"world setup {rec['world_setup_time'] * 1e3:6.1f} ms, planning {rec['planning_time'] * 1e3:8.1f} "
                f"ms, per trajectory {rec['total_time'] * 1e3:8.1f} ms")


def _motion_bench(args) -> int:
    from tiptop_warp.planning.motion import bench

    _check_motion_args(args)
    limit = chk.check_limit(args.limit)
    margin = chk.check_margin(args.margin)
    _check_outputs(args, "json")
    result = bench.run_bench(args.problems, planner=args.planner, device=args.device, limit=limit,
                             time_budget=args.time_budget, seed=args.seed, margin=margin,
                             options=chk.planner_options(args.option), validate=args.validate,
                             progress=_Progress(args.verbose))
    print(bench.format_report(result))
    if args.json:
        bench.write_json(result, args.json)
        print(f"wrote {args.json}")
    return OK if bench.all_solved(result["total"]) else FAILED


def _check_motion_args(args) -> None:
    """The arguments motion-bench and motion-view share."""
    chk.check_seed(args.seed)
    chk.check_time_budget(args.time_budget)
    chk.check_device(args.device)


def _motion_view(args) -> int:
    from tiptop_warp.errors import InputError
    from tiptop_warp.planning.motion import MotionOptions, bench, plan_motion
    from tiptop_warp.planning.motion.options import check_planner_options
    from tiptop_warp.robot import load_robot
    from tiptop_warp.viz.motion import write_motion_html

    _check_motion_args(args)
    _check_outputs(args, "html")
    request = MotionOptions(planner=args.planner, time_budget=args.time_budget, seed=args.seed,
                            options=chk.planner_options(args.option))
    check_planner_options(request.planner, request.planner_options, args.device)
    problems = {p["name"]: p for p in bench.find_problems(args.problems)}
    if args.name not in problems:
        first = {}  # the first problem of each family (the part of the name before "/")
        for name in sorted(problems):
            first.setdefault(name.split("/")[0], name)
        raise InputError(f"no problem {args.name!r} in {args.problems} ({len(problems)} problems, e.g. "
                         f"{', '.join(first.values())})")
    robot = load_robot("franka_panda", device=args.device)
    world, qs, qg = bench.load_problem(robot, problems[args.name])
    res = plan_motion(robot, world, qs, qg, request)
    traj = res.trajectory
    print(f"{args.name}: {res.planner}, planned in {res.planning_time * 1e3:.1f} ms (+{res.timing_time * 1e3:.1f} ms "
          f"timing and validation); {traj.duration:.2f} s long, TCP path {res.tcp_path_length:.2f} m, "
          f"min clearance {res.min_clearance * 1e3:.1f} mm")
    size = write_motion_html(robot, world, traj.positions, traj.dt, args.html, show_spheres=args.spheres)
    print(f"wrote {args.html} ({size / 1e6:.1f} MB)")
    return OK


def _subparser(sub, name: str, text: str) -> argparse.ArgumentParser:
    return sub.add_parser(name, help=text, description=text, epilog=EXIT_CODES % FAILURES[name],
                          formatter_class=argparse.RawDescriptionHelpFormatter)


def _seed(ap: argparse.ArgumentParser, what: str) -> None:
    ap.add_argument("--seed", type=int, default=0, metavar="K", help=f"{what} (0 .. 2**32-1, default 0)")


def _device(ap: argparse.ArgumentParser) -> None:
    ap.add_argument("--device", default="cpu", help="Warp device: cpu (default), cuda or cuda:N")


def _planning(ap: argparse.ArgumentParser, what: str) -> None:
    """--planner, --device, --time-budget, --seed, --option: motion-bench's and motion-view's."""
    ap.add_argument("--planner", default="auto", help=PLANNERS)
    _device(ap)
    ap.add_argument("--time-budget", type=float, default=5.0, metavar="S",
                    help=f"planning budget {what} [s], > 0 (default 5)")
    _seed(ap, "planner random seed: the same seed gives the same result on the CPU")
    ap.add_argument("--option", action="append", metavar="NAME=VALUE",
                    help="a planner option, e.g. iterations=30 or range=0.4 (repeatable; values read as YAML "
                         "scalars, checked against the planner's declared options before any work)")


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="tiptop-warp", description="Table-top TAMP on Warp kernels.",
                                 epilog=EXIT_CODES % "see each command's --help",
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    demo = _subparser(sub, "demo", "kinematics + collision demo with a Meshcat HTML replay")
    _device(demo)
    demo.add_argument("--out", default="out/demo.html", help="where to write the Meshcat HTML replay")
    demo.add_argument("--no-html", action="store_true", help="skip the HTML replay")
    _seed(demo, "IK random seed")
    demo.set_defaults(func=_demo)

    from tiptop_warp.scenario import DEFAULT_SCENARIO, add_run_arguments

    run = _subparser(sub, "run", "run a scenario (scenarios/NAME.py or NAME.yaml) or a problem file end to end in "
                                 "simulation")
    run.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO,
                     help=f"scenario name (default {DEFAULT_SCENARIO}), or the path of a scenario .py file or a "
                          "problem .yaml file (whose scene is fixed: --seed does not change it)")
    add_run_arguments(run)
    run.set_defaults(func=_run)

    replay = _subparser(sub, "replay", "execute a TiPToP plan JSON in simulation and report tracking")
    replay.add_argument("plan", help="plan file (TiPToP plan JSON v1.0.0)")
    replay.add_argument("--scene", default=None, help="scenario whose scene to execute in (default: empty table)")
    _seed(replay, "scene randomization seed of --scene")
    replay.add_argument("--json", default=None, help="write the report as JSON here")
    replay.add_argument("--html", default=None, help="write a Meshcat HTML replay here")
    replay.set_defaults(func=_replay)

    mb = _subparser(sub, "motion-bench", "run the motion planner on a MoveIt-format problem set")
    mb.add_argument("problems", metavar="PROBLEMS_DIR",
                    help="folder with index.yaml, sceneNNNN.yaml/requestNNNN.yaml pairs, or folders of them")
    _planning(mb, "per problem")
    mb.add_argument("--json", default=None, metavar="OUT", help="write per-problem and total figures as JSON")
    mb.add_argument("--limit", type=int, default=None, metavar="N", help="only the first N problems (N >= 1)")
    mb.add_argument("--margin", type=float, default=0.0, metavar="M", help="required clearance [m], >= 0")
    mb.add_argument("--validate", choices=("certified", "dense"), default="certified",  # options.VALIDATE_MODES
                    help="certified (default): a path the kernel rrtc certified is not checked again; dense: every "
                         "path's dense samples are checked at the checker's resolution")
    mb.add_argument("-v", "--verbose", action="store_true", help="one line per problem on stderr")
    mb.set_defaults(func=_motion_bench)

    mv = _subparser(sub, "motion-view", "plan one MoveIt-format problem and write a Meshcat HTML replay")
    mv.add_argument("problems", metavar="PROBLEMS_DIR",
                    help="folder with index.yaml, sceneNNNN.yaml/requestNNNN.yaml pairs, or folders of them")
    mv.add_argument("name", metavar="NAME", help="problem name, as motion-bench -v lists them (e.g. shelf/0003)")
    _planning(mv, "")
    mv.add_argument("--spheres", action="store_true", help="also draw the robot's collision spheres")
    mv.add_argument("--html", default="out/motion.html", help="where to write the page (default out/motion.html)")
    mv.set_defaults(func=_motion_view)
    cli_tamp.add_commands(sub, _subparser)
    cli_perceive.add_commands(sub, _subparser)
    cli_eval.add_commands(sub, _subparser)
    cli_profile.add_commands(sub, _subparser)
    return ap


def exit_code(error: TiptopError) -> int:
    """FAILED for an error of the work itself (no motion found, the simulation diverged), else BAD_INPUT."""
    return FAILED if isinstance(error, RUN_FAILURES) and not isinstance(error, PlannerUnavailableError) else BAD_INPUT


def main(argv: list[str] | None = None) -> int:
    """Run one command; returns its exit code (EXIT_CODES): argparse's own errors are BAD_INPUT too."""
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as e:  # --help (0) or an argument argparse refused (2)
        return e.code if isinstance(e.code, int) else BAD_INPUT
    import warp as wp

    wp.config.log_level = wp.LOG_WARNING
    try:
        return args.func(args)
    except TiptopError as e:
        print(f"tiptop-warp {args.command}: error: {e}", file=sys.stderr)
        return exit_code(e)


if __name__ == "__main__":
    sys.exit(main())
