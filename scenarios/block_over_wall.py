"""Carry the block over a wall onto the tray: the straight joint-space carry would hit the wall, so the
free-space moves come from the collision-free motion planner (RRT-Connect on the Warp validity kernel).

    python scenarios/block_over_wall.py [--seed 3] [--html out/block_over_wall.html]
"""

import numpy as np

from tiptop_warp.sim import SceneBuilder, SceneSpec

INSTRUCTION = "put the red block on the tray to the left of the wall"  # left: +y, as the robot sees it
GOAL = [("block", "tray")]


def build_scene(seed: int = 0) -> SceneSpec:
    rng = np.random.default_rng(seed)
    return (SceneBuilder()
            .add_box("block", size=(0.04, 0.045, 0.05), xy=(rng.uniform(0.45, 0.6), rng.uniform(-0.22, -0.12)),
                     yaw=rng.uniform(-0.5, 0.5), mass=0.08, colour=(0.85, 0.1, 0.1), category="block",
                     texture="checker")
            .add_box("wall", size=(0.30, 0.03, 0.30), xy=(0.52, 0.04), static=True, colour=(0.7, 0.7, 0.75),
                     category="wall")
            .add_tray("tray", xy=(0.5, 0.24), colour=(0.3, 0.3, 0.3), category="tray")
            .build())


if __name__ == "__main__":
    from tiptop_warp.scenario import main

    main(__file__)
