"""What a scene is, independent of who reads it: the table, the objects (shape, size, pose, movable or
fixed) and their support faces, as frozen dataclasses that check their own fields; the builder that places
objects resting on the table or on each other; and the pure NumPy geometry they need.

Problem files, scenario scripts and (later) perception produce a SceneSpec; the simulator (`tiptop_warp.sim`)
builds a Newton world from it and the planner (`tiptop_warp.planning.tamp`) plans in it. Nothing here imports
newton or warp.
"""

from tiptop_warp.errors import SceneError
from tiptop_warp.scene.builder import SceneBuilder, SceneSpec, resting_pose, validate_layout
from tiptop_warp.scene.geometry import pose_xyz_yaw
from tiptop_warp.scene.specs import ObjectSpec, SupportSurface, TableSpec

__all__ = ["ObjectSpec", "SceneBuilder", "SceneError", "SceneSpec", "SupportSurface", "TableSpec", "pose_xyz_yaw",
           "resting_pose", "validate_layout"]
