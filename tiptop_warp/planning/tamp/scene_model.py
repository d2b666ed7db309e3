"""A scene as the particle planner sees it: the fixed world as exact primitives, the movable objects as sphere
sets with their footprints, grasps and support faces, in plain NumPy (built once per problem; the device
tables of one skeleton are made from it by `particles.build_model`)."""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import TiptopError
from tiptop_warp.planning.tamp.grasps import GraspError, GraspSet, GripperModel, merged_candidates
from tiptop_warp.planning.tamp.object_spheres import object_spheres
from tiptop_warp.planning.world import Box, Cylinder, PlanningWorld, Sphere, SphereSet
from tiptop_warp.scene import ObjectSpec, SceneSpec

FOOT_POINTS = 8  # points on a disc's outline


class TampSceneError(TiptopError, ValueError):
    """The scene cannot be planned in (an object with no grasp, a support without a face)."""


@dataclasses.dataclass(frozen=True)
class MovableModel:
    """One movable object: spheres (object frame) [K, 3], [K] [m]; footprint points (object frame) [F, 3] [m];
    below: height of the frame origin above the lowest point [m]; grasps (None: the gripper cannot hold it,
    with the reason in `no_grasp`)."""

    spec: ObjectSpec
    centres: np.ndarray
    radii: np.ndarray
    foot: np.ndarray
    below: float
    grasps: GraspSet | None
    no_grasp: str = ""


@dataclasses.dataclass(frozen=True)
class SupportFace:
    """A face objects are released on: world_from_face (fixed) or object_from_face (movable) [4, 4], half
    extents [m] [2] (a disc: radius in x), round; movable: the supporting object's name or None."""

    frame: np.ndarray
    half: np.ndarray
    round: bool
    movable: str | None


@dataclasses.dataclass(frozen=True)
class TampScene:
    """The scene, split: `movable` in scene order (their index is their row in the kernels' tables)."""

    spec: SceneSpec
    movable: tuple[MovableModel, ...]

    @property
    def movable_names(self) -> tuple[str, ...]:
        return tuple(m.spec.name for m in self.movable)

    def index(self, name: str) -> int:
        return self.movable_names.index(name)

    def fixed_world(self) -> PlanningWorld:
        """The table and the fixed objects, exact."""
        return obstacles(self.spec, {}, include=lambda o: o.static)

    def world_at(self, poses: dict[str, np.ndarray], *, without: tuple[str, ...] = ()) -> PlanningWorld:
        """The table and every object, the movable ones at `poses` (name -> world_from_object), minus `without`."""
        return obstacles(self.spec, poses, include=lambda o: o.name not in without)

    def support(self, name: str) -> SupportFace:
        """The face of `name` ("table" or an object) that released objects rest on."""
        if name == "table":
            t = self.spec.table
            frame = np.eye(4)
            frame[:3, 3] = (*t.centre_xy, t.top_z)
            return SupportFace(frame, 0.5 * np.asarray(t.size[:2]), False, None)
        spec = self.spec.object(name)
        face = spec.support()
        if not face.half_xy.any():
            raise TampSceneError(f"{name!r} ({spec.shape}) has no flat top face to place objects on")
        local = np.eye(4)
        local[2, 3] = face.z
        half = np.array([face.half_xy[0], face.half_xy[0] if face.round else face.half_xy[1]])
        if spec.static:
            return SupportFace(spec.world_from_object @ local, half, face.round, None)
        return SupportFace(local, half, face.round, name)


def obstacles(scene: SceneSpec, poses: dict[str, np.ndarray], *, include=lambda o: True) -> PlanningWorld:
    """The table and the included objects as planning obstacles (boxes and trays as their part boxes, named
    "name" or "name/k"; cylinders and spheres exact), each at poses[name] or its scene pose."""
    out = [Box("table", scene.table.box().pose(), scene.table.size)]
    for spec in scene.objects:
        if not include(spec):
            continue
        T = poses.get(spec.name, spec.world_from_object)
        if spec.shape == "cylinder":
            out.append(Cylinder(spec.name, T, spec.size[0], spec.size[1]))
        elif spec.shape == "sphere":
            out.append(Sphere(spec.name, T[:3, 3], spec.size[0]))
        else:
            parts = spec.parts()
            for k, part in enumerate(parts):
                name = spec.name if len(parts) == 1 else f"{spec.name}/{k}"
                out.append(Box(name, T @ part.pose(), 2 * part.half))
    return PlanningWorld(tuple(out))


def held_sphere_set(model: MovableModel, tcp_from_object: np.ndarray) -> SphereSet:
    """The object's spheres in the TCP frame, for a motion that carries it."""
    c = model.centres @ tcp_from_object[:3, :3].T + tcp_from_object[:3, 3]
    return SphereSet(model.spec.name, c, model.radii)


def footprint(spec: ObjectSpec) -> tuple[np.ndarray, float]:
    """Points of the object's outline seen from above, in its frame [F, 3] (the bottom corners of a box or tray,
    the bottom circle of a cylinder, a sphere's equator), and the height [m] of its frame origin above its
    lowest point, at its scene orientation (placements only turn it about world z, which keeps both)."""
    lo, hi = spec.local_bounds()
    R = spec.world_from_object[:3, :3]
    if spec.shape == "cylinder":
        a = np.linspace(0.0, 2 * np.pi, FOOT_POINTS, endpoint=False)
        ring = np.stack([spec.size[0] * np.cos(a), spec.size[0] * np.sin(a)], 1)
        pts = np.concatenate([np.c_[ring, np.full(FOOT_POINTS, z)] for z in (lo[2], hi[2])])
    elif spec.shape == "sphere":  # its outline from above: the equator
        a = np.linspace(0.0, 2 * np.pi, FOOT_POINTS, endpoint=False)
        return spec.size[0] * np.stack([np.cos(a), np.sin(a), np.zeros(FOOT_POINTS)], 1), float(spec.size[0])
    else:
        pts = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    z = pts @ R[2]
    below = -float(z.min())
    return pts[z <= z.min() + 1e-6], below


def build_scene(scene: SceneSpec, gripper: GripperModel, given_grasps: dict | None = None) -> TampScene:
    """Spheres, footprints and grasps of every movable object; `given_grasps` (name -> grasps.GraspCandidates)
    joins the shape-derived candidates of the objects it names, filtered against their solids
    (grasps.merged_candidates: a mesh or tray keeps its given grasps alone when any survive)."""
    movable = []
    for spec in scene.objects:
        if spec.static:
            continue
        centres, radii = object_spheres(spec)
        foot, below = footprint(spec)
        grasps, why = None, ""
        try:
            grasps = merged_candidates(spec, gripper, (given_grasps or {}).get(spec.name))
        except GraspError as e:  # only an error if a skeleton must move it
            grasps, why = None, str(e)
        movable.append(MovableModel(spec, centres, radii, foot, below, grasps, why))
    return TampScene(scene, tuple(movable))
