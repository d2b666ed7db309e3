"""The IK's work savings change no answer they should not: restarts in rounds give the CPU the very answers of
one round, a restart stopped for stalling leaves the converging ones as they were, and the restarts are fixed
by the seed (checked against one-round, no-stall runs of the same kernel and an independent FK pass)."""

import numpy as np
import pytest
import warp as wp
from conftest import random_configurations

from tiptop_warp.kernels import ik, poses

K, ITERS = 16, 100


def solve(robot, T, **kw):
    targets = wp.array(poses.matrix_to_pose7(T).astype(np.float32), dtype=wp.transform, device=robot.device)
    lim = robot.joint_limits
    args = dict(lower=lim.lower, upper=lim.upper, q_init=None, seed=4, num_seeds=K, max_iters=ITERS,
                pos_tol=1e-3, rot_tol=1e-2)
    return ik.solve(robot.arrays, robot._ik_chain, targets, **{**args, **kw})


def first_converged(res) -> np.ndarray:
    """Index of each target's first converged restart, -1 if none, shape [T]."""
    conv = res.stop == ik.STOP_CONVERGED
    return np.where(conv.any(1), conv.argmax(1), -1)


@pytest.fixture(scope="module")
def targets(robot_cpu):
    return robot_cpu.tcp_pose(random_configurations(robot_cpu, 150, seed=21))


def test_restart_rounds_cover_every_restart_once():
    assert ik.restart_rounds(32) == (4, 8, 16, 4)
    assert ik.restart_rounds(3) == (3,)
    assert all(sum(ik.restart_rounds(k)) == k for k in range(1, 70))


def test_rounds_give_the_answers_of_one_round_with_less_work(robot_cpu, targets):
    """On the CPU (restarts in order) rounds must reproduce one round exactly, and run fewer LM iterations:
    restarts of a target after its first converging one are not started at all."""
    one = solve(robot_cpu, targets, rounds=(K,))
    rounds = solve(robot_cpu, targets, rounds=(2, 4, 10))
    assert one.success.mean() >= 0.97
    np.testing.assert_array_equal(rounds.success, one.success)
    np.testing.assert_array_equal(rounds.q, one.q)
    ran = rounds.iterations != ik.NOT_RUN
    np.testing.assert_array_equal(rounds.iterations[ran], one.iterations[ran])  # a restart is the same in any round
    assert (~ran).sum() > 5 * len(targets)  # most targets never started their later restarts
    assert ran[:, :2].all()  # the first round runs for every target
    # the answers are real: independent FK of the reported configurations
    reached = robot_cpu.tcp_pose(rounds.q)
    err = np.linalg.norm(reached[:, :3, 3] - targets[:, :3, 3], axis=1)
    assert (err[rounds.success] <= 1e-3).all()


def test_stall_stop_leaves_converging_restarts_alone(robot_cpu, targets):
    """Every restart runs to its end (no early stop): those that converge with the stall stop converge in
    exactly as many iterations without it, the stall stop only ever shortens a restart, and nearly every
    target keeps a converging restart."""
    free = solve(robot_cpu, targets, early_stop=False, stall_window=0)
    cut = solve(robot_cpu, targets, early_stop=False)
    conv_free, conv_cut = free.stop == ik.STOP_CONVERGED, cut.stop == ik.STOP_CONVERGED
    assert (conv_cut <= conv_free).all()
    np.testing.assert_array_equal(cut.iterations[conv_cut], free.iterations[conv_cut])
    assert (cut.iterations <= free.iterations).all()
    stalled = cut.stop == ik.STOP_STALLED
    assert stalled.mean() > 0.3  # the rule does fire: most non-converging restarts are cut short
    assert (cut.iterations[stalled] < free.iterations[stalled]).all()
    assert conv_cut.any(1).sum() >= conv_free.any(1).sum() - 2
    assert cut.iterations.sum() < 0.6 * free.iterations.sum()


def test_stall_stop_keeps_the_first_converged_answer(robot_cpu, targets):
    """With early stop and one round the answer is the first restart (in order) that converges; wherever the
    stall stop did not cut that restart, the answer is bit-identical."""
    free = solve(robot_cpu, targets, rounds=(K,), stall_window=0)
    cut = solve(robot_cpu, targets, rounds=(K,))
    same = (first_converged(free) == first_converged(cut)) & (first_converged(free) >= 0)
    assert same.mean() >= 0.9
    np.testing.assert_array_equal(cut.q[same], free.q[same])
    assert cut.success.sum() >= free.success.sum() - 2


def test_restarts_are_fixed_by_the_seed(robot_cpu, targets):
    """Same seed: the same restarts (bitwise the same answers and iteration counts); another seed: others."""
    a, b = solve(robot_cpu, targets[:40]), solve(robot_cpu, targets[:40])
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_array_equal(a.iterations, b.iterations)
    c = solve(robot_cpu, targets[:40], seed=5)
    assert not np.array_equal(a.iterations, c.iterations)


def test_rounds_must_add_up(robot_cpu, targets):
    with pytest.raises(ValueError, match="add up to num_seeds = 16"):
        solve(robot_cpu, targets[:2], rounds=(4, 4))
    with pytest.raises(ValueError, match=">= 1 each"):
        solve(robot_cpu, targets[:2], rounds=(16, 0))
