"""Simulation: the Newton world that simulates a scene (tiptop_warp.scene, re-exported here).

This is the only package that imports newton. `SceneBuilder`, the specs and `SceneError` import without it;
`SimWorld` and the predicates load newton on first use.
"""

from tiptop_warp.errors import SceneError, SimulationError
from tiptop_warp.scene.builder import SceneBuilder, SceneSpec, resting_pose, validate_layout
from tiptop_warp.scene.geometry import pose_xyz_yaw
from tiptop_warp.scene.specs import ObjectSpec, SupportSurface, TableSpec

_LAZY = {"SimWorld": "tiptop_warp.sim.world", "StereoCamera": "tiptop_warp.sim.camera", "on": "tiptop_warp.sim.predicates",
         "holding": "tiptop_warp.sim.predicates", "displacement": "tiptop_warp.sim.predicates"}

__all__ = ["ObjectSpec", "SceneBuilder", "SceneError", "SceneSpec", "SimWorld", "StereoCamera", "SimulationError",
           "SupportSurface", "TableSpec", "displacement", "holding", "on", "pose_xyz_yaw", "resting_pose",
           "validate_layout"]


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'tiptop_warp.sim' has no attribute {name!r}")
