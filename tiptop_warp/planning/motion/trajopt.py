"""Batched trajectory optimization (the cuRobo / CHOMP / TrajOpt role) on Warp kernels.

One query (q_start, q_goal, world) optimizes K seed trajectories of T waypoints at once with Adam on a flat
[K, T, dof] buffer whose endpoints are pinned. The cost of a seed is the time integral of

* swept-sphere collision: every interval is split into `substeps` linear sub-steps and all
  K * ((T - 1) * substeps + 1) configurations go through one batch of FK -> sphere centres -> penetration
  cost against the world (kernels/collision.py, CHOMP form with activation distance `eta`) and, on every
  waypoint (or every sub-step), against the robot's own sphere pairs (link-level broadphase);
* smoothness: finite-difference velocity, acceleration and jerk energies over normalized time [0, 1];
* joint limits: a squared hinge `limit_margin` inside the limits (the Adam step also clamps to them);

differentiated by wp.Tape. Seeds: seed 0 is the straight joint-space line, seed 1 bends through the robot's
home configuration, the others through random via configurations blended in with a smooth bump.

Success is certified, not sampled: every seed is checked at `check_substeps` configurations per interval
(eta = 0, world and self), and each segment between two samples is bounded with a Lipschitz constant of
how far any sphere can move (`lipschitz_bounds`). When no seed is certified, the cheapest seeds whose
samples are all free get their too-coarse segments subdivided (a few batched passes). The answer is the
cheapest certified seed. With `straight_line_first` the straight line is checked first and returned as is
when it is certified.

On CUDA each iteration (forward, tape backward, Adam) is captured into a CUDA graph and replayed; the world
is copied into padded fixed-capacity buffers so that graphs survive `set_world` (re-captured only when a
primitive type outgrows its buffer, or when the robot's sphere count changes with `set_attached`). Nothing
crosses between host and device inside the loop. On the CPU the same launches run directly.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import warp as wp

from kernels import collision as col
from kernels import kinematics as kin
from kernels import optim
from kernels import rollout
from tiptop_warp.errors import InputError
from tiptop_warp.planning.world import PlanningWorld

WORLD_MIN_CAPACITY = 4
"""On CUDA, each primitive type of the world is held in a buffer of at least this many (padded) entries."""
FAR = 1.0e4
"""[m] where padding primitives sit (with zero size), so that they never cost anything."""

REFINE_ROUNDS = 3
"""Subdivision passes of the dense check of a seed whose samples are free but too sparse to certify."""
REFINE_MAX_PIECES = 32
"""Most pieces one segment is split into per pass."""
REFINE_SEEDS = 3
"""Seeds (cheapest first) that get the refinement when no seed is certified at the first check."""

SELF_CHECK_EXACT_BELOW = 0.05
"""[m] the dense self-collision check is exact wherever a clearance is below this (a lower bound above)."""


@dataclasses.dataclass(frozen=True)
class TrajOptConfig:
    """Settings of `TrajectoryOptimizer`. Defaults are sized for the CPU; `for_device("cuda")` is larger.

    Attributes:
        seeds: trajectories optimized in parallel (K); seed 0 starts on the straight joint-space line.
        waypoints: waypoints per trajectory (T), endpoints included.
        iterations: Adam iterations (M).
        substeps: linear sub-steps per interval in the optimized collision cost (S).
        check_substeps: sub-steps per interval of the final dense collision check.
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
        straight_line_first: return the straight line without optimizing when its dense check is free.
        use_graph: capture the iteration in a CUDA graph (ignored on the CPU).
        graph_chunk: at most this many iterations per captured graph (the largest divisor of iterations).
    """

    seeds: int = 8
    waypoints: int = 12
    iterations: int = 40
    substeps: int = 4
    check_substeps: int = 16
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
    straight_line_first: bool = True
    use_graph: bool = True
    graph_chunk: int = 10

    @classmethod
    def for_device(cls, device: str, **overrides) -> "TrajOptConfig":
        """Defaults for a device: the CPU defaults, or more seeds / waypoints / iterations on CUDA."""
        if wp.get_device(device).is_cuda:
            overrides = {"seeds": 32, "waypoints": 24, "iterations": 60, "check_substeps": 8, **overrides}
        return cls(**overrides)

    def validate(self) -> None:
        """Raises InputError naming the first setting out of range."""
        ints = {"seeds": 1, "waypoints": 3, "iterations": 0, "substeps": 1, "check_substeps": 1, "graph_chunk": 1}
        for name, least in ints.items():
            value = getattr(self, name)
            if not isinstance(value, (int, np.integer)) or value < least:
                raise InputError(f"TrajOptConfig.{name} must be an integer >= {least}, got {value!r}")
        positive = ("learning_rate", "final_lr_ratio", "adam_eps")
        nonneg = ("eta", "self_eta", "collision_weight", "self_collision_weight", "velocity_weight",
                  "acceleration_weight", "jerk_weight", "limit_weight", "limit_margin", "seed_noise")
        for name in positive + nonneg:
            value = getattr(self, name)
            if not np.isfinite(value) or value < 0 or (name in positive and value == 0):
                raise InputError(f"TrajOptConfig.{name} must be {'> 0' if name in positive else '>= 0'}, "
                                 f"got {value!r}")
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
        cost: its final cost; iterations: Adam iterations run (0 when the straight line was returned).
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


class TrajectoryOptimizer:
    """Allocates every buffer once for a robot and a config; `set_world`, then `optimize` per query.

    Args:
        robot: the planning model (`tiptop_warp.robot.load_robot`); its device runs the kernels.
        config: settings; None for `TrajOptConfig.for_device(robot.device)`.
        world: obstacles on the robot's device; None for free space (self-collision only).
    """

    def __init__(self, robot, config: TrajOptConfig | None = None, *, world: col.CollisionWorld | None = None):
        self.robot = robot
        self.config = config if config is not None else TrajOptConfig.for_device(robot.device)
        if not isinstance(self.config, TrajOptConfig):
            raise InputError(f"config must be a TrajOptConfig, got {type(self.config).__name__}")
        self.config.validate()
        self.device = wp.get_device(robot.device)
        self.use_graph = bool(self.config.use_graph and self.device.is_cuda)
        self._graphs: dict[str, object] = {}
        self._set_spheres(SphereModel.of_robot(robot))
        self.world: col.CollisionWorld | None = None
        self.set_world(world if world is not None else col.CollisionWorld.from_numpy(device=robot.device))

    def _set_spheres(self, spheres: "SphereModel") -> None:
        """Use these robot spheres: in place when the shapes match (captured graphs stay valid), else
        re-allocate every buffer."""
        groups = self_collision_groups(spheres, len(self.robot.link_names))
        tables = (spheres.link, spheres.local.astype(np.float32), spheres.radius.astype(np.float32), *groups)
        current = getattr(self, "spheres", None)
        if current is not None and current.count == spheres.count and all(
                a.shape == t.shape[:1] for a, t in zip(self._sphere_tables(), tables)):
            for a, t in zip(self._sphere_tables(), tables):
                a.assign(t)
            self.spheres = spheres
            return
        self.spheres = spheres
        d = self.device
        self.arrays = dataclasses.replace(
            self.robot.arrays,  # link tables shared with the robot (gripper opening included)
            sphere_link=wp.array(tables[0], dtype=int, device=d),
            sphere_local=wp.array(tables[1], dtype=wp.vec3, device=d),
            sphere_radius=wp.array(tables[2], dtype=float, device=d))
        self.group_links, self.group_start, self.group_pairs, self.bound_centre, self.bound_radius = (
            wp.array(a, dtype=t, device=d) for a, t in zip(groups, (wp.vec2i, int, wp.vec2i, wp.vec3, float)))
        self._allocate()
        self._graphs.clear()

    def _sphere_tables(self) -> tuple[wp.array, ...]:
        a = self.arrays
        return (a.sphere_link, a.sphere_local, a.sphere_radius, self.group_links, self.group_start,
                self.group_pairs, self.bound_centre, self.bound_radius)

    def set_attached(self, centres=None, radii=None) -> None:
        """Carry an object rigidly attached to the TCP (a held object) as extra robot spheres, or drop it.

        Args:
            centres: sphere centres in the TCP frame [m], shape [A, 3]; None detaches.
            radii: sphere radii [m], shape [A], > 0.

        The attached spheres collide with the world and with every link that does not move rigidly with the
        TCP. Buffers are re-allocated (and CUDA graphs re-captured) when the sphere count changes.
        """
        base = SphereModel.of_robot(self.robot)
        if centres is None:
            if self.spheres.count != base.count:
                self._set_spheres(base)
            return
        c = np.asarray(centres, dtype=np.float64).reshape(-1, 3) if np.size(centres) else np.zeros((0, 3))
        r = np.asarray(radii, dtype=np.float64).reshape(-1)
        if c.shape[0] == 0 or r.shape != (c.shape[0],) or not (np.isfinite(c).all() and np.isfinite(r).all()) \
                or (r <= 0).any():
            raise InputError(f"attached spheres need centres [A, 3] and positive radii [A] with A >= 1, got "
                             f"shapes {np.shape(centres)} and {np.shape(radii)}")
        self._set_spheres(base.with_attached(self.robot, c, r))

    # ---------------------------------------------------------------- setup
    def _allocate(self) -> None:
        c, r, d = self.config, self.robot, self.device
        K, T, dof, L, Sph = c.seeds, c.waypoints, r.dof, len(r.link_names), self.spheres.count
        self.P = (T - 1) * c.substeps + 1
        self.Pc = (T - 1) * c.check_substeps + 1
        self.self_stride = 1 if c.self_collision_every_substep else c.substeps
        n = K * T * dof
        zeros = lambda shape, dtype=float, grad=False: wp.zeros(shape, dtype=dtype, device=d, requires_grad=grad)
        # Per-query inputs, one host-to-device copy: q_start, q_goal, via offsets [K, dof], via times [K].
        self.query = zeros(2 * dof + K * dof + K)
        self.q_start, self.q_goal = self.query[:dof], self.query[dof:2 * dof]
        self.via_offset = self.query[2 * dof:2 * dof + K * dof].reshape((K, dof))
        self.via_u = self.query[2 * dof + K * dof:]
        self.lower = wp.array(r.joint_limits.lower.astype(np.float32), dtype=float, device=d)
        self.upper = wp.array(r.joint_limits.upper.astype(np.float32), dtype=float, device=d)
        # Optimization state and the swept collision batch of the cost. Arrays that are differentiated get
        # their gradients carved from one allocation (one memset zeroes them all each iteration), and
        # seed_cost [K] / total [1] share one buffer (one memset).
        N = K * self.P
        self.x_lower, self.x_upper, self.adam_m, self.adam_v = zeros(n), zeros(n), zeros(n), zeros(n)
        self.adam_step = zeros(1, dtype=int)
        self.world_min, self.world_sphere_min = zeros(N), zeros((N, Sph))
        specs = [(float, (n,)), (float, (N, dof)), (wp.transform, (N, L)), (wp.vec3, (N, Sph)), (float, (N,)),
                 (float, (K,)), (float, (1,))]
        self._values = _Arena(d, specs)
        self._grads = _Arena(d, specs)
        self.x, self.q, self.link_pose, self.centres, self.world_cost, self.seed_cost, self.total = self._values.arrays
        for a, g in zip(self._values.arrays, self._grads.arrays):
            a.grad = g
        self._costs = _Arena.view(self._values, 5, 7)  # seed_cost and total, adjacent
        # Dense check batch.
        Nc = K * self.Pc
        self.qc = zeros((Nc, dof))
        self.link_pose_c = zeros((Nc, L), dtype=wp.transform)
        self.centres_c = zeros((Nc, Sph), dtype=wp.vec3)
        self.check_world_cost, self.check_world_min = zeros(Nc), zeros(Nc)
        self.check_world_sphere_min = zeros((Nc, Sph))
        self.check_self_min = zeros(Nc)
        self.seed_clearance = zeros(K)
        self._answer = zeros(n + 2 * K)
        self.link_pose_nograd = _alias(self.link_pose)  # the broadphase reads poses without differentiating
        self._lipschitz_host = lipschitz_bounds(r, self.spheres)
        self.lipschitz = wp.array(self._lipschitz_host.astype(np.float32), dtype=float, device=d)

    def set_world(self, world) -> None:
        """Use `world` for the next queries: a kernels.collision.CollisionWorld on the robot's device, or a
        tiptop_warp.planning.world.PlanningWorld (its obstacles, and its attached object via `set_attached`)."""
        if isinstance(world, PlanningWorld):
            attached = world.attached
            self.set_attached(None if attached is None else attached.centres,
                              None if attached is None else attached.radii)
            world = world.collision_world(str(self.device))
        if not isinstance(world, col.CollisionWorld):
            raise InputError(f"world must be a kernels.collision.CollisionWorld, got {type(world).__name__} "
                             "(PlanningWorld.collision_world(device) builds one)")
        if wp.get_device(world.device) != self.device:
            raise InputError(f"world is on {world.device} but the optimizer runs on {self.device}")
        if not self.use_graph:
            self.world = world
            return
        # CUDA graphs hold the world's arrays and lengths: copy the primitives into buffers owned here, padded
        # up to power-of-two capacities, and re-capture only when a buffer has to grow.
        self.world, grown = padded_world(world, self.world)
        if grown:
            self._graphs.clear()  # captured launches hold the old buffers

    # ---------------------------------------------------------------- launches (graph-capturable)
    def _seed(self) -> None:
        c = self.config
        wp.launch(rollout.seed_trajectories_kernel, dim=(c.seeds, c.waypoints, self.robot.dof), device=self.device,
                  inputs=[self.q_start, self.q_goal, self.via_offset, self.via_u, self.lower, self.upper, c.waypoints],
                  outputs=[self.x, self.x_lower, self.x_upper, self.adam_m, self.adam_v, self.adam_step])

    def _forward(self) -> None:
        """Cost of every seed into seed_cost [K] and their sum into total [1] (recorded when a tape is on)."""
        c, r, d = self.config, self.robot, self.device
        K, T = c.seeds, c.waypoints
        self._costs.zero_()
        rollout.interpolate(self.x, T, c.substeps, self.q)
        kin.fk_links(self.arrays, self.q, self.link_pose)
        kin.sphere_centres(self.arrays, self.link_pose, self.centres)
        col.world_collision(self.centres, self.arrays.sphere_radius, self.world, eta=c.eta, cost=self.world_cost,
                            min_clearance=self.world_min, sphere_clearance=self.world_sphere_min)
        ds = 1.0 / ((T - 1) * c.substeps)  # normalized time of one sub-step
        wp.launch(rollout.config_cost_kernel, dim=K * self.P, device=d,
                  inputs=[self.world_cost, self.P, c.collision_weight * ds], outputs=[self.seed_cost, self.total])
        if self.group_links.shape[0] > 0 and c.self_collision_weight > 0:
            per_seed = (self.P - 1) // self.self_stride + 1
            wp.launch(rollout.self_collision_groups_cost_kernel, dim=(K * per_seed, self.group_links.shape[0]),
                      inputs=[self.centres, self.link_pose_nograd, self.arrays.sphere_radius, self.bound_centre,
                              self.bound_radius, self.group_links, self.group_start, self.group_pairs, self.P,
                              self.self_stride, c.self_eta, c.self_collision_weight * ds * self.self_stride],
                      outputs=[self.seed_cost, self.total], device=d)
        wp.launch(rollout.smoothness_limits_kernel, dim=(K, T, r.dof), device=d,
                  inputs=[self.x, self.lower, self.upper, T, c.velocity_weight, c.acceleration_weight,
                          c.jerk_weight, c.limit_weight, c.limit_margin],
                  outputs=[self.seed_cost, self.total])

    def _iterate(self) -> None:
        """Forward, tape backward, projected Adam step (pins the endpoints, clamps to the limits)."""
        c = self.config
        self._grads.buffer.zero_()
        tape = wp.Tape()
        with tape:
            self._forward()
        tape.backward(loss=self.total)
        decay = c.final_lr_ratio ** (1.0 / max(1, c.iterations - 1))
        optim.adam_step(self.x, self.x.grad, self.adam_m, self.adam_v, self.adam_step, lr=c.learning_rate,
                        beta1=c.beta1, beta2=c.beta2, eps=c.adam_eps, decay=decay,
                        lower=self.x_lower, upper=self.x_upper)

    def _check(self, seeds: int) -> None:
        """Dense world + self clearance of the first `seeds` seeds, certified between the samples, into
        seed_clearance [K] (eta = 0)."""
        n = seeds * self.Pc
        rollout.interpolate(self.x, self.config.waypoints, self.config.check_substeps, self.qc[:n])
        self._clearances(n)
        self.seed_clearance.fill_(col.CLEARANCE_INIT)
        wp.launch(rollout.certified_seed_min_kernel, dim=n, device=self.device,
                  inputs=[self.check_world_min[:n], self.check_self_min[:n], self.qc[:n], self.lipschitz, self.Pc],
                  outputs=[self.seed_clearance])

    def _clearances(self, n: int) -> None:
        """World and self clearance [m] of the configurations qc[:n] into check_world_min / check_self_min."""
        qc, lp, cc = self.qc[:n], self.link_pose_c[:n], self.centres_c[:n]
        kin.fk_links(self.arrays, qc, lp)
        kin.sphere_centres(self.arrays, lp, cc)
        col.world_collision(cc, self.arrays.sphere_radius, self.world, eta=0.0, cost=self.check_world_cost[:n],
                            min_clearance=self.check_world_min[:n],
                            sphere_clearance=self.check_world_sphere_min[:n])
        self_min = self.check_self_min[:n]
        self_min.fill_(col.CLEARANCE_INIT)
        if self.group_links.shape[0] > 0:
            wp.launch(rollout.self_clearance_groups_kernel, dim=(n, self.group_links.shape[0]), device=self.device,
                      inputs=[cc, lp, self.arrays.sphere_radius, self.bound_centre, self.bound_radius, self.group_links,
                              self.group_start, self.group_pairs, SELF_CHECK_EXACT_BELOW], outputs=[self_min])

    def _clearances_of(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World and self clearance [m] of arbitrary configurations q [M, dof] (batches of the check buffers)."""
        cap = self.qc.shape[0]
        world, own = np.empty(len(q)), np.empty(len(q))
        for a in range(0, len(q), cap):
            b = min(len(q), a + cap)
            self.qc[:b - a].assign(q[a:b].astype(np.float32))
            self._clearances(b - a)
            world[a:b], own[a:b] = self.check_world_min.numpy()[:b - a], self.check_self_min.numpy()[:b - a]
        return world, own

    def _refine(self, q: np.ndarray, world: np.ndarray, own: np.ndarray, margin: float) -> float:
        """Certified clearance [m] of one seed's dense samples q [P, dof] (with their world / self clearances),
        subdividing the segments whose motion bound is too coarse to certify them, up to REFINE_ROUNDS times."""
        L = self._lipschitz_host
        for round_ in range(REFINE_ROUNDS + 1):
            d = np.abs(np.diff(q, axis=0)) @ L
            bound = np.minimum(0.5 * (world[:-1] + world[1:] - d), 0.5 * (own[:-1] + own[1:] - 2.0 * d))
            raw = min(world.min(), own.min())
            bad = bound < margin
            if raw < margin or not bad.any() or round_ == REFINE_ROUNDS:
                return float(min(raw, bound.min()))
            slack = np.minimum(np.minimum(world[:-1], world[1:]), 0.5 * np.minimum(own[:-1], own[1:])) - margin
            pieces = np.clip(np.ceil(d / np.maximum(slack, 1e-4)), 2, REFINE_MAX_PIECES).astype(int)
            pieces[~bad] = 1
            t = [np.arange(1, m) / m for m in pieces]
            new = np.concatenate([q[i] + ti[:, None] * (q[i + 1] - q[i]) for i, ti in enumerate(t)])
            new_world, new_own = self._clearances_of(new)
            # merge: sample i, then the new samples of segment i
            order = np.concatenate([[i] + [len(q) + j for j in range(o, o + len(ti))]
                                    for i, (ti, o) in enumerate(zip(t, np.cumsum([0] + [len(ti) for ti in t])))]
                                   + [[len(q) - 1]])
            q, world, own = (np.concatenate(pair)[order] for pair in ((q, new), (world, new_world), (own, new_own)))
        return float("nan")  # not reached

    def _run(self, name: str, fn) -> None:
        """fn() directly, or on CUDA through a graph captured on first use (per world)."""
        if not self.use_graph:
            fn()
            return
        graph = self._graphs.get(name)
        if graph is None:
            with wp.ScopedCapture(device=self.device) as capture:
                fn()
            graph = self._graphs[name] = capture.graph
        wp.capture_launch(graph)

    # ---------------------------------------------------------------- queries
    def _endpoint(self, q, name: str) -> np.ndarray:
        q = np.asarray(q)
        if q.shape != (self.robot.dof,):
            raise InputError(f"{name} must have shape ({self.robot.dof},), got {q.shape}")
        self.robot.check_configurations(q)  # InputError on NaN, JointLimitError outside the limits
        return q.astype(np.float64)

    def _via_points(self, q_start: np.ndarray, q_goal: np.ndarray, seed: int) -> tuple[np.ndarray, np.ndarray]:
        """Via offsets [K, dof] and via times [K] of the seeds (seed 0: none, the straight line)."""
        c, lim = self.config, self.robot.joint_limits
        K, dof = c.seeds, self.robot.dof
        rng = np.random.default_rng(seed)
        offsets, u = np.zeros((K, dof)), np.full(K, 0.5)
        for k in range(1, K):
            u[k] = rng.uniform(0.3, 0.7)
            line = (1.0 - u[k]) * q_start + u[k] * q_goal
            if k == 1 and c.via_home:
                via = self.robot.config.q_home
            else:
                alpha = c.seed_noise * k / (K - 1)
                via = line + alpha * (rng.uniform(lim.lower, lim.upper) - line)
            offsets[k] = np.clip(via, lim.lower, lim.upper) - line
        return offsets, u

    def optimize(self, q_start, q_goal, *, seed: int = 0, margin: float = 0.0) -> TrajOptResult:
        """Plan a trajectory from q_start to q_goal (each [dof] rad, inside the limits) in the current world.

        Args:
            q_start, q_goal: endpoint configurations, shape [dof].
            seed: random seed of the via-point seeds (same seed, same answer on the CPU).
            margin: clearance [m] the dense check requires for success (keep it below `config.eta`).

        Raises:
            InputError: wrong shape, NaN / infinite values. JointLimitError: an endpoint outside the limits.
        """
        t0 = time.perf_counter()
        c, K, T, dof = self.config, self.config.seeds, self.config.waypoints, self.robot.dof
        qs, qg = self._endpoint(q_start, "q_start"), self._endpoint(q_goal, "q_goal")
        if not np.isfinite(margin):
            raise InputError(f"margin must be finite, got {margin}")
        offsets, u = self._via_points(qs, qg, seed)
        self.query.assign(np.concatenate([qs, qg, offsets.ravel(), u]).astype(np.float32))

        line = qs + np.linspace(0.0, 1.0, T)[:, None] * (qg - qs)
        line[-1] = qg
        if c.straight_line_first:
            def seed_and_check():
                self._seed()
                self._check(1)
            self._run("seed_check", seed_and_check)
            clearance = float(self.seed_clearance.numpy()[0])
            if clearance < margin:  # free samples may only be too sparse to certify
                P = self.Pc
                world = self.check_world_min.numpy()[:P].astype(np.float64)
                own = self.check_self_min.numpy()[:P].astype(np.float64)
                if min(world.min(), own.min()) >= margin:
                    clearance = self._refine(self.qc.numpy()[:P].astype(np.float64), world, own, margin)
            if clearance >= margin:
                nan = np.full(K, np.nan)
                return TrajOptResult(line, True, clearance, float("nan"), 0, time.perf_counter() - t0, 0,
                                     nan, nan.copy())
        else:
            self._run("seed", self._seed)

        if c.iterations > 0:
            chunk = max(k for k in range(1, min(c.graph_chunk, c.iterations) + 1) if c.iterations % k == 0)
            chunk = chunk if self.use_graph else 1

            def iterate_chunk():
                for _ in range(chunk):
                    self._iterate()
            for _ in range(c.iterations // chunk):
                self._run(f"iterate{chunk}", iterate_chunk)

        n = K * T * dof

        def evaluate():
            self._forward()
            self._check(K)
            # one device-to-host copy for the answer: waypoints, costs, certified clearances
            wp.copy(self._answer, self.x, dest_offset=0, count=n)
            wp.copy(self._answer, self.seed_cost, dest_offset=n, count=K)
            wp.copy(self._answer, self.seed_clearance, dest_offset=n + K, count=K)
        self._run("evaluate", evaluate)
        answer = self._answer.numpy().astype(np.float64)
        x, costs, clearance = answer[:n].reshape(K, T, dof), answer[n:n + K], answer[n + K:]
        ok = np.isfinite(costs) & np.isfinite(x).all(axis=(1, 2))
        ok &= np.array([self.robot.within_limits(xk).all() for xk in x])
        if not (ok & (clearance >= margin)).any():
            # Free samples may still be too sparse to certify (e.g. next to a tight goal): refine the cheapest.
            P = self.Pc
            qc = self.qc.numpy()[:K * P].astype(np.float64).reshape(K, P, dof)
            world = self.check_world_min.numpy()[:K * P].astype(np.float64).reshape(K, P)
            own = self.check_self_min.numpy()[:K * P].astype(np.float64).reshape(K, P)
            free = ok & (np.minimum(world, own).min(axis=1) >= margin)
            for k in np.flatnonzero(free)[np.argsort(costs[free])][:REFINE_SEEDS]:
                clearance[k] = self._refine(qc[k], world[k], own[k], margin)
                if clearance[k] >= margin:
                    break
        ok &= clearance >= margin
        if ok.any():
            best = int(np.flatnonzero(ok)[np.argmin(costs[ok])])
        else:  # nothing free: report the least penetrating seed
            best = int(np.nanargmax(np.where(np.isfinite(clearance), clearance, -np.inf)))
        path = x[best].copy()
        path[0], path[-1] = qs, qg
        return TrajOptResult(path, bool(ok[best]), float(clearance[best]), float(costs[best]), c.iterations,
                             time.perf_counter() - t0, best, costs, clearance)


@dataclasses.dataclass(frozen=True)
class SphereModel:
    """The spheres the optimizer moves with the robot: the robot's own, plus any attached to the TCP.

    Attributes:
        link [S] (link index), local [S, 3] (link frame) [m], radius [S] [m]; pairs [Q, 2]: sphere index
        pairs checked for self-collision.
    """

    link: np.ndarray
    local: np.ndarray
    radius: np.ndarray
    pairs: np.ndarray

    @property
    def count(self) -> int:
        return len(self.radius)

    @classmethod
    def of_robot(cls, robot) -> "SphereModel":
        return cls(np.asarray(robot.sphere_link_index, np.int32), np.asarray(robot.sphere_local, np.float64),
                   np.asarray(robot.sphere_radius, np.float64),
                   np.asarray(robot.self_collision_pairs, np.int32).reshape(-1, 2))

    def with_attached(self, robot, centres: np.ndarray, radii: np.ndarray) -> "SphereModel":
        """Adds spheres on the TCP link, paired with the spheres of every link that does not move rigidly
        with the TCP (the hand, fingers and last link hold the object)."""
        actuated = np.array([name in robot.joint_names for name in robot.tree.joint_names])

        def anchor(l):  # nearest actuated ancestor joint's link
            while l >= 0 and not actuated[l]:
                l = int(robot.tree.parent[l])
            return l

        tcp_anchor = anchor(robot.tcp_index)
        others = np.flatnonzero([anchor(int(l)) != tcp_anchor for l in self.link])
        new = np.arange(self.count, self.count + len(radii))
        extra = np.stack(np.meshgrid(others, new, indexing="ij"), -1).reshape(-1, 2)
        return SphereModel(np.concatenate([self.link, np.full(len(radii), robot.tcp_index, np.int32)]),
                           np.concatenate([self.local, centres]), np.concatenate([self.radius, radii]),
                           np.concatenate([self.pairs, extra]).astype(np.int32))


def lipschitz_bounds(robot, spheres: SphereModel) -> np.ndarray:
    """Per-joint bound L_j [m/rad] on the speed of every sphere centre: along a straight joint-space segment
    dq, no centre moves more than sum_j L_j |dq_j|.

    L_j is the largest distance from joint j's origin to a centre below it, bounded for every configuration
    by the triangle inequality: the centre's offset in its link plus the fixed joint offsets (and the longest
    travel of non-actuated prismatic joints, e.g. the fingers) up to joint j.
    """
    tree = robot.tree
    actuated = {name: col for col, name in enumerate(robot.joint_names)}
    column = [actuated.get(name, -1) for name in tree.joint_names]
    offset = np.array([np.linalg.norm(T[:3, 3]) for T in tree.parent_from_joint], np.float64)
    prismatic = (np.asarray(tree.joint_type) == 2) & (np.asarray(column) < 0)
    offset = offset + prismatic * float(robot.config.gripper_max_opening)
    L = np.zeros(robot.dof)
    for link, local in zip(spheres.link, spheres.local):
        dist, k = float(np.linalg.norm(local)), int(link)
        while k >= 0:
            if column[k] >= 0:
                L[column[k]] = max(L[column[k]], dist)
            dist += offset[k]
            k = int(tree.parent[k])
    return L * (1.0 + 1e-3) + 1e-6


def self_collision_groups(spheres: SphereModel, link_count: int) -> tuple[np.ndarray, ...]:
    """Self-collision sphere pairs grouped by link pair, and a bounding sphere of every link.

    Returns:
        group_links [G, 2] (link indices), group_start [G + 1], pairs [Q, 2] (sphere indices sorted by group),
        bound_centre [L, 3] (link frame) [m], bound_radius [L] [m] (zero for links without spheres).
    """
    link, pairs = spheres.link, spheres.pairs
    keys = link[pairs[:, 0]].astype(np.int64) * 1024 + link[pairs[:, 1]]
    order = np.argsort(keys, kind="stable")
    pairs, keys = pairs[order], keys[order]
    uniq, start = np.unique(keys, return_index=True)
    group_links = np.stack([uniq // 1024, uniq % 1024], axis=1).astype(np.int32)
    group_start = np.append(start, len(pairs)).astype(np.int32)
    centre, radius = np.zeros((link_count, 3)), np.zeros(link_count)
    for li in np.unique(link):
        c, r = spheres.local[link == li], spheres.radius[link == li]
        centre[li] = 0.5 * (c.min(0) + c.max(0))
        radius[li] = (np.linalg.norm(c - centre[li], axis=1) + r).max() * (1.0 + 1e-4) + 1e-5  # float32 slack
    return (group_links.reshape(-1, 2), group_start, pairs.astype(np.int32), centre.astype(np.float32),
            radius.astype(np.float32))


def padded_world(world: col.CollisionWorld, buffers: col.CollisionWorld | None = None):
    """`world` copied into fixed-capacity buffers (those of `buffers` where large enough, else new ones of
    the next power of two >= WORLD_MIN_CAPACITY), padded with primitives that never touch anything.

    Returns:
        (the padded CollisionWorld, whether any buffer was newly allocated).
    """
    padded, grown = {}, buffers is None
    for f in dataclasses.fields(world):
        src = getattr(world, f.name)
        if not isinstance(src, wp.array):
            continue
        n = src.shape[0]
        dst = None if buffers is None else getattr(buffers, f.name, None)
        if dst is None or dst.shape[0] < n or dst.dtype != src.dtype:
            cap = max(WORLD_MIN_CAPACITY, 1 << max(0, n - 1).bit_length())
            dst, grown = wp.empty(cap, dtype=src.dtype, device=src.device), True
        if n:  # device-to-device, asynchronous: set_world never waits for the device
            wp.copy(dst, src, count=n)
        if dst.shape[0] > n:
            neutral = _neutral(f.name, src.dtype)
            dst[n:].fill_(src.dtype(*neutral.tolist()) if len(neutral) > 1 else neutral[0].item())
        padded[f.name] = dst
    return dataclasses.replace(world, **padded), grown


def _neutral(name: str, dtype) -> np.ndarray:
    """Flat value of a padding entry of world field `name`: poses and points far away, sizes zero, planes
    facing up far below."""
    size = wp.types.type_size(dtype)
    scalar = wp.dtype_to_numpy(getattr(dtype, "_wp_scalar_type_", dtype))
    if dtype == wp.transform:
        return np.array([FAR, FAR, FAR, 0.0, 0.0, 0.0, 1.0], np.float32)
    if "normal" in name:
        return np.array([0.0, 0.0, 1.0], np.float32)
    if "offset" in name:
        return np.full(size, -FAR, scalar)
    if size == 3 and not any(word in name for word in ("half", "extent", "size")):
        return np.full(3, FAR, scalar)  # a point: centre, segment end
    return np.zeros(size, scalar)  # a size: half extents, radius, height


def _alias(a: wp.array) -> wp.array:
    """A view of `a` (same memory) without a gradient: kernels read it without being differentiated."""
    return wp.array(ptr=a.ptr, dtype=a.dtype, shape=a.shape, device=a.device, requires_grad=False)


class _Arena:
    """One zero-initialised device allocation carved into arrays of the given (dtype, shape) specs."""

    ALIGN = 256  # [bytes]

    def __init__(self, device, specs):
        offsets, nbytes = [], 0
        for dtype, shape in specs:
            offsets.append(nbytes)
            size = wp.types.type_size_in_bytes(dtype) * int(np.prod(shape))
            nbytes += -(-size // self.ALIGN) * self.ALIGN
        self.offsets, self.specs = offsets, specs
        self.buffer = wp.zeros(nbytes // 4, dtype=float, device=device)
        self.arrays = [wp.array(ptr=self.buffer.ptr + off, dtype=dtype, shape=shape, device=device)
                       for off, (dtype, shape) in zip(offsets, specs)]

    @staticmethod
    def view(arena: "_Arena", first: int, last: int) -> wp.array:
        """Floats spanning arrays first .. last - 1 (with their alignment padding)."""
        end = arena.offsets[last] if last < len(arena.offsets) else arena.buffer.shape[0] * 4
        return wp.array(ptr=arena.buffer.ptr + arena.offsets[first], dtype=float,
                        shape=((end - arena.offsets[first]) // 4,), device=arena.buffer.device)


_OPTIMIZERS: dict[tuple[int, TrajOptConfig], tuple[object, TrajectoryOptimizer]] = {}


def plan_trajopt(problem):
    """Planner-registry entry ("trajopt"): `plan(problem: MotionProblem) -> PlannerOutput`.

    One TrajectoryOptimizer (buffers, CUDA graphs) is kept per robot and config. `problem.options` may
    override TrajOptConfig fields; success requires the checker's margin, and eta is raised to at least
    margin + 2 cm so that the cost pushes past it.

    Raises:
        NoPathError: no seed is collision-free at its dense check. PlanningTimeoutError: no time left.
    """
    from tiptop_warp.errors import NoPathError
    from tiptop_warp.planning.motion.problem import PlannerOutput

    problem.check_deadline("trajopt")
    names = {f.name for f in dataclasses.fields(TrajOptConfig)}
    overrides = {k: v for k, v in problem.options.items() if k in names}
    margin = float(getattr(problem.checker, "margin", 0.0))
    config = TrajOptConfig.for_device(problem.robot.device, **overrides)
    if config.eta < margin + 0.02:
        config = dataclasses.replace(config, eta=margin + 0.02)
    key = (id(problem.robot), config)
    entry = _OPTIMIZERS.get(key)
    if entry is None or entry[0] is not problem.robot:
        entry = _OPTIMIZERS[key] = (problem.robot, TrajectoryOptimizer(problem.robot, config))
    opt = entry[1]
    attached = problem.world.attached
    opt.set_attached(None if attached is None else attached.centres, None if attached is None else attached.radii)
    world = getattr(problem.checker, "collision_world", None)  # already on the device
    opt.set_world(world if isinstance(world, col.CollisionWorld) else problem.world.collision_world(str(opt.device)))
    res = opt.optimize(problem.q_start, problem.q_goal, seed=problem.seed, margin=max(0.0, margin))
    if not res.success:
        raise NoPathError(f"trajopt: no seed is collision-free at its dense check (best clearance "
                          f"{1000 * res.min_clearance:.1f} mm, margin {1000 * margin:.1f} mm)")
    return PlannerOutput(res.path, smooth=False, blend=True,
                         stats={"iterations": int(res.iterations), "cost": float(res.cost),
                                "trajopt_time": float(res.wall_time), "best_seed": int(res.best_seed)})
