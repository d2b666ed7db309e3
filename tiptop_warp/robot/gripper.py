"""The gripper as grasping sees it: the hand and finger collision spheres of the one robot collision model, in
the TCP frame, with the opening and the finger depth. Grasp samplers (the planner's shape-based candidates and
perception's antipodal grasps) read this one object."""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import RobotModelError


@dataclasses.dataclass(frozen=True)
class GripperModel:
    """The hand and finger collision spheres in the TCP frame, fingers open at `max_opening`.

    Attributes:
        centres: sphere centres in the TCP frame [m], shape [S, 3]; radii: their radii [m], shape [S].
        max_opening: the finger opening the spheres are at [m]; finger_depth: how far the fingers reach past
            the palm along +z [m] (the deepest an object can go between them).
    """

    centres: np.ndarray
    radii: np.ndarray
    max_opening: float
    finger_depth: float

    @property
    def tip(self) -> float:
        """How far the fingertips reach past the TCP along +z [m]."""
        return float(np.max(self.centres[:, 2] + self.radii))

    @property
    def palm_depth(self) -> float:
        """How far the palm (the hand's spheres between the fingers) is behind the TCP along -z [m]."""
        return self.finger_depth - self.tip

    @property
    def pad_half_width(self) -> float:
        """Half the fingers' extent along the TCP x axis (beside the closing axis) past the palm [m]."""
        past_palm = self.centres[:, 2] + self.radii > -self.palm_depth + 1e-9
        return float(np.max(np.abs(self.centres[past_palm, 0]) + self.radii[past_palm]))

    @classmethod
    def from_robot(cls, robot) -> GripperModel:
        """The hand and finger spheres of `robot.collision` in the TCP frame at `robot.gripper_opening`.

        Args:
            robot: a tiptop_warp.robot.Robot; its hand and finger links must be rigid with the TCP.
        """
        cfg, m = robot.config, robot.collision
        try:
            hand = robot.link_names.index(cfg.hand_link)
            fingers = [robot.link_names.index(name) for name in cfg.finger_links]
        except ValueError:
            raise RobotModelError(f"{robot.name}: hand or finger link missing from the URDF") from None
        if any(link not in m.rigid_with_tcp for link in (hand, *fingers)):
            raise RobotModelError(f"{robot.name}: the hand and fingers must be rigid with the TCP")
        link_pose = robot.fk(np.asarray(cfg.q_home))[0]  # any q: the links are rigid with the TCP
        tcp_from_link = np.linalg.inv(link_pose[robot.tcp_index]) @ link_pose
        sel = np.flatnonzero(np.isin(m.sphere_link, [hand, *fingers]))
        T = tcp_from_link[m.sphere_link[sel]]
        centres = np.einsum("sij,sj->si", T[:, :3, :3], m.sphere_local[sel]) + T[:, :3, 3]
        radii = np.asarray(m.sphere_radius[sel], float)
        top = centres[:, 2] + radii
        palm = float(np.max(top[m.sphere_link[sel] == hand]))
        return cls(centres=centres, radii=radii, max_opening=float(robot.gripper_opening),
                   finger_depth=float(np.max(top)) - palm)
