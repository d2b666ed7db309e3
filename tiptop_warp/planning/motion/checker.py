"""Batched collision checking of joint configurations and straight joint-space edges (kernels/validity.py).

Validation resolution. An edge qa -> qb is checked at n + 1 evenly spaced configurations with
    n = max(1, ceil(max_j |dq_j| / angular_resolution), ceil(sum_j L_j |dq_j| / resolution)),
so consecutive samples differ by at most `angular_resolution` [rad] in every joint and no point of the robot
moves more than `resolution` [m] between them. L_j [m/rad] is a Lipschitz bound of joint j: an upper bound,
over all configurations, of the distance from joint j's axis to the TCP, to any point of the spheres of the
links it moves, and to any point of the held object's spheres. It is the triangle-inequality sum of the
fixed link offsets from joint j down to that point (the sphere centre's offset plus its radius), so it holds
for every configuration; a point's speed is at most sum_j L_j |dq_j/dt|. For the Panda without a held object
L = [1.14, 1.14, 0.83, 0.74, 0.35, 0.35, 0.26] m/rad: a joint-1 move of 0.01 rad may move the TCP 1.1 cm, so
joint 1 and 2 motions are sampled about 1.14 times finer than 0.01 rad, and an edge moving all joints by the
same amount about 4.8 times finer. The bound is conservative: on random edges the TCP moved about a quarter
of `resolution` between samples.

Host-device traffic. Every query (`clearance`, `valid`, `edges_valid`, `check_paths`) is one upload, one
recorded launch of the fused kernel (several only past MAX_BATCH samples) and one download:
- an edge query writes one fixed-size record per edge (both ends, first sample, visiting stride, group and
  the group's preset failure) into one staging buffer that the kernel reads through strided views, so all
  its inputs travel in one copy, and the failure fields come back in one copy;
- a configuration query sends the configurations and gets their clearances back; a polyline query
  (`check_paths`) interpolates its validation samples on the host and is a configuration query.
On a GPU the staging buffers are pinned host memory (asynchronous copies, one stream synchronisation per
query); on the CPU device memory is host memory and is written and read in place. What depends on the robot
alone (per-link sphere tables and bounding spheres, self-collision link pairs, the Lipschitz walk) is the
robot's one collision model (`robot.collision`, tiptop_warp.robot.collision_model), read as kernel structs
(`robot_tables`); the device buffers are shared by every checker of a robot and grown by doubling: a checker
costs the world upload, the held object's struct and one recorded launch (kernels.validity.RecordedCheck), and
checkers of one robot must not be used from several threads at once.

Layout. This module holds CollisionChecker, its results (CheckCounts, PathCheck) and the edge helpers
(sampling, groups, strides, batches); the per-robot kernel structs are in checker_tables.py, the staging
buffers in checker_buffers.py, the recorded launch beside its kernel in kernels/validity.py, and host-side TCP
forward kinematics (`tcp_positions`) in host_kinematics.py. RobotTables, robot_tables and tcp_positions are
re-exported here.
"""

from __future__ import annotations

import copy
import dataclasses

import numpy as np

from tiptop_warp.errors import InputError
from tiptop_warp.kernels import validity as kv
from tiptop_warp.planning.motion.checker_buffers import Buffers, kernel_buffers, shared_buffers
from tiptop_warp.planning.motion.checker_tables import RobotTables, robot_tables  # noqa: F401  (RobotTables re-exported)
from tiptop_warp.planning.motion.host_kinematics import tcp_positions  # noqa: F401  (re-exported)
from tiptop_warp.planning.world import PlanningWorld

RESOLUTION = 0.01  # [m] largest motion of any robot point between two checked samples of an edge
ANGULAR_RESOLUTION = 0.01  # [rad] largest joint motion between two checked samples
MAX_BATCH = 1 << 17  # samples per kernel launch; longer edge lists are split into several launches


# ---------------------------------------------------------------------------- results
@dataclasses.dataclass
class CheckCounts:
    """Work of a checker and of its `with_margin` copies, which share it: kernel passes, configurations
    checked, host-device copies (uploads and downloads; on a GPU a download is a synchronisation)."""

    launches: int = 0
    checked: int = 0
    transfers: int = 0


@dataclasses.dataclass(frozen=True)
class PathCheck:
    """Polylines checked at the validation resolution in one kernel pass (`CollisionChecker.check_paths`).

    Attributes:
        valid: per polyline, inside the joint limits with clearance > margin at every sample, bool [P].
        clearance: per polyline, the minimum clearance [m] over its samples, shape [P]; exact when checked
            with `exact`, otherwise only its comparison with the margin is meaningful.
        samples: per polyline, the number of configurations checked, int [P].
    """

    valid: np.ndarray
    clearance: np.ndarray
    samples: np.ndarray


# ---------------------------------------------------------------------------- the checker
class CollisionChecker:
    """Collision checks of a robot (and the object it holds) against a PlanningWorld, batched on the device.

    Args:
        robot: the planning model (tiptop_warp.robot.Robot); its device runs the kernels.
        world: obstacles and the optional held object (spheres in the TCP frame).
        margin: a configuration is valid when its clearance is > margin [m].
        self_collision: also check the robot's self-collision sphere pairs.
        attached_vs_robot: also check the held object against the links that do not move rigidly with the
            TCP (the hand, fingers and last link are skipped: the object sits between the fingers).
        resolution, angular_resolution: edge validation resolution [m], [rad] (module docstring).

    Attributes:
        lipschitz: per-joint bound [m/rad] on how fast any checked point moves, shape [dof].
        rigid_with_tcp: indices of the links that move rigidly with the TCP (not checked against the held object).
        tables: the robot's kernel tables (checker_tables.RobotTables: collision model, link tree, spheres);
            held, self_link_pairs, primitives: this checker's other kernel structs (for planners that run their
            own kernels on the same collision model, as planning/motion/rrt_kernel.py).
        counts: CheckCounts of this checker and its `with_margin` copies (for tests and benchmarks); also as
            the properties launches, checked, transfers.
    """

    def __init__(self, robot, world: PlanningWorld, *, margin: float = 0.0, self_collision: bool = True,
                 attached_vs_robot: bool = True, resolution: float = RESOLUTION,
                 angular_resolution: float = ANGULAR_RESOLUTION):
        if not np.isfinite(margin):
            raise InputError(f"margin must be finite, got {margin}")
        if not (resolution > 0 and angular_resolution > 0):
            raise InputError(f"resolutions must be > 0, got {resolution} m and {angular_resolution} rad")
        self.robot, self.world, self.margin = robot, world, float(margin)
        self.resolution, self.angular_resolution = float(resolution), float(angular_resolution)
        self.device = robot.device
        self.tables = robot_tables(robot)
        self.rigid_with_tcp = set(self.tables.rigid_with_tcp)
        self.collision_world = world.collision_world(self.device)
        self._args = self._kernel_args(self_collision, attached_vs_robot)
        self.lipschitz = self._lipschitz_bounds()
        self.counts = CheckCounts()
        self._launch = self._launch_buffers = None
        self._buffers(1, 1)  # record the launch now (world setup), not in the first query

    # ------------------------------------------------------------------ construction
    def _kernel_args(self, self_collision: bool, attached_vs_robot: bool) -> dict:
        """The kernel's robot, held-object and world arguments, by name (structs of kernels/)."""
        t, att = self.tables, self.world.attached
        held = t.model.held_object(None if att is None else att.centres, None if att is None else att.radii,
                                   vs_robot=attached_vs_robot)
        return dict(tree=t.tree, spheres=t.spheres, self_link_pairs=t.self_pairs if self_collision else t.no_pairs,
                    held=held, world=self.collision_world.primitives(), mode=0, edge_first=0, edge_last=0,
                    threshold=0.0, cutoff=0.0)

    def _lipschitz_bounds(self) -> np.ndarray:
        """Per-joint bound [m/rad] on the speed of the TCP, robot sphere surfaces and held-object spheres: the
        collision model's walk (CollisionModel.lipschitz) at the current finger travel, the TCP link's reach
        grown to the held object's farthest sphere surface."""
        r, model = self.robot, self.tables.model
        reach = model.reach.copy()
        if self.world.attached is not None:
            att = self.world.attached
            reach[r.tcp_index] = max(reach[r.tcp_index], float((np.linalg.norm(att.centres, axis=1) + att.radii).max()))
        return model.lipschitz(r.joint_fixed_values(), reach=reach)

    @property
    def held(self):
        """The held object as the kernels take it (kernels.collision.HeldObject; empty arrays when none)."""
        return self._args["held"]

    @property
    def self_link_pairs(self):
        """The link pairs this checker tests for self-collision, wp.vec2i array [K] (empty when off)."""
        return self._args["self_link_pairs"]

    @property
    def primitives(self):
        """The world's obstacles as the kernels take them (kernels.collision.Primitives)."""
        return self._args["world"]

    @property
    def launches(self) -> int:
        """Kernel passes so far (shared with `with_margin` copies)."""
        return self.counts.launches

    @property
    def checked(self) -> int:
        """Configurations checked so far (shared with `with_margin` copies)."""
        return self.counts.checked

    @property
    def transfers(self) -> int:
        """Host-device copies so far (shared with `with_margin` copies)."""
        return self.counts.transfers

    def with_margin(self, margin: float) -> CollisionChecker:
        """A checker of the same robot and world requiring `margin` [m] (shares the device tables)."""
        if not np.isfinite(margin):
            raise InputError(f"margin must be finite, got {margin}")
        other = copy.copy(self)
        other.margin = float(margin)
        return other

    # ------------------------------------------------------------------ buffers and the recorded launch
    def _buffers(self, samples: int, edges: int) -> Buffers:
        """The shared buffers, large enough for `samples` configurations and `edges` edges, with this
        checker's launch recorded over them."""
        buf = shared_buffers(self.robot, samples, edges)
        if self._launch is None or self._launch_buffers is not buf:
            self._launch = kv.RecordedCheck(buf.device, dict(self._args, **kernel_buffers(buf)))
            self._launch_buffers = buf
        return buf

    def _run(self, m: int, mode: int, threshold: float, cutoff: float, first: int = 0, last: int = 0) -> None:
        self._launch(m, mode=mode, edge_first=first, edge_last=last, threshold=float(threshold),
                     cutoff=float(cutoff))
        self.counts.launches += 1
        self.counts.checked += m

    # ------------------------------------------------------------------ configurations
    def _configurations(self, q) -> np.ndarray:
        q = np.asarray(q, dtype=np.float64)
        if q.ndim == 1:
            q = q[None]
        if q.ndim != 2 or q.shape[1] != self.robot.dof or not np.isfinite(q).all():
            raise InputError(f"q must be finite with shape (N, {self.robot.dof}), got {q.shape}")
        return q

    def clearance(self, q) -> np.ndarray:
        """Exact minimum signed clearance [m] over world, self and held-object pairs, shape [N]; no limit check.

        Args:
            q: joint configurations [rad], shape [N, dof] or [dof].
        """
        return self._check(self._configurations(q), threshold=-float(kv.BIG), cutoff=float(kv.BIG))

    def valid(self, q) -> np.ndarray:
        """Whether each configuration is inside the joint limits and has clearance > margin, bool [N]."""
        q = self._configurations(q)
        ok = self.robot.within_limits(q)
        if ok.any():
            ok[ok] = self._check(q[ok], threshold=self.margin, cutoff=self.margin) > np.float32(self.margin)
        return ok

    def _check(self, q: np.ndarray, threshold: float, cutoff: float, running: bool = False) -> np.ndarray:
        """Clearances [m] of configurations [N, dof]: one upload, launch and download per MAX_BATCH. With
        `running`, only their minimum is exact (below `cutoff`): each one is pruned at the smallest clearance
        found before it (kernels/validity.py, mode 2)."""
        out = np.empty(len(q))
        if running:
            self._buffers(min(len(q), MAX_BATCH), 1).running.fill_(float(cutoff))
        for s in range(0, len(q), MAX_BATCH):
            chunk = q[s:s + MAX_BATCH]
            m = len(chunk)
            buf = self._buffers(m, 1)
            buf.host_q[:m] = chunk
            buf.put("q", m)
            self._run(m, 2 if running else 0, threshold, cutoff)
            out[s:s + m] = buf.get("clearance", m)
            self.counts.transfers += 2
        return out

    # ------------------------------------------------------------------ edges
    def edge_steps(self, qa, qb) -> np.ndarray:
        """Number of intervals n per edge (module docstring): the edge is checked at n + 1 configurations."""
        dq = np.abs(np.atleast_2d(qb) - np.atleast_2d(qa))
        n = np.maximum(dq.max(axis=1) / self.angular_resolution, dq @ self.lipschitz / self.resolution)
        return np.maximum(1, np.ceil(n - 1e-9)).astype(np.int64)

    def interpolate(self, qa, qb) -> list[np.ndarray]:
        """The configurations each edge is checked at (host reference of the kernel), list of [n + 1, dof]."""
        qa, qb = np.atleast_2d(qa), np.atleast_2d(qb)
        steps = self.edge_steps(qa, qb)
        points, _ = _edge_points(qa, qb, steps)
        return np.split(points, np.cumsum(steps + 1)[:-1])

    def dense_samples(self, path) -> np.ndarray:
        """The configurations a polyline [M, dof] is checked at: every edge's n + 1 samples, each shared
        waypoint once, in order along the path, shape [sum(n) + 1, dof]."""
        path = self._configurations(path)
        if len(path) == 1:
            return path
        steps = self.edge_steps(path[:-1], path[1:])
        points, last = _edge_points(path[:-1], path[1:], steps)
        return np.concatenate([points[~last], path[-1:]])

    def edges_valid(self, qa, qb, *, groups=None) -> np.ndarray:
        """Whether each straight joint-space edge qa[e] -> qb[e] is valid at the validation resolution.

        All interpolated configurations of all edges are checked in one kernel pass (several only past
        MAX_BATCH samples), with one upload of the edge records and one download of the group failures.
        The endpoints must be inside the joint limits (then so is every edge).

        Args:
            qa, qb: edge ends [rad], shape [E, dof].
            groups: optional int [E]; edges with the same group form a chain in increasing edge order, and every
                edge after the chain's first invalid edge is reported invalid too (and not checked further).

        Returns:
            bool [E].
        """
        qa, qb = self._configurations(qa), self._configurations(qb)
        if qa.shape != qb.shape:
            raise InputError(f"qa and qb must have the same shape, got {qa.shape} and {qb.shape}")
        n_e = len(qa)
        if n_e == 0:
            return np.zeros(0, bool)
        group_ids, n_groups = _group_ids(groups, n_e)
        samples = self.edge_steps(qa, qb) + 1
        offsets = np.concatenate([[0], np.cumsum(samples)])
        batches = _batches(offsets, MAX_BATCH)
        buf = self._buffers(max(int(offsets[e1] - offsets[e0]) for e0, e1 in batches), n_e)
        rec = buf.host_records
        rec["qa"][:n_e], rec["qb"][:n_e] = qa, qb
        rec["offset"][:n_e + 1] = offsets
        rec["stride"][:n_e] = _strides(samples)
        rec["group"][:n_e] = group_ids
        rec["fail"][:n_groups] = _preset_failures(self.robot, qa, qb, group_ids, n_groups)
        buf.put("records", n_e + 1)
        for e0, e1 in batches:
            self._run(int(offsets[e1] - offsets[e0]), 1, self.margin, self.margin, e0, e1)
        fail = buf.get("records", n_groups)["fail"]
        self.counts.transfers += 2
        return np.arange(n_e) < fail[group_ids]

    # ------------------------------------------------------------------ polylines
    def check_paths(self, paths, *, exact: bool = False, exact_below: float | None = None) -> PathCheck:
        """Validity and minimum clearance of joint polylines [M_i, dof] at the validation resolution, all
        their samples (`dense_samples`) checked in one kernel pass with one upload and one download.

        Args:
            paths: a sequence of polylines [M_i, dof] (M_i = 1: one configuration).
            exact: exact minimum clearances; otherwise the kernel skips links that cannot come closer than
                the margin and stops a configuration at its first clearance <= margin. One polyline alone is
                checked with a running minimum (links that cannot come closer than the smallest clearance
                found so far are skipped: on the CPU about the work of a validity check).
            exact_below: with `exact`, clearances are exact only below margin + exact_below [m] and reported
                as that value where they are larger (a lower bound): links farther than that are not opened,
                which on the published problems halves the work per sample. None: exact everywhere.
        """
        dense = [self.dense_samples(p) for p in paths]
        counts = np.array([len(x) for x in dense])
        inside = np.array([self.robot.within_limits(self._configurations(p)).all() for p in paths])
        big = float(kv.BIG)
        cutoff = (big if exact_below is None else self.margin + float(exact_below)) if exact else self.margin
        c = self._check(np.concatenate(dense), threshold=-big if exact else self.margin, cutoff=cutoff,
                        running=exact and len(dense) == 1)
        if exact and exact_below is not None:  # unopened bounds leave best above the cutoff: a lower bound
            c = np.minimum(c, np.float32(cutoff))
        clearance = np.minimum.reduceat(c, np.concatenate([[0], np.cumsum(counts)[:-1]]))
        return PathCheck(inside & (clearance > np.float32(self.margin)), clearance, counts)

    def path_valid(self, path) -> bool:
        """Whether a joint path [M, dof] (polyline) is valid at the validation resolution."""
        return bool(self.check_paths([path]).valid[0])

    def path_clearance(self, path) -> float:
        """Exact minimum clearance [m] along a joint path [M, dof] sampled at the validation resolution."""
        return float(self.check_paths([path], exact=True).clearance[0])


def _edge_points(qa: np.ndarray, qb: np.ndarray, steps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Every edge's steps + 1 evenly spaced configurations, edge after edge, shape [sum(steps + 1), dof], and
    which of them is its edge's last (t = 1), bool."""
    k = steps + 1
    e = np.repeat(np.arange(len(k)), k)
    i = np.arange(k.sum()) - np.repeat(np.cumsum(k) - k, k)
    t = i / steps[e]
    return qa[e] + t[:, None] * (qb[e] - qa[e]), i == steps[e]


def _group_ids(groups, n_e: int) -> tuple[np.ndarray, int]:
    """Dense group ids 0..G-1 per edge [E] and G (every edge its own group when `groups` is None)."""
    if groups is None:
        return np.arange(n_e), n_e
    groups = np.asarray(groups, dtype=np.int64)
    if groups.shape != (n_e,):
        raise InputError(f"groups must have shape ({n_e},), got {groups.shape}")
    uniq, ids = np.unique(groups, return_inverse=True)
    return ids, len(uniq)


def _preset_failures(robot, qa: np.ndarray, qb: np.ndarray, group_ids: np.ndarray, n_groups: int) -> np.ndarray:
    """Per group, the first edge with an end outside the joint limits (it fails before any checking), else
    NO_FAILURE, int [G]."""
    fail = np.full(n_groups, int(kv.NO_FAILURE), np.int64)
    outside = np.flatnonzero(~(robot.within_limits(qa) & robot.within_limits(qb)))
    np.minimum.at(fail, group_ids[outside], outside)
    return fail


def _strides(samples: np.ndarray) -> np.ndarray:
    """Per-edge visiting stride coprime with its sample count, about 0.618 of it (spread-out order)."""
    s = np.maximum(1, np.round(0.618 * samples)).astype(np.int64)
    bad = np.gcd(s, samples) != 1
    while bad.any():
        s[bad] += 1
        bad = np.gcd(s, samples) != 1
    return s.astype(np.int32)


def _batches(offsets: np.ndarray, cap: int) -> list[tuple[int, int]]:
    """Split edges (sample offsets [E + 1]) into consecutive ranges [e0, e1) of at most `cap` samples (an
    oversized edge alone)."""
    n_e = len(offsets) - 1
    out, e0 = [], 0
    while e0 < n_e:
        e1 = int(np.searchsorted(offsets, offsets[e0] + cap, side="right")) - 1
        e1 = min(max(e1, e0 + 1), n_e)
        out.append((e0, e1))
        e0 = e1
    return out

