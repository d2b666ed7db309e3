"""Tape-free trajectory-optimizer gradient (kernels/trajopt_grad.py, kernels/sdf_grad.py): the analytic SDF
gradients against central differences of collision.py's distances, and the whole waypoint gradient against
wp.Tape through the forward cost kernels (itself checked against finite differences in test_trajopt.py) and
against central differences directly."""

import numpy as np
import pytest
import warp as wp
from conftest import DEVICES
from test_trajopt import OBSTACLE, TABLE, TERMS, endpoints, make_world  # noqa: F401 (fixture)

from tiptop_warp.kernels import collision as col
from tiptop_warp.kernels import sdf_grad
from tiptop_warp.planning.motion.trajopt import TrajectoryOptimizer, TrajOptConfig


def every_kind_world(device):
    """One primitive of each kind around the Franka's workspace (table, post, plane, ball, capsule, can)."""
    tilted = (np.array([0.45, 0.25, 0.3, 0.0, 0.0, 0.3826834, 0.9238795]), np.array([0.05, 0.1, 0.04]))
    boxes = [TABLE, OBSTACLE, tilted]
    return col.CollisionWorld.from_numpy(
        boxes=(np.stack([b[0] for b in boxes]), np.stack([b[1] for b in boxes])),
        planes=(np.array([[0.0, 0.0, 1.0]]), np.array([-0.05])),
        spheres=(np.array([[0.45, -0.2, 0.35]]), np.array([0.07])),
        capsules=(np.array([[0.3, 0.3, 0.1]]), np.array([[0.5, -0.1, 0.5]]), np.array([0.03])),
        cylinders=(np.array([[0.55, 0.1, 0.2, 0.5, 0.0, 0.0, 0.8660254]]), np.array([0.05]), np.array([0.12])),
        device=device)


@wp.kernel
def clearance_and_grad_kernel(points: wp.array(dtype=wp.vec3), world: col.Primitives, kind: int, k: int,
                              h: float, dist: wp.array(dtype=float), grad: wp.array(dtype=wp.vec3),
                              fd: wp.array(dtype=wp.vec3), reference: wp.array(dtype=float)):
    i = wp.tid()
    p = points[i]
    d, g = sdf_grad.primitive_clearance_grad(p, 0.0, world, kind, k)
    dist[i] = d
    grad[i] = g
    reference[i] = col.primitive_clearance(p, 0.0, world, kind, k)
    e = wp.vec3(0.0)
    for a in range(3):
        step = wp.vec3(0.0)
        if a == 0:
            step = wp.vec3(h, 0.0, 0.0)
        elif a == 1:
            step = wp.vec3(0.0, h, 0.0)
        else:
            step = wp.vec3(0.0, 0.0, h)
        diff = (col.primitive_clearance(p + step, 0.0, world, kind, k)
                - col.primitive_clearance(p - step, 0.0, world, kind, k)) / (2.0 * h)
        if a == 0:
            e = wp.vec3(diff, e[1], e[2])
        elif a == 1:
            e = wp.vec3(e[0], diff, e[2])
        else:
            e = wp.vec3(e[0], e[1], diff)
    fd[i] = e


@pytest.mark.parametrize("device", DEVICES)
@pytest.mark.parametrize("kind,k", [(0, 2), (1, 0), (2, 0), (3, 0), (4, 0)], ids=["box", "plane", "sphere",
                                                                             "capsule", "cylinder"])
def test_sdf_gradients_match_central_differences(device, kind, k):
    """Distances equal collision.py's; gradients match central differences away from the SDFs' kinks (only
    points whose difference stencil straddles an edge, axis or medial surface may differ: < 2 % of them)."""
    world = every_kind_world(device)
    rng = np.random.default_rng(kind)
    centre = {0: [0.45, 0.25, 0.3], 1: [0.5, 0.0, -0.05], 2: [0.45, -0.2, 0.35], 3: [0.4, 0.1, 0.3],
              4: [0.55, 0.1, 0.2]}[kind]
    pts = rng.uniform(-0.2, 0.2, (4000, 3)) + centre
    n = len(pts)
    points = wp.array(pts.astype(np.float32), dtype=wp.vec3, device=device)
    dist, ref = wp.zeros(n, dtype=float, device=device), wp.zeros(n, dtype=float, device=device)
    grad, fd = wp.zeros(n, dtype=wp.vec3, device=device), wp.zeros(n, dtype=wp.vec3, device=device)
    wp.launch(clearance_and_grad_kernel, dim=n, inputs=[points, world.primitives(), kind, k, 1e-3],
              outputs=[dist, grad, fd, ref], device=device)
    np.testing.assert_allclose(dist.numpy(), ref.numpy(), atol=1e-6)
    g, f = grad.numpy(), fd.numpy()
    np.testing.assert_allclose(np.linalg.norm(g, axis=1), 1.0, atol=1e-4)  # SDFs have unit gradients
    agree = np.linalg.norm(g - f, axis=1) < 1e-2
    assert agree.mean() > 0.98, f"{(~agree).sum()} of {n} gradients differ from central differences"


def gradients(opt, x):
    """(analytic, tape) d total / d x at waypoints x [K, T, dof]."""
    out = []
    for fn in (opt._analytic_gradient, opt._tape_gradient):
        opt.x.assign(x.ravel())
        fn()
        out.append(opt.x.grad.numpy().reshape(x.shape).astype(np.float64))
    return out


def perturbed_seeds(robot, qs, qg, T: int, K: int, seed: int) -> np.ndarray:
    """K trajectories around the straight line (seed 0 the line itself), clipped to the limits, float32."""
    line = qs + np.linspace(0, 1, T)[:, None] * (qg - qs)
    rng = np.random.default_rng(seed)
    x = np.stack([line] + [line + rng.normal(0, 0.15, line.shape) for _ in range(K - 1)])
    x[:, 0], x[:, -1] = qs, qg
    x[:, 1:-1] = np.clip(x[:, 1:-1], robot.joint_limits.lower + 0.01, robot.joint_limits.upper - 0.01)
    x[1, 2, 0] = robot.joint_limits.upper[0] - 0.1  # inside a 0.3 rad soft-limit margin
    return x.astype(np.float32)


@pytest.mark.parametrize("term", list(TERMS))
def test_analytic_gradient_matches_tape(robot, endpoints, term):
    """Every cost term's analytic waypoint gradient equals wp.Tape's through the forward kernels."""
    c = TrajOptConfig(seeds=4, waypoints=8, substeps=3, check_substeps=3, eta=0.05, use_graph=False,
                      **TERMS[term])
    opt = TrajectoryOptimizer(robot, c, world=every_kind_world(robot.device))
    x = perturbed_seeds(robot, *endpoints, c.waypoints, c.seeds, seed=3)
    analytic, tape = gradients(opt, x)
    scale = np.abs(tape).max()
    assert scale > 1e-2, f"{term}: the test trajectories cost nothing"
    np.testing.assert_allclose(analytic, tape, rtol=1e-3, atol=2e-4 * scale)


def test_analytic_gradient_with_attached_object(robot_cpu, endpoints):
    """Spheres attached to the TCP (a held object) get the same gradient both ways."""
    c = TrajOptConfig(seeds=3, waypoints=7, substeps=2, eta=0.05, self_eta=0.08, use_graph=False)
    opt = TrajectoryOptimizer(robot_cpu, c, world=make_world("cpu", OBSTACLE))
    opt.set_attached(np.array([[0.0, 0.0, 0.03], [0.0, 0.04, 0.03]]), np.array([0.03, 0.03]))
    x = perturbed_seeds(robot_cpu, *endpoints, c.waypoints, c.seeds, seed=5)
    analytic, tape = gradients(opt, x)
    np.testing.assert_allclose(analytic, tape, rtol=1e-3, atol=2e-4 * np.abs(tape).max())


def test_analytic_gradient_matches_central_differences(robot_cpu, endpoints):
    """Directional derivatives of the float32 total cost along random directions vs the analytic gradient."""
    c = TrajOptConfig(seeds=2, waypoints=6, substeps=3, eta=0.05, use_graph=False, **TERMS["all"])
    opt = TrajectoryOptimizer(robot_cpu, c, world=every_kind_world("cpu"))
    x = perturbed_seeds(robot_cpu, *endpoints, c.waypoints, c.seeds, seed=7)
    grad = gradients(opt, x)[0]

    def cost(xf):
        opt.x.assign(xf.ravel())
        opt._forward()
        return float(opt.total.numpy()[0])

    rng = np.random.default_rng(0)
    eps = 1e-3  # [rad]: the box SDF is only C0 inside a box, and the 178-sphere model meets more of its kinks
    for _ in range(6):
        v = rng.normal(size=x.shape)
        v[:, [0, -1]] = 0.0
        v /= np.linalg.norm(v)
        fd = (cost(x + eps * v.astype(np.float32)) - cost(x - eps * v.astype(np.float32))) / (2 * eps)
        assert abs(fd - float((grad * v).sum())) < 3e-2 * max(1.0, abs(fd)), (fd, float((grad * v).sum()))


def test_analytic_and_tape_queries_agree(robot_cpu, endpoints):
    """A whole obstacle query optimizes to the same certified path with either gradient (float32 rounding
    apart)."""
    world = make_world("cpu", OBSTACLE)
    results = []
    for mode in ("analytic", "tape"):
        opt = TrajectoryOptimizer(robot_cpu, TrajOptConfig(gradient=mode, straight_line_first=False), world=world)
        results.append(opt.optimize(*endpoints, seed=0))
    a, t = results
    assert a.success and t.success
    np.testing.assert_allclose(a.path, t.path, atol=2e-3)


def test_link_broadphase_world_gradient_equals_the_per_sphere_kernel(robot):
    """world_link_grad (a link's bound first) gives world_sphere_grad's centres and gradients exactly where the
    gradient is nonzero, on random configurations near every kind of primitive."""
    from conftest import random_configurations

    from tiptop_warp.kernels import kinematics as kin
    from tiptop_warp.kernels import trajopt_grad

    d, world = robot.device, every_kind_world(robot.device)
    q = wp.array(random_configurations(robot, 256, seed=9).astype(np.float32), dtype=float, device=d)
    link_pose = wp.zeros((256, len(robot.link_names)), dtype=wp.transform, device=d)
    kin.fk_links(robot.arrays, q, link_pose)
    S = robot.collision.sphere_count
    out = [(wp.zeros((256, S), dtype=wp.vec3, device=d), wp.zeros((256, S), dtype=wp.vec3, device=d)) for _ in range(2)]
    a = robot.arrays
    trajopt_grad.world_sphere_grad(link_pose, a.sphere_link, a.sphere_local, a.sphere_radius, world.primitives(),
                                   eta=0.05, weight=2.0, centres=out[0][0], sphere_grad=out[0][1])
    trajopt_grad.world_link_grad(link_pose, robot.collision.spheres, world.primitives(), eta=0.05, weight=2.0,
                                 centres=out[1][0], sphere_grad=out[1][1])
    ref, got = out[0][1].numpy(), out[1][1].numpy()
    assert (np.abs(ref).max(-1) > 0).mean() > 0.01  # some spheres are near something
    np.testing.assert_allclose(out[1][0].numpy(), out[0][0].numpy(), atol=1e-6)
    np.testing.assert_allclose(got, ref, rtol=1e-5, atol=1e-6)


def test_joint_gradient_from_sphere_runs_or_a_scan_equals_numpy(robot):
    """joint_grad gives the same d cost / d q from the per-link sphere runs and from the scan of every sphere's
    link, and both equal a NumPy twin of the Jacobian transpose (sum over the spheres below each revolute joint
    of f . (w x (c - o))), on random sphere gradients at random configurations."""
    from conftest import random_configurations

    from tiptop_warp.kernels import kinematics as kin
    from tiptop_warp.kernels import trajopt_grad

    d, n = robot.device, 16
    q = random_configurations(robot, n, seed=4)
    link_pose = wp.zeros((n, len(robot.link_names)), dtype=wp.transform, device=d)
    kin.fk_links(robot.arrays, wp.array(q.astype(np.float32), dtype=float, device=d), link_pose)
    S, L = robot.collision.sphere_count, len(robot.link_names)
    centres = wp.zeros((n, S), dtype=wp.vec3, device=d)
    kin.sphere_centres(robot.arrays, link_pose, centres)
    f = np.random.default_rng(2).normal(size=(n, S, 3)).astype(np.float32)
    grad = wp.array(f, dtype=wp.vec3, device=d)
    tree = kin.link_tree(robot.arrays)
    got = []
    for runs in (robot.collision.spheres, None):
        scratch = [wp.zeros((n, L), dtype=wp.vec3, device=d) for _ in range(2)]
        q_grad = wp.zeros((n, robot.dof), dtype=float, device=d)
        trajopt_grad.joint_grad(link_pose, centres, grad, tree, runs=runs, sphere_link=robot.arrays.sphere_link,
                                force=scratch[0], moment=scratch[1], q_grad=q_grad)
        got.append(q_grad.numpy())
    np.testing.assert_allclose(got[0], got[1], rtol=1e-4, atol=1e-4)
    # NumPy twin: joint j of link l moves every sphere of l's subtree about its world axis through its origin
    poses, c = link_pose.numpy(), centres.numpy()
    parent, qi = tree.parent.numpy(), tree.q_index.numpy()
    axis_local, jtype = tree.joint_axis.numpy(), tree.joint_type.numpy()
    link = robot.arrays.sphere_link.numpy()
    below = np.eye(L, dtype=bool)  # below[a, b]: b is a or a descendant of a
    for b in range(L):
        p = parent[b]
        while p >= 0:
            below[p, b] = True
            p = parent[p]
    ref = np.zeros((n, robot.dof))
    for i in range(n):
        for l in np.flatnonzero(qi >= 0):
            if jtype[l] != kin.JOINT_REVOLUTE:
                continue
            o, quat = poses[i, l, :3], poses[i, l, 3:]
            w = _rotate(quat, axis_local[l])
            mask = below[l, link]
            ref[i, qi[l]] = (f[i, mask] * np.cross(w, c[i, mask] - o)).sum()
    revolute = sorted(qi[(qi >= 0) & (jtype == kin.JOINT_REVOLUTE)])
    np.testing.assert_allclose(got[0][:, revolute], ref[:, revolute], rtol=1e-3, atol=1e-3)


def _rotate(quat_xyzw: np.ndarray, v: np.ndarray) -> np.ndarray:
    x, y, z, w = quat_xyzw
    u = np.array([x, y, z])
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)
