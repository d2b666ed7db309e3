"""Sampling update of the trajectory optimizer (kernels/sampling.py): rollout noise against its definition
(a sine series vanishing at the endpoints, rollout 0 noise-free, reproducible per seed and step), the weighted
update against a NumPy twin, and an escape from a local minimum that Adam alone cannot leave."""

import numpy as np
import pytest
import warp as wp
from conftest import DEVICES
from test_trajopt import OBSTACLE, endpoints, make_world  # noqa: F401 (fixture)

from tiptop_warp.kernels import sampling
from tiptop_warp.planning.motion.trajopt import TrajectoryOptimizer, TrajOptConfig

K, R, T, DOF, MODES = 2, 5, 9, 3, 3


def rollouts(device, seed: int, step: int, x=None, lower=None, upper=None):
    rng = np.random.default_rng(0)
    x = rng.uniform(-0.5, 0.5, (K, T, DOF)) if x is None else x
    lower = np.full_like(x, -10.0) if lower is None else lower
    upper = np.full_like(x, 10.0) if upper is None else upper
    lower[:, [0, -1]] = upper[:, [0, -1]] = x[:, [0, -1]]  # pinned endpoints
    arr = lambda a, dt=float: wp.array(np.asarray(a).ravel().astype(np.float32 if dt is float else np.int32),
                                      dtype=dt, device=device)
    xs = wp.zeros(K * R * T * DOF, dtype=float, device=device)
    wp.launch(sampling.noisy_rollouts_kernel, dim=(K * R, T, DOF), device=device,
              inputs=[arr(x), arr(lower), arr(upper), arr([0.2, 0.3, 0.4]), arr([seed], int), arr([step], int), T, R,
                      MODES], outputs=[xs])
    return x, xs.numpy().reshape(K, R, T, DOF).astype(np.float64)


@pytest.mark.parametrize("device", DEVICES)
def test_rollout_noise_is_a_sine_series_pinned_at_the_ends(device):
    x, xs = rollouts(device, seed=3, step=0)
    np.testing.assert_allclose(xs[:, 0], x, atol=1e-6)  # rollout 0 is the seed itself
    noise = xs - x[:, None]
    np.testing.assert_allclose(noise[:, :, [0, -1]], 0.0, atol=1e-6)
    s = np.linspace(0.0, 1.0, T)
    basis = np.stack([np.sin(np.pi * m * s) for m in range(1, MODES + 1)], axis=1)  # [T, M]
    flat = noise[:, 1:].transpose(2, 0, 1, 3).reshape(T, -1)  # every (seed, rollout, joint) as a column
    coef, *_ = np.linalg.lstsq(basis, flat, rcond=None)
    np.testing.assert_allclose(basis @ coef, flat, atol=1e-5)  # exactly in the span of the sine modes
    assert np.abs(coef).max() > 0.05  # and really noisy


@pytest.mark.parametrize("device", DEVICES)
def test_rollout_noise_is_reproducible_per_seed_and_step(device):
    a, b = rollouts(device, 3, 0)[1], rollouts(device, 3, 0)[1]
    np.testing.assert_array_equal(a, b)
    assert np.abs(rollouts(device, 3, 1)[1] - a).max() > 1e-3
    assert np.abs(rollouts(device, 4, 0)[1] - a).max() > 1e-3


@pytest.mark.parametrize("device", DEVICES)
def test_rollouts_respect_bounds(device):
    x = np.zeros((K, T, DOF))
    lower, upper = np.full_like(x, -0.01), np.full_like(x, 0.01)
    _, xs = rollouts(device, 3, 0, x, lower, upper)
    assert xs.min() >= -0.01 - 1e-7 and xs.max() <= 0.01 + 1e-7


@pytest.mark.parametrize("device", DEVICES)
def test_weighted_update_matches_numpy(device):
    rng = np.random.default_rng(1)
    xs = rng.normal(size=(K, R, T, DOF))
    cost = rng.uniform(1.0, 5.0, (K, R))
    h = 10.0
    x = wp.zeros(K * T * DOF, dtype=float, device=device)
    wp.launch(sampling.weighted_update_kernel, dim=(K, T, DOF), device=device,
              inputs=[wp.array(xs.ravel().astype(np.float32), dtype=float, device=device),
                      wp.array(cost.ravel().astype(np.float32), dtype=float, device=device), T, R, h], outputs=[x])
    w = np.exp(-h * (cost - cost.min(1, keepdims=True)) / np.ptp(cost, axis=1, keepdims=True))
    want = (w[:, :, None, None] * xs).sum(1) / w.sum(1)[:, None, None]
    np.testing.assert_allclose(x.numpy().reshape(K, T, DOF), want, rtol=1e-5, atol=1e-5)


def test_sampling_escapes_where_adam_cannot_start(robot_cpu, endpoints):
    """Straight-line seeds through the post and no Adam iterations: without sampling no seed is certified; a
    few sampling updates alone move the line around the post (the robot's own clearance query agrees)."""
    world = make_world("cpu", OBSTACLE)
    base = dict(seeds=2, via_home=False, seed_noise=0.0, iterations=0, straight_line_first=False, retries=0)
    stuck = TrajectoryOptimizer(robot_cpu, TrajOptConfig(sampling="off", **base), world=world).optimize(*endpoints)
    assert not stuck.success
    opt = TrajectoryOptimizer(robot_cpu, TrajOptConfig(sampling="always", sampling_iterations=12, **base), world=world)
    res = opt.optimize(*endpoints, seed=0)
    assert res.success and res.min_clearance > 0
    s = np.linspace(0, 1, 30, endpoint=False)[None, :, None]
    dense = (res.path[:-1, None] + s * np.diff(res.path, axis=0)[:, None]).reshape(-1, robot_cpu.dof)
    assert robot_cpu.world_collision(dense, world)[1].min() > 0
    again = opt.optimize(*endpoints, seed=0)  # same seed, same noise, same path
    np.testing.assert_array_equal(again.path, res.path)
    assert opt._sampler().qc.shape[0] == 0 and opt._sampler().centres_c.shape[0] == 0  # rollouts: no dense check
