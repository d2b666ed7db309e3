"""The collision world a motion planner sees: obstacle primitives, perceived objects as sphere sets, and an
optional object held by the gripper (a sphere set rigidly attached to the TCP).

Pure data; `collision_world()` turns the obstacles into the device arrays of kernels/collision.py.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import InputError, short
from tiptop_warp.kernels.collision import CollisionWorld
from tiptop_warp.kernels.poses import matrix_to_pose7


def _numbers(values, name: str, what: str) -> np.ndarray:
    """`values` as a float64 array; InputError naming the obstacle for strings, booleans, ragged or non-numeric
    values (numpy would read "0.1" or True as numbers, or raise from deep inside)."""
    raw = np.asarray(values, dtype=object) if not isinstance(values, np.ndarray) else values
    if raw.dtype == object and any(isinstance(v, (str, bytes, bool)) for v in np.ravel(raw)):
        raise InputError(f"obstacle {short(name)}: {what} must be numbers")
    try:
        return np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"obstacle {short(name)}: {what} must be numbers of a regular shape") from None


def _name(name) -> str:
    if not isinstance(name, str) or not name:
        raise InputError(f"obstacle names must be non-empty strings, got {short(name)}")
    return name


def _pose(T, name: str) -> np.ndarray:
    T = _numbers(T, name, "pose")
    if T.shape != (4, 4) or not np.isfinite(T).all():
        raise InputError(f"obstacle {name!r}: pose must be a finite 4x4 matrix, got shape {T.shape}")
    R = T[:3, :3]
    if np.abs(R @ R.T - np.eye(3)).max() > 1e-4 or np.linalg.det(R) < 0 or np.abs(T[3] - (0, 0, 0, 1)).max() > 1e-9:
        raise InputError(f"obstacle {name!r}: pose is not a rigid transform (rotation, bottom row [0, 0, 0, 1])")
    return T


def _positive(values, n: int, name: str, what: str) -> np.ndarray:
    v = _numbers(values, name, what).reshape(-1)
    if v.shape != (n,) or not np.isfinite(v).all() or (v <= 0).any():
        raise InputError(f"obstacle {name!r}: {what} must be {n} positive number(s), got {str(values)[:60]}")
    return v


@dataclasses.dataclass(frozen=True)
class Box:
    """Oriented box: world_from_box pose [4, 4], full extents size [m] (3,)."""

    name: str
    pose: np.ndarray
    size: np.ndarray

    def __post_init__(self):
        _name(self.name)
        object.__setattr__(self, "pose", _pose(self.pose, self.name))
        object.__setattr__(self, "size", _positive(self.size, 3, self.name, "box size"))


@dataclasses.dataclass(frozen=True)
class Sphere:
    """Sphere: centre [m] (3,), radius [m]."""

    name: str
    centre: np.ndarray
    radius: float

    def __post_init__(self):
        _name(self.name)
        c = _numbers(self.centre, self.name, "centre")
        if c.shape != (3,) or not np.isfinite(c).all():
            raise InputError(f"obstacle {self.name!r}: centre must be 3 finite numbers")
        object.__setattr__(self, "centre", c)
        object.__setattr__(self, "radius", float(_positive(self.radius, 1, self.name, "radius")[0]))


@dataclasses.dataclass(frozen=True)
class Cylinder:
    """Cylinder along the local z axis: world_from_cylinder pose [4, 4], radius [m], height [m] (full)."""

    name: str
    pose: np.ndarray
    radius: float
    height: float

    def __post_init__(self):
        _name(self.name)
        object.__setattr__(self, "pose", _pose(self.pose, self.name))
        r, h = _positive([self.radius, self.height], 2, self.name, "cylinder radius and height")
        object.__setattr__(self, "radius", float(r))
        object.__setattr__(self, "height", float(h))


@dataclasses.dataclass(frozen=True)
class SphereSet:
    """An object approximated by spheres (e.g. from perception): centres [m] (K, 3) in the world or, when
    attached, in the TCP frame; radii [m] (K,)."""

    name: str
    centres: np.ndarray
    radii: np.ndarray

    def __post_init__(self):
        _name(self.name)
        c = _numbers(self.centres, self.name, "centres")
        if c.size % 3:
            raise InputError(f"sphere set {self.name!r}: centres must be rows of 3 numbers, got shape {c.shape}")
        c = c.reshape(-1, 3)
        r = _positive(self.radii, len(c), self.name, "sphere radii")
        if len(c) == 0 or not np.isfinite(c).all():
            raise InputError(f"sphere set {self.name!r}: needs at least one finite centre")
        object.__setattr__(self, "centres", c)
        object.__setattr__(self, "radii", r)


Obstacle = Box | Sphere | Cylinder | SphereSet


def box_spheres(name: str, size, frame: np.ndarray | None = None) -> SphereSet:
    """Spheres covering a box of full extents `size` [m]: the box is cut into near-cubic cells and each cell
    gets the sphere through its corners (so the union contains the box). `frame` [4, 4] places the box
    (e.g. tcp_from_object for a held object); the identity by default."""
    size = _positive(size, 3, name, "box size")
    n = np.maximum(1, np.ceil(size / size.min() - 1e-9)).astype(int)
    cell = size / n
    axes = [(np.arange(k) + 0.5) * c - 0.5 * s for k, c, s in zip(n, cell, size)]
    local = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    T = np.eye(4) if frame is None else np.asarray(frame, dtype=np.float64)
    centres = local @ T[:3, :3].T + T[:3, 3]
    return SphereSet(name, centres, np.full(len(centres), 0.5 * np.linalg.norm(cell)))


@dataclasses.dataclass(frozen=True)
class PlanningWorld:
    """Obstacles (world frame) and an optional held object whose spheres are given in the TCP frame."""

    obstacles: tuple[Obstacle, ...] = ()
    attached: SphereSet | None = None

    def __post_init__(self):
        if isinstance(self.obstacles, (str, bytes)) or not isinstance(self.obstacles, (tuple, list)):
            raise InputError(f"obstacles must be a tuple of Box / Sphere / Cylinder / SphereSet, got "
                             f"{type(self.obstacles).__name__}")
        object.__setattr__(self, "obstacles", tuple(self.obstacles))
        for k, o in enumerate(self.obstacles):
            if not isinstance(o, (Box, Sphere, Cylinder, SphereSet)):
                raise InputError(f"obstacle {k} is a {type(o).__name__}, not a Box / Sphere / Cylinder / SphereSet")
        if self.attached is not None and not isinstance(self.attached, SphereSet):
            raise InputError(f"attached must be a SphereSet (spheres in the TCP frame) or None, got "
                             f"{type(self.attached).__name__}")
        names = [o.name for o in self.obstacles]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise InputError(f"obstacle names must be unique, repeated: {sorted(dup)}")

    def with_attached(self, attached: SphereSet | None) -> PlanningWorld:
        return dataclasses.replace(self, attached=attached)

    def without(self, *names: str) -> PlanningWorld:
        """The same world minus the named obstacles (e.g. the object about to be grasped)."""
        unknown = set(names) - {o.name for o in self.obstacles}
        if unknown:
            raise InputError(f"unknown obstacle(s) {sorted(unknown)}; obstacles are {[o.name for o in self.obstacles]}")
        return dataclasses.replace(self, obstacles=tuple(o for o in self.obstacles if o.name not in names))

    def without_object(self, name: str) -> PlanningWorld:
        """Drop obstacle `name` and its parts (obstacles named "name/..."), e.g. the object being carried."""
        keep = tuple(o for o in self.obstacles if o.name != name and not o.name.startswith(name + "/"))
        if len(keep) == len(self.obstacles):
            raise InputError(f"no obstacle {name!r}; obstacles are {[o.name for o in self.obstacles]}")
        return dataclasses.replace(self, obstacles=keep)

    def collision_world(self, device: str = "cpu") -> CollisionWorld:
        """Device arrays for the collision kernels: boxes, spheres (sphere sets as their spheres) and exact
        cylinders. The held object is not included (CollisionChecker attaches it to the TCP)."""
        boxes = [o for o in self.obstacles if isinstance(o, Box)]
        spheres = [(o.centre, o.radius) for o in self.obstacles if isinstance(o, Sphere)]
        for s in (o for o in self.obstacles if isinstance(o, SphereSet)):
            spheres.extend(zip(s.centres, s.radii))
        cylinders = [o for o in self.obstacles if isinstance(o, Cylinder)]
        return CollisionWorld.from_numpy(
            boxes=(matrix_to_pose7(np.array([b.pose for b in boxes]).reshape(-1, 4, 4)),
                   np.array([0.5 * b.size for b in boxes]).reshape(-1, 3)),
            spheres=(np.array([c for c, _ in spheres]).reshape(-1, 3), np.array([r for _, r in spheres])),
            cylinders=(matrix_to_pose7(np.array([c.pose for c in cylinders]).reshape(-1, 4, 4)),
                       np.array([c.radius for c in cylinders]), np.array([0.5 * c.height for c in cylinders])),
            device=device)
