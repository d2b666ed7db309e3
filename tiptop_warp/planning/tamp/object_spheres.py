"""Objects as sets of spheres that hug the solid, for the particle planner's placed- and held-object collisions.

The union U of an object's spheres lies between two offsets of its solid S: every sphere is within
`max_excess` of S (its farthest point at most that far outside), and every point of S at least `depth` deep
(its distance to S's boundary) is inside U. A collision the spheres miss is therefore at most `depth` deep in
each object, and a false one at most `max_excess` away from it. The layouts (sphere_layouts.py) guarantee both
by construction for exact solids: boxes, cylinders, spheres, trays (ObjectSpec.parts(): base plate and four
walls; depth is then measured inside the part a point lies in, which only underestimates it) and meshes, which
are their convex hull, as MuJoCo collides them, on grids aligned with the hull's principal axes and on rings
about its roundest one (a flat hull Qhull cannot build falls back to the mesh's bounding box, exactly
covered). Among layouts within `max_spheres`, the fewest spheres that reach TARGET_DEPTH are chosen, or the
smallest depth reachable. A solid too thin and wide for the budget has no covering layout (at 4 mm excess: a
1 cm plate 30 cm across with 64 spheres; a tray's 6 mm base plate, 20 x 15 cm, below about 370): it gets a
best-effort one, `complete` False and `depth` equal to the deepest point of its solid (nothing is promised).
"""

from __future__ import annotations

import dataclasses
import os

import numpy as np

from tiptop_warp.errors import TiptopError, short
from tiptop_warp.planning.tamp import sphere_layouts as lay
from tiptop_warp.scene import ObjectSpec
from tiptop_warp.scene import geometry as geo

# [m] The depth fits aim for. The scene validator accepts 1 mm of overlap between objects
# (geometry.OVERLAP_TOLERANCE) and 1 mm into the table (specs.PLACEMENT_TOLERANCE): a 2 mm uncovered skin keeps
# the collisions the spheres miss of that order. Less costs fast: a 5 cm cube at 4 mm excess needs 27 spheres for
# 1.7 mm, 64 for 0.5 mm.
TARGET_DEPTH = 2e-3


class SphereFitError(TiptopError, ValueError):
    """object_spheres was given something that is not an ObjectSpec, or a bad excess or sphere budget."""


@dataclasses.dataclass(frozen=True, eq=False)
class ObjectSpheres:
    """Spheres of one object in its own frame.

    Attributes:
        centres: [K, 3] [m]; radii: [K] [m]; depth: every point of the solid this deep [m] is covered;
        complete: False when no layout within the budget covers the solid (depth is then its deepest point).
    """

    centres: np.ndarray
    radii: np.ndarray
    depth: float
    complete: bool


def _fit_box(half: np.ndarray, e: float, K: int, target: float) -> ObjectSpheres:
    n = lay.box_triples(K)
    d = lay.box_min_depth(half, n, e)
    if np.all(np.isnan(d)):
        i = int(np.argmin(lay.box_gap(half, n, np.zeros(len(n)), e)))
        return ObjectSpheres(*lay.box_layout(half, n[i], 0.0, e), float(half.min()), False)
    i = _choose(d, n.prod(axis=1), target)
    return ObjectSpheres(*lay.box_layout(half, n[i], float(d[i]), e), float(d[i]), True)


def _choose(depths: np.ndarray, counts: np.ndarray, target: float) -> int:
    """The fewest spheres among layouts reaching max(target, the best depth); ties: the smaller depth."""
    ok = ~np.isnan(depths)
    goal = max(target, float(np.nanmin(depths)))
    candidates = np.flatnonzero(ok & (np.where(ok, depths, np.inf) <= goal))
    return int(min(candidates, key=lambda k: (counts[k], depths[k])))


def _fit_tray(obj: ObjectSpec, e: float, K: int, target: float) -> ObjectSpheres:
    """Box grids on the base plate and the walls at one common depth, the smallest that fits K spheres in all;
    a best effort sharing K by volume when none does."""
    parts = obj.parts()
    if K < len(parts):
        raise SphereFitError(f"object {obj.name!r}: a tray needs max_spheres >= {len(parts)}, got {K}")
    n = lay.box_triples(K)
    counts = n.prod(axis=1)
    depths = [lay.box_min_depth(np.asarray(p.half), n, e) for p in parts]

    def fewest(d: np.ndarray, D: float) -> int | None:  # the grid of fewest spheres reaching D
        ok = np.flatnonzero(np.nan_to_num(d, nan=np.inf) <= D)
        return int(ok[np.lexsort((d[ok], counts[ok]))[0]]) if len(ok) else None

    def total(D: float) -> float:
        picks = [fewest(d, D) for d in depths]
        return np.inf if None in picks else sum(counts[k] for k in picks)

    reachable = np.unique(np.concatenate([d[~np.isnan(d)] for d in depths] + [[target]]))
    lo, hi = 0, len(reachable)  # total() does not grow with D: bisect for the first reachable depth that fits
    while lo < hi:
        mid = (lo + hi) // 2
        lo, hi = (lo, mid) if total(reachable[mid]) <= K else (mid + 1, hi)
    D = float(reachable[lo]) if lo < len(reachable) else None
    if D is None:
        volumes = np.array([np.prod(p.half) for p in parts])
        budget = np.floor((K - len(parts)) * volumes / volumes.sum()).astype(int) + 1
        fits = [_fit_box(np.asarray(p.half), e, int(k), target) for p, k in zip(parts, budget)]
    else:
        picks = [fewest(d, max(D, target)) for d in depths]
        fits = [ObjectSpheres(*lay.box_layout(np.asarray(p.half), n[k], float(d[k]), e), float(d[k]), True)
                for p, d, k in zip(parts, depths, picks)]
    return ObjectSpheres(np.concatenate([f.centres + p.centre for f, p in zip(fits, parts)]),
                         np.concatenate([f.radii for f in fits]), max(f.depth for f in fits),
                         all(f.complete for f in fits))


def _bisect_depth(fits, top: float) -> float:
    """Smallest depth D in [0, top] with fits(D) (bisection to top / 2^20; the D returned fits), nan if none."""
    if fits(0.0):
        return 0.0
    if not fits(top):
        return np.nan
    lo, hi = 0.0, top
    for _ in range(20):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if fits(mid) else (mid, hi)
    return hi


def _fit_cylinder(R: float, H: float, e: float, K: int, target: float) -> ObjectSpheres:
    def fits(D: float) -> bool:
        return lay.cylinder_layers(R, H, D, e, K) is not None

    depth = _bisect_depth(fits, min(R, H) * (1 - 1e-6))
    if np.isnan(depth):  # one mid layer of rings about as wide as their sector arcs
        nr = max(k for k in range(1, 9) if 1 + sum(round(np.pi * (2 * j + 1)) for j in range(1, k)) <= K)
        layer = (0.0, H, R / nr, [1] + [round(np.pi * (2 * j + 1)) for j in range(1, nr)])
        return ObjectSpheres(*lay.cylinder_layout(R, H, e, [layer]), min(R, H), False)
    if depth < target and fits(target):  # fewer spheres
        depth = target
    return ObjectSpheres(*lay.cylinder_layout(R, H, e, lay.cylinder_layers(R, H, depth, e, K)), depth, True)


def _inscribed_radius(planes: np.ndarray) -> float:
    """Radius [m] of the largest ball inside {x: n.x + d <= 0} (Chebyshev centre, a linear program)."""
    from scipy.optimize import linprog

    A = np.hstack([planes[:, :3], np.ones((len(planes), 1))])
    out = linprog([0, 0, 0, -1], A_ub=A, b_ub=-planes[:, 3], bounds=[(None, None)] * 3 + [(0, None)])
    return float(out.x[3]) if out.success else 0.0


def _hull_frame(vertices: np.ndarray):
    """The convex hull in a frame R of its principal axes (x = R y; a rotated box's own axes): R [3, 3], bounds
    lo, hi [3] and planes [F, 4] (unit n, n.y + d <= 0 inside, coplanar triangles merged), or None if flat."""
    from scipy.spatial import ConvexHull, QhullError

    try:
        hull = ConvexHull(vertices)
    except QhullError:
        return None
    points = vertices[hull.vertices]
    R = np.linalg.svd(points - points.mean(axis=0), full_matrices=False)[2].T
    y = points @ R
    planes = np.hstack([hull.equations[:, :3] @ R, hull.equations[:, 3:]])
    planes = planes[np.unique(np.round(planes, 9), axis=0, return_index=True)[1]]
    return R, y.min(axis=0), y.max(axis=0), planes


def _ring_options(R, lo, hi, planes, y):
    """Ring layouts about the principal axis whose cross-section is roundest (a can's, a bowl's): (layers, rings,
    frame [4, 4] of the axis in the hull's frame, axis bounds, radius holding the hull)."""
    k = max(range(3), key=lambda i: min(np.delete(hi - lo, i)) / max(np.delete(hi - lo, i)))
    u, v = [i for i in range(3) if i != k]
    frame = np.eye(4)[:, [u, v, k, 3]]
    frame[[u, v], 3] = 0.5 * (lo + hi)[[u, v]]
    rho = float(np.hypot(y[:, u] - frame[u, 3], y[:, v] - frame[v, 3]).max())
    return [(nz, nr, frame, float(lo[k]), float(hi[k]), rho) for nz in range(1, 7) for nr in range(1, 4)]


def _fit_mesh(obj: ObjectSpec, e: float, K: int, target: float) -> ObjectSpheres:
    vertices = np.asarray(geo.load_mesh(obj.mesh_path, obj.name).vertices) * np.asarray(obj.mesh_scale)
    frame = _hull_frame(vertices)
    if frame is None:  # flat or degenerate: its bounding box instead
        lo, hi = vertices.min(axis=0), vertices.max(axis=0)
        fit = _fit_box(0.5 * (hi - lo), e, K, target)
        return dataclasses.replace(fit, centres=fit.centres + 0.5 * (lo + hi))
    R, lo, hi, planes = frame
    ext, deepest = hi - lo, _inscribed_radius(planes)
    triples = {tuple(np.maximum(1, np.round(ext / (ext.max() / k))).astype(int)) for k in np.geomspace(1, 24, 48)}
    depths, layouts = [], []
    for n in sorted(t for t in triples if np.prod(t) <= 8 * K):  # finer grids would keep more than K cells
        def fits(D: float, n=n) -> bool:
            out = lay.hull_grid(planes, lo, hi, n, D, e)
            return out is not None and len(out[1]) <= K

        depths.append(_bisect_depth(fits, deepest * (1.0 - 1e-6)))
        layouts.append(None if np.isnan(depths[-1]) else lay.hull_grid(planes, lo, hi, n, depths[-1], e))
    for nz, nr, ring_frame, zlo, zhi, rho in _ring_options(R, lo, hi, planes, vertices @ R):
        def fits(D: float, p=(ring_frame, zlo, zhi, rho, nz, nr)) -> bool:
            out = lay.hull_rings(planes, p[0], *p[1:4], *p[4:], D, e)
            return out is not None and len(out[1]) <= K

        depths.append(_bisect_depth(fits, deepest * (1.0 - 1e-6)))
        layouts.append(None if np.isnan(depths[-1]) else
                       lay.hull_rings(planes, ring_frame, zlo, zhi, rho, nz, nr, depths[-1], e))
    if all(x is None for x in layouts):  # no grid covers the hull: the cell centres inside the finest of <= K cells
        n = max((t for t in triples if np.prod(t) <= K), key=lambda t: (np.prod(t), t))
        a = 0.5 * ext / np.asarray(n)
        c = np.stack(np.meshgrid(*[l + a_i * (2 * np.arange(k) + 1) for l, a_i, k in zip(lo, a, n)],
                                 indexing="ij"), axis=-1).reshape(-1, 3)
        depth = -(c @ planes[:, :3].T + planes[:, 3]).max(axis=1)
        return ObjectSpheres(c[depth > 0] @ R.T, (depth[depth > 0] + e) * lay.SHRINK, deepest, False)
    i = _choose(np.array(depths), np.array([len(x[1]) if x else K + 1 for x in layouts]), target)
    return ObjectSpheres(layouts[i][0] @ R.T, layouts[i][1], float(depths[i]), True)


_CACHE: dict = {}


def _fit_cached(obj: ObjectSpec, e: float, K: int, target: float) -> ObjectSpheres:
    mtime = os.path.getmtime(obj.mesh_path) if obj.shape == "mesh" else None  # an edited file is fitted again
    key = (obj.shape, obj.size, obj.mesh_path, mtime, obj.mesh_scale, e, K, target)
    if key not in _CACHE:
        if len(_CACHE) > 256:
            _CACHE.clear()
        _CACHE[key] = _fit_uncached(obj, e, K, target)
    return _CACHE[key]


def _fit_uncached(obj: ObjectSpec, e: float, K: int, target: float) -> ObjectSpheres:
    if obj.shape == "sphere":
        return ObjectSpheres(np.zeros((1, 3)), np.array([obj.size[0]]), 0.0, True)
    if obj.shape == "tray":
        return _fit_tray(obj, e, K, target)
    if obj.shape == "cylinder":
        return _fit_cylinder(obj.size[0], 0.5 * obj.size[1], e, K, target)
    if obj.shape == "mesh":
        return _fit_mesh(obj, e, K, target)
    return _fit_box(0.5 * np.asarray(obj.size), e, K, target)


def fit_object_spheres(obj: ObjectSpec, *, max_excess: float = 0.004, max_spheres: int = 64,
                       target_depth: float = TARGET_DEPTH) -> ObjectSpheres:
    """Spheres hugging `obj`'s solid, with the depth they cover (see the module docstring).

    Args:
        obj: the object (its shape and size; the pose is not used).
        max_excess: how far [m] a sphere may reach outside the solid, > 0.
        max_spheres: at most this many spheres (a tray needs at least 5).
        target_depth: depth [m] at which more spheres stop being worth it.

    Raises:
        SphereFitError: obj is not an ObjectSpec, or max_excess / max_spheres / target_depth is out of range.
    """
    if not isinstance(obj, ObjectSpec):
        raise SphereFitError(f"object_spheres takes an ObjectSpec, got {type(obj).__name__}")
    if isinstance(max_spheres, bool) or not isinstance(max_spheres, (int, np.integer)) or max_spheres < 1:
        raise SphereFitError(f"max_spheres must be an int >= 1, got {short(max_spheres)}")
    for name, value in (("max_excess", max_excess), ("target_depth", target_depth)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not (np.isfinite(value) and value > 0):
            raise SphereFitError(f"{name} must be a positive number of metres, got {short(value)}")
    fit = _fit_cached(obj, float(max_excess), int(max_spheres), float(target_depth))
    return dataclasses.replace(fit, centres=fit.centres.copy(), radii=fit.radii.copy())


def object_spheres(obj: ObjectSpec, *, max_excess: float = 0.004, max_spheres: int = 64
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Sphere centres [K, 3] in the object frame [m] and radii [K] [m] hugging `obj` (fit_object_spheres)."""
    fit = fit_object_spheres(obj, max_excess=max_excess, max_spheres=max_spheres)
    return fit.centres, fit.radii
