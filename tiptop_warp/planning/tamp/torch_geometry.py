"""Plain torch geometry for the particle costs' twin (torch_twin.py): quaternions to matrices, the soft norm,
the half-angle sine of a rotation and the signed distances of kernels/collision.py, batched over leading
dimensions (float64 or float32, differentiable by autograd)."""

from __future__ import annotations

import numpy as np
import torch

SOFT = 1.0e-4  # kernels.particles.SOFT


def quat_matrix(xyzw: np.ndarray) -> np.ndarray:
    """Rotation matrices [K, 3, 3] of quaternions (x, y, z, w) [K, 4], normalized first."""
    xyzw = np.asarray(xyzw, np.float64).reshape(-1, 4)
    x, y, z, w = (xyzw / np.linalg.norm(xyzw, axis=1, keepdims=True)).T
    return np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
                     2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                     2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], 1).reshape(-1, 3, 3)


def soft_norm(square: torch.Tensor) -> torch.Tensor:
    """sqrt(square + SOFT^2) - SOFT (kernels.particles.soft_norm)."""
    return torch.sqrt(square + SOFT * SOFT) - SOFT


def half_angle_sin2(R: torch.Tensor) -> torch.Tensor:
    """sin^2 of half the angle of rotations R [..., 3, 3]: (3 - tr R) / 4, which is 1 - <qa, qb>^2 for R = Ra^T Rb;
    below 90 degrees from the skew part, |vee(R - R^T)|^2 / (4 (1 + tr R)), which keeps small angles in float32."""
    tr = R.diagonal(dim1=-2, dim2=-1).sum(-1)
    a = torch.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], -1)
    small = (a * a).sum(-1) / (4.0 * (1.0 + tr).clamp(min=1.0))
    return torch.where(tr > 1.0, small, ((3.0 - tr) / 4.0).clamp(min=0.0))


def apply(R: torch.Tensor, p: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
    """R x + p over matching leading dimensions: R [..., 3, 3], p [..., 3], x [..., 3]."""
    return (R * x.unsqueeze(-2)).sum(-1) + p


def to_local(R: torch.Tensor, p: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
    """R^T (x - p), broadcasting: R [..., 3, 3], p [..., 3], x [..., 3] (element-wise products, not batched
    3x3 matmuls, which are slow in torch)."""
    return ((x - p).unsqueeze(-1) * R).sum(-2)


def sdf_box(x, R, p, half):
    """Signed distance [m] of points x [..., 3] to boxes (R [K, 3, 3], centre p [K, 3], half extents [K, 3]),
    shape [..., K]."""
    d = to_local(R, p, x.unsqueeze(-2)).abs() - half
    return torch.linalg.vector_norm(d.clamp(min=0.0), dim=-1) + d.max(dim=-1).values.clamp(max=0.0)


def sdf_cylinder(x, R, p, radius, half_height):
    """Signed distance [m] of points x [..., 3] to solid cylinders along their local z, shape [..., K]."""
    local = to_local(R, p, x.unsqueeze(-2))
    radial = torch.linalg.vector_norm(local[..., :2], dim=-1) - radius  # gradient 0, not NaN, on the axis
    axial = local[..., 2].abs() - half_height
    outside = torch.linalg.vector_norm(torch.stack([radial.clamp(min=0.0), axial.clamp(min=0.0)], -1), dim=-1)
    return outside + torch.maximum(radial, axial).clamp(max=0.0)


def sdf_capsule(x, a, b, radius):
    """Signed distance [m] of points x [..., 3] to capsules (segments a-b [K, 3], radius [K]), shape [..., K]."""
    ab = b - a
    ab_sq = (ab * ab).sum(-1)
    xa = x.unsqueeze(-2) - a
    t = torch.where(ab_sq > 0, ((xa * ab).sum(-1) / ab_sq.clamp(min=1e-30)).clamp(0.0, 1.0), torch.zeros_like(ab_sq))
    return torch.linalg.vector_norm(xa - t.unsqueeze(-1) * ab, dim=-1) - radius
