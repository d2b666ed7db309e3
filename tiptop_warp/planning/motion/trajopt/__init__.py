"""Batched trajectory optimization (the cuRobo / CHOMP / TrajOpt role) on Warp kernels.

One query (q_start, q_goal, world) optimizes K seed trajectories of T waypoints at once with Adam on a flat
[K, T, dof] buffer whose endpoints are pinned. The cost of a seed is the time integral of

* swept-sphere collision: every interval is split into `substeps` linear sub-steps and all
  K * ((T - 1) * substeps + 1) configurations go through one batch of FK -> sphere centres -> penetration
  cost against the world (kernels/collision.py, CHOMP form with activation distance `eta`) and, on every
  waypoint (or every sub-step), against the robot's own sphere pairs (link-level broadphase);
* smoothness: finite-difference velocity, acceleration and jerk energies over normalized time [0, 1];
* joint limits: a squared hinge `limit_margin` inside the limits (the Adam step also clamps to them);

differentiated in closed form by the kernels of kernels/trajopt_grad.py (analytic SDF gradients and a
spatial-force Jacobian transpose; `gradient="tape"` differentiates the same forward kernels with wp.Tape
instead, the slower reference). Rounds run Adam in blocks of `check_every` iterations and stop after the first
block that certifies a seed. With `sampling="retry"` retry rounds (with "always" every round) first apply a few
gradient-free sampling updates (kernels/sampling.py: smooth noisy rollouts of every seed and their
exponentially cost-weighted mean, STOMP style), which can move a seed across an obstacle (off by default:
on the shipped problems the retry seeds already suffice and sampling only added time).

Seeds (`seeding`): seed 0 is the straight joint-space line, seed 1 bends through the robot's home
configuration, the others through random via configurations blended in with a smooth bump.

Success is certified, not sampled: every seed is checked at `check_substeps` configurations per interval
(eta = 0, world and self), and each segment between two samples is bounded with a Lipschitz constant of
how far any sphere can move (`spheres.lipschitz_bounds`). When no seed is certified, the cheapest seeds whose
samples are all free get their too-coarse segments subdivided (`certify`). When still none is, up to
`retries` more rounds run from seeds bent through via configurations checked to be clear of the world. The
answer is the cheapest certified seed. With `straight_line_first` the straight line is checked first and
returned as is when it is certified.

Guide (`guide="rrtc"`, the default; declared in the planner's stats as `guided`): where no seed is certified
after `guide_after` retry rounds, the registry entry (`planner`) runs RRT-Connect between retracts of the
endpoints, shortcuts its path and optimizes one more round from seeds around it
(`TrajectoryOptimizer.optimize_guided`), certified like any other; the guide itself is kept where smoothing
loses it. cuRobo seeds its trajectory optimization from a geometric planner on hard problems the same way.

On CUDA each iteration (gradient kernels, Adam) is captured into a CUDA graph and replayed; the world
is copied into padded fixed-capacity buffers so that graphs survive `set_world` (re-captured only when a
primitive type outgrows its buffer, or when the robot's sphere count changes with `set_attached`). Inside a
round only the block checks cross between host and device; retry rounds replay the same graphs. On the CPU
the same launches run directly.

Modules: `config` (TrajOptConfig, TrajOptResult), `spheres` (sphere model, self-collision groups, Lipschitz
bound), `buffers` (padded world, arenas), `pipeline` (buffers, launches, graphs), `seeding` (via points),
`certify` (refined certification), `optimizer` (TrajectoryOptimizer), `planner` (registry adapter, guide, the
optimizers kept on their robot).
"""

from tiptop_warp.planning.motion.trajopt.buffers import FAR, WORLD_MIN_CAPACITY, padded_world
from tiptop_warp.planning.motion.trajopt.certify import REFINE_MAX_PIECES, REFINE_ROUNDS, REFINE_SEEDS
from tiptop_warp.planning.motion.trajopt.config import TrajOptConfig, TrajOptResult
from tiptop_warp.planning.motion.trajopt.optimizer import TrajectoryOptimizer
from tiptop_warp.planning.motion.trajopt.pipeline import SELF_CHECK_EXACT_BELOW, TrajOptPipeline
from tiptop_warp.planning.motion.trajopt.planner import PLANNER, plan_trajopt
from tiptop_warp.planning.motion.trajopt.spheres import SphereModel, lipschitz_bounds, self_collision_groups

__all__ = ["FAR", "PLANNER", "REFINE_MAX_PIECES", "REFINE_ROUNDS", "REFINE_SEEDS", "SELF_CHECK_EXACT_BELOW", "SphereModel",
           "TrajOptConfig", "TrajOptPipeline", "TrajOptResult", "TrajectoryOptimizer", "WORLD_MIN_CAPACITY",
           "lipschitz_bounds", "padded_world", "plan_trajopt", "self_collision_groups"]
