"""Write a MoveIt-format motion problem set (MotionBenchMaker layout) for the Franka Panda.

    python benchmarks/generate_motion_problems.py [--out benchmarks/motion_problems] [--seed 0]
        [--table-pick 40] [--shelf 35] [--cage 35]

Three randomized scene families, every obstacle in the robot base frame (panda_link0):
- table_pick: a table in front of the robot with 3-6 boxes and cylinders on it; start and goal are
  top-down pre-grasp poses above two different objects (or above free table space).
- shelf: a shelf (two sides, back, 3 boards) on the table, randomly placed and turned; start and goal have
  the gripper pointing into two different compartments.
- cage: a cage of posts and bars on the table; one end has the gripper inside the cage, the other beside it.

Start and goal are IK solutions (restarts seeded near the home configuration) of reachable TCP poses, kept
only if they are collision-free with a 1 cm margin, if the straight joint-space line between them is in
collision (every problem needs planning) and if RRT-Connect with a seed the benchmark does not use solves it
within 10 s (every problem is known feasible). Files: <family>/sceneNNNN.yaml and requestNNNN.yaml, plus
index.yaml listing the problems.
"""

from __future__ import annotations

import argparse
import os
import sys

import numpy as np
import yaml

from tiptop_warp.errors import MotionPlanningError
from tiptop_warp.planning.moveit_yaml import dump_motion_plan_request, dump_planning_scene
from tiptop_warp.planning.motion import CollisionChecker, plan_motion
from tiptop_warp.planning.world import Box, Cylinder, PlanningWorld
from tiptop_warp.robot import load_robot

TOP_DOWN = np.diag([1.0, -1.0, -1.0])  # TCP z down
FORWARD = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])  # TCP z along world +x
MARGIN = 0.01  # [m] clearance of the start and goal configurations
VERIFY_SEED = 1_000_003  # RRT-Connect seed of the feasibility check (benchmarks use small seeds)


def rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def pose(p, R=np.eye(3)) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def table(x0=0.25, x1=1.05, width=1.4, top=0.0) -> Box:
    return Box("table", pose([(x0 + x1) / 2, 0.0, top - 0.025]), [x1 - x0, width, 0.05])


# ---------------------------------------------------------------------------- scene families
def table_pick(rng):
    obstacles, tops = [table()], []
    for k in range(rng.integers(3, 7)):
        for _ in range(50):
            xy = np.array([rng.uniform(0.35, 0.75), rng.uniform(-0.45, 0.45)])
            if all(np.linalg.norm(xy - t[:2]) > 0.16 for t in tops):
                break
        h = rng.uniform(0.05, 0.25)
        if rng.random() < 0.5:
            size = [rng.uniform(0.04, 0.12), rng.uniform(0.04, 0.12), h]
            obstacles.append(Box(f"box{k}", pose([*xy, h / 2], rot_z(rng.uniform(-np.pi, np.pi))), size))
        else:
            obstacles.append(Cylinder(f"cylinder{k}", pose([*xy, h / 2]), radius=rng.uniform(0.02, 0.06), height=h))
        tops.append(np.array([*xy, h]))

    def target(rng):
        if rng.random() < 0.8:
            t = tops[rng.integers(len(tops))]
            p = t + [0.0, 0.0, rng.uniform(0.03, 0.12)]
        else:
            p = np.array([rng.uniform(0.35, 0.75), rng.uniform(-0.45, 0.45), rng.uniform(0.05, 0.3)])
        return pose(p, rot_z(rng.uniform(-np.pi / 2, np.pi / 2)) @ TOP_DOWN)

    return PlanningWorld(tuple(obstacles)), target, target


def shelf(rng):
    yaw = rng.uniform(-0.5, 0.5)
    dist, depth, width = rng.uniform(0.55, 0.7), 0.3, rng.uniform(0.6, 0.9)
    levels = [rng.uniform(0.0, 0.12)]
    for _ in range(2):
        levels.append(levels[-1] + rng.uniform(0.28, 0.38))
    t, R = 0.02, rot_z(yaw)
    centre = R @ np.array([dist + depth / 2, rng.uniform(-0.15, 0.15), 0.0])
    top = levels[-1]

    def part(name, local, size):
        return Box(name, pose(centre + R @ np.asarray(local), R), size)

    obstacles = [table(top=0.0)]
    obstacles += [part(f"board{k}", [0.0, 0.0, z - t / 2], [depth, width, t]) for k, z in enumerate(levels)]
    obstacles += [part("side_left", [0.0, width / 2 + t / 2, top / 2], [depth, t, top]),
                  part("side_right", [0.0, -width / 2 - t / 2, top / 2], [depth, t, top]),
                  part("back", [depth / 2 + t / 2, 0.0, top / 2], [t, width + 2 * t, top])]

    def target(rng):
        k = rng.integers(len(levels) - 1)
        lo, hi = levels[k], levels[k + 1]
        local = [rng.uniform(-depth / 2 + 0.05, depth / 2 - 0.08), rng.uniform(-width / 2 + 0.1, width / 2 - 0.1),
                 rng.uniform(lo + 0.07, hi - 0.1)]
        roll = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]]) if rng.random() < 0.5 else np.eye(3)
        return pose(centre + R @ np.asarray(local), R @ FORWARD @ roll)

    return PlanningWorld(tuple(obstacles)), target, target


def cage(rng):
    c = np.array([rng.uniform(0.45, 0.6), rng.uniform(-0.2, 0.2)])
    sx, sy, h = rng.uniform(0.3, 0.42), rng.uniform(0.3, 0.45), rng.uniform(0.35, 0.5)
    b = 0.025  # bar thickness
    obstacles = [table()]
    corners = [(i, j) for i in (-1, 1) for j in (-1, 1)]
    for k, (i, j) in enumerate(corners):
        obstacles.append(Box(f"post{k}", pose([c[0] + i * sx / 2, c[1] + j * sy / 2, h / 2]), [b, b, h]))
    heights = [h] + ([rng.uniform(0.35, 0.65) * h] if rng.random() < 0.7 else [])
    for z in heights:
        for s in (-1, 1):
            obstacles.append(Box(f"bar_x{s:+d}_{z:.2f}", pose([c[0], c[1] + s * sy / 2, z]), [sx + b, b, b]))
            if rng.random() < 0.75 or z == h:
                obstacles.append(Box(f"bar_y{s:+d}_{z:.2f}", pose([c[0] + s * sx / 2, c[1], z]), [b, sy + b, b]))
    if rng.random() < 0.5:  # half a roof
        s = rng.choice([-1, 1])
        obstacles.append(Box("roof", pose([c[0] + s * sx / 4, c[1], h + b]), [sx / 2 + b, sy + b, 0.01]))

    def inside(rng):
        p = [c[0] + rng.uniform(-0.3, 0.3) * sx, c[1] + rng.uniform(-0.3, 0.3) * sy, rng.uniform(0.08, h - 0.12)]
        return pose(p, rot_z(rng.uniform(-np.pi / 2, np.pi / 2)) @ TOP_DOWN)

    def outside(rng):
        side = rng.choice([-1, 1])
        p = [rng.uniform(0.35, 0.7), c[1] + side * (sy / 2 + rng.uniform(0.12, 0.25)), rng.uniform(0.05, 0.35)]
        return pose(p, rot_z(rng.uniform(-np.pi / 2, np.pi / 2)) @ TOP_DOWN)

    return PlanningWorld(tuple(obstacles)), inside, outside


FAMILIES = {"table_pick": table_pick, "shelf": shelf, "cage": cage}


# ---------------------------------------------------------------------------- problems
def solve_ik(robot, checker, T, rng) -> np.ndarray | None:
    home = np.asarray(robot.config.q_home)
    res = robot.ik(T, num_seeds=24, q_init=home, seed=int(rng.integers(1 << 30)))
    if not res.success[0]:
        return None
    q = res.q[0]
    return q if checker.valid(q)[0] else None


def make_problem(robot, family: str, rng, tries: int = 40):
    """(world, q_start, q_goal) or None after `tries` failed start/goal draws."""
    world, draw_a, draw_b = FAMILIES[family](rng)
    checker = CollisionChecker(robot, world, margin=MARGIN)
    strict = CollisionChecker(robot, world)
    for _ in range(tries):
        a, b = (draw_a, draw_b) if rng.random() < 0.5 else (draw_b, draw_a)
        qs = solve_ik(robot, checker, a(rng), rng)
        qg = solve_ik(robot, checker, b(rng), rng) if qs is not None else None
        if qs is None or qg is None or np.abs(qs - qg).max() < 0.3:
            continue
        if strict.edges_valid(qs[None], qg[None])[0]:
            continue  # trivial: the straight line is free
        try:
            plan_motion(robot, world, qs, qg, planner="rrtc", time_budget=10.0, seed=VERIFY_SEED, checker=strict)
        except MotionPlanningError:
            continue
        return world, qs, qg
    return None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "motion_problems"))
    ap.add_argument("--seed", type=int, default=0)
    for fam, n in (("table-pick", 40), ("shelf", 35), ("cage", 35)):
        ap.add_argument(f"--{fam}", type=int, default=n, help=f"number of {fam} problems (default {n})")
    args = ap.parse_args(argv)
    import warp as wp

    wp.config.quiet = True
    robot = load_robot("franka_panda")
    index = []
    counts = {"table_pick": args.table_pick, "shelf": args.shelf, "cage": args.cage}
    for f_i, (family, count) in enumerate(counts.items()):
        folder = os.path.join(args.out, family)
        os.makedirs(folder, exist_ok=True)
        rng = np.random.default_rng([args.seed, f_i])
        k = 0
        while k < count:
            made = make_problem(robot, family, rng)
            if made is None:
                continue
            world, qs, qg = made
            k += 1
            scene, request = f"scene{k:04d}.yaml", f"request{k:04d}.yaml"
            with open(os.path.join(folder, scene), "w") as f:
                f.write(dump_planning_scene(world, name=f"{family}_{k:04d}"))
            with open(os.path.join(folder, request), "w") as f:
                f.write(dump_motion_plan_request(robot, qs, qg))
            index.append({"name": f"{family}/{k:04d}", "family": family, "scene": f"{family}/{scene}",
                          "request": f"{family}/{request}", "obstacles": len(world.obstacles)})
            print(f"{family} {k}/{count}: {len(world.obstacles)} obstacles", file=sys.stderr)
    with open(os.path.join(args.out, "index.yaml"), "w") as f:
        yaml.safe_dump({"robot": "franka_panda", "seed": args.seed, "margin": MARGIN, "problems": index}, f,
                       sort_keys=False, default_flow_style=None, width=120)
    print(f"wrote {len(index)} problems to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
