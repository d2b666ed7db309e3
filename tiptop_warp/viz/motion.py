"""Offline Meshcat page of one planned motion: the planning world's primitives, the held object on the TCP,
the TCP path and the timed trajectory as an animation (`tiptop-warp motion-view`)."""

from __future__ import annotations

import numpy as np

from tiptop_warp.errors import InputError
from tiptop_warp.planning.motion.host_kinematics import tcp_positions
from tiptop_warp.planning.world import Box, Cylinder, PlanningWorld, Sphere, SphereSet
from tiptop_warp.viz.meshcat_scene import SceneViewer

OBSTACLE_COLOUR = 0x996633
HELD_COLOUR = 0x30A030


def add_planning_world(viewer: SceneViewer, world: PlanningWorld) -> None:
    """Every obstacle of `world` (boxes, spheres, cylinders, sphere sets) and its held object's spheres."""
    for ob in world.obstacles:
        if isinstance(ob, Box):
            viewer.add_box(ob.name, ob.pose, ob.size, color=OBSTACLE_COLOUR, opacity=0.6)
        elif isinstance(ob, Sphere):
            viewer.add_sphere(ob.name, ob.centre, ob.radius, color=OBSTACLE_COLOUR)
        elif isinstance(ob, Cylinder):
            viewer.add_cylinder(ob.name, ob.pose, ob.radius, ob.height, color=OBSTACLE_COLOUR)
        elif isinstance(ob, SphereSet):
            for k, (c, r) in enumerate(zip(ob.centres, ob.radii)):
                viewer.add_sphere(f"{ob.name}/{k}", c, float(r), color=OBSTACLE_COLOUR)
    if world.attached is not None:
        tcp_link = viewer.robot.link_names[viewer.robot.tcp_index]
        for k, (c, r) in enumerate(zip(world.attached.centres, world.attached.radii)):
            viewer.add_link_sphere(tcp_link, f"held_{k}", c, float(r), color=HELD_COLOUR)


def write_motion_html(robot, world: PlanningWorld, positions: np.ndarray, dt: float, path: str, *,
                      fps: float = 30.0, show_spheres: bool = False) -> int:
    """Write the page for a timed joint trajectory (positions [N, dof] [rad] every dt [s]); returns its size
    [bytes]. The animation plays in real time at `fps` frames per second and always shows the last sample."""
    positions = np.asarray(positions, dtype=np.float64)
    if positions.ndim != 2 or positions.shape[0] < 1 or positions.shape[1] != robot.dof \
            or not np.isfinite(positions).all():
        raise InputError(f"positions must be finite joint positions of shape (N >= 1, {robot.dof}), got shape "
                         f"{positions.shape}")
    if not dt > 0:
        raise InputError(f"dt must be > 0 s, got {dt}")
    step = max(1, int(round(1.0 / (fps * dt))))
    frames = positions[::step]
    if not np.array_equal(frames[-1], positions[-1]):
        frames = np.concatenate([frames, positions[-1:]])
    viewer = SceneViewer(robot, show_spheres=show_spheres)
    try:
        add_planning_world(viewer, world)
        viewer.add_path("tcp_path", tcp_positions(robot, positions[::max(1, step // 3)]))
        viewer.set_configuration(positions[0])
        viewer.animate(frames, fps=fps)
        return viewer.save_html(path)
    finally:
        viewer.close()
