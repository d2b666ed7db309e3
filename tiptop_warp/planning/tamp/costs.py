"""The particle planner's costs as objects behind one small interface, composed by one optimizer.

A cost knows which rows of the shared term buffer (kernels.particles TERM_*) it writes and launches its kernel
into them; the optimizer runs `prepare` (object poses, FK, sphere centres), every cost, and the weighted sum
on one wp.Tape, so each cost's gradient lands in the shared gradient buffers of the configurations and
placements (as Newton's IK objectives write residual and Jacobian slices of shared buffers).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

from tiptop_warp.kernels import particles as pk


@dataclasses.dataclass(frozen=True)
class Cost:
    """A term group: `name`, the rows of `terms` it writes, and its launch(model, data)."""

    name: str
    terms: tuple[int, ...]
    launch: Callable[[pk.ParticleModel, pk.ParticleData], None]

    def evaluate(self, model: pk.ParticleModel, data: pk.ParticleData) -> None:
        """Add this cost's terms of every particle into data.terms (after `pk.prepare`)."""
        self.launch(model, data)


COSTS = (
    Cost("grasp_pose_and_limits", (pk.TERM_POSITION, pk.TERM_ROTATION, pk.TERM_LIMITS), pk.grasp_and_limits),
    Cost("self_collision", (pk.TERM_SELF,), pk.self_collision),
    Cost("robot_vs_world", (pk.TERM_ROBOT_WORLD,), pk.robot_world),
    Cost("robot_vs_movables", (pk.TERM_ROBOT_MOVABLE,), pk.robot_movable),
    Cost("object_vs_world", (pk.TERM_OBJECT_WORLD,), pk.object_world),
    Cost("object_vs_objects", (pk.TERM_OBJECT_OBJECT,), pk.object_object),
    Cost("placement_support", (pk.TERM_SUPPORT, pk.TERM_RESTING), pk.support),
)


def evaluate(model: pk.ParticleModel, data: pk.ParticleData, costs: tuple[Cost, ...] = COSTS) -> None:
    """All terms and the loss of every particle (launches only; tape- and graph-capture-safe)."""
    pk.prepare(model, data)
    for cost in costs:
        cost.evaluate(model, data)
    pk.weighted_sum(model, data)
