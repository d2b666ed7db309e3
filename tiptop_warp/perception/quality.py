"""Perception measured against ground truth: depth error, which true object each perceived one is, instance IoU,
centre error and hull volume ratio. Needs an observation carrying ground truth (depth, instance ids) and, for
centres and volumes, the true scene at the moment of the photograph."""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.observation import Observation
from tiptop_warp.perception.known import hull_volume
from tiptop_warp.perception.scene_model import SceneModel
from tiptop_warp.perception.types import DepthImage
from tiptop_warp.scene import SceneSpec

DEPTH_RANGE = (0.5, 0.8)  # [m] where the depth goal (median error <= 5 mm) is stated


@dataclasses.dataclass(frozen=True)
class ObjectQuality:
    """One perceived object against the true object it overlaps most (`truth` "" when it overlaps none):
    pixel IoU of the two masks; centre error [m]; hull volume / true hull volume."""

    name: str
    truth: str
    iou: float
    centre_error: float
    volume_ratio: float


def depth_quality(depth: DepthImage, obs: Observation, depth_range=DEPTH_RANGE) -> dict:
    """Median and 90th-percentile |depth - true depth| [m] over pixels whose true depth is in `depth_range`, and
    the share of those pixels with a valid estimate."""
    if obs.depth is None:
        return {}
    true = obs.depth
    sel = (true >= depth_range[0]) & (true <= depth_range[1])
    valid = sel & depth.valid
    err = np.abs(depth.depth[valid] - true[valid])
    return {"depth_median_error_m": float(np.median(err)) if err.size else float("nan"),
            "depth_p90_error_m": float(np.percentile(err, 90)) if err.size else float("nan"),
            "depth_valid_share": float(valid.sum() / max(sel.sum(), 1)), "depth_pixels": int(sel.sum())}


def match_objects(scene: SceneModel, obs: Observation) -> dict[str, str]:
    """Perceived name -> the true object whose ground-truth pixels it overlaps most ("" if none)."""
    if obs.instance_ids is None:
        return {}
    ids = obs.instance_ids.ravel()
    out = {}
    for o in scene.objects:
        hits = ids[o.pixels] if len(o.pixels) else np.zeros(0, int)
        hits = hits[hits >= 0]
        names = [obs.instance_names[i] for i in hits if obs.instance_names[i] != "table"]
        out[o.name] = max(sorted(set(names)), key=names.count) if names else ""
    return out


def object_quality(scene: SceneModel, obs: Observation, truth: SceneSpec | None) -> list[ObjectQuality]:
    """Per perceived object: its match, IoU, centre error and volume ratio (NaN where ground truth is missing)."""
    matches = match_objects(scene, obs)
    ids = obs.instance_ids.ravel() if obs.instance_ids is not None else None
    out = []
    for o in scene.objects:
        true = matches.get(o.name, "")
        iou = centre = ratio = float("nan")
        if true and ids is not None:
            mask = np.zeros(ids.size, bool)
            mask[o.pixels] = True
            gt = ids == obs.instance_id(true)
            iou = float((mask & gt).sum() / max((mask | gt).sum(), 1))
        if true and truth is not None and true in truth.names:
            spec = truth.object(true)
            corners = np.concatenate([p.corners() for p in spec.world_parts()])
            centre = float(np.linalg.norm(o.centre - 0.5 * (corners.min(axis=0) + corners.max(axis=0))))
            mine = float(o.fit.mesh.volume) if o.fit is not None else hull_volume(o.spec)
            ratio = mine / hull_volume(spec)
        out.append(ObjectQuality(o.name, true, iou, centre, ratio))
    return out


def missed_objects(scene: SceneModel, obs: Observation) -> list[str]:
    """True objects in view (with ground-truth pixels) that no perceived object matched."""
    if obs.instance_ids is None:
        return []
    seen = {v for k, v in obs.instance_names.items() if v != "table" and (obs.instance_ids == k).sum() > 50}
    return sorted(seen - set(match_objects(scene, obs).values()))


def in_true_names(atoms, matches: dict[str, str]) -> tuple:
    """Goal atoms over perceived objects renamed to the true objects they match (unmatched names and "table" as
    they are), to compare a grounded goal with an expected one."""
    from tiptop_warp.types import GoalAtom

    def rename(name: str) -> str:
        return name if name == "table" else matches.get(name) or name

    return tuple(GoalAtom(rename(a.obj), rename(a.support)) for a in atoms)
