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
    # The search variant this device launches, at its launch's block size (rrt_connect.search_kernel): the lanes
    # on a GPU, one thread per pair on the CPU; the other variant is built if a search asks for it.
    cuda = wp.get_device(device).is_cuda
    search = rrt_connect.search_kernel(lanes=cuda)
    wp.load_module(search.module, device=device, block_dim=rrt_connect.LANES if cuda else None)
    wp.force_load(device=device)  # the rest; loaded variants (the search's block size) are reused
