"""Task and motion planning with particles (cuTAMP, Shen et al., RSS 2025), on Warp kernels.

problem (YAML problem files -> TampProblem) -> skeleton (plan skeletons over Pick / Place, breadth first)
-> particles (per skeleton, a batch of continuous parameters optimized by Adam on kernels/particles.py costs)
-> refine (the best satisfying particles into collision-free, Ruckig-timed motions) -> Plan.
"""

from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.planner import TampPlanningError, TampResult, plan_tamp
from tiptop_warp.planning.tamp.problem import ProblemFileError, TampProblem, load_problem
from tiptop_warp.planning.tamp.verify import verify_plan

__all__ = ["ProblemFileError", "TampConfig", "TampPlanningError", "TampProblem", "TampResult", "load_problem",
           "plan_tamp", "verify_plan"]
