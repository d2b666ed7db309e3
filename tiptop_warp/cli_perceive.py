"""`tiptop-warp perceive SCENE`: photograph a scenario's scene with the wrist camera and perceive it.

    tiptop-warp perceive SCENE [--seed N] [--instruction TEXT] [--mode stereo|depth|segmented|known]
                         [--json OUT] [--html OUT]

Prints the perceived objects (attributes, fitted shape, grasps), the grounded goal, the time per stage and,
against the simulator's ground truth, the quality figures; the JSON maps each perceived object to the true
object it overlaps most, so a grounded goal can be compared with the scenario's expected goal.
"""

from __future__ import annotations

import dataclasses
import json
import os

from tiptop_warp import cli_checks as chk

FAILURES = {"perceive": "the instruction could not be grounded, or the grounded goal differs from the scenario's"}


def perceive_report(perception, expected, grounding_error: str) -> dict:
    """The JSON-ready record of one perception."""
    from tiptop_warp.perception.quality import in_true_names

    rep = perception.report.to_dict()
    rep["scene_objects"] = [_object_record(o) for o in perception.scene.objects]
    rep["table"] = {"top_z_m": perception.scene.table.top_z, "size_m": list(perception.scene.table.size),
                    "centre_xy_m": list(perception.scene.table.centre_xy)}
    matches = perception.report.matches
    if perception.report.mode == "known":
        matches = {n: n for n in perception.scene.names}
    rep["matches"] = matches
    rep["expected_goal"] = [f"On({a}, {b})" for a, b in expected]
    if perception.grounding is not None:
        atoms = perception.grounding.atoms
        rep["grounded_goal"] = [str(a) for a in atoms]
        rep["grounded_goal_true_names"] = [str(a) for a in in_true_names(atoms, matches)]
        rep["keep"] = list(perception.grounding.keep)
        rep["grounding_matches_expected"] = sorted(rep["grounded_goal_true_names"]) == sorted(rep["expected_goal"])
    rep["grounding_error"] = grounding_error
    return rep


def _object_record(o) -> dict:
    a = o.attributes
    rec = {"name": o.name, "description": a.describe(), "colour": a.colour, "rgb": list(a.rgb), "shape": a.shape,
           "container": a.container, "extents_m": list(a.extents), "height_m": a.height, "volume_m3": a.volume,
           "planner_shape": o.spec.shape, "planner_size_m": list(o.spec.size), "centre_m": o.centre.tolist(),
           "points": int(len(o.points)), "grasps": 0 if o.grasps is None else len(o.grasps)}
    if o.fit is not None:
        rec |= {"fit_kind": o.fit.kind, "fit_residual_m": o.fit.residual}
    return rec


def print_perception(rep: dict) -> None:
    print(f"perception ({rep['mode']}): {len(rep['scene_objects'])} objects, {rep['total_s']:.2f} s")
    quality = {q["name"]: q for q in rep["objects"]}
    for o in rep["scene_objects"]:
        q = quality.get(o["name"], {})
        truth = f" = {q['truth'] or 'no true object'}" if q else ""
        figures = (f"; IoU {q['iou']:.2f}, centre error {q['centre_error'] * 1e3:.1f} mm, volume ratio "
                   f"{q['volume_ratio']:.2f}" if q.get("truth") else "")
        size = " x ".join(f"{e * 100:.1f}" for e in o["extents_m"])
        print(f"  {o['name']}{truth}: {o['description']}, {size} cm, planned as {o['planner_shape']}, "
              f"{o['grasps']} grasps{figures}")
    if rep["missed"]:
        print(f"  missed: {', '.join(rep['missed'])}")
    d = rep["depth"]
    if d:
        print(f"  depth: median error {d['depth_median_error_m'] * 1e3:.2f} mm, p90 {d['depth_p90_error_m'] * 1e3:.2f} "
              f"mm, valid {d['depth_valid_share']:.0%} of the pixels at 0.5-0.8 m")
    print("  time: " + ", ".join(f"{k} {v:.2f} s" for k, v in rep["timings_s"].items()))
    if rep.get("grounded_goal") is not None:
        same = "the scenario's goal" if rep["grounding_matches_expected"] else \
            f"NOT the scenario's goal ({', '.join(rep['expected_goal'])})"
        print(f"  grounded goal: {', '.join(rep['grounded_goal']) or 'nothing to do'} -> "
              f"{', '.join(rep['grounded_goal_true_names'])}: {same}")
    if rep["grounding_error"]:
        print(f"  grounding failed: {rep['grounding_error']}")


def _perceive(args) -> int:
    from tiptop_warp.errors import TiptopError
    from tiptop_warp.perception.grounding import ground_instruction
    from tiptop_warp.perception.perceive import perceive_scene
    from tiptop_warp.pipeline import photograph
    from tiptop_warp.robot import load_robot
    from tiptop_warp.scenario import build_scenario_scene, load_scenario

    chk.check_seed(args.seed)
    for option in ("json", "html"):
        if getattr(args, option):
            chk.check_writable(getattr(args, option), "--" + option)
    module = load_scenario(args.scene)
    robot = load_robot("franka_panda")
    _, obs, truth = photograph(build_scenario_scene(module, args.seed), robot,
                               getattr(module, "INSTRUCTION", "") or "")
    perception = perceive_scene(obs, mode=args.mode, robot=robot, truth=truth)
    instruction = obs.instruction if args.instruction is None else args.instruction
    error = ""
    try:
        grounding = ground_instruction(instruction, {o.name: o.attributes for o in perception.scene.objects})
        perception = dataclasses.replace(perception, grounding=grounding)
    except TiptopError as e:
        error = str(e)
    rep = perceive_report(perception, module.GOAL, error)
    rep |= {"scene": args.scene, "seed": args.seed, "instruction": instruction}
    print(f"scene {args.scene} (seed {args.seed}), instruction {instruction!r}")
    print_perception(rep)
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump(rep, f, indent=2)
    if args.html:
        from tiptop_warp.viz.perception_view import write_perception_html

        size = write_perception_html(robot, perception, args.html)
        print(f"  Meshcat view: {args.html} ({size / 1e6:.1f} MB)")
    return 0 if not error and rep.get("grounding_matches_expected", False) else 1


def add_commands(sub, subparser) -> None:
    """Register `perceive` with the main parser's subparsers (`subparser(sub, name, help)`)."""
    ap = subparser(sub, "perceive", "photograph a scenario's scene with the wrist camera and perceive it")
    ap.add_argument("scene", metavar="SCENE", help="scenario name (e.g. box_to_tray), or a scenario .py / problem "
                                                   ".yaml file")
    ap.add_argument("--seed", type=int, default=0, metavar="K", help="scene randomization seed (default 0)")
    ap.add_argument("--instruction", default=None, metavar="TEXT", help="ground this instead of the scene's own")
    ap.add_argument("--mode", default="stereo", choices=("stereo", "depth", "segmented", "known"),
                    help="stereo (default: the rendered pair), depth (true depth), segmented (true depth and "
                         "instances) or known (the true scene)")
    ap.add_argument("--json", default=None, metavar="OUT", help="write the report as JSON")
    ap.add_argument("--html", default=None, metavar="OUT",
                    help="write a Meshcat page of the point cloud, meshes and grasps")
    ap.set_defaults(func=_perceive)
