"""Buffers, launches and CUDA graphs of the trajectory optimizer (everything but the query logic).

`TrajOptPipeline` allocates every device buffer once for a robot, a sphere model and a config, holds the world
(in padded fixed-capacity buffers on CUDA, so that captured graphs survive `set_world`) and offers the
graph-capturable launch groups that `TrajectoryOptimizer` strings together: seed, forward cost, one Adam
iteration, dense certified check, and clearances of arbitrary configurations. Every launch is a function beside
its kernel (kernels/rollout.py, trajopt_grad.py, sampling.py, ...); the robot's spheres, link bounds and pairs
are the collision model's (`robot.collision`), with a held object's spheres appended to the TCP link.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import warp as wp

from tiptop_warp.errors import InputError
from tiptop_warp.kernels import collision as col
from tiptop_warp.kernels import kinematics as kin
from tiptop_warp.kernels import optim, rollout, sampling, trajopt_grad
from tiptop_warp.planning.motion.trajopt.buffers import Arena, alias, padded_world
from tiptop_warp.planning.motion.trajopt.config import TrajOptConfig
from tiptop_warp.planning.motion.trajopt.spheres import SphereModel, lipschitz_bounds, self_collision_groups
from tiptop_warp.planning.world import PlanningWorld

SELF_CHECK_EXACT_BELOW = 0.05
"""[m] the dense self- and world-collision checks are exact wherever a clearance is below this (a lower bound
above): link pairs, and links and primitives, whose bounds are farther apart contribute the bounds' distance."""


class TrajOptPipeline:
    """Device buffers, world and launch groups of one robot and config (`TrajectoryOptimizer` adds queries).

    Args:
        robot: the planning model (`tiptop_warp.robot.load_robot`); its device runs the kernels.
        config: settings; None for `TrajOptConfig.for_device(robot.device)`.
        world: obstacles on the robot's device; None for free space (self-collision only).
        dense_check: allocate the dense-check batch (`_check`, `_clearances`); the sampling update's rollout
            pipeline only costs trajectories and goes without (K * R seeds of link poses and sphere centres).
    """

    def __init__(self, robot, config: TrajOptConfig | None = None, *, world: col.CollisionWorld | None = None,
                 dense_check: bool = True):
        self.robot = robot
        self.dense_check = dense_check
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

    def _set_spheres(self, spheres: SphereModel) -> None:
        """Use these robot spheres: in place when the shapes match (captured graphs stay valid), else
        re-allocate every buffer."""
        groups = self_collision_groups(spheres, len(self.robot.link_names), self.robot.collision)
        tables = (spheres.link, spheres.local.astype(np.float32), spheres.radius.astype(np.float32), *groups)
        current = getattr(self, "spheres", None)
        if current is not None and current.count == spheres.count and current.held == spheres.held and all(
                a.shape == t.shape[:1] for a, t in zip(self._sphere_tables(), tables)):
            first = 3 if spheres.held == 0 else 0  # never write into the collision model's own arrays
            for a, t in list(zip(self._sphere_tables(), tables))[first:]:
                a.assign(t)
            self.spheres = spheres
            if self._sampler_pipeline is not None:
                self._sampler_pipeline._set_spheres(spheres)
            return
        self.spheres = spheres
        self._sampler_pipeline = None  # re-created with the new sphere model on first use
        d = self.device
        if spheres.held == 0:  # the robot's collision model as it is: its own device arrays
            self.arrays = self.robot.arrays
        else:  # link tables shared with the robot (gripper opening included), spheres with the held ones
            self.arrays = dataclasses.replace(
                self.robot.arrays, sphere_link=wp.array(tables[0], dtype=int, device=d),
                sphere_local=wp.array(tables[1], dtype=wp.vec3, device=d),
                sphere_radius=wp.array(tables[2], dtype=float, device=d))
        self.group_links, self.group_start, self.group_pairs, self.bound_centre, self.bound_radius = (
            wp.array(a, dtype=t, device=d) for a, t in zip(groups, (wp.vec2i, int, wp.vec2i, wp.vec3, float)))
        self.tree = kin.link_tree(self.arrays)  # kernel structs over these arrays
        self.link_spheres = self._link_spheres(spheres)
        self.self_groups = rollout.self_groups(self.arrays.sphere_radius, self.bound_centre, self.bound_radius,
                                               self.group_links, self.group_start, self.group_pairs)
        self._allocate()
        self._graphs.clear()

    def _link_spheres(self, spheres: SphereModel) -> col.RobotSpheres | None:
        """The spheres as runs per link with the link bounds (the world gradient's broadphase): the collision
        model's own struct without a held object; None when the held spheres do not make one run per link, or
        when config.link_broadphase is off."""
        if not self.config.link_broadphase:
            return None
        if spheres.held == 0:
            return self.robot.collision.spheres
        n_links = len(self.robot.link_names)
        count = np.bincount(spheres.link, minlength=n_links)
        start = np.zeros(n_links, np.int64)
        for l in np.flatnonzero(count):
            idx = np.flatnonzero(spheres.link == l)
            if idx[-1] - idx[0] + 1 != len(idx):
                return None
            start[l] = idx[0]
        out = col.RobotSpheres()
        out.local, out.radius = self.arrays.sphere_local, self.arrays.sphere_radius
        out.link_start = wp.array(start.astype(np.int32), dtype=int, device=self.device)
        out.link_count = wp.array(count.astype(np.int32), dtype=int, device=self.device)
        out.bound_local, out.bound_radius = self.bound_centre, self.bound_radius
        return out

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
        self._values = Arena(d, specs)
        self._grads = Arena(d, specs)
        self.x, self.q, self.link_pose, self.centres, self.world_cost, self.seed_cost, self.total = self._values.arrays
        for a, g in zip(self._values.arrays, self._grads.arrays):
            a.grad = g
        self._costs = Arena.view(self._values, 5, 7)  # seed_cost and total, adjacent
        # Dense check batch (empty when this pipeline only costs trajectories).
        Nc = K * self.Pc if self.dense_check else 0
        self.qc = zeros((Nc, dof))
        self.link_pose_c = zeros((Nc, L), dtype=wp.transform)
        self.centres_c = zeros((Nc, Sph), dtype=wp.vec3)
        self.check_world_cost, self.check_world_min = zeros(Nc), zeros(Nc)
        self.check_world_sphere_min = zeros((Nc, Sph))
        self.check_self_min = zeros(Nc)
        self._seed_minima = zeros(2 * K)  # certified and at-sample clearance per seed: one fill
        self.seed_clearance, self.seed_sample_clearance = self._seed_minima[:K], self._seed_minima[K:]
        self._answer = zeros(n + 3 * K)
        self.link_pose_nograd = alias(self.link_pose)  # the broadphase reads poses without differentiating
        # Tape-free gradient (kernels/trajopt_grad.py): per-sphere and per-configuration gradients, scratch.
        self.sphere_grad = zeros((N, Sph), dtype=wp.vec3)
        self.link_force, self.link_moment = zeros((N, L), dtype=wp.vec3), zeros((N, L), dtype=wp.vec3)
        self.q_grad = zeros((N, dof))
        # Sampling update (kernels/sampling.py): [seed, step] of the query's noise, noise scale per joint.
        self.sample_counter = zeros(2, dtype=int)
        self.sample_seed, self.sample_step = self.sample_counter[:1], self.sample_counter[1:]
        self.sample_sigma = wp.array(np.full(dof, c.sampling_noise, np.float32), dtype=float, device=d)
        self._sampler_pipeline = None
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
        sampler = getattr(self, "_sampler_pipeline", None)
        if sampler is not None:
            sampler.set_world(world)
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
        rollout.seed_trajectories(self.q_start, self.q_goal, self.via_offset, self.via_u, self.lower, self.upper,
                                  waypoints=self.config.waypoints, x=self.x, x_lower=self.x_lower,
                                  x_upper=self.x_upper, adam_m=self.adam_m, adam_v=self.adam_v,
                                  adam_step=self.adam_step)

    def _forward(self) -> None:
        """Cost of every seed into seed_cost [K] and their sum into total [1] (recorded when a tape is on)."""
        c = self.config
        K, T = c.seeds, c.waypoints
        self._costs.zero_()
        rollout.interpolate(self.x, T, c.substeps, self.q)
        kin.fk_links(self.arrays, self.q, self.link_pose)
        kin.sphere_centres(self.arrays, self.link_pose, self.centres)
        col.world_collision(self.centres, self.arrays.sphere_radius, self.world, eta=c.eta, cost=self.world_cost,
                            min_clearance=self.world_min, sphere_clearance=self.world_sphere_min)
        ds = 1.0 / ((T - 1) * c.substeps)  # normalized time of one sub-step
        rollout.config_cost(self.world_cost, per_seed=self.P, weight=c.collision_weight * ds,
                            seed_cost=self.seed_cost, total=self.total)
        if self.group_links.shape[0] > 0 and c.self_collision_weight > 0:
            rollout.self_collision_groups_cost(
                self.centres, self.link_pose_nograd, self.self_groups, seeds=K, per_seed=self.P,
                stride=self.self_stride, eta=c.self_eta, weight=c.self_collision_weight * ds * self.self_stride,
                seed_cost=self.seed_cost, total=self.total)
        rollout.smoothness_limits(self.x, self.lower, self.upper, seeds=K, waypoints=T, w_vel=c.velocity_weight,
                                  w_acc=c.acceleration_weight, w_jerk=c.jerk_weight, w_limit=c.limit_weight,
                                  limit_margin=c.limit_margin, seed_cost=self.seed_cost, total=self.total)

    def _iterate(self) -> None:
        """Gradient of the cost (analytic kernels, or wp.Tape through `_forward` when config.gradient is
        "tape"), then a projected Adam step (pins the endpoints, clamps to the limits)."""
        c = self.config
        if c.gradient == "tape":
            self._tape_gradient()
        else:
            self._analytic_gradient()
        decay = c.final_lr_ratio ** (1.0 / max(1, c.iterations - 1))
        optim.adam_step(self.x, self.x.grad, self.adam_m, self.adam_v, self.adam_step, lr=c.learning_rate,
                        beta1=c.beta1, beta2=c.beta2, eps=c.adam_eps, decay=decay,
                        lower=self.x_lower, upper=self.x_upper)

    def _tape_gradient(self) -> None:
        """x.grad = d total / d x by wp.Tape through `_forward` (the reference for `_analytic_gradient`)."""
        self._grads.buffer.zero_()
        tape = wp.Tape()
        with tape:
            self._forward()
        tape.backward(loss=self.total)

    def _analytic_gradient(self) -> None:
        """x.grad = d total / d x by the five kernels of kernels/trajopt_grad.py (no tape, no memsets)."""
        c, a = self.config, self.arrays
        K, T, S = c.seeds, c.waypoints, c.substeps
        ds = 1.0 / ((T - 1) * S)
        trajopt_grad.interpolate_fk(self.x, self.tree, waypoints=T, substeps=S, q=self.q, link_pose=self.link_pose)
        if self.link_spheres is not None:  # link-level broadphase
            trajopt_grad.world_link_grad(self.link_pose, self.link_spheres, self.world.primitives(), eta=c.eta,
                                         weight=c.collision_weight * ds, centres=self.centres,
                                         sphere_grad=self.sphere_grad)
        else:
            trajopt_grad.world_sphere_grad(self.link_pose, a.sphere_link, a.sphere_local, a.sphere_radius,
                                           self.world.primitives(), eta=c.eta, weight=c.collision_weight * ds,
                                           centres=self.centres, sphere_grad=self.sphere_grad)
        if self.group_links.shape[0] > 0 and c.self_collision_weight > 0:
            trajopt_grad.self_sphere_grad(self.centres, self.link_pose, self.self_groups, seeds=K, per_seed=self.P,
                                          stride=self.self_stride, eta=c.self_eta,
                                          weight=c.self_collision_weight * ds * self.self_stride,
                                          sphere_grad=self.sphere_grad)
        trajopt_grad.joint_grad(self.link_pose, self.centres, self.sphere_grad, self.tree, runs=self.link_spheres,
                                sphere_link=a.sphere_link, force=self.link_force, moment=self.link_moment,
                                q_grad=self.q_grad)
        trajopt_grad.waypoint_grad(self.x, self.q_grad, self.lower, self.upper, seeds=K, waypoints=T, substeps=S,
                                   w_vel=c.velocity_weight, w_acc=c.acceleration_weight, w_jerk=c.jerk_weight,
                                   w_limit=c.limit_weight, limit_margin=c.limit_margin, x_grad=self.x.grad)

    def _sampler(self) -> TrajOptPipeline:
        """The pipeline that costs the rollouts: same robot spheres and world, K * R seeds (made on first use)."""
        if self._sampler_pipeline is None:
            c = self.config
            config = dataclasses.replace(c, seeds=c.seeds * c.sampling_rollouts, sampling="off")
            sub = TrajOptPipeline(self.robot, config, world=self.world, dense_check=False)
            sub._set_spheres(self.spheres)  # an attached object included
            self._sampler_pipeline = sub
        return self._sampler_pipeline

    def _sample(self) -> None:
        """One sampling update of every seed: R noisy rollouts, their costs, the weighted mean (graph-capturable)."""
        c, sub = self.config, self._sampler()
        R = c.sampling_rollouts
        sampling.noisy_rollouts(self.x, self.x_lower, self.x_upper, self.sample_sigma, self.sample_seed,
                                self.sample_step, waypoints=c.waypoints, rollouts=R, modes=c.sampling_modes, xs=sub.x)
        sub._forward()
        sampling.weighted_update(sub.x, sub.seed_cost, waypoints=c.waypoints, rollouts=R,
                                 sharpness=c.sampling_sharpness, x=self.x, dof=self.robot.dof)
        sampling.advance_step(self.sample_step)

    def _check(self, seeds: int) -> None:
        """Dense world + self clearance of the first `seeds` seeds, certified between the samples, into
        seed_clearance [K], and the smallest clearance at the samples into seed_sample_clearance [K] (eta = 0)."""
        n = seeds * self.Pc
        rollout.interpolate(self.x, self.config.waypoints, self.config.check_substeps, self.qc[:n])
        self._clearances(n)
        self._seed_minima.fill_(col.CLEARANCE_INIT)
        rollout.certified_seed_min(self.check_world_min[:n], self.check_self_min[:n], self.qc[:n], self.lipschitz,
                                   per_seed=self.Pc, seed_min=self.seed_clearance,
                                   sample_min=self.seed_sample_clearance)

    def _clearances(self, n: int) -> None:
        """World and self clearance [m] of the configurations qc[:n] into check_world_min / check_self_min."""
        qc, lp, cc = self.qc[:n], self.link_pose_c[:n], self.centres_c[:n]
        kin.fk_links(self.arrays, qc, lp)
        kin.sphere_centres(self.arrays, lp, cc)
        if self.link_spheres is not None:  # link-level broadphase, exact below SELF_CHECK_EXACT_BELOW
            col.world_clearance_links(lp, self.link_spheres, self.world, exact_below=SELF_CHECK_EXACT_BELOW,
                                      min_clearance=self.check_world_min[:n])
        else:
            col.world_collision(cc, self.arrays.sphere_radius, self.world, eta=0.0, cost=self.check_world_cost[:n],
                                min_clearance=self.check_world_min[:n],
                                sphere_clearance=self.check_world_sphere_min[:n])
        self_min = self.check_self_min[:n]
        self_min.fill_(col.CLEARANCE_INIT)
        if self.group_links.shape[0] > 0:
            rollout.self_clearance_groups(cc, lp, self.self_groups, exact_below=SELF_CHECK_EXACT_BELOW,
                                          min_clearance=self_min)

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

