"""Adam (Kingma & Ba 2015) on flat float buffers, with an optional box projection, as Warp kernels.

The step counter lives on the device (`step`, shape [1]) so that one captured CUDA graph of an
optimization iteration can be replayed many times: the bias corrections and the learning-rate decay read
the counter, and `adam_advance_kernel` increments it after the step. Nothing here touches the host.

Update of element i at step t = step[0] + 1 (g = grad[i]):
    m = beta1 m + (1 - beta1) g ;  v = beta2 v + (1 - beta2) g^2
    x -= lr * decay^(t - 1) * (m / (1 - beta1^t)) / (sqrt(v / (1 - beta2^t)) + eps)
and, for the projected variant, x = clamp(x, lower[i], upper[i]) afterwards (lower = upper pins an element).
"""

from __future__ import annotations

import warp as wp


@wp.func
def adam_update(x: float, g: float, m: float, v: float, t: float, lr: float, beta1: float, beta2: float,
                eps: float, decay: float):
    """One Adam update of a scalar; returns (x, m, v)."""
    m_new = beta1 * m + (1.0 - beta1) * g
    v_new = beta2 * v + (1.0 - beta2) * g * g
    m_hat = m_new / (1.0 - wp.pow(beta1, t))
    v_hat = v_new / (1.0 - wp.pow(beta2, t))
    rate = lr * wp.pow(decay, t - 1.0)
    return x - rate * m_hat / (wp.sqrt(v_hat) + eps), m_new, v_new


@wp.kernel(enable_backward=False)
def adam_step_kernel(
    # In:
    grad: wp.array(dtype=float),     # [n] gradient of the cost
    step: wp.array(dtype=int),       # [1] steps already taken
    lr: float,                       # learning rate
    beta1: float,
    beta2: float,
    eps: float,
    decay: float,                    # learning-rate factor per step (1 = constant)
    # In/Out:
    x: wp.array(dtype=float),        # [n] parameters
    m: wp.array(dtype=float),        # [n] first moment
    v: wp.array(dtype=float),        # [n] second moment
):
    """Unconstrained Adam step; launch dim n."""
    i = wp.tid()
    t = float(step[0] + 1)
    xi, mi, vi = adam_update(x[i], grad[i], m[i], v[i], t, lr, beta1, beta2, eps, decay)
    x[i] = xi
    m[i] = mi
    v[i] = vi


@wp.kernel(enable_backward=False)
def adam_step_box_kernel(
    # In:
    grad: wp.array(dtype=float),     # [n]
    step: wp.array(dtype=int),       # [1]
    lower: wp.array(dtype=float),    # [n] lower bound of each element
    upper: wp.array(dtype=float),    # [n] upper bound (= lower for a pinned element)
    lr: float,
    beta1: float,
    beta2: float,
    eps: float,
    decay: float,
    # In/Out:
    x: wp.array(dtype=float),        # [n]
    m: wp.array(dtype=float),        # [n]
    v: wp.array(dtype=float),        # [n]
):
    """Adam step followed by the projection x = clamp(x, lower, upper); launch dim n."""
    i = wp.tid()
    t = float(step[0] + 1)
    xi, mi, vi = adam_update(x[i], grad[i], m[i], v[i], t, lr, beta1, beta2, eps, decay)
    x[i] = wp.clamp(xi, lower[i], upper[i])
    m[i] = mi
    v[i] = vi


@wp.kernel(enable_backward=False)
def clamp_kernel(
    # In:
    lower: wp.array(dtype=float),    # [n]
    upper: wp.array(dtype=float),    # [n]
    # In/Out:
    x: wp.array(dtype=float),        # [n]
):
    """x = clamp(x, lower, upper) element-wise (re-imposes pinned elements exactly); launch dim n."""
    i = wp.tid()
    x[i] = wp.clamp(x[i], lower[i], upper[i])


@wp.kernel(enable_backward=False)
def adam_advance_kernel(step: wp.array(dtype=int)):
    """step[0] += 1; launch dim 1, after the step kernel of the same iteration."""
    step[0] = step[0] + 1


def adam_step(x: wp.array, grad: wp.array, m: wp.array, v: wp.array, step: wp.array, *, lr: float,
              beta1: float = 0.9, beta2: float = 0.999, eps: float = 1e-8, decay: float = 1.0,
              lower: wp.array | None = None, upper: wp.array | None = None) -> None:
    """Launch one Adam step on flat arrays of equal length and advance the device step counter.

    Args:
        x, grad, m, v: parameters, gradient, first and second moments, shape [n] each (m, v start at 0).
        step: device step counter, shape [1], int (starts at 0).
        lr, beta1, beta2, eps: Adam hyper-parameters; decay: learning-rate factor per step.
        lower, upper: optional bounds [n] for the projected step (both or neither).

    Raises:
        ValueError: On mismatched lengths, or only one of lower / upper.
    """
    n = x.shape[0]
    for name, a in (("grad", grad), ("m", m), ("v", v)):
        if a.shape != (n,):
            raise ValueError(f"adam_step: {name} must have shape ({n},), got {a.shape}")
    if (lower is None) != (upper is None):
        raise ValueError("adam_step: give both lower and upper bounds, or neither")
    hyper = [lr, beta1, beta2, eps, decay]
    if lower is None:
        wp.launch(adam_step_kernel, dim=n, inputs=[grad, step, *hyper], outputs=[x, m, v], device=x.device)
    else:
        if lower.shape != (n,) or upper.shape != (n,):
            raise ValueError(f"adam_step: lower and upper must have shape ({n},)")
        wp.launch(adam_step_box_kernel, dim=n, inputs=[grad, step, lower, upper, *hyper], outputs=[x, m, v],
                  device=x.device)
    wp.launch(adam_advance_kernel, dim=1, inputs=[step], device=x.device)
