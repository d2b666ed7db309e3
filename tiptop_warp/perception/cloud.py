"""World point cloud of the left camera's valid depth pixels, with the robot's own points removed.

Each pixel (u, v) of depth d becomes p_world = world_from_cam @ (K^-1 [u, v, 1] * d) (kernels.perception
`unproject`); pixels out of the depth range and points inside the robot's collision spheres at q0, grown by a
margin, are dropped. The spheres come from the caller (the orchestrator reads them off the robot model), so
perception never imports the simulator.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import InputError
from tiptop_warp.kernels import perception as kp
from tiptop_warp.observation import Observation
from tiptop_warp.perception.types import DepthImage, EmptyPointCloudError, PointCloud


@dataclasses.dataclass(frozen=True)
class CloudConfig:
    """Attributes: min_depth, max_depth: depth range kept [m]; robot_margin: growth of the robot's collision
    spheres when removing its own points [m]; device: Warp device of the kernel (None: the default)."""

    min_depth: float = 0.1
    max_depth: float = 2.0
    robot_margin: float = 0.01
    device: str | None = None

    def __post_init__(self):
        if not 0 <= self.min_depth < self.max_depth:
            raise InputError(f"need 0 <= min_depth < max_depth [m], got {self.min_depth}, {self.max_depth}")
        if self.robot_margin < 0:
            raise InputError(f"robot_margin must be >= 0 [m], got {self.robot_margin}")


def point_cloud(obs: Observation, depth: DepthImage, config: CloudConfig | None = None,
                robot_spheres: tuple[np.ndarray, np.ndarray] | None = None) -> PointCloud:
    """World points and colours of the valid pixels of `depth`.

    Args:
        obs: the observation `depth` belongs to (its K, world_from_cam and left image).
        depth: left-camera depth [m] [H, W], NaN where invalid.
        config: depth range and robot margin.
        robot_spheres: (centres [S, 3], radii [S]) of the robot's collision spheres at obs.q0, world frame [m];
            None keeps every point.

    Raises:
        EmptyPointCloudError: no point is left (the message says how many were lost to depth and to the robot).
    """
    config = CloudConfig() if config is None else config
    d = np.asarray(depth.depth)
    if d.shape != (obs.height, obs.width):
        raise InputError(f"depth image of shape {d.shape} for an observation of {obs.height}x{obs.width} px")
    centres, radii = (None, None) if robot_spheres is None else robot_spheres
    points, flags = kp.unproject(d, obs.K, obs.world_from_cam, min_depth=config.min_depth,
                                 max_depth=config.max_depth, sphere_centres=centres, sphere_radii=radii,
                                 margin=config.robot_margin, device=config.device)
    flags = flags.ravel()
    keep = np.flatnonzero(flags == kp.FLAG_VALID)
    if keep.size == 0:
        raise EmptyPointCloudError(
            f"no point left of {flags.size} pixels: {np.count_nonzero(flags == kp.FLAG_DEPTH)} without depth in "
            f"{config.min_depth}-{config.max_depth} m, {np.count_nonzero(flags == kp.FLAG_ROBOT)} on the robot")
    return PointCloud(points.reshape(-1, 3)[keep], obs.rgb[0].reshape(-1, 3)[keep], keep.astype(np.int64),
                      (obs.height, obs.width))
