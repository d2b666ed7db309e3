"""Compile every kernel module once for a device, so later calls load from Warp's on-disk kernel cache."""

import warp as wp


def compile_all(device: str = "cpu", dofs: tuple[int, ...] = (7,)) -> None:
    """Load (compiling where the cache misses) all kernel modules of this package on `device`."""
    # importing a module registers its kernels with Warp
    from . import (  # noqa: F401
        certify,
        collision,
        grasp_sampling,
        ik,
        kinematics,
        optim,
        particles,
        perception,
        rollout,
        rrt_connect,
        sampling,
        sdf_grad,
        shortcut,
        trajopt_grad,
        validity,
    )

    for dof in dofs:
        ik.ik_kernels(dof)
    wp.force_load(device=device)
