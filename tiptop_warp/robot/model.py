"""The planning model of a robot: kinematic tree, limits and sphere model on a Warp device.

NumPy in, NumPy out. Every public method validates its inputs and raises `InputError` /
`JointLimitError` naming the problem; the kernels behind it are in kernels/kinematics.py and kernels/ik.py.
"""

from __future__ import annotations

import typing

import numpy as np
import warp as wp

from tiptop_warp.errors import InputError, JointLimitError, RobotModelError, short
from tiptop_warp.kernels import collision as col
from tiptop_warp.kernels import ik as ik_kernels
from tiptop_warp.kernels import kinematics as kin
from tiptop_warp.kernels import poses
from tiptop_warp.robot.collision_model import CollisionModel
from tiptop_warp.robot.config import RobotConfig, load_config
from tiptop_warp.robot.urdf import KinematicTree, parse_urdf

LIMIT_TOLERANCE = 1e-6  # [rad] slack on position limits before a configuration counts as outside them


class IKResult(typing.NamedTuple):
    """Batched IK answer; unpacks as (q, success, pos_err, rot_err).

    Attributes:
        q: best configuration per target, shape [N, dof] [rad] (within limits).
        success: whether it meets both tolerances, shape [N].
        pos_err: TCP position error [m], shape [N]; rot_err: TCP rotation error [rad], shape [N].
    """

    q: np.ndarray
    success: np.ndarray
    pos_err: np.ndarray
    rot_err: np.ndarray


class Robot:
    """A robot's planning model. Build it with `load_robot`.

    Attributes:
        name: robot name (folder under robots/); config: the parsed robot.toml; tree: the URDF tree.
        dof: number of actuated arm joints; joint_names: their names; joint_limits: JointLimits.
        link_names: links in FK output order; tcp_index: index of the TCP link among them.
        tcp_chain: the base-to-TCP chain folded onto its actuated joints (kernels.kinematics.FoldedChain),
            at the current gripper opening; host forward kinematics and the IK kernel use it.
        q_index: column of q of each link's joint, -1 where it is not actuated, int [L].
        collision: the one collision model (collision_model.CollisionModel) the checker, trajopt and IK read.
        sphere_link_index [S], sphere_local [S, 3] (link frame) [m], sphere_radius [S] [m]: its spheres (sorted
            by link); self_collision_pairs: its self-collision sphere pairs, shape [K, 2].
        device: the Warp device the kernels run on.
    """

    def __init__(self, config: RobotConfig, device: str = "cpu"):
        self.config = config
        self.name = config.name
        self.device = _check_device(device)
        self.tree: KinematicTree = parse_urdf(config.urdf_path, config.package_dirs)
        self.joint_names = list(config.arm_joints)
        self.dof = len(self.joint_names)
        self.joint_limits = config.limits
        self.link_names = list(self.tree.link_names)
        self.tcp_index = self.tree.link_index(config.tcp_link)
        self.q_index = self._actuated_columns()
        self._build_collision_model()
        self._gripper_opening = config.gripper_default_opening
        self.arrays = self._device_arrays()
        self._fold_tcp_chain()

    # ---------------------------------------------------------------- construction
    def _actuated_columns(self) -> np.ndarray:
        q_index = np.full(len(self.link_names), -1, np.int32)
        for column, name in enumerate(self.joint_names):
            if name not in self.tree.joint_names:
                raise RobotModelError(f"{self.name}: arm joint {name!r} is not in the URDF")
            q_index[self.tree.joint_names.index(name)] = column
        return q_index

    def _build_collision_model(self) -> None:
        """The one collision model (collision_model.CollisionModel) and the sphere views kept on the robot."""
        self.collision = CollisionModel.build(self.tree, self.config.spheres_path, q_index=self.q_index,
                                              tcp_index=self.tcp_index, device=self.device)
        m = self.collision
        self.sphere_link_index, self.sphere_local, self.sphere_radius = m.sphere_link, m.sphere_local, m.sphere_radius
        self.self_collision_pairs = m.self_sphere_pairs
        self.self_collision_pairs_wp = m.self_sphere_pairs_wp

    def joint_fixed_values(self) -> np.ndarray:
        """Value [m or rad] of every link's joint where it is not actuated (the fingers at half the opening),
        zero elsewhere, shape [L]."""
        values = np.zeros(len(self.link_names))
        for name in self.config.finger_joints:  # each finger travels half the opening
            values[self.tree.joint_names.index(name)] = 0.5 * self._gripper_opening
        return values

    def _device_arrays(self) -> kin.KinematicArrays:
        t, d = self.tree, self.device
        return kin.KinematicArrays(
            link_parent=wp.array(t.parent, dtype=int, device=d),
            link_parent_from_joint=wp.array([poses.matrix_to_transform(T) for T in t.parent_from_joint],
                                            dtype=wp.transform, device=d),
            link_joint_type=wp.array(t.joint_type, dtype=int, device=d),
            link_joint_axis=wp.array(t.joint_axis.astype(np.float32), dtype=wp.vec3, device=d),
            link_q_index=wp.array(self.q_index, dtype=int, device=d),
            link_q_fixed=wp.array(self.joint_fixed_values().astype(np.float32), dtype=float, device=d),
            sphere_link=self.collision.sphere_link_wp,  # the collision model's own device arrays
            sphere_local=self.collision.spheres.local,
            sphere_radius=self.collision.spheres.radius,
            base_pose=wp.transform_identity(),
            device=d,
        )

    def _fold_tcp_chain(self) -> None:
        """`tcp_chain` (the base-to-TCP chain folded onto its actuated joints, finger values included) and the
        IK kernel's device copy of it; again whenever the gripper opening changes."""
        t = self.tree
        self.tcp_chain = kin.fold_chain(self._chain_to(self.tcp_index), np.asarray(t.parent_from_joint),
                                        t.joint_type, t.joint_axis, self.q_index, self.joint_fixed_values())
        try:
            self._ik_chain = ik_kernels.joint_chain(self.tcp_chain, self.dof, self.device)
        except ValueError as e:
            raise RobotModelError(f"{self.name}: {e} (arm_joints must list the TCP chain base first)") from None

    def _chain_to(self, link: int) -> np.ndarray:
        chain = []
        while link >= 0:
            chain.append(link)
            link = int(self.tree.parent[link])
        return np.asarray(chain[::-1], np.int32)

    # ---------------------------------------------------------------- gripper
    @property
    def gripper_opening(self) -> float:
        """Finger opening [m] the planning model assumes (both fingers together)."""
        return self._gripper_opening

    def set_gripper_opening(self, width: float) -> None:
        """Set the opening [m] in [0, max_opening] used by fk / spheres (the fingers' joint values)."""
        if not np.isfinite(width) or not 0.0 <= width <= self.config.gripper_max_opening:
            raise InputError(f"gripper opening {width} m is outside [0, {self.config.gripper_max_opening}] m")
        self._gripper_opening = float(width)
        self.arrays.link_q_fixed.assign(self.joint_fixed_values().astype(np.float32))
        self._fold_tcp_chain()

    # ---------------------------------------------------------------- input checks
    def check_configurations(self, q, *, check_limits: bool = True) -> np.ndarray:
        """Validate joint configurations: (dof,) or (N, dof), finite, inside limits -> float32 [N, dof]."""
        q = _float_array(q, "q")
        if q.ndim == 1:
            q = q[None]
        if q.ndim != 2 or q.shape[1] != self.dof:
            raise InputError(f"q must have shape (N, {self.dof}) or ({self.dof},), got {q.shape}")
        bad = ~np.isfinite(q).all(axis=1)
        if bad.any():
            raise InputError(f"q has NaN or infinite values in rows {np.flatnonzero(bad)[:10].tolist()}")
        if check_limits:
            lo, hi = self.joint_limits.lower - LIMIT_TOLERANCE, self.joint_limits.upper + LIMIT_TOLERANCE
            outside = (q < lo) | (q > hi)
            if outside.any():
                row, col = np.argwhere(outside)[0]
                raise JointLimitError(
                    f"{outside.any(axis=1).sum()} configuration(s) outside the joint limits, first: row {row}, "
                    f"{self.joint_names[col]} = {q[row, col]:.4g} rad not in "
                    f"[{self.joint_limits.lower[col]:.4f}, {self.joint_limits.upper[col]:.4f}]")
        return q.astype(np.float32)

    def within_limits(self, q: np.ndarray) -> np.ndarray:
        """Boolean per configuration [N]: every joint inside its position limits."""
        q = np.atleast_2d(q)
        return ((q >= self.joint_limits.lower - LIMIT_TOLERANCE) & (q <= self.joint_limits.upper + LIMIT_TOLERANCE)).all(1)

    # ---------------------------------------------------------------- kinematics
    def _link_poses_wp(self, q32: np.ndarray) -> wp.array:
        q_wp = wp.array(q32, dtype=float, device=self.device)
        link_pose = wp.empty((q32.shape[0], len(self.link_names)), dtype=wp.transform, device=self.device)
        kin.fk_links(self.arrays, q_wp, link_pose)
        return link_pose

    def fk(self, q, *, check_limits: bool = True) -> np.ndarray:
        """World poses of every link, shape [N, L, 4, 4] (links in `link_names` order), positions [m]."""
        link_pose = self._link_poses_wp(self.check_configurations(q, check_limits=check_limits))
        return poses.transforms_to_matrices(link_pose.numpy().astype(np.float64))

    def tcp_pose(self, q, *, check_limits: bool = True) -> np.ndarray:
        """World pose of the TCP frame, shape [N, 4, 4]."""
        return self.fk(q, check_limits=check_limits)[:, self.tcp_index]

    def spheres(self, q, *, check_limits: bool = True) -> np.ndarray:
        """World collision spheres, shape [N, S, 4]: centre [m] and radius [m]."""
        centres = self._centres_wp(q, check_limits)
        out = np.empty((centres.shape[0], len(self.sphere_radius), 4))
        out[..., :3] = centres.numpy()
        out[..., 3] = self.sphere_radius
        return out

    def _centres_wp(self, q, check_limits: bool) -> wp.array:
        link_pose = self._link_poses_wp(self.check_configurations(q, check_limits=check_limits))
        centres = wp.empty((link_pose.shape[0], len(self.sphere_radius)), dtype=wp.vec3, device=self.device)
        kin.sphere_centres(self.arrays, link_pose, centres)
        return centres

    # ---------------------------------------------------------------- collision
    def world_collision(self, q, world: col.CollisionWorld, *, eta: float = 0.0, check_limits: bool = True):
        """Penetration cost [m] and minimum sphere clearance [m] against a CollisionWorld, shapes [N], [N]."""
        res = col.world_collision(self._centres_wp(q, check_limits), self.arrays.sphere_radius, world, eta=eta)
        return res.cost.numpy(), res.min_clearance.numpy()

    def self_collision(self, q, *, eta: float = 0.0, check_limits: bool = True):
        """Penetration cost [m] and minimum clearance [m] over `self_collision_pairs`, shapes [N], [N]."""
        res = col.self_collision(self._centres_wp(q, check_limits), self.arrays.sphere_radius,
                                 self.self_collision_pairs_wp, eta=eta)
        return res.cost.numpy(), res.min_clearance.numpy()

    # ---------------------------------------------------------------- inverse kinematics
    def ik(self, target_poses, *, seed: int = 0, num_seeds: int = 32, q_init=None, max_iters: int = 100,
           pos_tol: float = 1e-3, rot_tol: float = 1e-2, limit_margin: float = 0.0) -> IKResult:
        """Batched TCP inverse kinematics by damped least squares (Levenberg-Marquardt) in a Warp kernel.

        Args:
            target_poses: world_from_tcp targets, shape [N, 4, 4] or [4, 4].
            seed: random seed of the restarts (same seed, same answer on the CPU).
            num_seeds: restarts per target, uniform within the joint limits.
            q_init: optional start configuration(s) [dof] or [N, dof], used as the first restart; the answer
                among successful restarts is then the one closest to it (every restart runs to its end).
                Without it, all restarts of a target stop as soon as one has converged (on the CPU they run in
                rounds of 4, 8, 16, ... restarts, the next round only for targets still unsolved). Either way a
                restart that stalls (|e|^2 down by < 10 % over 5 iterations) stops early: `kernels/ik.py`.
            max_iters: LM iterations per restart.
            pos_tol [m], rot_tol [rad]: success tolerances.
            limit_margin: keep answers this far [rad] inside the position limits (a controller tracking a
                path that ends exactly on a limit fights the limit's stop).
        """
        T = self._check_targets(target_poses)
        n = T.shape[0]
        for name, value, least in (("seed", seed, 0), ("num_seeds", num_seeds, 1), ("max_iters", max_iters, 1)):
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not least <= value < 2**32:
                raise InputError(f"{name} must be an integer in [{least}, 2**32 - 1], got {short(value)}")
        for name, value in (("pos_tol", pos_tol), ("rot_tol", rot_tol), ("limit_margin", limit_margin)):
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
                raise InputError(f"{name} must be a finite number, got {short(value)}")
        if not (pos_tol > 0 and rot_tol > 0):
            raise InputError(f"pos_tol and rot_tol must be > 0, got {pos_tol}, {rot_tol}")
        lower, upper = self.joint_limits.lower + limit_margin, self.joint_limits.upper - limit_margin
        if not 0.0 <= limit_margin or (lower >= upper).any():
            raise InputError(f"limit_margin {limit_margin} rad must be >= 0 and leave room inside every joint range")
        if q_init is not None:
            q_init = self.check_configurations(q_init)
            if q_init.shape[0] not in (1, n):
                raise InputError(f"q_init must have 1 or {n} rows, got {q_init.shape[0]}")
            q_init = np.broadcast_to(q_init, (n, self.dof))
        targets = wp.array(poses.matrix_to_pose7(T).astype(np.float32), dtype=wp.transform, device=self.device)
        q, success, pos_err, rot_err, _, _ = ik_kernels.solve(
            self.arrays, self._ik_chain, targets,
            lower=lower, upper=upper, q_init=None if q_init is None else np.clip(q_init, lower, upper),
            seed=seed, num_seeds=num_seeds, max_iters=max_iters, pos_tol=pos_tol, rot_tol=rot_tol,
            early_stop=q_init is None)
        return IKResult(q.astype(np.float64), success, pos_err, rot_err)

    def _check_targets(self, target_poses) -> np.ndarray:
        T = _float_array(target_poses, "target_poses").astype(np.float64)
        if T.ndim == 2:
            T = T[None]
        if T.ndim != 3 or T.shape[1:] != (4, 4):
            raise InputError(f"target_poses must have shape (N, 4, 4) or (4, 4), got {T.shape}")
        if T.shape[0] == 0:
            raise InputError("target_poses is empty")
        if not np.isfinite(T).all():
            raise InputError("target_poses has NaN or infinite values")
        R = T[:, :3, :3]
        ortho_err = np.abs(R @ np.swapaxes(R, 1, 2) - np.eye(3)).max(axis=(1, 2))
        bad = (ortho_err > 1e-4) | (np.linalg.det(R) < 0) | (np.abs(T[:, 3] - (0.0, 0.0, 0.0, 1.0)).max(axis=1) > 1e-9)
        if bad.any():
            raise InputError(f"target_poses rows {np.flatnonzero(bad)[:10].tolist()} are not rigid transforms "
                             "(rotation not orthonormal, a reflection, or a bottom row other than [0, 0, 0, 1])")
        return T


def _float_array(x, name: str) -> np.ndarray:
    try:
        a = np.asarray(x)
    except (TypeError, ValueError, OverflowError):  # ragged nesting, objects numpy cannot hold
        raise InputError(f"{name} must be a numeric array of a regular shape") from None
    if a.dtype == object or not (np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.integer)):
        raise InputError(f"{name} must be a numeric array, got dtype {a.dtype}")
    return a


def _check_device(device: str) -> str:
    if device.startswith("cuda") and not wp.is_cuda_available():
        raise InputError(f"device {device!r} requested but no CUDA device is available; use device='cpu'")
    try:
        return str(wp.get_device(device))
    except Exception as e:  # warp raises plain RuntimeError/ValueError for unknown device strings
        raise InputError(f"unknown device {device!r}: {e}") from None


def load_robot(name: str, device: str = "cpu") -> Robot:
    """Build the planning model of robots/NAME on a Warp device ("cpu", or "cuda" when available)."""
    return Robot(load_config(name), device=device)
