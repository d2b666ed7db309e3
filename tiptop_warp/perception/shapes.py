"""An object's geometry from its observed points: hull mesh, optional convex decomposition, primitive class and size.

One wrist camera sees each object from one side (its top and the sides facing the camera). As TiPToP does, the
points are extended down to the table (each point also projected onto the plane, or a column of points under it)
so the convex hull reaches the table and closes the unseen back.

Decomposition ("coacd"): the hull of the extended points is convex, so decomposing it gives it back. Instead a
2.5D surface keeps the concavity the camera saw: a height map over the table (per xy cell of `cell` metres the
top height of the points in it, cells enclosed by the footprint filled from their nearest neighbour), extruded
down to the table as one watertight mesh (corner heights the mean of the adjacent cells, walls down to the table
around the footprint, a flat bottom). coacd decomposes that mesh. Overhangs (a mug's handle) are filled down to
the table, which is right for a planner that sets objects on the table.

Classification, all in the table frame (z = the plane's normal, height above the plane):
  box: yaw from a minimum-area rectangle of the points' xy (cv2.minAreaRect), faces refined to the median of the
      side points seen near them, top at the median of the highest points; z from the table to the top;
  cylinder: upright, circle fitted (geometric least squares) to the points within OUTLINE_BAND of the footprint's
      outline (the top rim and the silhouette), top as for the box;
  sphere: least-squares sphere (algebraic start, Gauss-Newton on the geometric distance);
  with the image (a CameraView, ShapeConfig.classifier "outline"): the kind is the solid whose projection
      overlaps the object's image silhouette most, its footprint (centre, yaw, sides or radius) the best
      projection's, its height the top's (perception.outline: stereo rounds a small cube's outline in 3D, the
      image keeps its corners); "other" when no projection overlaps `min_overlap` of the silhouette;
  without it (or for an object of the table's colour, whose silhouette cannot be traced): the kind whose RMS
      |signed distance| of the observed points to its solid is smallest, when that is within `fit_tolerance`;
      else "other" (size: the hull's extents in the box frame);
  container: the median-height map (robust to depth noise) has a raised border and an interior whose median is
      lower than the rim by more than `container_depth`, and the rim height is below `container_flatness` times
      the narrower horizontal extent (flat: tray, plate, bowl) -> kind "box", container True, size (x, y, rim
      height); its box fitted again to the points of the cells its rim encloses (in its footprint opened by a
      1 cm disc: without the streaks of table texture stereo drags to the rim's depth, which stay low), its rim
      height from the median map's border;
      a deep container (a mug, a bin: not flat) must show a floor under its rim by DEEP_DEPTH and DEEP_SHARE of
      its height; a round one (its footprint fills its circle better than its rectangle: bowl, mug) is kind
      "cylinder", size (radius, rim height), its circle fitted to the opened footprint (without the handle).
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np
import trimesh
from scipy import ndimage
from scipy.spatial import ConvexHull

from tiptop_warp.errors import InputError
from tiptop_warp.perception.occlusion import hidden_cells
from tiptop_warp.perception.outline import CameraView, outline_fits, silhouette
from tiptop_warp.perception.types import PerceptionError, Segment, ShapeFit, TablePlane

KINDS = ("box", "cylinder", "sphere")
OUTLINE_BAND = 0.003  # [m] points this close to the xy outline are the cylinder fit's rim points
TOP_BAND = 0.01  # [m] points this far under the highest are the top face's
MIN_POINTS = 10
DEEP_DEPTH = 0.02  # [m] a container taller than it is flat shows a floor at least this far under its rim
DEEP_SHARE = 0.25  # ... and at least this share of its height
RIM_BAND = 0.01  # [m] points this far under a round container's rim are its rim ring (its circle's points)
RIM_WALL = 0.005  # [m] the wall thickness assumed for a rim ring (the ring is the wall's middle)


class ShapeFitError(PerceptionError):
    """An object's points are too few or degenerate to fit a shape to."""


@dataclasses.dataclass(frozen=True)
class ShapeConfig:
    """Options of `fit_shape`.

    Attributes:
        decomposition: "hull" (no decomposition) or "coacd" (convex parts of the height-map mesh).
        coacd_threshold: coacd's concavity threshold (smaller: more, tighter parts).
        fit_tolerance: largest RMS distance [m] of the points to a primitive for it to be accepted.
        down_step: spacing [m] of the column of points under each point down to the table; 0: each point is
            projected onto the table only (the hull is the same; columns give denser walls).
        cell: height-map cell [m]; container_depth: how far [m] a container's floor (the median of its interior
        cells' median heights) is below its rim at least; container_flatness: a container's rim height is at most
        this share of its narrower horizontal side (trays, plates, bowls are flat; a box's top face is no floor).
        min_fill: least share of a box's or cylinder's top that the points' footprint must cover (an L-shape fits
            its bounding box's faces closely but fills 60 % of its top; stereo noise inflates the footprint, so
            this separates concave outlines, not a box from a cylinder).
        classifier: "outline" (with a CameraView: the kind whose projection overlaps the image silhouette most,
            perception.outline) or "rms" (the smallest RMS distance of the points, the rule without an image).
        min_overlap: least intersection over union of the best solid's projection with the silhouette; below it
            the object is "other" (a banana's best box covers 60-75 %).
    """

    decomposition: str = "hull"
    coacd_threshold: float = 0.1
    fit_tolerance: float = 0.005
    down_step: float = 0.0
    cell: float = 0.005
    container_depth: float = 0.005
    container_flatness: float = 0.5
    min_fill: float = 0.75
    classifier: str = "outline"
    min_overlap: float = 0.85

    def __post_init__(self):
        if self.decomposition not in ("hull", "coacd"):
            raise InputError(f"decomposition is 'hull' or 'coacd', got {self.decomposition!r}")
        if self.classifier not in ("outline", "rms"):
            raise InputError(f"classifier is 'outline' or 'rms', got {self.classifier!r}")
        for name in ("coacd_threshold", "fit_tolerance", "cell", "container_depth", "container_flatness", "min_fill",
                     "min_overlap"):
            if not np.isfinite(getattr(self, name)) or getattr(self, name) <= 0:
                raise InputError(f"ShapeConfig.{name} must be positive, got {getattr(self, name)}")
        if not np.isfinite(self.down_step) or self.down_step < 0:
            raise InputError(f"ShapeConfig.down_step must be >= 0, got {self.down_step}")


# ---------------------------------------------------------------------------- table frame
def world_from_table(table: TablePlane) -> np.ndarray:
    """Frame [4, 4] with z the table's normal, x the world x projected on the plane, origin on the plane."""
    n = np.asarray(table.normal, float) / np.linalg.norm(table.normal)
    x = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = x - (x @ n) * n
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, np.cross(n, x), n])
    T[:3, 3] = n * table.offset
    return T


def to_table(points: np.ndarray, table: TablePlane) -> np.ndarray:
    """World points [N, 3] in the table frame (z = height above the plane) [N, 3] float64."""
    T = world_from_table(table)
    return (np.asarray(points, float) - T[:3, 3]) @ T[:3, :3]


def extend_to_table(points: np.ndarray, table: TablePlane, step: float = 0.0) -> np.ndarray:
    """The points with, under each, its projection on the table (`step` 0) or a column of points `step` [m]
    apart down to it; world frame, float64 [M, 3]."""
    p = np.asarray(points, float)
    n = np.asarray(table.normal, float) / np.linalg.norm(table.normal)
    h = p @ n - table.offset
    if step <= 0:
        return np.concatenate([p, p - h[:, None] * n])
    k = np.maximum(np.ceil(np.maximum(h, 0.0) / step).astype(int), 1)
    owner = np.repeat(np.arange(len(p)), k)
    frac = (np.arange(len(owner)) - np.repeat(np.cumsum(k) - k, k)) / np.repeat(k, k)  # 0 .. (k-1)/k
    below = p[owner] - ((1.0 - frac) * h[owner])[:, None] * n  # from the table (frac 0) up towards the point
    return np.concatenate([p, below])


def wall_points(points: np.ndarray, table: TablePlane, step: float = 0.004, cell: float = 0.005) -> np.ndarray:
    """Columns of points `step` [m] apart from the highest point of each cell on the footprint's outline down to
    the table (the walls the camera does not see, closing the object's back for grasp sampling), world frame
    [M, 3] float64; none inside the footprint (they would be inside the object)."""
    local = to_table(points, table)
    h, origin = height_map(local, cell)
    h = fill_footprint(h)
    foot = np.isfinite(h)
    outline = foot & ~ndimage.binary_erosion(foot)
    ij = np.floor((local[:, :2] - origin) / cell).astype(int)
    flat = np.ravel_multi_index(ij.T, h.shape)
    order = np.lexsort((-local[:, 2], flat))  # by cell, highest first
    first = order[np.r_[True, np.diff(flat[order]) != 0]]
    tops = local[first[outline.ravel()[flat[first]]]]
    if len(tops) == 0:
        return np.zeros((0, 3))
    cols = []
    for t in tops:
        z = np.arange(t[2] - step, 0.0, -step)
        cols.append(np.column_stack([np.tile(t[:2], (len(z), 1)), z]))
    col = np.concatenate(cols) if cols else np.zeros((0, 3))
    T = world_from_table(table)
    return col @ T[:3, :3].T + T[:3, 3]


# ---------------------------------------------------------------------------- height map
def height_map(local: np.ndarray, cell: float, statistic: str = "top"):
    """Top height per xy cell of table-frame points [N, 3]: (heights [nx, ny], NaN where no point is; origin [2]
    of cell (0, 0)'s corner [m]). A cell's height is the mean of its points within 4 mm of its highest, or with
    statistic "median" the median of its points (robust to depth noise, which biases the top upwards)."""
    origin = local[:, :2].min(0) - cell
    ij = np.floor((local[:, :2] - origin) / cell).astype(int)
    shape = tuple(ij.max(0) + 2)
    flat = np.ravel_multi_index(ij.T, shape)
    if statistic == "median":
        order = np.lexsort((local[:, 2], flat))
        cells, start, count = np.unique(flat[order], return_index=True, return_counts=True)
        h = np.full(shape[0] * shape[1], np.nan)
        h[cells] = local[order[start + count // 2], 2]
        return h.reshape(shape), origin
    top = np.full(shape[0] * shape[1], -np.inf)
    np.maximum.at(top, flat, local[:, 2])
    near = local[:, 2] > top[flat] - 0.004
    s, c = np.zeros_like(top), np.zeros_like(top)
    np.add.at(s, flat[near], local[near, 2])
    np.add.at(c, flat[near], 1.0)
    h = np.where(c > 0, s / np.maximum(c, 1), np.nan).reshape(shape)
    return h, origin


def fill_footprint(h: np.ndarray) -> np.ndarray:
    """Heights with the empty cells enclosed by the footprint given their nearest seen cell's height, and cells
    touching only diagonally joined (so the extruded mesh is a manifold)."""
    seen = np.isfinite(h)
    inside = ndimage.binary_fill_holes(ndimage.binary_closing(seen, iterations=1)) | seen
    _, (ii, jj) = ndimage.distance_transform_edt(~seen, return_indices=True)
    out = np.where(inside, h[ii, jj], np.nan)
    occ = np.isfinite(out)
    a, b, c, d = occ[:-1, :-1], occ[1:, :-1], occ[:-1, 1:], occ[1:, 1:]
    for i, j in zip(*np.nonzero((a & d & ~b & ~c) | (b & c & ~a & ~d))):
        block = out[i:i + 2, j:j + 2]
        block[np.isnan(block)] = np.nanmin(block)
    return out


def heightfield_mesh(h: np.ndarray, origin: np.ndarray, cell: float) -> trimesh.Trimesh:
    """Watertight mesh of the height map extruded down to z = 0 (table frame): top from corner heights (mean of the
    adjacent cells), walls around the footprint (a quarter cell inside the cells' outline), a flat bottom."""
    occ = np.isfinite(h)
    nx, ny = h.shape
    hs, cs = np.zeros((nx + 1, ny + 1)), np.zeros((nx + 1, ny + 1))
    shift = np.zeros((nx + 1, ny + 1, 2))  # sum of the adjacent cells' centres relative to the corner
    for di in (0, 1):
        for dj in (0, 1):
            hs[di:di + nx, dj:dj + ny] += np.where(occ, h, 0.0)
            cs[di:di + nx, dj:dj + ny] += occ
            shift[di:di + nx, dj:dj + ny] += occ[..., None] * (0.5 - np.array([di, dj]))
    used = cs > 0
    vid = -np.ones((nx + 1, ny + 1), int)
    vid[used] = np.arange(used.sum())
    ci, cj = np.nonzero(used)
    # outline corners move a quarter cell inwards (half way to their cells' centres): a cell on the outline is
    # on average half covered, and a one-cell-wide wall keeps half its width
    xy = origin + cell * (np.column_stack([ci, cj]) + 0.5 * shift[used] / cs[used][:, None])
    top = np.column_stack([xy, hs[used] / cs[used]])
    bottom = np.column_stack([xy, np.zeros(len(xy))])
    nv = len(xy)
    i, j = np.nonzero(occ)
    a, b, c, d = vid[i, j], vid[i + 1, j], vid[i + 1, j + 1], vid[i, j + 1]
    faces = [np.column_stack([a, b, c]), np.column_stack([a, c, d]),
             np.column_stack([a, c, b]) + nv, np.column_stack([a, d, c]) + nv]
    pad = np.pad(occ, 1)
    for (di, dj), (P, Q) in (((0, -1), (a, b)), ((1, 0), (b, c)), ((0, 1), (c, d)), ((-1, 0), (d, a))):
        wall = ~pad[i + 1 + di, j + 1 + dj]
        p, q = P[wall], Q[wall]
        faces += [np.column_stack([p + nv, q + nv, q]), np.column_stack([p + nv, q, p])]
    return trimesh.Trimesh(np.concatenate([top, bottom]), np.concatenate(faces), process=True)


def decompose(mesh: trimesh.Trimesh, threshold: float) -> tuple[trimesh.Trimesh, ...]:
    """Convex parts of `mesh` by coacd (each the convex hull of a part's vertices)."""
    import coacd

    coacd.set_log_level("error")
    parts = coacd.run_coacd(coacd.Mesh(np.asarray(mesh.vertices, float), np.asarray(mesh.faces, int)),
                            threshold=threshold, seed=0, mcts_iterations=60, resolution=1000)
    return tuple(trimesh.Trimesh(v, f).convex_hull for v, f in parts)


# ---------------------------------------------------------------------------- primitive fits
def _top(z: np.ndarray) -> float:
    hi = np.percentile(z, 99.0)
    return float(np.median(z[z > hi - TOP_BAND]))


def _rot2(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s], [s, c]])


def _wrap_yaw(yaw: float) -> float:
    return float((yaw + 0.5 * np.pi) % np.pi - 0.5 * np.pi)


def _box_sdf(u: np.ndarray, half: np.ndarray) -> np.ndarray:
    d = np.abs(u) - half
    return np.linalg.norm(np.maximum(d, 0.0), axis=1) + np.minimum(d.max(1), 0.0)


def fit_box(local: np.ndarray, top: float):
    """Upright box of table-frame points [N, 3]: (centre [3], yaw, size [3], rms)."""
    (cx, cy), _, angle = cv2.minAreaRect(local[:, :2].astype(np.float32))
    yaw, c = _wrap_yaw(np.radians(angle)), np.array([cx, cy])
    R = _rot2(yaw)
    u = (local[:, :2] - c) @ R  # box-frame xy
    lo, hi = np.percentile(u, 0.5, axis=0), np.percentile(u, 99.5, axis=0)
    side = local[:, 2] < top - TOP_BAND
    for k in (0, 1):  # a face seen from the side sits at the median of the side points near it
        for bound, face in ((lo, lo[k]), (hi, hi[k])):
            near = side & (np.abs(u[:, k] - face) < 0.01)
            if near.sum() >= 15:
                bound[k] = np.median(u[near, k])
    centre_xy = c + R @ (0.5 * (lo + hi))
    size = np.array([*(hi - lo), top])
    q = np.column_stack([(local[:, :2] - centre_xy) @ R, local[:, 2] - 0.5 * top])
    rms = float(np.sqrt(np.mean(_box_sdf(q, 0.5 * size) ** 2)))
    return np.array([*centre_xy, 0.5 * top]), yaw, size, rms


def _outline_points(xy: np.ndarray) -> np.ndarray:
    hull = ConvexHull(xy)
    eq = hull.equations  # a x + b y + c <= 0 inside, (a, b) unit
    dist = -(xy @ eq[:, :2].T + eq[:, 2]).max(1)
    return xy[dist < OUTLINE_BAND]


def fit_circle(xy: np.ndarray, iterations: int = 10):
    """Least-squares circle of points [N, 2]: (centre [2], radius); algebraic (Kasa) start, Gauss-Newton."""
    A = np.column_stack([2 * xy, np.ones(len(xy))])
    sol = np.linalg.lstsq(A, (xy ** 2).sum(1), rcond=None)[0]
    c, r = sol[:2], np.sqrt(max(sol[2] + sol[:2] @ sol[:2], 1e-12))
    for _ in range(iterations):
        d = xy - c
        rho = np.maximum(np.linalg.norm(d, axis=1), 1e-12)
        J = np.column_stack([-d / rho[:, None], -np.ones(len(xy))])
        step = np.linalg.lstsq(J, -(rho - r), rcond=None)[0]
        c, r = c + step[:2], r + step[2]
    return c, float(abs(r))


def fit_cylinder(local: np.ndarray, top: float):
    """Upright cylinder of table-frame points: (centre [3], radius, height, rms)."""
    rim = _outline_points(local[:, :2])
    c, r = fit_circle(rim if len(rim) >= MIN_POINTS else local[:, :2])
    return np.array([*c, 0.5 * top]), r, top, float(np.sqrt(np.mean(_cylinder_sdf(local, c, r, top) ** 2)))


def _cylinder_sdf(local: np.ndarray, c: np.ndarray, r: float, top: float) -> np.ndarray:
    radial = np.linalg.norm(local[:, :2] - c, axis=1) - r
    axial = np.abs(local[:, 2] - 0.5 * top) - 0.5 * top
    return np.hypot(np.maximum(radial, 0), np.maximum(axial, 0)) + np.minimum(np.maximum(radial, axial), 0)


def fit_sphere(p: np.ndarray, iterations: int = 10):
    """Least-squares sphere of points [N, 3]: (centre [3], radius, rms)."""
    A = np.column_stack([2 * p, np.ones(len(p))])
    sol = np.linalg.lstsq(A, (p ** 2).sum(1), rcond=None)[0]
    c, r = sol[:3], np.sqrt(max(sol[3] + sol[:3] @ sol[:3], 1e-12))
    for _ in range(iterations):
        d = p - c
        rho = np.maximum(np.linalg.norm(d, axis=1), 1e-12)
        J = np.column_stack([-d / rho[:, None], -np.ones(len(p))])
        step = np.linalg.lstsq(J, -(rho - r), rcond=None)[0]
        c, r = c + step[:3], r + step[3]
    r = float(abs(r))
    return c, r, float(np.sqrt(np.mean((np.linalg.norm(p - c, axis=1) - r) ** 2)))


def footprint_area(h: np.ndarray, cell: float) -> float:
    """Area [m^2] of a height map's footprint: its cells less half a cell along the outline (a cell on the
    outline is on average half covered)."""
    occ = np.pad(np.isfinite(h), 1)
    edges = np.sum(occ[1:, :] != occ[:-1, :]) + np.sum(occ[:, 1:] != occ[:, :-1])
    return float(occ.sum() * cell ** 2 - 0.5 * edges * cell ** 2)


def opened_footprint(h: np.ndarray, config: ShapeConfig, radius: float = 0.01) -> np.ndarray:
    """The footprint of a height map [nx, ny] opened by a disc of `radius` [m]: less its protrusions thinner than
    2 * radius (bool mask [nx, ny])."""
    foot = np.isfinite(fill_footprint(h))
    k = max(1, int(round(radius / config.cell)))
    disc = np.hypot(*np.mgrid[-k:k + 1, -k:k + 1]) <= k
    return ndimage.binary_opening(foot, structure=disc)


def rim_footprint(h: np.ndarray, rim: float, fill: bool = True) -> np.ndarray:
    """The cells a deep container's rim encloses (bool mask [nx, ny]): those at least half the rim's height, closed
    and with their holes (the floor) filled (`fill`; without it, the closed rim alone). Table texture that stereo
    drags along the outside stays low and is left out, however wide it is."""
    pad = 3  # closing erodes cells at the array's border: a wall along the grid's edge must stay
    high = np.pad(np.nan_to_num(h, nan=-1.0) >= 0.5 * rim, pad)
    closed = ndimage.binary_closing(high, iterations=2)
    return (ndimage.binary_fill_holes(closed) if fill else closed)[pad:-pad, pad:-pad]


def footprint_points(local: np.ndarray, mask: np.ndarray, origin: np.ndarray, cell: float) -> np.ndarray:
    """The table-frame points [M, 3] whose height-map cell (of `origin` [2] and `cell` [m]) is in `mask`."""
    ij = np.floor((local[:, :2] - origin) / cell).astype(int)
    inside = np.all((ij >= 0) & (ij < mask.shape), axis=1)
    sel = np.zeros(len(local), bool)
    sel[inside] = mask[ij[inside, 0], ij[inside, 1]]
    return local[sel]


def rim_height(h: np.ndarray, config: ShapeConfig) -> float:
    """Height [m] of a container's rim: the 97th percentile of the median-height map's border ring (the ring
    is wider than a wall: its top few cells are the rim)."""
    foot = np.isfinite(h)
    interior = ndimage.binary_erosion(foot, iterations=max(1, int(np.ceil(0.012 / config.cell))))
    ring = foot & ~interior
    return float(np.percentile(h[ring], 97.0)) if ring.any() else 0.0


def is_container(h: np.ndarray, cell: float, config: ShapeConfig, depth: float | None = None) -> bool:
    """Whether a filled height map [nx, ny] has a raised border around a floor lower than the rim by more than
    `depth` [m] (default config.container_depth; see the module docstring); flatness is checked by the caller."""
    foot = np.isfinite(h)
    border_cells = max(1, int(np.ceil(0.012 / cell)))
    interior = ndimage.binary_erosion(foot, iterations=border_cells)
    if interior.sum() < 6:
        return False
    ring = foot & ~interior
    rim = np.percentile(h[ring], 97.0)  # the ring is wider than a wall: its top few cells are the rim
    floor = float(np.median(h[interior]))
    depth = config.container_depth if depth is None else depth
    return bool(floor < rim - depth and _raised_all_around(h, floor + depth))


RING_SECTORS = 8  # a container's walls are looked for in this many sectors about its footprint's centre
RAISED_SHARE = 0.75  # ... and must rise above its floor in this share of them


def _raised_all_around(h: np.ndarray, level: float) -> bool:
    """Whether the height map `h` [nx, ny] rises above `level` [m] all round (`_all_round`): a container's walls go
    all round, while the raised side of a solid is one edge (stereo drags the depth of a taller neighbour onto the
    solid's pixels beside it). Each sector is read whole, from the centre out, so the low table texture stereo
    drags past a rim does not hide it."""
    return _all_round(np.nan_to_num(h, nan=-np.inf) > level, np.isfinite(h))


def _all_round(cells: np.ndarray, foot: np.ndarray) -> bool:
    """Whether `cells` (bool [nx, ny]) lie all round the footprint `foot`: at least two of them in RAISED_SHARE of
    the RING_SECTORS sectors about its centre that the footprint spans."""
    i, j = np.nonzero(foot)
    if len(i) == 0:
        return False
    ci, cj = i.mean(), j.mean()
    sector = (np.floor((np.arctan2(j - cj, i - ci) + np.pi) / (2 * np.pi) * RING_SECTORS).astype(int)
              % RING_SECTORS)
    inside = cells[i, j]
    seen = np.unique(sector)
    raised = [k for k in seen if np.count_nonzero(inside[sector == k]) >= 2]
    return len(raised) >= RAISED_SHARE * len(seen)


# ---------------------------------------------------------------------------- the fit
def _round_footprint(mask: np.ndarray, outline: np.ndarray | None = None, known: np.ndarray | None = None,
                     rect: np.ndarray | None = None) -> bool:
    """Whether a footprint (bool cells [nx, ny]) is round: it overlaps the least-squares circle of its outline cells
    more than a rectangle (default: the outline's minimum-area rectangle), by intersection over union of the
    rasterized shapes over the `known` cells (default all). `outline` (default the footprint's boundary cells)
    leaves out the boundary another object hides, and `rect` is then the box fitted to the seen outline, so both
    shapes reach into the hidden cells as far as the seen outline makes them."""
    if mask.sum() < 6:
        return False
    edge = mask & ~ndimage.binary_erosion(mask) if outline is None else outline
    known = np.ones(mask.shape, bool) if known is None else known
    rim = np.argwhere(edge)[:, ::-1].astype(np.float32)  # (column, row): cv2's (x, y)
    centre, radius = fit_circle(rim.astype(float))
    if rect is None:
        ji = np.argwhere(mask)[:, ::-1].astype(np.float32)
        cells = np.zeros(mask.shape, np.uint8)
        cv2.fillPoly(cells, [np.round(cv2.boxPoints(cv2.minAreaRect(ji))).astype(np.int32)], 1)
        rect = cells.astype(bool)
    rows, cols = np.mgrid[:mask.shape[0], :mask.shape[1]]
    disc = np.hypot(cols - centre[0], rows - centre[1]) <= radius + 0.5
    iou = [float((mask & m & known).sum()) / float(((mask | m) & known).sum()) for m in (rect, disc)]
    return iou[1] > iou[0]


def _box_cells(shape: tuple[int, int], origin: np.ndarray, cell: float, centre: np.ndarray, yaw: float,
               size) -> np.ndarray:
    """The cells [nx, ny] of a grid (corner `origin` [2], side `cell` [m]) whose centres lie in an upright box of
    table-frame `centre` [2+], `yaw` and `size` [2+] [m]."""
    i, j = np.mgrid[:shape[0], :shape[1]]
    xy = np.stack([origin[0] + (i + 0.5) * cell, origin[1] + (j + 0.5) * cell], axis=-1) - np.asarray(centre)[:2]
    u = xy @ _rot2(yaw)
    return np.all(np.abs(u) <= 0.5 * np.asarray(size)[:2], axis=-1)


def _hull_filled(mask: np.ndarray) -> np.ndarray:
    """The cells of the mask's convex hull (a rim seen as a broken ring becomes the disc or box it bounds)."""
    ji = np.argwhere(mask)[:, ::-1].astype(np.int32)
    out = np.zeros(mask.shape, np.uint8)
    if len(ji) >= 3:
        cv2.fillPoly(out, [cv2.convexHull(ji)], 1)
    return out.astype(bool) | mask


def _fit_container(local, top, median_map, origin, config: ShapeConfig, hidden: np.ndarray | None = None):
    """A container's outline: (kind "box" or "cylinder", centre [3], yaw, size, rms) fitted to its footprint
    without the table texture stereo drags to its rim (thin streaks removed by an opening, then every cell its
    rim does not enclose: streaks as wide as the opening stay low); round ("cylinder", size (radius, top)) when
    the footprint fills its circle better than its rectangle (a bowl; a deep container by its rim top, so a mug's
    handle does not count). The rim's cells are its outline only when they lie all round (stereo loses thin wall
    tops: two walls left make an L).

    `hidden` (bool cells of the median map's grid, `occlusion.hidden_cells`): cells another object hides from the
    camera (a can standing in a tray hides the floor and rim behind it). The footprint's boundary beside them is
    not the container's outline: the outline is fitted to the rest of the boundary, and a box then spans the
    hidden corner that its seen sides bound."""
    mask = opened_footprint(median_map, config)
    # the top map: a wall's cell holds points of all its heights, its median is half the rim's
    top_map, _ = height_map(local, config.cell, "top")  # the same grid as the median map's
    rim = rim_height(fill_footprint(median_map), config)
    ring = rim_footprint(top_map, rim)
    enclosed = _hull_filled(ring & mask)
    # the rim's cells must go all round: where stereo lost the thin tops of two walls, the two left make an L, whose
    # hull is the triangle half the container (a ring broken on one side still bounds its disc)
    closed = _all_round(rim_footprint(top_map, rim, fill=False), mask)
    mask = enclosed if closed and enclosed.sum() >= 0.3 * mask.sum() else _hull_filled(mask)
    outline, known = _seen_outline(mask, hidden)
    kept = footprint_points(local, mask, origin, config.cell)
    kept = kept if len(kept) >= MIN_POINTS else local
    seen_rim = None if outline is None else footprint_points(local, outline, origin, config.cell)
    # the points of the seen outline bound the box where a hidden corner takes some of its cells
    box_points = seen_rim if seen_rim is not None and len(seen_rim) >= MIN_POINTS else kept
    centre, yaw, size, rms = fit_box(box_points, top)
    # beside hidden cells the box's own cells stand for the rectangle (the minimum-area rectangle of the seen cells
    # cuts the hidden corner off)
    rect = None if outline is None else _box_cells(mask.shape, origin, config.cell, centre, yaw, size)
    deep = top >= config.container_flatness * min(size[:2])
    if _round_footprint(_shape_cells(mask, top_map, max(rim, top), closed and outline is None, deep), outline,
                        known, rect):
        c_cyl, radius, _, rms_cyl = fit_cylinder(kept, top)
        # the rim's top ring: all around in view, and above a handle (which pulls the outline's circle its way)
        rim_points = kept[kept[:, 2] > max(rim, top) - RIM_BAND]
        if len(rim_points) >= 3 * MIN_POINTS:
            c, r = fit_circle(rim_points[:, :2])
            c_cyl, radius = np.array([c[0], c[1], c_cyl[2]]), max(r + 0.5 * RIM_WALL, radius - RIM_BAND)
        return "cylinder", c_cyl, 0.0, (radius, top), rms_cyl
    return "box", centre, yaw, tuple(size), rms


def _shape_cells(mask: np.ndarray, top_map: np.ndarray, rim: float, closed: bool, deep: bool) -> np.ndarray:
    """The cells whose outline says round or rectangular: a deep container's rim top (the hull of its cells within
    RIM_BAND of the rim `rim` [m]) when its rim is closed, as a mug's handle, below its rim, widens its footprint
    to a rectangle's; otherwise the footprint `mask`."""
    if deep and closed:
        top_ring = (np.nan_to_num(top_map, nan=-1.0) >= rim - RIM_BAND) & mask
        if top_ring.sum() >= 12:
            return _hull_filled(top_ring)
    return mask


def _seen_outline(mask: np.ndarray, hidden: np.ndarray | None):
    """(outline cells, known cells) of a footprint beside hidden cells: its boundary cells farther than two cells
    from any hidden cell, and the cells not hidden; (None, None) when no hidden cell touches the footprint or
    too little of its boundary is left to fit (fewer than 12 cells)."""
    if hidden is None:
        return None, None
    hidden = hidden & ~mask
    near_hidden = ndimage.binary_dilation(hidden, iterations=2)
    edge = mask & ~ndimage.binary_erosion(mask, border_value=0)
    if not (edge & near_hidden).any():
        return None, None
    outline = edge & ~near_hidden
    return (outline, ~hidden) if outline.sum() >= 12 else (None, None)


def _by_outline(local: np.ndarray, top: float, table: TablePlane, sil, view, fits: dict, config: ShapeConfig):
    """(kind, rms [m], centre [3], yaw, size) of the solid whose projection overlaps the silhouette most
    (perception.outline), table frame; "other" when none overlaps config.min_overlap. A ball's diameter must be
    its height (within 20 % or 5 mm: it rests on the table), its apex half TOP_BAND above `top` (a sphere's area
    is uniform in height, Archimedes' hat-box theorem, so the top band's median is half the band down)."""
    _, box_c, yaw, box_size = fits["box"]
    _, cyl_c, _, (radius, _) = fits["cylinder"]
    found = outline_fits(sil, view, top, world_from_table(table), (*box_c[:2], yaw, *box_size[:2]),
                         (*cyl_c[:2], radius))
    apex = top + 0.5 * TOP_BAND
    if abs(2 * abs(found["sphere"][1][2]) - apex) > max(0.2 * apex, 0.005):
        found.pop("sphere")
    kind = max(found, key=lambda k: found[k][0])
    score, p = found[kind]
    if score < config.min_overlap:
        return "other", np.inf, box_c, yaw, tuple(box_size)
    if kind == "box":
        size = (abs(p[3]), abs(p[4]), top)
        centre = np.array([p[0], p[1], 0.5 * top])
        yaw = _wrap_yaw(p[2])
        q = np.column_stack([(local[:, :2] - centre[:2]) @ _rot2(yaw), local[:, 2] - 0.5 * top])
        return kind, float(np.sqrt(np.mean(_box_sdf(q, 0.5 * np.array(size)) ** 2))), centre, yaw, size
    r = abs(p[2])
    if kind == "cylinder":
        rms = float(np.sqrt(np.mean(_cylinder_sdf(local, p[:2], r, top) ** 2)))
        return kind, rms, np.array([p[0], p[1], 0.5 * top]), 0.0, (r, top)
    centre = np.array([p[0], p[1], r])
    return kind, float(np.sqrt(np.mean((np.linalg.norm(local - centre, axis=1) - r) ** 2))), centre, 0.0, (r,)


def fit_shape(segment: Segment, table: TablePlane, config: ShapeConfig = ShapeConfig(),
              view: CameraView | None = None) -> ShapeFit:
    """The object's hull mesh, optional convex parts, kind, container flag, pose and size (module docstring).

    Args:
        segment: the object's observed world points (segment.cloud.points [N, 3]) and their pixels.
        table: the support plane; config: options.
        view: the image the segment was found in: with it (and config.classifier "outline") the kind and footprint
            of a solid come from its silhouette (perception.outline); without it, or for an object of the table's
            colour, from the RMS rule.

    Returns:
        ShapeFit in the world frame; world_from_object at the primitive's bounding-box centre, z the table's
        normal, yaw in [-pi/2, pi/2).

    Raises:
        ShapeFitError: fewer than MIN_POINTS points, or all of them on the table.
    """
    points = np.asarray(segment.cloud.points, float)
    if len(points) < MIN_POINTS or not np.isfinite(points).all():
        raise ShapeFitError(f"an object needs at least {MIN_POINTS} finite points to fit a shape, got {len(points)}")
    local = to_table(points, table)
    top = _top(local[:, 2])
    if top <= 1e-3:
        raise ShapeFitError(f"the object's points are on the table (top {top * 1000:.1f} mm above it)")
    hull = trimesh.Trimesh(extend_to_table(points, table, config.down_step)).convex_hull
    h, origin = height_map(local, config.cell)
    h = fill_footprint(h)
    parts = ()
    if config.decomposition == "coacd":
        mesh = heightfield_mesh(h, origin, config.cell)
        mesh.apply_transform(world_from_table(table))
        parts = decompose(mesh, config.coacd_threshold)

    box_c, yaw, box_size, box_rms = fit_box(local, top)
    cyl_c, radius, height, cyl_rms = fit_cylinder(local, top)
    sph_c, sph_r, sph_rms = fit_sphere(local)
    if abs(2 * sph_r - top) > max(0.2 * top, 0.005) or abs(sph_c[2] - sph_r) > 0.005:
        sph_rms = np.inf  # not a ball resting on the table: its diameter is its height, its bottom on the table
    fits = {"box": (box_rms, box_c, yaw, tuple(box_size)),
            "cylinder": (cyl_rms, cyl_c, 0.0, (radius, height)),
            "sphere": (sph_rms, sph_c, 0.0, (sph_r,))}
    area = footprint_area(h, config.cell)
    fill = {"box": area / (box_size[0] * box_size[1]), "cylinder": area / (np.pi * radius ** 2)}
    for k in fill:
        if fill[k] < config.min_fill:
            fits[k] = (np.inf, *fits[k][1:])
    median_map, median_origin = height_map(local, config.cell, "median")
    flat = top < config.container_flatness * min(box_size[:2])
    filled_median = fill_footprint(median_map)
    # a deep container (mug, bin) must show a floor well under its rim: a solid's top is flat within noise
    container = bool(is_container(filled_median, config.cell, config) if flat else
                     is_container(filled_median, config.cell, config, depth=max(DEEP_DEPTH, DEEP_SHARE * top)))
    best = min(fits, key=lambda k: fits[k][0])
    rms, centre, yaw, size = fits[best]
    sil = silhouette(segment.cloud.pixels, view) if view is not None and config.classifier == "outline" else None
    if sil is not None and not container:
        best, rms, centre, yaw, size = _by_outline(local, top, table, sil, view, fits, config)
    if container:
        hidden = None if view is None else hidden_cells(median_map.shape, median_origin, config.cell, top,
                                                        world_from_table(table), segment.cloud.pixels, view)
        best, centre, yaw, size, rms = _fit_container(local, top, median_map, median_origin, config, hidden)
        # a rim is thin: few points reach its top, so the top band's median sits below it
        rim = max(float(size[-1]), rim_height(filled_median, config))
        centre, size = np.array([centre[0], centre[1], 0.5 * rim]), (*size[:-1], rim)
    if not container and (best == "other" or (sil is None and rms > config.fit_tolerance)):
        best, rms = "other", min(box_rms, cyl_rms, sph_rms)
        R = _rot2(fits["box"][2])
        v = to_table(hull.vertices, table)
        u = np.column_stack([v[:, :2] @ R, v[:, 2]])
        lo, hi = u.min(0), u.max(0)
        mid = 0.5 * (lo + hi)
        centre = np.array([*(R @ mid[:2]), mid[2]])
        yaw, size = fits["box"][2], tuple(hi - lo)
    table_from_object = np.eye(4)
    table_from_object[:2, :2] = _rot2(yaw)
    table_from_object[:3, 3] = centre
    return ShapeFit(kind=best, container=container, world_from_object=world_from_table(table) @ table_from_object,
                    size=tuple(float(s) for s in size), residual=float(rms), mesh=hull, parts=parts)
