"""Primitive fits to an object's outline in the image: which solid's projection covers its silhouette best.

Stereo block matching blurs an object's depth over its matching window (9 px, 7-11 mm at 0.6-0.9 m): the top of
a 4-5 cm cube is domed and its corners lose their depth (the left-right check drops them), so in 3D its outline
looks round and a cylinder fits its points about as well as a box. The image itself is sharp: a cube's
silhouette is a polygon with straight edges, a can's has elliptic ends. So the kind is decided in the image,
by analysis by synthesis (fitting a model's projection to the observed silhouette, as in shape-from-silhouette,
A. Laurentini, "The visual hull concept for silhouette-based image understanding", IEEE TPAMI 16(2), 1994):

1. the silhouette: the pixels within GROW px of the object's depth pixels whose brightness-normalised CIELAB
   colour is nearer the object's median colour than the table's (segment.normalised_lab), and not another
   object's, joined to its depth pixels, closed and hole-filled; none when the object has the table's colour;
2. for each kind an upright solid resting on the table with the object's top height (from 3D): a box
   (centre, yaw, two sides), a cylinder (centre, radius), a ball (centre, radius; its centre one radius up);
   its exact silhouette under the pinhole camera (the convex hull of the projected corners, rims, or the
   sphere's tangent circle) is rasterised and its intersection over union with the observed silhouette is
   maximised by Nelder-Mead over those parameters (pixels of other objects, which may hide it, count for
   neither);
3. the kind is the one whose best projection overlaps most; its parameters are the object's footprint.
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np
from scipy import ndimage
from scipy.optimize import minimize

GROW = 7  # [px] how far past its depth pixels an object's silhouette may reach (half a matching window + 2)
PAD = 12  # [px] margin of the crop the fits are rasterised in
RIM_SAMPLES = 72  # points per circle of a projected rim
MAX_EVALUATIONS = 160  # Nelder-Mead evaluations per start


@dataclasses.dataclass(frozen=True, eq=False)
class CameraView:
    """The left image the segments were found in.

    Attributes:
        lab: brightness-normalised CIELAB of each pixel, float32 [H, W, 3] (segment.normalised_lab).
        K: intrinsics [px] [3, 3]; world_from_cam: the left camera's optical frame (x right, y down, z forward) in
            the world [4, 4].
        taken: pixels that belong to some segment, bool [H * W] (others' pixels may hide an object).
        table_lab: the table's normalised CIELAB colour (3,); colour_threshold: [deltaE] colours nearer than this
            to the table's are not told apart from it.
    """

    lab: np.ndarray
    K: np.ndarray
    world_from_cam: np.ndarray
    taken: np.ndarray
    table_lab: np.ndarray
    colour_threshold: float = 25.0


@dataclasses.dataclass(frozen=True, eq=False)
class Silhouette:
    """An object's silhouette in a crop of the image: mask bool [h, w], valid bool [h, w] (pixels no other object
    takes), origin (u, v) [px] of the crop's corner."""

    mask: np.ndarray
    valid: np.ndarray
    origin: np.ndarray


def silhouette(pixels: np.ndarray, view: CameraView) -> Silhouette | None:
    """The silhouette of the object whose depth pixels (flat indices [N]) are given (module docstring, step 1);
    None when its colour is the table's (no colour edge to follow)."""
    H, W = view.lab.shape[:2]
    lab = view.lab.reshape(-1, 3)
    colour = np.median(lab[pixels], axis=0)
    if np.linalg.norm(colour - view.table_lab) < view.colour_threshold:
        return None
    v, u = np.divmod(np.asarray(pixels), W)
    v0, v1 = max(v.min() - GROW - PAD, 0), min(v.max() + GROW + PAD + 1, H)
    u0, u1 = max(u.min() - GROW - PAD, 0), min(u.max() + GROW + PAD + 1, W)
    own = np.zeros((v1 - v0, u1 - u0), np.uint8)
    own[v - v0, u - u0] = 1
    k = 2 * GROW + 1
    near = cv2.dilate(own, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k))).astype(bool)
    crop = view.lab[v0:v1, u0:u1]
    to_object = np.linalg.norm(crop - colour, axis=2)
    others = view.taken.reshape(H, W)[v0:v1, u0:u1] & ~own.astype(bool)
    alike = near & (to_object < np.linalg.norm(crop - view.table_lab, axis=2)) & ~others
    mask = cv2.morphologyEx((alike | own.astype(bool)).astype(np.uint8), cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
    mask = ndimage.binary_fill_holes(mask)
    labels, count = ndimage.label(mask)
    if count > 1:  # the component holding most of the depth pixels
        mask = labels == np.argmax(np.bincount(labels[own.astype(bool)], minlength=count + 1)[1:]) + 1
    return Silhouette(mask & ~others, ~others, np.array([u0, v0], float))


# ---------------------------------------------------------------------------- projected solids
_ANGLES = np.linspace(0.0, 2.0 * np.pi, RIM_SAMPLES, endpoint=False)
_UNIT = np.column_stack([np.cos(_ANGLES), np.sin(_ANGLES)])  # the unit circle [RIM_SAMPLES, 2]


def _circle(centre: np.ndarray, radius: float, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """RIM_SAMPLES points [n, 3] of the circle of `radius` about `centre` in the plane of unit axes a, b."""
    return centre + radius * (_UNIT[:, :1] * a + _UNIT[:, 1:] * b)


def _plane_axes(normal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a = np.array([normal[1], -normal[0], 0.0]) if abs(normal[2]) < 0.9 else np.array([0.0, normal[2], -normal[1]])
    a /= np.linalg.norm(a)
    return a, np.array([normal[1] * a[2] - normal[2] * a[1], normal[2] * a[0] - normal[0] * a[2],
                        normal[0] * a[1] - normal[1] * a[0]])


def solid_outline(kind: str, params: np.ndarray, top: float, world_from_table: np.ndarray,
                  camera: np.ndarray) -> np.ndarray:
    """World points [n, 3] whose projections' convex hull is the silhouette of the solid of `kind`: "box" params
    (x, y, yaw, side_x, side_y), "cylinder" (x, y, radius), "sphere" (x, y, radius), table-frame [m, rad], resting
    on the table (z = 0) with height `top` [m] (a sphere: its diameter); camera: its centre, world [3]."""
    R, o = world_from_table[:3, :3], world_from_table[:3, 3]
    if kind == "box":
        x, y, yaw, a, b = params
        c, s = np.cos(yaw), np.sin(yaw)
        corners = np.array([[sa * 0.5 * abs(a), sb * 0.5 * abs(b)] for sa in (-1, 1) for sb in (-1, 1)])
        xy = corners @ np.array([[c, s], [-s, c]]) + (x, y)
        local = np.concatenate([np.column_stack([xy, np.full(4, z)]) for z in (0.0, top)])
        return local @ R.T + o
    if kind == "cylinder":
        x, y, r = params
        ring = np.column_stack([x + abs(r) * _UNIT[:, 0], y + abs(r) * _UNIT[:, 1]])
        local = np.concatenate([np.column_stack([ring, np.full(RIM_SAMPLES, z)]) for z in (0.0, top)])
        return local @ R.T + o
    x, y, r = params  # the tangent circle of the cone from the camera to the ball
    centre = o + R @ np.array([x, y, abs(r)])
    d = camera - centre
    dist2 = float(d @ d)
    r = min(abs(r), 0.999 * np.sqrt(dist2))
    a, b = _plane_axes(d / np.sqrt(dist2))
    return _circle(centre + (r * r / dist2) * d, r * np.sqrt(1.0 - r * r / dist2), a, b)


def project(points: np.ndarray, view: CameraView) -> np.ndarray:
    """Pixel coordinates (u, v) [n, 2] of world points [n, 3] (in front of the camera)."""
    T = view.world_from_cam
    p = (np.asarray(points, float) - T[:3, 3]) @ T[:3, :3]
    return p[:, :2] / np.maximum(p[:, 2:3], 1e-6) * np.diag(view.K)[:2] + view.K[:2, 2]


def overlap(kind: str, params, top: float, world_from_table: np.ndarray, sil: Silhouette, view: CameraView) -> float:
    """Intersection over union of the solid's rasterised silhouette with the observed one, over valid pixels."""
    uv = project(solid_outline(kind, np.asarray(params, float), top, world_from_table, view.world_from_cam[:3, 3]),
                 view) - sil.origin
    model = np.zeros(sil.mask.shape, np.uint8)
    cv2.fillPoly(model, [cv2.convexHull(np.round(uv).astype(np.int32))], 1)
    model = model.astype(bool) & sil.valid
    return float((model & sil.mask).sum()) / float(max((model | sil.mask).sum(), 1))


def fit_outline(kind: str, start: np.ndarray, steps, top: float, world_from_table: np.ndarray, sil: Silhouette,
                view: CameraView) -> tuple[float, np.ndarray]:
    """(best overlap, its params) of a solid of `kind` from `start`, Nelder-Mead with a first simplex of `steps`."""
    start = np.asarray(start, float)
    simplex = np.vstack([start, start + np.diag(np.asarray(steps, float))])
    res = minimize(lambda p: -overlap(kind, p, top, world_from_table, sil, view), start, method="Nelder-Mead",
                   options=dict(initial_simplex=simplex, xatol=1e-4, fatol=1e-4, maxfev=MAX_EVALUATIONS))
    return -float(res.fun), np.asarray(res.x, float)


def outline_fits(sil: Silhouette, view: CameraView, top: float, world_from_table: np.ndarray, box_start,
                 circle_start) -> dict:
    """kind -> (overlap, params) for box, cylinder and sphere (module docstring, step 2). box_start: (x, y, yaw,
    side_x, side_y) of the 3D box fit (also tried turned by 45 degrees: a square's other local optimum);
    circle_start: (x, y, radius) of the 3D circle fit [m, rad], table frame."""
    x, y, yaw, a, b = box_start
    side = 0.5 * (a + b)
    starts = [np.array([x, y, yaw, a, b]), np.array([x, y, yaw + 0.25 * np.pi, side, side])]
    step_box, step_round = (0.004, 0.004, 0.15, 0.006, 0.006), (0.004, 0.004, 0.004)
    box = max((fit_outline("box", s, step_box, top, world_from_table, sil, view) for s in starts),
              key=lambda f: f[0])
    cx, cy, r = circle_start
    return {"box": box,
            "cylinder": fit_outline("cylinder", np.array([cx, cy, r]), step_round, top, world_from_table, sil, view),
            "sphere": fit_outline("sphere", np.array([cx, cy, 0.5 * top]), step_round, top, world_from_table, sil,
                                  view)}
