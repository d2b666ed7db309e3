"""Batched collision checking of joint configurations and straight joint-space edges (kernels/validity.py).

Validation resolution. An edge qa -> qb is checked at n + 1 evenly spaced configurations with
    n = max(1, ceil(max_j |dq_j| / angular_resolution), ceil(sum_j L_j |dq_j| / resolution)),
so consecutive samples differ by at most `angular_resolution` [rad] in every joint and no point of the robot
moves more than `resolution` [m] between them. L_j [m/rad] is a Lipschitz bound of joint j: an upper bound,
over all configurations, of the distance from joint j's axis to the TCP, to any point of the spheres of the
links it moves, and to any point of the held object's spheres. It is the triangle-inequality sum of the
fixed link offsets from joint j down to that point (the sphere centre's offset plus its radius), so it holds
for every configuration; a point's speed is at most sum_j L_j |dq_j/dt|. For the Panda without a held object
L = [1.14, 1.14, 0.82, 0.74, 0.35, 0.35, 0.26] m/rad: a joint-1 move of 0.01 rad may move the TCP 1.1 cm, so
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
alone (per-link sphere tables and bounding spheres, self-collision link pairs, the Lipschitz walk) is built
once per robot (`robot_tables`), and the device buffers are shared by every checker of a robot and grown by
doubling: a checker costs the world upload, the held object's spheres and one recorded launch, and checkers
of one robot must not be used from several threads at once.
"""

from __future__ import annotations

import copy
import dataclasses
import weakref

import numpy as np
import warp as wp

from kernels import validity as kv
from kernels.kinematics import transforms_to_matrices
from tiptop_warp.errors import InputError
from tiptop_warp.planning.world import PlanningWorld
from tiptop_warp.robot.urdf import JOINT_FIXED, JOINT_PRISMATIC, JOINT_REVOLUTE

RESOLUTION = 0.01  # [m] largest motion of any robot point between two checked samples of an edge
ANGULAR_RESOLUTION = 0.01  # [rad] largest joint motion between two checked samples
MAX_BATCH = 1 << 17  # samples per kernel launch; longer edge lists are split into several launches
MIN_SAMPLES, MIN_EDGES = 1 << 13, 1 << 10  # smallest device buffers [configurations], [edges]


# ---------------------------------------------------------------------------- per-robot tables
@dataclasses.dataclass(frozen=True)
class RobotTables:
    """What the fused kernel and the resolution need of a robot alone, built once per robot (`robot_tables`).

    Attributes:
        spheres: kernel arguments of the robot spheres, sorted by link (sphere_local [S] [m], sphere_radius
            [S] [m], link_sphere_start / link_sphere_count [L], link_bound_local [L] [m], link_bound_radius [L]
            [m]: each link's bounding sphere in its frame).
        self_pairs: link pairs checked for self-collision, vec2i [K]; no_pairs: the same type, empty.
        vs_links: links a held object is checked against (those with spheres that are not rigid with the
            TCP), int [V]; no_links: empty.
        no_attached: empty held-object arrays (attached_local, attached_radius).
        rigid_with_tcp: links whose pose relative to the TCP does not depend on q.
        reach: per link, the farthest sphere surface from the link's origin [m], shape [L] (0 without spheres).
        ancestors: ancestors[l, a]: link a is link l or one of its ancestors, bool [L, L].
        joint_offset: distance [m] from each link's parent frame to its joint frame, shape [L].
        tcp_chain: links from the root to the TCP, in order.
    """

    spheres: dict
    self_pairs: wp.array
    no_pairs: wp.array
    vs_links: wp.array
    no_links: wp.array
    no_attached: dict
    rigid_with_tcp: frozenset
    reach: np.ndarray
    ancestors: np.ndarray
    joint_offset: np.ndarray
    tcp_chain: tuple


_TABLES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def robot_tables(robot) -> RobotTables:
    """The RobotTables of `robot` (built on first use, then cached for the robot's lifetime)."""
    tables = _TABLES.get(robot)
    if tables is None:
        tables = _TABLES[robot] = _build_robot_tables(robot)
    return tables


def _build_robot_tables(robot) -> RobotTables:
    d, f32 = robot.device, np.float32
    n_links = len(robot.link_names)
    order = np.argsort(robot.sphere_link_index, kind="stable")
    links, local, radius = robot.sphere_link_index[order], robot.sphere_local[order], robot.sphere_radius[order]
    count = np.bincount(links, minlength=n_links)
    start = np.concatenate([[0], np.cumsum(count)[:-1]])
    bound_c, bound_r = _link_bounds(links, local, radius, n_links)
    ancestors = _ancestors(robot.tree.parent)
    rigid = _links_rigid_with(robot, ancestors, robot.tcp_index)
    pair_links = robot.sphere_link_index[robot.self_collision_pairs]
    pair_ids = np.unique(np.sort(pair_links, axis=1) @ np.array([n_links, 1]))  # unique (a, b), a <= b
    pairs = np.stack([pair_ids // n_links, pair_ids % n_links], 1).astype(np.int32)
    vs_links = np.array([l for l in range(n_links) if count[l] and l not in rigid], np.int32)
    reach = np.zeros(n_links)
    np.maximum.at(reach, links, np.linalg.norm(local, axis=1) + radius)
    int_array = lambda x: wp.array(np.asarray(x, np.int32), dtype=int, device=d)
    return RobotTables(
        spheres=dict(sphere_local=wp.array(local.astype(f32), dtype=wp.vec3, device=d),
                     sphere_radius=wp.array(radius.astype(f32), dtype=float, device=d),
                     link_sphere_start=int_array(start), link_sphere_count=int_array(count),
                     link_bound_local=wp.array(bound_c.astype(f32), dtype=wp.vec3, device=d),
                     link_bound_radius=wp.array(bound_r.astype(f32), dtype=float, device=d)),
        self_pairs=wp.array(pairs.reshape(-1, 2), dtype=wp.vec2i, device=d),
        no_pairs=wp.zeros(0, dtype=wp.vec2i, device=d),
        vs_links=int_array(vs_links), no_links=int_array([]),
        no_attached=dict(attached_local=wp.zeros(0, dtype=wp.vec3, device=d),
                         attached_radius=wp.zeros(0, dtype=float, device=d)),
        rigid_with_tcp=frozenset(rigid), reach=reach, ancestors=ancestors,
        joint_offset=np.linalg.norm(robot.tree.parent_from_joint[:, :3, 3], axis=1),
        tcp_chain=tuple(int(a) for a in np.flatnonzero(ancestors[robot.tcp_index])),
    )


def _link_bounds(links: np.ndarray, local: np.ndarray, radius: np.ndarray, n_links: int):
    """Bounding sphere (centre [L, 3] in the link frame [m], radius [L] [m]) of each link's spheres (0 if none)."""
    centre, bound = np.zeros((n_links, 3)), np.zeros(n_links)
    for l in np.unique(links):
        centre[l], bound[l] = _bounding_sphere(local[links == l], radius[links == l])
    return centre, bound


def _ancestors(parent: np.ndarray) -> np.ndarray:
    """ancestors[l, a]: a is l or an ancestor of l (links in topological order), bool [L, L]."""
    n = len(parent)
    out = np.eye(n, dtype=bool)
    for l in range(n):
        if parent[l] >= 0:
            out[l] |= out[parent[l]]
    return out


def _links_rigid_with(robot, ancestors: np.ndarray, link: int) -> set[int]:
    """Links whose pose relative to `link` does not depend on q (same nearest actuated ancestor joint)."""
    actuated = robot._q_index >= 0
    anchor = [int(np.flatnonzero(row & actuated)[-1]) if (row & actuated).any() else -1 for row in ancestors]
    return {l for l in range(len(anchor)) if anchor[l] == anchor[link]}


# ---------------------------------------------------------------------------- device buffers
def _record_dtype(dof: int) -> np.dtype:
    """One edge as the kernel reads it: ends [rad] (float32), first sample, stride, group, group failure."""
    return np.dtype([("qa", "<f4", (dof,)), ("qb", "<f4", (dof,)), ("offset", "<i4"), ("stride", "<i4"),
                     ("group", "<i4"), ("fail", "<i4")])


_FIELDS = {"edge_qa": "qa", "edge_qb": "qb", "edge_offsets": "offset", "edge_strides": "stride",
           "edge_group": "group", "group_fail": "fail"}


class _Buffers:
    """Device buffers for `samples` configurations and `edges` edge records, and their host side (pinned
    staging on a GPU, the device memory itself on the CPU)."""

    def __init__(self, device, dof: int, n_links: int, samples: int, edges: int):
        self.samples, self.edges, self.dof = samples, edges, dof
        self.record = _record_dtype(dof)
        self.words = self.record.itemsize // 4
        self.device = wp.get_device(device)
        self.records = wp.zeros((edges + 1) * self.words, dtype=wp.int32, device=device)
        self.q = wp.zeros((samples, dof), dtype=float, device=device)
        self.clearance = wp.zeros(samples, dtype=float, device=device)
        self.link_pose = wp.empty((samples, n_links), dtype=wp.transform, device=device)
        self.fields = {arg: self._field(name) for arg, name in _FIELDS.items()}
        self.staged = not self.device.is_cpu
        self.stream = self.device.stream if self.staged else None
        host = self._pinned if self.staged else (lambda a: a)
        self._host = {"records": host(self.records), "q": host(self.q), "clearance": host(self.clearance)}
        self.host_records = self._host["records"].numpy().view(self.record)
        self.host_q = self._host["q"].numpy()
        self.host_clearance = self._host["clearance"].numpy()

    def _field(self, name: str) -> wp.array:
        """A strided device view of one record field: [edges (+1 for offsets)] or [edges, dof]."""
        dtype, offset = self.record.fields[name]
        rows = self.edges + 1 if name == "offset" else self.edges
        ptr = self.records.ptr + offset
        if dtype.shape:
            return wp.array(ptr=ptr, dtype=float, shape=(rows, self.dof), strides=(self.record.itemsize, 4),
                            device=self.device)
        return wp.array(ptr=ptr, dtype=int, shape=(rows,), strides=(self.record.itemsize,), device=self.device)

    @staticmethod
    def _pinned(a: wp.array) -> wp.array:
        return wp.empty(a.shape, dtype=a.dtype, device="cpu", pinned=True)

    def put(self, name: str, count: int) -> None:
        """Send the first `count` entries (records or configurations) of a staging buffer to the device."""
        if self.staged and count:
            dev = self.records if name == "records" else self.q
            wp.copy(dev, self._host[name], count=count * (self.words if name == "records" else self.dof))

    def get(self, name: str, count: int) -> np.ndarray:
        """The first `count` clearances [m] or records, copied to the host (waits for the device)."""
        words = self.words if name == "records" else 1
        if self.staged and count:
            wp.copy(self._host[name], self.records if name == "records" else self.clearance, count=count * words)
            wp.synchronize_stream(self.stream)
        host = self.host_records if name == "records" else self.host_clearance
        return host[:count].copy()


_BUFFERS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _shared_buffers(robot, samples: int, edges: int) -> _Buffers:
    """The robot's device buffers, replaced by larger ones (capacities doubled) when too small."""
    buf = _BUFFERS.get(robot)
    if buf is None or buf.samples < samples or buf.edges < edges:
        grow = lambda need, have, least: max(have, least, 1 << int(np.ceil(np.log2(max(need, 1)))))
        have_s, have_e = (buf.samples, buf.edges) if buf is not None else (0, 0)
        buf = _BUFFERS[robot] = _Buffers(robot.device, robot.dof, len(robot.link_names),
                                         grow(samples, have_s, MIN_SAMPLES), grow(edges, have_e, MIN_EDGES))
    return buf


class _RecordedLaunch:
    """The fused kernel recorded over one set of buffers; a launch only repacks the scalars that changed."""

    SCALARS = ("mode", "edge_first", "edge_last", "threshold", "cutoff")

    def __init__(self, buffers: _Buffers, args: dict):
        self.buffers = buffers
        labels = [a.label for a in kv.check_configurations_kernel.adj.args]
        args = dict(args, q=buffers.q, link_pose=buffers.link_pose, clearance=buffers.clearance,
                    mode=0, edge_first=0, edge_last=0, threshold=0.0, cutoff=0.0, **buffers.fields)
        self.cmd = wp.launch(kv.check_configurations_kernel, dim=1, device=buffers.device, record_cmd=True,
                             inputs=[args[k] for k in labels])
        self.index = {k: labels.index(k) for k in self.SCALARS}
        self.values = {k: args[k] for k in self.SCALARS}
        self.dim = 1

    def __call__(self, m: int, **scalars) -> None:
        for k, v in scalars.items():
            if self.values[k] != v:
                self.cmd.set_param_at_index(self.index[k], v)
                self.values[k] = v
        if m != self.dim:
            self.cmd.set_dim(m)
            self.dim = m
        self.cmd.launch()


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
        self._launch = None
        self._buffers(1, 1)  # record the launch now (world setup), not in the first query

    # ------------------------------------------------------------------ construction
    def _kernel_args(self, self_collision: bool, attached_vs_robot: bool) -> dict:
        """The kernel's robot, held-object and world arguments, by name."""
        t, r, d = self.tables, self.robot, self.device
        args = {name: getattr(r.arrays, name) for name in ("base_pose", "link_parent", "link_parent_from_joint",
                                                           "link_joint_type", "link_joint_axis", "link_q_index",
                                                           "link_q_fixed")}
        args.update(t.spheres, world=self.collision_world.primitives(), attach_link=int(r.tcp_index),
                    self_link_pairs=t.self_pairs if self_collision else t.no_pairs,
                    attached_vs_links=t.vs_links if attached_vs_robot else t.no_links)
        att = self.world.attached
        if att is None:
            args.update(t.no_attached, attached_bound_local=wp.vec3(0.0, 0.0, 0.0), attached_bound_radius=0.0)
        else:
            centre, radius = _bounding_sphere(att.centres, att.radii)
            args.update(attached_local=wp.array(att.centres.astype(np.float32), dtype=wp.vec3, device=d),
                        attached_radius=wp.array(att.radii.astype(np.float32), dtype=float, device=d),
                        attached_bound_local=wp.vec3(*centre.tolist()), attached_bound_radius=radius)
        return args

    def _lipschitz_bounds(self) -> np.ndarray:
        """Per-joint bound [m/rad] on the speed of the TCP, robot sphere surfaces and held-object spheres.

        For link l and each of its ancestors a (l included), the distance from a's origin to the farthest
        point of l is at most reach[l] plus the fixed offsets (and held prismatic values) of the links from l
        up to a, a excluded; the bound of a's joint is the largest such distance over the links it moves."""
        r, t = self.robot, self.tables
        reach = t.reach.copy()
        if self.world.attached is not None:
            att = self.world.attached
            reach[r.tcp_index] = max(reach[r.tcp_index], float((np.linalg.norm(att.centres, axis=1) + att.radii).max()))
        depth = t.ancestors @ (t.joint_offset + np.abs(r._joint_fixed_values()))  # root ... l, inclusive
        dist = np.where(t.ancestors, reach[:, None] + depth[:, None] - depth[None, :], -np.inf).max(axis=0)
        L = np.zeros(r.dof)
        moved = r._q_index >= 0
        np.maximum.at(L, r._q_index[moved], dist[moved])
        return L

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
    def _buffers(self, samples: int, edges: int) -> _Buffers:
        """The shared buffers, large enough for `samples` configurations and `edges` edges, with this
        checker's launch recorded over them."""
        buf = _shared_buffers(self.robot, samples, edges)
        if self._launch is None or self._launch.buffers is not buf:
            self._launch = _RecordedLaunch(buf, self._args)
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

    def _check(self, q: np.ndarray, threshold: float, cutoff: float) -> np.ndarray:
        """Clearances [m] of configurations [N, dof]: one upload, launch and download per MAX_BATCH."""
        out = np.empty(len(q))
        for s in range(0, len(q), MAX_BATCH):
            chunk = q[s:s + MAX_BATCH]
            m = len(chunk)
            buf = self._buffers(m, 1)
            buf.host_q[:m] = chunk
            buf.put("q", m)
            self._run(m, 0, threshold, cutoff)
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
    def check_paths(self, paths, *, exact: bool = False) -> PathCheck:
        """Validity and minimum clearance of joint polylines [M_i, dof] at the validation resolution, all
        their samples (`dense_samples`) checked in one kernel pass with one upload and one download.

        Args:
            paths: a sequence of polylines [M_i, dof] (M_i = 1: one configuration).
            exact: exact minimum clearances (about a third more work per sample on the CPU); otherwise
                the kernel skips links that cannot come closer than the margin and stops a configuration at
                its first clearance <= margin.
        """
        dense = [self.dense_samples(p) for p in paths]
        counts = np.array([len(x) for x in dense])
        inside = np.array([self.robot.within_limits(self._configurations(p)).all() for p in paths])
        big = float(kv.BIG)
        c = self._check(np.concatenate(dense), threshold=-big if exact else self.margin,
                        cutoff=big if exact else self.margin)
        clearance = np.minimum.reduceat(c, np.concatenate([[0], np.cumsum(counts)[:-1]]))
        return PathCheck(inside & (clearance > np.float32(self.margin)), clearance, counts)

    def path_valid(self, path) -> bool:
        """Whether a joint path [M, dof] (polyline) is valid at the validation resolution."""
        return bool(self.check_paths([path]).valid[0])

    def path_clearance(self, path) -> float:
        """Exact minimum clearance [m] along a joint path [M, dof] sampled at the validation resolution."""
        return float(self.check_paths([path], exact=True).clearance[0])


# ---------------------------------------------------------------------------- helpers
def _bounding_sphere(centres: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, float]:
    """A sphere enclosing spheres (centres [K, 3], radii [K]): centred on their bounding box."""
    centres, radii = np.asarray(centres, np.float64).reshape(-1, 3), np.asarray(radii, np.float64)
    c = 0.5 * ((centres - radii[:, None]).min(0) + (centres + radii[:, None]).max(0))
    # float32 rounding in the kernel: pad by a micrometre so the bound stays a bound
    return c, float((np.linalg.norm(centres - c, axis=1) + radii).max() + 1e-6)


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


def tcp_positions(robot, q) -> np.ndarray:
    """World TCP positions [m] of configurations q [N, dof] [rad], shape [N, 3]: forward kinematics on the host
    (NumPy, float64; no device work, so no round trip). The TCP origin is carried from the TCP frame to the
    world frame, joint motion by joint motion, with the fixed transforms between actuated joints merged, so
    only points are moved (no batched matrix products). Agrees with robot.tcp_pose to float32 rounding
    (about 1e-6 m)."""
    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    v = np.zeros((len(q), 3))
    for step in _tcp_steps(robot):
        if isinstance(step, tuple):
            col, axis, kind = step
            v = _rotate(v, axis, q[:, col]) if kind == JOINT_REVOLUTE else v + q[:, col, None] * axis
        else:
            v = v @ step[:3, :3].T + step[:3, 3]
    return v


def _tcp_steps(robot) -> list:
    """The maps that take a point from the TCP frame to the world frame, in order: 4x4 matrices (the fixed
    transforms between two actuated joints, merged) and actuated joints as (q column, axis, joint type)."""
    tree, fixed = robot.tree, robot._joint_fixed_values()
    steps, pending = [], np.eye(4)
    for l in reversed(robot_tables(robot).tcp_chain):
        col, kind, axis = int(robot._q_index[l]), int(tree.joint_type[l]), tree.joint_axis[l]
        if col >= 0 and kind != JOINT_FIXED:
            steps += [pending, (col, axis, kind)]
            pending = tree.parent_from_joint[l]
        else:
            pending = tree.parent_from_joint[l] @ _joint_matrix(kind, axis, fixed[l]) @ pending
    base = transforms_to_matrices(np.asarray(robot.arrays.base_pose, np.float64))
    return steps + [base @ pending]


def _joint_matrix(kind: int, axis: np.ndarray, value: float) -> np.ndarray:
    """4x4 motion of a joint held at `value` [rad or m]."""
    T = np.eye(4)
    if kind == JOINT_REVOLUTE:
        T[:3, :3] = _rotate(np.eye(3), axis, np.full(3, value)).T
    elif kind == JOINT_PRISMATIC:
        T[:3, 3] = value * axis
    return T


def _rotate(v: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Points v [N, 3] rotated about a unit axis through the origin by angles [N] [rad] (Rodrigues)."""
    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return v * c + (v @ K.T) * s + np.outer(v @ axis, axis) * (1.0 - c)
