"""The one robot collision model: its tables against independent recomputation, and the checker, trajopt and IK
reading it (the same device arrays, not copies)."""

from __future__ import annotations

import json

import numpy as np
from conftest import random_configurations

from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.motion.trajopt import SphereModel, TrajOptConfig, lipschitz_bounds
from tiptop_warp.planning.motion.trajopt.pipeline import TrajOptPipeline
from tiptop_warp.planning.world import PlanningWorld


def test_tables_match_the_spheres_file(robot):
    """Spheres sorted by link, one run per link, the file's link pairs expanded to sphere pairs."""
    m = robot.collision
    with open(robot.config.spheres_path) as f:
        doc = json.load(f)
    for name, spheres in doc["links"].items():
        li = robot.link_names.index(name)
        run = slice(m.link_sphere_start[li], m.link_sphere_start[li] + m.link_sphere_count[li])
        assert (m.sphere_link[run] == li).all()
        np.testing.assert_array_equal(np.column_stack([m.sphere_local[run], m.sphere_radius[run]]), spheres)
    assert m.sphere_count == sum(len(s) for s in doc["links"].values())
    never = {frozenset(p) for p in doc["self_collision_never_pairs"]["pairs"]}  # proven apart (test_self_pairs)
    want = {tuple(sorted((robot.link_names.index(a), robot.link_names.index(b))))
            for a, b in doc["self_collision_link_pairs"] if frozenset((a, b)) not in never}
    assert {tuple(p) for p in m.self_link_pairs} == want
    got = {tuple(sorted(m.sphere_link[p])) for p in m.self_sphere_pairs}
    assert got == want and len(m.self_sphere_pairs) == sum(
        m.link_sphere_count[a] * m.link_sphere_count[b] for a, b in want)


def test_link_bounds_enclose_their_spheres(robot):
    m = robot.collision
    for l in range(m.link_count):
        s = m.sphere_link == l
        if s.any():
            far = np.linalg.norm(m.sphere_local[s] - m.link_bound_centre[l], axis=1) + m.sphere_radius[s]
            assert far.max() <= m.link_bound_radius[l]
            assert m.link_bound_radius[l] <= far.max() * 1.01 + 1e-4  # and not much more


def test_rigid_with_tcp_and_held_links(robot):
    """Links after joint 7 (link7, flange, hand, fingers, TCP) move with the TCP; the held object is checked
    against every other link that has spheres."""
    m = robot.collision
    names = {robot.link_names[l] for l in m.rigid_with_tcp}
    assert {"panda_link7", "panda_hand", "panda_leftfinger", "panda_rightfinger", "panda_hand_tcp"} <= names
    assert "panda_link6" not in names
    with_spheres = {robot.link_names[l] for l in np.unique(m.sphere_link)}
    assert {robot.link_names[l] for l in m.held_vs_links} == with_spheres - names


def test_lipschitz_bounds_sphere_surface_motion(robot):
    """No sphere surface point moves more than sum_j L_j |dq_j| (a physical invariant of the walk)."""
    m = robot.collision
    L = m.lipschitz(robot.joint_fixed_values())
    rng = np.random.default_rng(4)
    q = random_configurations(robot, 300, seed=5)
    q2 = np.clip(q + rng.normal(0, 3e-3, q.shape), robot.joint_limits.lower, robot.joint_limits.upper)
    u = rng.normal(size=(m.sphere_count, 3))
    local = m.sphere_local + m.sphere_radius[:, None] * u / np.linalg.norm(u, axis=1, keepdims=True)
    T, T2 = robot.fk(q)[:, m.sphere_link], robot.fk(q2)[:, m.sphere_link]  # [N, S, 4, 4]
    def world(T):
        return np.einsum("nsij,sj->nsi", T[..., :3, :3], local) + T[..., :3, 3]

    moved = np.linalg.norm(world(T2) - world(T), axis=-1).max(axis=1)
    assert (moved <= np.abs(q2 - q) @ L + 1e-6).all()
    # the walk's terms: joint 1 moves everything, so its bound is the largest
    assert L.argmax() == 0 and (L > 0).all()


def test_checker_trajopt_and_ik_read_the_one_model(robot):
    """The checker's, trajopt's and IK's sphere tables are the collision model's own device arrays."""
    m = robot.collision
    checker = CollisionChecker(robot, PlanningWorld())
    assert checker.tables.model is m and checker.tables.spheres is m.spheres
    assert checker.tables.self_pairs is m.self_link_pairs_wp and checker.rigid_with_tcp == set(m.rigid_with_tcp)
    pipe = TrajOptPipeline(robot, TrajOptConfig(seeds=2, waypoints=4, substeps=1, check_substeps=1,
                                                iterations=1, sampling="off"), dense_check=False)
    assert pipe.arrays is robot.arrays  # no held object: the robot's tables as they are
    for a in (robot.arrays, pipe.arrays):  # FK, IK (kernels/ik.py solves over robot.arrays) and trajopt
        assert a.sphere_local.ptr == m.spheres.local.ptr and a.sphere_radius.ptr == m.spheres.radius.ptr
        assert a.sphere_link.ptr == m.sphere_link_wp.ptr
    np.testing.assert_array_equal(pipe.bound_radius.numpy(), m.link_bound_radius.astype(np.float32))
    base = SphereModel.of_robot(robot)
    assert base.local is m.sphere_local and base.pairs is m.self_sphere_pairs
    np.testing.assert_allclose(checker.lipschitz, m.lipschitz(robot.joint_fixed_values()))


def test_held_object_pairs_and_trajopt_bound(robot):
    """Held spheres pair with every sphere of the held-object links; trajopt's centre bound covers them."""
    m = robot.collision
    centres, radii = np.array([[0.0, 0.0, 0.05], [0.0, 0.0, 0.12]]), np.array([0.02, 0.03])
    held = SphereModel.of_robot(robot).with_attached(robot, centres, radii)
    assert held.count == m.sphere_count + 2 and held.held == 2
    extra = held.pairs[len(m.self_sphere_pairs):]
    assert set(extra[:, 1]) == {m.sphere_count, m.sphere_count + 1}
    assert set(m.sphere_link[extra[:, 0]]) == set(m.held_vs_links)
    L0, L1 = lipschitz_bounds(robot, SphereModel.of_robot(robot)), lipschitz_bounds(robot, held)
    assert (L1 >= L0).all() and L1[0] > L0[0]  # the object sticks out 12 cm below the TCP


def test_link_broadphase_world_clearance(robot):
    """collision.world_clearance_links (a link's bound first) equals the per-sphere world_collision minimum
    wherever that is below exact_below, and is a lower bound above it."""
    import warp as wp

    from tiptop_warp.kernels import collision as col
    from tiptop_warp.kernels import kinematics as kin

    d, n = robot.device, 512
    world = col.CollisionWorld.from_numpy(  # a box post, a ball, a capsule and a cylinder around the arm
        boxes=(np.array([[0.5, 0.0, 0.3, 0, 0, 0, 1.0]]), np.array([[0.06, 0.06, 0.3]])),
        spheres=(np.array([[0.3, 0.4, 0.6]]), np.array([0.1])),
        capsules=(np.array([[-0.4, -0.3, 0.2]]), np.array([[-0.2, -0.5, 0.8]]), np.array([0.05])),
        cylinders=(np.array([[0.0, 0.6, 0.4, 0.0, 0.0, 0.0, 1.0]]), np.array([0.08]), np.array([0.2])), device=d)
    q = wp.array(random_configurations(robot, n, seed=21).astype(np.float32), dtype=float, device=d)
    link_pose = wp.zeros((n, len(robot.link_names)), dtype=wp.transform, device=d)
    centres = wp.zeros((n, robot.collision.sphere_count), dtype=wp.vec3, device=d)
    kin.fk_links(robot.arrays, q, link_pose)
    kin.sphere_centres(robot.arrays, link_pose, centres)
    exact = col.world_collision(centres, robot.arrays.sphere_radius, world, eta=0.0).min_clearance.numpy()
    below = float(np.median(exact))  # half the configurations on either side
    got = wp.zeros(n, dtype=float, device=d)
    col.world_clearance_links(link_pose, robot.collision.spheres, world, exact_below=below, min_clearance=got)
    got = got.numpy()
    near = exact < below
    np.testing.assert_allclose(got[near], exact[near], atol=1e-6)
    assert (got <= exact + 1e-6).all() and (got[~near] >= below - 1e-6).all()
    assert (got[~near] < exact[~near] - 1e-3).any()  # the bound really is used above the threshold


def test_held_object_struct(robot):
    """The model's HeldObject: the TCP link, the spheres, a bounding sphere enclosing them, the held links."""
    m = robot.collision
    centres, radii = np.array([[0.0, 0.02, 0.04], [0.01, -0.03, 0.1]]), np.array([0.02, 0.035])
    h = m.held_object(centres, radii)
    assert h.link == m.tcp_index and h.local.shape[0] == 2
    c = np.array(h.bound_local)
    assert (np.linalg.norm(centres - c, axis=1) + radii).max() <= h.bound_radius
    np.testing.assert_array_equal(h.vs_links.numpy(), m.held_vs_links)
    assert m.held_object(centres, radii, vs_robot=False).vs_links.shape[0] == 0
    assert m.held_object().local.shape[0] == 0
