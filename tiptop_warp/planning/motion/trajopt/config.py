"""Settings (`TrajOptConfig`) and answer (`TrajOptResult`) of the trajectory optimizer."""

from __future__ import annotations

import dataclasses

import numpy as np
import warp as wp

from tiptop_warp.errors import InputError


@dataclasses.dataclass(frozen=True)
class TrajOptConfig:
    """Settings of `TrajectoryOptimizer`. Defaults are sized for the CPU; `for_device("cuda")` is larger.

    Attributes:
        seeds: trajectories optimized in parallel (K); seed 0 starts on the straight joint-space line.
        waypoints: waypoints per trajectory (T), endpoints included.
        iterations: Adam iterations (M) per round, at most.
        check_every: the dense check runs after every block of this many iterations, and a round stops as soon
            as a seed is certified (one device-to-host copy per block).
        substeps: linear sub-steps per interval in the optimized collision cost (S).
        check_substeps: sub-steps per interval of the final dense collision check.
        dense_check: which seeds a block's dense check covers: "all" (on the device, one copy back) or
            "candidates" (only those free at their cost samples, certified on the host; the CPU default, where
            the check of every seed costs about as much as ten iterations).
        learning_rate: Adam step size [rad]; final_lr_ratio: the rate decays geometrically to this fraction.
        beta1, beta2, adam_eps: Adam moments' decay rates and denominator epsilon.
        eta: activation distance of the world collision cost [m]: clearances below it cost something.
        self_eta: activation distance of the self-collision cost [m].
        collision_weight, self_collision_weight: weights of the time-integrated penetration costs [1/m].
        self_collision_every_substep: self-collision cost on every sub-step instead of every waypoint.
        velocity_weight, acceleration_weight, jerk_weight: weights of the smoothness energies.
        limit_weight [1/rad^2], limit_margin [rad]: soft joint-limit hinge.
        seed_noise: how far via points of seeds 1.. reach towards random configurations (0..1).
        via_home: seed 1 passes through the robot's home configuration.
        retries: optimization rounds that follow a round in which no seed is certified, each from new seeds
            chosen for their clearance among random-via and endpoint-retract paths (`seeding.retry_seed_paths`).
        retry_candidates: random via configurations among the candidates of a retry round.
        guide: "rrtc" or "off": with "rrtc", where no seed is certified after `guide_after` retry rounds, the
            registry entry (`planner.plan_trajopt`) runs RRT-Connect between retract chains of the endpoints
            and optimizes one more round from seeds around its shortcut path
            (`TrajectoryOptimizer.optimize_guided`); results say so (stats "guided"). With "off", up to
            `retries` retry rounds run instead.
        guide_after: retry rounds before the guided round (at most `retries`).
        straight_line_first: return the straight line without optimizing when its dense check is free.
        sampling: when the sampling update (kernels/sampling.py, STOMP-like noisy rollouts) runs before a
            round's Adam iterations: "off", "retry" (retry rounds only) or "always".
        sampling_iterations: sampling updates per round; sampling_rollouts: rollouts per seed (R, the first
            noise-free); sampling_noise: noise scale [rad]; sampling_modes: sine modes of the noise;
            sampling_sharpness: h of the exponential weighting (best over worst rollout weight is e^h).
        gradient: "analytic" (kernels/trajopt_grad.py, default) or "tape" (wp.Tape through the forward cost
            kernels: the slower reference).
        use_graph: capture the iteration in a CUDA graph (ignored on the CPU).
        graph_chunk: at most this many iterations per captured graph (the largest divisor of a block).
        link_broadphase: the world gradient and the dense check by the kernels that test each link's bounding
            sphere first (one thread per configuration and link); False: by the per-sphere kernels (one thread
            per configuration and sphere, every primitive). The answers are the same; on the CPU the broadphase's
            Adam iterations took 11x less time (19 published problems, benchmarks/motion_stages.py --options
            '{"link_broadphase": false}').
    """

    seeds: int = 4  # CPU: 4 seeds, 2 sub-steps and blocks of 10 took 0.40x the time of 8, 4 and 20 (same success)
    waypoints: int = 12
    iterations: int = 40
    check_every: int = 10
    substeps: int = 2
    check_substeps: int = 16
    dense_check: str = "candidates"
    learning_rate: float = 0.05
    final_lr_ratio: float = 0.1
    beta1: float = 0.9
    beta2: float = 0.99
    adam_eps: float = 1e-3
    eta: float = 0.03
    self_eta: float = 0.01
    collision_weight: float = 300.0
    self_collision_weight: float = 300.0
    self_collision_every_substep: bool = False
    velocity_weight: float = 1.0
    acceleration_weight: float = 1e-3
    jerk_weight: float = 0.0
    limit_weight: float = 10.0
    limit_margin: float = 0.02
    seed_noise: float = 0.6
    via_home: bool = True
    retries: int = 6  # 3 left one of the 185 shipped problems unsolved on the CPU (table_under_pick/0021)
    retry_candidates: int = 128
    guide: str = "rrtc"
    guide_after: int = 0  # on 105 published problems (CPU) 0 solved 99 (p95 3.2 s), 2 solved 97 (p95 3.3 s)
    straight_line_first: bool = True
    sampling: str = "off"  # on the 12 slowest shipped problems (CPU) "retry" solved no more and took 1.8x longer
    sampling_iterations: int = 8
    sampling_rollouts: int = 16
    sampling_noise: float = 0.3
    sampling_modes: int = 3
    sampling_sharpness: float = 10.0
    gradient: str = "analytic"
    use_graph: bool = True
    graph_chunk: int = 10
    link_broadphase: bool = True

    @classmethod
    def for_device(cls, device: str, **overrides) -> TrajOptConfig:
        """Defaults for a device: the CPU defaults, or more seeds / waypoints / iterations on CUDA."""
        if wp.get_device(device).is_cuda:
            overrides = {"seeds": 32, "waypoints": 24, "iterations": 60, "check_every": 10, "graph_chunk": 10,
                         "substeps": 4, "check_substeps": 8, "dense_check": "all", **overrides}
        return cls(**overrides)

    def validate(self) -> None:
        """Raises InputError naming the first setting out of range."""
        ints = {"seeds": 1, "waypoints": 3, "iterations": 0, "substeps": 1, "check_substeps": 1, "graph_chunk": 1,
                "check_every": 1, "sampling_iterations": 0, "sampling_rollouts": 2, "sampling_modes": 1,
                "retries": 0, "retry_candidates": 1, "guide_after": 0}
        for name, least in ints.items():
            value = getattr(self, name)
            if not isinstance(value, (int, np.integer)) or value < least:
                raise InputError(f"TrajOptConfig.{name} must be an integer >= {least}, got {value!r}")
        positive = ("learning_rate", "final_lr_ratio", "adam_eps", "sampling_sharpness")
        nonneg = ("eta", "self_eta", "collision_weight", "self_collision_weight", "velocity_weight",
                  "acceleration_weight", "jerk_weight", "limit_weight", "limit_margin", "seed_noise",
                  "sampling_noise")
        for name in positive + nonneg:
            value = getattr(self, name)
            if not np.isfinite(value) or value < 0 or (name in positive and value == 0):
                raise InputError(f"TrajOptConfig.{name} must be {'> 0' if name in positive else '>= 0'}, "
                                 f"got {value!r}")
        if self.sampling not in ("off", "retry", "always"):
            raise InputError(f"TrajOptConfig.sampling must be 'off', 'retry' or 'always', got {self.sampling!r}")
        if self.dense_check not in ("all", "candidates"):
            raise InputError(f"TrajOptConfig.dense_check must be 'all' or 'candidates', got {self.dense_check!r}")
        if self.guide not in ("rrtc", "off"):
            raise InputError(f"TrajOptConfig.guide must be 'rrtc' or 'off', got {self.guide!r}")
        if self.gradient not in ("analytic", "tape"):
            raise InputError(f"TrajOptConfig.gradient must be 'analytic' or 'tape', got {self.gradient!r}")
        for name in ("beta1", "beta2"):
            if not 0.0 <= getattr(self, name) < 1.0:
                raise InputError(f"TrajOptConfig.{name} must be in [0, 1), got {getattr(self, name)!r}")


@dataclasses.dataclass(frozen=True)
class TrajOptResult:
    """Answer of one query.

    Attributes:
        path: waypoints of the chosen seed [rad], shape [T, dof]; path[0] = q_start, path[-1] = q_goal.
        success: the chosen path is collision-free at its dense check (clearance >= margin) and within limits.
        min_clearance: its certified clearance [m]: a lower bound of the world / self clearance over the whole
            continuous path (the dense check's sample clearances less the motion bound between samples).
        cost: its final cost; iterations: Adam iterations run, over all rounds (0 when the straight line was
            returned).
        wall_time: seconds spent in `optimize`; best_seed: index of the chosen seed.
        seed_costs: final cost of every seed, shape [K]; seed_clearance: dense-check clearance [m], shape [K]
        (both NaN for seeds not optimized when the straight line was returned).
    """

    path: np.ndarray
    success: bool
    min_clearance: float
    cost: float
    iterations: int
    wall_time: float
    best_seed: int
    seed_costs: np.ndarray
    seed_clearance: np.ndarray
