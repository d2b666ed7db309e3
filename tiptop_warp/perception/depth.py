"""Depth of the left camera from the rectified stereo pair (OpenCV StereoSGBM), or from the oracle's ground truth.

Stereo: semi-global block matching on the grey pair gives the left disparity in 1/16 px; a second matcher on the
mirrored pair (right image as the reference) gives the right disparity, and a left pixel is kept only where the
two agree within `lr_max_diff` px (left-right consistency: occlusions and mismatches disagree). SGBM's own
speckle filter removes small islands of disparity. depth = fx * baseline / disparity [m]; everything rejected
is NaN, never 0. The leftmost min_disparity + num_disparities - 1 columns cannot be matched over the full
range and are always invalid.
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np

from tiptop_warp.errors import InputError
from tiptop_warp.observation import Observation
from tiptop_warp.perception.types import DepthError, DepthImage

MODES = {"sgbm": cv2.STEREO_SGBM_MODE_SGBM, "hh": cv2.STEREO_SGBM_MODE_HH, "3way": cv2.STEREO_SGBM_MODE_SGBM_3WAY}


@dataclasses.dataclass(frozen=True)
class StereoConfig:
    """StereoSGBM settings and the depth range kept.

    Attributes:
        num_disparities: disparity search range [px], a positive multiple of 16; with min_disparity 0 it sets
            the nearest depth seen, fx * baseline / num_disparities (0.375 m for fx 600 px, baseline 6 cm).
        min_disparity: smallest disparity searched [px].
        block_size: odd matching window side [px].
        mode: "hh" (cost aggregated along 8 paths: on the rendered scenes half the error and a third of the
            outliers of "sgbm", at twice its time), "sgbm" (5 paths) or "3way" (fastest).
        p1_factor, p2_factor: SGBM smoothness penalties P1 = p1_factor * block_size^2 (disparity steps of
            1 px), P2 = p2_factor * block_size^2 (larger steps); P2 > P1.
        uniqueness_ratio: margin [%] by which the best match must beat the second best.
        speckle_window: largest disparity island [px] removed as speckle (0: no speckle filter).
        speckle_range: disparity variation [px] within one connected island.
        disp12_max_diff: SGBM's internal left-right check [px] (-1: off).
        lr_max_diff: our left-right consistency check against the mirrored matcher [px] (< 0: off).
        min_depth, max_depth: depth range kept [m]; outside it is NaN.
    """

    num_disparities: int = 96
    min_disparity: int = 0
    block_size: int = 9
    mode: str = "hh"
    p1_factor: int = 8
    p2_factor: int = 32
    uniqueness_ratio: int = 10
    speckle_window: int = 100
    speckle_range: int = 2
    disp12_max_diff: int = 1
    lr_max_diff: float = 1.0
    min_depth: float = 0.2
    max_depth: float = 2.0

    def __post_init__(self):
        if self.num_disparities <= 0 or self.num_disparities % 16:
            raise InputError(f"num_disparities must be a positive multiple of 16, got {self.num_disparities}")
        if self.block_size < 1 or self.block_size % 2 == 0:
            raise InputError(f"block_size must be odd and >= 1, got {self.block_size}")
        if not 0 <= self.p1_factor < self.p2_factor:
            raise InputError(f"need 0 <= p1_factor < p2_factor, got {self.p1_factor}, {self.p2_factor}")
        if not 0 < self.min_depth < self.max_depth:
            raise InputError(f"need 0 < min_depth < max_depth [m], got {self.min_depth}, {self.max_depth}")
        if self.mode not in MODES:
            raise InputError(f"unknown SGBM mode {self.mode!r}; modes: {', '.join(MODES)}")

    def matcher(self, min_disparity: int | None = None) -> cv2.StereoSGBM:
        b2 = self.block_size * self.block_size
        return cv2.StereoSGBM.create(
            minDisparity=self.min_disparity if min_disparity is None else min_disparity,
            numDisparities=self.num_disparities, blockSize=self.block_size, P1=self.p1_factor * b2,
            P2=self.p2_factor * b2, disp12MaxDiff=self.disp12_max_diff, uniquenessRatio=self.uniqueness_ratio,
            speckleWindowSize=self.speckle_window, speckleRange=self.speckle_range, mode=MODES[self.mode])


def disparities(left: np.ndarray, right: np.ndarray, config: StereoConfig) -> tuple[np.ndarray, np.ndarray]:
    """Left and right disparity maps [px] (float32, NaN where SGBM found none) of a rectified grey pair.

    The right map comes from the same matcher run on the mirrored pair: mirrored, the right image is the
    reference and its matches lie to the "left", as SGBM searches."""
    invalid = (config.min_disparity - 1) * 16
    dl = config.matcher().compute(left, right)
    dr = config.matcher().compute(np.ascontiguousarray(right[:, ::-1]), np.ascontiguousarray(left[:, ::-1]))
    dr = np.ascontiguousarray(dr[:, ::-1])
    out = []
    for d in (dl, dr):
        f = d.astype(np.float32) / 16.0
        f[d <= invalid] = np.nan
        f[d < max(config.min_disparity, 0) * 16] = np.nan
        out.append(f)
    return out[0], out[1]


def left_right_consistent(dl: np.ndarray, dr: np.ndarray, max_diff: float) -> np.ndarray:
    """Mask of left pixels whose disparity d matches the right map at column u - d within max_diff [px]."""
    h, w = dl.shape
    u = np.broadcast_to(np.arange(w, dtype=np.float32), (h, w))
    ur = np.rint(u - np.nan_to_num(dl, nan=-1e6)).astype(np.int64)
    inside = np.isfinite(dl) & (ur >= 0) & (ur < w)
    rows = np.broadcast_to(np.arange(h)[:, None], (h, w))
    back = np.full((h, w), np.nan, np.float32)
    back[inside] = dr[rows[inside], ur[inside]]
    with np.errstate(invalid="ignore"):
        return inside & (np.abs(back - dl) <= max_diff)


def stereo_depth(obs: Observation, config: StereoConfig | None = None) -> DepthImage:
    """Left-camera depth [m] from the observation's rectified pair by StereoSGBM.

    Returns:
        DepthImage (source "stereo"), float32 [H, W], NaN where no consistent match lies in the depth range.

    Raises:
        DepthError: the images are too narrow for the disparity range, or no pixel has a valid depth.
    """
    config = StereoConfig() if config is None else config
    lost = config.min_disparity + config.num_disparities
    if obs.width <= lost:
        raise DepthError(f"stereo: the images are {obs.width} px wide, no wider than the disparity range "
                         f"({lost} px); lower StereoConfig.num_disparities")
    grey = [cv2.cvtColor(np.ascontiguousarray(im), cv2.COLOR_RGB2GRAY) for im in obs.rgb]
    dl, dr = disparities(grey[0], grey[1], config)
    if config.lr_max_diff >= 0:
        dl[~left_right_consistent(dl, dr, config.lr_max_diff)] = np.nan
    dl[:, :lost - 1] = np.nan
    with np.errstate(divide="ignore", invalid="ignore"):
        depth = (obs.K[0, 0] * obs.baseline / dl).astype(np.float32)
        depth[~((dl > 0) & (depth >= config.min_depth) & (depth <= config.max_depth))] = np.nan
    if not np.isfinite(depth).any():
        raise DepthError(f"stereo: no pixel has a consistent disparity within {config.min_depth}-{config.max_depth} m"
                         f" (textureless, blank or mismatched images?)")
    return DepthImage(depth, "stereo")


def ground_truth_depth(obs: Observation) -> DepthImage:
    """The oracle's left-camera depth, 0 and inf (nothing seen) made NaN.

    Raises:
        DepthError: the observation carries no ground-truth depth, or it sees nothing.
    """
    if obs.depth is None:
        raise DepthError("ground truth: the observation carries no depth image (render it with oracle=True)")
    depth = np.array(obs.depth, dtype=np.float32)
    depth[~(np.isfinite(depth) & (depth > 0))] = np.nan
    if not np.isfinite(depth).any():
        raise DepthError("ground truth: every pixel of the depth image is 0 or inf (nothing seen)")
    return DepthImage(depth, "ground truth")
