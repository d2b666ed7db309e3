"""Motion planning: batched collision checking, sampling planners (RRT-Connect, RRT*, lazy PRM), shortcutting,
a planner registry (trajectory optimization plugs in as "trajopt"), Ruckig timing and straight TCP segments.

    from tiptop_warp.planning.motion import plan_motion
    result = plan_motion(robot, world, q_start, q_goal, planner="rrtc", time_budget=5.0)
    result.trajectory  # TrajectoryStep, validated at 1 cm / 0.01 rad
"""

from tiptop_warp.planning.motion.api import Attempt, MotionResult, Repair, plan_motion, tcp_length
from tiptop_warp.planning.motion.cartesian import approach_retreat
from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.motion.problem import MotionProblem, PlannerOutput, path_length
from tiptop_warp.planning.motion.registry import AUTO_ORDER, PlannerSpec, get_planner, planner_names, register_planner

__all__ = [
    "AUTO_ORDER", "Attempt", "CollisionChecker", "MotionProblem", "MotionResult", "PlannerOutput", "PlannerSpec",
    "Repair", "approach_retreat", "get_planner", "path_length", "plan_motion", "planner_names", "register_planner",
    "tcp_length",
]
