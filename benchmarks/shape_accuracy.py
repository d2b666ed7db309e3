"""Shape-kind and colour accuracy of stereo perception over the scenario suite, per true object class.

    python benchmarks/shape_accuracy.py [--scenarios can_behind_block cube_to_bowl] [--seeds 0 1 2 3 4]
                                        [--variants current before] [--mode stereo] [--json OUT]

Each scenario (scenarios/NAME.py, loaded by tiptop_warp.scenario) and seed is built, settled and photographed
once (tiptop_warp.pipeline.photograph: the wrist stereo pair with ground-truth depth and instance ids); depth,
cloud and table are computed once per photograph, then every variant (a ShapeConfig / SegmentConfig setting,
VARIANTS) segments, fits, names and separates the same cloud, so before and after are compared on identical
input in one run. Nothing is cached between runs.

Per true object in view (its ground-truth pixels > 50), its class from the true ObjectSpec: box, cylinder,
sphere, container (tray, bowl, mug, bin, or is_container) or other (a mesh). The perceived object that matches it
(the one whose pixels overlap it most, quality.match_objects) gives its perceived kind: box, cylinder, sphere,
other, container (a fit with the container flag); "merged" when it has no match of its own but more than half
of its visible pixels lie in another object's mask; "missed" otherwise; "split" counts extra perceived objects
matched to it. Colour: the perceived colour name against the name of the true RGB (grounding.attributes.name_lab
of its CIELAB). A scene whose fits overlap beyond repair (SceneModelError) counts every object as "failed".
Grounding: the scenario's instruction grounded over the perceived objects, compared in true names with GOAL.
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

CLASSES = ("box", "cylinder", "sphere", "container", "other")
PERCEIVED = ("box", "cylinder", "sphere", "container", "other", "merged", "missed", "failed")


def variants():
    """name -> PerceptionConfig: "current" (the defaults), "outline" (no colour split of clusters), "before"
    (neither: kinds by RMS distance, SegmentConfig.split_distance 0)."""
    from tiptop_warp.perception.config import PerceptionConfig

    base = PerceptionConfig()
    outline = dataclasses.replace(base, segment=dataclasses.replace(base.segment, split_distance=0.0))
    before = dataclasses.replace(outline, shape=dataclasses.replace(base.shape, classifier="rms"))
    return {"current": base, "outline": outline, "before": before}


def true_class(spec) -> str:
    if spec.is_container or spec.shape in ("tray", "bowl", "mug", "bin"):
        return "container"
    return spec.shape if spec.shape in ("box", "cylinder", "sphere") else "other"


def true_colour(spec) -> str:
    from tiptop_warp.perception.grounding.attributes import name_lab, srgb_to_lab

    return name_lab(srgb_to_lab(np.asarray(spec.colour, float)))


def prepare(obs, robot, mode: str):
    """(observation with the camera from FK, cloud, table): the stages every variant shares."""
    from tiptop_warp.perception import perceive as P
    from tiptop_warp.perception.cloud import point_cloud
    from tiptop_warp.perception.config import PerceptionConfig
    from tiptop_warp.perception.depth import ground_truth_depth, stereo_depth
    from tiptop_warp.perception.table import fit_table

    config = PerceptionConfig()
    depth = stereo_depth(obs, config.stereo) if mode == "stereo" else ground_truth_depth(obs)
    obs = P._camera_from_fk(obs, robot, P.PerceptionReport(mode))
    cloud = point_cloud(obs, depth, config.cloud, P._robot_spheres(robot, obs, config))
    return obs, cloud, fit_table(cloud, config.table)


def perceive_variant(obs, cloud, table, config, mode: str):
    """perceive_scene's stages after the table, without grasps: (names, fits, attributes, masks) and the error
    text when the fits cannot be separated (SceneModelError) or segmentation finds nothing."""
    from tiptop_warp.perception import perceive as P
    from tiptop_warp.perception.grounding.attributes import describe
    from tiptop_warp.perception.scene_model import object_specs, spec_centre, unique_names
    from tiptop_warp.perception.segment import segment_objects
    from tiptop_warp.perception.types import PerceptionError

    try:
        segments = segment_objects(cloud, table, config.segment)
        segments, fits = P._merged(cloud, segments, table, config, P.camera_view(obs, cloud, segments, table, config))
        if mode == "stereo":
            fits = [P._without_far_fattening(f, obs, config.stereo.block_size) for f in fits]
        attributes = [describe(s.cloud.points, s.cloud.colours, f.kind, f.container, *P._geometry(f))
                      for s, f in zip(segments, fits)]
        names = unique_names([a.describe().replace(" ", "_") for a in attributes])
        masks = P._image_masks(segments, obs.height, obs.width)
        error = ""
        try:
            specs = object_specs(names, fits, attributes, table.height, config.support_margin)
            attributes = [dataclasses.replace(a, centre=tuple(float(c) for c in spec_centre(s)))
                          for a, s in zip(attributes, specs)]
        except PerceptionError as e:
            error = f"{type(e).__name__}: {e}"
        return names, fits, attributes, masks, error
    except PerceptionError as e:
        return [], [], [], [], f"{type(e).__name__}: {e}"


def score(obs, truth, names, fits, attributes, masks, error: str) -> list[dict]:
    """One row per true object in view: class, perceived kind, colour names, splits."""
    ids = obs.instance_ids.ravel()
    owner = {}  # perceived index -> true name of most overlap
    for k, m in enumerate(masks):
        hits = ids[m]
        hits = hits[hits >= 0]
        labels = [obs.instance_names[i] for i in hits if obs.instance_names[i] != "table"]
        owner[k] = max(sorted(set(labels)), key=labels.count) if labels else ""
    covered = np.full(ids.size, -1)
    for k, m in enumerate(masks):
        covered[m] = k
    rows = []
    for spec in truth.objects:
        pix = np.flatnonzero(ids == obs.instance_id(spec.name)) if spec.name in obs.instance_names.values() else []
        if len(pix) <= 50:
            continue
        mine = [k for k, t in owner.items() if t == spec.name]
        row = {"object": spec.name, "class": true_class(spec), "colour_true": true_colour(spec), "split": 0}
        if error and "SceneModelError" in error:
            row |= {"kind": "failed", "colour": ""}
        elif mine:
            k = max(mine, key=lambda j: np.isin(masks[j], pix).sum())
            f = fits[k]
            row |= {"kind": "container" if f.container else f.kind, "colour": attributes[k].colour,
                    "perceived": names[k], "split": len(mine) - 1}
        else:
            c = covered[pix]
            row |= {"kind": "merged" if (c >= 0).mean() > 0.5 else "missed", "colour": ""}
        rows.append(row)
    return rows


def grounded_ok(module, names, attributes, masks, obs) -> str:
    """'ok', or the grounding error / the wrong goal, of the scenario's instruction over the perceived objects."""
    from tiptop_warp.errors import TiptopError
    from tiptop_warp.perception.grounding import ground_instruction

    instruction = getattr(module, "INSTRUCTION", "")
    if not instruction or not names:
        return "no instruction" if not instruction else "nothing perceived"
    ids = obs.instance_ids.ravel()
    truth_of = {}
    for n, m in zip(names, masks):
        hits = ids[m]
        labels = [obs.instance_names[i] for i in hits[hits >= 0] if obs.instance_names[i] != "table"]
        truth_of[n] = max(sorted(set(labels)), key=labels.count) if labels else n
    try:
        g = ground_instruction(instruction, dict(zip(names, attributes)))
    except TiptopError as e:
        return f"{type(e).__name__}: {str(e)[:160]}"
    got = {(truth_of.get(a.obj, a.obj), truth_of.get(a.support, a.support) if a.support != "table" else "table")
           for a in g.atoms}
    want = {tuple(x) for x in module.GOAL}
    return "ok" if got == want else f"wrong goal {sorted(got)} (want {sorted(want)})"


def dump(folder: str, stem: str, obs, truth, table, cloud, config) -> None:
    """Write the segments (world points, colours, the true object each overlaps most) and the table plane."""
    from tiptop_warp.perception.segment import segment_objects

    os.makedirs(folder, exist_ok=True)
    ids = obs.instance_ids.ravel()
    out = {"normal": table.normal, "offset": table.offset, "rgb": obs.rgb[0], "K": obs.K,
           "world_from_cam": obs.world_from_cam, "inliers": table.inliers, "colours": cloud.colours}
    for k, s in enumerate(segment_objects(cloud, table, config.segment)):
        hits = ids[s.cloud.pixels]
        labels = [obs.instance_names[i] for i in hits[hits >= 0] if obs.instance_names[i] != "table"]
        true = max(sorted(set(labels)), key=labels.count) if labels else ""
        spec = truth.object(true) if true in truth.names else None
        out |= {f"p{k}": s.cloud.points, f"c{k}": s.cloud.colours, f"px{k}": s.cloud.pixels,
                f"t{k}": np.array([true, true_class(spec) if spec else "", spec.shape if spec else ""]),
                f"s{k}": np.array(spec.size if spec else ())}
    np.savez_compressed(os.path.join(folder, stem + ".npz"), **out)


def confusion(rows: list[dict]) -> str:
    table = collections.Counter((r["class"], r["kind"]) for r in rows)
    lines = [f"{'true/perceived':18s}" + "".join(f"{p:>10s}" for p in PERCEIVED) + f"{'split':>7s}{'colour':>9s}"]
    for c in CLASSES:
        mine = [r for r in rows if r["class"] == c]
        if not mine:
            continue
        named = [r for r in mine if r["colour"]]
        ok = sum(r["colour"] == r["colour_true"] for r in named)
        lines.append(f"{c:18s}" + "".join(f"{table[(c, p)]:>10d}" for p in PERCEIVED)
                     + f"{sum(r['split'] for r in mine):>7d}{ok:>5d}/{len(named):<3d}")
    right = sum(r["kind"] == r["class"] for r in rows)
    lines.append(f"kind correct {right}/{len(rows)}")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenarios", nargs="*", default=None, help="names in scenarios/ (default: all .py)")
    ap.add_argument("--seeds", nargs="*", type=int, default=[0, 1, 2, 3, 4])
    ap.add_argument("--variants", nargs="*", default=None, help="of VARIANTS (default: all)")
    ap.add_argument("--mode", default="stereo", choices=("stereo", "depth"))
    ap.add_argument("--json", default=None)
    ap.add_argument("--dump", default=None, help="folder: write each scene's object points and truth (.npz) "
                    "of the first variant, for studying fits offline")
    args = ap.parse_args()
    import warp as wp

    wp.config.log_level = wp.LOG_WARNING
    wp.config.quiet = True
    from tiptop_warp.pipeline import photograph
    from tiptop_warp.robot import load_robot
    from tiptop_warp.scenario import build_scenario_scene, known_scenarios, load_scenario

    robot = load_robot("franka_panda")
    names = args.scenarios or [n for n in known_scenarios()
                               if os.path.isfile(os.path.join("scenarios", n + ".py"))]
    configs = variants()
    chosen = args.variants or list(configs)
    rows = {v: [] for v in chosen}
    ground = {v: [] for v in chosen}
    t0 = time.perf_counter()
    for name in names:
        module = load_scenario(name)
        for seed in args.seeds:
            _, obs, truth = photograph(build_scenario_scene(module, seed), robot, getattr(module, "INSTRUCTION", ""))
            obs, cloud, table = prepare(obs, robot, args.mode)
            for v in chosen:
                out = perceive_variant(obs, cloud, table, configs[v], args.mode)
                r = score(obs, truth, *out)
                for x in r:
                    x |= {"scenario": name, "seed": seed}
                rows[v] += r
                if args.dump and v == chosen[0]:
                    dump(args.dump, f"{name}_{seed}", obs, truth, table, cloud, configs[v])
                g = grounded_ok(module, out[0], out[2], out[3], obs) if not out[4] else out[4][:160]
                ground[v].append({"scenario": name, "seed": seed, "result": g})
                wrong = [f"{x['object']}->{x['kind']}" for x in r if x["kind"] != x["class"]]
                print(f"{name} seed {seed} [{v}]: {'ok' if g == 'ok' else g[:120]}"
                      + (f"; kinds {', '.join(wrong)}" if wrong else ""), file=sys.stderr, flush=True)
    print(f"{len(names)} scenarios x seeds {args.seeds}, mode {args.mode}, {time.perf_counter() - t0:.0f} s")
    for v in chosen:
        ok = sum(g["result"] == "ok" for g in ground[v])
        print(f"\n== variant {v}: grounding ok {ok}/{len(ground[v])}")
        print(confusion(rows[v]))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"rows": rows, "grounding": ground}, f, indent=1)


if __name__ == "__main__":
    main()
