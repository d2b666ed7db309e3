"""Tests of kernels/collision.py against independent NumPy closed forms and finite differences."""

import numpy as np
import pytest
import warp as wp

wp.config.quiet = True

from tiptop_warp.kernels import collision as col  # noqa: E402
from tiptop_warp.kernels.validity import bounding_clearance  # noqa: E402

DEVICES = ["cpu"] + (["cuda"] if wp.is_cuda_available() else [])
ETA = 0.02  # activation distance [m] used throughout
FD_EPS = 1e-3  # finite-difference step [m]


# ---------------------------------------------------------------- NumPy twins


def np_random_pose(rng):
    """Random position [3] and unit quaternion xyzw [4]."""
    q = rng.normal(size=4)
    return rng.uniform(-0.3, 0.3, 3), q / np.linalg.norm(q)


def np_rotation(q):
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def np_sdf_box(p, pos, quat, half):
    local = (p - pos) @ np_rotation(quat)  # rows: R^T (p - pos)
    q = np.abs(local) - half
    return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(axis=-1), 0.0)


def np_sdf_plane(p, normal, offset):
    return p @ normal - offset


def np_sdf_sphere(p, centre, radius):
    return np.linalg.norm(p - centre, axis=-1) - radius


def np_sdf_capsule(p, a, b, radius):
    ab = b - a
    t = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1) - radius


def np_sdf_cylinder(p, pos, quat, radius, half_height):
    """Solid cylinder along its local z axis, centred on `pos`."""
    local = (p - pos) @ np_rotation(quat)
    radial = np.linalg.norm(local[..., :2], axis=-1) - radius
    axial = np.abs(local[..., 2]) - half_height
    outside = np.hypot(np.maximum(radial, 0.0), np.maximum(axial, 0.0))
    return outside + np.minimum(np.maximum(radial, axial), 0.0)


def np_cost(clearance, eta):
    p = eta - np.asarray(clearance, dtype=np.float64)
    if eta == 0.0:
        return np.maximum(p, 0.0)
    quad = np.where(p > 0.0, p * p / (2.0 * eta), 0.0)
    return np.where(p > eta, p - eta / 2.0, quad)


def np_world_clearance(centres, radii, world):
    """Clearance of each sphere to each primitive, shape [N, S, primitive count]."""
    cols = [np_sdf_box(centres, p[:3], p[3:], h) for p, h in zip(*world.get("boxes", ((), ())))]
    cols += [np_sdf_plane(centres, n, o) for n, o in zip(*world.get("planes", ((), ())))]
    cols += [np_sdf_sphere(centres, c, r) for c, r in zip(*world.get("spheres", ((), ())))]
    cols += [np_sdf_capsule(centres, a, b, r) for a, b, r in zip(*world.get("capsules", ((), (), ())))]
    cols += [np_sdf_cylinder(centres, p[:3], p[3:], r, h) for p, r, h in zip(*world.get("cylinders", ((), (), ())))]
    return np.stack(cols, axis=-1) - radii[None, :, None]


def np_random_world(rng, kinds=("boxes", "planes", "spheres", "capsules", "cylinders"), count=2):
    world = {}
    if "boxes" in kinds:
        poses = np.array([np.concatenate(np_random_pose(rng)) for _ in range(count)])
        world["boxes"] = (poses, rng.uniform(0.05, 0.2, (count, 3)))
    if "planes" in kinds:
        n = rng.normal(size=(count, 3))
        world["planes"] = (n / np.linalg.norm(n, axis=1, keepdims=True), rng.uniform(-0.4, -0.1, count))
    if "spheres" in kinds:
        world["spheres"] = (rng.uniform(-0.3, 0.3, (count, 3)), rng.uniform(0.05, 0.15, count))
    if "capsules" in kinds:
        a = rng.uniform(-0.3, 0.3, (count, 3))
        world["capsules"] = (a, a + rng.uniform(-0.2, 0.2, (count, 3)), rng.uniform(0.03, 0.1, count))
    if "cylinders" in kinds:
        poses = np.array([np.concatenate(np_random_pose(rng)) for _ in range(count)])
        world["cylinders"] = (poses, rng.uniform(0.04, 0.15, count), rng.uniform(0.05, 0.2, count))
    return world


# ---------------------------------------------------------------- Warp helpers


@wp.kernel
def _eval_sdfs(
    points: wp.array(dtype=wp.vec3),
    world_from_box: wp.transform,
    half_extents: wp.vec3,
    normal: wp.vec3,
    offset: float,
    centre: wp.vec3,
    radius: float,
    cap_a: wp.vec3,
    cap_b: wp.vec3,
    cap_radius: float,
    out: wp.array2d(dtype=float),
):
    i = wp.tid()
    p = points[i]
    out[i, 0] = col.sdf_box(p, world_from_box, half_extents)
    out[i, 1] = col.sdf_plane(p, normal, offset)
    out[i, 2] = col.sdf_sphere(p, centre, radius)
    out[i, 3] = col.sdf_capsule(p, cap_a, cap_b, cap_radius)


@wp.kernel
def _eval_cylinder_sdf(
    points: wp.array(dtype=wp.vec3),
    world_from_cylinder: wp.transform,
    radius: float,
    half_height: float,
    out: wp.array(dtype=float),
):
    i = wp.tid()
    out[i] = col.sdf_cylinder(points[i], world_from_cylinder, radius, half_height)


@wp.kernel
def _eval_cost(clearance: wp.array(dtype=float), eta: float, out: wp.array(dtype=float)):
    i = wp.tid()
    out[i] = col.penetration_cost(clearance[i], eta)


@wp.kernel
def _sum(x: wp.array(dtype=float), total: wp.array(dtype=float)):
    wp.atomic_add(total, 0, x[wp.tid()])


def vec3s(x, device, grad=False):
    return wp.array(np.asarray(x, np.float32), dtype=wp.vec3, device=device, requires_grad=grad)


def floats(x, device):
    return wp.array(np.asarray(x, np.float32), dtype=float, device=device)


def check_gradient(run, centres, device):
    """Tape gradient of sum(run(centres).cost) vs central differences; returns the gradient [N, S, 3].

    `run` maps a wp.vec3 array [N, S] to a CollisionResult. The cost of configuration i depends only on
    row i, so one perturbation of column j in every row gives all N finite differences at once.
    """
    c = vec3s(centres, device, grad=True)
    total = wp.zeros(1, dtype=float, device=device, requires_grad=True)
    tape = wp.Tape()
    with tape:
        cost = run(c).cost
        wp.launch(_sum, dim=cost.shape[0], inputs=[cost], outputs=[total], device=device)
    forward = cost.numpy().copy()
    tape.backward(loss=total)
    np.testing.assert_array_equal(cost.numpy(), forward, "the backward pass must not change the forward outputs")
    grad = c.grad.numpy()
    fd = np.zeros_like(grad)
    for j in range(centres.shape[1]):
        for k in range(3):
            step = np.zeros_like(centres)
            step[:, j, k] = FD_EPS
            plus = run(vec3s(centres + step, device)).cost.numpy().astype(np.float64)
            minus = run(vec3s(centres - step, device)).cost.numpy().astype(np.float64)
            fd[:, j, k] = (plus - minus) / (2.0 * FD_EPS)
    err = np.abs(grad - fd)
    assert np.all(err <= 2e-2 * np.abs(fd) + 2e-3), f"max |grad - fd| = {err.max()}"
    return grad


def away_from_kinks(clearance, margin=3e-3):
    """True where no clearance is within `margin` of the cost's regime boundaries (0 and ETA)."""
    return np.all((np.abs(clearance) > margin) & (np.abs(clearance - ETA) > margin))


# ---------------------------------------------------------------- signed distances and cost


@pytest.mark.parametrize("device", DEVICES)
def test_signed_distances_match_numpy(device):
    rng = np.random.default_rng(0)
    signs = np.zeros((2, 4), bool)  # [outside/inside, primitive]
    for _ in range(5):
        pos, quat = np_random_pose(rng)
        half = rng.uniform(0.05, 0.3, 3)
        normal = rng.normal(size=3)
        normal /= np.linalg.norm(normal)
        offset, centre, radius = rng.uniform(-0.2, 0.2), rng.uniform(-0.3, 0.3, 3), rng.uniform(0.05, 0.3)
        cap_a = rng.uniform(-0.3, 0.3, 3)
        cap_b, cap_r = cap_a + rng.uniform(-0.3, 0.3, 3), rng.uniform(0.05, 0.2)
        # points around each shape: box points in its own frame, so some land inside.
        box_pts = rng.uniform(-1.5, 1.5, (300, 3)) * half @ np_rotation(quat).T + pos
        sphere_pts = centre + rng.uniform(-1.5, 1.5, (300, 3)) * radius
        cap_pts = cap_a + rng.uniform(0, 1, (300, 1)) * (cap_b - cap_a) + rng.uniform(-1.5, 1.5, (300, 3)) * cap_r
        points = np.concatenate([box_pts, sphere_pts, cap_pts, rng.uniform(-0.6, 0.6, (300, 3))])
        out = wp.zeros((len(points), 4), dtype=float, device=device)
        wp.launch(
            _eval_sdfs,
            dim=len(points),
            inputs=[vec3s(points, device), wp.transform(wp.vec3(pos), wp.quat(quat)), wp.vec3(half),
                    wp.vec3(normal), offset, wp.vec3(centre), radius, wp.vec3(cap_a), wp.vec3(cap_b), cap_r],
            outputs=[out],
            device=device,
        )  # fmt: skip
        want = np.stack(
            [
                np_sdf_box(points, pos, quat, half),
                np_sdf_plane(points, normal, offset),
                np_sdf_sphere(points, centre, radius),
                np_sdf_capsule(points, cap_a, cap_b, cap_r),
            ],
            axis=1,
        )
        np.testing.assert_allclose(out.numpy(), want, atol=1e-5)
        signs |= np.stack([(want > 0).any(0), (want < 0).any(0)])
    assert signs.all(), "every primitive must see points both inside and outside"
    # a capsule of zero length is a sphere
    out = wp.zeros((len(points), 4), dtype=float, device=device)
    wp.launch(_eval_sdfs, dim=len(points), inputs=[vec3s(points, device), wp.transform_identity(), wp.vec3(1.0),
              wp.vec3(0.0, 0.0, 1.0), 0.0, wp.vec3(0.0), 0.0, wp.vec3(cap_a), wp.vec3(cap_a), cap_r], outputs=[out],
              device=device)  # fmt: skip
    np.testing.assert_allclose(out.numpy()[:, 3], np_sdf_sphere(points, cap_a, cap_r), atol=1e-5)


@pytest.mark.parametrize("device", DEVICES)
def test_cylinder_sdf_matches_numpy(device):
    rng = np.random.default_rng(5)
    regions = np.zeros(4, bool)  # inside, beside the curved side, beyond a cap, off a rim
    for _ in range(5):
        pos, quat = np_random_pose(rng)
        radius, half_height = rng.uniform(0.03, 0.2), rng.uniform(0.02, 0.3)
        local = rng.uniform(-1.6, 1.6, (600, 3)) * np.array([radius, radius, half_height])
        points = local @ np_rotation(quat).T + pos
        out = wp.zeros(len(points), dtype=float, device=device)
        wp.launch(_eval_cylinder_sdf, dim=len(points), device=device, outputs=[out],
                  inputs=[vec3s(points, device), wp.transform(wp.vec3(pos), wp.quat(quat)), radius, half_height])
        want = np_sdf_cylinder(points, pos, quat, radius, half_height)
        np.testing.assert_allclose(out.numpy(), want, atol=1e-5)
        rho, z = np.linalg.norm(local[:, :2], axis=1), np.abs(local[:, 2])
        regions |= [(want < 0).any(), ((rho > radius) & (z < half_height)).any(),
                    ((rho < radius) & (z > half_height)).any(), ((rho > radius) & (z > half_height)).any()]
    assert regions.all(), "points must cover the inside, the side, the caps and the rims"
    # closed forms on the axis and on the rim's diagonal
    points = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.5], [0.3, 0.0, 0.0], [0.2, 0.0, 0.5], [0.05, 0.0, 0.02]])
    out = wp.zeros(len(points), dtype=float, device=device)
    wp.launch(_eval_cylinder_sdf, dim=len(points), device=device, outputs=[out],
              inputs=[vec3s(points, device), wp.transform_identity(), 0.1, 0.2])
    np.testing.assert_allclose(out.numpy(), [-0.1, 0.3, 0.2, np.hypot(0.1, 0.3), -0.05], atol=1e-6)


@pytest.mark.parametrize("device", DEVICES)
def test_penetration_cost_regimes_and_continuity(device):
    def cost(clearance, eta):
        out = wp.zeros(len(clearance), dtype=float, device=device)
        wp.launch(_eval_cost, dim=len(clearance), inputs=[floats(clearance, device), eta], outputs=[out], device=device)
        return out.numpy().astype(np.float64)

    clearance = np.linspace(-0.1, 0.1, 401)
    p = ETA - clearance
    assert (p <= 0).any() and ((p > 0) & (p <= ETA)).any() and (p > ETA).any()
    np.testing.assert_allclose(cost(clearance, ETA), np_cost(clearance, ETA), atol=1e-6)
    np.testing.assert_allclose(cost(clearance, 0.0), np.maximum(-clearance, 0.0), atol=1e-6)
    # value and slope continuity at p = 0 (clearance = ETA) and p = ETA (clearance = 0)
    h = 1e-4
    for edge in (ETA, 0.0):
        left, mid, right = cost(np.array([edge - h, edge, edge + h]), ETA)
        assert abs(left - mid) < 1.5 * h and abs(right - mid) < 1.5 * h
        slope_left, slope_right = (mid - left) / h, (right - mid) / h
        assert abs(slope_left - slope_right) < 2 * h / ETA + 1e-3
    assert cost(np.array([-1.0]), ETA)[0] == pytest.approx(1.0 + ETA / 2, rel=1e-6)


# ---------------------------------------------------------------- world kernel


@pytest.mark.parametrize("device", DEVICES)
def test_world_collision_matches_numpy(device):
    rng = np.random.default_rng(1)
    world_np = np_random_world(rng)
    world = col.CollisionWorld.from_numpy(**world_np, device=device)
    centres = rng.uniform(-0.4, 0.4, (4, 10, 3))
    radii = rng.uniform(0.02, 0.08, 10)
    weight = 2.5
    want = np_world_clearance(centres, radii, world_np)
    assert (want < 0).any() and (want > ETA).any()
    outputs = {
        "cost": wp.zeros(4, dtype=float, device=device),
        "min_clearance": wp.zeros(4, dtype=float, device=device),
        "sphere_clearance": wp.zeros((4, 10), dtype=float, device=device),
    }
    for _ in range(2):  # reused outputs must be reset
        res = col.world_collision(vec3s(centres, device), floats(radii, device), world, eta=ETA, weight=weight,
                                  **outputs)  # fmt: skip
        np.testing.assert_allclose(res.cost.numpy(), weight * np_cost(want, ETA).sum(axis=(1, 2)), rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(res.min_clearance.numpy(), want.min(axis=(1, 2)), atol=1e-5)
        np.testing.assert_allclose(res.sphere_clearance.numpy(), want.min(axis=2), atol=1e-5)


@pytest.mark.parametrize("device", DEVICES)
def test_world_collision_empty_world(device):
    world = col.CollisionWorld.from_numpy(device=device)
    res = col.world_collision(vec3s(np.zeros((3, 2, 3)), device), floats([0.1, 0.1], device), world, eta=ETA)
    np.testing.assert_array_equal(res.cost.numpy(), 0.0)
    np.testing.assert_array_equal(res.min_clearance.numpy(), col.CLEARANCE_INIT)


def sample_box_point(rng, half):
    """Point in the box frame off the interior SDF's medial planes (largest two |q| - h differ)."""
    while True:
        local = rng.uniform(-1.4, 1.4, 3) * half
        d = np.sort(np.abs(local) - half)
        if d[2] > 0 or d[2] - d[1] > 0.01:
            return local


@pytest.mark.parametrize("device", DEVICES)
@pytest.mark.parametrize("kind", ["boxes", "planes", "spheres", "capsules", "cylinders"])
def test_world_collision_gradient(device, kind):
    rng = np.random.default_rng(2)
    world_np = np_random_world(rng, kinds=(kind,), count=1)
    world = col.CollisionWorld.from_numpy(**world_np, device=device)
    n, s, weight = 3, 8, 3.0
    radii = rng.uniform(0.02, 0.06, s)
    centres = np.zeros((n, s, 3))
    for i in range(n):
        for j in range(s):
            while True:
                if kind == "boxes":
                    pose, half = world_np["boxes"][0][0], world_np["boxes"][1][0]
                    c = sample_box_point(rng, half) @ np_rotation(pose[3:]).T + pose[:3]
                elif kind == "planes":
                    normal, offset = world_np["planes"][0][0], world_np["planes"][1][0]
                    c = rng.uniform(-0.3, 0.3, 3) + (offset - rng.uniform(-0.1, 0.1)) * normal
                elif kind == "spheres":
                    direction = rng.normal(size=3)
                    distance = rng.uniform(0.02, world_np["spheres"][1][0] + 0.1)
                    c = world_np["spheres"][0][0] + distance * direction / np.linalg.norm(direction)
                elif kind == "capsules":
                    a, b = world_np["capsules"][0][0], world_np["capsules"][1][0]
                    c = a + rng.uniform(-0.2, 1.2) * (b - a) + rng.uniform(-0.15, 0.15, 3)
                else:
                    pose, radius, half_height = (x[0] for x in world_np["cylinders"])
                    local = rng.uniform(-1.4, 1.4, 3) * np.array([radius, radius, half_height])
                    c = local @ np_rotation(pose[3:]).T + pose[:3]
                # stay off the cost's regime boundaries and the SDF's kinks (sphere centre, capsule axis)
                distance_to_core = np_world_clearance(c[None, None], np.zeros(1), world_np).min()
                if kind == "spheres":
                    distance_to_core += world_np["spheres"][1][0]
                elif kind == "capsules":
                    distance_to_core += world_np["capsules"][2][0]
                clearance = np_world_clearance(c[None, None], radii[j : j + 1], world_np)
                if kind == "cylinders":  # off the axis and the interior's medial cone (radial == axial)
                    radial, axial = np.linalg.norm(local[:2]) - radius, abs(local[2]) - half_height
                    distance_to_core = min(np.linalg.norm(local[:2]), 1.0 if max(radial, axial) > 0 else
                                           abs(radial - axial))
                if away_from_kinks(clearance) and (kind in ("boxes", "planes") or distance_to_core > 0.02):
                    centres[i, j] = c
                    break
    clearance = np_world_clearance(centres, radii, world_np)[..., 0]
    assert (clearance < 0).sum() >= 3, "the configurations must include penetrating spheres"

    def run(c):
        return col.world_collision(c, floats(radii, device), world, eta=ETA, weight=weight)

    grad = check_gradient(run, centres, device)
    # penetrating spheres: |d cost / d centre| = weight * |grad sdf| = weight
    np.testing.assert_allclose(np.linalg.norm(grad[clearance < 0], axis=-1), weight, rtol=1e-3)
    np.testing.assert_array_equal(grad[clearance > ETA], 0.0)


# ---------------------------------------------------------------- sphere sets and self-collision


def sample_away_from_kinks(rng, shape, clearance_fn, spread=0.15):
    while True:
        centres = rng.uniform(-spread, spread, shape)
        if away_from_kinks(clearance_fn(centres)):
            return centres


@pytest.mark.parametrize("device", DEVICES)
def test_sphere_set_collision(device):
    rng = np.random.default_rng(3)
    n, sa, sb, weight = 3, 4, 5, 2.0
    radii_a, radii_b = rng.uniform(0.02, 0.06, sa), rng.uniform(0.02, 0.06, sb)

    def np_clearance(ca, cb):
        return np.linalg.norm(ca[:, :, None] - cb[:, None, :], axis=-1) - radii_a[:, None] - radii_b[None, :]

    cb = rng.uniform(-0.15, 0.15, (n, sb, 3))
    ca = sample_away_from_kinks(rng, (n, sa, 3), lambda c: np_clearance(c, cb))
    want = np_clearance(ca, cb)
    assert (want < 0).sum() >= 3 and (want > ETA).any()

    def run_a(c):
        return col.sphere_set_collision(c, floats(radii_a, device), vec3s(cb, device), floats(radii_b, device),
                                        eta=ETA, weight=weight)  # fmt: skip

    def run_b(c):
        return col.sphere_set_collision(vec3s(ca, device), floats(radii_a, device), c, floats(radii_b, device),
                                        eta=ETA, weight=weight)  # fmt: skip

    res = run_a(vec3s(ca, device))
    np.testing.assert_allclose(res.cost.numpy(), weight * np_cost(want, ETA).sum(axis=(1, 2)), rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(res.min_clearance.numpy(), want.min(axis=(1, 2)), atol=1e-5)
    grad_a = check_gradient(run_a, ca, device)
    grad_b = check_gradient(run_b, cb, device)
    assert np.all(np.linalg.norm(grad_a, axis=-1)[(want < 0).any(axis=2)] > 0.5 * weight)
    # equal and opposite forces between the two sets
    np.testing.assert_allclose(grad_a.sum(axis=1), -grad_b.sum(axis=1), atol=1e-4)


@pytest.mark.parametrize("device", DEVICES)
def test_self_collision(device):
    rng = np.random.default_rng(4)
    n, s, weight = 3, 6, 1.5
    radii = rng.uniform(0.02, 0.06, s)
    pairs = np.array([(a, b) for a in range(s) for b in range(a + 1, s) if (a + b) % 3 != 0], np.int32)

    def np_clearance(c):
        return np.linalg.norm(c[:, pairs[:, 0]] - c[:, pairs[:, 1]], axis=-1) - radii[pairs].sum(axis=1)

    centres = sample_away_from_kinks(rng, (n, s, 3), np_clearance, spread=0.08)
    want = np_clearance(centres)
    assert (want < 0).sum() >= 3 and (want > ETA).any()
    pairs_wp = wp.array(pairs, dtype=wp.vec2i, device=device)

    def run(c):
        return col.self_collision(c, floats(radii, device), pairs_wp, eta=ETA, weight=weight)

    res = run(vec3s(centres, device))
    np.testing.assert_allclose(res.cost.numpy(), weight * np_cost(want, ETA).sum(axis=1), rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(res.min_clearance.numpy(), want.min(axis=1), atol=1e-5)
    grad = check_gradient(run, centres, device)
    penetrating = np.zeros((n, s), bool)
    for k, (a, b) in enumerate(pairs):
        penetrating[:, a] |= want[:, k] < 0
        penetrating[:, b] |= want[:, k] < 0
    assert np.all(np.linalg.norm(grad, axis=-1)[penetrating] > 0)
    np.testing.assert_allclose(grad.sum(axis=1), 0.0, atol=1e-4)  # internal forces cancel


# ---------------------------------------------------------------- bad input


@pytest.mark.parametrize("device", DEVICES)
@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"boxes": (np.zeros((1, 6)), np.ones((1, 3)))}, r"boxes part 0 must have shape \[count, 7\]"),
        ({"boxes": (np.tile([0, 0, 0, 0, 0, 0, 1.0], (2, 1)), np.ones((3, 3)))}, r"boxes part 1 .* count 2"),
        ({"boxes": (np.array([[0, 0, 0, 0, 0, 0, 1.0]]), -np.ones((1, 3)))}, "box half extents must be >= 0"),
        ({"boxes": (np.zeros((1, 7)), np.ones((1, 3)))}, "box pose quaternions .* must be nonzero"),
        ({"planes": (np.zeros((1, 3)), np.zeros(1))}, "plane normals must have nonzero length"),
        ({"spheres": (np.zeros((2, 3)), np.array([0.1, -0.1]))}, "sphere radii must be >= 0"),
        ({"spheres": (np.full((1, 3), np.nan), np.ones(1))}, "spheres part 0 has non-finite values"),
        ({"capsules": (np.zeros((1, 3)), np.ones((1, 3)))}, "capsules must be a tuple of 3 arrays"),
        ({"capsules": (np.zeros((1, 3)), np.ones((1, 3)), -np.ones(1))}, "capsule radii must be >= 0"),
        ({"cylinders": (np.zeros((1, 7)), np.ones(1))}, "cylinders must be a tuple of 3 arrays"),
        ({"cylinders": (np.tile([0, 0, 0, 0, 0, 0, 1.0], (1, 1)), -np.ones(1), np.ones(1))},
         "cylinder radii must be >= 0"),
        ({"cylinders": (np.tile([0, 0, 0, 0, 0, 0, 1.0], (1, 1)), np.ones(1), -np.ones(1))},
         "cylinder half heights must be >= 0"),
        ({"cylinders": (np.zeros((1, 7)), np.ones(1), np.ones(1))}, "cylinder pose quaternions .* must be nonzero"),
        ({"cylinders": (np.zeros((2, 7)), np.ones(1), np.ones(2))}, r"cylinders part 1 .* count 2"),
    ],
)
def test_collision_world_rejects_bad_input(device, kwargs, message):
    with pytest.raises(ValueError, match=message):
        col.CollisionWorld.from_numpy(**kwargs, device=device)


@pytest.mark.parametrize("device", DEVICES)
def test_wrappers_reject_bad_arguments(device):
    world = col.CollisionWorld.from_numpy(device=device)
    centres, radii = vec3s(np.zeros((2, 1, 3)), device), floats([0.1], device)
    with pytest.raises(ValueError, match="eta must be >= 0"):
        col.world_collision(centres, radii, world, eta=-0.1)
    with pytest.raises(ValueError, match="same count N"):
        col.sphere_set_collision(centres, radii, vec3s(np.zeros((3, 1, 3)), device), radii, eta=ETA)
    with pytest.raises(ValueError, match=r"must have shape \(2,\)"):
        col.self_collision(centres, radii, wp.zeros(0, dtype=wp.vec2i, device=device), eta=ETA,
                           cost=wp.zeros(3, dtype=float, device=device))  # fmt: skip
    with pytest.raises(ValueError, match=r"world_collision: centres \[N, S\] need radii \[S\]"):
        col.world_collision(centres, floats([0.1, 0.2], device), world, eta=ETA)
    with pytest.raises(ValueError, match="cost needs requires_grad"):
        col.world_collision(vec3s(np.zeros((2, 1, 3)), device, grad=True), radii, world, eta=ETA,
                            cost=wp.zeros(2, dtype=float, device=device))  # fmt: skip


@wp.kernel
def _bounding_clearance_kernel(centres: wp.array(dtype=wp.vec3), radii: wp.array(dtype=float), world: col.Primitives,
                               kind: int, k: int, out: wp.array(dtype=float)):
    i = wp.tid()
    out[i] = bounding_clearance(centres[i], radii[i], world, kind, k)


@pytest.mark.parametrize("device", DEVICES)
def test_bounding_clearance_is_a_lower_bound(device):
    """kernels/validity.py's rotation-free pre-test never exceeds the NumPy clearance of a sphere to a box or
    a cylinder (the circumscribed sphere contains it) and is tight for spheres on the axis far away."""
    rng = np.random.default_rng(7)
    world_np = np_random_world(rng, kinds=("boxes", "cylinders"), count=3)
    world = col.CollisionWorld.from_numpy(**world_np, device=device).primitives()
    centres = rng.uniform(-1.0, 1.0, (500, 3))
    radii = rng.uniform(0.0, 0.1, 500)
    want = np_world_clearance(centres[None], radii, world_np)[0]  # [500, 6]: 3 boxes, 3 cylinders
    for col_index, (kind, k) in enumerate([(0, 0), (0, 1), (0, 2), (4, 0), (4, 1), (4, 2)]):
        out = wp.zeros(500, dtype=float, device=device)
        wp.launch(_bounding_clearance_kernel, dim=500, inputs=[vec3s(centres, device), floats(radii, device), world,
                                                                 kind, k, out], device=device)
        got = out.numpy()
        assert (got <= want[:, col_index] + 1e-5).all()
        assert (got > 0).any()  # it rules some out
