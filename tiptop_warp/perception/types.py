"""What perception hands on (DESIGN.md section 1): the scene as seen, as frozen dataclasses of NumPy arrays.

Stages and their data, in the order they run:
  Observation -> DepthImage (depth.py) -> PointCloud (cloud.py) -> TablePlane (table.py)
  -> Segment per object (segment.py) -> ShapeFit + hull mesh (shapes.py) -> grasps (grasps.py)
  -> Attributes (grounding/attributes.py) -> PerceivedObject -> SceneModel; the instruction -> goal atoms
  (grounding/grounder.py).

Frames: world = the robot base, +z up. Pixels are flat indices v * W + u into the left image.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tiptop_warp.errors import TiptopError


class PerceptionError(TiptopError, ValueError):
    """Perception cannot go on with this observation; the subclass and the message say which stage and why."""


class DepthError(PerceptionError):
    """No usable depth: an empty or all-invalid depth image."""


class EmptyPointCloudError(PerceptionError):
    """No world points are left to perceive (nothing valid in range once the robot's own pixels are removed)."""


class NoTableError(PerceptionError):
    """No table plane is found among the points (too few inliers, or the best plane is not horizontal)."""


class NoObjectsError(PerceptionError):
    """The table is found but no object stands on it."""


@dataclasses.dataclass(frozen=True, eq=False)
class DepthImage:
    """Depth of the left camera: distance along the optical axis [m], float32 [H, W]; NaN where invalid (never 0)."""

    depth: np.ndarray
    source: str  # "stereo" or "ground truth"

    @property
    def valid(self) -> np.ndarray:
        return np.isfinite(self.depth)


@dataclasses.dataclass(frozen=True, eq=False)
class PointCloud:
    """World points of the valid pixels, the robot's own removed.

    Attributes:
        points: world positions [m], float32 [N, 3]; colours: left-image RGB, uint8 [N, 3];
        pixels: flat left-image index v * W + u of each point, int64 [N]; image_shape: (H, W).
    """

    points: np.ndarray
    colours: np.ndarray
    pixels: np.ndarray
    image_shape: tuple[int, int]

    def __len__(self) -> int:
        return len(self.points)

    def subset(self, mask_or_index) -> PointCloud:
        return PointCloud(self.points[mask_or_index], self.colours[mask_or_index], self.pixels[mask_or_index],
                          self.image_shape)


@dataclasses.dataclass(frozen=True)
class TablePlane:
    """The support plane n . p = offset (unit normal n, pointing up, [3]; offset [m]); inliers: indices into the
    cloud [M]; the table's top height `height` [m] at the inliers and their xy bounds lo, hi [m] [2]."""

    normal: np.ndarray
    offset: float
    inliers: np.ndarray
    height: float
    lo: np.ndarray
    hi: np.ndarray


@dataclasses.dataclass(frozen=True, eq=False)
class Segment:
    """One object's observed points (a subset of the cloud above the table): points / colours / pixels as in
    PointCloud; index: their indices in the cloud the segment was cut from."""

    cloud: PointCloud
    index: np.ndarray


@dataclasses.dataclass(frozen=True, eq=False)
class ShapeFit:
    """The object's geometry fitted to its points (extended down to the table).

    Attributes:
        kind: "box", "cylinder", "sphere" or "other"; container: a flat container (a rim around a low interior:
            tray, plate, bowl), planned as a tray when kind is "box".
        world_from_object: pose of the fitted primitive (its bounding-box centre; z up) [4, 4].
        size: as ObjectSpec.size for the kind (box / tray (x, y, z) full extents, cylinder (radius, height),
            sphere (radius,)) [m]; other: the hull's bounding box (x, y, z) in the object frame.
        residual: RMS distance of the points to the fitted primitive's surface [m].
        mesh: the convex hull of the extended points, world frame (a trimesh.Trimesh).
        parts: convex parts of a decomposition (trimesh.Trimesh each, world frame) or () when not decomposed.
    """

    kind: str
    container: bool
    world_from_object: np.ndarray
    size: tuple[float, ...]
    residual: float
    mesh: object
    parts: tuple = ()


@dataclasses.dataclass(frozen=True, eq=False)
class Grasps:
    """Grasps of one object, best first: world_from_tcp [G, 4, 4] (TCP z = approach, y = closing axis),
    score in (0, 1] [G], width across the fingers [m] [G], kind per grasp ("top" / "side")."""

    world_from_tcp: np.ndarray
    score: np.ndarray
    width: np.ndarray
    kind: tuple[str, ...]

    def __len__(self) -> int:
        return len(self.score)


@dataclasses.dataclass(frozen=True)
class Attributes:
    """What grounding knows of an object.

    Attributes:
        colour: colour name ("red", "blue", ...); rgb: its mean colour, floats in [0, 1] (3,);
        shape: "box", "cylinder", "sphere" or "other"; container: a flat container (tray, plate, bowl);
        extents: bounding-box full extents, sorted largest first [m] (3,); height [m]; volume [m^3];
        category: a known category name (from a `known` scene or a learned detector) or "";
        centre: the object's world position (x, y, z) [m] (world = the robot base, +x away from the robot, +y to
            its left, +z up), or () when unknown (such an object cannot take part in a spatial relation).
    """

    colour: str
    rgb: tuple[float, float, float]
    shape: str
    container: bool
    extents: tuple[float, float, float]
    height: float
    volume: float
    category: str = ""
    centre: tuple[float, float, float] = ()

    def describe(self) -> str:
        """A short phrase: "red box", "grey container"."""
        noun = self.category or ("container" if self.container else self.shape if self.shape != "other" else "object")
        return f"{self.colour} {noun}"
