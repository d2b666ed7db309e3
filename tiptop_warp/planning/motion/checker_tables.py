"""Per-robot tables of the collision checker (checker.py), built once per robot and cached for its lifetime.

`robot_tables(robot)` holds what the fused validity kernel and the edge resolution need of the robot alone:
per-link sphere tables and each link's bounding sphere, the self-collision link pairs, the links a held object
is checked against (those not rigid with the TCP), and the per-link reach, ancestor matrix and joint offsets
the Lipschitz walk uses, plus the chain of links from the root to the TCP (host_kinematics.py).
"""

from __future__ import annotations

import dataclasses
import weakref

import numpy as np
import warp as wp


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


def _bounding_sphere(centres: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, float]:
    """A sphere enclosing spheres (centres [K, 3], radii [K]): centred on their bounding box."""
    centres, radii = np.asarray(centres, np.float64).reshape(-1, 3), np.asarray(radii, np.float64)
    c = 0.5 * ((centres - radii[:, None]).min(0) + (centres + radii[:, None]).max(0))
    # float32 rounding in the kernel: pad by a micrometre so the bound stays a bound
    return c, float((np.linalg.norm(centres - c, axis=1) + radii).max() + 1e-6)
