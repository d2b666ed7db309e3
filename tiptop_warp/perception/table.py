"""The table: the dominant near-horizontal plane of the cloud, by RANSAC.

Hypotheses are planes through random point triples (a seeded numpy Generator); those tilted more than
`max_tilt` from world +z are rejected, the rest are scored in parallel by the inlier-count kernel on a random
sample of the cloud, and the best is refined by least squares (the smallest principal axis of its inliers),
twice, over the whole cloud.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.kernels import perception as kp
from tiptop_warp.perception.types import NoTableError, PointCloud, TablePlane


@dataclasses.dataclass(frozen=True)
class TableConfig:
    """Attributes:
        hypotheses: number of RANSAC planes tried; inlier_threshold: inlier distance to the plane [m];
        max_tilt: largest angle of the normal from world +z [rad]; min_inlier_share: smallest share of the
        cloud on the table; sample_size: points the hypotheses are scored on (a random sample); min_points:
        fewest cloud points to try; seed: the Generator's seed; device: Warp device (None: the default).
    """

    hypotheses: int = 256
    inlier_threshold: float = 0.004
    max_tilt: float = np.radians(10.0)
    min_inlier_share: float = 0.2
    sample_size: int = 20000
    min_points: int = 100
    seed: int = 0
    device: str | None = None


def _planes(p: np.ndarray) -> np.ndarray:
    """Planes (unit normal pointing up, offset) [H, 4] through point triples p [H, 3, 3]; zero rows where
    degenerate."""
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    ok = length[:, 0] > 1e-9
    n = np.where(ok[:, None], n / np.where(ok[:, None], length, 1.0), 0.0)
    n *= np.where(n[:, 2:3] < 0, -1.0, 1.0)
    return np.concatenate([n, np.einsum("hi,hi->h", n, p[:, 0])[:, None]], axis=1)


def _least_squares(points: np.ndarray) -> np.ndarray:
    """The total-least-squares plane (unit normal up, offset) [4] of points [M, 3]."""
    centre = points.mean(axis=0)
    n = np.linalg.svd(points - centre, full_matrices=False)[2][2]
    n = -n if n[2] < 0 else n
    return np.concatenate([n, [n @ centre]])


def fit_table(cloud: PointCloud, config: TableConfig | None = None) -> TablePlane:
    """The table plane of the cloud.

    Returns:
        TablePlane: normal up, offset, inlier indices, height (the plane's z at the inliers' mean xy) and the
        inliers' 1st / 99th percentile xy bounds lo, hi [m].

    Raises:
        NoTableError: too few points, no hypothesis within max_tilt of +z, or the best plane's inlier share
            below min_inlier_share.
    """
    config = TableConfig() if config is None else config
    n = len(cloud)
    if n < max(3, config.min_points):
        raise NoTableError(f"too few points for a table: {n} (at least {max(3, config.min_points)})")
    rng = np.random.default_rng(config.seed)
    pts = np.asarray(cloud.points, np.float64)
    planes = _planes(pts[rng.integers(0, n, (config.hypotheses, 3))])
    planes[planes[:, 2] < np.cos(config.max_tilt)] = 0.0
    if not planes[:, :3].any():
        raise NoTableError(f"no horizontal plane: none of {config.hypotheses} hypotheses is within "
                           f"{np.degrees(config.max_tilt):.1f} deg of +z")
    sample = pts if n <= config.sample_size else pts[rng.choice(n, config.sample_size, replace=False)]
    counts = kp.plane_inlier_counts(sample, planes, config.inlier_threshold, device=config.device)
    plane = planes[int(np.argmax(counts))]
    for _ in range(2):
        inliers = np.flatnonzero(kp.plane_inliers(pts, plane, config.inlier_threshold, device=config.device))
        if len(inliers) < 3:
            break
        plane = _least_squares(pts[inliers])
    inliers = np.flatnonzero(kp.plane_inliers(pts, plane, config.inlier_threshold, device=config.device))
    tilt = np.degrees(np.arccos(np.clip(plane[2], -1.0, 1.0)))
    if tilt > np.degrees(config.max_tilt):
        raise NoTableError(f"no horizontal plane: the best plane is tilted {tilt:.1f} deg from +z "
                           f"(max {np.degrees(config.max_tilt):.1f})")
    share = len(inliers) / n
    if share < config.min_inlier_share:
        raise NoTableError(f"the best horizontal plane holds {share:.1%} of the points, below the minimum "
                           f"{config.min_inlier_share:.1%}")
    normal, offset = plane[:3], float(plane[3])
    xy = pts[inliers, :2]
    mean = xy.mean(axis=0)
    height = (offset - normal[0] * mean[0] - normal[1] * mean[1]) / normal[2]
    return TablePlane(normal=normal, offset=offset, inliers=inliers, height=float(height),
                      lo=np.percentile(xy, 1, axis=0), hi=np.percentile(xy, 99, axis=0))
