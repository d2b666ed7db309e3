"""The one collision model of a robot: built once per robot and device, read by the checker, trajopt and IK.

`CollisionModel` holds what every kernel needs of the robot's geometry alone: the link spheres (sorted by
link, so each link's spheres are one contiguous run), each link's bounding sphere, the self-collision link
pairs (the candidates of spheres.json less the pairs proven never to come within 1 cm: robot/self_pairs.py)
and sphere pairs, the links rigid with the TCP (a held object is not checked against them), the links a
held object is checked against, and the per-link reach, ancestor matrix and joint offsets of the Lipschitz
walk (`lipschitz`). The device side is `spheres` (a kernels.collision.RobotSpheres struct) and the plain
arrays beside it; `Robot.arrays` (kinematics, IK) holds the same device arrays, not copies.
"""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import warp as wp

from tiptop_warp.errors import RobotModelError
from tiptop_warp.kernels import collision as col

BOUND_PAD_REL, BOUND_PAD_ABS = 1e-4, 1e-5
"""Bounding spheres are padded by r * BOUND_PAD_REL + BOUND_PAD_ABS [m] so float32 rounding in the kernels
never lets a sphere poke out of its link's bound."""


def bounding_sphere(centres: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, float]:
    """A sphere enclosing spheres: centred on the bounding box of their extents, padded for float32.

    Args:
        centres: sphere centres [m], shape [K, 3]; radii: radii [m], shape [K].

    Returns:
        (centre [m] shape [3], radius [m]).
    """
    centres, radii = np.asarray(centres, np.float64).reshape(-1, 3), np.asarray(radii, np.float64).reshape(-1)
    c = 0.5 * ((centres - radii[:, None]).min(0) + (centres + radii[:, None]).max(0))
    r = float((np.linalg.norm(centres - c, axis=1) + radii).max())
    return c, r * (1.0 + BOUND_PAD_REL) + BOUND_PAD_ABS


def ancestors_matrix(parent: np.ndarray) -> np.ndarray:
    """ancestors[l, a]: link a is link l or one of its ancestors (links in topological order), bool [L, L]."""
    n = len(parent)
    out = np.eye(n, dtype=bool)
    for l in range(n):
        if parent[l] >= 0:
            out[l] |= out[parent[l]]
    return out


def links_rigid_with(q_index: np.ndarray, ancestors: np.ndarray, link: int) -> frozenset:
    """Links whose pose relative to `link` does not depend on q: the same nearest actuated ancestor joint.

    Args:
        q_index: column of q per link's joint, -1 when not actuated, shape [L].
        ancestors: `ancestors_matrix` of the tree; link: the reference link (e.g. the TCP).
    """
    actuated = np.asarray(q_index) >= 0
    anchor = [int(np.flatnonzero(row & actuated)[-1]) if (row & actuated).any() else -1 for row in ancestors]
    return frozenset(l for l in range(len(anchor)) if anchor[l] == anchor[link])


def read_spheres_file(path: str, link_index) -> tuple[np.ndarray, np.ndarray, np.ndarray, list]:
    """Spheres and self-collision link pairs of a robots/NAME/spheres.json.

    Args:
        path: the file; link_index: maps a link name to its index (KinematicTree.link_index).

    Returns:
        (link [S] int32, local [S, 3] [m], radius [S] [m], self-collision link pairs [(a, b)] as indices): the
        candidate pairs (self_collision_link_pairs) less those proven never to come within the file's
        self_collision_never_pairs clearance (tiptop_warp/robot/self_pairs.py).
    """
    try:
        with open(path) as f:
            data = json.load(f)
    except FileNotFoundError:
        raise RobotModelError(f"sphere model {path} is missing: run the generate_spheres.py beside it") from None
    links, local, radius = [], [], []
    for link, spheres in data["links"].items():
        li = link_index(link)
        for x, y, z, r in spheres:
            links.append(li)
            local.append((x, y, z))
            radius.append(r)
    never = {frozenset(p) for p in data.get("self_collision_never_pairs", {}).get("pairs", [])}
    pairs = [(link_index(a), link_index(b)) for a, b in data.get("self_collision_link_pairs", [])
             if frozenset((a, b)) not in never]
    return np.asarray(links, np.int32), np.asarray(local, np.float64).reshape(-1, 3), np.asarray(radius), pairs


@dataclasses.dataclass(frozen=True)
class CollisionModel:
    """A robot's collision geometry for the kernels, built once per robot and device (`build`).

    Attributes:
        sphere_link [S] (link index, non-decreasing), sphere_local [S, 3] (link frame) [m], sphere_radius [S]
            [m]: the link spheres, sorted by link.
        link_sphere_start, link_sphere_count: each link's run of spheres, int [L].
        link_bound_centre [L, 3] (link frame) [m], link_bound_radius [L] [m]: each link's bounding sphere (zero
            radius for links without spheres).
        self_link_pairs: link pairs checked for self-collision (a < b), int [K, 2]; self_sphere_pairs: every
            sphere pair of those link pairs, int [Q, 2].
        tcp_index: the TCP link; rigid_with_tcp: links whose pose relative to the TCP does not depend on q.
        held_vs_links: links with spheres that are not rigid with the TCP: a held object is checked against
            them, int [V].
        reach: per link, the farthest sphere surface from the link's origin [m], shape [L] (0 without spheres);
            centre_reach: the same for sphere centres.
        ancestors: ancestors[l, a]: link a is l or an ancestor of l, bool [L, L].
        joint_offset: distance [m] from each link's parent frame to its joint frame, shape [L].
        q_index: column of q of each link's joint (-1 when not actuated), int [L].
        device: the Warp device; spheres: the device side (kernels.collision.RobotSpheres);
        sphere_link_wp, self_link_pairs_wp (vec2i), self_sphere_pairs_wp (vec2i), held_vs_links_wp: device
            copies of those tables.
    """

    sphere_link: np.ndarray
    sphere_local: np.ndarray
    sphere_radius: np.ndarray
    link_sphere_start: np.ndarray
    link_sphere_count: np.ndarray
    link_bound_centre: np.ndarray
    link_bound_radius: np.ndarray
    self_link_pairs: np.ndarray
    self_sphere_pairs: np.ndarray
    tcp_index: int
    rigid_with_tcp: frozenset
    held_vs_links: np.ndarray
    reach: np.ndarray
    centre_reach: np.ndarray
    ancestors: np.ndarray
    joint_offset: np.ndarray
    q_index: np.ndarray
    device: str
    spheres: col.RobotSpheres
    sphere_link_wp: wp.array
    self_link_pairs_wp: wp.array
    self_sphere_pairs_wp: wp.array
    held_vs_links_wp: wp.array

    @property
    def sphere_count(self) -> int:
        return len(self.sphere_radius)

    @property
    def link_count(self) -> int:
        return len(self.link_sphere_count)

    @classmethod
    def build(cls, tree, spheres_path: str, *, q_index: np.ndarray, tcp_index: int, device: str) -> CollisionModel:
        """The model of a URDF tree (urdf.KinematicTree) and its spheres.json on `device`.

        Args:
            tree: the kinematic tree; spheres_path: robots/NAME/spheres.json.
            q_index: column of q per link's joint, -1 when not actuated, int [L]; tcp_index: the TCP link.
            device: Warp device of the device arrays.
        """
        link, local, radius, link_pairs = read_spheres_file(spheres_path, tree.link_index)
        n_links = len(tree.link_names)
        order = np.argsort(link, kind="stable")
        link, local, radius = link[order], local[order], radius[order]
        count = np.bincount(link, minlength=n_links)
        start = np.concatenate([[0], np.cumsum(count)[:-1]]).astype(np.int32)
        bound_c, bound_r = np.zeros((n_links, 3)), np.zeros(n_links)
        for l in np.unique(link):
            bound_c[l], bound_r[l] = bounding_sphere(local[link == l], radius[link == l])
        lp = np.sort(np.asarray(link_pairs, np.int32).reshape(-1, 2), axis=1)
        lp = np.unique(lp, axis=0) if len(lp) else lp
        sphere_pairs = [(i, j) for a, b in lp for i in np.flatnonzero(link == a) for j in np.flatnonzero(link == b)]
        sphere_pairs = np.asarray(sphere_pairs, np.int32).reshape(-1, 2)
        ancestors = ancestors_matrix(tree.parent)
        rigid = links_rigid_with(q_index, ancestors, tcp_index)
        held_vs = np.array([l for l in range(n_links) if count[l] and l not in rigid], np.int32)
        reach, centre_reach = np.zeros(n_links), np.zeros(n_links)
        np.maximum.at(reach, link, np.linalg.norm(local, axis=1) + radius)
        np.maximum.at(centre_reach, link, np.linalg.norm(local, axis=1))
        d = str(wp.get_device(device))
        def int_array(x):
            return wp.array(np.asarray(x, np.int32), dtype=int, device=d)

        spheres = col.robot_spheres(local, radius, start, count, bound_c, bound_r, device=d)
        return cls(
            sphere_link=link, sphere_local=local, sphere_radius=radius, link_sphere_start=start,
            link_sphere_count=count.astype(np.int32), link_bound_centre=bound_c, link_bound_radius=bound_r,
            self_link_pairs=lp, self_sphere_pairs=sphere_pairs, tcp_index=int(tcp_index), rigid_with_tcp=rigid,
            held_vs_links=held_vs, reach=reach, centre_reach=centre_reach, ancestors=ancestors,
            joint_offset=np.linalg.norm(np.asarray(tree.parent_from_joint)[:, :3, 3], axis=1),
            q_index=np.asarray(q_index, np.int32), device=d, spheres=spheres, sphere_link_wp=int_array(link),
            self_link_pairs_wp=wp.array(lp.reshape(-1, 2), dtype=wp.vec2i, device=d),
            self_sphere_pairs_wp=wp.array(sphere_pairs, dtype=wp.vec2i, device=d),
            held_vs_links_wp=int_array(held_vs))

    def lipschitz(self, joint_travel: np.ndarray, *, reach: np.ndarray | None = None) -> np.ndarray:
        """Per-joint bound L_j [m/rad] on how fast any point within `reach` of its link's origin moves.

        For link l and each ancestor a (l included) the distance from a's origin to the farthest point of l
        is at most reach[l] plus the fixed joint offsets and travels of the links from l up to a, a excluded
        (triangle inequality, so it holds in every configuration); L_j is the largest such distance over the
        links joint j moves, and a point's speed is at most sum_j L_j |dq_j/dt|.

        Args:
            joint_travel: per link, the largest |value| of its joint where it is not actuated (a finger's
                prismatic travel) [m], shape [L]; zeros elsewhere.
            reach: per-link reach [m], shape [L]; default the sphere surfaces' (`reach`).

        Returns:
            L [m/rad], shape [dof].
        """
        reach = self.reach if reach is None else np.asarray(reach, np.float64)
        depth = self.ancestors @ (self.joint_offset + np.abs(joint_travel))  # root ... l, inclusive
        dist = np.where(self.ancestors, reach[:, None] + depth[:, None] - depth[None, :], -np.inf).max(axis=0)
        moved = self.q_index >= 0
        L = np.zeros(int(self.q_index.max()) + 1 if moved.any() else 0)
        np.maximum.at(L, self.q_index[moved], dist[moved])
        return L

    def joint_reach(self, link: int, reach: float, joint_travel: np.ndarray, *, below: int = -1) -> np.ndarray:
        """Per q column [dof], the largest distance [m] from each actuated joint above `link` (link included;
        only those below link `below` when given) to a point within `reach` [m] of the link's origin: reach plus
        the joint offsets and travels (`lipschitz`'s walk) from that joint's frame down to the link's, 0 for the
        joints that do not move the link (or move it rigidly with `below`)."""
        depth = self.ancestors @ (self.joint_offset + np.abs(joint_travel))  # root ... l, inclusive
        joints = self.ancestors[link] & (self.q_index >= 0)
        if below >= 0:
            joints &= ~self.ancestors[below]
        out = np.zeros(int(self.q_index.max()) + 1)
        np.maximum.at(out, self.q_index[joints], reach + depth[link] - depth[joints])
        return out

    def common_ancestor(self, a: int, b: int) -> int:
        """The deepest link that is an ancestor of (or equal to) both links a and b, -1 if none."""
        both = np.flatnonzero(self.ancestors[a] & self.ancestors[b])
        return int(both[np.argmax(self.ancestors[both].sum(axis=1))]) if len(both) else -1

    def held_object(self, centres=None, radii=None, *, vs_robot: bool = True) -> col.HeldObject:
        """The kernels' HeldObject struct of spheres rigidly attached to the TCP (none when centres is None).

        Args:
            centres: sphere centres in the TCP frame [m], shape [A, 3]; radii: their radii [m], shape [A].
            vs_robot: check them against `held_vs_links` (else against no link).
        """
        vs = self.held_vs_links if vs_robot else np.zeros(0, np.int32)
        if centres is None or len(centres) == 0:
            return col.held_object(self.tcp_index, np.zeros((0, 3)), np.zeros(0), np.zeros(3), 0.0, vs,
                                   device=self.device)
        centre, radius = bounding_sphere(centres, radii)
        return col.held_object(self.tcp_index, centres, radii, centre, radius, vs, device=self.device)

    def held_pairs(self, first_held: int, held_count: int) -> np.ndarray:
        """Sphere pairs of a held object's spheres (indices first_held ...) with every robot sphere of a link
        in `held_vs_links`, int [V * A, 2] (robot sphere first)."""
        robot = np.flatnonzero(np.isin(self.sphere_link, self.held_vs_links))
        held = np.arange(first_held, first_held + held_count)
        return np.stack(np.meshgrid(robot, held, indexing="ij"), -1).reshape(-1, 2).astype(np.int32)
