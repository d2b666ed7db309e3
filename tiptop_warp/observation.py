"""What the camera hands to perception (DESIGN.md section 1): a rectified stereo pair, its calibration, where the
camera was, the robot's configuration and the instruction; optionally ground-truth depth and instance ids.

Pure NumPy (no newton, no tiptop_warp.sim): perception reads an Observation recorded from a real camera
(`Observation.load`) exactly as it reads one rendered by tiptop_warp.sim.camera.StereoCamera.

Conventions: images are row-major [H, W], pixel (row v, column u) has its centre at image coordinates (u, v)
(OpenCV), so a point p_cam in the left camera's optical frame (x right, y down, z forward) projects to
K @ p_cam / p_cam[2]. The right camera sits `baseline` metres along the left camera's +x with the same K and
orientation (a rectified parallel pair): a point at depth z appears `K[0, 0] * baseline / z` pixels further left
in the right image.
"""

from __future__ import annotations

import dataclasses
import json
import os

import numpy as np

from tiptop_warp.errors import InputError

BACKGROUND_ID = -1  # instance id of pixels that see nothing (no surface within range)
ROBOT_ID = -2  # instance id of pixels that see the robot (any link)
FORMAT = "tiptop-warp-observation/1"  # the `format` entry of a saved .npz


class ObservationError(InputError):
    """An Observation field has the wrong shape, dtype or value; the message names the field."""


@dataclasses.dataclass(frozen=True, eq=False)
class Observation:
    """One stereo snapshot of the scene and the robot, as perception consumes it.

    Attributes:
        rgb: the stereo pair (left, right), uint8, shape [2, H, W, 3].
        K: pinhole intrinsics of both (rectified) cameras [px], shape [3, 3].
        baseline: distance from the left to the right camera along the left camera's +x [m].
        world_from_cam: pose of the left camera's OpenCV optical frame (x right, y down, z forward) in the world
            (robot base) frame, shape [4, 4]; FK(q0) @ ee_from_cam.
        q0: arm configuration when the images were taken [rad], shape [dof].
        instruction: the task in words ("put the red block in the tray").
        depth: optional ground truth of the left camera: distance along the optical axis (the z of the camera
            frame) [m], float32, shape [H, W]; 0 (or inf) where no surface is seen.
        instance_ids: optional ground truth of the left camera: which thing each pixel sees, int32, shape [H, W];
            keys of `instance_names`, ROBOT_ID for robot links, BACKGROUND_ID for nothing.
        instance_names: id -> name ("table" or an object name) of the ids in `instance_ids` (ids >= 0).

    Arrays are copied and made read-only on construction; invalid fields raise ObservationError.
    """

    rgb: np.ndarray
    K: np.ndarray
    baseline: float
    world_from_cam: np.ndarray
    q0: np.ndarray
    instruction: str
    depth: np.ndarray | None = None
    instance_ids: np.ndarray | None = None
    instance_names: dict[int, str] = dataclasses.field(default_factory=dict)

    def __post_init__(self):
        rgb = _array(self.rgb, "rgb")
        if rgb.dtype != np.uint8 or rgb.ndim != 4 or rgb.shape[0] != 2 or rgb.shape[3] != 3 or 0 in rgb.shape:
            raise ObservationError(f"rgb must be a uint8 stereo pair of shape [2, H, W, 3], got {rgb.dtype} "
                                   f"{rgb.shape}")
        h, w = rgb.shape[1:3]
        self._set("rgb", rgb)
        self._set("K", _intrinsics(self.K, w, h))
        try:
            baseline = float(self.baseline)
        except (TypeError, ValueError):
            raise ObservationError(f"baseline must be a distance [m], got {self.baseline!r}") from None
        if not (np.isfinite(baseline) and baseline > 0):
            raise ObservationError(f"baseline must be a positive finite distance [m], got {baseline}")
        object.__setattr__(self, "baseline", baseline)
        self._set("world_from_cam", _rigid(self.world_from_cam, "world_from_cam"))
        q0 = _array(self.q0, "q0", np.float64)
        if q0.ndim != 1 or q0.size == 0 or not np.isfinite(q0).all():
            raise ObservationError(f"q0 must be a finite joint vector [rad] of shape [dof], got shape {q0.shape}")
        self._set("q0", q0)
        if not isinstance(self.instruction, str):
            raise ObservationError(f"instruction must be a str, got {type(self.instruction).__name__}")
        if self.depth is not None:
            depth = _array(self.depth, "depth")
            if depth.dtype != np.float32 or depth.shape != (h, w):
                raise ObservationError(f"depth must be float32 of the images' shape {(h, w)}, got {depth.dtype} "
                                       f"{depth.shape}")
            if np.isnan(depth).any() or (depth < 0).any():
                raise ObservationError("depth must be >= 0 [m] (0 or inf where nothing is seen), without NaN")
            self._set("depth", depth)
        names = self._names()
        if self.instance_ids is not None:
            ids = _array(self.instance_ids, "instance_ids")
            if ids.dtype != np.int32 or ids.shape != (h, w):
                raise ObservationError(f"instance_ids must be int32 of the images' shape {(h, w)}, got {ids.dtype} "
                                       f"{ids.shape}")
            unknown = set(np.unique(ids).tolist()) - set(names) - {BACKGROUND_ID, ROBOT_ID}
            if unknown:
                raise ObservationError(f"instance_ids holds ids {sorted(unknown)} that instance_names does not name "
                                       f"(named: {sorted(names)}; {BACKGROUND_ID} background, {ROBOT_ID} robot)")
            self._set("instance_ids", ids)
        object.__setattr__(self, "instance_names", names)

    # ---------------------------------------------------------------- helpers
    def _set(self, name: str, a: np.ndarray) -> None:
        a = np.array(a, copy=True)
        a.flags.writeable = False
        object.__setattr__(self, name, a)

    def _names(self) -> dict[int, str]:
        if not isinstance(self.instance_names, dict):
            raise ObservationError(f"instance_names must be a dict id -> name, got "
                                   f"{type(self.instance_names).__name__}")
        out = {}
        for k, v in self.instance_names.items():
            if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 0:
                raise ObservationError(f"instance_names keys must be ids >= 0, got {k!r}")
            if not isinstance(v, str) or not v:
                raise ObservationError(f"instance_names[{k}] must be a non-empty name, got {v!r}")
            out[int(k)] = v
        if len(set(out.values())) != len(out):
            raise ObservationError(f"instance_names has repeated names: {sorted(out.values())}")
        return out

    @property
    def height(self) -> int:
        """Image height H [px]."""
        return int(self.rgb.shape[1])

    @property
    def width(self) -> int:
        """Image width W [px]."""
        return int(self.rgb.shape[2])

    @property
    def has_oracle(self) -> bool:
        """Whether ground-truth depth and instance ids are present."""
        return self.depth is not None and self.instance_ids is not None

    def instance_id(self, name: str) -> int:
        """The instance id of `name` ("table" or an object); ObservationError if it has none."""
        for k, v in self.instance_names.items():
            if v == name:
                return k
        raise ObservationError(f"no instance named {name!r}; named: {', '.join(self.instance_names.values())}")

    # ---------------------------------------------------------------- files
    def save(self, path: str | os.PathLike) -> str:
        """Write a compressed .npz (".npz" is appended when missing); returns the path written."""
        path = os.fspath(path)
        if not path.endswith(".npz"):
            path += ".npz"
        meta = {"format": FORMAT, "instruction": self.instruction, "baseline": self.baseline,
                "instance_names": {str(k): v for k, v in self.instance_names.items()}}
        arrays = {"rgb": self.rgb, "K": self.K, "world_from_cam": self.world_from_cam, "q0": self.q0,
                  "meta": np.array(json.dumps(meta))}
        if self.depth is not None:
            arrays["depth"] = self.depth
        if self.instance_ids is not None:
            arrays["instance_ids"] = self.instance_ids
        np.savez_compressed(path, **arrays)
        return path

    @classmethod
    def load(cls, path: str | os.PathLike) -> Observation:
        """Read a file written by `save` (fields are validated as on construction)."""
        path = os.fspath(path)
        try:
            with np.load(path, allow_pickle=False) as f:
                data = {k: f[k] for k in f.files}
        except (OSError, ValueError) as e:
            raise ObservationError(f"cannot read observation file {path!r}: {e}") from None
        missing = {"rgb", "K", "world_from_cam", "q0", "meta"} - set(data)
        if missing:
            raise ObservationError(f"{path!r} is not an observation file: missing {sorted(missing)}")
        try:
            meta = json.loads(str(data["meta"]))
            if meta.get("format") != FORMAT:
                raise ObservationError(f"{path!r}: unknown format {meta.get('format')!r}, expected {FORMAT!r}")
            names = {int(k): v for k, v in meta["instance_names"].items()}
            instruction, baseline = meta["instruction"], meta["baseline"]
        except (ValueError, KeyError, TypeError, AttributeError) as e:
            raise ObservationError(f"{path!r}: malformed metadata: {e}") from None
        return cls(rgb=data["rgb"], K=data["K"], baseline=baseline, world_from_cam=data["world_from_cam"],
                   q0=data["q0"], instruction=instruction, depth=data.get("depth"),
                   instance_ids=data.get("instance_ids"), instance_names=names)


def _array(a, name: str, dtype=None) -> np.ndarray:
    try:
        return np.asarray(a, dtype=dtype)
    except (TypeError, ValueError):
        raise ObservationError(f"{name} must be an array, got {type(a).__name__}") from None


def _intrinsics(K, width: int, height: int) -> np.ndarray:
    K = _array(K, "K", np.float64)
    if K.shape != (3, 3) or not np.isfinite(K).all():
        raise ObservationError(f"K must be a finite 3x3 matrix, got shape {K.shape}")
    if K[0, 0] <= 0 or K[1, 1] <= 0:
        raise ObservationError(f"K's focal lengths must be positive [px], got fx {K[0, 0]}, fy {K[1, 1]}")
    if K[1, 0] != 0 or K[2, 0] != 0 or K[2, 1] != 0 or K[2, 2] != 1:
        raise ObservationError(f"K must be upper triangular with K[2, 2] = 1 (a pinhole matrix), got {K.tolist()}")
    if not (0 <= K[0, 2] <= width and 0 <= K[1, 2] <= height):
        raise ObservationError(f"K's principal point ({K[0, 2]}, {K[1, 2]}) lies outside the {width}x{height} image")
    return K


def _rigid(T, name: str) -> np.ndarray:
    T = _array(T, name, np.float64)
    if T.shape != (4, 4) or not np.isfinite(T).all():
        raise ObservationError(f"{name} must be a finite 4x4 transform, got shape {T.shape}")
    R = T[:3, :3]
    if np.abs(R @ R.T - np.eye(3)).max() > 1e-5 or np.linalg.det(R) < 0 or np.abs(T[3] - (0, 0, 0, 1)).max() > 1e-9:
        raise ObservationError(f"{name} must be a rigid transform (orthonormal rotation, det +1, last row 0 0 0 1)")
    return T
