"""A Meshcat HTML replay of a plan before it is executed: the planning model's arm along every trajectory and
the objects where the plan puts them (a grasped object rides with the TCP from the close to the open), from
forward kinematics alone (planning.tamp.verify.walk), no simulation."""

from __future__ import annotations

import types

import numpy as np

from tiptop_warp.planning.tamp.scene_model import TampScene
from tiptop_warp.planning.tamp.verify import walk
from tiptop_warp.types import Plan

FPS = 30.0


def plan_recording(robot, scene: TampScene, plan: Plan, fps: float = FPS):
    """Frames at `fps` [Hz] of the plan: time [s], q [rad], link poses and object poses (name -> list of
    [4, 4]), shaped like pipeline.Recording for viz.replay.write_episode_html."""
    rec = types.SimpleNamespace(time=[], q=[], links={n: [] for n in robot.link_names},
                                objects={m.spec.name: [] for m in scene.movable})
    t0 = 0.0
    for step, poses, held, tcp_from_obj in walk(robot, scene, plan):
        if step is None:
            break
        idx = np.unique(np.round(np.arange(0.0, step.duration + 1e-9, 1.0 / fps) / step.dt).astype(int))
        q = step.positions[np.minimum(idx, len(step.positions) - 1)]
        links = robot.fk(q, check_limits=False)
        for k in range(len(q)):
            rec.time.append(t0 + idx[k] * step.dt)
            rec.q.append(q[k])
            for li, name in enumerate(robot.link_names):
                rec.links[name].append(links[k, li])
            for name in rec.objects:
                T = links[k, robot.tcp_index] @ tcp_from_obj if name == held else poses[name]
                rec.objects[name].append(T)
        t0 += step.duration
    return rec


def write_plan_html(robot, scene: TampScene, plan: Plan, path: str) -> int:
    """Write the replay page of `plan` in `scene`; returns its size [bytes]."""
    from tiptop_warp.viz.replay import write_episode_html

    return write_episode_html(robot, scene.spec, plan_recording(robot, scene, plan), path)
