"""Costs of the particle planner (cuTAMP, Shen et al., RSS 2025): one batch of candidate solutions of a plan
skeleton, every cost term of every particle evaluated by the kernels below and differentiated with wp.Tape.

A skeleton is M pick-and-place moves. A particle holds, per move m, the arm configurations at the grasp
(config c = 2m) and at the release (c = 2m + 1), the placement (x, y, z [m], yaw [rad]) of the moved object,
and a grasp index (fixed while optimizing). Rows of the configuration batch are particle-major: row
i * C + c, C = 2M. World time t = 0..M: t = 0 is the initial scene, t = m + 1 the scene after move m; the
pick of move m happens at time m, the release at time m + 1 (`object_poses_kernel` tabulates every movable
object's pose at every time).

Each term is >= 0 and exactly 0 when satisfied, written to row k of `terms` [TERM_COUNT, N]:
- POSITION / ROTATION: TCP vs the grasp target, sums over configs of |dp| [m] and of sin(angle / 2) (taken from
  the vector part of the relative quaternion: free of the quaternion sign, and resolved in float32 where
  1 - <q_tcp, q_target>^2 is not), each through `soft_norm`; `worst` [TERM_COUNT, N] keeps their largest
  value per configuration for the satisfaction check.
- LIMITS: sum of squared joint-limit excess [rad^2] (the optimizer also projects onto the limits).
- SELF, ROBOT_WORLD, ROBOT_MOVABLE: summed penetration [m] of the robot's spheres with each other, with the
  fixed world (exact primitives) and with the movable objects at that time (the object being grasped or
  released excluded), each measured against a buffer distance [m] (hinge: 0 when every clearance >= buffer).
- OBJECT_WORLD, OBJECT_OBJECT: the released object's spheres against the fixed world and against the other
  movable objects (its movable support excluded: RESTING and SUPPORT hold it there).
- SUPPORT: summed distance [m] by which its footprint points leave the support face (box or disc).
- RESTING: height error [m] of its lowest point above the support face (a small release gap).

Every term but LIMITS grows linearly with its violation (exact penalties: with large enough weights the
loss's minima are feasible), so no term's pull fades near its tolerance while a collision term still pulls.
At a release (odd c) the robot's finger spheres close on the object (`robot_centres_kernel`); movable objects
meet the others as their exact solids' parts (a tray's base and walls).
"""

from __future__ import annotations

import dataclasses

import warp as wp

from .collision import (
    PRIMITIVE_KINDS,
    Primitives,
    RobotSpheres,
    primitive_clearance,
    primitive_count,
    sdf_box,
    sdf_cylinder,
    sdf_sphere,
)
from .kinematics import LinkTree, fk_link_tree
from .rollout import SelfGroups, link_bounds_gap
from .sdf_grad import primitive_clearance_grad

TERM_POSITION = wp.constant(0)
TERM_ROTATION = wp.constant(1)
TERM_LIMITS = wp.constant(2)
TERM_SELF = wp.constant(3)
TERM_ROBOT_WORLD = wp.constant(4)
TERM_ROBOT_MOVABLE = wp.constant(5)
TERM_OBJECT_WORLD = wp.constant(6)
TERM_OBJECT_OBJECT = wp.constant(7)
TERM_SUPPORT = wp.constant(8)
TERM_RESTING = wp.constant(9)
TERM_COUNT = 10
SOLID_BOX = wp.constant(0)
SOLID_CYLINDER = wp.constant(1)
SOLID_SPHERE = wp.constant(2)
TERM_NAMES = ("position", "rotation", "limits", "self", "robot_world", "robot_movable", "object_world",
              "object_object", "support", "resting")


@wp.struct
class MovableObjects:
    """The movable objects as sphere sets in their own frames (contiguous per object), with bounds, initial
    poses and footprints: one kernel argument (J objects)."""

    sphere_start: wp.array(dtype=int)      # [J] first sphere of each object
    sphere_count: wp.array(dtype=int)      # [J]
    local: wp.array(dtype=wp.vec3)         # [Q] centres, object frame [m]
    radius: wp.array(dtype=float)          # [Q] [m]
    bound_local: wp.array(dtype=wp.vec3)   # [J] bounding-sphere centre, object frame [m]
    bound_radius: wp.array(dtype=float)    # [J] [m]
    initial: wp.array(dtype=wp.transform)  # [J] world_from_object at t = 0
    below: wp.array(dtype=float)           # [J] height of the frame origin above the object's lowest point [m]
    foot_start: wp.array(dtype=int)        # [J] first footprint point of each object
    foot_count: wp.array(dtype=int)        # [J]
    foot: wp.array(dtype=wp.vec3)          # [F] footprint points (bottom outline), object frame [m]
    solid_start: wp.array(dtype=int)       # [J] first part of each object's exact solid (what the others meet)
    solid_count: wp.array(dtype=int)       # [J] its parts (a tray: base and four walls)
    solid_kind: wp.array(dtype=int)        # [P] SOLID_BOX / SOLID_CYLINDER / SOLID_SPHERE
    solid_frame: wp.array(dtype=wp.transform)  # [P] object_from_part (its centre)
    solid_size: wp.array(dtype=wp.vec3)    # [P] box half extents; cylinder (radius, -, half height); sphere (r) [m]


@wp.struct
class SkeletonTables:
    """What a skeleton fixes, per move m (M moves), and the grasp candidates: one kernel argument."""

    move_object: wp.array(dtype=int)             # [M] index of the moved object in MovableObjects
    support_object: wp.array(dtype=int)          # [M] index of a movable support, -1 for a fixed one
    support_face: wp.array(dtype=wp.transform)   # [M] world_from_face (fixed) or object_from_face (movable)
    support_half: wp.array(dtype=wp.vec2)        # [M] face half extents [m] (a disc: radius in x)
    support_round: wp.array(dtype=int)           # [M] 1 for a disc face
    pose_source: wp.array2d(dtype=int)           # [M + 1, J] move whose placement sets object j at time t, or -1
    grasp_start: wp.array(dtype=int)             # [J] first grasp of each object in object_from_tcp
    object_from_tcp: wp.array(dtype=wp.transform)  # [G] grasp candidates, all objects
    grasp_width: wp.array(dtype=float)           # [G] finger opening holding the object [m]


@wp.struct
class Settings:
    """Buffers [m] of the hinge terms, the release gap [m], the TCP link index, and the fingers: the opening
    the robot model's link poses assume [m] and, per robot sphere, the direction its finger moves as the
    gripper opens (link frame; zero off the fingers), so that at a release the fingers close on the object."""

    robot_buffer: float
    object_buffer: float
    release_gap: float
    tcp_link: int
    model_opening: float
    finger_axis: wp.array(dtype=wp.vec3)         # [S]


SOFT = wp.constant(1.0e-4)  # [m] (or sine) below which soft_norm turns quadratic


@wp.func
def soft_norm(square: float):
    """sqrt(square + SOFT^2) - SOFT: a norm from its square, smooth at zero, linear (slope 1) away from it, so
    the pose and resting terms pull with the same strength as the hinge collision terms near their tolerance."""
    return wp.sqrt(square + SOFT * SOFT) - SOFT


@wp.func
def part_clearance(c: wp.vec3, r: float, objects: MovableObjects, p: int, world_from_object: wp.transform):
    """Clearance [m] of sphere (c, r) to part p of a movable object's exact solid (box, cylinder or sphere)."""
    X = world_from_object * objects.solid_frame[p]
    size = objects.solid_size[p]
    kind = objects.solid_kind[p]
    d = float(0.0)
    if kind == SOLID_BOX:
        d = sdf_box(c, X, size)
    elif kind == SOLID_CYLINDER:
        d = sdf_cylinder(c, X, size[0], size[2])
    else:
        d = sdf_sphere(c, wp.transform_get_translation(X), size[0])
    return d - r


@wp.kernel
def object_poses_kernel(
    # In:
    place: wp.array2d(dtype=float),          # [N * M, 4] x, y, z [m], yaw [rad] of each move's release
    objects: MovableObjects,
    skeleton: SkeletonTables,
    # Out:
    pose: wp.array2d(dtype=wp.transform),    # [N, (M + 1) * J] world_from_object at every time
):
    """pose[i, t * J + j]; dim (N, (M + 1) * J). A placement turns the object about world z by its yaw."""
    i, w = wp.tid()
    J = objects.initial.shape[0]
    M = skeleton.move_object.shape[0]
    t = w // J
    j = w - t * J
    m = skeleton.pose_source[t, j]
    T0 = objects.initial[j]
    if m < 0:
        pose[i, w] = T0
    else:
        r = i * M + m
        turn = wp.quat_from_axis_angle(wp.vec3(0.0, 0.0, 1.0), place[r, 3])
        pose[i, w] = wp.transform(wp.vec3(place[r, 0], place[r, 1], place[r, 2]), turn * wp.transform_get_rotation(T0))


@wp.kernel
def link_poses_kernel(
    # In:
    q: wp.array2d(dtype=float),                  # [N * C, dof] [rad]
    tree: LinkTree,
    # Out:
    link_pose: wp.array2d(dtype=wp.transform),   # [N * C, L] world_from_link
):
    """Forward kinematics of every configuration row; dim N * C."""
    fk_link_tree(q, wp.tid(), tree, link_pose)


@wp.kernel
def robot_centres_kernel(
    # In:
    link_pose: wp.array2d(dtype=wp.transform),   # [N * C, L]
    spheres: RobotSpheres,
    sphere_link: wp.array(dtype=int),            # [S] link of each sphere
    grasp: wp.array(dtype=int),                  # [N * M]
    skeleton: SkeletonTables,
    settings: Settings,
    # Out:
    centres: wp.array2d(dtype=wp.vec3),          # [N * C, S] world centres [m]
):
    """World centre of robot sphere s in configuration row; dim (N * C, S). At a release (odd c) each finger
    sphere moves in by half of (model opening - grasp width): the fingers hold the object."""
    row, s = wp.tid()
    T = link_pose[row, sphere_link[s]]
    c = wp.transform_point(T, spheres.local[s])
    C = 2 * skeleton.move_object.shape[0]
    k = row - (row / C) * C
    if k % 2 == 1:
        m = k / 2
        j = skeleton.move_object[m]
        w = skeleton.grasp_width[skeleton.grasp_start[j] + grasp[(row / C) * (C / 2) + m]]
        c = c + (0.5 * (w - settings.model_opening)) * wp.transform_vector(T, settings.finger_axis[s])
    centres[row, s] = c


@wp.kernel
def grasp_limit_kernel(
    # In:
    q: wp.array2d(dtype=float),                  # [N * C, dof]
    link_pose: wp.array2d(dtype=wp.transform),   # [N * C, L]
    pose: wp.array2d(dtype=wp.transform),        # [N, (M + 1) * J]
    grasp: wp.array(dtype=int),                  # [N * M] grasp index of each move, within its object's
    skeleton: SkeletonTables,
    lower: wp.array(dtype=float),                # [dof] [rad]
    upper: wp.array(dtype=float),                # [dof] [rad]
    settings: Settings,
    # Out:
    terms: wp.array2d(dtype=float),              # [TERM_COUNT, N]
    worst: wp.array2d(dtype=float),              # [TERM_COUNT, N] rows POSITION [m], ROTATION (sin of half the angle)
):
    """TCP pose error against the grasp (at the pick, object where it is; at the release, where it goes) and
    joint-limit excess; dim (N, C). `worst` keeps the largest position and rotation error over the configs
    (not differentiated: the satisfaction check reads it)."""
    i, c = wp.tid()
    C = 2 * skeleton.move_object.shape[0]
    M = C / 2
    J = pose.shape[1] / (M + 1)
    row = i * C + c
    m = c / 2
    t = m + (c - 2 * m)
    j = skeleton.move_object[m]
    g = skeleton.grasp_start[j] + grasp[i * M + m]
    target = pose[i, t * J + j] * skeleton.object_from_tcp[g]
    tcp = link_pose[row, settings.tcp_link]
    dp = wp.transform_get_translation(tcp) - wp.transform_get_translation(target)
    qa = wp.transform_get_rotation(tcp)
    qb = wp.transform_get_rotation(target)
    rel = wp.quat_inverse(qa) * qb  # sin^2(angle / 2) from its vector part: 1 - <qa, qb>^2 rounds to noise
    v = wp.vec3(rel[0], rel[1], rel[2])  # in float32 below a sine of ~3e-4, far above SOFT
    vv = wp.dot(v, v)
    sin2 = vv / (vv + rel[3] * rel[3])
    wp.atomic_add(terms, TERM_POSITION, i, soft_norm(wp.dot(dp, dp)))
    wp.atomic_add(terms, TERM_ROTATION, i, soft_norm(sin2))
    wp.atomic_max(worst, TERM_POSITION, i, wp.length(dp))
    wp.atomic_max(worst, TERM_ROTATION, i, wp.sqrt(sin2))
    excess = float(0.0)
    for k in range(q.shape[1]):
        e = wp.max(q[row, k] - upper[k], 0.0) + wp.max(lower[k] - q[row, k], 0.0)
        excess += e * e
    wp.atomic_add(terms, TERM_LIMITS, i, excess)


@wp.kernel
def self_collision_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),          # [N * C, S]
    link_pose: wp.array2d(dtype=wp.transform),   # [N * C, L]
    groups: SelfGroups,
    C: int,
    # Out:
    terms: wp.array2d(dtype=float),
):
    """Self penetration with a link-pair broadphase; dim (N * C, G)."""
    row, g = wp.tid()
    la = groups.group_links[g][0]
    lb = groups.group_links[g][1]
    if link_bounds_gap(link_pose, row, la, lb, groups.bound_centre, groups.bound_radius) >= 0.0:
        return
    total = float(0.0)
    for p in range(groups.group_start[g], groups.group_start[g + 1]):
        a = groups.pairs[p][0]
        b = groups.pairs[p][1]
        d = wp.length(centres[row, a] - centres[row, b]) - groups.radius[a] - groups.radius[b]
        total += wp.max(-d, 0.0)
    wp.atomic_add(terms, TERM_SELF, row / C, total)


@wp.kernel
def robot_world_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),          # [N * C, S]
    link_pose: wp.array2d(dtype=wp.transform),   # [N * C, L]
    spheres: RobotSpheres,
    world: Primitives,
    C: int,
    settings: Settings,
    weights: wp.array(dtype=float),              # [TERM_COUNT]
    # Out:
    terms: wp.array2d(dtype=float),
    centres_grad: wp.array2d(dtype=wp.vec3),     # [N * C, S] d loss / d centre, added to
):
    """Robot link l's spheres against the fixed world, each primitive visited only where the link's bounding
    sphere comes within the buffer of it (no sphere of the link can cost anything otherwise); dim (N * C, L).

    Not taped: it adds its own gradient, weight * d term / d centre, to centres_grad as it goes, for the
    penetrating spheres only (the tape's replay of this loop nest for every sphere near a primitive cost four
    times the forward pass); link l's thread owns its spheres' rows, so no two threads add to one."""
    row, l = wp.tid()
    n_s = spheres.link_count[l]
    if n_s == 0:
        return
    buffer = settings.robot_buffer
    w = weights[TERM_ROBOT_WORLD]
    cb = wp.transform_point(link_pose[row, l], spheres.bound_local[l])
    rb = spheres.bound_radius[l]
    s0 = spheres.link_start[l]
    total = float(0.0)
    for kind in range(PRIMITIVE_KINDS):
        for k in range(primitive_count(world, kind)):
            if primitive_clearance(cb, rb, world, kind, k) < buffer:
                for s in range(s0, s0 + n_s):
                    d, g = primitive_clearance_grad(centres[row, s], spheres.radius[s], world, kind, k)
                    if d < buffer:
                        total += buffer - d
                        centres_grad[row, s] = centres_grad[row, s] - w * g
    wp.atomic_add(terms, TERM_ROBOT_WORLD, row / C, total)


@wp.kernel
def robot_movable_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),          # [N * C, S]
    link_pose: wp.array2d(dtype=wp.transform),   # [N * C, L]
    spheres: RobotSpheres,
    pose: wp.array2d(dtype=wp.transform),        # [N, (M + 1) * J]
    objects: MovableObjects,
    skeleton: SkeletonTables,
    settings: Settings,
    # Out:
    terms: wp.array2d(dtype=float),
):
    """Robot link l of configuration row against movable object j's exact solid at that time, bounding
    spheres first; dim (N * C, L, J)."""
    row, l, j = wp.tid()
    n_s = spheres.link_count[l]
    if n_s == 0:
        return
    C = 2 * skeleton.move_object.shape[0]
    J = objects.initial.shape[0]
    i = row / C
    c = row - i * C
    m = c / 2
    if skeleton.move_object[m] == j:
        return
    T = pose[i, (m + (c - 2 * m)) * J + j]
    buffer = settings.robot_buffer
    lb = wp.transform_point(link_pose[row, l], spheres.bound_local[l])
    ob = wp.transform_point(T, objects.bound_local[j])
    if wp.length(lb - ob) - spheres.bound_radius[l] - objects.bound_radius[j] >= buffer:
        return
    s0 = spheres.link_start[l]
    total = float(0.0)
    p0 = objects.solid_start[j]
    for s in range(s0, s0 + n_s):
        for p in range(p0, p0 + objects.solid_count[j]):
            total += wp.max(buffer - part_clearance(centres[row, s], spheres.radius[s], objects, p, T), 0.0)
    wp.atomic_add(terms, TERM_ROBOT_MOVABLE, i, total)


@wp.kernel
def object_centres_kernel(
    # In:
    pose: wp.array2d(dtype=wp.transform),        # [N, (M + 1) * J]
    objects: MovableObjects,
    skeleton: SkeletonTables,
    # Out:
    centres: wp.array2d(dtype=wp.vec3),          # [N * M, max spheres]
):
    """World centre of sphere s of the object released by move m, where it is released; dim (N * M, max
    spheres) (rows past the object's sphere count are left as they are)."""
    r, s = wp.tid()
    M = skeleton.move_object.shape[0]
    J = objects.initial.shape[0]
    i = r / M
    m = r - i * M
    j = skeleton.move_object[m]
    if s >= objects.sphere_count[j]:
        return
    centres[r, s] = wp.transform_point(pose[i, (m + 1) * J + j], objects.local[objects.sphere_start[j] + s])


@wp.kernel
def object_world_kernel(
    # In:
    centres: wp.array2d(dtype=wp.vec3),          # [N * M, max spheres] (object_centres_kernel)
    objects: MovableObjects,
    skeleton: SkeletonTables,
    world: Primitives,
    settings: Settings,
    weights: wp.array(dtype=float),              # [TERM_COUNT]
    # Out:
    terms: wp.array2d(dtype=float),
    centres_grad: wp.array2d(dtype=wp.vec3),     # [N * M, max spheres] d loss / d centre, added to
):
    """Sphere s of the object released by move m against the fixed world; dim (N * M, max spheres). Not taped:
    it adds weight * d term / d centre to centres_grad for the penetrating pairs (as robot_world_kernel)."""
    r, s = wp.tid()
    M = skeleton.move_object.shape[0]
    i = r / M
    j = skeleton.move_object[r - i * M]
    if s >= objects.sphere_count[j]:
        return
    k = objects.sphere_start[j] + s
    buffer = settings.object_buffer
    w = weights[TERM_OBJECT_WORLD]
    total = float(0.0)
    for kind in range(PRIMITIVE_KINDS):
        for p in range(primitive_count(world, kind)):
            d, g = primitive_clearance_grad(centres[r, s], objects.radius[k], world, kind, p)
            if d < buffer:
                total += buffer - d
                centres_grad[r, s] = centres_grad[r, s] - w * g
    wp.atomic_add(terms, TERM_OBJECT_WORLD, i, total)


@wp.kernel
def object_object_kernel(
    # In:
    pose: wp.array2d(dtype=wp.transform),        # [N, (M + 1) * J]
    objects: MovableObjects,
    skeleton: SkeletonTables,
    settings: Settings,
    # Out:
    terms: wp.array2d(dtype=float),
):
    """The spheres of the object released by move m against movable object b's exact solid after the release
    (so only the released object's sphere excess counts); dim (N * M, J)."""
    r, b = wp.tid()
    M = skeleton.move_object.shape[0]
    J = objects.initial.shape[0]
    i = r / M
    m = r - i * M
    a = skeleton.move_object[m]
    if b == a or b == skeleton.support_object[m]:
        return
    Ta = pose[i, (m + 1) * J + a]
    Tb = pose[i, (m + 1) * J + b]
    buffer = settings.object_buffer
    gap = wp.length(wp.transform_point(Ta, objects.bound_local[a]) - wp.transform_point(Tb, objects.bound_local[b]))
    if gap - objects.bound_radius[a] - objects.bound_radius[b] >= buffer:
        return
    total = float(0.0)
    p0 = objects.solid_start[b]
    for ka in range(objects.sphere_start[a], objects.sphere_start[a] + objects.sphere_count[a]):
        ca = wp.transform_point(Ta, objects.local[ka])
        for p in range(p0, p0 + objects.solid_count[b]):
            total += wp.max(buffer - part_clearance(ca, objects.radius[ka], objects, p, Tb), 0.0)
    wp.atomic_add(terms, TERM_OBJECT_OBJECT, i, total)


@wp.func
def face_frame(pose: wp.array2d(dtype=wp.transform), i: int, m: int, J: int, skeleton: SkeletonTables):
    """world_from_face of move m's support when the object is released (a movable support where it is then)."""
    s = skeleton.support_object[m]
    if s < 0:
        return skeleton.support_face[m]
    return pose[i, m * J + s] * skeleton.support_face[m]


@wp.kernel
def support_kernel(
    # In:
    pose: wp.array2d(dtype=wp.transform),        # [N, (M + 1) * J]
    objects: MovableObjects,
    skeleton: SkeletonTables,
    settings: Settings,
    # Out:
    terms: wp.array2d(dtype=float),
):
    """Footprint inside the support face and resting height of the object released by move m; dim N * M."""
    r = wp.tid()
    M = skeleton.move_object.shape[0]
    J = objects.initial.shape[0]
    i = r / M
    m = r - i * M
    j = skeleton.move_object[m]
    T = pose[i, (m + 1) * J + j]
    F = face_frame(pose, i, m, J, skeleton)
    face_from_world = wp.transform_inverse(F)
    half = skeleton.support_half[m]
    outside = float(0.0)
    for k in range(objects.foot_start[j], objects.foot_start[j] + objects.foot_count[j]):
        p = wp.transform_point(face_from_world, wp.transform_point(T, objects.foot[k]))
        if skeleton.support_round[m] == 1:
            outside += wp.max(wp.sqrt(p[0] * p[0] + p[1] * p[1] + 1.0e-12) - half[0], 0.0)
        else:
            outside += wp.max(wp.abs(p[0]) - half[0], 0.0) + wp.max(wp.abs(p[1]) - half[1], 0.0)
    height = wp.transform_get_translation(T)[2] - objects.below[j] - wp.transform_get_translation(F)[2]
    e = height - settings.release_gap
    wp.atomic_add(terms, TERM_SUPPORT, i, outside)
    wp.atomic_add(terms, TERM_RESTING, i, soft_norm(e * e))


@wp.kernel
def weighted_sum_kernel(
    # In:
    terms: wp.array2d(dtype=float),              # [TERM_COUNT, N]
    weights: wp.array(dtype=float),              # [TERM_COUNT]
    # Out:
    loss: wp.array(dtype=float),                 # [1] zeroed by the caller
):
    """loss = sum over terms and particles of weight * term; dim (TERM_COUNT, N)."""
    k, i = wp.tid()
    wp.atomic_add(loss, 0, weights[k] * terms[k, i])


@dataclasses.dataclass
class ParticleModel:
    """The static side of one skeleton's particle problem, on one device (MuJoCo-Warp's Model): the robot's
    kinematic tree, spheres and self-collision groups, the fixed world, the movable objects, the skeleton's
    tables, the term weights [TERM_COUNT] and the joint limits [dof] [rad]."""

    tree: LinkTree
    spheres: RobotSpheres
    sphere_link: wp.array
    groups: SelfGroups
    group_count: int
    world: Primitives
    objects: MovableObjects
    skeleton: SkeletonTables
    settings: Settings
    lower: wp.array
    upper: wp.array
    weights: wp.array
    moves: int
    object_count: int
    link_count: int
    max_object_spheres: int
    device: str


@dataclasses.dataclass
class ParticleData:
    """One batch of N particles (MuJoCo-Warp's Data): the optimized variables q [N * C, dof] [rad] and place
    [N * M, 4] (x, y, z [m], yaw [rad]), the grasp index of every move [N * M], and what
    `planning.tamp.costs.evaluate` computes from them: object poses, link poses, robot and released-object sphere
    centres, terms [TERM_COUNT, N] and the loss [1]."""

    q: wp.array
    place: wp.array
    grasp: wp.array
    pose: wp.array
    link_pose: wp.array
    centres: wp.array
    object_centres: wp.array
    terms: wp.array
    worst: wp.array
    loss: wp.array

    @property
    def count(self) -> int:
        return self.terms.shape[1]

    @classmethod
    def allocate(cls, model: ParticleModel, n: int, dof: int) -> ParticleData:
        """Zeroed buffers for n particles, differentiable where the tape needs them."""
        C, M, J, d = 2 * model.moves, model.moves, model.object_count, model.device
        spheres = model.sphere_link.shape[0]
        def grad_zeros(shape, dtype=float):
            return wp.zeros(shape, dtype=dtype, device=d, requires_grad=True)
        return cls(q=grad_zeros((n * C, dof)), place=grad_zeros((n * M, 4)),
                   grasp=wp.zeros(n * M, dtype=int, device=d), pose=grad_zeros((n, (M + 1) * J), wp.transform),
                   link_pose=grad_zeros((n * C, model.link_count), wp.transform),
                   centres=grad_zeros((n * C, spheres), wp.vec3),
                   object_centres=grad_zeros((n * M, max(1, model.max_object_spheres)), wp.vec3),
                   terms=grad_zeros((TERM_COUNT, n)),
                   worst=wp.zeros((TERM_COUNT, n), dtype=float, device=d), loss=grad_zeros(1))

    def zero_grads(self) -> None:
        for a in (self.q, self.place, self.pose, self.link_pose, self.centres, self.object_centres, self.terms,
                  self.loss):
            a.grad.zero_()


def prepare(model: ParticleModel, data: ParticleData) -> None:
    """Zero the terms and the loss; object poses at every time, link poses and robot sphere centres."""
    n, M, J, d = data.count, model.moves, model.object_count, model.device
    rows = n * 2 * M
    data.terms.zero_()
    data.worst.zero_()
    data.loss.zero_()
    wp.launch(object_poses_kernel, dim=(n, (M + 1) * J), inputs=[data.place, model.objects, model.skeleton],
              outputs=[data.pose], device=d)
    wp.launch(link_poses_kernel, dim=rows, inputs=[data.q, model.tree], outputs=[data.link_pose], device=d)
    wp.launch(robot_centres_kernel, dim=(rows, model.sphere_link.shape[0]),
              inputs=[data.link_pose, model.spheres, model.sphere_link, data.grasp, model.skeleton, model.settings],
              outputs=[data.centres], device=d)


def grasp_and_limits(model: ParticleModel, data: ParticleData) -> None:
    """Terms POSITION, ROTATION, LIMITS."""
    wp.launch(grasp_limit_kernel, dim=(data.count, 2 * model.moves),
              inputs=[data.q, data.link_pose, data.pose, data.grasp, model.skeleton, model.lower, model.upper,
                      model.settings], outputs=[data.terms, data.worst], device=model.device)


def self_collision(model: ParticleModel, data: ParticleData) -> None:
    """Term SELF."""
    if model.group_count:
        wp.launch(self_collision_kernel, dim=(data.count * 2 * model.moves, model.group_count),
                  inputs=[data.centres, data.link_pose, model.groups, 2 * model.moves], outputs=[data.terms],
                  device=model.device)


def robot_world(model: ParticleModel, data: ParticleData) -> None:
    """Term ROBOT_WORLD, and its gradient into data.centres.grad (robot_world_kernel; not taped)."""
    wp.launch(robot_world_kernel, dim=(data.count * 2 * model.moves, model.link_count),
              inputs=[data.centres, data.link_pose, model.spheres, model.world, 2 * model.moves, model.settings,
                      model.weights], outputs=[data.terms, data.centres.grad], device=model.device, record_tape=False)


def robot_movable(model: ParticleModel, data: ParticleData) -> None:
    """Term ROBOT_MOVABLE."""
    wp.launch(robot_movable_kernel, dim=(data.count * 2 * model.moves, model.link_count, model.object_count),
              inputs=[data.centres, data.link_pose, model.spheres, data.pose, model.objects, model.skeleton,
                      model.settings], outputs=[data.terms], device=model.device)


def object_world(model: ParticleModel, data: ParticleData) -> None:
    """Term OBJECT_WORLD, its gradient through the released objects' sphere centres (object_world_kernel)."""
    dim = (data.count * model.moves, model.max_object_spheres)
    wp.launch(object_centres_kernel, dim=dim, inputs=[data.pose, model.objects, model.skeleton],
              outputs=[data.object_centres], device=model.device)
    wp.launch(object_world_kernel, dim=dim,
              inputs=[data.object_centres, model.objects, model.skeleton, model.world, model.settings, model.weights],
              outputs=[data.terms, data.object_centres.grad], device=model.device, record_tape=False)


def object_object(model: ParticleModel, data: ParticleData) -> None:
    """Term OBJECT_OBJECT."""
    wp.launch(object_object_kernel, dim=(data.count * model.moves, model.object_count),
              inputs=[data.pose, model.objects, model.skeleton, model.settings], outputs=[data.terms],
              device=model.device)


def support(model: ParticleModel, data: ParticleData) -> None:
    """Terms SUPPORT, RESTING."""
    wp.launch(support_kernel, dim=data.count * model.moves,
              inputs=[data.pose, model.objects, model.skeleton, model.settings], outputs=[data.terms],
              device=model.device)


def weighted_sum(model: ParticleModel, data: ParticleData) -> None:
    """loss = sum of weight * term over terms and particles."""
    wp.launch(weighted_sum_kernel, dim=(TERM_COUNT, data.count), inputs=[data.terms, model.weights],
              outputs=[data.loss], device=model.device)
