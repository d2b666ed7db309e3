"""The Franka Panda in a Newton ModelBuilder: URDF import, torque-controlled arm, position-driven fingers."""

from __future__ import annotations

import dataclasses

import newton
import numpy as np
import warp as wp

from tiptop_warp.errors import SceneError
from tiptop_warp.robot.config import RobotConfig
from tiptop_warp.sim.assembly import set_condim

ARM_ARMATURE = 0.1  # [kg m^2] rotor inertia added to each arm joint (steadies explicit torque control)
FINGER_KE = 400.0  # [N/m] finger position-drive stiffness
FINGER_KD = 10.0  # [N s/m] finger position-drive damping
FINGER_FORCE_LIMIT = 35.0  # [N] per finger (the Franka Hand's 70 N continuous grip force for both)
# The fingers' contacts have torsional friction (MuJoCo condim 4; Newton's default coefficient, 5 mm): a pad
# presses an area, not a point, so what it pinches does not spin freely about the closing axis (a held ball
# spun during the carry and rolled away when set down; a can pivoted 20 degrees in the hand).
FINGER_CONDIM = 4


@dataclasses.dataclass(frozen=True)
class FrankaIndices:
    """Where the robot lives in the Newton model.

    Attributes:
        arm_coords / arm_dofs: joint_q / joint_qd indices of the arm joints, shape [7].
        finger_coords / finger_dofs: joint_q / joint_qd indices of the finger joints, shape [2].
        link_bodies: link name -> body index (URDF names, without the importer's prefix).
    """

    arm_coords: np.ndarray
    arm_dofs: np.ndarray
    finger_coords: np.ndarray
    finger_dofs: np.ndarray
    link_bodies: dict[str, int]


def _short(label: str) -> str:
    return label.rsplit("/", 1)[-1]


def resolved_urdf(config: RobotConfig) -> str:
    """The robot's URDF as an XML string with package:// mesh paths made absolute via config.package_dirs.

    (Newton resolves package:// itself only with resolve-robotics-uri-py, or by guessing the package root
    from the URDF's folder names; this makes the mapping explicit.)
    """
    try:
        with open(config.urdf_path) as f:
            xml = f.read()
    except OSError as e:
        raise SceneError(f"robot {config.name!r}: cannot read URDF {config.urdf_path}: {e}") from None
    for package, root in config.package_dirs.items():
        xml = xml.replace(f"package://{package}/", root.rstrip("/") + "/")
    if "package://" in xml:
        raise SceneError(f"robot {config.name!r}: URDF {config.urdf_path} names packages outside "
                         f"{sorted(config.package_dirs)}")
    return xml


def add_franka(builder: newton.ModelBuilder, config: RobotConfig, q0: np.ndarray,
               gripper_opening: float) -> FrankaIndices:
    """Import the robot's URDF with its base fixed at the world origin and set up its drives.

    Arm joints get JointTargetMode.EFFORT (torques through control.joint_f) and ARM_ARMATURE; finger joints
    get stiff position drives. Self-collisions are off (the planner keeps the arm clear of itself).

    Args:
        builder: the builder to add to (SolverMuJoCo's custom attributes registered).
        config: the robot's planning config (urdf_path, joint names, limits).
        q0: initial arm configuration [rad], shape [7]; gripper_opening: initial finger opening [m].
    """
    first_joint, first_body = builder.joint_count, builder.body_count
    builder.add_urdf(resolved_urdf(config), xform=wp.transform((0.0, 0.0, 0.0), wp.quat_identity()),
                     floating=False, enable_self_collisions=False)
    joints = {_short(builder.joint_label[j]): j for j in range(first_joint, builder.joint_count)}
    missing = [n for n in (*config.arm_joints, *config.finger_joints) if n not in joints]
    if missing:
        raise SceneError(f"robot {config.name!r}: joints {missing} are not in {config.urdf_path}")
    arm = [joints[n] for n in config.arm_joints]
    fingers = [joints[n] for n in config.finger_joints]
    idx = FrankaIndices(
        arm_coords=np.array([builder.joint_q_start[j] for j in arm]),
        arm_dofs=np.array([builder.joint_qd_start[j] for j in arm]),
        finger_coords=np.array([builder.joint_q_start[j] for j in fingers]),
        finger_dofs=np.array([builder.joint_qd_start[j] for j in fingers]),
        link_bodies={_short(builder.body_label[b]): b for b in range(first_body, builder.body_count)})
    for k, d in enumerate(idx.arm_dofs):
        builder.joint_target_mode[d] = int(newton.JointTargetMode.EFFORT)
        builder.joint_target_ke[d] = 0.0
        builder.joint_target_kd[d] = 0.0
        builder.joint_armature[d] = ARM_ARMATURE
        builder.joint_effort_limit[d] = float(config.limits.torque[k])
        builder.joint_q[idx.arm_coords[k]] = float(q0[k])
    _finger_torsion(builder, [idx.link_bodies[n] for n in config.finger_links])
    for c, d in zip(idx.finger_coords, idx.finger_dofs):
        builder.joint_target_mode[d] = int(newton.JointTargetMode.POSITION)
        builder.joint_target_ke[d] = FINGER_KE
        builder.joint_target_kd[d] = FINGER_KD
        builder.joint_effort_limit[d] = FINGER_FORCE_LIMIT
        builder.joint_q[c] = 0.5 * gripper_opening
        builder.joint_target_q[c] = 0.5 * gripper_opening
    return idx


def _finger_torsion(builder: newton.ModelBuilder, bodies: list[int]) -> None:
    """Give every collision shape of the finger bodies FINGER_CONDIM."""
    set_condim(builder, [k for k, body in enumerate(builder.shape_body) if body in bodies], FINGER_CONDIM)
