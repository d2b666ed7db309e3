"""Trajectory optimization: rollout / Adam kernels against NumPy twins, tape gradients against central finite
differences, and whole queries checked by the robot's own (independent) collision queries."""

import dataclasses

import numpy as np
import pytest
import warp as wp

wp.config.quiet = True

from conftest import DEVICES, random_configurations  # noqa: E402

from tiptop_warp.errors import InputError, JointLimitError  # noqa: E402
from tiptop_warp.kernels import collision as col  # noqa: E402
from tiptop_warp.kernels import kinematics as kin  # noqa: E402
from tiptop_warp.kernels import optim, rollout  # noqa: E402
from tiptop_warp.planning.motion.trajopt import (  # noqa: E402
    SELF_CHECK_EXACT_BELOW,
    SphereModel,
    TrajectoryOptimizer,
    TrajOptConfig,
    self_collision_groups,
)

TABLE = (np.array([0.6, 0.0, -0.02, 0, 0, 0, 1.0]), np.array([0.4, 0.5, 0.02]))  # top face at z = 0
OBSTACLE = (np.array([0.5, 0.0, 0.15, 0, 0, 0, 1.0]), np.array([0.06, 0.06, 0.15]))  # 30 cm tall post


def make_world(device, *extra):
    boxes = [TABLE, *extra]
    return col.CollisionWorld.from_numpy(boxes=(np.stack([b[0] for b in boxes]), np.stack([b[1] for b in boxes])),
                                         device=device)


@pytest.fixture(scope="module")
def endpoints(robot_cpu):
    """Top-down TCP poses 15 cm above the table left and right of the obstacle, solved by IK."""
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    targets = np.stack([T, T])
    targets[0, :3, 3], targets[1, :3, 3] = [0.5, -0.3, 0.15], [0.5, 0.3, 0.15]
    ik = robot_cpu.ik(targets, q_init=robot_cpu.config.q_home, seed=0)
    assert ik.success.all()
    return ik.q[0], ik.q[1]


def resample(path: np.ndarray, per_interval: int) -> np.ndarray:
    """Linear resampling with `per_interval` configurations per interval, both endpoints included."""
    s = np.linspace(0.0, 1.0, per_interval, endpoint=False)[None, :, None]
    dense = path[:-1, None] + s * np.diff(path, axis=0)[:, None]
    return np.concatenate([dense.reshape(-1, path.shape[1]), path[-1:]])


# ---------------------------------------------------------------- kernels vs NumPy twins


def np_smoothness_limits(x, lower, upper, c: TrajOptConfig):
    """Per-seed smoothness + soft-limit cost of waypoints x [K, T, dof] (float64 twin of the kernel)."""
    T = x.shape[1]
    h = T - 1
    vel = np.diff(x, axis=1) * h
    acc = np.diff(x, 2, axis=1) * h**2
    jerk = np.diff(x, 3, axis=1) * h**3  # one jerk per waypoint 1 .. T-3
    lo, hi = lower + c.limit_margin, upper - c.limit_margin
    lim = np.maximum(lo - x, 0) ** 2 + np.maximum(x - hi, 0) ** 2
    return ((c.velocity_weight * (vel**2).sum((1, 2)) + c.acceleration_weight * (acc**2).sum((1, 2))
             + c.jerk_weight * (jerk**2).sum((1, 2))) / h + c.limit_weight * lim.sum((1, 2)))


@pytest.mark.parametrize("device", DEVICES)
def test_interpolate_and_smoothness_match_numpy(device):
    rng = np.random.default_rng(0)
    K, T, dof, S = 3, 7, 4, 3
    x = rng.uniform(-1, 1, (K, T, dof))
    lower, upper = np.full(dof, -0.8), np.full(dof, 0.9)
    c = TrajOptConfig(velocity_weight=1.3, acceleration_weight=0.2, jerk_weight=0.05, limit_weight=7.0,
                      limit_margin=0.1)
    x_wp = wp.array(x.ravel().astype(np.float32), dtype=float, device=device)
    q = wp.zeros((K * ((T - 1) * S + 1), dof), dtype=float, device=device)
    rollout.interpolate(x_wp, T, S, q)
    want = np.stack([resample(xk, S) for xk in x]).reshape(-1, dof)
    np.testing.assert_allclose(q.numpy(), want, atol=1e-6)

    seed_cost, total = wp.zeros(K, dtype=float, device=device), wp.zeros(1, dtype=float, device=device)
    f32 = lambda a: wp.array(a.astype(np.float32), dtype=float, device=device)
    wp.launch(rollout.smoothness_limits_kernel, dim=(K, T, dof), device=device,
              inputs=[x_wp, f32(lower), f32(upper), T, c.velocity_weight, c.acceleration_weight, c.jerk_weight,
                      c.limit_weight, c.limit_margin], outputs=[seed_cost, total])
    want = np_smoothness_limits(x, lower, upper, c)
    np.testing.assert_allclose(seed_cost.numpy(), want, rtol=1e-5)
    np.testing.assert_allclose(total.numpy()[0], want.sum(), rtol=1e-5)


def test_self_collision_broadphase_matches_all_pairs(robot):
    """Grouped broadphase kernels vs the flat pair kernel of kernels/collision.py on random configurations."""
    q = random_configurations(robot, 64, seed=3)
    eta = 0.04
    tables = self_collision_groups(SphereModel.of_robot(robot), len(robot.link_names), robot.collision)
    groups = [wp.array(a, dtype=t, device=robot.device)
              for a, t in zip(tables, (wp.vec2i, int, wp.vec2i, wp.vec3, float))]
    q_wp = wp.array(q.astype(np.float32), dtype=float, device=robot.device)
    link_pose = wp.zeros((len(q), len(robot.link_names)), dtype=wp.transform, device=robot.device)
    centres = wp.zeros((len(q), len(robot.sphere_radius)), dtype=wp.vec3, device=robot.device)
    kin.fk_links(robot.arrays, q_wp, link_pose)
    kin.sphere_centres(robot.arrays, link_pose, centres)
    ref_cost, ref_min = robot.self_collision(q, eta=eta)

    seed_cost, total = wp.zeros(len(q), dtype=float, device=robot.device), wp.zeros(1, dtype=float, device=robot.device)
    self_groups = rollout.self_groups(robot.arrays.sphere_radius, groups[3], groups[4], groups[0], groups[1],
                                      groups[2])
    rollout.self_collision_groups_cost(centres, link_pose, self_groups, seeds=len(q), per_seed=1, stride=1, eta=eta,
                                       weight=1.0, seed_cost=seed_cost, total=total)
    np.testing.assert_allclose(seed_cost.numpy(), ref_cost, rtol=1e-4, atol=1e-7)

    self_min = wp.full(len(q), col.CLEARANCE_INIT, dtype=float, device=robot.device)
    rollout.self_clearance_groups(centres, link_pose, self_groups, exact_below=SELF_CHECK_EXACT_BELOW,
                                  min_clearance=self_min)
    got, exact = self_min.numpy(), ref_min
    assert (got <= exact + 1e-6).all()  # never above the truth
    near = exact < SELF_CHECK_EXACT_BELOW
    assert near.any()
    np.testing.assert_allclose(got[near], exact[near], atol=1e-6)
    assert (got[~near] >= SELF_CHECK_EXACT_BELOW - 1e-6).all()


def np_adam(x, grads, lr, b1, b2, eps, decay, lo=None, hi=None):
    m, v = np.zeros_like(x), np.zeros_like(x)
    for t, g in enumerate(grads, start=1):
        m = b1 * m + (1 - b1) * g
        v = b2 * v + (1 - b2) * g * g
        x = x - lr * decay ** (t - 1) * (m / (1 - b1**t)) / (np.sqrt(v / (1 - b2**t)) + eps)
        if lo is not None:
            x = np.clip(x, lo, hi)
    return x, m, v


@pytest.mark.parametrize("device", DEVICES)
@pytest.mark.parametrize("bounded", [False, True])
def test_adam_matches_numpy(device, bounded):
    rng = np.random.default_rng(1)
    n, steps = 200, 6
    x0 = rng.normal(size=n)
    grads = rng.normal(size=(steps, n)) * np.logspace(-3, 1, n)
    lo, hi = (x0 - 0.05, x0 + 0.05) if bounded else (None, None)
    if bounded:
        lo[:5] = hi[:5] = x0[:5]  # pinned elements
    hyper = dict(lr=0.03, beta1=0.8, beta2=0.95, eps=1e-4, decay=0.9)
    f32 = lambda a: wp.array(a.astype(np.float32), dtype=float, device=device)
    x, m, v, g = f32(x0), f32(0 * x0), f32(0 * x0), f32(0 * x0)
    step = wp.zeros(1, dtype=int, device=device)
    bounds = dict(lower=f32(lo), upper=f32(hi)) if bounded else {}
    for k in range(steps):
        g.assign(grads[k].astype(np.float32))
        optim.adam_step(x, g, m, v, step, **hyper, **bounds)
    want_x, want_m, want_v = np_adam(x0, grads, hyper["lr"], hyper["beta1"], hyper["beta2"], hyper["eps"],
                                     hyper["decay"], lo, hi)
    assert step.numpy()[0] == steps
    np.testing.assert_allclose(x.numpy(), want_x, rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(m.numpy(), want_m, rtol=1e-4, atol=1e-7)
    np.testing.assert_allclose(v.numpy(), want_v, rtol=1e-4, atol=1e-9)
    if bounded:
        assert (x.numpy()[:5] == x0[:5].astype(np.float32)).all()


# ---------------------------------------------------------------- gradients


TERMS = {
    "world": dict(self_collision_weight=0.0, velocity_weight=0.0, acceleration_weight=0.0, limit_weight=0.0),
    # self_eta 0.2 m: on these trajectories the link pairs that can touch stay more than 8 cm apart (the pairs
    # proven never to come within 1 cm are not in the model: robot/self_pairs.py)
    "self": dict(collision_weight=0.0, self_eta=0.2, self_collision_every_substep=True, velocity_weight=0.0,
                 acceleration_weight=0.0, limit_weight=0.0),
    "limits": dict(collision_weight=0.0, self_collision_weight=0.0, velocity_weight=0.0, acceleration_weight=0.0,
                   limit_margin=0.3),
    "smoothness": dict(collision_weight=0.0, self_collision_weight=0.0, limit_weight=0.0, acceleration_weight=0.01,
                       jerk_weight=1e-4),
    "all": dict(self_eta=0.08, limit_margin=0.3, jerk_weight=1e-4),
}


@pytest.mark.parametrize("term", list(TERMS))
def test_cost_gradient_matches_finite_differences(robot_cpu, endpoints, term):
    """Tape gradient of the total cost w.r.t. the waypoints vs central differences of the same float32 cost."""
    robot = robot_cpu
    c = TrajOptConfig(seeds=2, waypoints=6, substeps=3, check_substeps=3, eta=0.05, **TERMS[term])
    opt = TrajectoryOptimizer(robot, c, world=make_world("cpu", OBSTACLE))
    qs, qg = endpoints
    line = qs + np.linspace(0, 1, c.waypoints)[:, None] * (qg - qs)
    rng = np.random.default_rng(2)
    x = np.stack([line, line + rng.normal(0, 0.1, line.shape)])
    x[:, 1:-1] = np.clip(x[:, 1:-1], robot.joint_limits.lower, robot.joint_limits.upper)
    x[1, 2, 0] = robot.joint_limits.upper[0] - 0.1  # inside the 0.3 rad soft-limit margin
    x[0, 3, 3] = robot.joint_limits.lower[3] + 0.05
    x = x.astype(np.float32)

    def cost(xf):
        opt.x.assign(xf.ravel())
        opt._forward()
        return float(opt.total.numpy()[0])

    opt.x.assign(x.ravel())
    tape = wp.Tape()
    with tape:
        opt._forward()
    tape.backward(loss=opt.total)
    grad = opt.x.grad.numpy().reshape(x.shape).astype(np.float64)
    total = float(opt.total.numpy()[0])
    tape.zero()
    assert total > 1e-3, f"{term} cost is zero at the test trajectory"

    # Central differences at the coordinates with the largest gradients, plus a few random ones.
    flat = np.abs(grad).ravel()
    idx = np.unique(np.concatenate([np.argsort(flat)[-12:], rng.choice(flat.size, 8, replace=False)]))
    eps = 2e-3  # [rad]: float32 costs of magnitude ~1 leave ~1e-3 of rounding in each difference
    fd = []
    for i in idx:
        xp, xm = x.copy().ravel(), x.copy().ravel()
        xp[i] += eps
        xm[i] -= eps
        fd.append((cost(xp) - cost(xm)) / (2 * eps))
    fd = np.array(fd)
    g = grad.ravel()[idx]
    assert np.abs(g).max() > 1e-2
    np.testing.assert_allclose(g, fd, rtol=3e-2, atol=3e-3 * max(1.0, np.abs(fd).max()))


# ---------------------------------------------------------------- queries


@pytest.fixture(scope="module")
def optimizer(robot_cpu):
    return TrajectoryOptimizer(robot_cpu, TrajOptConfig())


def test_obstacle_query_is_collision_free(robot, endpoints):
    """The straight line hits a post on the table; the answer clears it at 10x its own sub-step density."""
    qs, qg = endpoints
    world = make_world(robot.device, OBSTACLE)
    line = resample(np.stack([qs, qg]), 400)
    assert robot.world_collision(line, world)[1].min() < 0  # the straight line collides
    opt = TrajectoryOptimizer(robot, TrajOptConfig.for_device(robot.device), world=world)
    res = opt.optimize(qs, qg, seed=0)
    c = opt.config  # rounds stop at the first block of check_every iterations after which a seed is certified
    assert res.success and 0 < res.iterations <= c.iterations and res.iterations % c.check_every == 0
    assert res.path.shape == (opt.config.waypoints, robot.dof)
    dense = resample(res.path, 10 * opt.config.substeps)
    _, world_clearance = robot.world_collision(dense, world)
    _, self_clearance = robot.self_collision(dense)
    assert world_clearance.min() > 0 and self_clearance.min() > 0
    assert robot.within_limits(dense).all()
    # the reported clearance is a certificate: a lower bound of the path's clearance, never above it
    assert 0 <= res.min_clearance <= min(world_clearance.min(), self_clearance.min()) + 1e-4
    # endpoints exactly pinned, on the device buffer (float32) and in the answer
    x = opt.x.numpy().reshape(opt.config.seeds, opt.config.waypoints, robot.dof)
    assert (x[:, 0] == qs.astype(np.float32)).all() and (x[:, -1] == qg.astype(np.float32)).all()
    assert (res.path[0] == qs).all() and (res.path[-1] == qg).all()
    assert res.seed_costs.shape == res.seed_clearance.shape == (opt.config.seeds,)
    assert res.cost == pytest.approx(res.seed_costs[res.best_seed])


@pytest.mark.parametrize("straight_line_first", [True, False])
def test_free_space_returns_straight_line(robot_cpu, endpoints, straight_line_first):
    qs, qg = endpoints
    c = TrajOptConfig(straight_line_first=straight_line_first)
    opt = TrajectoryOptimizer(robot_cpu, c, world=make_world("cpu"))
    res = opt.optimize(qs, qg)
    line = qs + np.linspace(0, 1, c.waypoints)[:, None] * (qg - qs)
    assert res.success and res.min_clearance > 0
    if straight_line_first:
        assert res.iterations == 0
        np.testing.assert_allclose(res.path, line, atol=1e-12)
    else:
        assert res.best_seed == 0 and res.iterations == c.check_every  # certified after the first block
        assert np.abs(res.path - line).max() < 0.03  # [rad]: Adam noise only (a 10-iteration block, lr not yet decayed)


def test_same_seed_same_path(robot_cpu, endpoints, optimizer):
    qs, qg = endpoints
    world = make_world("cpu", OBSTACLE)
    optimizer.set_world(world)
    a = optimizer.optimize(qs, qg, seed=5)
    b = optimizer.optimize(qs, qg, seed=5)
    other = TrajectoryOptimizer(robot_cpu, TrajOptConfig(), world=world).optimize(qs, qg, seed=5)
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_array_equal(a.path, other.path)
    np.testing.assert_array_equal(a.seed_costs, other.seed_costs)


def test_per_sphere_kernels_plan_as_the_link_broadphase(robot_cpu, endpoints):
    """link_broadphase=False optimizes with the per-sphere world gradient and dense check, which differ from the
    broadphase kernels only in float32 summation order: the same query gives the same answer (path to 1e-4 rad,
    cost, success, iterations). Both certified clearances are lower bounds of the path's (the broadphase's is
    not exact above SELF_CHECK_EXACT_BELOW, so the two may differ there)."""
    qs, qg = endpoints
    world = make_world("cpu", OBSTACLE)
    a, b = (TrajectoryOptimizer(robot_cpu, TrajOptConfig(link_broadphase=flag), world=world).optimize(qs, qg, seed=3)
            for flag in (True, False))
    assert a.success and b.success and a.iterations == b.iterations > 0
    np.testing.assert_allclose(a.path, b.path, atol=1e-4)
    assert a.cost == pytest.approx(b.cost, rel=1e-3)
    dense = resample(a.path, 40)
    truth = min(robot_cpu.world_collision(dense, world)[1].min(), robot_cpu.self_collision(dense)[1].min())
    assert 0 < a.min_clearance <= truth + 1e-4 and 0 < b.min_clearance <= truth + 1e-4


def test_bad_inputs(robot_cpu, endpoints, optimizer):
    qs, qg = endpoints
    with pytest.raises(InputError, match="shape"):
        optimizer.optimize(qs[:6], qg)
    with pytest.raises(InputError, match="shape"):
        optimizer.optimize(np.stack([qs, qs]), qg)
    with pytest.raises(InputError, match="NaN"):
        optimizer.optimize(qs, np.full(7, np.nan))
    bad = qg.copy()
    bad[3] = 0.5  # joint 4 upper limit is -0.07 rad
    with pytest.raises(JointLimitError):
        optimizer.optimize(qs, bad)
    with pytest.raises(InputError, match="CollisionWorld"):
        optimizer.set_world("table")
    for field, value in [("seeds", 0), ("waypoints", 2), ("learning_rate", 0.0), ("eta", -1.0), ("beta1", 1.0),
                         ("substeps", 1.5)]:
        with pytest.raises(InputError, match=field):
            TrajectoryOptimizer(robot_cpu, dataclasses.replace(TrajOptConfig(), **{field: value}))


@pytest.mark.skipif(not wp.is_cuda_available(), reason="CUDA graphs need a GPU")
@pytest.mark.parametrize("sampling", ["off", "always"])
def test_cuda_graph_matches_plain_launches(endpoints, sampling):
    """The captured iteration and sampling update (graph replays) compute what the same launches compute
    one by one."""
    from tiptop_warp.robot import load_robot

    robot = load_robot("franka_panda", device="cuda")
    qs, qg = endpoints
    world = make_world("cuda", OBSTACLE)
    # GPU float atomics sum in no fixed order, and the sampling update's exponential weights amplify that to
    # ~2e-3 relative (H100); noise of a wrong step changes the costs by 7 % median, 58 % max (CPU, same setup)
    rtol = 1e-4 if sampling == "off" else 1e-2
    answers = []
    for graph in (True, False):
        c = TrajOptConfig.for_device("cuda", iterations=3, graph_chunk=3, use_graph=graph, sampling=sampling,
                                     sampling_iterations=2, straight_line_first=False)
        opt = TrajectoryOptimizer(robot, c, world=world)
        assert opt.use_graph == graph
        res = opt.optimize(qs, qg, seed=1)
        answers.append((opt.x.numpy().copy(), res))
        res2 = opt.optimize(qs, qg, seed=1)  # replays the captured graphs
        np.testing.assert_allclose(res2.seed_costs, res.seed_costs, rtol=rtol)
    (xa, ra), (xb, rb) = answers
    if sampling == "off":
        np.testing.assert_allclose(xa, xb, atol=1e-4)
    else:  # the few entries that the atomics' order reaches move by up to ~2e-2 rad (H100); the rest agree
        close = np.abs(xa - xb) < 1e-3
        assert close.mean() > 0.97 and np.abs(xa - xb).max() < 0.05, (close.mean(), np.abs(xa - xb).max())
    np.testing.assert_allclose(ra.seed_costs, rb.seed_costs, rtol=max(rtol, 1e-3))
    np.testing.assert_allclose(ra.seed_clearance, rb.seed_clearance, atol=1e-4)


def test_padded_world_collides_like_the_original(robot):
    """The fixed-capacity world copy that CUDA graphs use: padding primitives never change a clearance."""
    device = robot.device
    from tiptop_warp.planning.motion.trajopt import WORLD_MIN_CAPACITY, padded_world

    rng = np.random.default_rng(4)
    boxes = (np.c_[rng.uniform(0.2, 0.6, (5, 3)), np.zeros((5, 3)), np.ones(5)], rng.uniform(0.02, 0.1, (5, 3)))
    world = col.CollisionWorld.from_numpy(
        boxes=boxes, planes=(np.array([[0.0, 0.0, 1.0]]), np.array([-0.01])),
        spheres=(np.array([[0.4, 0.2, 0.3]]), np.array([0.05])),
        capsules=(np.array([[0.3, -0.2, 0.1]]), np.array([[0.3, -0.2, 0.4]]), np.array([0.03])), device=device)
    padded, grown = padded_world(world)
    assert grown and padded.box_world_from_box.shape[0] == 8 and padded.plane_normals.shape[0] == WORLD_MIN_CAPACITY
    q = random_configurations(robot, 32, seed=5)
    # costs are atomic float sums (their order varies on a GPU); clearances are atomic minima (exact)
    np.testing.assert_allclose(robot.world_collision(q, padded, eta=0.02)[0],
                               robot.world_collision(q, world, eta=0.02)[0], rtol=1e-6, atol=1e-7)
    np.testing.assert_array_equal(robot.world_collision(q, padded)[1], robot.world_collision(q, world)[1])
    smaller = col.CollisionWorld.from_numpy(boxes=(boxes[0][:2], boxes[1][:2]), device=device)
    again, grown = padded_world(smaller, padded)
    assert not grown and again.box_world_from_box.ptr == padded.box_world_from_box.ptr  # buffers reused
    np.testing.assert_array_equal(robot.world_collision(q, again)[1], robot.world_collision(q, smaller)[1])


def test_attached_object_is_avoided(robot_cpu, endpoints):
    """A held box (spheres in the TCP frame) must clear the post too; detaching restores the robot's spheres."""
    from tiptop_warp.planning.world import Box, PlanningWorld, SphereSet

    qs, qg = endpoints
    opt = TrajectoryOptimizer(robot_cpu, TrajOptConfig())
    count = opt.spheres.count
    held = SphereSet("held", centres=[[0.0, 0.0, 0.06], [0.0, 0.0, 0.12]], radii=[0.04, 0.04])  # below the TCP
    post = Box("post", pose=np.eye(4), size=2 * OBSTACLE[1])
    post_pose = np.eye(4)
    post_pose[:3, 3] = OBSTACLE[0][:3]
    world = PlanningWorld(obstacles=(dataclasses.replace(post, pose=post_pose),), attached=held)
    opt.set_world(world)  # a PlanningWorld: obstacles, and the held object through set_attached
    assert opt.spheres.count == count + 2
    res = opt.optimize(qs, qg)
    assert res.success
    # Independent check of the held spheres: TCP poses of the dense path, spheres against the post.
    dense = resample(res.path, 10 * opt.config.substeps)
    tcp = robot_cpu.tcp_pose(dense)
    centres = tcp[:, None, :3, :3] @ held.centres[None, :, :, None]
    centres = centres[..., 0] + tcp[:, None, :3, 3]
    local = np.abs(centres - OBSTACLE[0][:3]) - OBSTACLE[1]
    sdf = np.linalg.norm(np.maximum(local, 0), axis=-1) + np.minimum(local.max(-1), 0)
    assert (sdf - held.radii).min() > 0
    opt.set_attached(None)
    assert opt.spheres.count == count


def test_registry_entry_point(robot_cpu, endpoints):
    """`plan_trajopt(problem)` (what the planner registry calls) on a stand-in MotionProblem."""
    import types

    from tiptop_warp.planning.motion.trajopt import plan_trajopt
    from tiptop_warp.planning.world import Box, PlanningWorld

    qs, qg = endpoints
    table, post = np.eye(4), np.eye(4)
    table[:3, 3], post[:3, 3] = TABLE[0][:3], OBSTACLE[0][:3]
    world = PlanningWorld(obstacles=(Box("table", table, 2 * TABLE[1]), Box("post", post, 2 * OBSTACLE[1])))
    checker = types.SimpleNamespace(margin=0.005, collision_world=world.collision_world("cpu"))
    problem = types.SimpleNamespace(robot=robot_cpu, world=world, checker=checker, q_start=qs, q_goal=qg, seed=0,
                                    options={"iterations": 30, "check_every": 30, "rrt_range": 0.3},
                                    deadline=float("inf"), check_deadline=lambda name, detail="": None)
    try:
        out = plan_trajopt(problem)
    except ImportError:
        pytest.skip("tiptop_warp.planning.motion.problem is not importable yet")
    assert out.path.shape[1] == robot_cpu.dof and (out.path[0] == qs).all() and (out.path[-1] == qg).all()
    assert out.stats["iterations"] == 30
    _, clearance = robot_cpu.world_collision(resample(out.path, 40), make_world("cpu", OBSTACLE))
    assert clearance.min() > 0.005


def test_lipschitz_bound_and_certified_clearance(robot_cpu):
    """No sphere centre moves more than sum_j L_j |dq_j|; the certified per-seed clearance matches its twin."""
    from tiptop_warp.planning.motion.trajopt import lipschitz_bounds

    robot = robot_cpu
    L = lipschitz_bounds(robot, SphereModel.of_robot(robot))
    rng = np.random.default_rng(6)
    q = random_configurations(robot, 500, seed=7)
    q2 = np.clip(q + rng.normal(0, 2e-3, q.shape), robot.joint_limits.lower, robot.joint_limits.upper)
    moved = np.linalg.norm(robot.spheres(q2)[..., :3] - robot.spheres(q)[..., :3], axis=-1).max(1)
    assert (moved <= np.abs(q2 - q) @ L).all()

    K, P = 3, 5
    qs = rng.uniform(-0.3, 0.3, (K * P, robot.dof)).astype(np.float32)
    wmin, smin = rng.uniform(0, 0.2, K * P), rng.uniform(0, 0.2, K * P)
    f32 = lambda a: wp.array(np.asarray(a, np.float32), dtype=float, device="cpu")
    out, at_samples = (wp.full(K, col.CLEARANCE_INIT, dtype=float, device="cpu") for _ in range(2))
    wp.launch(rollout.certified_seed_min_kernel, dim=K * P, device="cpu",
              inputs=[f32(wmin), f32(smin), wp.array(qs, dtype=float, device="cpu"), f32(L), P],
              outputs=[out, at_samples])
    d = (np.abs(np.diff(qs.reshape(K, P, -1), axis=1)) @ L)  # [K, P - 1] motion bound of each segment
    w, s = wmin.reshape(K, P), smin.reshape(K, P)
    want = np.minimum((w[:, 1:] + w[:, :-1] - d) / 2, (s[:, 1:] + s[:, :-1] - 2 * d) / 2).min(1)
    np.testing.assert_allclose(out.numpy(), want, atol=1e-6)
    np.testing.assert_allclose(at_samples.numpy(), np.minimum(w, s).min(1), atol=1e-7)


def test_sparse_check_is_refined_near_a_tight_goal(robot_cpu, endpoints):
    """With one check sample per interval the straight line to a goal 1.5 cm from a box is free at its samples
    but not certified; the refinement certifies it, and a dense independent check agrees."""
    qs, qg = endpoints
    tcp = robot_cpu.tcp_pose(qg)[0]
    wall = (np.array([*(tcp[:3, 3] + [0.0, 0.1, 0.0]), 0, 0, 0, 1.0]), np.array([0.2, 0.01, 0.2]))
    world = make_world("cpu", wall)
    goal_clearance = robot_cpu.world_collision(qg, world)[1][0]
    shift = goal_clearance - 0.015  # move the wall so that the goal is 1.5 cm from it
    wall = (wall[0] - np.array([0.0, shift, 0, 0, 0, 0, 0]), wall[1])
    world = make_world("cpu", wall)
    assert abs(robot_cpu.world_collision(qg, world)[1][0] - 0.015) < 2e-3
    dense = resample(np.stack([qs, qg]), 2000)
    assert robot_cpu.world_collision(dense, world)[1].min() > 0  # the straight line is free
    c = TrajOptConfig(waypoints=6, check_substeps=1)
    opt = TrajectoryOptimizer(robot_cpu, c, world=world)
    res = opt.optimize(qs, qg)
    assert res.success and res.iterations == 0 and 0 <= res.min_clearance <= 0.015
    assert float(opt.seed_clearance.numpy()[0]) < 0  # the coarse check alone could not certify it



def test_sparse_check_is_refined_after_the_first_block(robot_cpu, endpoints):
    """Seeds that are free at their sparse check samples but not certified get the finer check after every
    block, not only after the round's last: with the tight goal above and the straight-line shortcut off, the
    round stops after its first block of iterations (it would otherwise run all of them)."""
    qs, qg = endpoints
    tcp = robot_cpu.tcp_pose(qg)[0]
    wall = (np.array([*(tcp[:3, 3] + [0.0, 0.1, 0.0]), 0, 0, 0, 1.0]), np.array([0.2, 0.01, 0.2]))
    shift = robot_cpu.world_collision(qg, make_world("cpu", wall))[1][0] - 0.015
    world = make_world("cpu", (wall[0] - np.array([0.0, shift, 0, 0, 0, 0, 0]), wall[1]))
    c = TrajOptConfig(waypoints=6, check_substeps=1, iterations=40, check_every=10, straight_line_first=False,
                      retries=0, dense_check="all")  # the device check fills seed_clearance
    opt = TrajectoryOptimizer(robot_cpu, c, world=world)
    res = opt.optimize(qs, qg)
    assert res.success and res.iterations == c.check_every
    assert (opt.seed_clearance.numpy() < 0).all()  # the sparse check alone certified no seed
    dense = resample(res.path, 2000)
    assert robot_cpu.world_collision(dense, world)[1].min() > 0 and robot_cpu.self_collision(dense)[1].min() > 0

def test_graph_path_replays_like_plain_launches_on_cpu(robot_cpu, endpoints):
    """Warp also captures graphs on the CPU (replayed in C++), which lets the CPU suite exercise the capture
    logic that CUDA uses: device-side Adam step counter, padded world buffers kept across set_world (no
    re-capture), re-capture when a primitive type outgrows its buffer."""
    qs, qg = endpoints
    c = TrajOptConfig(iterations=20, graph_chunk=10, straight_line_first=False, dense_check="all")
    post2 = (OBSTACLE[0] + np.array([0.05, 0.05, 0, 0, 0, 0, 0]), OBSTACLE[1])
    many = [(np.array([0.3 + 0.1 * i, -0.5, 0.1, 0, 0, 0, 1.0]), np.full(3, 0.02)) for i in range(5)]
    worlds = [make_world("cpu", OBSTACLE), make_world("cpu", post2), make_world("cpu", OBSTACLE, *many)]
    plain = TrajectoryOptimizer(robot_cpu, c, world=worlds[0])
    graph = TrajectoryOptimizer(robot_cpu, c, world=worlds[0])
    graph.use_graph = True  # production code enables this on CUDA only
    graph.set_world(worlds[0])
    captured = None
    for i, world in enumerate(worlds):
        plain.set_world(world)
        graph.set_world(world)
        if i == 1:
            assert graph._graphs == captured  # same buffers: the captured graphs are kept
        a, b = plain.optimize(qs, qg, seed=i), graph.optimize(qs, qg, seed=i)
        np.testing.assert_array_equal(a.path, b.path)
        np.testing.assert_array_equal(a.seed_costs, b.seed_costs)
        np.testing.assert_array_equal(a.seed_clearance, b.seed_clearance)
        assert b.success
        if i == 0:
            captured = dict(graph._graphs)
            assert set(captured) == {"seed", "iterate10", "evaluate"}
    assert graph._graphs["evaluate"] is not captured["evaluate"]  # 6 boxes outgrew the 4-box buffer


def test_retry_seed_paths(robot_cpu, endpoints):
    """Retry seeds: [K, T, dof], endpoints pinned, inside the limits, the same for the same generator."""
    from tiptop_warp.planning.motion.trajopt.seeding import endpoint_retracts, retry_seed_paths

    qs, qg = endpoints
    c = TrajOptConfig(retry_candidates=16)
    opt = TrajectoryOptimizer(robot_cpu, c, world=make_world("cpu", OBSTACLE))
    retracts = endpoint_retracts(robot_cpu, qs, qg)
    assert (retracts[0][0] == qs).all() and (retracts[1][0] == qg).all()  # the endpoints are knots too
    a = retry_seed_paths(robot_cpu, c, qs, qg, np.random.default_rng([0, 1]), opt._clearances_of, retracts)
    b = retry_seed_paths(robot_cpu, c, qs, qg, np.random.default_rng([0, 1]), opt._clearances_of,
                         endpoint_retracts(robot_cpu, qs, qg))
    assert a.shape == (c.seeds, c.waypoints, robot_cpu.dof)
    np.testing.assert_array_equal(a, b)
    assert (a[:, 0] == qs).all() and (a[:, -1] == qg).all()
    assert robot_cpu.within_limits(a.reshape(-1, robot_cpu.dof)).all()


@pytest.mark.parametrize("use_graph", [False, True])
def test_retry_round_rescues_a_failed_query(robot_cpu, endpoints, use_graph):
    """Only straight-line seeds and no iterations: the first round fails on the post; a retry round from
    clearance-chosen seeds succeeds (the same with the CPU graph path), and an independent check agrees."""
    qs, qg = endpoints
    world = make_world("cpu", OBSTACLE)
    c = TrajOptConfig(seeds=2, via_home=False, seed_noise=0.0, iterations=0, straight_line_first=False, retries=0)
    assert not TrajectoryOptimizer(robot_cpu, c, world=world).optimize(qs, qg).success
    opt = TrajectoryOptimizer(robot_cpu, dataclasses.replace(c, retries=2), world=world)
    opt.use_graph = use_graph
    opt.set_world(world)
    res = opt.optimize(qs, qg, seed=3)
    assert res.success and res.iterations == 0
    dense = resample(res.path, 40)
    assert robot_cpu.world_collision(dense, world)[1].min() > 0 and robot_cpu.self_collision(dense)[1].min() > 0


def test_candidate_check_certifies_like_the_device_check(robot_cpu, endpoints):
    """dense_check="candidates" (only seeds free at their cost samples, certified on the host) gives the same
    certified seeds and, for the seeds it checks, the same certified clearance as the device check of every
    seed; for the others it reports an upper bound of it. Seeds: the line through the post and bumps around it."""
    from tiptop_warp.planning.motion.trajopt.seeding import random_via_points

    qs, qg = endpoints
    world = make_world("cpu", OBSTACLE)
    out = {}
    for mode in ("all", "candidates"):
        c = TrajOptConfig(seeds=8, seed_noise=0.9, dense_check=mode)
        opt = TrajectoryOptimizer(robot_cpu, c, world=world)
        opt._set_query(qs, qg, *random_via_points(robot_cpu, c, qs, qg, np.random.default_rng(4)))
        opt._seed()
        out[mode] = opt._evaluate(0.002)
        cost_samples = opt.world_min.numpy().reshape(c.seeds, -1).min(axis=1)
    (xa, ca, cla, oka), (xb, cb, clb, okb) = out["all"], out["candidates"]
    np.testing.assert_array_equal(xa, xb)
    np.testing.assert_allclose(ca, cb, rtol=1e-6)
    checked = cost_samples >= 0.002
    assert checked.any() and not checked.all() and oka.any()  # the seeds cover both cases
    np.testing.assert_array_equal(oka, okb)
    np.testing.assert_allclose(clb[checked], cla[checked], atol=1e-5)
    assert (clb[~checked] >= cla[~checked] - 1e-6).all() and (clb[~checked] < 0.002).all()


def test_refinement_gives_up_past_its_sample_budget():
    """A path that grazes the margin along its whole length cannot be certified by subdivision: the refinement
    stops before it would hold more than REFINE_MAX_SAMPLES samples instead of splitting 32-fold per pass."""
    from tiptop_warp.planning.motion.trajopt.certify import REFINE_MAX_SAMPLES, refine_clearance

    margin = 0.002
    q = np.linspace(0.0, 1.0, 50)[:, None] * np.ones(7)
    calls = []

    def clearances_of(x):  # 1 um above the margin everywhere, the self clearance far away
        calls.append(len(x))
        return np.full(len(x), margin + 1e-6), np.full(len(x), 1.0)

    world, own = clearances_of(q)
    calls.clear()
    c = refine_clearance(q, world, own, margin, np.ones(7), clearances_of)
    assert c < margin  # the Lipschitz bound stays below the margin on every piece
    assert 0 < len(calls) and len(q) + sum(calls) <= REFINE_MAX_SAMPLES
