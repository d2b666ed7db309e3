"""Batched FK and sphere kernels against pytorch-kinematics (float64), and their wp.Tape gradients against
central finite differences of the float64 reference."""

import numpy as np
import pytest
import pytorch_kinematics as pk
import torch
import warp as wp
from conftest import random_configurations, rotation_angle

from tiptop_warp.kernels import kinematics as kin


@pytest.fixture(scope="module")
def pk_chain(robot_cpu):
    with open(robot_cpu.config.urdf_path, "rb") as f:
        return pk.build_chain_from_urdf(f.read()).to(dtype=torch.float64)


def pk_link_poses(robot, chain, q: np.ndarray) -> dict[str, np.ndarray]:
    """Reference FK: link name -> world poses [N, 4, 4], fingers at the robot's gripper opening."""
    names = chain.get_joint_parameter_names()
    th = np.zeros((q.shape[0], len(names)))
    for j, name in enumerate(names):
        th[:, j] = q[:, robot.joint_names.index(name)] if name in robot.joint_names else 0.5 * robot.gripper_opening
    return {k: v.get_matrix().numpy() for k, v in chain.forward_kinematics(torch.tensor(th)).items()}


def test_fk_matches_pytorch_kinematics(robot, pk_chain):
    """Every link of 1000 random configurations: position within 1e-5 m, orientation within 1e-5 rad."""
    q = random_configurations(robot, 1000, seed=1)
    T = robot.fk(q)
    ref = pk_link_poses(robot, pk_chain, q)
    assert T.shape == (1000, len(robot.link_names), 4, 4)
    for li, name in enumerate(robot.link_names):
        assert np.abs(T[:, li, :3, 3] - ref[name][:, :3, 3]).max() < 1e-5, name
        assert rotation_angle(T[:, li, :3, :3], ref[name][:, :3, :3]).max() < 1e-5, name
    np.testing.assert_allclose(robot.tcp_pose(q), T[:, robot.tcp_index])


def test_spheres_follow_their_links(robot, pk_chain):
    """World sphere centres = reference link pose applied to the link-frame centre; radii unchanged."""
    q = random_configurations(robot, 200, seed=2)
    spheres = robot.spheres(q)
    ref = pk_link_poses(robot, pk_chain, q)
    for s, (li, local) in enumerate(zip(robot.sphere_link_index, robot.sphere_local)):
        M = ref[robot.link_names[li]]
        expected = M[:, :3, :3] @ local + M[:, :3, 3]
        assert np.abs(spheres[:, s, :3] - expected).max() < 1e-5
    np.testing.assert_array_equal(spheres[0, :, 3], robot.sphere_radius)


def test_gripper_opening_moves_fingers(robot_cpu, pk_chain):
    q = random_configurations(robot_cpu, 5, seed=3)
    try:
        robot_cpu.set_gripper_opening(0.02)
        T = robot_cpu.fk(q)
        ref = pk_link_poses(robot_cpu, pk_chain, q)
        left = robot_cpu.link_names.index("panda_leftfinger")
        assert np.abs(T[:, left, :3, 3] - ref["panda_leftfinger"][:, :3, 3]).max() < 1e-5
        gap = np.linalg.norm(T[:, left, :3, 3] - T[:, robot_cpu.link_names.index("panda_rightfinger"), :3, 3], axis=1)
        np.testing.assert_allclose(gap, 0.02, atol=1e-6)
    finally:
        robot_cpu.set_gripper_opening(robot_cpu.config.gripper_default_opening)


@wp.kernel
def weighted_sum_kernel(x: wp.array2d(dtype=wp.vec3), w: wp.array2d(dtype=wp.vec3), out: wp.array(dtype=float)):
    i, s = wp.tid()
    wp.atomic_add(out, i, wp.dot(x[i, s], w[i, s]))


def test_sphere_centre_gradients_match_finite_differences(robot, pk_chain):
    """d/dq of sum_s w_s . c_s(q) through wp.Tape (fk_links -> sphere_centres) vs central differences of the
    float64 pytorch-kinematics reference."""
    n, S = 16, len(robot.sphere_radius)
    rng = np.random.default_rng(4)
    q = random_configurations(robot, n, seed=5)
    w = rng.normal(size=(n, S, 3))
    d = robot.device
    q_wp = wp.array(q.astype(np.float32), dtype=float, device=d, requires_grad=True)
    link_pose = wp.zeros((n, len(robot.link_names)), dtype=wp.transform, device=d, requires_grad=True)
    centres = wp.zeros((n, S), dtype=wp.vec3, device=d, requires_grad=True)
    loss = wp.zeros(n, dtype=float, device=d, requires_grad=True)
    w_wp = wp.array(w.astype(np.float32), dtype=wp.vec3, device=d)
    tape = wp.Tape()
    with tape:
        kin.fk_links(robot.arrays, q_wp, link_pose)
        kin.sphere_centres(robot.arrays, link_pose, centres)
        wp.launch(weighted_sum_kernel, dim=(n, S), inputs=[centres, w_wp], outputs=[loss], device=d)
    tape.backward(grads={loss: wp.ones(n, dtype=float, device=d)})
    grad = q_wp.grad.numpy()

    def reference_loss(qq):
        ref = pk_link_poses(robot, pk_chain, qq)
        total = np.zeros(qq.shape[0])
        for s, (li, local) in enumerate(zip(robot.sphere_link_index, robot.sphere_local)):
            M = ref[robot.link_names[li]]
            total += np.einsum("nj,nj->n", M[:, :3, :3] @ local + M[:, :3, 3], w[:, s])
        return total

    eps = 1e-6
    fd = np.zeros_like(q)
    for j in range(robot.dof):
        dq = np.zeros_like(q)
        dq[:, j] = eps
        fd[:, j] = (reference_loss(q + dq) - reference_loss(q - dq)) / (2 * eps)
    assert np.abs(fd).max() > 0.1  # the check is not vacuous
    np.testing.assert_allclose(grad, fd, rtol=1e-3, atol=2e-3 * np.abs(fd).max())
