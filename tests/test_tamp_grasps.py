"""Grasp candidates (planning/tamp/grasps.py), checked against sampled solids: every grasp's fingers straddle
the object, no open-finger or hand sphere sinks into it, nothing reaches under its bottom, and the filters
reject what cannot be grasped."""

import numpy as np
import pytest

from tiptop_warp.errors import InputError
from tiptop_warp.planning.tamp import solids
from tiptop_warp.planning.tamp.grasps import (
    GraspCandidates,
    GraspError,
    GraspSet,
    GripperModel,
    filter_candidates,
    grasp_candidates,
    lowest_point,
    penetration,
)
from tiptop_warp.scene import ObjectSpec, pose_xyz_yaw
from tiptop_warp.scene.specs import TRAY_WALL

SPACING = 0.002  # [m] grid of the sampled solids


@pytest.fixture(scope="module")
def gripper(robot_cpu):
    return GripperModel.from_robot(robot_cpu)


def make(shape, size, *, yaw=0.0, xyz=(0.5, 0.1, 0.2), **kw):
    return ObjectSpec(name=f"{shape}{size}", shape=shape, size=size, world_from_object=pose_xyz_yaw(*xyz, yaw), **kw)


def inside(obj: ObjectSpec, p: np.ndarray) -> np.ndarray:
    """Whether object-frame points [N, 3] lie in the solid, written out per shape here (boxes from `parts()`,
    the cylinder and sphere from their radii), not through solids.py; bool [N]."""
    if obj.shape == "cylinder":
        return (np.hypot(p[:, 0], p[:, 1]) <= obj.size[0]) & (np.abs(p[:, 2]) <= 0.5 * obj.size[1])
    if obj.shape == "sphere":
        return np.linalg.norm(p, axis=1) <= obj.size[0]
    return np.any([np.all(np.abs(p - b.centre) <= b.half + 1e-12, axis=1) for b in obj.parts()], axis=0)


def solid_points(obj: ObjectSpec, spacing: float = SPACING, *, shell: bool = False) -> np.ndarray:
    """A grid over the object's solid in its frame, shape [N, 3]; with `shell`, only the grid points with a
    neighbour outside (the surface layer, where a sphere centred outside first meets the solid)."""
    lo, hi = obj.local_bounds()
    axes = [np.unique(np.r_[np.arange(l, h, spacing), h]) for l, h in zip(lo, hi)]  # both faces included
    p = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    p = p[inside(obj, p)]
    if shell:
        steps = np.vstack([np.eye(3), -np.eye(3)]) * spacing
        p = p[np.any([~inside(obj, p + step) for step in steps], axis=0)]
    return p


def tcp_frame_points(obj, gs: GraspSet, g: int, pts_obj: np.ndarray) -> np.ndarray:
    """The object's points in the world, brought into the TCP frame of grasp g through the world pose."""
    world = pts_obj @ obj.world_from_object[:3, :3].T + obj.world_from_object[:3, 3]
    world_from_tcp = obj.world_from_object @ gs.object_from_tcp[g]
    return (world - world_from_tcp[:3, 3]) @ world_from_tcp[:3, :3]


def check_grasps(obj, gripper, gs: GraspSet, clearance: float = 0.002) -> None:
    """Every grasp's fingers straddle the object and no gripper sphere penetrates it (sampled reference)."""
    pts, shell = solid_points(obj), solid_points(obj, shell=True)
    lo, hi = obj.local_bounds()
    fd = gripper.finger_depth
    reach = np.max(np.linalg.norm(gripper.centres, axis=1) + gripper.radii)
    pad_inner = np.min(np.abs(gripper.centres[:, 1]) - gripper.radii, where=gripper.centres[:, 2] + gripper.radii >
                       -gripper.palm_depth, initial=np.inf)  # the pads' inner faces
    assert len(gs) > 0
    for g in range(len(gs)):
        T = gs.object_from_tcp[g]
        assert np.allclose(T[:3, :3].T @ T[:3, :3], np.eye(3), atol=1e-12) and np.linalg.det(T[:3, :3]) > 0
        assert np.all(T[:3, 3] >= lo - fd) and np.all(T[:3, 3] <= hi + fd), "TCP outside the grown bounds"
        assert gs.width[g] < gripper.max_opening - 2 * clearance + 1e-12
        p = tcp_frame_points(obj, gs, g, pts)
        # the closing axis (TCP y) runs through the object
        on_axis = (np.abs(p[:, 0]) <= SPACING) & (np.abs(p[:, 2]) <= SPACING)
        assert on_axis.any(), f"grasp {g} ({gs.kind[g]}): closing axis misses the object"
        # the object between the pads: every solid point between the pads' inner faces is of the grasped part,
        # no wider than the grasp's width, inside the opening (beyond the pads: the penetration check below)
        window = (np.abs(p[:, 0]) <= gripper.pad_half_width) & (p[:, 2] >= -gripper.palm_depth) & (
            p[:, 2] <= gripper.tip) & (np.abs(p[:, 1]) < pad_inner)
        assert window.any()
        assert np.abs(p[window, 1]).max() <= 0.5 * gs.width[g] + 1e-9
        assert 0.5 * gs.width[g] <= 0.5 * gripper.max_opening - clearance + 1e-9
        # no sphere contains a solid point deeper than the clearance, and none is centred inside the solid
        surface = tcp_frame_points(obj, gs, g, shell)
        near = surface[np.linalg.norm(surface, axis=1) <= reach]
        d = np.linalg.norm(near[:, None, :] - gripper.centres[None], axis=-1) - gripper.radii
        assert d.min(initial=np.inf) >= -clearance - 1e-9, f"grasp {g} ({gs.kind[g]}) penetrates by {-d.min()} m"
        assert not inside(obj, gripper.centres @ T[:3, :3].T + T[:3, 3]).any()
        # nothing under the object's bottom (the support), checked in the world
        world_from_tcp = obj.world_from_object @ T
        spheres_z = gripper.centres @ world_from_tcp[2, :3] + world_from_tcp[2, 3] - gripper.radii
        bottom = (pts @ obj.world_from_object[:3, :3].T + obj.world_from_object[:3, 3])[:, 2].min()
        assert spheres_z.min() >= bottom + clearance - 1e-9
    assert np.all(gs.score > 0) and np.all(gs.score <= 1) and np.all(np.diff(gs.score) <= 0)
    assert set(gs.kind) <= {"top", "side", "rim"}


def test_gripper_model_is_the_robots_spheres_in_the_tcp_frame(robot_cpu, gripper):
    rng = np.random.default_rng(3)
    q = rng.uniform(robot_cpu.joint_limits.lower, robot_cpu.joint_limits.upper, size=(2, robot_cpu.dof))
    names = [robot_cpu.config.hand_link, *robot_cpu.config.finger_links]
    sel = np.isin(robot_cpu.sphere_link_index, [robot_cpu.link_names.index(n) for n in names])
    for k in range(2):  # the world spheres at a random q, brought into that q's TCP frame
        world = robot_cpu.spheres(q[k])[0][sel]
        tcp = robot_cpu.tcp_pose(q[k])[0]
        local = (world[:, :3] - tcp[:3, 3]) @ tcp[:3, :3]
        np.testing.assert_allclose(local, gripper.centres, atol=2e-6)
        np.testing.assert_allclose(world[:, 3], gripper.radii)
    assert gripper.max_opening == robot_cpu.gripper_opening == 0.08
    fingers = gripper.centres[:, 2] + gripper.radii > -gripper.palm_depth
    inner = np.abs(gripper.centres[fingers, 1]) - gripper.radii[fingers]
    assert 0.03 < inner.min() < 0.04  # the pads' spheres face each other across the 8 cm opening
    assert 0.0 < gripper.tip < 0.03 and 0.03 < gripper.finger_depth < 0.06


def test_gripper_model_follows_the_opening(robot_cpu, gripper):
    try:
        robot_cpu.set_gripper_opening(0.04)
        half = GripperModel.from_robot(robot_cpu)
    finally:
        robot_cpu.set_gripper_opening(0.08)
    moved = np.abs(gripper.centres[:, 1] - half.centres[:, 1])
    fingers = moved > 1e-6
    np.testing.assert_allclose(moved[fingers], 0.02, atol=1e-6)  # each finger travels half the change
    finger_links = [robot_cpu.link_names.index(n) for n in robot_cpu.config.finger_links]
    assert fingers.sum() == np.isin(robot_cpu.sphere_link_index, finger_links).sum()  # the hand stays
    assert half.max_opening == 0.04


@pytest.mark.parametrize("size,yaw", [((0.05, 0.05, 0.05), 0.0), ((0.04, 0.06, 0.03), 0.7),
                                      ((0.07, 0.03, 0.2), -2.1), ((0.05, 0.1, 0.05), 1.3), ((0.2, 0.05, 0.08), 3.0)])
def test_box_grasps_straddle_and_clear_the_box(gripper, size, yaw):
    obj = make("box", size, yaw=yaw)
    gs = grasp_candidates(obj, gripper)
    check_grasps(obj, gripper, gs)
    top = [g for g in range(len(gs)) if gs.kind[g] == "top"]
    assert top and all(np.allclose(gs.object_from_tcp[g][:3, 2], [0, 0, -1]) for g in top)
    for g in (g for g in range(len(gs)) if gs.kind[g] == "side"):  # approach and closing horizontal
        assert abs(gs.object_from_tcp[g][2, 2]) < 1e-12 and abs(gs.object_from_tcp[g][2, 1]) < 1e-12


def test_ten_cm_side_gets_no_top_grasp_across_it(gripper):
    gs = grasp_candidates(make("box", (0.05, 0.10, 0.05)), gripper)
    across = [abs(gs.object_from_tcp[g][1, 1]) for g in range(len(gs)) if gs.kind[g] == "top"]
    assert across and max(across) < 1e-12  # all close across x (5 cm), none across y (10 cm)
    assert np.allclose(gs.width[[k == "top" for k in gs.kind]], 0.05)


def test_too_wide_box_raises(gripper):
    with pytest.raises(GraspError, match="12.0 cm across"):
        grasp_candidates(make("box", (0.12, 0.12, 0.05)), gripper)
    with pytest.raises(GraspError, match="too low"):
        grasp_candidates(make("box", (0.05, 0.05, 0.008)), gripper)


def test_width_filter_meets_the_opening(gripper):
    ok = grasp_candidates(make("box", (0.075, 0.075, 0.05)), gripper)  # fits 8 cm less 2 x 2 mm
    assert np.all(ok.width == 0.075)
    with pytest.raises(GraspError):
        grasp_candidates(make("box", (0.077, 0.077, 0.05)), gripper)


@pytest.mark.parametrize("size,yaw", [((0.03, 0.12), 0.4), ((0.02, 0.05), 0.0), ((0.037, 0.08), 2.0)])
def test_cylinder_grasps(gripper, size, yaw):
    obj = make("cylinder", size, yaw=yaw)
    gs = grasp_candidates(obj, gripper)
    check_grasps(obj, gripper, gs)
    assert "top" in gs.kind and np.allclose(gs.width, 2 * size[0])
    for g in (g for g in range(len(gs)) if gs.kind[g] == "side"):  # the axis between the pads, not beyond
        axis_in_tcp = tcp_frame_points(obj, gs, g, np.zeros((1, 3)))[0]
        assert -gripper.palm_depth <= axis_in_tcp[2] <= gripper.tip and abs(axis_in_tcp[1]) < 1e-12


@pytest.mark.parametrize("radius", [0.03, 0.015, 0.037])
def test_sphere_grasps(gripper, radius):
    obj = make("sphere", (radius,), yaw=0.3)
    gs = grasp_candidates(obj, gripper)
    check_grasps(obj, gripper, gs)
    assert set(gs.kind) == {"top"}
    for g in range(len(gs)):  # the equator between the pads
        centre_in_tcp = tcp_frame_points(obj, gs, g, np.zeros((1, 3)))[0]
        assert -gripper.palm_depth <= centre_in_tcp[2] <= gripper.tip


@pytest.mark.parametrize("size,yaw", [((0.22, 0.15, 0.04), 0.0), ((0.16, 0.2, 0.06), 0.9)])
def test_rim_grasps_straddle_a_wall(gripper, size, yaw):
    obj = make("tray", size, yaw=yaw, is_container=True)
    gs = grasp_candidates(obj, gripper)
    assert set(gs.kind) == {"rim"} and np.allclose(gs.width, TRAY_WALL)
    check_grasps(obj, gripper, gs)
    half = 0.5 * np.asarray(size)
    for T in gs.object_from_tcp:  # the TCP over a wall, closing across its thickness
        k = int(np.argmax(np.abs(T[:2, 1])))
        assert half[k] - TRAY_WALL - 1e-12 <= abs(T[k, 3]) <= half[k] + 1e-12


def test_mesh_uses_its_bounding_box(gripper, tmp_path):
    trimesh = pytest.importorskip("trimesh")
    path = str(tmp_path / "block.stl")
    trimesh.creation.box(extents=(0.04, 0.06, 0.05)).export(path)
    mesh = make("mesh", (), mesh_path=path)
    a, b = grasp_candidates(mesh, gripper), grasp_candidates(make("box", (0.04, 0.06, 0.05)), gripper)
    np.testing.assert_allclose(a.object_from_tcp, b.object_from_tcp, atol=1e-9)
    assert a.kind == b.kind


def test_deterministic_and_capped(gripper):
    obj = make("cylinder", (0.03, 0.12), yaw=1.0)
    a, b = grasp_candidates(obj, gripper), grasp_candidates(obj, gripper)
    assert np.array_equal(a.object_from_tcp, b.object_from_tcp) and np.array_equal(a.score, b.score)
    assert a.kind == b.kind
    c = grasp_candidates(obj, gripper, max_grasps=5)
    assert len(c) == 5 and np.array_equal(c.object_from_tcp, a.object_from_tcp[:5])
    assert np.array_equal(c.score, a.score[:5])
    assert a.kind[0] == "top"  # top-down first at the centre


def test_given_candidates_pass_the_same_filters(gripper):
    """Grasps given from outside (perception's) keep their own scores, best first, and meet the shape-based
    filters: the planner's own candidates, given back with reversed scores, all pass in reversed order; the same
    poses sunk 5 cm into the box (the palm inside its solid) and one wider than the opening are all dropped."""
    obj = make("box", (0.04, 0.05, 0.06), yaw=0.4)
    own = grasp_candidates(obj, gripper)
    n = len(own)
    given = GraspCandidates(own.object_from_tcp, own.width, np.linspace(0.1, 1.0, n), own.kind)
    out = filter_candidates(obj, gripper, given)
    assert len(out) == n and np.array_equal(out.object_from_tcp, own.object_from_tcp[::-1])
    assert np.all(np.diff(out.score) <= 0) and out.score[0] == pytest.approx(1.0)
    sunk = own.object_from_tcp.copy()
    sunk[:, :3, 3] += 0.05 * sunk[:, :3, 2]  # 5 cm further along each approach
    wide = np.full(n, gripper.max_opening)
    with pytest.raises(GraspError):
        filter_candidates(obj, gripper, GraspCandidates(sunk, own.width, np.ones(n), own.kind))
    with pytest.raises(GraspError, match="opens"):
        filter_candidates(obj, gripper, GraspCandidates(own.object_from_tcp, wide, np.ones(n), own.kind))
    with pytest.raises(InputError):
        filter_candidates(obj, gripper, GraspCandidates(own.object_from_tcp, own.width[:1], np.ones(n), own.kind))


def test_penetration_catches_a_palm_inside_the_object(gripper):
    obj = make("box", (0.05, 0.05, 0.2))
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T[2, 3] = 0.1 - 0.05  # TCP 5 cm below the top: the palm is 5 - 3.3 cm inside
    depth = penetration(obj, gripper, T[None])[0]
    sampled = max(np.max(gripper.radii - np.linalg.norm(tcp - gripper.centres, axis=1))
                  for tcp in (solid_points(obj) - T[:3, 3]) @ T[:3, :3])
    assert depth >= sampled - 1e-9 and sampled > 0.015  # the sampled solid agrees that it is deep
    T[2, 3] = -0.1 + 0.005  # the TCP 5 mm above the bottom: the fingertips reach tip - 5 mm below it
    assert lowest_point(gripper, T[None])[0] == pytest.approx(-0.1 + 0.005 - gripper.tip)


@pytest.mark.parametrize("shape,size", [("box", (0.05, 0.08, 0.03)), ("cylinder", (0.03, 0.06)),
                                        ("sphere", (0.025,)), ("tray", (0.12, 0.1, 0.04))])
def test_sdf_matches_sampled_solid(shape, size):
    obj = make(shape, size)
    pts = solid_points(obj, 0.0015)
    rng = np.random.default_rng(0)
    q = rng.uniform(-0.09, 0.09, size=(300, 3))
    sdf = solids.object_sdf(obj, q)
    nearest = np.array([np.linalg.norm(pts - x, axis=1).min() for x in q])
    out = sdf > 0
    assert out.sum() > 100
    np.testing.assert_allclose(sdf[out], nearest[out], atol=0.0015 * np.sqrt(3))  # grid resolution
    assert np.all(nearest[~out] <= 0.0015 * np.sqrt(3))  # inside: a solid point right there


def test_bad_arguments(gripper):
    box = make("box", (0.05, 0.05, 0.05))
    for kw in ({"clearance": -1.0}, {"clearance": float("nan")}, {"max_grasps": 0}, {"max_grasps": 2.5}):
        with pytest.raises(InputError):
            grasp_candidates(box, gripper, **kw)
    with pytest.raises(InputError, match="ObjectSpec"):
        grasp_candidates("box", gripper)


def test_narrow_tray_keeps_only_the_walls_the_open_fingers_clear(gripper):
    obj = make("tray", (0.05, 0.2, 0.04), yaw=0.2)  # the inner finger at 4 cm would hit the opposite x wall
    gs = grasp_candidates(obj, gripper)
    check_grasps(obj, gripper, gs)
    assert all(abs(T[1, 1]) > 0.99 for T in gs.object_from_tcp)  # only the long walls, closing across y


def test_grasp_set_checks_its_fields():
    with pytest.raises(InputError, match="agree"):
        GraspSet("a", np.tile(np.eye(4), (2, 1, 1)), np.ones(2), np.ones(3), ("top", "top"))
    with pytest.raises(InputError, match="kinds"):
        GraspSet("a", np.eye(4)[None], np.ones(1), np.ones(1), ("diagonal",))
