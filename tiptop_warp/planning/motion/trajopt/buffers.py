"""Device-buffer helpers of the trajectory optimizer: the world padded into fixed-capacity buffers (CUDA graphs
keep pointers and lengths), one-allocation arenas, and gradient-free aliases."""

from __future__ import annotations

import dataclasses

import numpy as np
import warp as wp

from tiptop_warp.kernels import collision as col

WORLD_MIN_CAPACITY = 4
"""On CUDA, each primitive type of the world is held in a buffer of at least this many (padded) entries."""
FAR = 1.0e4
"""[m] where padding primitives sit (with zero size), so that they never cost anything."""


def padded_world(world: col.CollisionWorld, buffers: col.CollisionWorld | None = None):
    """`world` copied into fixed-capacity buffers (those of `buffers` where large enough, else new ones of
    the next power of two >= WORLD_MIN_CAPACITY), padded with primitives that never touch anything.

    Returns:
        (the padded CollisionWorld, whether any buffer was newly allocated).
    """
    padded, grown = {}, buffers is None
    for f in dataclasses.fields(world):
        src = getattr(world, f.name)
        if not isinstance(src, wp.array):
            continue
        n = src.shape[0]
        dst = None if buffers is None else getattr(buffers, f.name, None)
        if dst is None or dst.shape[0] < n or dst.dtype != src.dtype:
            cap = max(WORLD_MIN_CAPACITY, 1 << max(0, n - 1).bit_length())
            dst, grown = wp.empty(cap, dtype=src.dtype, device=src.device), True
        if n:  # device-to-device, asynchronous: set_world never waits for the device
            wp.copy(dst, src, count=n)
        if dst.shape[0] > n:
            neutral = _neutral(f.name, src.dtype)
            dst[n:].fill_(src.dtype(*neutral.tolist()) if len(neutral) > 1 else neutral[0].item())
        padded[f.name] = dst
    return dataclasses.replace(world, **padded), grown


def _neutral(name: str, dtype) -> np.ndarray:
    """Flat value of a padding entry of world field `name`: poses and points far away, sizes zero, planes
    facing up far below."""
    size = wp.types.type_size(dtype)
    scalar = wp.dtype_to_numpy(getattr(dtype, "_wp_scalar_type_", dtype))
    if dtype == wp.transform:
        return np.array([FAR, FAR, FAR, 0.0, 0.0, 0.0, 1.0], np.float32)
    if "normal" in name:
        return np.array([0.0, 0.0, 1.0], np.float32)
    if "offset" in name:
        return np.full(size, -FAR, scalar)
    if size == 3 and not any(word in name for word in ("half", "extent", "size")):
        return np.full(3, FAR, scalar)  # a point: centre, segment end
    return np.zeros(size, scalar)  # a size: half extents, radius, height


def alias(a: wp.array) -> wp.array:
    """A view of `a` (same memory) without a gradient: kernels read it without being differentiated."""
    return wp.array(ptr=a.ptr, dtype=a.dtype, shape=a.shape, device=a.device, requires_grad=False)


class Arena:
    """One zero-initialised device allocation carved into arrays of the given (dtype, shape) specs."""

    ALIGN = 256  # [bytes]

    def __init__(self, device, specs):
        offsets, nbytes = [], 0
        for dtype, shape in specs:
            offsets.append(nbytes)
            size = wp.types.type_size_in_bytes(dtype) * int(np.prod(shape))
            nbytes += -(-size // self.ALIGN) * self.ALIGN
        self.offsets, self.specs = offsets, specs
        self.buffer = wp.zeros(nbytes // 4, dtype=float, device=device)
        self.arrays = [wp.array(ptr=self.buffer.ptr + off, dtype=dtype, shape=shape, device=device)
                       for off, (dtype, shape) in zip(offsets, specs)]

    @staticmethod
    def view(arena: Arena, first: int, last: int) -> wp.array:
        """Floats spanning arrays first .. last - 1 (with their alignment padding)."""
        end = arena.offsets[last] if last < len(arena.offsets) else arena.buffer.shape[0] * 4
        return wp.array(ptr=arena.buffer.ptr + arena.offsets[first], dtype=float,
                        shape=((end - arena.offsets[first]) // 4,), device=arena.buffer.device)
