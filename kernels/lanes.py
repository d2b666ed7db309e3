"""Lanes: the threads of one block sharing the work of one logical thread (a tree pair of kernels/rrt_connect.py).

Every lane of the block runs the same scalar code on the same data, so they take the same branches and write
the same values; only the collision terms of a configuration are divided among them (`owns`), and their partial
results are combined with tile reductions, which every lane reaches (uniform control flow) and which give every
lane the same answer. A kernel launched with wp.launch_tiled(..., block_dim=B) passes `wp.vec2i(lane, B)`;
every other caller passes the int 0, a single lane, and the Warp overloads below then compile to the plain
serial code (no tile operation, no ownership test): the CPU, and one thread per search on a GPU.

Rules for code run by the lanes of a block (they are not otherwise synchronized): each lane reads back only what
it wrote itself or what every lane wrote with the same value; a location is rewritten with a new value only
after a reduction that every lane passes after its last read of the old one (each evaluation of a
configuration ends with one); counters that lanes would increment together are written by the first lane
alone (`leads`); values another thread may change (another pair's `found`) are read through a reduction.
"""

from __future__ import annotations

import warp as wp


@wp.func
def owns(lanes: int, k: int):
    """Whether this lane does work item k: a single lane does every item."""
    return True


@wp.func
def owns(lanes: wp.vec2i, k: int):  # noqa: F811 - a Warp overload, chosen by argument type
    """Whether lane lanes[0] of lanes[1] does work item k (items dealt round-robin)."""
    return k % lanes[1] == lanes[0]


@wp.func
def leads(lanes: int):
    """Whether this lane writes what only one lane may (counters): a single lane does."""
    return True


@wp.func
def leads(lanes: wp.vec2i):  # noqa: F811
    """Whether this is the block's first lane."""
    return lanes[0] == 0


@wp.func
def lanes_min(lanes: int, x: float):
    """The smallest x over the lanes: x itself for a single lane."""
    return x


@wp.func
def lanes_min(lanes: wp.vec2i, x: float):  # noqa: F811
    """The smallest x over the block's lanes, given to every lane."""
    return wp.tile_extract(wp.tile_min(wp.tile(x)), 0)


@wp.func
def lanes_min(lanes: int, x: int):  # noqa: F811
    """The smallest x over the lanes: x itself for a single lane."""
    return x


@wp.func
def lanes_min(lanes: wp.vec2i, x: int):  # noqa: F811
    """The smallest x over the block's lanes, given to every lane."""
    return wp.tile_extract(wp.tile_min(wp.tile(x)), 0)


@wp.func
def _bit_or(a: wp.uint64, b: wp.uint64):
    return a | b


@wp.func
def lanes_or(lanes: int, x: wp.uint64):
    """The bitwise or of x over the lanes: x itself for a single lane."""
    return x


@wp.func
def lanes_or(lanes: wp.vec2i, x: wp.uint64):  # noqa: F811
    """The bitwise or of x over the block's lanes, given to every lane."""
    return wp.tile_extract(wp.tile_reduce(_bit_or, wp.tile(x)), 0)


@wp.func
def lanes_argmin(lanes: int, d: float, k: int):
    """The item k of the smallest d over the lanes: k itself for a single lane."""
    return k


@wp.func
def lanes_argmin(lanes: wp.vec2i, d: float, k: int):  # noqa: F811
    """The item k of the lane with the smallest d (the first such lane), given to every lane."""
    best = wp.tile_extract(wp.tile_argmin(wp.tile(d)), 0)
    return wp.tile_extract(wp.tile(k), best)


@wp.func
def lane_of(team: int, lane: int):
    """The lanes of a kernel launched one thread per task (team 0): a single lane."""
    return int(0)


@wp.func
def lane_of(team: wp.vec2i, lane: int):  # noqa: F811
    """Lane `lane` of a block of team[1] lanes (a kernel launched with wp.launch_tiled, team = (0, block_dim))."""
    return wp.vec2i(lane, team[1])


@wp.func
def lane_index(lanes: int):
    """This lane's index: 0 for a single lane."""
    return int(0)


@wp.func
def lane_index(lanes: wp.vec2i):  # noqa: F811
    return lanes[0]


@wp.func
def lane_count(lanes: int):
    """How many lanes share the work: 1."""
    return int(1)


@wp.func
def lane_count(lanes: wp.vec2i):  # noqa: F811
    return lanes[1]


@wp.func
def lanes_sync(lanes: int):
    """Nothing to wait for: a single lane."""
    return


@wp.func
def lanes_sync(lanes: wp.vec2i):  # noqa: F811
    """Waits until every lane of the block gets here (a reduction): reads before it happen before writes after."""
    lanes_min(lanes, int(0))
