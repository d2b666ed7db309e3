"""The in-kernel RRT-Connect ("rrtc"), its shortcutting and its certified checks (kernels/certify.py), each
checked against an independent reference: the NumPy signed distances of planning/motion/reference.py, the
CollisionChecker's sampled edges, and the Lipschitz bound itself (perturbed configurations stay valid)."""

import os
import time

import numpy as np
import pytest
import warp as wp
from conftest import random_configurations

from tiptop_warp.errors import InputError, NoPathError, PlanningTimeoutError
from tiptop_warp.kernels import certify
from tiptop_warp.kernels import kinematics as kin
from tiptop_warp.kernels import shortcut as kshortcut
from tiptop_warp.planning.motion import CollisionChecker, plan_motion
from tiptop_warp.planning.motion.problem import MotionProblem, path_length
from tiptop_warp.planning.motion.reference import reference_clearance
from tiptop_warp.planning.motion.rrt_kernel import SHORTCUT_GAIN, check_model, rrt_connect_kernel, shortcut_path
from tiptop_warp.planning.moveit_yaml import load_motion_plan_request, load_planning_scene
from tiptop_warp.planning.timing import drop_collinear
from tiptop_warp.planning.world import Box, PlanningWorld, SphereSet

PROBLEMS = os.path.join(os.path.dirname(__file__), "..", "benchmarks", "motion_problems")


def load(robot, name: str):
    family, k = name.split("/")
    world = load_planning_scene(os.path.join(PROBLEMS, family, f"scene{k}.yaml"))
    return (world, *load_motion_plan_request(os.path.join(PROBLEMS, family, f"request{k}.yaml"), robot))


def problem(robot, world, qs, qg, *, budget=10.0, seed=0, margin=0.002, **options):
    checker = CollisionChecker(robot, world, margin=margin)
    return MotionProblem(robot, world, checker, np.asarray(qs, float), np.asarray(qg, float),
                         time.perf_counter() + budget, seed, options)


def dense_polyline(path: np.ndarray, step: float = 0.005) -> np.ndarray:
    """Points along a joint polyline no more than `step` [rad] apart (max norm)."""
    pts = [path[:1]]
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        pts.append(a + (np.arange(1, n + 1) / n)[:, None] * (b - a))
    return np.concatenate(pts)


def rigid(robot):
    return CollisionChecker(robot, PlanningWorld()).rigid_with_tcp


@pytest.mark.parametrize("held", [False, True])
def test_certified_radius_is_a_lipschitz_certificate(robot, held):
    """r > 0 exactly when the NumPy clearance is above the threshold, r is at least half that clearance's
    excess, and configurations moved by less than r (in the checker's Lipschitz norm) stay valid."""
    world, qs, _ = load(robot, "shelf/0001")
    if held:
        world = world.with_attached(SphereSet("cube", [[0.0, 0.0, -0.005], [0.0, 0.02, -0.005]], [0.025, 0.02]))
    checker = CollisionChecker(robot, world, margin=0.002)
    model = check_model(checker, cap=0.2)
    q = np.concatenate([random_configurations(robot, 300, seed=4), qs[None]])
    r = certify.certified_radii(model, wp.array(q.astype(np.float32), dtype=float, device=robot.device)).numpy()
    ref = reference_clearance(robot, world, q, rigid_with_tcp=rigid(robot)) - 0.002
    clear = np.abs(ref) > 1e-4  # float32 kernel vs float64 reference: skip configurations at the boundary
    assert ((r > 0) == (ref > 0))[clear].all()
    assert 0 < (r > 0).sum() < len(q)  # both kinds present
    valid = r > 0  # at least half the clearance's excess (pairs: kappa_a + kappa_b <= 2), at most the cap
    assert (r[valid] >= 0.5 * np.minimum(ref[valid], 0.2) - 1e-4).all() and (r <= 0.2 + 1e-6).all()
    assert (r[valid] > np.minimum(ref[valid], 0.2) + 1e-3).any()  # the links' motion scales enlarge some
    rng = np.random.default_rng(0)
    for i in np.flatnonzero(r > 1e-3)[:80]:  # moves of Lipschitz length 0.99 r: random, and along one joint
        j = i % robot.dof
        for d in (rng.normal(size=robot.dof), np.eye(robot.dof)[j] * rng.choice([-1.0, 1.0])):
            d *= 0.99 * r[i] / (checker.lipschitz @ np.abs(d))
            moved = np.clip(q[i] + d, robot.joint_limits.lower, robot.joint_limits.upper)
            assert reference_clearance(robot, world, moved[None], rigid_with_tcp=rigid(robot))[0] > 0.002 - 1e-5


@pytest.mark.parametrize("held", [False, True])
def test_unit_scales_give_the_clearance_excess(robot, held):
    """With every term's scale 1 the certified radius is the exact clearance excess over the margin, capped:
    kernels/validity.py's shared traversal, called with an offset and per-term scales, prunes nothing that
    matters (NumPy reference; the checker's own clearance, the same traversal unscaled, agrees too)."""
    world, qs, _ = load(robot, "shelf/0001")
    if held:
        world = world.with_attached(SphereSet("cube", [[0.0, 0.0, -0.005], [0.0, 0.02, -0.005]], [0.025, 0.02]))
    checker = CollisionChecker(robot, world, margin=0.002)
    model = check_model(checker, cap=0.3)
    model.kappa_scale = wp.ones_like(model.kappa_scale)
    q = np.concatenate([random_configurations(robot, 200, seed=7), qs[None]])
    r = certify.certified_radii(model, wp.array(q.astype(np.float32), dtype=float, device=robot.device)).numpy()
    ref = reference_clearance(robot, world, q, rigid_with_tcp=rigid(robot)) - 0.002
    valid = ref > 1e-4
    assert 0 < valid.sum() < len(q)
    np.testing.assert_allclose(r[valid], np.minimum(ref[valid], 0.3), atol=1e-4)
    assert (r[ref < -1e-4] <= 0).all()
    np.testing.assert_allclose(checker.clearance(q)[valid] - 0.002, ref[valid], atol=1e-4)


def test_certified_edges_agree_with_the_checker(robot):
    """Random edges: the certified walk and CollisionChecker's sampled check give the same answer (they may
    differ only for an edge grazing an obstacle between the two checks' samples)."""
    world, _, _ = load(robot, "cage/0001")
    checker = CollisionChecker(robot, world, margin=0.002)
    rng = np.random.default_rng(1)
    qa = random_configurations(robot, 400, seed=2)
    qb = np.clip(qa + rng.normal(0.0, 0.3, qa.shape), robot.joint_limits.lower, robot.joint_limits.upper)
    ends = np.stack([qa, qb], 1).reshape(-1, robot.dof).astype(np.float32)
    free = certify.edges_free(check_model(checker), wp.array(ends, dtype=float, device=robot.device)).numpy() > 0
    sampled = checker.edges_valid(qa.astype(np.float32), qb.astype(np.float32))
    assert 0.2 < sampled.mean() < 0.9
    assert (free == sampled).mean() >= 0.98
    t = np.linspace(0.0, 1.0, 101)[None, :, None]  # edges found free: valid at a fine sampling of their own
    k = np.flatnonzero(free)[:60]
    dense = (qa[k, None] + t * (qb[k, None] - qa[k, None])).reshape(-1, robot.dof)
    assert reference_clearance(robot, world, dense, rigid_with_tcp=rigid(robot)).min() > 0.002 - 2e-4


def test_culled_primitives_and_pairs_change_no_answer(robot):
    """Culling (kernels/certify.py, "Culled primitives") drops from an edge's checks only the world primitives
    and self-collision pairs that none of its samples would open: on random edges in a shelf scene, every
    answer and every row's evaluation count is the same with culling off, while culling did drop most of the
    link-primitive tests and some pairs (so the comparison is not of two identical walks)."""
    world, _, _ = load(robot, "shelf/0001")
    checker = CollisionChecker(robot, world, margin=0.002)
    rng = np.random.default_rng(3)
    qa = random_configurations(robot, 300, seed=4)
    qb = np.clip(qa + rng.normal(0.0, 0.5, qa.shape), robot.joint_limits.lower, robot.joint_limits.upper)
    ends = wp.array(np.stack([qa, qb], 1).reshape(-1, robot.dof).astype(np.float32), dtype=float, device=robot.device)
    runs = {}
    for cull in (0, 1):
        model = check_model(checker, rows=300)
        model.cull = cull
        free = certify.edges_free(model, ends).numpy()
        runs[cull] = (free, model.evaluations.numpy().copy(), model.edge_live.numpy().copy())
    assert 0.2 < (runs[1][0] > 0).mean() < 0.95
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    prims = checker.primitives
    n_prim = sum(a.shape[0] for a in (prims.box_world_from_box, prims.plane_normals, prims.sphere_centres,
                                      prims.capsule_a, prims.cylinder_world_from_cylinder))
    n_pairs = checker.self_link_pairs.shape[0]
    bits = np.vectorize(lambda x: bin(int(x)).count("1"))
    has = np.asarray(robot.collision.spheres.link_count.numpy()) > 0
    sampled = runs[1][1] > 2  # rows whose edge was sampled (beyond its two end radii): their masks were set
    live = runs[1][2][sampled]
    assert sampled.sum() > 100
    assert (bits(live[:, :-1][:, has]) <= n_prim).all() and bits(live[:, :-1][:, has]).mean() < 0.5 * n_prim
    assert bits(live[:, -1]).mean() < n_pairs
    assert (bits(runs[0][2][sampled][:, -1]) == 64).all()  # culling off: every bit set


@wp.kernel(enable_backward=False)
def _link_rates_kernel(m: certify.CheckModel, nodes: wp.array2d(dtype=float), t: wp.array(dtype=float),
                       q: wp.array2d(dtype=float), link_pose: wp.array2d(dtype=wp.transform),
                       out: wp.array2d(dtype=wp.vec3)):
    e = wp.tid()  # edge nodes[2 e] -> nodes[2 e + 1] at t[e]: per link (alpha, beta, the walk's rate)
    for j in range(nodes.shape[1]):
        q[e, j] = nodes[2 * e, j] + t[e] * (nodes[2 * e + 1, j] - nodes[2 * e, j])
    kin.fk_link_tree(q, e, m.tree, link_pose)
    certify._joint_axes(m, e, link_pose)
    for l in range(out.shape[1]):
        k = certify._link_edge_terms(m, nodes, 2 * e, 2 * e + 1, l)
        out[e, l] = wp.vec3(certify._link_rate_here(m, nodes, 2 * e, 2 * e + 1, e, link_pose, l), k[1], k[0])


def test_link_rates_bound_how_far_each_links_spheres_move(robot_cpu):
    """The configuration's own link rate (kernels/certify.py, "Link rates"): along random edges, every sphere
    centre of link l moves between t and t +- s by at most s alpha_l(t) + s^2 beta_l / 2 (positions from the
    sphere kernel at both ends of the move); and alpha_l is well below the walk's constant rate, the point of it."""
    robot = robot_cpu
    checker = CollisionChecker(robot, PlanningWorld())
    model = check_model(checker, rows=200)  # a scratch row per edge
    rng = np.random.default_rng(5)
    qa = random_configurations(robot, 200, seed=6)
    qb = np.clip(qa + rng.normal(0.0, 0.6, qa.shape), robot.joint_limits.lower, robot.joint_limits.upper)
    t = rng.uniform(0.0, 1.0, len(qa))
    nodes = np.stack([qa, qb], 1).reshape(-1, robot.dof)
    n_links = len(robot.link_names)
    out = wp.zeros((len(qa), n_links), dtype=wp.vec3)
    wp.launch(_link_rates_kernel, dim=len(qa), inputs=[model, wp.array(nodes.astype(np.float32), dtype=float),
              wp.array(t.astype(np.float32), dtype=float), wp.zeros((len(qa), robot.dof), dtype=float),
              wp.zeros((len(qa), n_links), dtype=wp.transform), out])
    rates = out.numpy()
    link = robot.collision.sphere_link
    at = robot.spheres(qa + t[:, None] * (qb - qa), check_limits=False)[..., :3]
    for s in (-0.2, -0.05, 0.02, 0.1, 0.3):
        t2 = np.clip(t + s, 0.0, 1.0)
        moved = np.linalg.norm(robot.spheres(qa + t2[:, None] * (qb - qa), check_limits=False)[..., :3] - at, axis=-1)
        ds = np.abs(t2 - t)[:, None]
        bound = ds * rates[:, link, 0] + 0.5 * ds**2 * rates[:, link, 1]
        assert (moved <= bound + 1e-5).all(), s
    has = robot.collision.link_sphere_count > 0
    assert (rates[:, has, 0] < 0.8 * rates[:, has, 2]).mean() > 0.5


@pytest.mark.parametrize("name", ["shelf/0001", "cage/0001"])
def test_kernel_path_is_collision_free_and_joins_the_ends(robot, name):
    world, qs, qg = load(robot, name)
    prob = problem(robot, world, qs, qg, shortcut=0)
    out = rrt_connect_kernel(prob)
    path = out.path
    np.testing.assert_array_equal(path[0], qs)
    np.testing.assert_array_equal(path[-1], qg)
    assert np.linalg.norm(np.diff(path, axis=0), axis=1).max() <= 0.6 + 1e-5  # tree edges are at most `range`
    assert reference_clearance(robot, world, dense_polyline(path), rigid_with_tcp=rigid(robot)).min() > 0.0
    assert prob.checker.path_valid(path)
    short = shortcut_path(check_model(prob.checker), path, seed=0, attempts=64)
    np.testing.assert_array_equal(short[[0, -1]], path[[0, -1]])
    assert path_length(short) <= path_length(path) + 1e-6 and len(short) <= len(path)
    assert reference_clearance(robot, world, dense_polyline(short), rigid_with_tcp=rigid(robot)).min() > 0.0
    assert prob.checker.path_valid(short)


def test_kernel_rrtc_through_plan_motion_with_a_held_object(robot_cpu):
    world, qs, qg = load(robot_cpu, "cage/0002")
    world = world.with_attached(SphereSet("cube", [[0.0, 0.0, -0.005], [0.0, 0.02, -0.005]], [0.025, 0.02]))
    res = plan_motion(robot_cpu, world, qs, qg, planner="rrtc", time_budget=10.0)
    ref = reference_clearance(robot_cpu, world, dense_polyline(res.trajectory.positions, 0.002),
                              rigid_with_tcp=rigid(robot_cpu))
    assert ref.min() > 0.0
    assert res.stats["shortcut_time"] >= 0 and res.stats["raw_waypoints"] >= len(res.path)


def test_same_seed_same_path_other_seed_other_path(robot_cpu):
    world, qs, qg = load(robot_cpu, "cage/0001")
    a = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, seed=5)).path
    b = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, seed=5)).path
    c = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, seed=6)).path
    np.testing.assert_array_equal(a, b)
    assert a.shape != c.shape or not np.array_equal(a, c)


def test_direct_edge_in_free_space(robot):
    qs = np.array([0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.7])
    qg = qs + 0.3
    out = rrt_connect_kernel(problem(robot, PlanningWorld(), qs, qg))
    assert out.stats["direct"] and len(out.path) == 2


def test_the_warm_up_builds_the_search_layout_the_cpu_runs(robot_cpu):
    """Warp builds a module once per block size. The session's warm-up (kernels/warmup.compile_all) built the
    one-thread search module at the CPU's block size 1, and a search then launches it without another build."""
    from tiptop_warp.kernels import rrt_connect

    module = rrt_connect.search_kernel(lanes=False).module
    built = set(module.execs)
    assert len(built) == 1 and next(iter(built))[1] == 1
    world, qs, qg = load(robot_cpu, "cage/0001")
    assert rrt_connect_kernel(problem(robot_cpu, world, qs, qg, shortcut=0)).stats["search_evaluations"] > 20
    assert set(module.execs) == built


def walled_off(robot):
    """A held sphere 15 cm beyond the fingertips and, at the goal, a closed hollow cube around it (8 cm inside,
    1 cm walls): the goal is valid, but no collision-free path reaches it from outside the cube."""
    qg = np.array([0.0, 0.2, 0.0, -1.8, 0.0, 2.0, 0.785])
    held = SphereSet("probe", [[0.0, 0.0, 0.15]], [0.02])
    centre = (robot.tcp_pose(qg[None])[0] @ np.array([0.0, 0.0, 0.15, 1.0]))[:3]
    walls = []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            pose = np.eye(4)
            pose[:3, 3] = centre
            pose[axis, 3] += sign * 0.045
            size = np.full(3, 0.1)
            size[axis] = 0.01
            walls.append(Box(f"wall{axis}{int(sign)}", pose, size))
    qs = qg + np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    return PlanningWorld(tuple(walls)).with_attached(held), qs, qg


def test_walled_off_goal_fails_with_a_named_error(robot_cpu):
    world, qs, qg = walled_off(robot_cpu)
    checker = CollisionChecker(robot_cpu, world)
    assert checker.valid(np.stack([qs, qg])).all()
    with pytest.raises(NoPathError, match="no path within 256 nodes"):
        rrt_connect_kernel(problem(robot_cpu, world, qs, qg, max_nodes=256))
    t0 = time.perf_counter()
    with pytest.raises(PlanningTimeoutError, match="rrtc: time budget ran out"):
        rrt_connect_kernel(problem(robot_cpu, world, qs, qg, budget=0.3))
    assert time.perf_counter() - t0 < 0.3 + 0.25  # the deadline is kept to within a launch
    with pytest.raises(NoPathError, match="the start or the goal is in collision"):  # the probe is 2 cm from a wall
        rrt_connect_kernel(problem(robot_cpu, world, qg, qs, margin=0.5))


def test_path_does_not_depend_on_how_iterations_are_split(robot_cpu, monkeypatch):
    """The search state stays on the device between launches: 1, 2, 3, 3, ... iterations per launch give the
    path that 8, 16, ... give."""
    from tiptop_warp.planning.motion import rrt_kernel

    world, qs, qg = load(robot_cpu, "cage/0001")
    a = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, seed=2, shortcut=0))
    monkeypatch.setattr(rrt_kernel, "FIRST_LAUNCH", 1)
    monkeypatch.setattr(rrt_kernel, "MAX_LAUNCH", 3)
    b = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, seed=2, shortcut=0))
    assert b.stats["kernel_launches"] > a.stats["kernel_launches"] and b.stats["iterations"] == a.stats["iterations"]
    np.testing.assert_array_equal(a.path, b.path)


def test_several_tree_pairs_race_and_one_wins(robot_cpu):
    """Four pairs in one launch (the GPU layout; on the CPU the threads run one after another, so the first
    pair that connects in a launch wins, the same one every time): a valid path, the same for the same seed."""
    world, qs, qg = load(robot_cpu, "cage/0001")
    a = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, seed=4, shortcut=0, pairs=4))
    b = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, seed=4, shortcut=0, pairs=4))
    assert a.stats["pairs"] == 4 and 0 <= a.stats["winner"] < 4
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_array_equal(a.path[[0, -1]], np.stack([qs, qg]))
    assert reference_clearance(robot_cpu, world, dense_polyline(a.path), rigid_with_tcp=rigid(robot_cpu)).min() > 0



@wp.kernel
def _drop_collinear_test_kernel(path: wp.array2d(dtype=float), length: wp.array(dtype=int)):
    length[0] = kshortcut._drop_collinear(path, length[0])


def test_shortcut_drops_collinear_waypoints_like_the_timing(robot_cpu):
    """The shortcut kernel's check-free first pass keeps what planning/timing.py's drop_collinear keeps:
    random polylines with chains of points on their segments (as RRT-Connect's connect steps leave) and
    points just off them (1e-3 rad)."""
    rng = np.random.default_rng(3)
    for trial in range(20):
        corners = rng.uniform(-2.0, 2.0, (rng.integers(2, 6), 7))
        pts = [corners[:1]]
        for a, b in zip(corners[:-1], corners[1:]):
            t = np.sort(rng.uniform(0.05, 0.95, rng.integers(0, 4)))
            inner = a + t[:, None] * (b - a)
            if len(inner) and trial % 3 == 0:
                inner[0] += 1e-3 * rng.choice([-1.0, 1.0], 7)  # off the segment: kept
            pts += [inner, b[None]]
        path = np.concatenate(pts).astype(np.float32)
        d_path = wp.array(path, dtype=float, device="cpu")
        length = wp.array([len(path)], dtype=int, device="cpu")
        wp.launch(_drop_collinear_test_kernel, dim=1, inputs=[d_path, length], device="cpu")
        out = d_path.numpy()[:int(length.numpy()[0])]
        np.testing.assert_allclose(out, drop_collinear(path.astype(np.float64)), atol=1e-6)



def test_shortcut_gain_skips_attempts_that_would_gain_less(robot_cpu):
    """An attempt is checked only when it would shorten the path by more than min_gain [rad]: with a gain no
    attempt can reach, the random shortcuts leave the path as the bypass passes alone do, and the default
    gain gives a path no longer than that and at most a few percent longer than with every attempt checked."""
    world, qs, qg = load(robot_cpu, "shelf/0001")
    prob = problem(robot_cpu, world, qs, qg, shortcut=0)
    path = rrt_connect_kernel(prob).path
    model = check_model(prob.checker)
    bypass_only = shortcut_path(model, path, seed=0, attempts=0)
    np.testing.assert_array_equal(shortcut_path(model, path, seed=0, attempts=32, min_gain=1e3), bypass_only)
    every = shortcut_path(model, path, seed=0, attempts=32, min_gain=1e-6)
    some = shortcut_path(model, path, seed=0, attempts=32, min_gain=SHORTCUT_GAIN)  # the default
    assert path_length(some) <= path_length(bypass_only) + 1e-6
    assert path_length(some) <= 1.05 * path_length(every)
    assert prob.checker.path_valid(some)


def test_checker_shortcut_is_valid_shorter_and_not_certified(robot_cpu):
    """shortcut_on="checker" (the GPU default) shortens the searched path by the batched rounds of
    planning/motion/shortcut.py: the answer joins the same ends, is no longer than the unshortcut path, is
    collision-free against the NumPy reference at a fine step, and is not marked certified (its new edges were
    checked at the checker's resolution, so plan_motion validates it); the kernel shortcut's answer is."""
    world, qs, qg = load(robot_cpu, "shelf/0001")
    raw = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, shortcut=0))
    out = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, shortcut_on="checker"))
    kernel = rrt_connect_kernel(problem(robot_cpu, world, qs, qg, shortcut_on="kernel"))
    assert raw.certified and kernel.certified and not out.certified
    assert len(raw.path) > 2  # there was something to shortcut
    np.testing.assert_array_equal(out.path[[0, -1]], raw.path[[0, -1]])
    assert path_length(out.path) <= path_length(raw.path) + 1e-9 and len(out.path) <= len(raw.path)
    assert reference_clearance(robot_cpu, world, dense_polyline(out.path), rigid_with_tcp=rigid(robot_cpu)).min() > 0
    checked = {where: plan_motion(robot_cpu, world, qs, qg, planner="rrtc", time_budget=10.0,
                                  options={"shortcut_on": where}).stats["configurations_checked"]
               for where in ("checker", "kernel")}
    assert checked["checker"] > checked["kernel"] + 100  # its shortcuts and plan_motion's validation of the path


def test_unknown_shortcut_place_is_a_named_error(robot_cpu):
    world, qs, qg = load(robot_cpu, "shelf/0001")
    with pytest.raises(InputError, match="shortcut_on.*'kernel', 'checker'"):
        plan_motion(robot_cpu, world, qs, qg, planner="rrtc", options={"shortcut_on": "gpu"})


def test_published_problem_whose_certification_once_split_without_end(robot_cpu, tmp_path):
    """bookshelf_thin_panda/0065 of the published MotionBenchMaker set: a certified edge whose sample radius was
    looked for only up to half its gap left a float32 sliver of the gap uncovered and split it forever (the
    kernel never returned). The radius is now looked for up to half the gap plus one sampling step. The query
    runs in a daemon thread so that a regression fails here instead of hanging the suite; its path is checked
    against the NumPy reference."""
    import tarfile
    import threading

    with tarfile.open(os.path.join(os.path.dirname(PROBLEMS), "mbm", "problems.tar.bz2")) as tar:
        for kind in ("scene", "request"):
            tar.extract(f"problems/bookshelf_thin_panda/{kind}0065.yaml", tmp_path, filter="data")
    folder = tmp_path / "problems" / "bookshelf_thin_panda"
    world = load_planning_scene(str(folder / "scene0065.yaml"))
    qs, qg = load_motion_plan_request(str(folder / "request0065.yaml"), robot_cpu)
    out = {}
    worker = threading.Thread(target=lambda: out.update(res=plan_motion(robot_cpu, world, qs, qg, planner="rrtc",
                                                                        time_budget=5.0, seed=0)), daemon=True)
    worker.start()
    worker.join(120.0)
    assert not worker.is_alive(), "the rrtc kernels did not return"
    path = out["res"].path
    assert reference_clearance(robot_cpu, world, dense_polyline(path), rigid_with_tcp=rigid(robot_cpu)).min() > 0.0


@pytest.mark.parametrize("held", [False, True])
def test_lanes_of_a_block_search_as_one_thread(robot_cpu, monkeypatch, held):
    """Lanes (kernels/lanes.py, the GPU default of 32 per tree pair) divide each configuration's collision terms
    and the nearest-neighbour scan among a block's threads and combine them with tile reductions. Run here with
    Warp's CPU blocks (cooperative fibers; 5 lanes, a count that divides none of the work lists), the search
    must be the one thread's: the same path, iterations and evaluations, with and without a held object (its
    terms are divided too). Lanes without CPU blocks are a named error."""
    world, qs, qg = load(robot_cpu, "cage/0002")
    if held:
        world = world.with_attached(SphereSet("cube", [[0.0, 0.0, -0.005], [0.0, 0.02, -0.005]], [0.025, 0.02]))
    with pytest.raises(InputError, match="'lanes' must be 1 on the CPU"):
        rrt_connect_kernel(problem(robot_cpu, world, qs, qg, lanes=5))
    monkeypatch.setattr(wp.config, "enable_cpu_blocks", True)
    for seed in (0, 1):
        # budget: the first call compiles the 5-lane kernel variant (a minute on a cold kernel cache)
        one, five = (rrt_connect_kernel(problem(robot_cpu, world, qs, qg, budget=600.0, seed=seed, shortcut=0,
                                                lanes=lanes)) for lanes in (1, 5))
        assert five.stats["lanes"] == 5 and one.stats["lanes"] == 1
        np.testing.assert_array_equal(one.path, five.path)
        for key in ("iterations", "nodes", "search_evaluations"):
            assert one.stats[key] == five.stats[key], key
        assert one.stats["search_evaluations"] > 20  # a search, not only the direct edge
