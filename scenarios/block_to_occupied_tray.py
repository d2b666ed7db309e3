"""Put the red block on the tray, which a soup can already takes: clearing an occupied placement region.

    python scenarios/block_to_occupied_tray.py [--seed 3] [--html out/block_to_occupied_tray.html]

The tray is small (13 x 12 cm outside, 11.8 x 10.8 cm of floor) and the YCB tomato soup can (66 mm across) stands
on its floor near the middle, so no 5 cm block fits beside it: the planner must move the can to the table first.
The seed moves the can on the tray, the tray, the block, and a blue block that must stay where it is.
"""

import os
import sys

import numpy as np

from tiptop_warp.sim import SceneBuilder, SceneSpec

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _ycb  # noqa: E402  (scenarios/_ycb.py: the YCB items)

CATEGORY = "multi_step"
INSTRUCTION = "put the red block on the tray"
GOAL = [("red_block", "tray")]
TRAY = (0.13, 0.12, 0.02)  # [m] outside extents and rim height


def build_scene(seed: int = 0) -> SceneSpec:
    rng = np.random.default_rng(seed)
    b = SceneBuilder()
    tray = _ycb.jitter(rng, (0.5, 0.2), 0.03)
    turn = _ycb.yaw(rng, 0.3)
    _ycb.add_tray(b, "tray", tray, "green", size=TRAY, yaw=turn)
    _ycb.add(b, "soup_can", _ycb.SOUP_CAN, _ycb.jitter(rng, tray, 0.008), on="tray")
    _ycb.add(b, "red_block", _ycb.block(0.05, "red"), _ycb.jitter(rng, (0.5, -0.17), 0.04), _ycb.yaw(rng, 0.6))
    _ycb.add(b, "blue_block", _ycb.block(0.05, "blue"), _ycb.jitter(rng, (0.64, -0.02), 0.03), _ycb.yaw(rng, 0.6))
    return b.build()


if __name__ == "__main__":
    from tiptop_warp.scenario import main

    main(__file__)
