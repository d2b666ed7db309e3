"""The spheres the trajectory optimizer moves with the robot (the robot's collision model, plus a held object's),
their self-collision grouping by link pair, and the Lipschitz bound on how far any sphere centre moves along a
joint-space segment. Everything robot-side comes from `robot.collision` (tiptop_warp.robot.collision_model)."""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.robot.collision_model import bounding_sphere
from tiptop_warp.robot.urdf import JOINT_PRISMATIC


@dataclasses.dataclass(frozen=True)
class SphereModel:
    """The spheres the optimizer moves with the robot: the collision model's, plus any attached to the TCP.

    Attributes:
        link [S] (link index), local [S, 3] (link frame) [m], radius [S] [m]; pairs [Q, 2]: sphere index
        pairs checked for self-collision; held: number of attached spheres (the last `held` of them).
    """

    link: np.ndarray
    local: np.ndarray
    radius: np.ndarray
    pairs: np.ndarray
    held: int = 0

    @property
    def count(self) -> int:
        return len(self.radius)

    @classmethod
    def of_robot(cls, robot) -> SphereModel:
        """The robot's collision-model spheres and self-collision sphere pairs (the model's own arrays)."""
        m = robot.collision
        return cls(m.sphere_link, m.sphere_local, m.sphere_radius, m.self_sphere_pairs)

    def with_attached(self, robot, centres: np.ndarray, radii: np.ndarray) -> SphereModel:
        """Adds spheres on the TCP link, paired with the spheres of every link that is not rigid with the TCP
        (the collision model's held-object links: the hand, fingers and last link hold the object)."""
        extra = robot.collision.held_pairs(self.count, len(radii))
        return SphereModel(np.concatenate([self.link, np.full(len(radii), robot.tcp_index, np.int32)]),
                           np.concatenate([self.local, centres]), np.concatenate([self.radius, radii]),
                           np.concatenate([self.pairs, extra]).astype(np.int32), self.held + len(radii))


def lipschitz_bounds(robot, spheres: SphereModel) -> np.ndarray:
    """Per-joint bound L_j [m/rad] on the speed of every sphere centre: along a straight joint-space segment
    dq, no centre moves more than sum_j L_j |dq_j|.

    The collision model's walk (CollisionModel.lipschitz) over sphere centres (attached ones included), with
    the non-actuated prismatic joints (the fingers) at the gripper's largest opening, so the bound holds at
    every opening; padded for float32.
    """
    model, tree = robot.collision, robot.tree
    reach = np.zeros(len(robot.link_names))
    np.maximum.at(reach, spheres.link, np.linalg.norm(spheres.local, axis=1))
    travel = ((np.asarray(tree.joint_type) == JOINT_PRISMATIC) & (model.q_index < 0)) * robot.config.gripper_max_opening
    return model.lipschitz(travel, reach=reach) * (1.0 + 1e-3) + 1e-6


def self_collision_groups(spheres: SphereModel, link_count: int, model=None) -> tuple[np.ndarray, ...]:
    """Self-collision sphere pairs grouped by link pair, and a bounding sphere of every link.

    Args:
        spheres: the optimizer's spheres; link_count: links of the robot.
        model: the robot's CollisionModel; its link bounds are used as they are for every link whose spheres
            are the model's own (all but the TCP link when an object is held). Without it every bound is
            computed here (collision_model.bounding_sphere).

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
    if model is not None:
        centre, radius = model.link_bound_centre.copy(), model.link_bound_radius.copy()
        redo = np.unique(link[len(link) - spheres.held:]) if spheres.held else np.zeros(0, int)
    else:
        centre, radius = np.zeros((link_count, 3)), np.zeros(link_count)
        redo = np.unique(link)
    for li in redo:
        centre[li], radius[li] = bounding_sphere(spheres.local[link == li], spheres.radius[link == li])
    return (group_links.reshape(-1, 2), group_start, pairs.astype(np.int32), centre.astype(np.float32),
            radius.astype(np.float32))
