"""Sampling-based trajectory update (STOMP / MPPI family): smooth noisy rollouts around each seed and a
cost-weighted average of them, as Warp kernels. No gradient is needed, so it can leave a local minimum that
the gradient cannot (a seed pinned against the far side of an obstacle).

Layout as in rollout.py: x [K * T * dof]; the R rollouts of seed k are seeds k * R .. k * R + R - 1 of a
batch xs [K * R * T * dof]. Rollout 0 of every seed is the seed itself (so the update never loses it).
Noise of rollout r, joint j at normalized time s = t / (T - 1) is a short sine series that vanishes at both
ends: sigma_j * sum_{m=1..M} z_m sin(pi m s) / m with z_m ~ N(0, 1) (smooth, low-frequency first). The update
(STOMP's normalized exponential weighting, Kalakrishnan et al. 2011) is
    w_r = exp(-h (C_r - min C) / (max C - min C)),  x_k <- sum_r w_r xs_{k,r} / sum_r w_r.
Random numbers come from Warp's counter-based generator keyed by (seed, step, rollout, mode, joint), with
`step` on the device so that a captured CUDA graph draws new noise at every replay.
"""

from __future__ import annotations

import warp as wp

from .optim import adam_advance_kernel

PI = wp.constant(3.141592653589793)


@wp.kernel(enable_backward=False)
def noisy_rollouts_kernel(
    # In:
    x: wp.array(dtype=float),             # [K * T * dof] seeds [rad]
    x_lower: wp.array(dtype=float),       # [K * T * dof] per-element bounds (lower = upper pins an endpoint)
    x_upper: wp.array(dtype=float),       # [K * T * dof]
    sigma: wp.array(dtype=float),         # [dof] noise scale per joint [rad]
    seed: wp.array(dtype=int),            # [1] random seed of the query
    step: wp.array(dtype=int),            # [1] sampling steps already taken
    T: int,
    R: int,                               # rollouts per seed
    modes: int,                           # sine modes of the noise (M)
    # Out:
    xs: wp.array(dtype=float),            # [K * R * T * dof] rollouts
):
    """xs = clamp(x + noise) per rollout, rollout 0 noise-free; dim (K * R, T, dof)."""
    kr, t, j = wp.tid()
    dof = sigma.shape[0]
    k = kr // R
    r = kr - k * R
    i = (k * T + t) * dof + j
    value = x[i]
    if r > 0:
        s = float(t) / float(T - 1)
        noise = float(0.0)
        KR = xs.shape[0] // (T * dof)
        for m in range(1, modes + 1):
            state = wp.rand_init(seed[0], ((step[0] * KR + kr) * (modes + 1) + m) * dof + j)
            noise += wp.randn(state) * wp.sin(PI * float(m) * s) / float(m)
        value = wp.clamp(value + sigma[j] * noise, x_lower[i], x_upper[i])
    xs[(kr * T + t) * dof + j] = value


@wp.kernel(enable_backward=False)
def weighted_update_kernel(
    # In:
    xs: wp.array(dtype=float),            # [K * R * T * dof] rollouts
    rollout_cost: wp.array(dtype=float),  # [K * R] cost of each rollout
    T: int,
    R: int,
    sharpness: float,                     # h: weight of the best rollout over the worst is exp(h)
    # Out:
    x: wp.array(dtype=float),             # [K * T * dof] seeds, replaced by the weighted mean
):
    """x_k = sum_r w_r xs_{k,r} / sum_r w_r with w_r = exp(-h (C_r - min C) / (max C - min C)); dim (K, T, dof)."""
    k, t, j = wp.tid()
    dof = x.shape[0] // ((rollout_cost.shape[0] // R) * T)
    lo = float(1.0e30)
    hi = float(-1.0e30)
    for r in range(R):
        c = rollout_cost[k * R + r]
        lo = wp.min(lo, c)
        hi = wp.max(hi, c)
    span = wp.max(hi - lo, 1.0e-12)
    num = float(0.0)
    den = float(0.0)
    for r in range(R):
        w = wp.exp(-sharpness * (rollout_cost[k * R + r] - lo) / span)
        num += w * xs[((k * R + r) * T + t) * dof + j]
        den += w
    x[(k * T + t) * dof + j] = num / den


# ---------------------------------------------------------------------------- launches
def noisy_rollouts(x, x_lower, x_upper, sigma, seed, step, *, waypoints: int, rollouts: int, modes: int, xs) -> None:
    """Launch noisy_rollouts_kernel: K * R rollouts of the K seeds of x into xs."""
    K = x.shape[0] // (waypoints * sigma.shape[0])
    wp.launch(noisy_rollouts_kernel, dim=(K * rollouts, waypoints, sigma.shape[0]), device=x.device,
              inputs=[x, x_lower, x_upper, sigma, seed, step, waypoints, rollouts, modes], outputs=[xs])


def weighted_update(xs, rollout_cost, *, waypoints: int, rollouts: int, sharpness: float, x, dof: int) -> None:
    """Launch weighted_update_kernel: each of the K seeds of x becomes its rollouts' weighted mean."""
    K = rollout_cost.shape[0] // rollouts
    wp.launch(weighted_update_kernel, dim=(K, waypoints, dof), device=x.device,
              inputs=[xs, rollout_cost, waypoints, rollouts, sharpness], outputs=[x])


def advance_step(step) -> None:
    """Add one to the step counter [1] on the device (optim.adam_advance_kernel; graph-capturable)."""
    wp.launch(adam_advance_kernel, dim=1, inputs=[step], device=step.device)
