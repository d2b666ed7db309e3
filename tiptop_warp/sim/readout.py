"""State, dynamics and contact readouts of a SimWorld, as NumPy arrays (float64)."""

from __future__ import annotations

import numpy as np

from tiptop_warp.errors import SceneError

CONTACT_DISTANCE = 1e-3  # [m] contacts closer than this count as touching


def transform_to_matrix(t: np.ndarray) -> np.ndarray:
    """Newton transform (px, py, pz, qx, qy, qz, qw) -> 4x4 matrix."""
    x, y, z, w = t[3:7] / np.linalg.norm(t[3:7])
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    T[:3, 3] = t[:3]
    return T


class WorldReadout:
    """Readouts shared by SimWorld (a mixin: SimWorld provides the state, model, solver and maps)."""

    def _array(self, name: str) -> np.ndarray:
        if name not in self._cache:
            self._cache[name] = getattr(self._state, name).numpy().astype(np.float64)
        return self._cache[name]

    # ---------------------------------------------------------------- robot
    def q(self) -> np.ndarray:
        """Arm joint positions [rad], shape [7]."""
        return self._array("joint_q")[self.robot.arm_coords].copy()

    def qd(self) -> np.ndarray:
        """Arm joint velocities [rad/s], shape [7]."""
        return self._array("joint_qd")[self.robot.arm_dofs].copy()

    def gripper_width(self) -> float:
        """Measured finger opening [m] (sum of the two finger joints)."""
        return float(self._array("joint_q")[self.robot.finger_coords].sum())

    def gripper_target(self) -> float:
        """Current (rate-limited) finger drive target opening [m]; below the commanded width, even below zero,
        while a close presses on what it holds (SimWorld's force grasp)."""
        return self._grip_target

    def link_pose(self, name: str) -> np.ndarray:
        """world_from_link of a robot link (URDF name), shape [4, 4]."""
        if name not in self.robot.link_bodies:
            raise SceneError(f"no robot link {name!r}; links: {', '.join(self.robot.link_bodies)}")
        return transform_to_matrix(self._array("body_q")[self.robot.link_bodies[name]])

    def tcp_pose(self) -> np.ndarray:
        """world_from_tcp (the config's tcp_link, panda_hand_tcp), shape [4, 4]."""
        return self.link_pose(self.config.tcp_link)

    # ---------------------------------------------------------------- objects
    def _handles(self, name: str):
        if name not in self.objects:
            raise SceneError(f"no object {name!r} in the world; objects: {', '.join(self.objects) or 'none'}")
        return self.objects[name]

    def object_pose(self, name: str) -> np.ndarray:
        """world_from_object, shape [4, 4] (static objects: their spec pose)."""
        h = self._handles(name)
        if h.body < 0:
            return self.scene.object(name).world_from_object.copy()
        return transform_to_matrix(self._array("body_q")[h.body])

    def object_velocity(self, name: str) -> np.ndarray:
        """Linear velocity of the centre of mass [m/s] and angular velocity [rad/s], world frame, shape [6]."""
        h = self._handles(name)
        return np.zeros(6) if h.body < 0 else self._array("body_qd")[h.body].copy()

    def settled_pose(self, name: str) -> np.ndarray:
        """world_from_object at the settled start (the state `reset` returns to), shape [4, 4]."""
        h = self._handles(name)
        if h.body < 0:
            return self.scene.object(name).world_from_object.copy()
        return transform_to_matrix(self.settled_body_q[h.body].astype(np.float64))

    # ---------------------------------------------------------------- dynamics
    def _dynamics(self):
        self.dynamics.update(self._array("joint_q"), self._array("joint_qd"), key=self._revision)
        return self.dynamics

    def mass_matrix(self) -> np.ndarray:
        """Arm joint-space inertia at the current state, armature included [kg m^2], shape [7, 7]."""
        return self._dynamics().mass_matrix()

    def bias_forces(self) -> np.ndarray:
        """Gravity + Coriolis/centrifugal joint torques at the current state [N m], shape [7]: applying them
        alone keeps the arm's velocity constant (no contacts)."""
        return self._dynamics().bias_forces()

    def gravity_forces(self) -> np.ndarray:
        """Gravity joint torques at the current configuration [N m], shape [7]."""
        return self._dynamics().gravity_forces()

    # ---------------------------------------------------------------- contacts
    def contacts(self) -> list[tuple[str, str, float]]:
        """Active contacts of the last step as (owner, owner, signed distance [m]) (owners as shape_owner)."""
        if self._on_cpu:
            d = self.solver.mj_data
            geoms = [c.geom for c in d.contact[: d.ncon]]
            dist = [float(c.dist) for c in d.contact[: d.ncon]]
        else:
            c = self.solver.mjw_data.contact
            n = int(self.solver.mjw_data.nacon.numpy()[0])
            geoms, dist = c.geom.numpy()[:n], c.dist.numpy()[:n].tolist()
        return [(self._geom_owner.get(int(g[0]), ""), self._geom_owner.get(int(g[1]), ""), d)
                for g, d in zip(geoms, dist)]

    def touching(self, name: str) -> set[str]:
        """Owners (objects, "table", robot links) within CONTACT_DISTANCE of `name` in the last step."""
        out = set()
        for a, b, dist in self.contacts():
            if dist > CONTACT_DISTANCE:
                continue
            if a == name:
                out.add(b)
            elif b == name:
                out.add(a)
        return out
