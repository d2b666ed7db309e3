"""Objects in containers: cells another object hides (perception/occlusion.py), a container's outline beside them
(shapes._fit_container), walls all round (shapes.is_container) and objects seated on a container's floor
(scene_model.seat_in_containers).

References: ray casting against the true occluder (tests/test_perception_outline.py's slab test), the sampled
solids' closed-form sizes, hand-built height maps, and the planner's own resting relation
(planning.tamp.footprints.initial_supports) on the seated specs.
"""

from __future__ import annotations

import numpy as np
from test_perception_outline import camera, hits_box, rays, stereo_like, view_of
from test_perception_shapes import (
    TABLE_Z,
    box_faces,
    box_size_error,
    observe,
    segment_of,
    table_plane,
    tray_boxes,
    view_boxes,
)

from tiptop_warp.perception import scene_model, shapes
from tiptop_warp.perception.occlusion import hidden_cells
from tiptop_warp.planning.tamp.footprints import initial_supports
from tiptop_warp.scene import ObjectSpec, SceneSpec, TableSpec
from tiptop_warp.scene.specs import TRAY_WALL

CAN = 0.066  # [m] a soup can's diameter, as the occluder's square side
CAN_HEIGHT = 0.101  # [m]


def _world_from_table() -> np.ndarray:
    return shapes.world_from_table(table_plane())


def test_hidden_cells_are_those_whose_ray_meets_the_occluder():
    """A grid's cells at 2 cm above the table are hidden exactly where the camera ray to them passes through a
    can-sized box standing in front (the reference casts each cell's ray against the box), to 3 % of the cells
    (pixel rounding at the box's outline); no cell is hidden without the occluder's pixels."""
    xy = np.array([0.5, 0.0])
    T = camera([*xy, TABLE_Z])
    can_centre = np.array([0.47, 0.01, TABLE_Z + 0.5 * CAN_HEIGHT])
    can_size = (CAN, CAN, CAN_HEIGHT)
    taken = hits_box(T[:3, 3], rays(T), can_centre, can_size, 0.0)
    cell, height, shape = 0.005, 0.02, (40, 36)
    origin = xy - 0.5 * cell * np.array(shape)
    view = view_of(taken, T, np.flatnonzero(taken))
    hidden = hidden_cells(shape, origin, cell, height, _world_from_table(), np.zeros(0, int), view)
    i, j = np.mgrid[:shape[0], :shape[1]]
    centres = np.stack([origin[0] + (i + 0.5) * cell, origin[1] + (j + 0.5) * cell,
                        np.full(i.shape, TABLE_Z + height)], axis=-1).reshape(-1, 3)
    towards = T[:3, 3] - centres
    expected = hits_box(centres, towards, can_centre, can_size, 0.0).reshape(shape)
    assert expected.sum() > 50
    assert np.mean(hidden != expected) < 0.03, (hidden.sum(), expected.sum())
    nothing = view_of(np.zeros(len(taken), bool), T, np.zeros(0, int))
    assert not hidden_cells(shape, origin, cell, height, _world_from_table(), np.zeros(0, int), nothing).any()


def _tray_with_can(rng, size, can_xy, T):
    """The seen points of a tray (tests/test_perception_shapes.tray_boxes) with a can-sized box standing on its
    floor, as a Segment whose pixels are their projections, and the can's pixels."""
    cx, cy = can_xy
    can = ((cx, cy, TABLE_Z + TRAY_WALL + 0.5 * CAN_HEIGHT), (CAN, CAN, CAN_HEIGHT), 0.0)
    boxes = tray_boxes((0.5, 0.0), size)
    pts, nrms = [], []
    for c, s, y in boxes:
        p, n = box_faces(rng, np.asarray(c), s, y)
        pts.append(p)
        nrms.append(n)
    pts, nrms = np.concatenate(pts), np.concatenate(nrms)
    seen = observe(pts, nrms, T[:3, 3], rng, boxes + [can])
    tray_hit = np.zeros(len(rays(T)), bool)
    for c, s, y in boxes:
        tray_hit |= hits_box(T[:3, 3], rays(T), np.asarray(c), s, y)
    can_hit = hits_box(T[:3, 3], rays(T), np.asarray(can[0]), can[1], 0.0)
    return stereo_like(seen, T, tray_hit & ~can_hit), can_hit


def test_square_tray_with_a_can_in_it_is_a_tray():
    """A 13 x 12 cm tray whose far corner a can standing on its floor hides from the camera is a box container
    sized within 1 cm of its closed-form extents, its outline fitted beside the hidden cells; without knowing which
    cells are hidden the cut-off corner makes its footprint fill a circle better (what the view corrects)."""
    rng = np.random.default_rng(21)
    size = (0.13, 0.12, 0.02)
    T = camera([0.5, 0.0, TABLE_Z], elevation_deg=50.0, azimuth_deg=-170.0)
    seg, can_hit = _tray_with_can(rng, size, (0.515, 0.012), T)
    taken = can_hit.copy()
    taken[seg.cloud.pixels] = True
    view = view_of(np.zeros(len(taken), bool), T, np.flatnonzero(taken))  # table-coloured: no silhouettes
    fit = shapes.fit_shape(seg, table_plane(), view=view)
    assert fit.container and fit.kind == "box", (fit.kind, fit.size)
    assert box_size_error(fit, size, 0.0)[0] < 0.01, fit.size
    blind = shapes.fit_shape(seg, table_plane())
    assert blind.container and blind.kind == "cylinder", (blind.kind, blind.size)


def test_walls_all_round_make_a_container_one_raised_edge_does_not():
    """A height map with a 2 cm rim on all four sides around a 6 mm floor is a container; a solid's 7 cm top with
    a strip of 10 cm along one edge (the depth of a taller neighbour dragged onto it) is not, though that strip
    rises above its top as a rim would."""
    config = shapes.ShapeConfig()
    tray = np.full((26, 24), 0.006)
    tray[:3, :], tray[-3:, :], tray[:, :3], tray[:, -3:] = 0.02, 0.02, 0.02, 0.02
    assert shapes.is_container(tray, config.cell, config)
    solid = np.full((18, 10), 0.07)
    solid[:, -2:] = 0.10
    assert not shapes.is_container(solid, config.cell, config, depth=0.02)


def _spec(name, shape, size, xy, z, **options) -> ObjectSpec:
    T = np.eye(4)
    T[:3, 3] = (*xy, z)
    return ObjectSpec(name, shape, size, T, **options)


def test_objects_in_a_tray_are_seated_on_its_floor():
    """A can and a ball whose fits stand on the table with their footprint centres over a tray's floor are seated
    on it (bottom at the floor's height, the can's top kept, the ball raised by the floor's height), and the planner
    reads them as resting on the tray; an object beside the tray stays on the table."""
    top = 0.0
    tray = _spec("tray", "tray", (0.13, 0.12, 0.02), (0.5, 0.2), top + 0.01, static=True, is_container=True)
    can = _spec("can", "cylinder", (0.033, 0.107), (0.52, 0.185), top + 0.0535)
    ball = _spec("ball", "sphere", (0.02,), (0.465, 0.225), top + 0.02)
    block = _spec("block", "box", (0.05, 0.05, 0.05), (0.5, 0.0), top + 0.025)
    seated = {s.name: s for s in scene_model.seat_in_containers([tray, can, ball, block])}
    floor = top + TRAY_WALL

    def bottom(s):
        return min(p.corners()[:, 2].min() for p in s.world_parts())

    assert abs(bottom(seated["can"]) - floor) < 1e-9 and abs(bottom(seated["ball"]) - floor) < 1e-9
    can_top = seated["can"].world_from_object[2, 3] + 0.5 * seated["can"].size[1]
    assert abs(can_top - 0.107) < 1e-9 and seated["ball"].size == ball.size
    assert seated["block"] is block and seated["tray"] is tray
    scene = SceneSpec(TableSpec(top_z=top), tuple(seated.values()))
    assert initial_supports(scene) == {"tray": "table", "can": "tray", "ball": "tray", "block": "table"}


def test_bin_whose_near_wall_tops_stereo_lost_keeps_its_footprint():
    """A 30 x 22 x 10 cm bin whose near and side wall tops have no depth (stereo loses thin wall tops) is still a
    container spanning its closed-form extents within 2 cm: the two walls left make an L, whose hull would be half
    the bin, so the open rim is not taken as its outline."""
    rng = np.random.default_rng(22)
    size = (0.3, 0.22, 0.1)
    centre = np.array([0.5, 0.0])
    pts = view_boxes(rng, tray_boxes(centre, size), elevation_deg=60.0, azimuth_deg=-150.0)
    near_x, side_y = pts[:, 0] < centre[0] - 0.5 * size[0] + 0.012, pts[:, 1] < centre[1] - 0.5 * size[1] + 0.012
    lost = (near_x | side_y) & (pts[:, 2] > TABLE_Z + 0.03)
    fit = shapes.fit_shape(segment_of(pts[~lost]), table_plane())
    assert fit.container and fit.kind == "box", (fit.kind, fit.size)
    assert box_size_error(fit, size, 0.0)[0] < 0.02, fit.size


def test_mug_is_round_by_its_rim_not_its_handle():
    """A deep round container's kind is read from its rim top: a mug of 4 cm radius (8 cm rim, 5 mm walls) with a
    handle 6 cm high sticking out 3.5 cm is round by the hull of its rim's cells, though its whole footprint
    (with the handle) fills a rectangle better than a circle."""
    cell = 0.005
    n = 40
    i, j = np.mgrid[:n, :n]
    x, y = (i - 15 + 0.5) * cell, (j - n / 2 + 0.5) * cell
    r = np.hypot(x, y)
    top_map = np.full((n, n), np.nan)
    top_map[r <= 0.04] = 0.006  # the floor
    top_map[(r <= 0.04) & (r >= 0.035)] = 0.08  # the wall's top
    handle = (x > 0.035) & (x < 0.075) & (np.abs(y) < 0.03) & (r > 0.04)
    top_map[handle] = 0.06
    mask = np.isfinite(top_map)
    assert not shapes._round_footprint(mask)  # the whole footprint: the handle squares it
    assert shapes._round_footprint(shapes._shape_cells(mask, top_map, 0.08, closed=True, deep=True))
    # a flat container keeps its whole footprint
    assert shapes._shape_cells(mask, top_map, 0.08, closed=True, deep=False) is mask
