"""Meshcat HTML replay of an executed episode: the robot and every scene object, animated from a Recording."""

from __future__ import annotations

import contextlib
import io

import meshcat.geometry as mg
import numpy as np
from meshcat.animation import Animation

from tiptop_warp.robot import Robot
from tiptop_warp.scene.builder import SceneSpec
from tiptop_warp.scene.specs import ObjectSpec
from tiptop_warp.viz.meshcat_scene import SceneViewer


def _rgb(colour) -> int:
    r, g, b = (int(round(255 * c)) for c in colour)
    return (r << 16) | (g << 8) | b


def _add_object(viewer: SceneViewer, spec: ObjectSpec) -> None:
    node = viewer.vis[f"objects/{spec.name}"]
    material = mg.MeshLambertMaterial(color=_rgb(spec.colour))
    if spec.shape == "cylinder":  # meshcat cylinders run along y: turn them onto z
        node["geom"].set_object(mg.Cylinder(spec.size[1], spec.size[0]), material)
        node["geom"].set_transform(np.array([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1.0]]))
    elif spec.shape == "sphere":
        node["geom"].set_object(mg.Sphere(spec.size[0]), material)
    elif spec.shape == "mesh":
        node["geom"].set_object(mg.ObjMeshGeometry.from_file(spec.mesh_path) if spec.mesh_path.endswith(".obj")
                                else mg.StlMeshGeometry.from_file(spec.mesh_path), material)
    else:  # box, tray: draw the parts that cover the solid
        for k, part in enumerate(spec.parts()):
            node[f"part{k}"].set_object(mg.Box(list(2 * np.asarray(part.half))), material)
            node[f"part{k}"].set_transform(part.pose())
    node.set_transform(spec.world_from_object)


def write_episode_html(robot: Robot, scene: SceneSpec, recording, path: str, *, show_spheres: bool = False) -> int:
    """Write the replay page; returns its size [bytes]."""
    with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints its server URL
        viewer = SceneViewer(robot, show_spheres=show_spheres)
    try:
        viewer.add_box("table", scene.table.box().pose(), scene.table.size, color=0x996633)
        for spec in scene.objects:
            _add_object(viewer, spec)
        anim = Animation(default_framerate=30)
        for f in range(len(recording.time)):
            with anim.at_frame(viewer.vis, f) as frame:
                for link, series in recording.links.items():
                    frame[f"robot/{link}"].set_transform(series[f])
                for name, series in recording.objects.items():
                    frame[f"objects/{name}"].set_transform(series[f])
        viewer.vis.set_animation(anim, play=True, repetitions=0)
        return viewer.save_html(path)
    finally:
        viewer.close()
