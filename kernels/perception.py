"""Point-cloud kernels of perception, each with its host-side launcher.

- `unproject`: per pixel of a depth image, the world point world_from_cam @ (K^-1 [u, v, 1] * d) and a flag
  (valid, invalid depth, or inside one of the robot's collision spheres).
- `plane_inlier_counts`: RANSAC scoring, inliers of H plane hypotheses (n . p = offset) counted in parallel over
  chunks of the points (one thread per hypothesis x chunk, atomic add per chunk).
- `plane_inliers`: mask of the points within a threshold of one plane.
- `cluster_labels`: Euclidean clustering on a wp.HashGrid: connected components of the graph "within radius and
  colour distance below a threshold", by in-place min-label propagation with pointer jumping; each component is
  labelled by its smallest point index, so the result does not depend on the thread order.

Lengths are metres; points are wp.vec3 (float32) arrays or numpy [N, 3].
"""

from __future__ import annotations

import numpy as np
import warp as wp

FLAG_VALID = wp.constant(0)
FLAG_DEPTH = wp.constant(1)  # NaN, non-positive, or outside [min_depth, max_depth]
FLAG_ROBOT = wp.constant(2)  # inside a (grown) robot sphere
SCORE_CHUNK = 4096  # points per thread when counting plane inliers


# ---------------------------------------------------------------- unprojection
@wp.kernel(enable_backward=False)
def unproject_kernel(
    # In:
    depth: wp.array2d(dtype=float),      # [H, W] optical-axis depth [m]
    k_inv: wp.mat33,                     # inverse intrinsics
    world_from_cam: wp.mat44,
    min_depth: float,
    max_depth: float,
    centres: wp.array(dtype=wp.vec3),    # [S] robot sphere centres, world [m]
    radii: wp.array(dtype=float),        # [S] radii + margin [m]
    # Out:
    points: wp.array2d(dtype=wp.vec3),   # [H, W] world points [m]
    flags: wp.array2d(dtype=wp.int32),   # [H, W] FLAG_*
):
    v, u = wp.tid()
    d = depth[v, u]
    ray = k_inv * wp.vec3(float(u), float(v), 1.0)
    p = wp.transform_point(world_from_cam, ray * d)
    points[v, u] = p
    flag = FLAG_VALID
    if not (d >= min_depth and d <= max_depth):  # also catches NaN
        flag = FLAG_DEPTH
    else:
        for s in range(centres.shape[0]):
            if wp.length(p - centres[s]) < radii[s]:
                flag = FLAG_ROBOT
    flags[v, u] = flag


def unproject(depth, K, world_from_cam, *, min_depth: float, max_depth: float, sphere_centres=None,
              sphere_radii=None, margin: float = 0.0, device=None) -> tuple[np.ndarray, np.ndarray]:
    """World points of every pixel of a depth image, with a validity flag.

    Args:
        depth: optical-axis depth [m], float [H, W] (NaN or <= 0 where unknown).
        K: intrinsics [px] [3, 3]; world_from_cam: the camera's OpenCV optical frame in the world [4, 4].
        min_depth, max_depth: depth range kept [m].
        sphere_centres, sphere_radii: robot collision spheres in the world [m] ([S, 3], [S]); None: none.
        margin: added to every sphere radius [m].
        device: Warp device (None: the default).

    Returns:
        points, world [m] float32 [H, W, 3]; flags int32 [H, W]: FLAG_VALID, FLAG_DEPTH or FLAG_ROBOT.
    """
    depth = np.ascontiguousarray(depth, dtype=np.float32)
    h, w = depth.shape
    if sphere_centres is None:
        sphere_centres, sphere_radii = np.zeros((0, 3), np.float32), np.zeros(0, np.float32)
    centres = np.asarray(sphere_centres, np.float32).reshape(-1, 3)
    radii = np.asarray(sphere_radii, np.float32).reshape(-1) + np.float32(margin)
    if len(radii) != len(centres):
        raise ValueError(f"sphere centres [S, 3] need radii [S], got {centres.shape} and {radii.shape}")
    k_inv = np.linalg.inv(np.asarray(K, np.float64)).astype(np.float32)
    points = wp.empty((h, w), dtype=wp.vec3, device=device)
    flags = wp.empty((h, w), dtype=wp.int32, device=device)
    wp.launch(unproject_kernel, dim=(h, w), device=device,
              inputs=[wp.array(depth, dtype=float, device=device), wp.mat33(*k_inv.ravel()),
                      wp.mat44(*np.asarray(world_from_cam, np.float32).ravel()), float(min_depth), float(max_depth),
                      wp.array(centres, dtype=wp.vec3, device=device), wp.array(radii, dtype=float, device=device)],
              outputs=[points, flags])
    return points.numpy().reshape(h, w, 3), flags.numpy()


# ---------------------------------------------------------------- plane hypotheses
@wp.kernel(enable_backward=False)
def plane_inlier_counts_kernel(
    # In:
    points: wp.array(dtype=wp.vec3),     # [N] [m]
    planes: wp.array(dtype=wp.vec4),     # [H] (unit normal, offset [m]); a zero normal scores nothing
    threshold: float,                    # inlier distance [m]
    chunk: int,                          # points per thread
    # Out:
    counts: wp.array(dtype=wp.int32),    # [H], zeroed by the caller
):
    h, c = wp.tid()
    q = planes[h]
    n = wp.vec3(q[0], q[1], q[2])
    if wp.length_sq(n) == 0.0:
        return
    start = c * chunk
    end = wp.min(start + chunk, points.shape[0])
    k = int(0)
    for i in range(start, end):
        if wp.abs(wp.dot(n, points[i]) - q[3]) <= threshold:
            k += 1
    wp.atomic_add(counts, h, k)


@wp.kernel(enable_backward=False)
def plane_inliers_kernel(
    points: wp.array(dtype=wp.vec3), plane: wp.vec4, threshold: float, inlier: wp.array(dtype=wp.int32),
):
    i = wp.tid()
    inlier[i] = 0
    if wp.abs(wp.dot(wp.vec3(plane[0], plane[1], plane[2]), points[i]) - plane[3]) <= threshold:
        inlier[i] = 1


def plane_inlier_counts(points, planes, threshold: float, *, device=None) -> np.ndarray:
    """Inlier counts of plane hypotheses.

    Args:
        points: [N, 3] [m] (numpy or a wp.vec3 array); planes: [H, 4] rows (unit normal, offset [m]) of
            n . p = offset, a zero normal for a rejected hypothesis (count 0); threshold: inlier distance [m].

    Returns:
        int64 [H]: points within `threshold` of each plane.
    """
    pts = points if isinstance(points, wp.array) else wp.array(np.asarray(points, np.float32), dtype=wp.vec3,
                                                               device=device)
    planes = np.asarray(planes, np.float32).reshape(-1, 4)
    counts = wp.zeros(len(planes), dtype=wp.int32, device=pts.device)
    chunks = max(1, -(-pts.shape[0] // SCORE_CHUNK))
    if len(planes) and pts.shape[0]:
        wp.launch(plane_inlier_counts_kernel, dim=(len(planes), chunks), device=pts.device,
                  inputs=[pts, wp.array(planes, dtype=wp.vec4, device=pts.device), float(threshold), SCORE_CHUNK],
                  outputs=[counts])
    return counts.numpy().astype(np.int64)


def plane_inliers(points, plane, threshold: float, *, device=None) -> np.ndarray:
    """Boolean mask [N] of the points within `threshold` [m] of the plane (unit normal, offset) [4]."""
    pts = points if isinstance(points, wp.array) else wp.array(np.asarray(points, np.float32), dtype=wp.vec3,
                                                               device=device)
    out = wp.empty(pts.shape[0], dtype=wp.int32, device=pts.device)
    if pts.shape[0]:
        wp.launch(plane_inliers_kernel, dim=pts.shape[0], device=pts.device,
                  inputs=[pts, wp.vec4(*np.asarray(plane, np.float32)), float(threshold)], outputs=[out])
    return out.numpy().astype(bool)


# ---------------------------------------------------------------- clustering
@wp.kernel(enable_backward=False)
def min_label_kernel(
    # In:
    grid: wp.uint64,
    points: wp.array(dtype=wp.vec3),     # [N] [m]
    colours: wp.array(dtype=wp.vec3),    # [N] colour coordinates (e.g. CIELAB)
    radius: float,                       # [m]
    colour_threshold: float,             # largest colour distance of a link
    # In / out:
    labels: wp.array(dtype=wp.int32),    # [N]
    changed: wp.array(dtype=wp.int32),   # [1], set to 1 when a label drops
):
    tid = wp.tid()
    i = wp.hash_grid_point_id(grid, tid)
    p = points[i]
    c = colours[i]
    best = labels[i]
    query = wp.hash_grid_query(grid, p, radius)
    j = int(0)
    while wp.hash_grid_query_next(query, j):
        if wp.length(points[j] - p) <= radius and wp.length(colours[j] - c) <= colour_threshold:
            best = wp.min(best, labels[j])
    if best < labels[i]:
        wp.atomic_min(labels, i, best)
        changed[0] = 1


@wp.kernel(enable_backward=False)
def pointer_jump_kernel(labels: wp.array(dtype=wp.int32)):
    i = wp.tid()
    label = labels[i]
    root = labels[label]
    while root < label:
        label = root
        root = labels[label]
    wp.atomic_min(labels, i, label)


def cluster_labels(points, colours, *, radius: float, colour_threshold: float, max_iterations: int = 1000,
                   grid_dim: int = 128, device=None) -> np.ndarray:
    """Connected components of the graph joining points within `radius` [m] whose colours lie within
    `colour_threshold` of each other (Euclidean distance of the colour vectors).

    Args:
        points: [N, 3] [m]; colours: [N, 3] (a perceptual space such as CIELAB, so distance is deltaE).
        radius: link distance [m], also the grid's cell size; colour_threshold: largest colour distance.
        max_iterations: bound on propagation sweeps (RuntimeError when reached without convergence).
        grid_dim: hash-grid cells per axis (the grid wraps; this only sets the hash table's size).

    Returns:
        int64 [N]: each point's component, labelled by the smallest point index in it.
    """
    pts = np.ascontiguousarray(points, np.float32).reshape(-1, 3)
    n = len(pts)
    if n == 0:
        return np.zeros(0, np.int64)
    if not radius > 0:
        raise ValueError(f"radius must be > 0 [m], got {radius}")
    wp_points = wp.array(pts, dtype=wp.vec3, device=device)
    device = wp_points.device
    wp_colours = wp.array(np.ascontiguousarray(colours, np.float32).reshape(-1, 3), dtype=wp.vec3, device=device)
    if wp_colours.shape[0] != n:
        raise ValueError(f"points [N, 3] need colours [N, 3], got {pts.shape[0]} and {wp_colours.shape[0]}")
    grid = wp.HashGrid(grid_dim, grid_dim, grid_dim, device=device)
    grid.build(wp_points, float(radius))
    labels = wp.array(np.arange(n, dtype=np.int32), dtype=wp.int32, device=device)
    changed = wp.zeros(1, dtype=wp.int32, device=device)
    for _ in range(max_iterations):
        changed.zero_()
        wp.launch(min_label_kernel, dim=n, device=device,
                  inputs=[grid.id, wp_points, wp_colours, float(radius), float(colour_threshold)],
                  outputs=[labels, changed])
        wp.launch(pointer_jump_kernel, dim=n, device=device, inputs=[labels])
        if not changed.numpy()[0]:
            return labels.numpy().astype(np.int64)
    raise RuntimeError(f"cluster_labels: labels still changing after {max_iterations} sweeps")
