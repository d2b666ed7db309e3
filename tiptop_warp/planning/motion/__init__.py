"""Motion planning: batched collision checking, sampling planners (RRT-Connect, RRT*, lazy PRM), batched
trajectory optimization ("trajopt"), a planner registry, shortcutting, Ruckig timing, validation of the timed
samples, and straight TCP segments.

    from tiptop_warp.planning.motion import MotionOptions, plan_motion
    result = plan_motion(robot, world, q_start, q_goal, planner="rrtc", time_budget=5.0)
    result = plan_motion(robot, world, q_start, q_goal, MotionOptions(planner="auto", margin=0.01))
    result.trajectory  # TrajectoryStep, validated at 1 cm / 0.01 rad
"""

from tiptop_warp.planning.motion.api import Attempt, MotionResult, Repair, plan_motion, tcp_length
from tiptop_warp.planning.motion.cartesian import approach_retreat
from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.motion.options import MotionOptions, OptionRule, register_option_rules
from tiptop_warp.planning.motion.problem import MotionProblem, PlannerOutput, path_length
from tiptop_warp.planning.motion.registry import AUTO_ORDER, PlannerSpec, get_planner, planner_names, register_planner

__all__ = [
    "AUTO_ORDER", "Attempt", "CollisionChecker", "MotionOptions", "MotionProblem", "MotionResult", "OptionRule",
    "PlannerOutput", "PlannerSpec", "Repair", "approach_retreat", "get_planner", "path_length", "plan_motion",
    "planner_names", "register_option_rules", "register_planner", "tcp_length",
]
