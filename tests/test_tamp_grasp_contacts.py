"""Pad contacts (planning/tamp/grasp_contacts.py) against closed forms: a cylinder touched by a pad plane at the
generatrix nearest the pad (width 2r, the patch centred on the axis's line), a closing axis tilted by alpha from
the cylinder's cross-section (normal cosine cos alpha, the friction-cone test), a sphere (width 2r whatever the
offset), and the episode's can grasp whose pads met the can with a corner only (rejected by filter_candidates)."""

import numpy as np
import pytest

from tiptop_warp.planning.tamp.grasp_contacts import MU, Contacts, pad_contacts
from tiptop_warp.planning.tamp.grasps import GraspCandidates, GraspError, GripperModel, filter_candidates
from tiptop_warp.scene import ObjectSpec

CAN = ObjectSpec("can", "cylinder", (0.0265, 0.134), np.eye(4))


@pytest.fixture(scope="module")
def gripper(robot_cpu):
    return GripperModel.from_robot(robot_cpu)


def pose(p, z, y) -> np.ndarray:
    """object_from_tcp with approach z and closing axis y (made orthogonal to z), TCP at p [m]."""
    z = np.asarray(z, float) / np.linalg.norm(z)
    y = np.asarray(y, float) - (np.dot(y, z)) * z
    y /= np.linalg.norm(y)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([np.cross(y, z), y, z])
    T[:3, 3] = p
    return T


@pytest.mark.parametrize("d", [0.0, 0.003, 0.006, 0.012])
def test_top_grasp_beside_a_can_axis(gripper, d):
    """Top-down, closing along object x, the TCP d off the axis along the pad (TCP x): the pads touch the
    generatrix through the axis (width 2r), the patch's centroid d from the pad's middle, the normals along
    the closing axis; holds while d is within half the pad's half-width."""
    T = pose([0.0, d, 0.04], [0, 0, -1], [1, 0, 0])
    c = pad_contacts(CAN, gripper, T[None])
    assert c.width[0] == pytest.approx(2 * CAN.size[0], abs=1e-3)
    assert c.offset[0] == pytest.approx(d, abs=1.5e-3)
    assert c.quality[0] > 0.99
    assert c.holds(gripper)[0] == (d <= 0.5 * gripper.pad_half_width)


@pytest.mark.parametrize("alpha", [0.0, 0.2, 0.35])
def test_closing_axis_tilted_from_the_cross_section(gripper, alpha):
    """A side grasp at mid-height whose closing axis leaves the can's cross-section by alpha: the pad plane is
    no longer parallel to the can's side, so it first meets the side at the pad's edge (offset the pad
    half-width), where the normal is radial: its cosine with the closing axis is cos(alpha)."""
    T = pose([0.0, 0.0, 0.0], [0, 1, 0], [np.cos(alpha), 0.0, np.sin(alpha)])
    c = pad_contacts(CAN, gripper, T[None])
    assert c.quality[0] == pytest.approx(np.cos(alpha), abs=0.01)
    edge = gripper.pad_half_width if alpha > 0 else 0.0
    assert c.offset[0] == pytest.approx(edge, abs=1e-3)
    assert c.holds(gripper)[0] == (alpha == 0.0)


@pytest.mark.parametrize("alpha", [0.1, 0.25, 0.3, 0.4])
def test_friction_cone(gripper, alpha):
    """Centred contacts hold exactly when the normal is within atan(mu) of the closing axis."""
    c = Contacts(np.array([0.05]), np.array([np.cos(alpha)]), np.zeros(1))
    assert c.holds(gripper)[0] == (np.tan(alpha) <= MU)


def test_sphere_is_touched_at_its_extremes(gripper):
    ball = ObjectSpec("ball", "sphere", (0.03,), np.eye(4))
    T = pose([0.004, 0.0, 0.01], [0, 0, -1], [0, 1, 0])
    c = pad_contacts(ball, gripper, T[None])
    assert c.width[0] == pytest.approx(0.06, abs=1e-3) and c.quality[0] > 0.99


def test_a_pad_corner_on_a_can_is_rejected(gripper):
    """The slim can of can_to_mug seed 0 as grasped in the episode (TCP 22 mm beside the axis, approach tilted
    30 degrees): the pads meet the can with a corner and the can toppled at the lift; the centred top-down
    grasp beside it passes. (The can as stereo fitted it, 2.49 cm in radius: the true 2.65 cm one would already
    fail the palm's penetration filter.)"""
    can = ObjectSpec("can", "cylinder", (0.0249, 0.1334), np.eye(4))
    bad = pose([0.0037, -0.0218, 0.0147], [-0.09, 0.49, -0.87], [0.99, 0.15, -0.01])
    good = pose([0.0, 0.0, 0.045], [0, 0, -1], [1, 0, 0])
    given = GraspCandidates(np.stack([bad, good]), np.full(2, 0.053), np.array([1.0, 0.5]), ("top", "top"))
    out = filter_candidates(can, gripper, given)
    assert len(out) == 1 and np.allclose(out.object_from_tcp[0], good)
    with pytest.raises(GraspError, match="friction cones"):
        filter_candidates(can, gripper, GraspCandidates(bad[None], np.full(1, 0.053), np.ones(1), ("top",)))


def test_merged_candidates_keep_the_primitive_own_grasps(gripper):
    """A can's given grasps join the fitted cylinder's own centred candidates (perception's may all sit on one
    side of it), sorted by score: one given grasp scored 1 comes first, then all the own ones; with no given
    grasps the own ones alone."""
    from tiptop_warp.planning.tamp.grasps import grasp_candidates, merged_candidates

    own = grasp_candidates(CAN, gripper)
    side = own.object_from_tcp[-1]
    given = GraspCandidates(side[None], own.width[-1:], np.ones(1), own.kind[-1:])
    out = merged_candidates(CAN, gripper, given)
    assert len(out) == len(own) + 1 and np.allclose(out.object_from_tcp[0], side)
    assert np.all(np.diff(out.score) <= 0)
    alone = merged_candidates(CAN, gripper, None)
    assert np.array_equal(alone.object_from_tcp, own.object_from_tcp)


def test_centring_factor(gripper):
    """The factor is 1 at the pads' middles, exp(-1/2) at a quarter of the pad half-width, and orders grasps."""
    w = gripper.pad_half_width
    c = Contacts(np.full(3, 0.05), np.ones(3), np.array([0.0, 0.25 * w, 0.5 * w]))
    f = c.centring(gripper)
    assert f[0] == pytest.approx(1.0) and f[1] == pytest.approx(np.exp(-0.5)) and f[2] < f[1]
