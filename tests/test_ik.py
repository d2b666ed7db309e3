"""Batched LM inverse kinematics: reachable targets (FK of random in-limit configurations) are solved to the
tolerances, checked by an independent FK pass; unreachable ones are reported as failures."""

import numpy as np
from conftest import random_configurations, rotation_angle


def test_ik_solves_reachable_targets(robot):
    """>= 99 % of 500 reachable random TCP targets solved to <= 1 mm and <= 0.01 rad, within limits."""
    targets = robot.tcp_pose(random_configurations(robot, 500, seed=11))
    q, success, pos_err, rot_err = robot.ik(targets, seed=0)
    assert success.mean() >= 0.99, f"solved {success.mean():.3f}"
    assert robot.within_limits(q).all()
    # independent check of the reported errors: FK of the answers against the targets
    reached = robot.tcp_pose(q)
    true_pos = np.linalg.norm(reached[:, :3, 3] - targets[:, :3, 3], axis=1)
    true_rot = rotation_angle(reached[:, :3, :3], targets[:, :3, :3])
    np.testing.assert_allclose(pos_err, true_pos, atol=2e-5)
    np.testing.assert_allclose(rot_err, true_rot, atol=2e-5)
    assert (true_pos[success] <= 1e-3).all() and (rot_err[success] <= 1e-2).all()


def test_ik_reports_unreachable_targets_as_failures(robot):
    """Targets 2 m away, or behind the base column, cannot be reached: success is False, errors are large."""
    T = np.tile(np.eye(4), (3, 1, 1))
    T[0, :3, 3] = [2.0, 0.0, 0.5]
    T[1, :3, 3] = [0.0, 0.0, 1.6]
    T[2, :3, 3] = [0.0, -1.5, -0.3]
    q, success, pos_err, _ = robot.ik(T, num_seeds=8)
    assert not success.any()
    assert (pos_err > 0.1).all()
    assert robot.within_limits(q).all()


def test_ik_is_deterministic_and_honours_q_init(robot_cpu):
    q_true = random_configurations(robot_cpu, 20, seed=12)
    targets = robot_cpu.tcp_pose(q_true)
    a = robot_cpu.ik(targets, seed=3, num_seeds=8)
    b = robot_cpu.ik(targets, seed=3, num_seeds=8)
    np.testing.assert_array_equal(a.q, b.q)
    # started at the true answer, the chosen solution among successes is the one closest to it
    c = robot_cpu.ik(targets, seed=3, num_seeds=8, q_init=q_true)
    assert c.success.all()
    assert np.abs(c.q - q_true).max() < 1e-2


def test_ik_limit_margin_keeps_answers_inside(robot_cpu):
    """Targets reached by configurations near the limits: with a margin the answers stay that far inside."""
    lim = robot_cpu.joint_limits
    q = random_configurations(robot_cpu, 50, seed=13)
    q[:, 1] = lim.upper[1] - 0.005  # joint 2 almost at its limit
    res = robot_cpu.ik(robot_cpu.tcp_pose(q), limit_margin=0.02)
    assert (res.q >= lim.lower + 0.02 - 1e-6).all() and (res.q <= lim.upper - 0.02 + 1e-6).all()
    assert res.success.mean() > 0.5  # most are still reachable another way


def test_joint_chain_folds_the_tcp_chain_exactly(robot_cpu):
    """The IK kernel's actuated-joint chain (fixed links folded into one transform per joint) composes to the
    same TCP pose as the full link-table FK kernel, at random configurations and another gripper opening."""
    from tiptop_warp.kernels.kinematics import joint_motion_matrix
    from tiptop_warp.kernels.poses import transforms_to_matrices
    from tiptop_warp.planning.motion.host_kinematics import tcp_positions

    def chain_tcp(chain, q):
        pre = transforms_to_matrices(chain.joint_from_previous.numpy().astype(np.float64))
        axes, types = chain.joint_axis.numpy(), chain.joint_type.numpy()
        tip = transforms_to_matrices(np.array(chain.tip, np.float64))
        X = np.eye(4)
        for j in range(robot_cpu.dof):
            X = X @ pre[j] @ joint_motion_matrix(int(types[j]), axes[j], q[j])
        return X @ tip

    q = random_configurations(robot_cpu, 5, seed=14)
    opening = robot_cpu.gripper_opening
    try:
        for width in (opening, 0.01):
            robot_cpu.set_gripper_opening(width)
            expected = robot_cpu.tcp_pose(q)
            got = np.stack([chain_tcp(robot_cpu._ik_chain, qi) for qi in q])
            np.testing.assert_allclose(tcp_positions(robot_cpu, q), expected[:, :3, 3], atol=3e-6)  # host fold
            np.testing.assert_allclose(got, expected, atol=2e-6)
    finally:
        robot_cpu.set_gripper_opening(opening)


def test_joint_chain_rejects_joints_out_of_q_order():
    """A chain whose actuated joints are not q columns 0..dof-1 in order is refused with a named error."""
    import pytest

    from tiptop_warp.kernels import ik
    from tiptop_warp.kernels.kinematics import fold_chain

    L = 3
    folded = fold_chain(np.arange(L), np.tile(np.eye(4), (L, 1, 1)), np.ones(L, np.int32), np.tile([0, 0, 1.0], (L, 1)),
                        np.array([-1, 1, 0], np.int32), np.zeros(L))
    with pytest.raises(ValueError, match="q columns 0..1 in order"):
        ik.joint_chain(folded, 2, "cpu")
