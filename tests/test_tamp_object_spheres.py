"""Object spheres against exact NumPy signed distances: every sphere is within max_excess of the solid (points
sampled on each sphere's surface), and every sampled point of the solid at the reported depth is covered."""

import functools

import numpy as np
import pytest
import trimesh

from tiptop_warp.planning.tamp.object_spheres import SphereFitError, fit_object_spheres, object_spheres
from tiptop_warp.scene import ObjectSpec

TOL = 1e-9


def spec(shape, size, **kw):
    return ObjectSpec(name="o", shape=shape, size=size, world_from_object=np.eye(4), **kw)


def sdf_box(p, half, centre=(0.0, 0.0, 0.0), rotation=None):
    q = np.abs((p - np.asarray(centre)) @ (np.eye(3) if rotation is None else rotation)) - half
    return np.linalg.norm(np.maximum(q, 0), axis=-1) + np.minimum(q.max(axis=-1), 0)


def sdf_cylinder(p, R, H):
    d = np.stack([np.hypot(p[:, 0], p[:, 1]) - R, np.abs(p[:, 2]) - H], axis=1)
    return np.linalg.norm(np.maximum(d, 0), axis=1) + np.minimum(d.max(axis=1), 0)


def sdf_sphere(p, R):
    return np.linalg.norm(p, axis=1) - R


def sdf_union(p, parts):
    return np.min([sdf_box(p, b.half, b.centre) for b in parts], axis=0)


def sdf_of(obj):
    """Exact signed distance of obj's solid (negative inside), and the one whose depth coverage is promised (a
    tray's: min over its parts, exact outside, and inside the depth in the part a point lies in)."""
    f = {"box": lambda: functools.partial(sdf_box, half=0.5 * np.asarray(obj.size)),
         "cylinder": lambda: functools.partial(sdf_cylinder, R=obj.size[0], H=0.5 * obj.size[1]),
         "sphere": lambda: functools.partial(sdf_sphere, R=obj.size[0]),
         "tray": lambda: functools.partial(sdf_union, parts=obj.parts())}[obj.shape]()
    return f, f


def unit_directions(n, rng):
    d = rng.normal(size=(n, 3))
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def box_surface(half, rng, n=3000):
    """Points on the surface of the box `half` [3] (uniform per face), its 8 corners and points on its 12 edges."""
    axis, sign = rng.integers(3, size=n), rng.choice([-1.0, 1.0], size=n)
    p = rng.uniform(-half, half, size=(n, 3))
    p[np.arange(n), axis] = sign * half[axis]
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    t = rng.uniform(-1, 1, size=(50, 1))
    edges = [np.where(np.arange(3) == i, t, s) * half for i in range(3) for s in signs]
    return np.concatenate([p, signs * half, *edges])


def cylinder_surface(R, H, rng, n=3000):
    """Points on the side, the caps and the two rims of the cylinder of radius R, half height H."""
    t = rng.uniform(0, 2 * np.pi, size=(3, n))
    side = np.stack([R * np.cos(t[0]), R * np.sin(t[0]), rng.uniform(-H, H, n)], 1)
    r = R * np.sqrt(rng.uniform(size=n))
    caps = np.stack([r * np.cos(t[1]), r * np.sin(t[1]), rng.choice([-H, H], n)], 1)
    rims = np.stack([R * np.cos(t[2]), R * np.sin(t[2]), rng.choice([-H, H], n)], 1)
    return np.concatenate([side, caps, rims])


def eroded_surface(obj, depth, rng):
    """Points exactly `depth` deep (in their own part, for a tray): the boundary of the eroded solid, where a
    covering is tightest."""
    if obj.shape == "box":
        return box_surface(0.5 * np.asarray(obj.size) - depth, rng)
    if obj.shape == "cylinder":
        return cylinder_surface(obj.size[0] - depth, 0.5 * obj.size[1] - depth, rng)
    if obj.shape == "sphere":
        return (obj.size[0] - depth) * unit_directions(3000, rng)
    return np.concatenate([b.centre + box_surface(b.half - depth, rng) for b in obj.parts() if min(b.half) > depth])


def check(centres, radii, depth, sdf, depth_sdf, lo, hi, max_excess, *, seed=0, n=20000, hard=None):
    """The two guarantees, sampled (uniformly in the bounds, and at the `hard` points [M, 3], which are exactly
    `depth` deep, where given): returns how many solid points at `depth` were checked."""
    rng = np.random.default_rng(seed)
    assert centres.shape == (len(radii), 3) and np.all(radii > 0)
    surface = (centres[:, None] + radii[:, None, None] * unit_directions(300, rng)[None]).reshape(-1, 3)
    assert sdf(surface).max() <= max_excess + TOL, "a sphere reaches past max_excess"
    assert sdf(centres + 0 * centres).max() <= max_excess
    p = rng.uniform(lo, hi, size=(n, 3))
    deep = p[depth_sdf(p) <= -depth - TOL]
    if hard is not None:
        assert np.abs(depth_sdf(hard) + depth).max() < 1e-9  # the points are at the depth
        deep = np.concatenate([deep, hard])
    d = np.linalg.norm(deep[:, None] - centres[None], axis=2) - radii[None]
    assert d.min(axis=1).max() <= TOL if len(deep) else True, "a point at the documented depth is not covered"
    return len(deep)


SHAPES = [("box", (0.05, 0.05, 0.05)), ("box", (0.04, 0.04, 0.04)), ("box", (0.2, 0.15, 0.03)),
          ("box", (0.1, 0.02, 0.2)), ("box", (0.01, 0.012, 0.3)), ("box", (0.3, 0.3, 0.01)),
          ("cylinder", (0.033, 0.12)), ("cylinder", (0.02, 0.2)), ("cylinder", (0.06, 0.03)),
          ("cylinder", (0.05, 0.006)), ("sphere", (0.03,)), ("tray", (0.2, 0.15, 0.02)), ("tray", (0.1, 0.1, 0.05))]


@pytest.mark.parametrize("shape,size", SHAPES)
@pytest.mark.parametrize("max_excess,max_spheres", [(0.004, 64), (0.002, 32), (0.01, 12)])
def test_spheres_hug_the_solid(shape, size, max_excess, max_spheres):
    obj = spec(shape, size)
    fit = fit_object_spheres(obj, max_excess=max_excess, max_spheres=max_spheres)
    assert len(fit.radii) <= max_spheres
    lo, hi = obj.local_bounds()
    hard = eroded_surface(obj, fit.depth, np.random.default_rng(1)) if fit.complete else None
    checked = check(fit.centres, fit.radii, fit.depth, *sdf_of(obj), lo, hi, max_excess, hard=hard)
    deepest = min(0.5 * np.asarray(size)) if shape == "box" else None
    if fit.complete and deepest is not None and fit.depth < 0.8 * deepest:
        assert checked > 100  # the coverage check saw points
    if not fit.complete:  # no covering layout: the depth says nothing is promised
        assert fit.depth >= min(0.5 * (hi - lo)) - 1e-12 or shape == "tray"
    c, r = object_spheres(obj, max_excess=max_excess, max_spheres=max_spheres)
    assert np.array_equal(c, fit.centres) and np.array_equal(r, fit.radii)


def test_common_objects_are_covered_at_two_millimetres():
    for shape, size, most in [("box", (0.05, 0.05, 0.05), 27), ("box", (0.04, 0.04, 0.04), 27),
                              ("cylinder", (0.033, 0.12), 64), ("sphere", (0.03,), 1)]:
        fit = fit_object_spheres(spec(shape, size))
        assert fit.complete and fit.depth <= 2e-3 + 1e-12 and len(fit.radii) <= most, (shape, size)
    plate = fit_object_spheres(spec("box", (0.3, 0.3, 0.01)))
    assert not plate.complete and plate.depth == pytest.approx(0.005)  # too wide for 64 spheres of 4 mm excess


def test_random_sizes_seeded():
    rng = np.random.default_rng(7)
    for k in range(12):
        shape = ("box", "cylinder")[k % 2]
        size = tuple(rng.uniform(0.01, 0.25, 3 if shape == "box" else 2))
        obj = spec(shape, size)
        budget = int(rng.integers(4, 65))
        fit = fit_object_spheres(obj, max_spheres=budget)
        assert len(fit.radii) <= budget
        lo, hi = obj.local_bounds()
        hard = eroded_surface(obj, fit.depth, rng) if fit.complete else None
        check(fit.centres, fit.radii, fit.depth, *sdf_of(obj), lo, hi, 0.004, seed=k, hard=hard)
        again = fit_object_spheres(spec(shape, size), max_spheres=budget)  # another object of the same geometry
        assert np.array_equal(again.radii, fit.radii) and np.array_equal(again.centres, fit.centres)


def test_the_checks_fail_on_bad_spheres():
    obj = spec("box", (0.05, 0.05, 0.05))
    fit = fit_object_spheres(obj)
    f, g = sdf_of(obj)
    lo, hi = obj.local_bounds()
    with pytest.raises(AssertionError, match="max_excess"):
        check(fit.centres, fit.radii + 1e-4, fit.depth, f, g, lo, hi, 0.004)
    with pytest.raises(AssertionError, match="covered"):
        check(fit.centres, fit.radii - 2e-3, fit.depth, f, g, lo, hi, 0.004)


def mesh_object(tmp_path, mesh, name):
    path = str(tmp_path / f"{name}.obj")
    mesh.export(path)
    return spec("mesh", (), mesh_path=path)


def test_mesh_is_its_convex_hull(tmp_path):
    R = trimesh.transformations.euler_matrix(0.3, -0.5, 0.9)
    half = np.array([0.03, 0.02, 0.05])
    box = mesh_object(tmp_path, trimesh.creation.box(extents=2 * half, transform=R), "box")
    fit = fit_object_spheres(box)
    assert fit.complete and len(fit.radii) <= 64
    f = functools.partial(sdf_box, half=half, rotation=R[:3, :3])
    lo, hi = box.local_bounds()
    assert check(fit.centres, fit.radii, fit.depth, f, f, lo, hi, 0.004) > 100
    n, radius, height = 48, 0.03, 0.1
    can = mesh_object(tmp_path, trimesh.creation.cylinder(radius=radius, height=height, sections=n), "can")
    fit = fit_object_spheres(can, max_excess=0.005)
    inner = radius * np.cos(np.pi / n)  # the cylinder inside the 48-gon prism: distances to it bound the hull's
    f = functools.partial(sdf_cylinder, R=inner, H=0.5 * height)
    lo, hi = can.local_bounds()
    assert check(fit.centres, fit.radii, fit.depth, f, f, lo, hi, 0.005 + radius - inner) > 100
    assert fit.complete and fit.depth < 4e-3  # rings about the round axis (a square grid needs 7.5 mm here)
    cone = mesh_object(tmp_path, trimesh.creation.cone(radius=0.04, height=0.1, sections=32), "cone")
    fit = fit_object_spheres(cone, max_spheres=40)
    assert fit.complete and len(fit.radii) <= 40
    flat = mesh_object(tmp_path, trimesh.creation.box(extents=(0.1, 0.08, 1e-9)), "flat")  # no 3-d hull
    fit = fit_object_spheres(flat)
    f = functools.partial(sdf_box, half=np.array([0.05, 0.04, 0.0]))
    check(fit.centres, fit.radii, fit.depth, f, f, *flat.local_bounds(), 0.004)
    assert not fit.complete and len(fit.radii) <= 64


def test_named_errors():
    box = spec("box", (0.05, 0.05, 0.05))
    for kwargs, words in [({"max_spheres": 0}, "max_spheres"), ({"max_spheres": 2.5}, "max_spheres"),
                          ({"max_excess": -1e-3}, "max_excess"), ({"max_excess": float("nan")}, "max_excess")]:
        with pytest.raises(SphereFitError, match=words):
            object_spheres(box, **kwargs)
    with pytest.raises(SphereFitError, match="ObjectSpec"):
        object_spheres("box")
    with pytest.raises(SphereFitError, match="tray needs"):
        object_spheres(spec("tray", (0.2, 0.15, 0.02)), max_spheres=3)


@pytest.mark.parametrize("size,budget", [((0.1, 0.1, 0.05), 256), ((0.2, 0.15, 0.02), 512)])
def test_a_tray_is_covered_when_its_budget_allows(size, budget):
    tray = spec("tray", size)
    fit = fit_object_spheres(tray, max_spheres=budget)
    assert fit.complete and fit.depth < 2.1e-3 and len(fit.radii) <= budget  # one depth for the plate and walls
    hard = eroded_surface(tray, fit.depth, np.random.default_rng(2))
    assert check(fit.centres, fit.radii, fit.depth, *sdf_of(tray), *tray.local_bounds(), 0.004, hard=hard) > 50
    assert not fit_object_spheres(tray, max_spheres=budget // 4).complete  # a 6 mm plate needs that many
