"""Robot planning models: `load_robot(name)` -> Robot (FK, spheres, IK on Warp kernels)."""

from tiptop_warp.robot.config import JointLimits, RobotConfig, known_robots, load_config
from tiptop_warp.robot.model import IKResult, Robot, load_robot

__all__ = ["IKResult", "JointLimits", "Robot", "RobotConfig", "known_robots", "load_config", "load_robot"]
