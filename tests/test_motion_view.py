"""The motion page (tiptop_warp/viz/motion.py, `tiptop-warp motion-view`): the commands embedded in the
HTML, decoded back from their msgpack blobs, place every obstacle where the planning world has it, carry the
held object on the TCP link and animate the whole trajectory."""

import base64
import re

import numpy as np
import pytest
import umsgpack

from tiptop_warp.cli import main
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.planning.world import Box, Cylinder, PlanningWorld, Sphere, SphereSet
from tiptop_warp.viz.motion import write_motion_html


def commands(path: str) -> list[dict]:
    """The meshcat commands a saved page replays (the base64 msgpack blobs it fetches)."""
    html = open(path).read()
    blobs = re.findall(r'fetch\("data:application/octet-binary;base64,([A-Za-z0-9+/=]+)"', html)
    return [umsgpack.unpackb(base64.b64decode(b)) for b in blobs]


def pose(p, yaw: float = 0.0) -> np.ndarray:
    T = np.eye(4)
    c, s = np.cos(yaw), np.sin(yaw)
    T[:2, :2] = [[c, -s], [s, c]]
    T[:3, 3] = p
    return T


def test_page_holds_the_world_the_held_object_and_the_trajectory(robot_cpu, tmp_path):
    tipped = pose([0.4, -0.3, 0.2]) @ np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])
    world = PlanningWorld(
        (Box("post", pose([0.5, 0.0, 0.15], 0.4), (0.1, 0.1, 0.3)), Sphere("ball", np.array([0.3, 0.3, 0.4]), 0.05),
         Cylinder("can", tipped, 0.04, 0.12), SphereSet("cloud", np.array([[0.6, 0.2, 0.1], [0.6, 0.25, 0.1]]),
                                                       np.array([0.02, 0.03]))),
        attached=SphereSet("held", np.array([[0.0, 0.0, 0.05]]), np.array([0.03])))
    q0 = robot_cpu.config.q_home
    traj = time_parameterize(np.stack([q0, q0 + 0.3]), robot_cpu.joint_limits, dt=0.002)
    out = tmp_path / "motion.html"
    write_motion_html(robot_cpu, world, traj.positions, traj.dt, str(out))
    cmds = commands(str(out))
    objects = {c["path"] for c in cmds if c["type"] == "set_object"}
    transforms = {c["path"]: np.array(c["matrix"]).reshape(4, 4).T for c in cmds if c["type"] == "set_transform"}
    tcp_link = robot_cpu.link_names[robot_cpu.tcp_index]
    for name in ("post", "ball", "can", "cloud/0", "cloud/1", "tcp_path"):
        assert f"/meshcat/world/{name}" in objects, name
    assert f"/meshcat/robot/{tcp_link}/held_0" in objects
    np.testing.assert_allclose(transforms["/meshcat/world/post"], world.obstacles[0].pose, atol=1e-9)
    np.testing.assert_allclose(transforms["/meshcat/world/ball"][:3, 3], [0.3, 0.3, 0.4])
    can = transforms["/meshcat/world/can"]  # meshcat cylinders run along their y axis
    np.testing.assert_allclose(can[:3, 1], tipped[:3, 2], atol=1e-9)
    np.testing.assert_allclose(can[:3, 3], tipped[:3, 3], atol=1e-9)
    np.testing.assert_allclose(transforms[f"/meshcat/robot/{tcp_link}/held_0"][:3, 3], [0.0, 0.0, 0.05])
    (anim,) = [c for c in cmds if c["type"] == "set_animation"]
    clip = anim["animations"][0]["clip"]
    frames = len(clip["tracks"][0]["keys"])
    assert frames == int(np.ceil(len(traj.positions) / 17)) + (0 if (len(traj.positions) - 1) % 17 == 0 else 1)
    assert clip["fps"] == 30.0  # 1 / (30 fps x 2 ms) = 16.7 -> every 17th sample, the last one appended
    last = robot_cpu.fk(traj.positions[-1])[0]
    tracks = {a["path"]: a["clip"]["tracks"] for a in anim["animations"]}
    position = [t for t in tracks[f"/meshcat/robot/{tcp_link}"] if t["name"] == ".position"][0]
    np.testing.assert_allclose(position["keys"][-1]["value"], last[robot_cpu.tcp_index][:3, 3], atol=1e-5)


def test_motion_view_command(tmp_path, capsys):
    out = tmp_path / "mv.html"
    assert main(["motion-view", "benchmarks/motion_problems", "table_pick/0001", "--planner", "rrtc",
                 "--html", str(out)]) == 0
    assert "table_pick/0001: rrtc" in capsys.readouterr().out
    paths = {c["path"] for c in commands(str(out)) if c["type"] == "set_object"}
    assert "/meshcat/world/table" in paths


def test_motion_view_unknown_problem_is_named(capsys):
    assert main(["motion-view", "benchmarks/motion_problems", "no/such"]) == 2
    err = capsys.readouterr().err
    assert "no problem 'no/such'" in err and "table_pick/0001" in err


@pytest.mark.parametrize("bad", [np.zeros((0, 7))])
def test_empty_trajectory_is_rejected(robot_cpu, tmp_path, bad):
    with pytest.raises(ValueError, match="positions"):
        write_motion_html(robot_cpu, PlanningWorld(), bad, 0.002, str(tmp_path / "x.html"))
