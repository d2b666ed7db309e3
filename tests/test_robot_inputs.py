"""Bad input to the robot API gets a clear, typed error naming the problem."""

import numpy as np
import pytest

from tiptop_warp.errors import InputError, JointLimitError, UnknownRobotError
from tiptop_warp.robot import known_robots, load_robot


def test_unknown_robot_lists_known_ones():
    with pytest.raises(UnknownRobotError, match="franka_panda") as e:
        load_robot("ur5e")
    assert "ur5e" in str(e.value)
    assert "franka_panda" in known_robots()


@pytest.mark.parametrize("q, match", [
    (np.zeros((3, 6)), r"shape \(N, 7\)"),
    (np.zeros((2, 3, 7)), "shape"),
    (np.array([["a"] * 7]), "numeric"),
])
def test_wrong_shapes_and_dtypes(robot_cpu, q, match):
    with pytest.raises(InputError, match=match):
        robot_cpu.fk(q)


def test_nan_configuration_names_the_row(robot_cpu):
    q = np.tile(robot_cpu.config.q_home, (4, 1))
    q[2, 3] = np.nan
    for method in (robot_cpu.fk, robot_cpu.spheres, robot_cpu.tcp_pose):
        with pytest.raises(InputError, match=r"NaN.*\[2\]"):
            method(q)


def test_joint_outside_limits(robot_cpu):
    q = robot_cpu.config.q_home.copy()
    q[3] = 0.5  # joint 4 must stay below -0.0698 rad
    with pytest.raises(JointLimitError, match="panda_joint4"):
        robot_cpu.fk(q)
    assert not robot_cpu.within_limits(q)[0]
    assert robot_cpu.fk(q, check_limits=False).shape == (1, len(robot_cpu.link_names), 4, 4)


def test_bad_ik_targets(robot_cpu):
    with pytest.raises(InputError, match=r"\(N, 4, 4\)"):
        robot_cpu.ik(np.eye(3))
    bad = np.eye(4)
    bad[0, 0] = 2.0
    with pytest.raises(InputError, match="rigid"):
        robot_cpu.ik(bad)
    nan = np.eye(4)
    nan[0, 3] = np.nan
    with pytest.raises(InputError, match="NaN"):
        robot_cpu.ik(nan)
    with pytest.raises(InputError, match="empty"):
        robot_cpu.ik(np.zeros((0, 4, 4)))
    projective = robot_cpu.tcp_pose(robot_cpu.config.q_home)[0]
    projective[3] = [1, 2, 3, 4]  # a reachable pose with a projective bottom row was solved as if it were rigid
    with pytest.raises(InputError, match="bottom row"):
        robot_cpu.ik(projective)


@pytest.mark.parametrize("kwargs, message", [({"seed": -1}, "seed must be an integer"),
                                             ({"num_seeds": 0}, "num_seeds"), ({"max_iters": 2.5}, "max_iters"),
                                             ({"pos_tol": float("nan")}, "pos_tol must be a finite"),
                                             ({"rot_tol": -1.0}, "must be > 0")])
def test_bad_ik_settings(robot_cpu, kwargs, message):
    with pytest.raises(InputError, match=message):
        robot_cpu.ik(robot_cpu.tcp_pose(robot_cpu.config.q_home), **kwargs)


def test_bad_device_and_gripper(robot_cpu):
    with pytest.raises(InputError, match="device"):
        load_robot("franka_panda", device="tpu")
    with pytest.raises(InputError, match="opening"):
        robot_cpu.set_gripper_opening(0.2)
