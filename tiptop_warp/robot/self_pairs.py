"""Self-collision link pairs that cannot come close, proven so over the joint limits and the gripper range.

MoveIt's setup assistant disables the link pairs that never collided in a few thousand random configurations
(the SRDF's "Never" reason). Here a candidate pair (spheres.json's self_collision_link_pairs) is left out of
self-collision checking only when a proof says that its spheres stay more than `clearance` [m] apart at every
configuration inside the joint limits and every gripper opening in [0, max]: such a pair costs every check
its sphere tests and, where its links always sit a few centimetres apart (link 2 and link 4 of a Panda come
within 4.2 cm), it caps every clearance the checker reports at that distance, yet it can never collide.

Proof (branch and bound). The pair's clearance D depends only on the joints below the two links' deepest
common ancestor (those above it move both rigidly) and, for a finger, on the opening. Over a box of those
values with centre c and half-widths w, D >= D(c) - sum_j L_j w_j - rate * w_open: L_j [m/rad] bounds how fast
the distance between a sphere centre of one link and one of the other changes per radian of joint j (for each
of the two links below the common ancestor, the chain length from joint j's frame to the link's frame plus the
link's farthest sphere centre: the Lipschitz walk of CollisionModel, finger travel taken at the widest opening),
and `rate` is 1/2 per finger link (each finger travels half the opening). A box whose bound exceeds
`clearance` is done; another is split in half across the term that dominates its slack; a box centre at or
below `clearance` refutes the pair (the counterexample). The distances come from the robot's float32 sphere
kernel (Robot.spheres), so SLACK (10 um) is subtracted from every bound.

    python -m tiptop_warp.robot.self_pairs franka_panda   # proves the candidates again, compares with the file
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import time

import numpy as np

CLEARANCE = 0.01  # [m] a pair is left out when proven to stay farther apart than this
SLACK = 1e-5  # [m] float32 rounding of the sphere kernel, subtracted from every bound
MAX_BOXES = 4_000_000  # boxes evaluated per pair before the proof gives up (the pair is kept)
CHUNK = 8192  # configurations per sphere-kernel call


@dataclasses.dataclass(frozen=True)
class PairProof:
    """The outcome of `prove_pair_clearance`.

    Attributes:
        link_a, link_b: the pair, as given; proven: True (the bound holds everywhere), False
            (refuted: `counterexample`), None (gave up after MAX_BOXES boxes).
        boxes: box centres evaluated; clearance [m]: proven, the smallest lower bound over the final boxes
            (> the requested clearance); refuted, the pair's clearance at the counterexample.
        counterexample: refuted, (q [dof] [rad], gripper opening [m]); else None.
    """

    link_a: str
    link_b: str
    proven: bool | None
    boxes: int
    clearance: float
    counterexample: tuple[np.ndarray, float] | None = None


def motion_bounds(robot, a: int, b: int) -> tuple[np.ndarray, float]:
    """(L [dof] [m/rad]: how fast the distance between a sphere centre of link a and one of link b can change
    per radian of each joint, the two links' walks below their deepest common ancestor added (zero for joints
    above it, which move both rigidly); the same bound per metre of gripper opening [m/m]: 1/2 per finger
    link below the common ancestor, 0 when the opening moves neither)."""
    c = robot.collision
    widest = robot.config.gripper_max_opening
    fixed = np.zeros(len(robot.link_names))
    fingers = [robot.tree.joint_names.index(n) for n in robot.config.finger_joints]
    fixed[fingers] = 0.5 * widest  # each finger at its farthest travel: the longest chain
    k = c.common_ancestor(a, b)  # it and the links above it move a and b rigidly together
    L = sum(c.joint_reach(link, c.centre_reach[link], fixed, below=k) for link in (a, b))
    above = c.ancestors[k] if k >= 0 else np.zeros(len(robot.link_names), bool)
    return L, sum(0.5 for link in (a, b) if (c.ancestors[link] & ~above)[fingers].any())


def pair_clearance(robot, q: np.ndarray, opening: np.ndarray, a: int, b: int) -> np.ndarray:
    """Clearance [m] between the spheres of links a and b at configurations q [N, dof] and openings [N] [m],
    shape [N] (the robot's gripper opening is restored afterwards)."""
    c = robot.collision
    ia, ib = np.flatnonzero(c.sphere_link == a), np.flatnonzero(c.sphere_link == b)
    if not len(ia) or not len(ib):
        return np.full(len(q), np.inf)
    ra, rb = c.sphere_radius[ia], c.sphere_radius[ib]
    out = np.empty(len(q))
    keep = robot.gripper_opening
    try:
        for w in np.unique(opening):
            rows = np.flatnonzero(opening == w)
            robot.set_gripper_opening(float(w))
            for k in range(0, len(rows), CHUNK):
                r = rows[k:k + CHUNK]
                x = robot.spheres(q[r], check_limits=False)[..., :3]
                d = np.linalg.norm(x[:, ia, None] - x[:, None, ib], axis=-1) - ra[:, None] - rb[None]
                out[r] = d.min(axis=(1, 2))
    finally:
        robot.set_gripper_opening(keep)
    return out


def prove_pair_clearance(robot, link_a: str, link_b: str, clearance: float = CLEARANCE,
                         max_boxes: int = MAX_BOXES) -> PairProof:
    """Whether the spheres of two links stay more than `clearance` [m] apart over the whole joint box and
    gripper range (module docstring), as a PairProof (link_a, link_b as given)."""
    a, b = robot.link_names.index(link_a), robot.link_names.index(link_b)
    L, rate = motion_bounds(robot, a, b)
    lim = robot.joint_limits
    lower, upper = np.asarray(lim.lower, np.float64), np.asarray(lim.upper, np.float64)
    widest = robot.config.gripper_max_opening
    centre = (0.5 * (lower + upper))[None]
    half = (0.5 * (upper - lower) * (L > 0))[None]
    w_centre = np.array([0.5 * widest])
    w_half = np.array([0.5 * widest if rate > 0 else 0.0])
    boxes, smallest = 0, np.inf
    while len(centre):
        if boxes + len(centre) > max_boxes:
            return PairProof(link_a, link_b, None, boxes, smallest)
        d = pair_clearance(robot, centre, w_centre, a, b)
        boxes += len(centre)
        bad = np.flatnonzero(d <= clearance)
        if len(bad):
            k = bad[np.argmin(d[bad])]
            return PairProof(link_a, link_b, False, boxes, float(d[k]), (centre[k].copy(), float(w_centre[k])))
        terms = np.concatenate([half * L, rate * w_half[:, None]], axis=1)  # [N, dof + 1] slack per term
        bound = d - terms.sum(axis=1) - SLACK
        done = bound > clearance
        if done.any():
            smallest = min(smallest, float(bound[done].min()))
        centre, half, w_centre, w_half, terms = (x[~done] for x in (centre, half, w_centre, w_half, terms))
        centre, half, w_centre, w_half = _split(centre, half, w_centre, w_half, terms.argmax(axis=1))
    return PairProof(link_a, link_b, True, boxes, smallest)


def _split(centre, half, w_centre, w_half, axis):
    """Each box halved across `axis` (a joint column, or dof for the opening): two boxes per box."""
    n, dof = centre.shape
    centre, half = np.repeat(centre, 2, axis=0), np.repeat(half, 2, axis=0)
    w_centre, w_half = np.repeat(w_centre, 2), np.repeat(w_half, 2)
    axis, sign = np.repeat(axis, 2), np.tile([-1.0, 1.0], n)
    j = np.flatnonzero(axis < dof)
    half[j, axis[j]] *= 0.5
    centre[j, axis[j]] += sign[j] * half[j, axis[j]]
    o = np.flatnonzero(axis == dof)
    w_half[o] *= 0.5
    w_centre[o] += sign[o] * w_half[o]
    return centre, half, w_centre, w_half


def never_pairs(robot, candidates: list, clearance: float = CLEARANCE, log=print) -> dict:
    """Proves each candidate pair [[link, link], ...] (spheres.json's self_collision_link_pairs) and returns the
    record spheres.json keeps as "self_collision_never_pairs": the proven pairs, each one's box count, the
    clearance and the method (the loader leaves those pairs out; robots/*/generate_spheres.py writes it)."""
    pairs, boxes = [], []
    for la, lb in candidates:
        t0 = time.perf_counter()
        proof = prove_pair_clearance(robot, la, lb, clearance)
        verdict = {True: "proven", False: "refuted", None: "not proven"}[proof.proven]
        log(f"  {la} - {lb}: {verdict} ({proof.boxes} boxes, {time.perf_counter() - t0:.1f} s, "
            f"{1000 * proof.clearance:.1f} mm)")
        if proof.proven:
            pairs.append([la, lb])
            boxes.append(proof.boxes)
    log(f"{len(pairs)} of {len(candidates)} pairs proven to stay more than {1000 * clearance:g} mm apart")
    return {"clearance_m": clearance, "method": "tiptop_warp.robot.self_pairs: branch and bound over the joint "
            "limits and the gripper range", "pairs": pairs, "boxes": boxes}


def main() -> None:
    from tiptop_warp.robot import load_robot  # noqa: PLC0415

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("robot", help="robot name, e.g. franka_panda")
    ap.add_argument("--clearance", type=float, default=CLEARANCE, help="proven clearance [m] (default 0.01)")
    args = ap.parse_args()
    robot = load_robot(args.robot, device="cpu")
    with open(robot.config.spheres_path) as f:
        candidates = json.load(f)["self_collision_link_pairs"]
    record = never_pairs(robot, candidates, args.clearance)
    with open(robot.config.spheres_path) as f:
        listed = json.load(f).get("self_collision_never_pairs", {}).get("pairs", [])
    print("the file lists the same pairs" if listed == record["pairs"] else
          f"the file lists {len(listed)} pairs: run generate_spheres.py to record these")


if __name__ == "__main__":
    main()
