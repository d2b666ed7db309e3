"""Initial placements: the batched separating-axis test of footprints against an independent intersection test
(vertices inside the other polygon, or crossing edges), and its margin against a closed-form gap."""

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from tiptop_warp.planning.tamp.placements import footprints_overlap


def _convex(rng, centre, scale):
    pts = rng.normal(size=(12, 2)) * scale
    return pts[ConvexHull(pts).vertices] + centre  # counter-clockwise


def _inside(p, poly):
    edges = np.roll(poly, -1, axis=0) - poly
    rel = p[:, None, :] - poly[None]
    return np.all(edges[None, :, 0] * rel[..., 1] - edges[None, :, 1] * rel[..., 0] >= 0, axis=1)


def _cross(p, q, r):
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])


def _segments_cross(a0, a1, b0, b1):
    return (_cross(a0, a1, b0) * _cross(a0, a1, b1) < 0) and (_cross(b0, b1, a0) * _cross(b0, b1, a1) < 0)


def _intersect(a, b):
    if _inside(a, b).any() or _inside(b, a).any():
        return True
    return any(_segments_cross(a[i], a[(i + 1) % len(a)], b[j], b[(j + 1) % len(b)])
               for i in range(len(a)) for j in range(len(b)))


def test_overlap_matches_an_intersection_test():
    """Random convex polygons (batched in one call, with different vertex counts padded by repeating a vertex)
    overlap exactly when one has a vertex inside the other or their edges cross."""
    rng = np.random.default_rng(0)
    pairs = [(_convex(rng, rng.uniform(-0.1, 0.1, 2), 0.03), _convex(rng, rng.uniform(-0.1, 0.1, 2), 0.03))
             for _ in range(300)]
    size = max(max(len(a), len(b)) for a, b in pairs)
    pad = lambda p: np.concatenate([p, np.repeat(p[-1:], size - len(p), 0)])  # noqa: E731  (a zero-length edge)
    A, B = np.stack([pad(a) for a, _ in pairs]), np.stack([pad(b) for _, b in pairs])
    got = footprints_overlap(A, B)
    want = np.array([_intersect(a, b) for a, b in pairs])
    assert got.shape == (300,) and 50 < want.sum() < 250
    assert np.array_equal(got, want)


@pytest.mark.parametrize("gap,margin,close", [(0.01, 0.004, False), (0.003, 0.004, True), (-0.01, 0.0, True)])
def test_overlap_margin_is_the_gap_between_squares(gap, margin, close):
    """Two 4 cm squares `gap` [m] apart along x (a quarter turned one, its vertices in another order) count as
    overlapping exactly when the gap is under the margin."""
    square = np.array([[-0.02, -0.02], [0.02, -0.02], [0.02, 0.02], [-0.02, 0.02]])
    other = np.roll(square, 1, axis=0) + (0.04 + gap, 0.0)
    assert bool(footprints_overlap(square, other, margin)) is close
