"""Every setting of the particle planner in one frozen dataclass: weights, tolerances, buffers, budgets.

Starting points are cuTAMP's published settings (Shen et al., RSS 2025; cutamp/config.py and
cutamp/scripts/utils.py): Adam learning rates 2.226e-2 for configurations and 7e-3 for poses, position
tolerance 5 mm, rotation tolerance 0.05 (sine of half the angle), collision tolerance 1e-3, stop once 10 % of
the particles satisfy every cost; TiPToP plans with 256 particles, 500 steps and a 60 s budget.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import InputError
from tiptop_warp.kernels.particles import TERM_COUNT, TERM_NAMES
from tiptop_warp.planning.motion.options import check_int, check_number


@dataclasses.dataclass(frozen=True)
class TampConfig:
    """Settings of `plan_tamp`.

    Attributes:
        particles: particles per skeleton; steps: Adam steps per skeleton at most; check_every: steps between
            satisfaction checks (a host copy); satisfied_fraction: a skeleton stops once this share of its
            particles satisfies every term; stall_steps: with none satisfied, a skeleton also stops when its best
            particle's worst violation shrank by less than 5 % over this many steps.
        lr_q [rad], lr_place [m or rad]: Adam learning rates of configurations and placements; lr_decay: their
            factor per step (Adam's steps are about lr long whatever the gradient: the decay lets them settle
            within the 5 mm tolerance). ik_seeds: IK restarts per target when initializing configurations.
        robot_buffer [m]: clearance the robot keeps from the world and the movable objects at every chosen
            configuration; object_buffer [m]: clearance of a released object from everything but its support;
            release_gap [m]: height of a released object's lowest point above its support face.
        weights: per term (kernels.particles.TERM_NAMES), the loss weight; tolerances: per term, the largest
            value that counts as satisfied: for position [m] and rotation (sine of half the angle), the largest
            error at any one configuration of the skeleton; for the others the term itself (collision terms
            are sums of penetration [m], support a sum of footprint excess [m], resting a height error [m]).
        limit_margin [rad]: configurations stay this far inside the joint limits.
        time_budget [s]: for the whole solve; max_skeletons: skeletons tried at most; ranked_skeletons: how
            many of the first skeletons are initialized up front and tried in the order of their best initial
            loss (the rest follow in search order, each initialized when reached); refine_candidates:
            satisfying particles refined into motions per skeleton before the next skeleton.
        approach [m]: straight approach / retreat along the gripper axis; lift [m]: straight lift / lowering
            along world z; speed_scale, dt [s]: trajectory timing (TiPToP emits dt = 0.02 s).
    """

    particles: int = 256
    steps: int = 500
    check_every: int = 25
    stall_steps: int = 150
    satisfied_fraction: float = 0.1
    lr_q: float = 2.226e-2
    lr_place: float = 7e-3
    lr_decay: float = 0.995
    ik_seeds: int = 16
    robot_buffer: float = 0.005
    object_buffer: float = 0.0
    release_gap: float = 0.005
    weights: tuple = (1e3, 3e2, 1e3, 1e3, 1e3, 1e3, 1e3, 1e3, 1e3, 1e3)
    tolerances: tuple = (5e-3, 0.05, 1e-6, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 2e-3, 1e-3)
    limit_margin: float = 0.01
    time_budget: float = 60.0
    max_skeletons: int = 32
    ranked_skeletons: int = 6
    refine_candidates: int = 8
    approach: float = 0.08
    lift: float = 0.10
    speed_scale: float = 0.5
    dt: float = 0.02

    def __post_init__(self):
        for name in ("particles", "steps", "check_every", "stall_steps", "max_skeletons", "ranked_skeletons",
                     "refine_candidates", "ik_seeds"):
            check_int(f"TampConfig.{name}", getattr(self, name), least=1, most=1_000_000)
        for name in ("lr_q", "lr_place", "lr_decay", "robot_buffer", "object_buffer", "release_gap", "limit_margin",
                     "approach", "lift"):
            check_number(f"TampConfig.{name}", getattr(self, name), least=0.0)
        check_number("TampConfig.satisfied_fraction", self.satisfied_fraction, positive=True, most=1.0)
        for name in ("time_budget", "speed_scale", "dt"):
            check_number(f"TampConfig.{name}", getattr(self, name), positive=True)
        for name in ("weights", "tolerances"):
            values = np.asarray(getattr(self, name), dtype=float)
            if values.shape != (TERM_COUNT,) or not np.isfinite(values).all() or (values < 0).any():
                raise InputError(f"TampConfig.{name} must be {TERM_COUNT} finite numbers >= 0 (one per term: "
                                 f"{', '.join(TERM_NAMES)})")

    def tolerance_array(self) -> np.ndarray:
        """Tolerances as float [TERM_COUNT, 1], to compare with terms [TERM_COUNT, N]."""
        return np.asarray(self.tolerances, dtype=float)[:, None]
