"""Per-robot tables of the collision checker (checker.py), read from the robot's one collision model.

`robot_tables(robot)` holds what the fused validity kernel needs of the robot alone, as kernel arguments: the
link tree (kernels.kinematics.LinkTree), the robot spheres (kernels.collision.RobotSpheres) and the
self-collision link pairs of `robot.collision` (tiptop_warp.robot.collision_model), and the empty pair list
used when self-collision is off (the held object's struct is the model's `held_object`). Nothing here is
computed again: the arrays are the collision model's own. Cached for the robot's lifetime.
"""

from __future__ import annotations

import dataclasses
import weakref

import warp as wp

from tiptop_warp.kernels import collision as col
from tiptop_warp.kernels import kinematics as kin


@dataclasses.dataclass(frozen=True)
class RobotTables:
    """What the fused kernel needs of a robot alone, built once per robot (`robot_tables`).

    Attributes:
        model: the robot's CollisionModel (spheres, bounds, pairs, rigid links, Lipschitz walk).
        tree: the link tree struct (kernels.kinematics.LinkTree) over `robot.arrays` (gripper opening included).
        spheres: the model's RobotSpheres struct.
        self_pairs: link pairs checked for self-collision, vec2i [K]; no_pairs: the same type, empty.
        rigid_with_tcp: links whose pose relative to the TCP does not depend on q.
    """

    model: object
    tree: kin.LinkTree
    spheres: col.RobotSpheres
    self_pairs: wp.array
    no_pairs: wp.array
    rigid_with_tcp: frozenset


_TABLES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def robot_tables(robot) -> RobotTables:
    """The RobotTables of `robot` (built on first use, then cached for the robot's lifetime)."""
    tables = _TABLES.get(robot)
    if tables is None:
        m, d = robot.collision, robot.device
        tables = _TABLES[robot] = RobotTables(
            model=m, tree=kin.link_tree(robot.arrays), spheres=m.spheres, self_pairs=m.self_link_pairs_wp,
            no_pairs=wp.zeros(0, dtype=wp.vec2i, device=d), rigid_with_tcp=m.rigid_with_tcp)
    return tables
