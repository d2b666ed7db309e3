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

Every check of `valid` / `edges_valid` / `clearance` is one recorded launch of the fused kernel over
device buffers that are allocated once and grown by doubling (on the CPU, uploads write into NumPy views of
the device memory), so a call costs a few scalar parameter updates plus the kernel.
"""

from __future__ import annotations

import copy

import numpy as np
import warp as wp

from kernels import validity as kv
from tiptop_warp.errors import InputError
from tiptop_warp.planning.world import PlanningWorld

RESOLUTION = 0.01  # [m] largest motion of any robot point between two checked samples of an edge
ANGULAR_RESOLUTION = 0.01  # [rad] largest joint motion between two checked samples
MAX_BATCH = 1 << 17  # samples per kernel launch; longer edge lists are split into several launches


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
        self.collision_world = world.collision_world(self.device)
        self._build_tables(self_collision, attached_vs_robot)
        self.lipschitz = self._lipschitz_bounds()
        self._cap = self._ecap = 0
        self.launches = 0  # number of kernel passes so far (for tests and benchmarks)
        self.checked = 0  # configurations checked so far

    # ------------------------------------------------------------------ construction
    def _build_tables(self, self_collision: bool, attached_vs_robot: bool) -> None:
        r, d = self.robot, self.device
        n_links = len(r.link_names)
        order = np.argsort(r.sphere_link_index, kind="stable")
        links, local, radius = r.sphere_link_index[order], r.sphere_local[order], r.sphere_radius[order]
        start = np.zeros(n_links, np.int32)
        count = np.bincount(links, minlength=n_links).astype(np.int32)
        start[1:] = np.cumsum(count)[:-1]
        bound_c, bound_r = np.zeros((n_links, 3)), np.zeros(n_links)
        for l in range(n_links):
            if count[l]:
                bound_c[l], bound_r[l] = _bounding_sphere(local[start[l]:start[l] + count[l]],
                                                          radius[start[l]:start[l] + count[l]])
        pairs = np.unique(np.sort(r.sphere_link_index[r.self_collision_pairs], axis=1), axis=0)
        if not self_collision:
            pairs = np.zeros((0, 2), np.int32)
        self._link_sphere_start, self._link_sphere_count = start, count
        att = self.world.attached
        self.rigid_with_tcp = self._links_rigid_with(r.tcp_index)
        vs_links = [l for l in range(n_links) if count[l] and l not in self.rigid_with_tcp] if attached_vs_robot else []
        if att is not None:
            a_local, a_radius = att.centres, att.radii
            a_bc, a_br = _bounding_sphere(a_local, a_radius)
        else:
            a_local, a_radius, a_bc, a_br = np.zeros((0, 3)), np.zeros(0), np.zeros(3), 0.0
        f32 = np.float32
        self._tables = dict(
            sphere_local=wp.array(local.astype(f32), dtype=wp.vec3, device=d),
            sphere_radius=wp.array(radius.astype(f32), dtype=float, device=d),
            link_sphere_start=wp.array(start, dtype=int, device=d),
            link_sphere_count=wp.array(count, dtype=int, device=d),
            link_bound_local=wp.array(bound_c.astype(f32), dtype=wp.vec3, device=d),
            link_bound_radius=wp.array(bound_r.astype(f32), dtype=float, device=d),
            self_link_pairs=wp.array(pairs.astype(np.int32).reshape(-1, 2), dtype=wp.vec2i, device=d),
            attach_link=int(r.tcp_index),
            attached_local=wp.array(np.asarray(a_local, f32).reshape(-1, 3), dtype=wp.vec3, device=d),
            attached_radius=wp.array(np.asarray(a_radius, f32), dtype=float, device=d),
            attached_bound_local=wp.vec3(*np.asarray(a_bc, np.float64).tolist()),
            attached_bound_radius=float(a_br),
            attached_vs_links=wp.array(np.asarray(vs_links, np.int32), dtype=int, device=d),
        )

    def _links_rigid_with(self, link: int) -> set[int]:
        """Links whose pose relative to `link` does not depend on q (same nearest actuated ancestor joint)."""
        tree, q_index = self.robot.tree, self.robot._q_index

        def anchor(l):
            while l >= 0 and q_index[l] < 0:
                l = int(tree.parent[l])
            return l

        a = anchor(link)
        return {l for l in range(len(tree.link_names)) if anchor(l) == a}

    def _lipschitz_bounds(self) -> np.ndarray:
        """Per-joint bound [m/rad] on the speed of the TCP, robot sphere surfaces and held-object spheres."""
        r = self.robot
        tree = r.tree
        n_links = len(r.link_names)
        offset = np.array([np.linalg.norm(T[:3, 3]) for T in tree.parent_from_joint])
        fixed = np.abs(r._joint_fixed_values())  # prismatic joints held at a value shift their child
        # points per link: the TCP origin, sphere surfaces, held-object spheres (on the TCP link)
        reach = np.zeros(n_links)
        for s, l in enumerate(r.sphere_link_index):
            reach[l] = max(reach[l], np.linalg.norm(r.sphere_local[s]) + r.sphere_radius[s])
        att = self.world.attached
        if att is not None:
            reach[r.tcp_index] = max(reach[r.tcp_index], (np.linalg.norm(att.centres, axis=1) + att.radii).max())
        L = np.zeros(r.dof)
        for l in range(n_links):
            # walk up from link l: the distance from each ancestor's frame origin to the farthest point of l
            dist, k = reach[l], l
            while k >= 0:
                col = r._q_index[k]
                if col >= 0:
                    L[col] = max(L[col], dist)
                dist += offset[k] + fixed[k]
                k = int(tree.parent[k])
        return L

    def with_margin(self, margin: float) -> CollisionChecker:
        """A checker of the same robot and world requiring `margin` [m] (shares the device tables)."""
        if not np.isfinite(margin):
            raise InputError(f"margin must be finite, got {margin}")
        other = copy.copy(self)
        other.margin = float(margin)
        return other

    # ------------------------------------------------------------------ buffers and the recorded launch
    def _ensure(self, samples: int, edges: int) -> None:
        """Grow the device buffers (doubling) to hold `samples` configurations and `edges` edges, and record
        the kernel launch over them once; later calls only change a few scalar parameters."""
        if samples <= self._cap and edges <= self._ecap:
            return
        grow = lambda need, have, least: max(have, least, 1 << int(np.ceil(np.log2(max(need, 1)))))
        self._cap, self._ecap = grow(samples, self._cap, 1024), grow(edges, self._ecap, 256)
        d, dof, n_links = self.device, self.robot.dof, len(self.robot.link_names)
        b = self._bufs = {
            "q": wp.empty((self._cap, dof), dtype=float, device=d),
            "edge_qa": wp.empty((self._ecap, dof), dtype=float, device=d),
            "edge_qb": wp.empty((self._ecap, dof), dtype=float, device=d),
            "edge_offsets": wp.zeros(self._ecap + 1, dtype=int, device=d),
            "edge_strides": wp.ones(self._ecap, dtype=int, device=d),
            "edge_group": wp.zeros(self._ecap, dtype=int, device=d),
            "link_pose": wp.empty((self._cap, n_links), dtype=wp.transform, device=d),
            "clearance": wp.empty(self._cap, dtype=float, device=d),
            "group_fail": wp.empty(self._ecap, dtype=int, device=d),
        }
        # on the CPU, NumPy views of the device memory: uploads and downloads without new Warp arrays
        self._views = {k: v.numpy() for k, v in b.items()} if wp.get_device(d).is_cpu else None
        t, w, a = self._tables, self.collision_world, self.robot.arrays
        self._cmd = wp.launch(
            kv.check_configurations_kernel, dim=1, device=d, record_cmd=True,
            inputs=[0, b["q"], b["edge_qa"], b["edge_qb"], b["edge_offsets"], b["edge_strides"], b["edge_group"], 0, 0,
                    a.base_pose, a.link_parent, a.link_parent_from_joint, a.link_joint_type, a.link_joint_axis,
                    a.link_q_index, a.link_q_fixed,
                    t["sphere_local"], t["sphere_radius"], t["link_sphere_start"], t["link_sphere_count"],
                    t["link_bound_local"], t["link_bound_radius"], t["self_link_pairs"],
                    t["attach_link"], t["attached_local"], t["attached_radius"], t["attached_bound_local"],
                    t["attached_bound_radius"], t["attached_vs_links"],
                    w.primitives(), 0.0, 0.0, b["link_pose"]],
            outputs=[b["clearance"], b["group_fail"]],
        )  # fmt: skip
        labels = [arg.label for arg in kv.check_configurations_kernel.adj.args]
        self._param = {k: labels.index(k) for k in ("mode", "edge_first", "edge_last", "threshold", "cutoff")}

    def _put(self, name: str, data: np.ndarray) -> None:
        """Copy host data into the first rows of a device buffer."""
        if self._views is not None:
            self._views[name][:len(data)] = data
        elif len(data):
            self._bufs[name][:len(data)].assign(np.ascontiguousarray(data))

    def _get(self, name: str, n: int) -> np.ndarray:
        if self._views is not None:
            return self._views[name][:n].copy()
        return self._bufs[name][:n].numpy()

    def _launch(self, m: int, mode: int, threshold: float, cutoff: float, first: int = 0, last: int = 0) -> None:
        cmd, p = self._cmd, self._param
        cmd.set_param_at_index(p["mode"], mode)
        cmd.set_param_at_index(p["edge_first"], first)
        cmd.set_param_at_index(p["edge_last"], last)
        cmd.set_param_at_index(p["threshold"], float(threshold))
        cmd.set_param_at_index(p["cutoff"], float(cutoff))
        cmd.set_dim(m)
        cmd.launch()
        self.launches += 1
        self.checked += m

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
            ok[ok] = self._check(q[ok], threshold=self.margin, cutoff=self.margin) > self.margin
        return ok

    def _check(self, q: np.ndarray, threshold: float, cutoff: float) -> np.ndarray:
        out = np.empty(len(q))
        for s in range(0, len(q), MAX_BATCH):
            chunk = q[s:s + MAX_BATCH]
            m = len(chunk)
            self._ensure(m, 1)
            self._put("q", chunk.astype(np.float32))
            self._launch(m, 0, threshold, cutoff)
            out[s:s + m] = self._get("clearance", m)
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
        return [a + np.linspace(0.0, 1.0, n + 1)[:, None] * (b - a) for a, b, n in zip(qa, qb, self.edge_steps(qa, qb))]

    def edges_valid(self, qa, qb, *, groups=None) -> np.ndarray:
        """Whether each straight joint-space edge qa[e] -> qb[e] is valid at the validation resolution.

        All interpolated configurations of all edges are checked in one kernel pass (several only past
        MAX_BATCH samples). The endpoints must be inside the joint limits (then so is every edge).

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
        inside = self.robot.within_limits(qa) & self.robot.within_limits(qb)
        groups = np.arange(n_e) if groups is None else np.asarray(groups, dtype=np.int64)
        if groups.shape != (n_e,):
            raise InputError(f"groups must have shape ({n_e},), got {groups.shape}")
        _, group_ids = np.unique(groups, return_inverse=True)
        samples = self.edge_steps(qa, qb) + 1
        offsets = np.concatenate([[0], np.cumsum(samples)])
        fail = np.full(group_ids.max() + 1, int(kv.NO_FAILURE), np.int64)
        for idx in np.flatnonzero(~inside):  # outside the limits: fail before any checking
            fail[group_ids[idx]] = min(fail[group_ids[idx]], idx)
        batches = list(_batches(samples, MAX_BATCH))
        self._ensure(max(int(samples[e0:e1].sum()) for e0, e1 in batches), n_e)
        self._put("edge_qa", qa.astype(np.float32))
        self._put("edge_qb", qb.astype(np.float32))
        self._put("edge_offsets", offsets.astype(np.int32))
        self._put("edge_strides", _strides(samples))
        self._put("edge_group", group_ids.astype(np.int32))
        self._put("group_fail", fail.astype(np.int32))
        for e0, e1 in batches:
            self._launch(int(offsets[e1] - offsets[e0]), 1, self.margin, self.margin, e0, e1)
        fail = self._get("group_fail", len(fail))
        return np.arange(n_e) < fail[group_ids]

    def path_valid(self, path) -> bool:
        """Whether a joint path [M, dof] (polyline) is valid at the validation resolution."""
        path = self._configurations(path)
        if len(path) == 1:
            return bool(self.valid(path)[0])
        return bool(self.edges_valid(path[:-1], path[1:], groups=np.zeros(len(path) - 1, np.int64)).all())

    def path_clearance(self, path) -> float:
        """Exact minimum clearance [m] along a joint path [M, dof] sampled at the validation resolution."""
        path = self._configurations(path)
        if len(path) == 1:
            return float(self.clearance(path)[0])
        dense = np.concatenate([x[:-1] for x in self.interpolate(path[:-1], path[1:])] + [path[-1:]])
        return float(self.clearance(dense).min())


def _bounding_sphere(centres: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, float]:
    """A sphere enclosing spheres (centres [K, 3], radii [K]): centred on their bounding box."""
    centres, radii = np.asarray(centres, np.float64).reshape(-1, 3), np.asarray(radii, np.float64)
    c = 0.5 * ((centres - radii[:, None]).min(0) + (centres + radii[:, None]).max(0))
    # float32 rounding in the kernel: pad by a micrometre so the bound stays a bound
    return c, float((np.linalg.norm(centres - c, axis=1) + radii).max() + 1e-6)


def _strides(samples: np.ndarray) -> np.ndarray:
    """Per-edge visiting stride coprime with its sample count, about 0.618 of it (spread-out order)."""
    s = np.maximum(1, np.round(0.618 * samples)).astype(np.int64)
    bad = np.gcd(s, samples) != 1
    while bad.any():
        s[bad] += 1
        bad = np.gcd(s, samples) != 1
    return s.astype(np.int32)


def _batches(samples: np.ndarray, cap: int):
    """Split edges into consecutive ranges [e0, e1) of at most `cap` samples (an oversized edge alone)."""
    e0, total = 0, 0
    for e, n in enumerate(samples):
        if total and total + n > cap:
            yield e0, e
            e0, total = e, 0
        total += n
    yield e0, len(samples)
