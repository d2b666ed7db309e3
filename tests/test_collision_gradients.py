"""Collision cost of the robot's spheres, differentiated through FK with wp.Tape, against central finite
differences of an independent float64 reference (pytorch-kinematics FK + NumPy signed distances)."""

import numpy as np
import pytest
import pytorch_kinematics as pk
import torch
import warp as wp
from conftest import random_configurations

from tiptop_warp.kernels import collision as col
from tiptop_warp.kernels import kinematics as kin

ETA = 0.05  # [m] activation distance
PLANE_Z = 0.25  # [m] everything below this horizontal plane counts as solid
BOX_CENTRE, BOX_HALF = np.array([0.45, 0.1, 0.5]), np.array([0.15, 0.2, 0.1])


def penetration_cost(clearance: np.ndarray, eta: float) -> np.ndarray:
    p = eta - clearance
    return np.where(p <= 0, 0.0, np.where(p <= eta, p * p / (2 * eta), p - eta / 2))


def box_sdf(x: np.ndarray) -> np.ndarray:
    d = np.abs(x - BOX_CENTRE) - BOX_HALF
    return np.linalg.norm(np.maximum(d, 0), axis=-1) + np.minimum(d.max(-1), 0)


class Reference:
    """float64 twin: sphere centres from pytorch-kinematics, costs from closed-form distances."""

    def __init__(self, robot):
        with open(robot.config.urdf_path, "rb") as f:
            self.chain = pk.build_chain_from_urdf(f.read()).to(dtype=torch.float64)
        self.robot = robot

    def centres(self, q):
        names = self.chain.get_joint_parameter_names()
        th = np.array([[qq[self.robot.joint_names.index(n)] if n in self.robot.joint_names else 0.04 for n in names]
                       for qq in q])
        poses = {k: v.get_matrix().numpy() for k, v in self.chain.forward_kinematics(torch.tensor(th)).items()}
        out = np.zeros((q.shape[0], len(self.robot.sphere_radius), 3))
        for s, (li, local) in enumerate(zip(self.robot.sphere_link_index, self.robot.sphere_local)):
            M = poses[self.robot.link_names[li]]
            out[:, s] = M[:, :3, :3] @ local + M[:, :3, 3]
        return out

    def world_cost(self, q):
        c, r = self.centres(q), self.robot.sphere_radius
        plane = penetration_cost(c[..., 2] - PLANE_Z - r, ETA)
        box = penetration_cost(box_sdf(c) - r, ETA)
        return (plane + box).sum(-1)

    def self_cost(self, q):
        c, r = self.centres(q), self.robot.sphere_radius
        i, j = self.robot.self_collision_pairs.T
        d = np.linalg.norm(c[:, i] - c[:, j], axis=-1) - r[i] - r[j]
        return penetration_cost(d, ETA).sum(-1)


def tape_gradient(robot, q, world: bool):
    d, n = robot.device, q.shape[0]
    q_wp = wp.array(q.astype(np.float32), dtype=float, device=d, requires_grad=True)
    poses = wp.zeros((n, len(robot.link_names)), dtype=wp.transform, device=d, requires_grad=True)
    centres = wp.zeros((n, len(robot.sphere_radius)), dtype=wp.vec3, device=d, requires_grad=True)
    cworld = col.CollisionWorld.from_numpy(planes=(np.array([[0.0, 0.0, 1.0]]), np.array([PLANE_Z])),
                                           boxes=(np.array([[*BOX_CENTRE, 0, 0, 0, 1]]), BOX_HALF[None]), device=d)
    tape = wp.Tape()
    with tape:
        kin.fk_links(robot.arrays, q_wp, poses)
        kin.sphere_centres(robot.arrays, poses, centres)
        if world:
            res = col.world_collision(centres, robot.arrays.sphere_radius, cworld, eta=ETA)
        else:
            res = col.self_collision(centres, robot.arrays.sphere_radius, robot.self_collision_pairs_wp, eta=ETA)
    tape.backward(grads={res.cost: wp.ones(n, dtype=float, device=d)})
    return res.cost.numpy(), q_wp.grad.numpy()


def central_differences(fn, q, eps=1e-6):
    g = np.zeros_like(q)
    for j in range(q.shape[1]):
        dq = np.zeros_like(q)
        dq[:, j] = eps
        g[:, j] = (fn(q + dq) - fn(q - dq)) / (2 * eps)
    return g


@pytest.mark.parametrize("world", [True, False], ids=["world", "self"])
def test_collision_gradient_through_fk(robot, world):
    ref = Reference(robot)
    q = random_configurations(robot, 24, seed=21)
    fn = ref.world_cost if world else ref.self_cost
    cost, grad = tape_gradient(robot, q, world)
    np.testing.assert_allclose(cost, fn(q), rtol=1e-4, atol=1e-5)
    fd = central_differences(fn, q)
    moving = np.abs(fd).max(1) > 1e-3
    assert moving.sum() >= 3, "too few configurations with a cost gradient for the check to mean anything"
    scale = np.abs(fd).max(1, keepdims=True)
    assert (np.abs(grad - fd) <= 1e-2 * np.abs(fd) + 2e-3 * scale).all()
