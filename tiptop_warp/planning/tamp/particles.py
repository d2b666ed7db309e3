"""One skeleton's particle problem on a device: `build_model` writes the static tables (kernels.particles
ParticleModel) and `initialize` a batch (ParticleData): a grasp per move drawn by score, placements drawn
uniformly over the support face, configurations from batched IK to the grasp targets those imply.
"""

from __future__ import annotations

import numpy as np
import warp as wp

from tiptop_warp.kernels import kinematics as kin
from tiptop_warp.kernels import particles as pk
from tiptop_warp.kernels import rollout
from tiptop_warp.kernels.poses import matrix_to_transform
from tiptop_warp.planning.motion.trajopt.spheres import SphereModel, self_collision_groups
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.placements import sample_placements, yaw_pose
from tiptop_warp.planning.tamp.scene_model import TampScene, TampSceneError
from tiptop_warp.planning.tamp.skeleton import Skeleton


def _transforms(mats, device) -> wp.array:
    return wp.array([matrix_to_transform(T) for T in mats], dtype=wp.transform, device=device)


def _objects(scene: TampScene, device: str) -> pk.MovableObjects:
    o = pk.MovableObjects()
    counts = np.array([len(m.radii) for m in scene.movable], np.int32)
    feet = np.array([len(m.foot) for m in scene.movable], np.int32)
    bounds = [_bound(m) for m in scene.movable]
    ints = lambda x: wp.array(np.asarray(x, np.int32), dtype=int, device=device)  # noqa: E731
    vec3 = lambda x: wp.array(np.asarray(x, np.float32).reshape(-1, 3), dtype=wp.vec3, device=device)  # noqa: E731
    o.sphere_start, o.sphere_count = ints(np.r_[0, np.cumsum(counts)[:-1]]), ints(counts)
    o.local = vec3(np.concatenate([m.centres for m in scene.movable]))
    o.radius = wp.array(np.concatenate([m.radii for m in scene.movable]).astype(np.float32), dtype=float, device=device)
    o.bound_local, o.bound_radius = vec3([b[0] for b in bounds]), wp.array([b[1] for b in bounds], dtype=float,
                                                                            device=device)
    o.initial = _transforms([m.spec.world_from_object for m in scene.movable], device)
    o.below = wp.array([m.below for m in scene.movable], dtype=float, device=device)
    o.foot_start, o.foot_count = ints(np.r_[0, np.cumsum(feet)[:-1]]), ints(feet)
    o.foot = vec3(np.concatenate([m.foot for m in scene.movable]))
    parts = [_solid(m.spec) for m in scene.movable]
    o.solid_start = ints(np.r_[0, np.cumsum([len(p) for p in parts])[:-1]])
    o.solid_count = ints([len(p) for p in parts])
    kinds, frames, sizes = zip(*(part for p in parts for part in p))
    o.solid_kind, o.solid_frame, o.solid_size = ints(kinds), _transforms(frames, device), vec3(sizes)
    return o


def _solid(spec) -> list[tuple[int, np.ndarray, np.ndarray]]:
    """The exact solid of an object for the others' checks, as parts: (kind, object_from_part [4, 4], size)
    (see kernels.particles.MovableObjects); a tray as its base and walls, boxes and meshes as their bounding
    box."""
    if spec.shape in ("cylinder", "sphere"):
        lo, hi = spec.local_bounds()
        frame = np.eye(4)
        frame[:3, 3] = 0.5 * (lo + hi)
        if spec.shape == "cylinder":
            return [(int(pk.SOLID_CYLINDER), frame, np.array([spec.size[0], spec.size[0], 0.5 * spec.size[1]]))]
        return [(int(pk.SOLID_SPHERE), frame, np.full(3, spec.size[0]))]
    return [(int(pk.SOLID_BOX), part.pose(), part.half) for part in spec.parts()]


def _bound(m) -> tuple[np.ndarray, float]:
    """A sphere (object frame) enclosing both the object's spheres and every part of its exact solid
    (`_solid`): the robot-vs-movable and object-vs-object broadphases skip a pair whose bounds are a buffer
    apart, and a box's corners stick out of its spheres' bound (by 2-4 mm for the example blocks), so a bound
    of the spheres alone would miss corner penetrations of that depth."""
    from tiptop_warp.robot.collision_model import bounding_sphere

    centres, radii = [m.centres], [m.radii]
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    for kind, frame, size in _solid(m.spec):
        if kind == int(pk.SOLID_SPHERE):
            centres.append(frame[None, :3, 3])
            radii.append(size[:1])
        else:  # a box part, or the cylinder's bounding box: its 8 corners
            centres.append(frame[:3, 3] + (signs * size) @ frame[:3, :3].T)
            radii.append(np.zeros(8))
    return bounding_sphere(np.concatenate(centres), np.concatenate(radii))


def pose_sources(scene: TampScene, skeleton: Skeleton) -> np.ndarray:
    """[M + 1, J]: the move whose placement puts object j where it is at time t, -1 while it is where it began."""
    src = np.full((len(skeleton.moves) + 1, len(scene.movable)), -1, np.int32)
    for m, move in enumerate(skeleton.moves):
        src[m + 1] = src[m]
        src[m + 1, scene.index(move.obj)] = m
    return src


def _tables(scene: TampScene, skeleton: Skeleton, device: str) -> pk.SkeletonTables:
    t = pk.SkeletonTables()
    faces = [scene.support(mv.support) for mv in skeleton.moves]
    for mv in skeleton.moves:
        if scene.movable[scene.index(mv.obj)].grasps is None:
            raise TampSceneError(scene.movable[scene.index(mv.obj)].no_grasp)
    ints = lambda x: wp.array(np.asarray(x, np.int32), dtype=int, device=device)  # noqa: E731
    t.move_object = ints([scene.index(mv.obj) for mv in skeleton.moves])
    t.support_object = ints([-1 if f.movable is None else scene.index(f.movable) for f in faces])
    t.support_face = _transforms([f.frame for f in faces], device)
    t.support_half = wp.array(np.array([f.half for f in faces], np.float32), dtype=wp.vec2, device=device)
    t.support_round = ints([int(f.round) for f in faces])
    t.pose_source = wp.array(pose_sources(scene, skeleton), dtype=int, device=device)
    grasps = [m.grasps.object_from_tcp if m.grasps is not None else np.zeros((0, 4, 4)) for m in scene.movable]
    t.grasp_start = ints(np.r_[0, np.cumsum([len(g) for g in grasps])[:-1]])
    t.object_from_tcp = _transforms(np.concatenate(grasps), device)
    widths = [m.grasps.width if m.grasps is not None else np.zeros(0) for m in scene.movable]
    t.grasp_width = wp.array(np.concatenate(widths).astype(np.float32), dtype=float, device=device)
    return t


def finger_axes(robot) -> np.ndarray:
    """Per robot sphere, the unit direction [S, 3] (link frame) its link moves along as the gripper opens: the
    axis of the link's prismatic joint where that joint is a non-actuated finger joint, zero elsewhere."""
    tree = robot.tree
    fingers = {tree.joint_names.index(name) for name in robot.config.finger_joints}
    axis = np.zeros((len(robot.link_names), 3))
    for link in fingers:  # joint k moves link k
        axis[link] = tree.joint_axis[link] / np.linalg.norm(tree.joint_axis[link])
    return axis[robot.collision.sphere_link]


def build_model(robot, scene: TampScene, skeleton: Skeleton, config: TampConfig) -> pk.ParticleModel:
    """The device tables of one skeleton (robot, fixed world, movable objects, moves, weights, limits)."""
    d = robot.device
    groups = self_collision_groups(SphereModel.of_robot(robot), len(robot.link_names), robot.collision)
    group_links, group_start, pairs, centre, radius = groups
    self_groups = rollout.self_groups(
        robot.collision.spheres.radius, wp.array(centre, dtype=wp.vec3, device=d),
        wp.array(radius, dtype=float, device=d),
        wp.array(group_links, dtype=wp.vec2i, device=d), wp.array(group_start, dtype=int, device=d),
        wp.array(pairs, dtype=wp.vec2i, device=d))
    settings = pk.Settings()
    settings.robot_buffer, settings.object_buffer = config.robot_buffer, config.object_buffer
    settings.release_gap, settings.tcp_link = config.release_gap, robot.tcp_index
    settings.model_opening = robot.gripper_opening
    settings.finger_axis = wp.array(finger_axes(robot).astype(np.float32), dtype=wp.vec3, device=d)
    world = scene.fixed_world().collision_world(d)
    lim = robot.joint_limits
    model = pk.ParticleModel(
        tree=kin.link_tree(robot.arrays), spheres=robot.collision.spheres, sphere_link=robot.collision.sphere_link_wp,
        groups=self_groups, group_count=len(group_links), world=world.primitives(), objects=_objects(scene, d),
        skeleton=_tables(scene, skeleton, d), settings=settings,
        lower=wp.array((lim.lower + config.limit_margin).astype(np.float32), dtype=float, device=d),
        upper=wp.array((lim.upper - config.limit_margin).astype(np.float32), dtype=float, device=d),
        weights=wp.array(np.asarray(config.weights, np.float32), dtype=float, device=d), moves=len(skeleton.moves),
        object_count=len(scene.movable), link_count=len(robot.link_names),
        max_object_spheres=max(len(m.radii) for m in scene.movable), device=d)
    return model


def grasp_targets(scene: TampScene, skeleton: Skeleton, place: np.ndarray, grasp: np.ndarray) -> np.ndarray:
    """world_from_tcp [n, C, 4, 4] at every pick (object where it is) and release (where it goes)."""
    n, M = grasp.shape
    out = np.zeros((n, 2 * M, 4, 4))
    where = {m.spec.name: np.repeat(m.spec.world_from_object[None], n, 0) for m in scene.movable}
    for k, mv in enumerate(skeleton.moves):
        obj = scene.movable[scene.index(mv.obj)]
        tcp = obj.grasps.object_from_tcp[grasp[:, k]]
        out[:, 2 * k] = where[mv.obj] @ tcp
        R0 = obj.spec.world_from_object[:3, :3]
        where[mv.obj] = np.stack([yaw_pose(*place[i, k], R0) for i in range(n)])
        out[:, 2 * k + 1] = where[mv.obj] @ tcp
    return out


def initialize(robot, scene: TampScene, skeleton: Skeleton, model: pk.ParticleModel, n: int, *, seed: int,
               config: TampConfig) -> pk.ParticleData:
    """A batch of n particles: grasps drawn by score, placements sampled, configurations by batched IK."""
    rng = np.random.default_rng(seed)
    M = len(skeleton.moves)
    grasp = np.zeros((n, M), np.int32)
    for k, mv in enumerate(skeleton.moves):
        score = scene.movable[scene.index(mv.obj)].grasps.score
        grasp[:, k] = rng.choice(len(score), size=n, p=score / score.sum())
    place = sample_placements(scene, skeleton, n, rng, config)
    targets = grasp_targets(scene, skeleton, place, grasp).reshape(-1, 4, 4)
    ik = robot.ik(targets, seed=seed, num_seeds=config.ik_seeds, max_iters=100, limit_margin=config.limit_margin)
    data = pk.ParticleData.allocate(model, n, robot.dof)
    data.q.assign(ik.q.astype(np.float32))
    data.place.assign(place.reshape(n * M, 4).astype(np.float32))
    data.grasp.assign(grasp.reshape(-1))
    return data
