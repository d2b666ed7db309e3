"""The scene as perception reports it: the table and the perceived objects, each with its observed points, hull,
attributes, grasps and the ObjectSpec the planner plans with (a fitted primitive, a tray, or the hull as a mesh).

`SceneModel.scene_spec()` is the SceneSpec the planner reads; it is what `known` mode would give if perception
were perfect, so switching modes changes only what is measured.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import os
import tempfile

import numpy as np

from tiptop_warp.errors import SceneError
from tiptop_warp.perception.types import Attributes, Grasps, PerceptionError, ShapeFit, TablePlane
from tiptop_warp.scene import ObjectSpec, SceneSpec, TableSpec, meshes
from tiptop_warp.scene import geometry as geo
from tiptop_warp.scene.specs import TRAY_WALL

TABLE_THICKNESS = 0.04  # [m] of the perceived table slab (only its top face is seen)
TABLE_MARGIN = 0.03  # [m] the perceived table reaches this far past its inliers and the objects' footprints
PERCEIVED_MASS = 0.1  # [kg] perception does not weigh objects; the planner does not read masses
MAX_SHRINK = 0.3  # at most this share of a size is given up to separate two overlapping fits
MESH_DIR = os.path.join(tempfile.gettempdir(), "tiptop_warp_meshes")  # hull files of "other" objects


class SceneModelError(PerceptionError):
    """The perceived objects do not make a consistent scene (fits that overlap beyond repair)."""


@dataclasses.dataclass(frozen=True, eq=False)
class PerceivedObject:
    """One object as perceived.

    Attributes:
        name: unique, from its description ("red_box", "grey_container_2"; a `known` object keeps its own).
        attributes: what grounding reads. spec: the planner's model of it (world pose, shape, size).
        points: observed world points [m] [N, 3] (empty in `known` mode without ground truth);
        pixels: their flat left-image indices [N]. fit: the shape fit (None in `known` mode).
        grasps: perceived grasps, world frame (None: the planner derives them from `spec`'s shape).
    """

    name: str
    attributes: Attributes
    spec: ObjectSpec
    points: np.ndarray
    pixels: np.ndarray
    fit: ShapeFit | None = None
    grasps: Grasps | None = None

    @property
    def centre(self) -> np.ndarray:
        """Centre of the planner model's world bounding box [m] (3,)."""
        return spec_centre(self.spec)


@dataclasses.dataclass(frozen=True, eq=False)
class SceneModel:
    """The perceived table and objects, and the arm configuration they were seen from (q0 [rad] [dof])."""

    table: TableSpec
    objects: tuple[PerceivedObject, ...]
    q0: np.ndarray

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(o.name for o in self.objects)

    def object(self, name: str) -> PerceivedObject:
        for o in self.objects:
            if o.name == name:
                return o
        raise SceneError(f"no perceived object {name!r}; perceived: {', '.join(self.names) or 'none'}")

    @functools.cached_property
    def _spec(self) -> SceneSpec:
        try:
            return SceneSpec(self.table, tuple(o.spec for o in self.objects), robot_q0=self.q0)
        except SceneError as e:
            raise SceneModelError(f"the perceived objects do not form a valid scene: {e}") from None

    def scene_spec(self) -> SceneSpec:
        """The scene the planner plans in (SceneModelError when the perceived layout is inconsistent)."""
        return self._spec


def spec_centre(spec: ObjectSpec) -> np.ndarray:
    """Centre of the object's world bounding box [m] (3,)."""
    corners = np.concatenate([p.corners() for p in spec.world_parts()])
    return 0.5 * (corners.min(axis=0) + corners.max(axis=0))


# ---------------------------------------------------------------- from fits to the planner's specs
def spec_from_fit(name: str, fit: ShapeFit, attributes: Attributes, table_top: float,
                  support_margin: float = 0.0) -> ObjectSpec:
    """The planner's ObjectSpec of a fitted object: resting on the table top (its bottom at `table_top` [m]),
    a tray when it is a flat container (narrowed by `support_margin` [m] a side: stereo widens an object's
    outline by the table texture it drags along, and a placement planned near the rim of a too-wide tray lands
    on the real rim), a box / cylinder / sphere as fitted, otherwise its hull as a mesh."""
    T = np.array(fit.world_from_object, dtype=float)
    options = dict(mass=PERCEIVED_MASS, colour=tuple(float(c) for c in attributes.rgb),
                   category=attributes.category or attributes.describe().split(" ", 1)[1])
    if fit.kind == "other":
        path, lo, hi = _mesh_file(fit.mesh, T)
        spec = ObjectSpec(name, "mesh", (), T, mesh_path=path, **options)
        T[2, 3] += table_top - (T @ np.r_[0.0, 0.0, lo[2], 1.0])[2]
        return dataclasses.replace(spec, world_from_object=T)
    size = tuple(float(s) for s in fit.size)
    if fit.container and fit.kind == "box":
        inner = 2 * TRAY_WALL + 0.002
        shape, size = "tray", (max(size[0] - 2 * support_margin, inner), max(size[1] - 2 * support_margin, inner),
                               max(size[2], TRAY_WALL + 0.002))
        options |= dict(static=True, is_container=True)
    elif fit.container and fit.kind == "cylinder":  # a round container: a bowl, or a cup when deep
        # no support margin: its circle is fitted to the cells its rim encloses, and placements go on its floor,
        # well inside the rim
        radius = max(size[0], 3 * meshes.WALL)
        floor = radius - meshes.WALL if size[1] > radius else meshes.BOWL_FLOOR * radius
        shape, size = "bowl", (radius, max(size[1], 3 * meshes.WALL), floor)
        options |= dict(static=True, is_container=True)
    else:
        shape = fit.kind
    spec = ObjectSpec(name, shape, size, T, **options)
    lo, _ = spec.local_bounds()
    T[2, 3] = table_top - lo[2] if shape != "sphere" else table_top + size[0]
    T[:3, :3] = _upright(T[:3, :3])
    return dataclasses.replace(spec, world_from_object=T)


def object_specs(names: list[str], fits: list[ShapeFit], attributes: list[Attributes], table_top: float,
                 support_margin: float = 0.0) -> list[ObjectSpec]:
    """The planner's specs of fitted objects: each from `spec_from_fit`, those standing in a container seated on
    its floor (`seat_in_containers`), then overlaps of touching fits removed (`separate`)."""
    return separate(seat_in_containers([spec_from_fit(n, f, a, table_top, support_margin)
                                        for n, f, a in zip(names, fits, attributes)]))


def seat_in_containers(specs: list[ObjectSpec]) -> list[ObjectSpec]:
    """Objects standing in a container, lowered from the table onto its floor: spec_from_fit stands every object on
    the table, but one whose footprint centre lies over a container's support face (`ObjectSpec.support`: a
    tray's base inside its rim, a bowl's floor) stands on that face. Its top is what was seen: a box or cylinder
    loses the face's height from its own, a ball or a mesh is raised by it. The planner then reads it as resting
    on the container (planning.tamp.footprints.initial_supports) and moves it to free the container's floor."""
    containers = [c for c in specs if c.is_container]
    out = []
    for spec in specs:
        face_z = None if spec.is_container else _floor_under(spec, containers)
        out.append(spec if face_z is None else _raised(spec, face_z))
    return out


def _floor_under(spec: ObjectSpec, containers: list[ObjectSpec]) -> float | None:
    """World height [m] of the container support face under `spec`'s footprint centre, or None."""
    centre = spec_centre(spec)
    for c in containers:
        face = c.support()
        x, y, _, _ = np.linalg.solve(c.world_from_object, [centre[0], centre[1], 0.0, 1.0])
        inside = np.hypot(x, y) <= face.half_xy[0] if face.round else bool(np.all(np.abs([x, y]) <= face.half_xy))
        if inside:
            return float((c.world_from_object @ [0.0, 0.0, face.z, 1.0])[2])
    return None


def _raised(spec: ObjectSpec, face_z: float) -> ObjectSpec:
    """`spec` with its bottom at `face_z` [m] and its top where it was (a ball or mesh keeps its size)."""
    corners = np.concatenate([p.corners() for p in spec.world_parts()])
    lift = face_z - float(corners[:, 2].min())
    if lift <= 0.0:
        return spec
    T = np.array(spec.world_from_object, float)
    if spec.shape in ("box", "cylinder"):
        height = spec.size[-1]
        size = (*spec.size[:-1], max(height - lift, 0.5 * height))
        T[2, 3] += lift + 0.5 * (size[-1] - height)  # the bottom to the face, the top kept
        return dataclasses.replace(spec, size=size, world_from_object=T)
    T[2, 3] += lift
    return dataclasses.replace(spec, world_from_object=T)


def _upright(R: np.ndarray) -> np.ndarray:
    """The yaw of R about world z, as a rotation (fits stand upright on the table)."""
    yaw = np.arctan2(R[1, 0], R[0, 0])
    return geo.pose_xyz_yaw(0.0, 0.0, 0.0, yaw)[:3, :3]


def _mesh_file(mesh, world_from_object: np.ndarray) -> tuple[str, np.ndarray, np.ndarray]:
    """Write the world-frame hull `mesh` in the object frame to a content-named STL; (path, lo, hi)."""
    local = mesh.copy()
    local.apply_transform(np.linalg.inv(world_from_object))
    data = local.export(file_type="stl")
    os.makedirs(MESH_DIR, exist_ok=True)
    path = os.path.join(MESH_DIR, hashlib.sha1(data).hexdigest()[:20] + ".stl")
    if not os.path.isfile(path):
        tmp = f"{path}.{os.getpid()}.tmp"
        with open(tmp, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    return path, local.bounds[0], local.bounds[1]


def table_spec(plane: TablePlane, specs: list[ObjectSpec]) -> TableSpec:
    """The table slab under the plane's inliers and every object's footprint, TABLE_MARGIN wider."""
    lo, hi = np.asarray(plane.lo, float), np.asarray(plane.hi, float)
    for s in specs:
        corners = np.concatenate([p.corners() for p in s.world_parts()])
        lo, hi = np.minimum(lo, corners[:, :2].min(axis=0)), np.maximum(hi, corners[:, :2].max(axis=0))
    lo, hi = lo - TABLE_MARGIN, hi + TABLE_MARGIN
    return TableSpec(size=(*(hi - lo), TABLE_THICKNESS), top_z=float(plane.height), centre_xy=tuple(0.5 * (lo + hi)),
                     texture="", colour=(0.6, 0.6, 0.6))


def separate(specs: list[ObjectSpec]) -> list[ObjectSpec]:
    """Shrink the horizontal sizes of fits that interpenetrate (noisy fits of touching objects) until none
    overlaps by more than geometry.OVERLAP_TOLERANCE; SceneModelError if that would take more than MAX_SHRINK."""
    specs = list(specs)
    original = {s.name: s for s in specs}
    for _ in range(20):
        worst = 0.0
        for i in range(len(specs)):
            for j in range(i + 1, len(specs)):
                depth = max(geo.overlap_depth(a, b) for a in specs[i].world_parts() for b in specs[j].world_parts())
                if depth > 0.5 * geo.OVERLAP_TOLERANCE:
                    worst = max(worst, depth)
                    specs[i], specs[j] = _shrunk(specs[i], 0.5 * depth + 5e-4), _shrunk(specs[j], 0.5 * depth + 5e-4)
        if worst == 0.0:
            break
    for s in specs:
        if _shrink_share(original[s.name], s) > MAX_SHRINK:
            raise SceneModelError(f"perceived objects overlap: {s.name!r} would have to shrink by more than "
                                  f"{MAX_SHRINK:.0%} to clear its neighbours (two objects seen as one?)")
    return specs


def _shrunk(spec: ObjectSpec, by: float) -> ObjectSpec:
    """`spec` with its horizontal extent reduced by `by` [m] a side (boxes, trays, cylinders; others as they are)."""
    if spec.shape in ("box", "tray"):
        least = 2 * TRAY_WALL + 0.002 if spec.shape == "tray" else 1e-3  # a tray keeps room inside its walls
        size = (max(spec.size[0] - 2 * by, least), max(spec.size[1] - 2 * by, least), spec.size[2])
    elif spec.shape == "cylinder":
        size = (max(spec.size[0] - by, 1e-3), spec.size[1])
    elif spec.shape == "bowl":
        radius = max(spec.size[0] - by, 3 * meshes.WALL)
        size = (radius, spec.size[1], min(spec.size[2], radius - meshes.WALL))
    else:
        return spec
    return dataclasses.replace(spec, size=size)


def _shrink_share(before: ObjectSpec, after: ObjectSpec) -> float:
    if not before.size:
        return 0.0
    return float(max(1.0 - a / b for a, b in zip(after.size, before.size)))


def unique_names(labels: list[str]) -> list[str]:
    """Labels made unique: a label used once stays, repeated ones are numbered _1, _2, ... in order."""
    counts = {label: labels.count(label) for label in labels}
    seen: dict[str, int] = {}
    out = []
    for label in labels:
        if counts[label] == 1:
            out.append(label)
        else:
            seen[label] = seen.get(label, 0) + 1
            out.append(f"{label}_{seen[label]}")
    return out
