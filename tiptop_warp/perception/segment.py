"""Objects on the table: the cloud's points above the table plane, split into Euclidean clusters of like colour.

Points more than `min_height` above the plane and inside the table's xy bounds (grown by `bounds_margin`) are
voxel-downsampled; voxels are linked when within `cluster_radius` of each other and within `colour_threshold`
in colour, and the connected components (kernels.perception `cluster_labels`, on a wp.HashGrid) are the
objects. Every point takes its voxel's label; clusters with too few points or too large an extent are dropped.

Colour: CIELAB (cv2.cvtColor) of the brightness-normalised RGB (each colour scaled so that its brightest channel
is 1). Shading and the textures' light and dark squares change a surface's brightness, not its chromaticity, so
one object stays within a few deltaE while two objects of different colours are far apart: touching objects of
different colours split, one object's checkerboard does not.

`segments_from_instances` is the oracle ("segmented" mode): the ground-truth instance ids give the segments.
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np
from scipy.spatial import cKDTree

from tiptop_warp.errors import InputError
from tiptop_warp.kernels import perception as kp
from tiptop_warp.observation import Observation
from tiptop_warp.perception.types import NoObjectsError, PointCloud, Segment, TablePlane

DARK = 0.08  # brightest-channel level below which a colour is normalised as if it were this bright (noise floor)


@dataclasses.dataclass(frozen=True)
class SegmentConfig:
    """Attributes:
        min_height: least height above the table plane of an object point [m]; max_height: most [m].
        bounds_margin: growth of the table's xy bounds within which objects are kept [m].
        voxel_size: side of the downsampling voxels [m]; cluster_radius: link distance of voxels [m].
        colour_threshold: largest colour difference of linked voxels [CIELAB deltaE].
        min_points: fewest cloud points of an object; max_extent: largest xy extent of an object [m].
        min_object_height: least height of an object's top above the table [m], its top taken robustly as the
            95th percentile of its points' heights: flatter clusters are the table's own depth noise (stereo puts
            a few per cent of table points several mm high, most of all beside objects, with outliers higher).
        margin_height: [m], margin_distance: [m] a low cluster (top under margin_height) of the table's colour
            (within colour_threshold of its inliers' median) whose points lie within margin_distance of a larger
            cluster (median horizontal distance) is that cluster's margin of table texture matched near its depth,
            not an object (stereo's foreground fattening around a low object; the table left of an object, which
            the right camera does not see, mismatched a few mm up beside a tall one).
        sliver_erosion: [px] and sliver_min_kept: a cluster whose pixel mask keeps less than this share when
            eroded by `sliver_erosion` px is a sliver, not a surface: the table texture that block matching drags
            to a foreground object's depth along its edges (foreground fattening), split off by its colour.
        split_distance: [deltaE] a cluster whose points' colours form two groups (2-means) whose centres are
            farther apart than this is split in two when each part is a surface (min_points, not a sliver): objects
            a few mm apart are linked through the blended colours of the pixels between them (single linkage
            chains red to yellow through orange), while one object's colours stay within a few deltaE; 0: never.
        device: Warp device (None: the default).
    """

    min_height: float = 0.004
    max_height: float = 0.5
    bounds_margin: float = 0.02
    voxel_size: float = 0.004
    cluster_radius: float = 0.009
    colour_threshold: float = 25.0
    min_points: int = 100
    min_object_height: float = 0.012
    max_extent: float = 0.4
    margin_height: float = 0.03
    margin_distance: float = 0.02
    sliver_erosion: int = 2
    sliver_min_kept: float = 0.35
    split_distance: float = 40.0
    device: str | None = None

    def __post_init__(self):
        if not 0 < self.voxel_size <= self.cluster_radius:
            raise InputError(f"need 0 < voxel_size <= cluster_radius [m], got {self.voxel_size}, "
                             f"{self.cluster_radius}")


def normalised_lab(rgb: np.ndarray) -> np.ndarray:
    """CIELAB (L 0-100, a, b) of uint8 RGB colours [N, 3] scaled to unit brightest channel, float32 [N, 3]."""
    c = np.asarray(rgb, np.float32).reshape(-1, 3) / 255.0
    c = np.clip(c / np.maximum(c.max(axis=1, keepdims=True), DARK), 0.0, 1.0)
    return cv2.cvtColor(c.reshape(-1, 1, 3), cv2.COLOR_RGB2Lab).reshape(-1, 3)


def voxelise(points: np.ndarray, size: float) -> tuple[np.ndarray, int]:
    """Voxel index of each point [N] (voxels numbered in lexicographic key order) and the voxel count."""
    keys = np.floor(np.asarray(points, np.float64) / size).astype(np.int64)
    _, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    return inverse, int(inverse.max()) + 1


def _means(values: np.ndarray, group: np.ndarray, count: int) -> np.ndarray:
    sums = np.stack([np.bincount(group, values[:, k], minlength=count) for k in range(values.shape[1])], axis=1)
    return sums / np.bincount(group, minlength=count)[:, None]


def _ordered(cloud: PointCloud, groups: list[np.ndarray]) -> list[Segment]:
    """Segments of index groups, sorted by centroid x, then y."""
    centroid = [cloud.points[g].mean(axis=0) for g in groups]
    order = sorted(range(len(groups)), key=lambda k: (float(centroid[k][0]), float(centroid[k][1])))
    return [Segment(cloud.subset(groups[k]), groups[k]) for k in order]


def segment_objects(cloud: PointCloud, table: TablePlane, config: SegmentConfig | None = None) -> list[Segment]:
    """The objects standing on `table`, one Segment each, sorted by centroid x then y.

    Raises:
        NoObjectsError: nothing stands above the table, or every cluster is too small or too large.
    """
    config = SegmentConfig() if config is None else config
    pts = np.asarray(cloud.points, np.float64)
    height = pts @ table.normal - table.offset
    lo, hi = table.lo - config.bounds_margin, table.hi + config.bounds_margin
    above = np.flatnonzero((height > config.min_height) & (height < config.max_height)
                           & np.all((pts[:, :2] >= lo) & (pts[:, :2] <= hi), axis=1))
    if above.size == 0:
        raise NoObjectsError(f"no point stands more than {config.min_height * 1e3:.0f} mm above the table "
                             f"within its bounds ({len(cloud)} points, {len(table.inliers)} on the table)")
    voxel, count = voxelise(pts[above], config.voxel_size)
    centres = _means(pts[above], voxel, count)
    colours = _means(normalised_lab(cloud.colours[above]), voxel, count)
    labels = kp.cluster_labels(centres, colours, radius=config.cluster_radius,
                               colour_threshold=config.colour_threshold, device=config.device)[voxel]
    lab = normalised_lab(cloud.colours)
    clusters = [above[labels == label] for label in np.unique(labels)]
    if config.split_distance > 0:  # before the size checks: two trays joined through the table's noise are too wide
        clusters = [part for g in clusters for part in _colour_parts(g, lab, cloud, config)]
    groups, dropped = [], []
    for g in clusters:
        extent = pts[g, :2].max(axis=0) - pts[g, :2].min(axis=0)
        top = np.percentile(height[g], 95)
        if (len(g) >= config.min_points and extent.max() <= config.max_extent and top >= config.min_object_height
                and not _sliver(cloud.pixels[g], cloud.image_shape, config)):
            groups.append(g)
        else:
            dropped.append(len(g))
    groups = [g for g in _without_margins(groups, pts, height, lab, table, config)
              if len(g) >= config.min_points]
    if not groups:
        raise NoObjectsError(f"{above.size} points above the table form {len(dropped)} clusters, none with "
                             f"{config.min_points}+ points, an extent under {config.max_extent} m and a top "
                             f"{config.min_object_height * 1e3:.0f}+ mm high (largest {max(dropped)} points)")
    return _ordered(cloud, groups)


def _without_margins(groups: list, pts: np.ndarray, height: np.ndarray, lab: np.ndarray, table: TablePlane,
                     config: SegmentConfig) -> list:
    """`groups` less the table-coloured margins of other groups (SegmentConfig.margin_height), and, in a group
    whose colour is far from the table's (twice colour_threshold), less its table-coloured points: the margin
    joined to it through the blended pixels of its outline."""
    if len(table.inliers) == 0:
        return groups
    table_lab = np.median(lab[table.inliers], axis=0)
    for i, g in enumerate(groups):
        off_table = np.linalg.norm(lab[g] - table_lab, axis=1)
        if np.median(off_table) > 2 * config.colour_threshold:
            groups[i] = g[off_table >= config.colour_threshold]
    out = []
    for i, g in enumerate(groups):
        low = np.percentile(height[g], 95) < config.margin_height
        if low and np.linalg.norm(np.median(lab[g], axis=0) - table_lab) < config.colour_threshold:
            others = [h for j, h in enumerate(groups) if j != i and len(h) > len(g)]
            if others:
                distance, _ = cKDTree(pts[np.concatenate(others), :2]).query(pts[g, :2], k=1)
                if np.median(distance) < config.margin_distance:
                    continue
        out.append(g)
    return out


def two_means(colours: np.ndarray, iterations: int = 10) -> tuple[np.ndarray, np.ndarray]:
    """Lloyd's 2-means of colours [N, 3], started at the 5th and 95th percentiles along their principal axis:
    (label of each colour 0 / 1 [N], the two centres [2, 3])."""
    mean = colours.mean(axis=0)
    _, _, axes = np.linalg.svd(colours - mean, full_matrices=False)
    t = (colours - mean) @ axes[0]
    centres = np.stack([colours[np.argmin(np.abs(t - np.percentile(t, q)))] for q in (5, 95)]).astype(float)
    label = np.zeros(len(colours), int)
    for _ in range(iterations):
        label = np.argmin(np.linalg.norm(colours[:, None, :] - centres[None], axis=2), axis=1)
        if label.min() == label.max():
            break
        centres = np.stack([colours[label == k].mean(axis=0) for k in (0, 1)])
    return label, centres


def _colour_parts(group: np.ndarray, lab: np.ndarray, cloud: PointCloud, config: SegmentConfig,
                  depth: int = 2) -> list[np.ndarray]:
    """`group` (point indices) split by colour (SegmentConfig.split_distance), each part split again down to
    `depth` levels; the group itself when a part would be too small or a sliver."""
    if depth == 0 or len(group) < 2 * config.min_points:
        return [group]
    label, centres = two_means(lab[group])
    if np.linalg.norm(centres[0] - centres[1]) <= config.split_distance:
        return [group]
    parts = [group[label == k] for k in (0, 1)]
    if any(len(p) < config.min_points or _sliver(cloud.pixels[p], cloud.image_shape, config) for p in parts):
        return [group]
    return [q for p in parts for q in _colour_parts(p, lab, cloud, config, depth - 1)]


def _sliver(pixels: np.ndarray, image_shape: tuple[int, int], config: SegmentConfig) -> bool:
    """Whether the pixel mask keeps less than config.sliver_min_kept of itself under an erosion (after a 3x3
    closing that fills single missing pixels)."""
    mask = np.zeros(int(np.prod(image_shape)), np.uint8)
    mask[pixels] = 1
    mask = cv2.morphologyEx(mask.reshape(image_shape), cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
    k = 2 * config.sliver_erosion + 1
    kept = cv2.erode(mask, np.ones((k, k), np.uint8)).sum()
    return bool(kept < config.sliver_min_kept * mask.sum())


def segments_from_instances(obs: Observation, cloud: PointCloud) -> list[Segment]:
    """Segments of the ground-truth instance ids ("segmented" mode): every named instance but the table (robot
    and background pixels carry no name), sorted by centroid x then y.

    Raises:
        NoObjectsError: the observation has no instance ids, or no object's pixel is in the cloud.
    """
    if obs.instance_ids is None:
        raise NoObjectsError("segmented mode: the observation carries no instance ids (render it with oracle=True)")
    ids = np.asarray(obs.instance_ids).reshape(-1)[cloud.pixels]
    objects = sorted(k for k, name in obs.instance_names.items() if name != "table")
    groups = [np.flatnonzero(ids == k) for k in objects]
    groups = [g for g in groups if g.size]
    if not groups:
        raise NoObjectsError(f"segmented mode: none of the {len(objects)} named objects has a point in the cloud")
    return _ordered(cloud, groups)
