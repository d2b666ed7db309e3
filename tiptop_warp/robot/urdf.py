"""A small URDF reader: the kinematic tree and the collision geometry, nothing else.

We parse URDF ourselves (rather than through Newton or pytorch-kinematics) so that planning never imports
the simulator and the kinematic data we hand to the Warp kernels is plain NumPy.
"""

from __future__ import annotations

import dataclasses
import os
import xml.etree.ElementTree as ET

import numpy as np

from tiptop_warp.errors import RobotModelError

JOINT_FIXED = 0
JOINT_REVOLUTE = 1
JOINT_PRISMATIC = 2
_JOINT_TYPES = {"fixed": JOINT_FIXED, "revolute": JOINT_REVOLUTE, "continuous": JOINT_REVOLUTE,
                "prismatic": JOINT_PRISMATIC}


@dataclasses.dataclass(frozen=True)
class Geometry:
    """One `<collision>` or `<visual>` element of a link.

    Attributes:
        kind: "mesh", "box", "sphere" or "cylinder".
        link_from_geom: pose of the geometry in the link frame, shape [4, 4].
        mesh_path: absolute path of the mesh file (kind "mesh").
        size: box full extents [m] (3,), sphere radius (1,), cylinder radius and length (2,).
    """

    kind: str
    link_from_geom: np.ndarray
    mesh_path: str | None = None
    size: np.ndarray | None = None


@dataclasses.dataclass(frozen=True)
class KinematicTree:
    """Links in topological order (every parent before its children).

    Attributes:
        link_names: link names, length L.
        parent: parent link index per link, -1 for the root, shape [L].
        parent_from_joint: fixed transform from the parent link frame to the joint frame, shape [L, 4, 4].
        joint_type: JOINT_FIXED / JOINT_REVOLUTE / JOINT_PRISMATIC of the joint above each link, shape [L].
        joint_axis: joint axis in the joint frame (unit), shape [L, 3].
        joint_names: name of the joint above each link ("" for the root), length L.
        joint_lower, joint_upper: URDF position limits [rad or m], shape [L] (0 for fixed joints).
        collisions: collision geometry per link; visuals: visual geometry per link.
    """

    link_names: list[str]
    parent: np.ndarray
    parent_from_joint: np.ndarray
    joint_type: np.ndarray
    joint_axis: np.ndarray
    joint_names: list[str]
    joint_lower: np.ndarray
    joint_upper: np.ndarray
    collisions: dict[str, list[Geometry]]
    visuals: dict[str, list[Geometry]]

    def link_index(self, name: str) -> int:
        try:
            return self.link_names.index(name)
        except ValueError:
            raise RobotModelError(f"unknown link {name!r}; links are {self.link_names}") from None


def rpy_xyz_matrix(rpy, xyz) -> np.ndarray:
    """Homogeneous transform of a URDF `<origin>`: R = Rz(yaw) Ry(pitch) Rx(roll), shape [4, 4]."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    T = np.eye(4)
    T[:3, :3] = [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                 [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                 [-sp, cp * sr, cp * cr]]
    T[:3, 3] = xyz
    return T


def _origin(elem) -> np.ndarray:
    o = elem.find("origin") if elem is not None else None
    if o is None:
        return np.eye(4)
    rpy = [float(v) for v in o.get("rpy", "0 0 0").split()]
    xyz = [float(v) for v in o.get("xyz", "0 0 0").split()]
    return rpy_xyz_matrix(rpy, xyz)


def _geometry(elem, resolve) -> Geometry | None:
    geom = elem.find("geometry")
    if geom is None or len(geom) == 0:
        return None
    g = geom[0]
    T = _origin(elem)
    if g.tag == "mesh":
        return Geometry("mesh", T, mesh_path=resolve(g.get("filename")))
    if g.tag == "box":
        return Geometry("box", T, size=np.array([float(v) for v in g.get("size").split()]))
    if g.tag == "sphere":
        return Geometry("sphere", T, size=np.array([float(g.get("radius"))]))
    if g.tag == "cylinder":
        return Geometry("cylinder", T, size=np.array([float(g.get("radius")), float(g.get("length"))]))
    raise RobotModelError(f"unsupported collision geometry <{g.tag}>")


def parse_urdf(path: str, package_dirs: dict[str, str]) -> KinematicTree:
    """Read a URDF file.

    Args:
        path: the URDF file.
        package_dirs: `package://NAME/...` resolves to `package_dirs[NAME]/...`.
    """
    if not os.path.isfile(path):
        raise RobotModelError(f"URDF file not found: {path}")

    def resolve(uri: str) -> str:
        if uri.startswith("package://"):
            pkg, _, rest = uri[len("package://"):].partition("/")
            if pkg not in package_dirs:
                raise RobotModelError(f"cannot resolve {uri}: no directory given for package {pkg!r}")
            return os.path.join(package_dirs[pkg], rest)
        return uri if os.path.isabs(uri) else os.path.join(os.path.dirname(path), uri)

    root = ET.parse(path).getroot()
    links = {l.get("name"): l for l in root.findall("link")}
    joints = {j.find("child").get("link"): j for j in root.findall("joint")}
    roots = [n for n in links if n not in joints]
    if len(roots) != 1:
        raise RobotModelError(f"URDF {path} must have exactly one root link, found {roots}")
    children: dict[str, list[str]] = {}
    for child, j in joints.items():
        children.setdefault(j.find("parent").get("link"), []).append(child)

    order, stack = [], [roots[0]]
    while stack:  # depth-first, children in file order
        name = stack.pop()
        order.append(name)
        stack.extend(reversed(children.get(name, [])))

    L = len(order)
    parent = np.full(L, -1, np.int32)
    parent_from_joint = np.tile(np.eye(4), (L, 1, 1))
    joint_type = np.zeros(L, np.int32)
    joint_axis = np.tile(np.array([0.0, 0.0, 1.0]), (L, 1))
    joint_names = [""] * L
    lower, upper = np.zeros(L), np.zeros(L)
    for i, name in enumerate(order):
        j = joints.get(name)
        if j is None:
            continue
        jt = j.get("type")
        if jt not in _JOINT_TYPES:
            raise RobotModelError(f"joint {j.get('name')!r} has unsupported type {jt!r}")
        parent[i] = order.index(j.find("parent").get("link"))
        parent_from_joint[i] = _origin(j)
        joint_type[i] = _JOINT_TYPES[jt]
        joint_names[i] = j.get("name")
        ax = j.find("axis")
        if ax is not None:
            a = np.array([float(v) for v in ax.get("xyz").split()])
            joint_axis[i] = a / np.linalg.norm(a)
        lim = j.find("limit")
        if lim is not None and jt != "continuous":
            lower[i], upper[i] = float(lim.get("lower", 0.0)), float(lim.get("upper", 0.0))
        elif jt == "continuous":
            lower[i], upper[i] = -np.inf, np.inf

    def geometries(link: str, tag: str) -> list[Geometry]:
        return [g for g in (_geometry(e, resolve) for e in links[link].findall(tag)) if g is not None]

    return KinematicTree(order, parent, parent_from_joint, joint_type, joint_axis, joint_names, lower, upper,
                         collisions={n: geometries(n, "collision") for n in order},
                         visuals={n: geometries(n, "visual") for n in order})
