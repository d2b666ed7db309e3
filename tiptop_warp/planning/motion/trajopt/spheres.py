"""The spheres the trajectory optimizer moves with the robot, their self-collision grouping by link pair, and the
Lipschitz bound on how far any sphere centre moves along a joint-space segment."""

from __future__ import annotations

import dataclasses

import numpy as np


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
