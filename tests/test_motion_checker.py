"""CollisionChecker (kernels/validity.py) against independent references: the separate FK / sphere / collision
kernels of the robot model, a NumPy twin of every signed distance, and a slow per-configuration edge check."""

import numpy as np
import pytest
from conftest import random_configurations

from tiptop_warp.errors import InputError
from tiptop_warp.planning.motion import checker as checker_module
from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.motion.reference import reference_clearance
from tiptop_warp.planning.world import Box, Cylinder, PlanningWorld, Sphere, SphereSet


def pose(p, axis_angle=(0.0, 0.0, 0.0)):
    v = np.asarray(axis_angle, float)
    a = np.linalg.norm(v)
    K = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]]) / max(a, 1e-12)
    T = np.eye(4)
    T[:3, :3] = np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K
    T[:3, 3] = p
    return T


HELD = SphereSet("held", [[0.0, 0.0, 0.03], [0.0, 0.04, 0.03], [0.0, 0.0, 0.12]], [0.03, 0.025, 0.04])
WORLD = PlanningWorld(
    (Box("table", pose([0.6, 0.0, -0.05]), [0.8, 1.2, 0.1]),
     Box("crate", pose([0.45, 0.25, 0.2], [0.0, 0.0, 0.6]), [0.15, 0.2, 0.4]),
     Sphere("ball", [0.35, -0.3, 0.45], 0.1),
     Cylinder("post", pose([0.3, 0.35, 0.4], [0.4, 0.2, 0.0]), radius=0.05, height=0.6),
     SphereSet("blob", [[0.55, -0.1, 0.6], [0.6, -0.1, 0.62]], [0.05, 0.04])),
    attached=HELD)


@pytest.fixture(scope="module")
def checker(robot):
    return CollisionChecker(robot, WORLD)


def test_clearance_matches_independent_references(robot, checker):
    q = random_configurations(robot, 300, seed=1)
    got = checker.clearance(q)
    want = reference_clearance(robot, WORLD, q, rigid_with_tcp=checker.rigid_with_tcp)
    np.testing.assert_allclose(got, want, atol=2e-5)
    assert (want < 0).sum() > 30 and (want > 0).sum() > 30, "need both colliding and free configurations"
    # the robot model's own kernels (world and self collision, no held object) agree too
    bare = CollisionChecker(robot, WORLD.with_attached(None))
    _, world_min = robot.world_collision(q, WORLD.collision_world(robot.device))
    _, self_min = robot.self_collision(q)
    np.testing.assert_allclose(bare.clearance(q), np.minimum(world_min, self_min), atol=2e-5)


def test_held_object_skips_the_links_that_carry_it(robot, checker):
    names = {robot.link_names[i] for i in checker.rigid_with_tcp}
    assert names == {"panda_link7", "panda_link8", "panda_hand", "panda_hand_tcp", "panda_leftfinger",
                     "panda_rightfinger"}
    # in free space, at home, the held object (between the fingers) collides with nothing
    free = CollisionChecker(robot, PlanningWorld(attached=HELD))
    assert free.valid(np.asarray(robot.config.q_home))[0]


def test_valid_uses_margin_and_limits(robot, checker):
    q = random_configurations(robot, 200, seed=2)
    c = checker.clearance(q)
    margin = float(np.median(c[c > 0]))
    strict = checker.with_margin(margin)
    np.testing.assert_array_equal(strict.valid(q), c > margin)
    assert strict.valid(q).sum() < checker.valid(q).sum()
    outside = q[c > 0][:3].copy()
    outside[:, 3] = robot.joint_limits.upper[3] + 0.1
    assert not checker.valid(outside).any()
    with pytest.raises(InputError, match="must be finite"):
        checker.valid(np.full((1, 7), np.nan))


def slow_edges_valid(checker, qa, qb):
    """Reference: every configuration the edge is checked at, one kernel call per configuration."""
    return np.array([all(checker.valid(x[None])[0] for x in pts) for pts in checker.interpolate(qa, qb)])


def valid_edges(robot, checker, n, seed, spread):
    rng = np.random.default_rng(seed)
    q = random_configurations(robot, 20 * n, seed=seed)
    q = q[checker.valid(q)][:n]
    qb = np.clip(q + rng.normal(0.0, spread, q.shape), robot.joint_limits.lower, robot.joint_limits.upper)
    return q, qb


def test_edges_valid_matches_slow_reference(robot, checker):
    qa, qb = valid_edges(robot, checker, 24, seed=3, spread=0.25)
    got = checker.edges_valid(qa, qb)
    want = slow_edges_valid(checker, qa, qb)
    np.testing.assert_array_equal(got, want)
    assert want.any() and not want.all()


def test_edges_valid_groups_and_batches(robot, checker, monkeypatch):
    qa, qb = valid_edges(robot, checker, 24, seed=4, spread=0.3)
    single = slow_edges_valid(checker, qa, qb)
    groups = np.repeat(np.arange(6), 4)  # chains of 4 edges: everything after a chain's first failure fails
    want = single.reshape(6, 4).copy()
    for row in want:
        bad = np.flatnonzero(~row)
        if len(bad):
            row[bad[0]:] = False
    np.testing.assert_array_equal(checker.edges_valid(qa, qb, groups=groups), want.ravel())
    # split across several launches (tiny MAX_BATCH): the same answers
    monkeypatch.setattr(checker_module, "MAX_BATCH", 64)
    before = checker.launches
    np.testing.assert_array_equal(checker.edges_valid(qa, qb), single)
    np.testing.assert_array_equal(checker.edges_valid(qa, qb, groups=groups), want.ravel())
    assert checker.launches - before > 4
    np.testing.assert_allclose(checker.clearance(qa[:20].repeat(10, 0)), checker.clearance(qa[:20]).repeat(10), atol=0)


def test_edge_resolution(robot, checker):
    """Consecutive checked configurations: <= 0.01 rad per joint, every sphere and the TCP move <= 1 cm."""
    qa, qb = valid_edges(robot, checker, 12, seed=5, spread=0.6)
    for pts in checker.interpolate(qa, qb):
        assert np.abs(np.diff(pts, axis=0)).max() <= checker.angular_resolution + 1e-12
        tcp = robot.tcp_pose(pts)[:, :3, 3]
        spheres = robot.spheres(pts)[..., :3]
        assert np.linalg.norm(np.diff(tcp, axis=0), axis=-1).max() <= checker.resolution
        assert np.linalg.norm(np.diff(spheres, axis=0), axis=-1).max() <= checker.resolution


def test_lipschitz_bound_holds(robot, checker):
    """|d point / d q_j| <= L_j for the TCP and every sphere, at random configurations (finite differences)."""
    q = random_configurations(robot, 50, seed=6)
    h = 1e-4
    p0 = np.concatenate([robot.spheres(q)[..., :3], robot.tcp_pose(q)[:, None, :3, 3]], axis=1)
    for j in range(robot.dof):
        dq = q.copy()
        dq[:, j] = np.clip(dq[:, j] + h, robot.joint_limits.lower[j], robot.joint_limits.upper[j])
        p1 = np.concatenate([robot.spheres(dq)[..., :3], robot.tcp_pose(dq)[:, None, :3, 3]], axis=1)
        speed = np.linalg.norm(p1 - p0, axis=-1).max() / h
        assert speed <= checker.lipschitz[j] * (1 + 1e-3), (j, speed, checker.lipschitz[j])
        if j < 2:  # the shoulder joints' bound is the arm's reach: close to what random configurations show
            assert speed > 0.5 * checker.lipschitz[j]


def test_path_helpers(robot, checker):
    qa, qb = valid_edges(robot, checker, 30, seed=7, spread=0.2)
    ok = slow_edges_valid(checker, qa, qb)
    i = int(np.flatnonzero(ok)[0])
    path = np.stack([qa[i], qb[i]])
    assert checker.path_valid(path)
    dense = checker.interpolate(qa[i], qb[i])[0]
    assert checker.path_clearance(path) == pytest.approx(checker.clearance(dense).min(), abs=1e-7)
    j = int(np.flatnonzero(~ok)[0])
    assert not checker.path_valid(np.stack([qa[i], qb[i], qa[i], qa[j], qb[j]]))


def test_check_paths_is_one_pass_and_matches_the_per_path_checks(robot, checker):
    qa, qb = valid_edges(robot, checker, 30, seed=8, spread=0.2)
    ok = slow_edges_valid(checker, qa, qb)
    i, j = int(np.flatnonzero(ok)[0]), int(np.flatnonzero(~ok)[0])
    good, bad, single = np.stack([qa[i], qb[i], qa[i]]), np.stack([qa[i], qb[i], qa[j], qb[j]]), qa[i][None]
    before = (checker.launches, checker.transfers)
    exact = checker.check_paths([good, bad, single], exact=True)
    assert (checker.launches, checker.transfers) == (before[0] + 1, before[1] + 2)  # one launch, up and down
    np.testing.assert_array_equal(exact.valid, [True, False, True])
    for k, p in enumerate([good, bad, single]):
        dense = checker.dense_samples(p)
        assert exact.samples[k] == len(dense)
        assert exact.clearance[k] == pytest.approx(checker.clearance(dense).min(), abs=1e-7)
        assert checker.path_valid(p) == bool(exact.valid[k]) == bool(checker.valid(dense).all())
    cheap = checker.check_paths([good, bad, single])
    np.testing.assert_array_equal(cheap.valid, exact.valid)
    assert cheap.clearance[0] == pytest.approx(exact.clearance[0], abs=1e-7)  # valid: exact either way
    # the samples are the edges' samples, each shared waypoint once
    edges = checker.interpolate(bad[:-1], bad[1:])
    np.testing.assert_array_equal(checker.dense_samples(bad), np.concatenate([e[:-1] for e in edges] + [bad[-1:]]))


def test_every_query_is_one_upload_one_launch_one_download(robot, checker):
    qa, qb = valid_edges(robot, checker, 16, seed=9, spread=0.3)
    for query in (lambda: checker.edges_valid(qa, qb, groups=np.arange(16) // 4), lambda: checker.clearance(qa),
                  lambda: checker.valid(qa), lambda: checker.path_valid(np.concatenate([qa, qb]))):
        launches, transfers = checker.launches, checker.transfers
        query()
        assert (checker.launches - launches, checker.transfers - transfers) == (1, 2)
    strict = checker.with_margin(0.01)  # copies share the counts
    launches = checker.launches
    strict.clearance(qa)
    assert checker.launches == launches + 1


def test_checkers_of_a_robot_share_tables_and_buffers(robot):
    from tiptop_warp.planning.motion.checker_tables import robot_tables

    a, b = CollisionChecker(robot, WORLD), CollisionChecker(robot, WORLD.without("ball"))
    assert a.tables is b.tables is robot_tables(robot)
    q = random_configurations(robot, 64, seed=10)
    want_a, want_b = a.clearance(q), b.clearance(q)
    before = checker_module.shared_buffers(robot, 1, 1)
    big = random_configurations(robot, before.samples + 1, seed=11)  # grows the shared buffers
    np.testing.assert_array_equal(a.clearance(big)[:64], a.clearance(big[:64]))
    assert checker_module.shared_buffers(robot, 1, 1).samples > before.samples
    np.testing.assert_array_equal(b.clearance(q), want_b)  # b records its launch again over the new buffers
    np.testing.assert_array_equal(a.clearance(q), want_a)
    assert not np.array_equal(want_a, want_b)  # each checker keeps its own world


def test_bare_robot_lipschitz_bound_and_host_tcp_positions(robot):
    from tiptop_warp.planning.motion.host_kinematics import tcp_positions

    bare = CollisionChecker(robot, PlanningWorld())
    np.testing.assert_allclose(bare.lipschitz, [1.143, 1.143, 0.827, 0.744, 0.351, 0.351, 0.263], atol=0.005)
    q = random_configurations(robot, 200, seed=12)
    np.testing.assert_allclose(tcp_positions(robot, q), robot.tcp_pose(q)[:, :3, 3], atol=3e-6)


def test_exact_below_is_exact_under_its_cutoff_and_a_lower_bound_above(robot_cpu):
    """check_paths(exact=True, exact_below=c): below margin + c the clearance equals the fully exact one; above
    it the value reported is margin + c, a lower bound of the exact clearance; validity is the same."""
    from tiptop_warp.planning.world import Box

    pose = np.eye(4)
    pose[:3, 3] = (0.5, 0.0, 0.3)
    world = PlanningWorld((Box("post", pose, (0.1, 0.1, 0.6)),))
    checker = CollisionChecker(robot_cpu, world, margin=0.002)
    rng = np.random.default_rng(5)
    lim = robot_cpu.joint_limits
    paths = [rng.uniform(lim.lower, lim.upper, (rng.integers(1, 3), 7)) for _ in range(200)]
    full = checker.check_paths(paths, exact=True)
    for cut in (0.03, 0.05):  # random arms stay within about 7 cm of themselves (self-collision pairs)
        fast = checker.check_paths(paths, exact=True, exact_below=cut)
        np.testing.assert_array_equal(fast.valid, full.valid)
        near = full.clearance < 0.002 + cut
        assert near.any() and (~near).any()  # both cases occur
        np.testing.assert_allclose(fast.clearance[near], full.clearance[near], atol=1e-6)
        np.testing.assert_allclose(fast.clearance[~near], 0.002 + cut, atol=1e-6)


def test_one_path_with_a_running_minimum_is_exact(robot_cpu):
    """A single polyline's exact check prunes links at the smallest clearance found so far (mode 2); its
    minimum still equals the minimum of the per-configuration exact clearances of its samples (capped at
    margin + exact_below), near and far from the obstacle."""
    from tiptop_warp.planning.world import Box

    pose = np.eye(4)
    pose[:3, 3] = (0.5, 0.0, 0.3)
    world = PlanningWorld((Box("post", pose, (0.1, 0.1, 0.6)),))
    checker = CollisionChecker(robot_cpu, world, margin=0.002)
    rng = np.random.default_rng(6)
    lim = robot_cpu.joint_limits
    seen = []
    for _ in range(40):
        path = rng.uniform(lim.lower, lim.upper, (rng.integers(2, 4), 7))
        per_sample = checker.clearance(checker.dense_samples(path))  # mode 0, exact everywhere
        for below in (None, 0.05):
            got = checker.check_paths([path], exact=True, exact_below=below).clearance[0]
            want = per_sample.min() if below is None else min(per_sample.min(), np.float32(0.002 + below))
            assert got == pytest.approx(want, abs=1e-7)
        seen.append(per_sample.min())
    assert min(seen) < 0.002 < max(seen)  # colliding and free paths both occur
