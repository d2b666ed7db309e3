"""Writing problem files: a TampProblem back into the mapping that problem_from_dict reads."""

from __future__ import annotations

import os
import typing

import numpy as np

from tiptop_warp.planning.tamp.problem_fields import VERSION
from tiptop_warp.planning.tamp.rotations import matrix_quaternion
from tiptop_warp.scene import ObjectSpec

if typing.TYPE_CHECKING:
    from tiptop_warp.planning.tamp.problem import TampProblem


def problem_to_dict(problem: TampProblem) -> dict:
    """The problem as a problem-file mapping (plain Python types, ready for yaml.safe_dump); problem_from_dict
    reads it back to the same scene, goal and start. Mesh paths are written absolute."""
    scene, t = problem.scene, problem.scene.table
    q = problem.q_start if problem.q_start is not None else scene.robot_q0
    out = {"version": VERSION, "name": problem.name, "instruction": problem.instruction}
    if q is not None:
        out["q_start"] = [float(v) for v in q]
    out["table"] = {"size": list(t.size), "centre_xy": list(t.centre_xy), "top_z": t.top_z, "texture": t.texture,
                    "colour": list(t.colour), "friction": t.friction}
    out["objects"] = [_object_dict(o) for o in scene.objects]
    out["goal"] = [[a.obj, a.support] for a in problem.goal]
    return out


def _object_dict(o: ObjectSpec) -> dict:
    lo, hi = o.local_bounds()
    T = o.world_from_object
    d = {"name": o.name, "shape": o.shape}
    if o.shape == "mesh":
        d |= {"mesh": os.path.abspath(o.mesh_path), "scale": [float(s) for s in o.mesh_scale]}
    else:
        d["size"] = [float(s) for s in o.size]
    d["position"] = [float(v) for v in T[:3, :3] @ (0.5 * (lo + hi)) + T[:3, 3]]
    if abs(T[2, 2] - 1.0) < 1e-12:
        d["yaw"] = float(np.arctan2(T[1, 0], T[0, 0]))
    else:
        d["quaternion"] = [float(v) for v in matrix_quaternion(T[:3, :3])]
    d |= {"movable": not o.static, "colour": list(o.colour), "category": o.category, "mass": o.mass,
          "friction": o.friction, "texture": o.texture}
    return d
