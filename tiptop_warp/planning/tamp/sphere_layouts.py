"""Sphere layouts that hug a solid, one per solid kind, each with the coverage depth it guarantees by construction.

Every layout partitions a region holding the solid eroded by a depth D into cells and puts a sphere at the
centre c of each cell that may hold a point D deep, with radius r = depth(c) + e, where depth(c) is c's exact
distance to the solid's boundary: the sphere then sticks out of the solid by at most e (a point p of it lies
within |p - c| - depth(c) <= e of the ball of radius depth(c) about c, which is inside the solid). Each such
cell's farthest point is within r of its centre, so every point at depth >= D is covered. Boxes and cylinders
use their exact depth (box_layout, cylinder_layers); convex hulls the depth -max(n.x + d) of their facet planes,
exact inside, on grids and rings whose uncovered cells are split (hull_grid, hull_rings). Layouts return
(centres [K, 3] [m], radii [K] [m]) or None when a cell cannot be covered at depth D.
"""

from __future__ import annotations

import numpy as np

SHRINK = 1.0 - 1e-9  # radii just inside the bound, so that rounding never puts a sphere past max_excess


def box_triples(max_spheres: int) -> np.ndarray:
    """Grid counts (nx, ny, nz) with nx * ny * nz <= max_spheres, shape [M, 3]."""
    K = max_spheres
    return np.array([(x, y, z) for x in range(1, K + 1) for y in range(1, K // x + 1)
                     for z in range(1, K // (x * y) + 1)], float)


def box_gap(half: np.ndarray, n: np.ndarray, D, e: float) -> np.ndarray:
    """How far the worst cell of the grid `n` [M, 3] on the box `half` [3] eroded by D [M] is from covered [m]:
    <= 0 when covered. The corner cell is the worst: its centre is D + min(a) deep, a = (half - D) / n."""
    a = (half - np.asarray(D, float)[..., None]) / n
    return np.linalg.norm(a, axis=-1) - a.min(axis=-1) - D - e


def box_min_depth(half: np.ndarray, n: np.ndarray, e: float) -> np.ndarray:
    """Smallest D at which grid `n` [M, 3] covers the box `half` [3] (bisection), shape [M]; nan if none does."""
    lo, hi = np.zeros(len(n)), np.full(len(n), half.min() * (1.0 - 1e-6))
    ok0 = box_gap(half, n, lo, e) <= 0
    for _ in range(40):  # to half.min() / 2^40
        mid = 0.5 * (lo + hi)
        good = box_gap(half, n, mid, e) <= 0
        hi, lo = np.where(good, mid, hi), np.where(good, lo, mid)
    return np.where(ok0, 0.0, np.where(box_gap(half, n, hi, e) <= 0, hi, np.nan))


def box_layout(half: np.ndarray, n, D: float, e: float) -> tuple[np.ndarray, np.ndarray]:
    """Grid `n` (3,) of cells over the box `half` [3] eroded by D, centred on the origin; radii depth + e."""
    axes = [(-(h - D) + (h - D) / k * (2 * np.arange(k) + 1)) for h, k in zip(half, np.asarray(n, int))]
    centres = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    return centres, (np.min(half - np.abs(centres), axis=1) + e) * SHRINK


def _ring_sectors(r0: float, r1: float, reach: float) -> int | None:
    """Fewest sectors m of the annulus r0..r1 (r0 > 0) whose farthest corner is within `reach` of the sector's
    centre (mid-radius, mid-angle); None if even thin sectors are not. The farthest point of an annular sector
    from that centre is a corner: the squared distance is convex along each radial edge and grows with the
    angle along each arc."""
    rm = 0.5 * (r0 + r1)
    if reach < 0.5 * (r1 - r0):
        return None
    cos_half = max((r * r + rm * rm - reach * reach) / (2 * r * rm) for r in (r0, r1))
    return 1 if cos_half <= -1 else int(np.ceil(np.pi / np.arccos(min(cos_half, 1.0)) - 1e-12))


def _layer_rings(R: float, D: float, e: float, depth_z: float, az: float) -> tuple[float, list[int]] | None:
    """Rings of a layer of half thickness az whose mid-plane is depth_z below the cap, over the disc of radius
    R - D: (ring width, sectors per ring; ring 0 is a disc) with the fewest spheres, None if none covers."""
    best = None
    for nr in range(1, 7):
        w, ms = (R - D) / nr, []
        for k in range(nr):
            r = min(R - (k + 0.5) * w if k else R, depth_z) + e
            reach = np.sqrt(max(r * r - az * az, 0.0)) if r > az else -1.0
            m = (1 if reach >= w else None) if k == 0 else _ring_sectors(k * w, (k + 1) * w, reach)
            if m is None:
                break
            ms.append(m)
        else:
            if best is None or sum(ms) < sum(best[1]):
                best = (w, ms)
    return best


def cylinder_layers(R: float, H: float, D: float, e: float, max_spheres: int) -> list | None:
    """Layers (z, az, ring width, sectors) over the cylinder of radius R, half height H [m] eroded by D, chosen
    greedily from the cap down: of eight thicknesses (and one layer through the middle), the one that covers the
    most height per sphere. Layers of the upper half are mirrored; None if over max_spheres or uncoverable."""
    top, layers, total = H - D, [], 0
    while top > 1e-12:
        options = []  # (height covered per sphere, half thickness, centre z, ring width, sectors)
        for a in (top * j / 16 for j in range(1, 9)):
            rings = _layer_rings(R, D, e, H - (top - a), a)
            if rings:
                options.append((2 * a / sum(rings[1]), a, top - a, *rings))
        mid = _layer_rings(R, D, e, H, top)
        if mid:
            options.append((2 * top / sum(mid[1]), top, 0.0, *mid))
        if not options:
            return None
        _, a, z, w, ms = max(options, key=lambda o: (o[0], o[1]))
        layers.append((z, a, w, ms))
        total += sum(ms) * (2 if z else 1)
        if total > max_spheres:
            return None
        top = 0.0 if z == 0 else top - 2 * a
    return layers


def cylinder_layout(R: float, H: float, e: float, layers: list) -> tuple[np.ndarray, np.ndarray]:
    """Spheres of `cylinder_layers` (radii depth + e at each centre)."""
    centres = []
    for z, _, w, ms in layers:
        for zz in ((z, -z) if z else (0.0,)):
            for k, m in enumerate(ms):
                t = 2 * np.pi * (np.arange(m) + 0.5) / m
                rm = (k + 0.5) * w if k else 0.0
                centres.append(np.stack([rm * np.cos(t), rm * np.sin(t), np.full(m, zz)], axis=1))
    c = np.concatenate(centres)
    return c, (np.minimum(R - np.hypot(c[:, 0], c[:, 1]), H - np.abs(c[:, 2])) + e) * SHRINK


OCTANTS = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])


def hull_grid(planes: np.ndarray, lo: np.ndarray, hi: np.ndarray, n, D: float, e: float, *, levels: int = 2):
    """Grid `n` (3,) of cells over lo + D .. hi - D, which holds the convex solid {y: n.y + d <= 0} of `planes`
    [F, 4] (unit n, bounds lo..hi [3]) eroded by D. A cell with no point D deep is dropped: the largest over the
    planes of the plane's least value on the cell, n.c + d - |n|.a, exceeds -D. Any other cell is covered by
    the sphere at its centre c when c is inside and its half diagonal is <= depth(c) + e, depth(c) = -max(n.c
    + d); if not, it is split in 8, `levels` times at most. None if a cell is left uncovered."""
    n = np.asarray(n, int)
    a = np.maximum(0.5 * (hi - lo) - D, 0.0) / n
    axes = [l + D + a_i * (2 * np.arange(k) + 1) for l, a_i, k in zip(lo, a, n)]
    c = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    centres, radii = [], []
    for level in range(levels + 1):
        values = c @ planes[:, :3].T + planes[:, 3]
        deep = (values - np.abs(planes[:, :3]) @ a).max(axis=1) <= -D
        c, depth = c[deep], -values[deep].max(axis=1)
        ok = (depth > 0) & (np.linalg.norm(a) <= depth + e)
        centres.append(c[ok])
        radii.append((depth[ok] + e) * SHRINK)
        if ok.all():
            break
        if level == levels:
            return None
        a = 0.5 * a
        c = (c[~ok][:, None] + OCTANTS[None] * 2 * a).reshape(-1, 3)
    centres, radii = np.concatenate(centres), np.concatenate(radii)
    return (centres, radii) if len(radii) else None


def _sector_reach(r0, r1, half_angle, disc):
    """Farthest distance in the plane from a cell's centre to its points: a disc's radius r1, or an annular
    sector's farthest corner from its mid-radius, mid-angle centre (_ring_sectors says why a corner)."""
    rm = 0.5 * (r0 + r1)
    far = np.maximum(r0 * r0 + rm * rm - 2 * r0 * rm * np.cos(half_angle),
                     r1 * r1 + rm * rm - 2 * r1 * rm * np.cos(half_angle))
    return np.where(disc, r1, np.sqrt(np.maximum(far, 0.0)))


def hull_rings(planes: np.ndarray, frame: np.ndarray, zlo: float, zhi: float, rho: float, nz: int, nr: int,
               D: float, e: float, *, levels: int = 2):
    """Layers `nz` x rings `nr` (ring 0 a disc) about the axis of `frame` [4, 4] (cylinder coordinates in the
    solid's frame), over z in zlo + D .. zhi - D and radius up to rho - D, which hold the convex solid of
    `planes` [F, 4] eroded by D when it lies within radius rho of the axis. Cells are covered and split as in
    hull_grid (a disc splits into a disc of half the radius and 3 sectors, a sector in 2 x 2 x 2), dropped
    when depth(c) + reach < D by the 1-Lipschitz depth. None if a cell is left uncovered."""
    az, w = (zhi - zlo - 2 * D) / (2 * nz), (rho - D) / nr
    if az <= 0 or w <= 0:
        return None
    cells = []  # r0, r1, theta centre, half angle, z, half height, disc
    for j in range(nz):
        z = zlo + D + az * (2 * j + 1)
        cells.append((0.0, w, 0.0, np.pi, z, az, True))
        for k in range(1, nr):
            m = max(3, round(np.pi * (2 * k + 1)))
            cells += [(k * w, (k + 1) * w, 2 * np.pi * (i + 0.5) / m, np.pi / m, z, az, False) for i in range(m)]
    cell = np.array(cells, float)
    centres, radii = [], []
    for level in range(levels + 1):
        r0, r1, th, ha, z, hz, disc = cell.T
        disc = disc > 0.5
        rm = np.where(disc, 0.0, 0.5 * (r0 + r1))
        local = np.stack([rm * np.cos(th), rm * np.sin(th), z, np.ones_like(z)], axis=1)
        c = (local @ frame.T)[:, :3]
        reach = np.hypot(_sector_reach(r0, r1, ha, disc), hz)
        depth = -(c @ planes[:, :3].T + planes[:, 3]).max(axis=1)
        keep = depth + reach >= D
        ok = keep & (depth > 0) & (reach <= depth + e)
        centres.append(c[ok])
        radii.append((depth[ok] + e) * SHRINK)
        split = cell[keep & ~ok]
        if not len(split):
            break
        if level == levels:
            return None
        cell = np.concatenate([_split_rings(row) for row in split])
    centres, radii = np.concatenate(centres), np.concatenate(radii)
    return (centres, radii) if len(radii) else None


def _split_rings(row: np.ndarray) -> np.ndarray:
    r0, r1, th, ha, z, hz, disc = row
    out = []
    for dz in (-0.5 * hz, 0.5 * hz):
        if disc > 0.5:
            out.append((0.0, 0.5 * r1, 0.0, np.pi, z + dz, 0.5 * hz, 1.0))
            out += [(0.5 * r1, r1, 2 * np.pi * (i + 0.5) / 3, np.pi / 3, z + dz, 0.5 * hz, 0.0) for i in range(3)]
        else:
            rm = 0.5 * (r0 + r1)
            out += [(a, b, th + s * 0.5 * ha, 0.5 * ha, z + dz, 0.5 * hz, 0.0) for a, b in ((r0, rm), (rm, r1))
                    for s in (-1, 1)]
    return np.array(out)
