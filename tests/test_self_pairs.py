"""The self-collision pairs proven never to come close (tiptop_warp/robot/self_pairs.py): the file's claim
against pytorch-kinematics at random configurations and openings, the proofs run again, the motion bound the
proofs rest on against finite motions, a pair that can touch refuted with a real counterexample, and the
collision model leaving exactly the proven pairs out."""

import json

import numpy as np
import pytest
import pytorch_kinematics as pk
import torch

from tiptop_warp.robot.self_pairs import motion_bounds, pair_clearance, prove_pair_clearance


@pytest.fixture(scope="module")
def doc(robot_cpu):
    with open(robot_cpu.config.spheres_path) as f:
        return json.load(f)


@pytest.fixture(scope="module")
def never(doc):
    return doc["self_collision_never_pairs"]


def _random(robot, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """n configurations uniform in the joint limits and openings uniform in [0, max] [m]."""
    rng = np.random.default_rng(seed)
    lim = robot.joint_limits
    q = rng.uniform(lim.lower, lim.upper, size=(n, robot.dof))
    return q, rng.uniform(0.0, robot.config.gripper_max_opening, n)


def _pk_poses(robot, q: np.ndarray, opening: np.ndarray) -> dict:
    """Link name -> world poses [N, 4, 4] from pytorch-kinematics (float64), each finger at half the opening."""
    with open(robot.config.urdf_path, "rb") as f:
        chain = pk.build_chain_from_urdf(f.read()).to(dtype=torch.float64)
    names = chain.get_joint_parameter_names()
    th = np.stack([q[:, robot.joint_names.index(n)] if n in robot.joint_names else 0.5 * opening for n in names], 1)
    return {k: v.get_matrix().numpy() for k, v in chain.forward_kinematics(torch.tensor(th)).items()}


def _pk_clearance(robot, poses: dict, a: str, b: str) -> np.ndarray:
    """Clearance [m] between the spheres of links a and b at `_pk_poses` poses."""
    c = robot.collision
    out = []
    for link in (a, b):
        T = poses[link]
        rows = np.flatnonzero(c.sphere_link == robot.link_names.index(link))
        out.append((np.einsum("nij,sj->nsi", T[:, :3, :3], c.sphere_local[rows]) + T[:, None, :3, 3],
                    c.sphere_radius[rows]))
    (xa, ra), (xb, rb) = out
    return (np.linalg.norm(xa[:, :, None] - xb[:, None], axis=-1) - ra[:, None] - rb[None]).min(axis=(1, 2))


def test_the_never_pairs_stay_apart_at_random_configurations(robot_cpu, never):
    """Every listed pair keeps more than the file's clearance (1 cm) at 4000 random configurations and openings,
    measured with pytorch-kinematics: the proof's claim, checked by an independent kinematics."""
    assert never["clearance_m"] == pytest.approx(0.01) and len(never["pairs"]) >= 10
    poses = _pk_poses(robot_cpu, *_random(robot_cpu, 4000, 1))
    for a, b in never["pairs"]:
        assert _pk_clearance(robot_cpu, poses, a, b).min() > never["clearance_m"], (a, b)


def test_the_proofs_of_the_never_pairs_hold(robot_cpu, doc, never):
    """Run again, each listed pair's proof succeeds with the recorded number of boxes, and every candidate
    that is not listed is refuted or not proven: the list is exactly what the prover says."""
    listed = {frozenset(p): k for p, k in zip(map(tuple, never["pairs"]), never["boxes"])}
    for a, b in doc["self_collision_link_pairs"]:
        proof = prove_pair_clearance(robot_cpu, a, b, never["clearance_m"])
        key = frozenset((a, b))
        assert bool(proof.proven) == (key in listed), (a, b, proof.proven)
        if proof.proven:
            assert proof.boxes == listed[key] and proof.clearance > never["clearance_m"]


def test_the_motion_bound_holds_for_finite_motions(robot_cpu, never):
    """The bound each proof rests on: |D(q') - D(q)| <= sum_j L_j |q'_j - q_j| + rate |w' - w| for the pair's
    clearance D, at random pairs of nearby configurations (motions up to 0.3 rad per joint) and openings (5 levels)."""
    rng = np.random.default_rng(3)
    lim = robot_cpu.joint_limits
    for a, b in never["pairs"][::3] + [["panda_link0", "panda_hand"], ["panda_link5", "panda_leftfinger"]]:
        ia, ib = robot_cpu.link_names.index(a), robot_cpu.link_names.index(b)
        L, rate = motion_bounds(robot_cpu, ia, ib)
        q, _ = _random(robot_cpu, 400, int(rng.integers(1 << 30)))
        q2 = np.clip(q + rng.uniform(-0.3, 0.3, q.shape), lim.lower, lim.upper)
        w, w2 = (rng.choice(np.linspace(0.0, robot_cpu.config.gripper_max_opening, 5), 400) for _ in range(2))
        change = np.abs(pair_clearance(robot_cpu, q2, w2, ia, ib) - pair_clearance(robot_cpu, q, w, ia, ib))
        assert (change <= np.abs(q2 - q) @ L + rate * np.abs(w2 - w) + 1e-5).all(), (a, b)


def test_a_pair_that_can_touch_is_refuted_by_a_real_counterexample(robot_cpu):
    """The hand can reach the base: the proof returns a configuration inside the limits where their spheres
    come within 1 cm, and pytorch-kinematics agrees at that configuration."""
    proof = prove_pair_clearance(robot_cpu, "panda_link0", "panda_hand")
    assert proof.proven is False
    q, w = proof.counterexample
    lim = robot_cpu.joint_limits
    assert (q >= lim.lower).all() and (q <= lim.upper).all()
    got = _pk_clearance(robot_cpu, _pk_poses(robot_cpu, q[None], np.array([w])), "panda_link0", "panda_hand")[0]
    assert got == pytest.approx(proof.clearance, abs=1e-5) and got <= 0.01


def test_the_collision_model_leaves_out_exactly_the_proven_pairs(robot_cpu, doc, never):
    """The model's self-collision link pairs are the candidates less the proven ones, and its sphere pairs are
    those links' sphere pairs (what the checker, trajopt and the particle planner read)."""
    c, names = robot_cpu.collision, robot_cpu.link_names
    got = {frozenset((names[a], names[b])) for a, b in c.self_link_pairs}
    want = {frozenset(p) for p in doc["self_collision_link_pairs"]} - {frozenset(p) for p in never["pairs"]}
    assert got == want
    links = {frozenset((int(c.sphere_link[i]), int(c.sphere_link[j]))) for i, j in c.self_sphere_pairs}
    assert links == {frozenset(map(int, p)) for p in c.self_link_pairs}
