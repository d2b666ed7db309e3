"""Perception against the simulator's ground truth, over random table-top scenes, in every mode; and grasp
success: each single object's best perceived grasp executed in simulation.

    python benchmarks/perception.py [--scenes 10] [--seed 0] [--modes stereo depth segmented known]
                                    [--grasp-trials 3] [--json OUT]

Scenes: a tray and 1-4 objects (red block, blue can, green ball, orange cracker box, yellow block, purple can),
distinct colours, random poses in the camera's view; the instruction names one object by colour and noun and the
tray. Figures per mode: depth median error (pixels at 0.5-0.8 m) and valid share, pixel IoU per object, centre
error, hull volume ratio, objects missed or extra, grounding correct (the grounded goal in true names equals
the expected one), time per stage. Grasp success: per object, the object and a tray photographed from
q_capture and perceived from stereo; the particle planner chooses among the object's perceived grasps (the
best-scored one it can reach) and puts it on the tray; executed in Newton: a grasp success when the object was
lifted 5 cm or more and still held when lowered over the tray; placed when it ends resting on the tray.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

CATALOGUE = [  # name, shape, size, colour, noun, category
    ("red_block", "box", (0.04, 0.05, 0.06), (0.85, 0.1, 0.1), "block", "block"),
    ("blue_can", "cylinder", (0.03, 0.1), (0.2, 0.4, 0.9), "can", "can"),
    ("green_ball", "sphere", (0.028,), (0.1, 0.6, 0.2), "ball", "ball"),
    ("orange_crackers", "box", (0.05, 0.09, 0.07), (0.85, 0.55, 0.1), "box", "cracker box"),
    ("yellow_block", "box", (0.045, 0.045, 0.045), (0.9, 0.8, 0.1), "block", "block"),
    ("purple_can", "cylinder", (0.033, 0.09), (0.5, 0.2, 0.7), "can", "can"),
]
COLOUR_WORD = {"red_block": "red", "blue_can": "blue", "green_ball": "green", "orange_crackers": "orange",
               "yellow_block": "yellow", "purple_can": "purple"}


def add_object(builder, entry, xy, yaw: float) -> None:
    """Add a CATALOGUE entry to the SceneBuilder at xy [m] (a box turned by yaw [rad]), checker-textured."""
    name, shape, size, colour, _, category = entry
    options = dict(xy=xy, colour=colour, category=category, texture="checker")
    if shape == "box":
        builder.add_box(name, size=size, yaw=yaw, **options)
    elif shape == "cylinder":
        builder.add_cylinder(name, radius=size[0], height=size[1], **options)
    else:
        builder.add_sphere(name, radius=size[0], **options)


def random_scene(seed: int, robot_q0):
    """(SceneSpec, instruction, expected goal) of a random scene."""
    from tiptop_warp.sim import SceneBuilder

    rng = np.random.default_rng(seed)
    b = SceneBuilder().robot(robot_q0)
    tray_xy = (rng.uniform(0.4, 0.65), rng.choice([-1, 1]) * rng.uniform(0.15, 0.22))
    b.add_tray("tray", xy=tray_xy, size=(0.2, 0.15, 0.02), colour=(0.3, 0.3, 0.3), category="tray")
    placed = [(np.array(tray_xy), 0.13)]
    chosen = rng.choice(len(CATALOGUE), size=rng.integers(1, 5), replace=False)
    names = []
    for k in chosen:
        name, shape, size, colour, _, category = CATALOGUE[k]
        radius = 0.5 * float(np.hypot(*size[:2])) if shape == "box" else size[0]
        for _ in range(200):
            xy = np.array([rng.uniform(0.38, 0.75), rng.uniform(-0.25, 0.25)])
            if all(np.linalg.norm(xy - c) > radius + r + 0.03 for c, r in placed):
                break
        else:
            continue
        placed.append((xy, radius))
        add_object(b, CATALOGUE[k], tuple(xy), rng.uniform(-1.5, 1.5) if shape == "box" else 0.0)
        names.append(name)
    target = names[rng.integers(len(names))]
    noun = next(c[4] for c in CATALOGUE if c[0] == target)
    return b.build(), f"put the {COLOUR_WORD[target]} {noun} on the tray", {f"On({target}, tray)"}


def quality_run(args, robot) -> dict:
    from tiptop_warp.errors import TiptopError
    from tiptop_warp.perception.perceive import perceive
    from tiptop_warp.perception.quality import in_true_names
    from tiptop_warp.pipeline import photograph

    rows = {m: [] for m in args.modes}
    for k in range(args.scenes):
        scene, instruction, expected = random_scene(args.seed + k, robot.config.camera.q_capture)
        _, obs, truth = photograph(scene, robot, instruction)
        for mode in args.modes:
            rec = {"scene": args.seed + k, "instruction": instruction, "objects": len(scene.objects)}
            try:
                out = perceive(obs, mode=mode, robot=robot, truth=truth)
                matches = out.report.matches if mode != "known" else {n: n for n in out.scene.names}
                grounded = {str(a) for a in in_true_names(out.goal, matches)}
                rep = out.report.to_dict()
                rec |= {"depth": rep["depth"], "per_object": rep["objects"], "missed": rep["missed"],
                        "extra": sum(1 for q in rep["objects"] if not q["truth"]), "timings": rep["timings_s"],
                        "total_s": rep["total_s"], "grounded_ok": grounded == expected}
            except TiptopError as e:
                rec |= {"error": f"{type(e).__name__}: {e}", "grounded_ok": False}
            rows[mode].append(rec)
        print(f"scene {args.seed + k}: {len(scene.objects)} objects, " + ", ".join(
            f"{m} {'ok' if rows[m][-1]['grounded_ok'] else 'FAIL'}" for m in args.modes), file=sys.stderr)
    return rows


def summarise(rows: dict) -> dict:
    out = {}
    for mode, recs in rows.items():
        objs = [q for r in recs for q in r.get("per_object", []) if q["truth"]]
        depth = [r["depth"]["depth_median_error_m"] for r in recs if r.get("depth")]
        stages = {}
        for r in recs:
            for s, v in r.get("timings", {}).items():
                stages.setdefault(s, []).append(v)
        out[mode] = {
            "scenes": len(recs), "errors": sum(1 for r in recs if "error" in r),
            "grounding_correct": sum(r["grounded_ok"] for r in recs),
            "objects": len(objs), "missed": sum(len(r.get("missed", [])) for r in recs),
            "extra": sum(r.get("extra", 0) for r in recs),
            "iou_median": float(np.median([q["iou"] for q in objs])) if objs else float("nan"),
            "iou_min": float(np.min([q["iou"] for q in objs])) if objs else float("nan"),
            "iou_share_ge_085": float(np.mean([q["iou"] >= 0.85 for q in objs])) if objs else float("nan"),
            "centre_error_median_m": float(np.median([q["centre_error"] for q in objs])) if objs else float("nan"),
            "centre_error_max_m": float(np.max([q["centre_error"] for q in objs])) if objs else float("nan"),
            "volume_ratio_median": float(np.median([q["volume_ratio"] for q in objs])) if objs else float("nan"),
            "depth_median_error_m": float(np.median(depth)) if depth else float("nan"),
            "stage_median_s": {s: float(np.median(v)) for s, v in stages.items()},
            "total_median_s": float(np.median([r["total_s"] for r in recs if "total_s" in r])) if recs else 0.0,
        }
    return out


def grasp_trial(shape_entry, seed: int, robot) -> dict:
    """One object and a tray, perceived from stereo; the particle planner picks among the object's perceived
    grasps only (the best-scored one that it can reach and refine) and places it on the tray; executed in
    Newton. A grasp success when the lift raised the object 5 cm or more and it was still in the hand (its centre
    within 6 cm of the TCP) when the arm had lowered it over the tray; `placed` when it ends on the tray."""
    from tiptop_warp.pipeline import run_episode
    from tiptop_warp.planning.tamp.config import TampConfig
    from tiptop_warp.sim import SceneBuilder

    name, shape = shape_entry[:2]
    rng = np.random.default_rng(seed)
    b = SceneBuilder().add_tray("tray", xy=(0.5, 0.2), size=(0.2, 0.15, 0.02), colour=(0.3, 0.3, 0.3))
    xy = (rng.uniform(0.42, 0.68), rng.uniform(-0.2, 0.0))
    add_object(b, shape_entry, xy, rng.uniform(-1.5, 1.5) if shape == "box" else 0.0)
    ep = run_episode(b.build(), [(name, "tray")], robot=robot, perception="stereo",
                     tamp_config=TampConfig(particles=64, time_budget=30.0), seed=seed)
    o = ep.outcome
    rise, held = 0.0, False
    if ep.recording.objects.get(name):
        z = [T[2, 3] for T in ep.recording.objects[name]]
        rise = max(z) - z[0]
        lower = [st for st in ep.plan.trajectories if st.label.startswith("lower")]
        if lower:  # the frame where the arm is at the end of its lowering: is the object still between the pads?
            q_end = lower[-1].positions[-1]
            k = int(np.argmin([np.linalg.norm(q - q_end) for q in ep.recording.q]))
            tcp = robot.tcp_pose(q_end, check_limits=False)[0][:3, 3]
            held = bool(np.linalg.norm(ep.recording.objects[name][k][:3, 3] - tcp) < 0.06)
    grasp = next((e for e in ep.report.gripper_events if e.action == "close"), None) if ep.report else None
    final = ep.recording.objects[name][-1][:3, 3].tolist() if ep.recording.objects.get(name) else None
    return {"object": name, "shape": shape, "seed": seed, "success": bool(rise >= 0.05 and held),
            "placed": bool(o.success), "rise_m": float(rise), "held_at_release": held, "final_position_m": final,
            "closed_width_m": None if grasp is None else float(grasp.width),
            "failure": f"{o.failure_stage}: {o.failure_reason}" if o.failure_stage else ("" if o.success else
                                                                                          "goal does not hold")}


def depth_text(s: dict, mode: str) -> str:
    return f"{s['depth_median_error_m'] * 1e3:.2f}" if mode == "stereo" else "true"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--modes", nargs="+", default=["stereo", "depth", "segmented", "known"])
    ap.add_argument("--grasp-trials", type=int, default=3, help="trials per catalogue object (0: none)")
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    import warp as wp

    wp.config.log_level = wp.LOG_WARNING
    from tiptop_warp.robot import load_robot

    robot = load_robot("franka_panda")
    t0 = time.perf_counter()
    rows = quality_run(args, robot) if args.scenes else {}
    summary = summarise(rows)
    grasps = [grasp_trial(entry, args.seed + k, robot) for entry in CATALOGUE for k in range(args.grasp_trials)]
    print(f"perception over {args.scenes} random scenes (seeds {args.seed}..{args.seed + args.scenes - 1}), "
          f"{time.perf_counter() - t0:.0f} s")
    print(f"{'mode':10s} {'ground':>7s} {'err':>4s} {'obj':>4s} {'miss':>4s} {'extra':>5s} {'IoU med':>8s} "
          f"{'IoU>=.85':>8s} {'centre med/max mm':>18s} {'vol':>5s} {'depth mm':>8s} {'time s':>6s}")
    for mode, s in summary.items():
        print(f"{mode:10s} {s['grounding_correct']:>3d}/{s['scenes']:<3d} {s['errors']:>4d} {s['objects']:>4d} "
              f"{s['missed']:>4d} {s['extra']:>5d} {s['iou_median']:>8.3f} {s['iou_share_ge_085']:>8.0%} "
              f"{s['centre_error_median_m'] * 1e3:>8.1f}/{s['centre_error_max_m'] * 1e3:<8.1f} "
              f"{s['volume_ratio_median']:>5.2f} {depth_text(s, mode):>8s} {s['total_median_s']:>6.2f}")
    for mode, s in summary.items():
        print(f"  {mode} median stage times: " + ", ".join(f"{k} {v:.3f} s" for k, v in s["stage_median_s"].items()))
    if grasps:
        ok, placed = sum(g["success"] for g in grasps), sum(g["placed"] for g in grasps)
        print(f"grasp success (perceived grasps: lifted and held to the tray): {ok}/{len(grasps)} = "
              f"{ok / len(grasps):.0%}; placed on the tray {placed}/{len(grasps)}")
        for entry in CATALOGUE:
            mine = [g for g in grasps if g["object"] == entry[0]]
            print(f"  {entry[0]:16s} grasp {sum(g['success'] for g in mine)}/{len(mine)}, placed "
                  f"{sum(g['placed'] for g in mine)}/{len(mine)}" + "".join(
                      f"  [{g['failure'][:100]}]" for g in mine if not g["placed"]))
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump({"summary": summary, "scenes": rows, "grasps": grasps}, f, indent=2)


if __name__ == "__main__":
    main()
