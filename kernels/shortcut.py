"""Path shortcutting in one kernel thread: random shortcuts, then waypoint bypasses.

A path of `length[0]` waypoints [rad] in `path` [capacity, dof] is shortened in place. Each of `attempts`
random attempts draws two arc-length positions u0 < u1 (Warp's RNG, stream (seed, 0)); when they lie on
different segments ia < ib and the straight edge between their points pa, pb is shorter than the stretch
between them by more than `min_gain` [rad], that edge (checked by kernels/certify.py) replaces the stretch:
path[..ia], pa, pb, path[ib + 1..] (so the path never gets longer, by the triangle inequality). Then every
interior waypoint whose neighbours see each other is dropped, in one pass along the path. The certified
radii of the waypoints are kept beside them, so each edge check evaluates only its interior configurations.

Before anything is checked, waypoints that lie on the straight segment between their kept neighbours (within
COLLINEAR_TOL [rad] in every joint, as the timing's drop_collinear) are dropped without a check: the segment
is the checked edges themselves. RRT-Connect's connect steps leave such chains (a third of the waypoints of
the raw paths of the published set), and bypassing them with edge checks took about 40 % of a bypass pass.
"""

from __future__ import annotations

import warp as wp

from .certify import CheckModel, edge_free, row_radius

COLLINEAR_TOL = wp.constant(1.0e-6)  # [rad] (planning/timing.py's COLLINEAR_TOL)


@wp.func
def _distance(a: wp.array2d(dtype=float), i: int, b: wp.array2d(dtype=float), k: int):
    d = float(0.0)
    for j in range(a.shape[1]):
        x = b[k, j] - a[i, j]
        d += x * x
    return wp.sqrt(d)


@wp.func
def _move(path: wp.array2d(dtype=float), radius: wp.array(dtype=float), src: int, dst: int, n: int):
    """Rows src .. src + n - 1 of path (and radius) moved to dst .. dst + n - 1 (overlap allowed)."""
    for c in range(n):
        k = c
        if dst > src:
            k = n - 1 - c
        for j in range(path.shape[1]):
            path[dst + k, j] = path[src + k, j]
        radius[dst + k] = radius[src + k]


@wp.func
def _segment(path: wp.array2d(dtype=float), n: int, u: float, pts: wp.array2d(dtype=float), row: int):
    """Index of the segment holding arc length u [rad] along path[:n]; its point is written to pts[row]."""
    s = float(0.0)
    k = int(0)
    t = float(0.0)
    while k < n - 2:
        seg = _distance(path, k, path, k + 1)
        if s + seg > u:
            break
        s += seg
        k += 1
    seg = _distance(path, k, path, k + 1)
    if seg > 0.0:
        t = wp.clamp((u - s) / seg, 0.0, 1.0)
    for j in range(path.shape[1]):
        pts[row, j] = path[k, j] + t * (path[k + 1, j] - path[k, j])
    return k


@wp.func
def _off_segment(path: wp.array2d(dtype=float), a: int, c: int, b: int):
    """Largest joint distance [rad] of waypoint b from the segment path[a] -> path[c]."""
    dd = float(0.0)
    dx = float(0.0)
    for j in range(path.shape[1]):
        d = path[c, j] - path[a, j]
        dd += d * d
        dx += (path[b, j] - path[a, j]) * d
    t = float(0.0)
    if dd > 0.0:
        t = wp.clamp(dx / dd, 0.0, 1.0)
    gap = float(0.0)
    for j in range(path.shape[1]):
        gap = wp.max(gap, wp.abs(path[a, j] + t * (path[c, j] - path[a, j]) - path[b, j]))
    return gap


@wp.func
def _drop_collinear(path: wp.array2d(dtype=float), n: int):
    """Drops, in place, the interior waypoints of path[:n] that lie within COLLINEAR_TOL of the segment
    joining the kept waypoints around them (every dropped one is tested against the final segment); the new
    n. Rows below the returned count are final; rows from it on still hold the input's rows of that index."""
    kept = int(1)  # rows [0, kept) are placed; row kept - 1 is input waypoint `last`
    last = int(0)
    for k in range(1, n):
        drop = k < n - 1
        if drop:
            for b in range(last + 1, k + 1):  # every waypoint after `last` up to k, against kept - 1 -> k + 1
                if _off_segment(path, kept - 1, k + 1, b) > COLLINEAR_TOL:
                    drop = False
        if not drop:
            for j in range(path.shape[1]):
                path[kept, j] = path[k, j]
            kept += 1
            last = k
    return kept


@wp.func
def _bypass(m: CheckModel, path: wp.array2d(dtype=float), radius: wp.array(dtype=float), n: int,
            q: wp.array2d(dtype=float), link_pose: wp.array2d(dtype=wp.transform)):
    """Drops, in one pass along path[:n], every interior waypoint whose neighbours see each other; the new n."""
    k = int(1)
    while k < n - 1:
        if edge_free(m, path, k - 1, k + 1, radius[k - 1], radius[k + 1], q, 0, link_pose, int(0)):
            _move(path, radius, k + 1, k, n - k - 1)
            n -= 1
        else:
            k += 1
    return n


@wp.kernel(enable_backward=False)
def shortcut_kernel(
    # In:
    m: CheckModel,
    seed: int,
    attempts: int,                                 # random shortcut attempts
    min_gain: float,                               # [rad] shortest length gain an attempt is checked for
    # In/out:
    path: wp.array2d(dtype=float),                 # [capacity, dof] waypoints [rad]
    length: wp.array(dtype=int),                   # [1] waypoint count
    # Scratch:
    radius: wp.array(dtype=float),                 # [capacity] certified radius of each waypoint [m]
    pts: wp.array2d(dtype=float),                  # [2, dof] shortcut ends
    q: wp.array2d(dtype=float),                    # [1, dof]
    link_pose: wp.array2d(dtype=wp.transform),     # [1, L]
):
    n = _drop_collinear(path, length[0])
    state = wp.rand_init(seed, 0)
    for k in range(n):
        radius[k] = row_radius(m, path, k, q, 0, link_pose, int(0))
    n = _bypass(m, path, radius, n, q, link_pose)
    for _ in range(attempts):
        if n <= 2:
            break
        total = float(0.0)
        for k in range(n - 1):
            total += _distance(path, k, path, k + 1)
        u0 = wp.randf(state, 0.0, total)
        u1 = wp.randf(state, 0.0, total)
        if u1 < u0:
            u = u0
            u0 = u1
            u1 = u
        ia = _segment(path, n, u0, pts, 0)
        ib = _segment(path, n, u1, pts, 1)
        grows = ib == ia + 1  # the new path has one waypoint more
        if ib > ia and (u1 - u0) - _distance(pts, 0, pts, 1) > min_gain and (not grows or n < path.shape[0]):
            r0 = row_radius(m, pts, 0, q, 0, link_pose, int(0))
            r1 = row_radius(m, pts, 1, q, 0, link_pose, int(0))
            if r0 > 0.0 and r1 > 0.0 and edge_free(m, pts, 0, 1, r0, r1, q, 0, link_pose, int(0)):
                _move(path, radius, ib + 1, ia + 3, n - ib - 1)
                for j in range(path.shape[1]):
                    path[ia + 1, j] = pts[0, j]
                    path[ia + 2, j] = pts[1, j]
                radius[ia + 1] = r0
                radius[ia + 2] = r1
                n = n + 2 - (ib - ia)
    n = _bypass(m, path, radius, n, q, link_pose)
    length[0] = n


def shortcut(model: CheckModel, path: wp.array, length: wp.array, radius: wp.array, pts: wp.array, q: wp.array,
             link_pose: wp.array, *, seed: int, attempts: int, min_gain: float = 1.0e-6) -> None:
    """Launch `shortcut_kernel` on one thread (see it for the arguments)."""
    wp.launch(shortcut_kernel, dim=1, device=path.device,
              inputs=[model, int(seed) & 0x7FFFFFFF, int(attempts), float(min_gain)],
              outputs=[path, length, radius, pts, q, link_pose])
