"""Per-robot planning configuration (robots/NAME/robot.toml) and where its description files live."""

from __future__ import annotations

import dataclasses
import os
import sys

import numpy as np
import tomllib

import tiptop_warp.robots as _robots_pkg
from tiptop_warp.errors import RobotModelError, UnknownRobotError

ROBOTS_DIR = os.path.dirname(os.path.abspath(_robots_pkg.__file__))


@dataclasses.dataclass(frozen=True)
class JointLimits:
    """Per-joint limits of the actuated joints, each shape [dof].

    Attributes:
        lower, upper: position limits [rad].
        velocity [rad/s], acceleration [rad/s^2], jerk [rad/s^3], torque [N m]: symmetric magnitudes.
    """

    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    jerk: np.ndarray
    torque: np.ndarray


@dataclasses.dataclass(frozen=True)
class CameraMount:
    """A stereo pair rigidly mounted on `ee_link`.

    Attributes:
        ee_link: the link the camera is bolted to.
        ee_from_cam: pose of the left camera's OpenCV optical frame in `ee_link`, shape [4, 4].
        baseline: distance from the left to the right camera along the left camera's +x [m].
        intrinsics: 3x3 pinhole matrix K [px]; width, height: image size [px].
        q_capture: the arm configuration the scene is photographed from [rad] (the camera high over the
            workspace, looking down at it), shape [dof].
    """

    ee_link: str
    ee_from_cam: np.ndarray
    baseline: float
    intrinsics: np.ndarray
    width: int
    height: int
    q_capture: np.ndarray


@dataclasses.dataclass(frozen=True)
class RobotConfig:
    """Everything robots/NAME/robot.toml says, with file paths resolved."""

    name: str
    urdf_path: str
    srdf_path: str
    package_dirs: dict[str, str]
    base_link: str
    tcp_link: str
    arm_joints: list[str]
    q_home: np.ndarray
    limits: JointLimits
    finger_joints: list[str]
    finger_links: list[str]
    hand_link: str
    gripper_max_opening: float
    gripper_default_opening: float
    gripper_max_speed: float
    camera: CameraMount
    kp: np.ndarray
    kd: np.ndarray
    spheres_path: str


def known_robots() -> list[str]:
    """Names of the robots that have a robots/NAME/robot.toml."""
    return sorted(d for d in os.listdir(ROBOTS_DIR) if os.path.isfile(os.path.join(ROBOTS_DIR, d, "robot.toml")))


def package_share_dir(package: str) -> str:
    """The `share/PACKAGE` folder of a cmeel-built PyPI package (e.g. example-robot-data)."""
    for entry in sys.path:
        candidate = os.path.join(entry, "cmeel.prefix", "share", package)
        if os.path.isdir(candidate):
            return candidate
    raise RobotModelError(f"cannot find the {package!r} package's share folder: is the PyPI package "
                          f"{package!r} installed (pip install {package})?")


def _array(section: dict, key: str, n: int | None, where: str) -> np.ndarray:
    if key not in section:
        raise RobotModelError(f"{where}: missing key {key!r}")
    a = np.asarray(section[key], dtype=np.float64)
    if n is not None and a.shape != (n,):
        raise RobotModelError(f"{where}: {key} must have {n} values, got shape {a.shape}")
    return a


def load_config(name: str) -> RobotConfig:
    """Read robots/NAME/robot.toml; unknown names raise UnknownRobotError listing the known ones."""
    path = os.path.join(ROBOTS_DIR, name, "robot.toml")
    if not os.path.isfile(path):
        raise UnknownRobotError(f"unknown robot {name!r}; known robots: {', '.join(known_robots())}")
    with open(path, "rb") as f:
        cfg = tomllib.load(f)
    try:
        urdf, kin, lim, grip, cam, imp = (cfg[k] for k in ("urdf", "kinematics", "limits", "gripper", "camera",
                                                            "impedance"))
        share = package_share_dir(urdf["package"])
        dof = len(kin["arm_joints"])
        limits = JointLimits(*(_array(lim, k, dof, path) for k in ("q_lower", "q_upper", "velocity",
                                                                    "acceleration", "jerk", "torque")))
        K = np.array([[cam["fx"], 0.0, cam["cx"]], [0.0, cam["fy"], cam["cy"]], [0.0, 0.0, 1.0]])
        camera = CameraMount(cam["ee_link"], np.asarray(cam["ee_from_cam"], dtype=np.float64),
                             float(cam["baseline"]), K, int(cam["width"]), int(cam["height"]),
                             _array(cam, "q_capture", dof, path))
        return RobotConfig(
            name=cfg["name"], urdf_path=os.path.join(share, urdf["path"]), srdf_path=os.path.join(share, urdf["srdf"]),
            package_dirs={urdf["package"]: share}, base_link=kin["base_link"], tcp_link=kin["tcp_link"],
            arm_joints=list(kin["arm_joints"]), q_home=_array(kin, "q_home", dof, path), limits=limits,
            finger_joints=list(grip["finger_joints"]), finger_links=list(grip["finger_links"]),
            hand_link=grip["hand_link"], gripper_max_opening=float(grip["max_opening"]),
            gripper_default_opening=float(grip["default_opening"]), gripper_max_speed=float(grip["max_speed"]),
            camera=camera, kp=_array(imp, "kp", dof, path), kd=_array(imp, "kd", dof, path),
            spheres_path=os.path.join(ROBOTS_DIR, name, cfg["collision"]["spheres"]))
    except KeyError as e:
        raise RobotModelError(f"{path}: missing key {e}") from None
