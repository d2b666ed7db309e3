"""Observation -> SceneModel (+ goal): the stages of perception composed, in one of four modes.

Modes (each produces the same SceneModel, so the cost of a stage to success is measured by switching one):
  stereo     the rendered stereo pair only (StereoSGBM depth): the default, what a real robot has;
  depth      ground-truth depth, our segmentation;
  segmented  ground-truth depth and instance ids;
  known      the scene's true shapes and poses (the oracle; needs the true scene).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from tiptop_warp.errors import InputError, short
from tiptop_warp.observation import Observation
from tiptop_warp.perception import quality
from tiptop_warp.perception.cloud import point_cloud
from tiptop_warp.perception.config import PerceptionConfig
from tiptop_warp.perception.depth import ground_truth_depth, stereo_depth
from tiptop_warp.perception.grasps import grasp_objects
from tiptop_warp.perception.grounding import ground_instruction
from tiptop_warp.perception.grounding.attributes import describe
from tiptop_warp.perception.grounding.grounder import Grounding
from tiptop_warp.perception.known import known_scene
from tiptop_warp.perception.outline import CameraView
from tiptop_warp.perception.scene_model import (
    PerceivedObject,
    SceneModel,
    object_specs,
    spec_centre,
    table_spec,
    unique_names,
)
from tiptop_warp.perception.segment import normalised_lab, segment_objects, segments_from_instances
from tiptop_warp.perception.shapes import fit_shape
from tiptop_warp.perception.table import fit_table
from tiptop_warp.perception.types import DepthImage, PointCloud, Segment, TablePlane
from tiptop_warp.robot.gripper import GripperModel
from tiptop_warp.scene import SceneSpec
from tiptop_warp.scene import geometry as geo

MODES = ("stereo", "depth", "segmented", "known")


@dataclasses.dataclass
class PerceptionReport:
    """How perception went: the mode, wall time per stage [s] (in the order they ran), and, where the observation
    carries ground truth, quality figures (depth error, per-object match / IoU / centre error / volume ratio, true
    objects missed); camera_offset: (metres, radians) between the observation's camera pose and FK(q0) @
    ee_from_cam, which perception uses."""

    mode: str
    timings: dict = dataclasses.field(default_factory=dict)
    depth: dict = dataclasses.field(default_factory=dict)
    objects: list = dataclasses.field(default_factory=list)
    missed: list = dataclasses.field(default_factory=list)
    camera_offset: tuple = ()

    @property
    def total_seconds(self) -> float:
        return float(sum(self.timings.values()))

    @property
    def matches(self) -> dict[str, str]:
        """Perceived name -> true name (from the ground-truth pixels)."""
        return {q.name: q.truth for q in self.objects}

    def to_dict(self) -> dict:
        return {"mode": self.mode, "timings_s": dict(self.timings), "total_s": self.total_seconds,
                "depth": dict(self.depth), "objects": [dataclasses.asdict(q) for q in self.objects],
                "missed": list(self.missed), "camera_offset_m_rad": list(self.camera_offset)}


@dataclasses.dataclass(frozen=True, eq=False)
class Perception:
    """What perception hands to planning: the scene, the grounded goal (None until grounded) and the report;
    the depth image and point cloud are kept for viewing (None in `known` mode)."""

    scene: SceneModel
    report: PerceptionReport
    grounding: Grounding | None = None
    depth: DepthImage | None = None
    cloud: PointCloud | None = None
    table: TablePlane | None = None

    @property
    def goal(self):
        return () if self.grounding is None else self.grounding.atoms


class _Clock:
    def __init__(self, timings: dict):
        self.timings, self.t = timings, time.perf_counter()

    def lap(self, stage: str) -> None:
        now = time.perf_counter()
        self.timings[stage] = self.timings.get(stage, 0.0) + now - self.t
        self.t = now


def perceive_scene(obs: Observation, *, mode: str = "stereo", robot=None, config: PerceptionConfig | None = None,
                   truth: SceneSpec | None = None) -> Perception:
    """Perceive the scene of `obs` (not yet grounded: see `perceive`).

    Args:
        mode: one of MODES. robot: the tiptop_warp.robot.Robot that took the picture (its own pixels are masked
            out by its collision spheres at obs.q0; None: loaded by the config's robot name).
        truth: the true scene at the photograph (needed by `known`; with it the report measures centres and
            volumes).

    Raises:
        InputError: an unknown mode, or a mode whose ground truth the observation lacks.
        PerceptionError subclasses: a stage cannot go on (empty depth, no table, no objects).
    """
    config = config or PerceptionConfig()
    _check_mode(mode, obs, truth)
    report = PerceptionReport(mode)
    clock = _Clock(report.timings)
    if mode == "known":
        scene = known_scene(truth, obs)
        clock.lap("known")
        return _measured(Perception(scene, report), obs, truth)
    depth = stereo_depth(obs, config.stereo) if mode == "stereo" else ground_truth_depth(obs)
    clock.lap("depth")
    robot = _load_robot(robot, config)
    obs = _camera_from_fk(obs, robot, report)
    cloud = point_cloud(obs, depth, config.cloud, _robot_spheres(robot, obs, config))
    clock.lap("point cloud")
    table = fit_table(cloud, config.table)
    clock.lap("table")
    segments = (segments_from_instances(obs, cloud) if mode == "segmented"
                else segment_objects(cloud, table, config.segment))
    clock.lap("segmentation")
    segments, fits = _merged(cloud, segments, table, config, camera_view(obs, cloud, segments, table, config))
    if mode == "stereo":
        fits = [_without_far_fattening(f, obs, config.stereo.block_size) for f in fits]
    clock.lap("shapes")
    attributes = [describe(s.cloud.points, s.cloud.colours, f.kind, f.container, *_geometry(f)) for s, f in
                  zip(segments, fits)]
    names = unique_names([a.describe().replace(" ", "_") for a in attributes])
    clock.lap("attributes")
    specs = object_specs(names, fits, attributes, table.height, config.support_margin)
    robot = _load_robot(robot, config)
    grasps = grasp_objects([seg.cloud.points for seg in segments], table, GripperModel.from_robot(robot),
                           config.grasps)
    clock.lap("grasps")
    attributes = [dataclasses.replace(a, centre=tuple(float(c) for c in spec_centre(spec)))
                  for a, spec in zip(attributes, specs)]
    masks = _image_masks(segments, obs.height, obs.width)
    objects = tuple(PerceivedObject(n, a, spec, s.cloud.points, m, f, g)
                    for n, a, spec, s, m, f, g in zip(names, attributes, specs, segments, masks, fits, grasps))
    scene = SceneModel(table_spec(table, specs), objects, np.asarray(obs.q0, float))
    scene.scene_spec()  # SceneModelError now if the layout is inconsistent
    clock.lap("scene model")
    return _measured(Perception(scene, report, depth=depth, cloud=cloud, table=table), obs, truth)


MERGE_DEPTH = 0.01  # [m] two fits interpenetrating deeper than this are one object seen as two segments


def camera_view(obs: Observation, cloud: PointCloud, segments: list[Segment], table: TablePlane,
                config: PerceptionConfig) -> CameraView:
    """The left image as the outline fits read it (shapes.fit_shape, perception.outline): its normalised CIELAB,
    the camera, the pixels the segments take and the table's colour."""
    taken = np.zeros(obs.height * obs.width, bool)
    for s in segments:
        taken[s.cloud.pixels] = True
    lab = normalised_lab(obs.rgb[0].reshape(-1, 3)).reshape(obs.height, obs.width, 3)
    table_lab = np.median(normalised_lab(cloud.colours[table.inliers]), axis=0)
    return CameraView(lab, np.asarray(obs.K, float), np.asarray(obs.world_from_cam, float), taken, table_lab,
                      config.segment.colour_threshold)


def _merged(cloud: PointCloud, segments: list[Segment], table: TablePlane, config: PerceptionConfig,
            view: CameraView | None = None):
    """Fit every segment; of two segments whose fitted boxes interpenetrate by more than MERGE_DEPTH, a
    table-coloured one beside one that is not is the other's margin (the table texture block matching drags to
    an object's depth) and is dropped, unless it is an object of the table's colour: what is left of it beyond
    MARGIN_WIDTH of the other (`_beyond`) is kept and fitted again; two of colours farther apart than
    SegmentConfig.split_distance are two objects (left to scene_model.separate); otherwise they are one object
    whose faces the colour criterion split (a lit top, a shaded side), merged and fitted again."""
    fits = [fit_shape(s, table, config.shape, view) for s in segments]
    table_lab = np.median(normalised_lab(cloud.colours[table.inliers]), axis=0)

    def table_coloured(seg: Segment) -> bool:
        lab = np.median(normalised_lab(seg.cloud.colours), axis=0)
        return bool(np.linalg.norm(lab - table_lab) < config.segment.colour_threshold)

    def colour(seg: Segment) -> np.ndarray:
        return np.median(normalised_lab(seg.cloud.colours), axis=0)

    distinct = set()  # pairs of segments of unlike colours (farther than split_distance): never one object
    while len(segments) > 1:
        boxes = [geo.OrientedBox(f.world_from_object[:3, 3], f.world_from_object[:3, :3], 0.5 * _box_size(f))
                 for f in fits]
        pairs = [(geo.overlap_depth(boxes[i], boxes[j]), i, j) for i in range(len(boxes))
                 for j in range(i + 1, len(boxes)) if (id(segments[i]), id(segments[j])) not in distinct]
        depth, i, j = max(pairs) if pairs else (0.0, 0, 0)
        if depth <= MERGE_DEPTH:
            break
        plain = (table_coloured(segments[i]), table_coloured(segments[j]))
        if plain[0] != plain[1]:  # the margin is dropped; a grey object beside a coloured one keeps its rest
            m, other = (i, j) if plain[0] else (j, i)
            rest = _beyond(segments[m], segments[other], cloud, table, config)
            if rest is None:
                segments = [s for k, s in enumerate(segments) if k != m]
                fits = [f for k, f in enumerate(fits) if k != m]
            else:
                segments[m], fits[m] = rest, fit_shape(rest, table, config.shape, view)
            continue
        if 0 < config.segment.split_distance < np.linalg.norm(colour(segments[i]) - colour(segments[j])):
            distinct.add((id(segments[i]), id(segments[j])))
            continue
        index = np.union1d(segments[i].index, segments[j].index)
        merged = Segment(cloud.subset(index), index)
        segments = [s for k, s in enumerate(segments) if k not in (i, j)] + [merged]
        fits = [f for k, f in enumerate(fits) if k not in (i, j)] + [fit_shape(merged, table, config.shape, view)]
    order = sorted(range(len(segments)), key=lambda k: tuple(segments[k].cloud.points.mean(axis=0)[:2]))
    return [segments[k] for k in order], [fits[k] for k in order]


MARGIN_WIDTH = 0.01  # [m] how far past an object stereo drags table texture to its depth (half a 9 px window at
# 0.9 m is 7.5 mm, and the blended pixels of its outline)


def _beyond(seg: Segment, other: Segment, cloud: PointCloud, table: TablePlane, config: PerceptionConfig):
    """`seg` less its points within MARGIN_WIDTH (horizontally) of `other`'s, or None when fewer than
    min_points are left, their top (95th percentile) is under min_object_height or nothing was removed."""
    distance, _ = cKDTree(other.cloud.points[:, :2]).query(seg.cloud.points[:, :2], k=1)
    far = distance > MARGIN_WIDTH
    height = seg.cloud.points[far] @ table.normal - table.offset
    if far.all() or far.sum() < config.segment.min_points or np.percentile(height, 95) < \
            config.segment.min_object_height:
        return None
    index = seg.index[far]
    return Segment(cloud.subset(index), index)


def _image_masks(segments: list[Segment], height: int, width: int) -> list[np.ndarray]:
    """Each object's pixels in the left image: its points' pixels and the pixels they enclose that no other
    object has (stretches of a tray's floor that depth noise put within the table's height, or where stereo
    found no match), flat indices [N]."""
    taken = np.zeros(height * width, bool)
    for s in segments:
        taken[s.cloud.pixels] = True
    out = []
    for s in segments:
        mask = np.zeros(height * width, bool)
        mask[s.cloud.pixels] = True
        filled = ndimage.binary_fill_holes(ndimage.binary_closing(mask.reshape(height, width), np.ones((3, 3))))
        out.append(np.union1d(s.cloud.pixels, np.flatnonzero(filled.ravel() & ~taken)))
    return out


def _without_far_fattening(fit, obs: Observation, block_size: int):
    """A container's fit with its far side (from the camera) pulled in by half a matching window at its depth:
    block matching extends a surface that far past an occluding edge, and a tray's far rim occludes the table
    behind it (measured: tray centres 4 mm too far on average, up to 12 mm). Boxes and cylinders are fitted from
    the side faces the camera sees and do not need it (pulling them in doubled their median centre error)."""
    if not (fit.container and fit.kind in ("box", "cylinder")):
        return fit
    T = np.array(fit.world_from_object, float)
    to_object = T[:3, 3] - obs.world_from_cam[:3, 3]
    z = float(to_object @ obs.world_from_cam[:3, 2])  # depth along the optical axis [m]
    grow = 0.5 * block_size * z / obs.K[0, 0]  # [m]
    away = to_object - (to_object @ T[:3, 2]) * T[:3, 2]
    away /= max(np.linalg.norm(away), 1e-9)  # horizontal direction from the camera through the object
    T[:3, 3] -= 0.5 * grow * away
    if fit.kind == "cylinder":  # its diameter away from the camera shrinks by `grow`: the radius by half on average
        return dataclasses.replace(fit, world_from_object=T, size=(fit.size[0] - 0.25 * grow, fit.size[1]))
    size = tuple(float(s - grow * abs(away @ T[:3, i])) if i < 2 else float(s) for i, s in enumerate(fit.size))
    return dataclasses.replace(fit, world_from_object=T, size=size)


def _box_size(fit) -> np.ndarray:
    """Full extents (x, y, z) [m] of a fit's bounding box in its frame."""
    if fit.kind == "cylinder":
        return np.array([2 * fit.size[0], 2 * fit.size[0], fit.size[1]])
    if fit.kind == "sphere":
        return np.full(3, 2 * fit.size[0])
    return np.asarray(fit.size[:3], float)


def perceive(obs: Observation, *, instruction: str | None = None, grounder=None, **options) -> Perception:
    """`perceive_scene`, then ground `instruction` (default obs.instruction) over the perceived objects with
    `grounder(instruction, {name: Attributes}) -> Grounding` (default: `grounding.ground_instruction`, the
    rule-based grounder unless an LLM endpoint is configured in the environment).

    Raises:
        GroundingError subclasses: a referent matched nothing or several objects (the message names the words).
    """
    out = perceive_scene(obs, **options)
    t = time.perf_counter()
    text = obs.instruction if instruction is None else instruction
    grounding = (grounder or ground_instruction)(text, {o.name: o.attributes for o in out.scene.objects})
    out.report.timings["grounding"] = time.perf_counter() - t
    return dataclasses.replace(out, grounding=grounding)


def _check_mode(mode: str, obs: Observation, truth: SceneSpec | None) -> None:
    if mode not in MODES:
        raise InputError(f"unknown perception mode {short(mode)}; modes: {', '.join(MODES)}")
    if not isinstance(obs, Observation):
        raise InputError(f"perception needs an Observation, got {type(obs).__name__}")
    if mode in ("depth", "segmented") and obs.depth is None:
        raise InputError(f"perception mode {mode!r} needs the observation's ground-truth depth; it has none")
    if mode == "segmented" and obs.instance_ids is None:
        raise InputError("perception mode 'segmented' needs the observation's ground-truth instance ids")
    if mode == "known" and truth is None:
        raise InputError("perception mode 'known' needs the true scene (truth=SceneSpec)")


def _geometry(fit) -> tuple:
    """(extents sorted largest first [m], height [m], hull volume [m^3]) of a fit: the extents of its primitive
    in its own frame (the hull's world-axis extents make a banana lying at 45 degrees as wide as it is long),
    the height and volume of its hull; a container's height is its fitted rim's (stray points of an object
    standing in it, at the foot of that object, raise its hull)."""
    ext = fit.mesh.extents
    own = _box_size(fit)
    height = float(own[2]) if fit.container else float(ext[2])
    return tuple(sorted((float(e) for e in own), reverse=True)), height, float(fit.mesh.volume)


def _load_robot(robot, config: PerceptionConfig):
    if robot is None:
        from tiptop_warp.robot import load_robot

        robot = load_robot(config.robot)
    return robot


def _camera_from_fk(obs: Observation, robot, report: PerceptionReport) -> Observation:
    """`obs` with world_from_cam = FK(q0) @ ee_from_cam of the robot's own model (as a real robot knows where its
    camera is); the report keeps how far the observation's own pose was from it [m, rad]."""
    mount = robot.config.camera
    T = robot.fk(obs.q0, check_limits=False)[0][robot.link_names.index(mount.ee_link)] @ mount.ee_from_cam
    R = T[:3, :3].T @ obs.world_from_cam[:3, :3]
    report.camera_offset = (float(np.linalg.norm(T[:3, 3] - obs.world_from_cam[:3, 3])),
                            float(np.arccos(np.clip(0.5 * (np.trace(R) - 1.0), -1.0, 1.0))))
    return dataclasses.replace(obs, world_from_cam=T)


def _robot_spheres(robot, obs: Observation, config: PerceptionConfig):
    """World centres [S, 3] and radii [S] [m] of the robot's collision spheres at obs.q0."""
    spheres = np.asarray(robot.spheres(obs.q0, check_limits=False), float).reshape(-1, 4)
    return spheres[:, :3], spheres[:, 3]


def _measured(out: Perception, obs: Observation, truth: SceneSpec | None) -> Perception:
    """Fill the report's quality figures where the observation carries ground truth."""
    if out.depth is not None and obs.depth is not None:
        out.report.depth = quality.depth_quality(out.depth, obs)
    if obs.instance_ids is not None:
        out.report.objects = quality.object_quality(out.scene, obs, truth)
        out.report.missed = quality.missed_objects(out.scene, obs)
    return out
