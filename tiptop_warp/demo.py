"""The kinematics-and-collision demo (the main job until a scenario runs end to end).

Loads the Franka planning model, measures FK + sphere throughput, solves top-down grasp IK over a table
grid, checks every answer against the table, an obstacle and itself with the collision kernels, follows a
circle with chained IK, and writes a Meshcat HTML replay of that path.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import time

import numpy as np
import warp as wp

from tiptop_warp.kernels import kinematics as kin
from tiptop_warp.kernels.collision import CollisionWorld
from tiptop_warp.planning.scripted import top_down_tcp
from tiptop_warp.robot import Robot, load_robot


@dataclasses.dataclass(frozen=True)
class DemoWorld:
    """A table in front of the robot (top at z = 0, the robot base's height) and one box obstacle."""

    table_centre: tuple = (0.65, 0.0, -0.02)
    table_half: tuple = (0.40, 0.60, 0.02)
    box_centre: tuple = (0.55, 0.30, 0.06)
    box_half: tuple = (0.05, 0.05, 0.06)

    def collision_world(self, device: str) -> CollisionWorld:
        poses = np.array([[*self.table_centre, 0, 0, 0, 1], [*self.box_centre, 0, 0, 0, 1]], dtype=np.float32)
        return CollisionWorld.from_numpy(boxes=(poses, np.array([self.table_half, self.box_half])), device=device)


def fk_throughput(robot: Robot, n: int = 4096, repeats: int = 10) -> float:
    """Configurations per second of the FK + sphere-centre kernels on preallocated arrays."""
    rng = np.random.default_rng(0)
    q = wp.array(rng.uniform(robot.joint_limits.lower, robot.joint_limits.upper, (n, robot.dof)).astype(np.float32),
                 dtype=float, device=robot.device)
    poses = wp.empty((n, len(robot.link_names)), dtype=wp.transform, device=robot.device)
    centres = wp.empty((n, len(robot.sphere_radius)), dtype=wp.vec3, device=robot.device)
    kin.fk_links(robot.arrays, q, poses)
    wp.synchronize()
    t = time.perf_counter()
    for _ in range(repeats):
        kin.fk_links(robot.arrays, q, poses)
        kin.sphere_centres(robot.arrays, poses, centres)
    wp.synchronize()
    return n * repeats / (time.perf_counter() - t)


def circle_path(robot: Robot, centre, radius: float, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """Chained IK along a horizontal TCP circle; each solve starts from the previous answer."""
    angles = np.linspace(0.0, 2 * np.pi, steps)
    targets = np.stack([top_down_tcp(np.add(centre, [radius * np.cos(a), radius * np.sin(a), 0.0]))
                        for a in angles])
    q_prev, path, ok = robot.config.q_home, [], []
    for T in targets:
        res = robot.ik(T, q_init=q_prev, num_seeds=8)
        q_prev = res.q[0]
        path.append(q_prev)
        ok.append(res.success[0])
    return np.asarray(path), np.asarray(ok)


CIRCLE_POINTS = 60  # chained IK solves around the demo's circle


def run_demo(*, device: str = "cpu", out_html: str | None = "out/demo.html", seed: int = 0) -> dict:
    """Run the demo, print its figures and return them (a dict: fk_configs_per_s, ik_solved of ik_targets,
    collision_free, circle_solved of circle_points, html_bytes when `out_html` is written)."""
    t0 = time.perf_counter()
    robot = load_robot("franka_panda", device=device)
    world = DemoWorld()
    cworld = world.collision_world(robot.device)
    print(f"robot {robot.name}: {robot.dof} dof, {len(robot.link_names)} links, {len(robot.sphere_radius)} "
          f"collision spheres, {len(robot.self_collision_pairs)} self-collision sphere pairs, device {robot.device}")

    rate = fk_throughput(robot)
    print(f"FK + sphere centres: {rate:,.0f} configurations/s (batch 4096)")

    xs, ys = np.meshgrid(np.linspace(0.35, 0.70, 6), np.linspace(-0.25, 0.25, 6))
    targets = np.stack([top_down_tcp([x, y, 0.12]) for x, y in zip(xs.ravel(), ys.ravel())])
    t = time.perf_counter()
    q, success, pos_err, rot_err = robot.ik(targets, seed=seed, q_init=robot.config.q_home)
    t_ik = time.perf_counter() - t
    print(f"IK, {len(targets)} top-down poses 12 cm over the table: {success.sum()}/{len(targets)} solved in "
          f"{t_ik * 1e3:.1f} ms; max error {pos_err[success].max() * 1e3:.3f} mm, {rot_err[success].max():.4f} rad")

    _, clearance = robot.world_collision(q, cworld)
    _, self_clear = robot.self_collision(q)
    free = (clearance > 0) & (self_clear > 0) & success
    print(f"collision check: {free.sum()}/{len(targets)} answers clear of table, box and self "
          f"(min world clearance {clearance.min() * 100:.1f} cm, min self clearance {self_clear.min() * 100:.1f} cm)")

    path, ok = circle_path(robot, centre=(0.5, 0.0, 0.25), radius=0.12, steps=CIRCLE_POINTS)
    tcp = robot.tcp_pose(path)[:, :3, 3]
    _, path_clear = robot.world_collision(path, cworld)
    print(f"circle of 60 chained IK solves: {ok.sum()}/60 solved, largest joint step "
          f"{np.abs(np.diff(path, axis=0)).max():.3f} rad, min clearance {path_clear.min() * 100:.1f} cm")

    figures = dict(fk_configs_per_s=rate, ik_solved=int(success.sum()), ik_targets=len(targets),
                   collision_free=int(free.sum()), circle_solved=int(ok.sum()), circle_points=CIRCLE_POINTS)
    if out_html:
        figures["html_bytes"] = write_html(robot, world, path, tcp, out_html)
        print(f"Meshcat replay: {out_html} ({figures['html_bytes'] / 1e6:.1f} MB)")
    print(f"demo finished in {time.perf_counter() - t0:.1f} s")
    return figures


def write_html(robot: Robot, world: DemoWorld, path: np.ndarray, tcp: np.ndarray, out_html: str) -> int:
    from tiptop_warp.viz.meshcat_scene import SceneViewer

    with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints its server URL
        viewer = SceneViewer(robot, show_spheres=True)
    try:
        viewer.add_box("table", _translation(world.table_centre), 2 * np.array(world.table_half), 0x996633)
        viewer.add_box("obstacle", _translation(world.box_centre), 2 * np.array(world.box_half), 0xCC3333)
        viewer.add_path("tcp_path", tcp)
        viewer.animate(path, fps=30)
        return viewer.save_html(out_html)
    finally:
        viewer.close()


def _translation(p) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = p
    return T
