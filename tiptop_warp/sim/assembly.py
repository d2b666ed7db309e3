"""Turn the table and ObjectSpecs of a SceneSpec into Newton bodies and shapes."""

from __future__ import annotations

import dataclasses
import functools
import os

import newton
import numpy as np
import warp as wp

from tiptop_warp.scene import geometry as geo
from tiptop_warp.scene import meshes
from tiptop_warp.scene.specs import CONCAVE, ObjectSpec, TableSpec


@dataclasses.dataclass(frozen=True)
class ObjectHandles:
    """An object in the Newton model: body index (-1 when static) and its shape indices."""

    body: int
    shapes: tuple[int, ...]


def _transform(T: np.ndarray) -> wp.transform:
    q = wp.quat_from_matrix(wp.mat33(*T[:3, :3].ravel().tolist()))
    return wp.transform(wp.vec3(*T[:3, 3].tolist()), q)


def add_table(builder: newton.ModelBuilder, table: TableSpec) -> int:
    """The table slab as a static box shape; returns its shape index."""
    box = table.box()
    cfg = dataclasses.replace(builder.default_shape_cfg, mu=table.friction)
    return builder.add_shape_box(-1, xform=wp.transform(wp.vec3(*box.centre.tolist()), wp.quat_identity()),
                                 hx=float(box.half[0]), hy=float(box.half[1]), hz=float(box.half[2]), cfg=cfg,
                                 color=wp.vec3(*table.colour), label="table")


def _volume(spec: ObjectSpec) -> float:
    if spec.shape == "cylinder":
        return float(np.pi * spec.size[0] ** 2 * spec.size[1])
    if spec.shape == "sphere":
        return float(4.0 / 3.0 * np.pi * spec.size[0] ** 3)
    if spec.shape == "mesh" or spec.shape in CONCAVE:
        return float(sum(p.volume for p in collision_pieces(spec)) * np.prod(spec.mesh_scale))
    return float(sum(np.prod(2.0 * p.half) for p in spec.parts()))


CONVEX_SHARE = 0.97  # a mesh whose volume is at least this share of its hull's is simulated as its hull


def collision_pieces(spec: ObjectSpec) -> tuple:
    """Convex pieces (trimesh, object frame, unscaled) MuJoCo collides for a mesh or a generated concave shape:
    the generated pieces (scene.meshes), a concave mesh file's coacd decomposition, or a convex mesh's hull."""
    if spec.shape in CONCAVE:
        return meshes.shape_pieces(spec.shape, spec.size)
    return _file_pieces(os.path.abspath(spec.mesh_path), os.path.getmtime(spec.mesh_path), spec.name)


@functools.lru_cache(maxsize=32)
def _file_pieces(path: str, mtime: float, owner: str) -> tuple:
    from tiptop_warp.perception.shapes import decompose

    mesh = geo.load_mesh(path, owner)
    hull = mesh.convex_hull
    if not mesh.is_volume or mesh.volume >= CONVEX_SHARE * hull.volume:
        return (hull,)
    return decompose(mesh, threshold=0.05)


def _newton_mesh(mesh) -> newton.Mesh:
    return newton.Mesh(np.asarray(mesh.vertices, np.float32), np.asarray(mesh.faces, np.int32).ravel())


def _add_pieces(builder: newton.ModelBuilder, body: int, spec: ObjectSpec, base: np.ndarray, cfg, colour) -> list:
    """A mesh or concave shape: its convex pieces collide (unseen by cameras), its true mesh is seen (no collision)."""
    scale = wp.vec3(*spec.mesh_scale) if spec.shape == "mesh" else wp.vec3(1.0, 1.0, 1.0)
    visual = meshes.shape_mesh(spec.shape, spec.size) if spec.shape in CONCAVE else geo.load_mesh(spec.mesh_path,
                                                                                                   spec.name)
    hidden = dataclasses.replace(cfg, is_visible=False)
    shapes = [builder.add_shape_convex_hull(body, xform=_transform(base), mesh=_newton_mesh(p), scale=scale, cfg=hidden,
                                            color=colour, label=f"{spec.name}/piece{k}")
              for k, p in enumerate(collision_pieces(spec))]
    seen = dataclasses.replace(cfg, has_shape_collision=False, has_particle_collision=False, density=0.0)
    shapes.append(builder.add_shape_mesh(body, xform=_transform(base), mesh=_newton_mesh(visual), scale=scale,
                                         cfg=seen, color=colour, label=spec.name))
    return shapes


def _set_body_mass(builder: newton.ModelBuilder, body: int, mass: float) -> None:
    """Rescale a body's mass and inertia so that its mass is exactly `mass` [kg]."""
    f = mass / builder.body_mass[body]
    builder.body_mass[body] = mass
    builder.body_inv_mass[body] = 1.0 / mass
    builder.body_inertia[body] = builder.body_inertia[body] * f
    builder.body_inv_inertia[body] = wp.inverse(builder.body_inertia[body])


# Rolling resistance of a ball or fruit on a hard surface, dimensionless (rolling torque / (normal force * radius):
# about 0.01-0.03 for rubber balls and fruit, the contact patch deforms; a tennis ball on a hard court 0.02-0.03).
# MuJoCo's rolling friction is a length, the coefficient times the radius, and acts with condim 6 only; without it
# a sphere set down with a few mm/s never stops rolling, and one on a bowl's flat floor rolls until a wall stops it.
ROLLING_RESISTANCE = 0.02
ROLLING_CONDIM = 6


def set_condim(builder: newton.ModelBuilder, shapes, condim: int) -> None:
    """Give shapes (indices) MuJoCo's contact dimensionality `condim` (SolverMuJoCo's per-shape attribute;
    a builder without SolverMuJoCo's attributes is left as it is)."""
    attr = builder.custom_attributes.get("mujoco:condim")
    if attr is None:
        return
    if attr.values is None:
        attr.values = {}
    for shape in shapes:
        attr.values[int(shape)] = int(condim)


def add_object(builder: newton.ModelBuilder, spec: ObjectSpec) -> ObjectHandles:
    """One object: a free body with its shapes (density from its mass), or static shapes on the world body."""
    cfg = dataclasses.replace(builder.default_shape_cfg, mu=spec.friction,
                              density=spec.mass / _volume(spec) if not spec.static else 0.0)
    pose = _transform(spec.world_from_object)
    if spec.static:
        body, base = -1, spec.world_from_object
    else:
        body, base = builder.add_body(xform=pose, label=spec.name), np.eye(4)
    colour = wp.vec3(*spec.colour)
    shapes = []
    if spec.shape in ("box", "tray"):
        for k, part in enumerate(spec.parts()):
            local = np.eye(4)
            local[:3, 3] = part.centre
            shapes.append(builder.add_shape_box(
                body, xform=_transform(base @ local), hx=float(part.half[0]), hy=float(part.half[1]),
                hz=float(part.half[2]), cfg=cfg, color=colour, label=f"{spec.name}/part{k}"))
    elif spec.shape == "cylinder":
        shapes.append(builder.add_shape_cylinder(body, xform=_transform(base), radius=spec.size[0],
                                                 half_height=0.5 * spec.size[1], cfg=cfg, color=colour,
                                                 label=spec.name))
    elif spec.shape == "sphere":
        rolling = dataclasses.replace(cfg, mu_rolling=ROLLING_RESISTANCE * spec.size[0])
        shapes.append(builder.add_shape_sphere(body, xform=_transform(base), radius=spec.size[0], cfg=rolling,
                                               color=colour, label=spec.name))
        set_condim(builder, shapes[-1:], ROLLING_CONDIM)
    else:
        shapes += _add_pieces(builder, body, spec, base, cfg, colour)
    if body >= 0:
        _set_body_mass(builder, body, spec.mass)
    return ObjectHandles(body, tuple(shapes))
