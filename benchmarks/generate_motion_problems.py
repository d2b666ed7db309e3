"""Write a MoveIt-format motion problem set (MotionBenchMaker layout) for the Franka Panda.

    python benchmarks/generate_motion_problems.py [--out benchmarks/motion_problems] [--seed 0]
        [--only box,cage] [--table-pick 40] [--shelf 35] [--cage 35] [--box 25] [--table-under-pick 25]
        [--bookshelf-tall 25]

Six randomized scene families after MotionBenchMaker's (Chamzas et al., RA-L 2022), every obstacle in the
robot base frame (panda_link0):
- table_pick: a table in front of the robot with 3-6 boxes and cylinders on it; start and goal are
  top-down pre-grasp poses above two different objects (or above free table space).
- shelf: a shelf (two sides, back, 3 boards) on the table, randomly placed and turned; start and goal have
  the gripper pointing into two different compartments.
- cage: a cage of posts and bars on the table; one end has the gripper inside the cage, the other beside it.
- box: an open-top box on the table; one end reaches top-down into it, the other is beside it.
- table_under_pick: a raised table top on legs; one end reaches in under it gripper-forward, the other picks
  top-down from its surface.
- bookshelf_tall: a tall, narrow shelf of thin boards (five levels, sometimes a divider); both ends point
  into compartments.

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
from tiptop_warp.planning.motion import CollisionChecker, plan_motion
from tiptop_warp.planning.moveit_yaml import dump_motion_plan_request, dump_planning_scene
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


def shelf_boxes(centre: np.ndarray, R: np.ndarray, depth: float, width: float, levels: list, t: float) -> list:
    """Boards at `levels` [m], two sides and a back of a shelf whose centre line starts at `centre`, turned
    by R (depth along its local x, width along y), boards and walls `t` thick."""
    top = levels[-1]

    def part(name, local, size):
        return Box(name, pose(centre + R @ np.asarray(local), R), size)

    return ([part(f"board{k}", [0.0, 0.0, z - t / 2], [depth, width, t]) for k, z in enumerate(levels)]
            + [part("side_left", [0.0, width / 2 + t / 2, top / 2], [depth, t, top]),
               part("side_right", [0.0, -width / 2 - t / 2, top / 2], [depth, t, top]),
               part("back", [depth / 2 + t / 2, 0.0, top / 2], [t, width + 2 * t, top])])


def compartment_target(rng, centre, R, depth, width, levels, x_margins, y_margin, z_margins) -> np.ndarray:
    """A gripper-forward TCP pose (rolled 90 degrees half the time) in a random compartment of a shelf, at
    least the margins [m] from its front / back, sides and bottom / top boards."""
    k = rng.integers(len(levels) - 1)
    lo, hi = levels[k], levels[k + 1]
    local = [rng.uniform(-depth / 2 + x_margins[0], depth / 2 - x_margins[1]),
             rng.uniform(-width / 2 + y_margin, width / 2 - y_margin),
             rng.uniform(lo + z_margins[0], hi - z_margins[1])]
    roll = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]]) if rng.random() < 0.5 else np.eye(3)
    return pose(centre + R @ np.asarray(local), R @ FORWARD @ roll)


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
    obstacles = [table(top=0.0), *shelf_boxes(centre, R, depth, width, levels, t)]

    def target(rng):
        return compartment_target(rng, centre, R, depth, width, levels, (0.05, 0.08), 0.1, (0.07, 0.1))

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


def box(rng):
    """An open-top box on the table (MotionBenchMaker's "box"): one end reaches top-down into it."""
    c = np.array([rng.uniform(0.45, 0.62), rng.uniform(-0.25, 0.25)])
    sx, sy, h, t = rng.uniform(0.22, 0.32), rng.uniform(0.22, 0.34), rng.uniform(0.12, 0.22), 0.015
    yaw = rng.uniform(-0.6, 0.6)
    R = rot_z(yaw)

    def part(name, local, size):
        return Box(name, pose([*c, 0.0] + R @ np.asarray(local), R), size)

    obstacles = [table(), part("box_floor", [0.0, 0.0, t / 2], [sx, sy, t])]
    obstacles += [part(f"box_wall_x{s:+d}", [s * (sx - t) / 2, 0.0, h / 2], [t, sy, h]) for s in (-1, 1)]
    obstacles += [part(f"box_wall_y{s:+d}", [0.0, s * (sy - t) / 2, h / 2], [sx - 2 * t, t, h]) for s in (-1, 1)]

    def inside(rng):
        local = [rng.uniform(-0.2, 0.2) * sx, rng.uniform(-0.2, 0.2) * sy, rng.uniform(0.04, h - 0.02)]
        return pose([*c, 0.0] + R @ np.asarray(local), rot_z(yaw + rng.choice([0.0, np.pi / 2])) @ TOP_DOWN)

    def outside(rng):
        side = rng.choice([-1, 1])
        p = [rng.uniform(0.35, 0.7), c[1] + side * (max(sx, sy) / 2 + rng.uniform(0.12, 0.25)),
             rng.uniform(0.05, 0.35)]
        return pose(p, rot_z(rng.uniform(-np.pi / 2, np.pi / 2)) @ TOP_DOWN)

    return PlanningWorld(tuple(obstacles)), inside, outside


def table_under_pick(rng):
    """A raised table top on four legs (MotionBenchMaker's "table_under_pick"): one end reaches in under it
    with the gripper forward, the other picks top-down from its surface."""
    x0, x1 = rng.uniform(0.4, 0.5), rng.uniform(0.8, 0.95)
    w, top, t, leg = rng.uniform(0.6, 0.9), rng.uniform(0.3, 0.42), 0.03, 0.04
    y = rng.uniform(-0.15, 0.15)
    obstacles = [table(), Box("raised_top", pose([(x0 + x1) / 2, y, top - t / 2]), [x1 - x0, w, t])]
    obstacles += [Box(f"leg{k}", pose([x, y + s * (w / 2 - leg / 2), (top - t) / 2]), [leg, leg, top - t])
                  for k, (x, s) in enumerate((x, s) for x in (x0 + leg / 2, x1 - leg / 2) for s in (-1, 1))]

    def under(rng):
        p = [rng.uniform(x0 + 0.02, x0 + 0.15), y + rng.uniform(-0.25, 0.25) * w, rng.uniform(0.08, top - t - 0.09)]
        roll = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]]) if rng.random() < 0.5 else np.eye(3)
        return pose(p, FORWARD @ roll)

    def above(rng):
        p = [rng.uniform(x0 + 0.05, min(x1, 0.75)), y + rng.uniform(-0.35, 0.35) * w, top + rng.uniform(0.05, 0.2)]
        return pose(p, rot_z(rng.uniform(-np.pi / 2, np.pi / 2)) @ TOP_DOWN)

    return PlanningWorld(tuple(obstacles)), under, above


def bookshelf_tall(rng):
    """A tall, narrow bookshelf of thin boards (MotionBenchMaker's "bookshelf_tall"): both ends point into
    compartments (each on a random level)."""
    yaw = rng.uniform(-0.6, 0.6)
    dist, depth, width, t = rng.uniform(0.5, 0.62), 0.26, rng.uniform(0.45, 0.65), 0.012
    levels = [rng.uniform(0.0, 0.08)]
    for _ in range(4):
        levels.append(levels[-1] + rng.uniform(0.22, 0.28))
    R = rot_z(yaw)
    centre = R @ np.array([dist + depth / 2, rng.uniform(-0.2, 0.2), 0.0])
    obstacles = [table(), *shelf_boxes(centre, R, depth, width, levels, t)]
    if rng.random() < 0.5:  # a divider in one level
        k = rng.integers(len(levels) - 1)
        y = rng.uniform(-0.15, 0.15) * width
        obstacles.append(Box("divider", pose(centre + R @ np.array([0.0, y, (levels[k] + levels[k + 1]) / 2]), R),
                             [depth, t, levels[k + 1] - levels[k]]))

    def target(rng):
        return compartment_target(rng, centre, R, depth, width, levels, (0.04, 0.1), 0.08, (0.07, 0.09))

    return PlanningWorld(tuple(obstacles)), target, target


FAMILIES = {"table_pick": table_pick, "shelf": shelf, "cage": cage, "box": box,
            "table_under_pick": table_under_pick, "bookshelf_tall": bookshelf_tall}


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


COUNTS = {"table_pick": 40, "shelf": 35, "cage": 35, "box": 25, "table_under_pick": 25, "bookshelf_tall": 25}
"""Problems per family in the shipped set."""


def write_family(robot, out: str, family: str, count: int, seed: int) -> list[dict]:
    """Generate `count` problems of one family into out/<family>/; their index entries."""
    folder = os.path.join(out, family)
    os.makedirs(folder, exist_ok=True)
    rng = np.random.default_rng([seed, list(FAMILIES).index(family)])  # independent of the other families
    entries, k = [], 0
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
        entries.append({"name": f"{family}/{k:04d}", "family": family, "scene": f"{family}/{scene}",
                        "request": f"{family}/{request}", "obstacles": len(world.obstacles)})
        print(f"{family} {k}/{count}: {len(world.obstacles)} obstacles", file=sys.stderr)
    return entries


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "motion_problems"))
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--only", default="", help="comma-separated families to (re)generate; the index keeps the "
                    "others' entries")
    for fam, n in COUNTS.items():
        ap.add_argument(f"--{fam.replace('_', '-')}", type=int, default=n, help=f"number of {fam} problems (default {n})")
    args = ap.parse_args(argv)
    only = [f for f in args.only.split(",") if f] or list(FAMILIES)
    unknown = sorted(set(only) - set(FAMILIES))
    if unknown:
        ap.error(f"unknown families {unknown}; known: {', '.join(FAMILIES)}")
    import warp as wp

    wp.config.quiet = True
    robot = load_robot("franka_panda")
    index_path = os.path.join(args.out, "index.yaml")
    kept = []
    if set(only) != set(FAMILIES) and os.path.exists(index_path):
        with open(index_path) as f:
            kept = [p for p in yaml.safe_load(f)["problems"] if p["family"] not in only]
    made = {f: write_family(robot, args.out, f, getattr(args, f), args.seed) for f in only}
    index = [p for f in FAMILIES for p in (made[f] if f in made else [q for q in kept if q["family"] == f])]
    with open(index_path, "w") as f:
        yaml.safe_dump({"robot": "franka_panda", "seed": args.seed, "margin": MARGIN, "problems": index}, f,
                       sort_keys=False, default_flow_style=None, width=120)
    print(f"wrote {len(index)} problems to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
