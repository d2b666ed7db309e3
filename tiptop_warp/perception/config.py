"""Every perception setting in one place: one frozen config per stage (defined beside the stage), composed."""

from __future__ import annotations

import dataclasses

from tiptop_warp.perception.cloud import CloudConfig
from tiptop_warp.perception.depth import StereoConfig
from tiptop_warp.perception.grasps import GraspConfig
from tiptop_warp.perception.segment import SegmentConfig
from tiptop_warp.perception.shapes import ShapeConfig
from tiptop_warp.perception.table import TableConfig


@dataclasses.dataclass(frozen=True)
class PerceptionConfig:
    """Stage settings (see each stage's config), the robot whose own pixels are masked out, and support_margin
    [m]: how much narrower a perceived container is made a side in the planner's model
    (scene_model.spec_from_fit), about the outline growth of stereo's block matching at 0.6-0.9 m."""

    stereo: StereoConfig = StereoConfig()
    cloud: CloudConfig = CloudConfig()
    table: TableConfig = TableConfig()
    segment: SegmentConfig = SegmentConfig()
    shape: ShapeConfig = ShapeConfig()
    grasps: GraspConfig = GraspConfig()
    robot: str = "franka_panda"
    support_margin: float = 0.008
