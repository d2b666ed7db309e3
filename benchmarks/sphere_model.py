"""Two sphere models of the robot side by side: which published endpoints they reject, and checker speed.

    python benchmarks/sphere_model.py endpoints DIR [--old SPHERES.json] [--opening M] [--mesh]
    python benchmarks/sphere_model.py checker DIR [--old SPHERES.json] [--every 50] [--repeats 3]
    python benchmarks/sphere_model.py planners DIR --planner rrtc|trajopt [--every 10] [--offset 0]

`endpoints` counts, per family, the start and goal configurations of a MotionBenchMaker folder whose clearance
under each model is <= 0 (in collision) and < -10 mm (beyond plan_motion's repair threshold); with --mesh also
the clearance of points sampled on the URDF's collision meshes (4000 per geometry, plus its vertices), the
reference the models approximate. --opening overrides the gripper opening the request sets [m] (the published
requests hold each finger at 0.065 m: an opening of 0.13 m, beyond the Panda's 0.08 m, which the loader clamps).
`checker` times exact clearances, validity and edge checks of random configurations in every --every-th scene,
both models in the same run. `planners` runs motion-bench problems (every --every-th from --offset) with each
model, for trajopt also with its link broadphase off (the per-sphere kernels), interleaved problem by problem,
and prints success, the median time per timed trajectory and the median per-problem time ratio to the old
model. --old defaults to the spheres.json of the repository's first commit that has one
(read with git), the current model is robots/franka_panda/spheres.json.
"""

import argparse
import collections
import dataclasses
import os
import subprocess
import tempfile
import time

import numpy as np
import trimesh

from tiptop_warp.planning.motion import reference
from tiptop_warp.planning.motion.bench import find_problems, load_problem
from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.robot import load_config
from tiptop_warp.robot.model import Robot

REPAIR = 0.01  # [m] plan_motion repairs endpoints that penetrate less than this


def old_spheres(path: str | None) -> str:
    """The old model's file: `path`, or the spheres.json of the commit before the 178-sphere model (git)."""
    if path:
        return path
    rel = "robots/franka_panda/spheres.json"
    rev = subprocess.run(["git", "log", "--format=%H", "-S", '"fine_links"', "--", rel], capture_output=True,
                         text=True, check=True).stdout.split()[-1]
    text = subprocess.run(["git", "show", f"{rev}~1:{rel}"], capture_output=True, text=True, check=True).stdout
    f = tempfile.NamedTemporaryFile("w", suffix=".json", delete=False)
    f.write(text)
    f.close()
    return f.name


def robots(old: str) -> dict:
    cfg = load_config("franka_panda")
    return {"old": Robot(dataclasses.replace(cfg, spheres_path=old)), "new": Robot(cfg)}


def mesh_points(robot) -> dict[int, np.ndarray]:
    """Per link index, points on its collision geometry in the link frame (seeded surface samples, vertices)."""
    out = {}
    for li, name in enumerate(robot.link_names):
        pts = []
        for g in robot.tree.collisions.get(name, []):
            if g.kind == "mesh":
                m = trimesh.load(g.mesh_path, force="mesh")
                m.apply_transform(g.link_from_geom)
            elif g.kind == "box":
                m = trimesh.creation.box(extents=g.size, transform=g.link_from_geom)
            else:
                continue
            pts += [trimesh.sample.sample_surface(m, 4000, seed=0)[0], m.vertices]
        if pts:
            out[li] = np.concatenate(pts)
    return out


def mesh_clearance(robot, world, q, points) -> float:
    T = robot.fk(q, check_limits=False)[0]
    return min(float(reference._sdf(o, p @ T[li][:3, :3].T + T[li][:3, 3]).min())
               for li, p in points.items() for o in world.obstacles)


def endpoints(args) -> None:
    models = robots(old_spheres(args.old))
    points = mesh_points(models["new"]) if args.mesh else None
    count = collections.defaultdict(collections.Counter)
    for prob in find_problems(args.folder):
        family = prob["name"].split(os.sep)[0]
        for name, robot in models.items():
            world, qs, qg = load_problem(robot, prob)
            if args.opening is not None:  # set past the planning model's range on purpose (see the docstring)
                robot._gripper_opening = args.opening
                robot.arrays.link_q_fixed.assign(robot.joint_fixed_values().astype(np.float32))
            c = CollisionChecker(robot, world).clearance(np.stack([qs, qg]))
            count[family][f"{name} <= 0"] += int((c <= 0).sum())
            count[family][f"{name} < -10 mm"] += int((c < -REPAIR).sum())
            if points is not None and name == "new":
                m = np.array([mesh_clearance(robot, world, q, points) for q in (qs, qg)])
                count[family]["mesh <= 0"] += int((m <= 0).sum())
                count[family]["new <= 0, mesh free"] += int(((c <= 0) & (m > 0)).sum())
            count[family]["endpoints"] += 2 if name == "new" else 0
    total = collections.Counter()
    for c in count.values():
        total.update(c)  # keeps zero counts, unlike +
    for family, c in sorted(count.items()) + [("total", total)]:
        print(f"{family:24s} " + "  ".join(f"{k}: {v}" for k, v in sorted(c.items())))
    print({n: r.collision.sphere_count for n, r in models.items()}, "spheres")


def checker(args) -> None:
    models = robots(old_spheres(args.old))
    rng = np.random.default_rng(0)
    lim = models["new"].joint_limits
    Q = rng.uniform(lim.lower, lim.upper, (4096, 7))
    A, B = rng.uniform(lim.lower, lim.upper, (2, 256, 7))
    B = A + 0.2 * (B - A)
    times = {n: collections.Counter() for n in models}
    for _ in range(args.repeats):
        for prob in find_problems(args.folder)[::args.every]:
            for name, robot in models.items():
                ch = CollisionChecker(robot, load_problem(robot, prob)[0])
                ch.valid(Q[:8])
                for what, fn in (("clearance", lambda ch=ch: ch.clearance(Q)), ("valid", lambda ch=ch: ch.valid(Q)),
                                 ("edges", lambda ch=ch: ch.edges_valid(A, B))):
                    t = time.perf_counter()
                    fn()
                    times[name][what] += time.perf_counter() - t
    for name, robot in models.items():
        print(f"{name}: {robot.collision.sphere_count} spheres, " +
              ", ".join(f"{k} {v:.3f} s" for k, v in times[name].items()))
    print("new / old: " + ", ".join(f"{k} {times['new'][k] / times['old'][k]:.2f}" for k in times["new"]))


def planners(args) -> None:
    from tiptop_warp.planning.motion.bench import run_problem

    models = robots(old_spheres(args.old))
    variants = {"old": (models["old"], False), "new": (models["new"], True)}
    if args.planner == "trajopt":  # a robot per variant: the planner keeps its optimizer per robot
        variants = {"old, per-sphere kernels": (models["old"], False),
                    "new, per-sphere kernels": (models["new"], False),
                    "new, link broadphase": (Robot(load_config("franka_panda")), True)}
    probs = find_problems(args.folder)[args.offset::args.every]
    recs = {k: [] for k in variants}
    for warm in (True, False):
        for prob in probs[:1] if warm else probs:
            for name, (robot, broadphase) in variants.items():
                options = {"link_broadphase": broadphase} if args.planner == "trajopt" else None
                rec = run_problem(robot, prob, planner=args.planner, time_budget=5.0, seed=0, margin=0.0,
                                  options=options)
                if not warm:
                    recs[name].append(rec)
    base = recs[next(iter(recs))]
    for name, rs in recs.items():
        t = np.array([r["total_time"] for r in rs if r["success"]])
        ratio = np.median([b["total_time"] / a["total_time"] for a, b in zip(base, rs)
                           if a["success"] and b["success"]])
        fails = collections.Counter(r["error"] for r in rs if not r["success"])
        print(f"{name}: {len(t)}/{len(rs)} solved, median {1000 * np.median(t):.1f} ms per timed trajectory, "
              f"time / old median {ratio:.2f}; failures {dict(fails)}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["endpoints", "checker", "planners"])
    p.add_argument("folder", help="a MotionBenchMaker folder (scene/request pairs, or one folder per family)")
    p.add_argument("--old", help="the old model's spheres.json (default: from git history)")
    p.add_argument("--opening", type=float, help="gripper opening [m] instead of the request's (endpoints)")
    p.add_argument("--mesh", action="store_true", help="also count against the collision meshes (endpoints)")
    p.add_argument("--every", type=int, default=50, help="every n-th scene (checker, planners)")
    p.add_argument("--repeats", type=int, default=3, help="passes over the scenes (checker)")
    p.add_argument("--planner", default="rrtc", choices=["rrtc", "trajopt", "auto"], help="planner (planners)")
    p.add_argument("--offset", type=int, default=0, help="first problem (planners)")
    args = p.parse_args()
    {"endpoints": endpoints, "checker": checker, "planners": planners}[args.what](args)


if __name__ == "__main__":
    main()
