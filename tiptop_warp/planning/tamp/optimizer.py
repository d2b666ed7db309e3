"""Adam over every particle at once: one step is the costs' forward pass and its tape backward (kernels
only) and a projected Adam update of the configurations and of the placements; on a CUDA device the whole
step is captured once as a CUDA graph and replayed. Satisfaction is read back every `check_every` steps."""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import warp as wp

from tiptop_warp.kernels import optim
from tiptop_warp.kernels import particles as pk
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.costs import COSTS, evaluate

STALL_GAIN = 0.05  # a skeleton whose best particle improves less than this over stall_steps stops
PLACE_RANGE = 2.0  # [m] placements stay within this box around the robot base (yaw within +-4 pi)


@dataclasses.dataclass(frozen=True)
class OptimizeResult:
    """terms: measured values [TERM_COUNT, N] after the last step; satisfied [N]; steps taken; seconds."""

    terms: np.ndarray
    satisfied: np.ndarray
    steps: int
    seconds: float

    @property
    def step_ms(self) -> float:
        return 1e3 * self.seconds / max(self.steps, 1)


def measured(terms: np.ndarray, worst: np.ndarray) -> np.ndarray:
    """What the tolerances apply to [TERM_COUNT, N]: the worst per-configuration pose errors, the other terms."""
    out = terms.copy()
    out[[pk.TERM_POSITION, pk.TERM_ROTATION]] = worst[[pk.TERM_POSITION, pk.TERM_ROTATION]]
    return out


def satisfied(values: np.ndarray, config: TampConfig) -> np.ndarray:
    """Particles whose every measured value (`measured`) is within its tolerance, bool [N]."""
    return (values <= config.tolerance_array()).all(axis=0)


class ParticleOptimizer:
    """Optimizes one batch in place (data.q, data.place)."""

    def __init__(self, model: pk.ParticleModel, data: pk.ParticleData, config: TampConfig, costs=COSTS):
        self.model, self.data, self.config, self.costs = model, data, config, costs
        d, n = model.device, data.count
        lo, hi = model.lower.numpy(), model.upper.numpy()
        rows = data.q.shape[0]
        self.q_bounds = [wp.array(np.tile(b, rows), dtype=float, device=d) for b in (lo, hi)]
        place_lo = np.tile([-PLACE_RANGE, -PLACE_RANGE, -PLACE_RANGE, -4 * np.pi], n * model.moves)
        self.place_bounds = [wp.array(b.astype(np.float32), dtype=float, device=d) for b in (place_lo, -place_lo)]
        self.q_flat, self.place_flat = data.q.flatten(), data.place.flatten()
        self.q_grad, self.place_grad = data.q.grad.flatten(), data.place.grad.flatten()
        self.moments = [wp.zeros(a.shape[0], dtype=float, device=d) for a in (self.q_flat, self.q_flat,
                                                                              self.place_flat, self.place_flat)]
        self.counters = [wp.zeros(1, dtype=int, device=d) for _ in range(2)]
        self.graph = None

    def _step(self) -> None:
        self.data.zero_grads()
        tape = wp.Tape()
        with tape:
            evaluate(self.model, self.data, self.costs)
        tape.backward(self.data.loss)
        mq, vq, mp, vp = self.moments
        cfg = self.config
        optim.adam_step(self.q_flat, self.q_grad, mq, vq, self.counters[0], lr=cfg.lr_q, decay=cfg.lr_decay,
                        lower=self.q_bounds[0], upper=self.q_bounds[1])
        optim.adam_step(self.place_flat, self.place_grad, mp, vp, self.counters[1], lr=cfg.lr_place, decay=cfg.lr_decay,
                        lower=self.place_bounds[0], upper=self.place_bounds[1])

    def step(self) -> None:
        """One optimization step of every particle (a CUDA graph replay on a GPU)."""
        if not wp.get_device(self.model.device).is_cuda:
            self._step()
            return
        if self.graph is None:
            with wp.ScopedCapture(device=self.model.device) as capture:
                self._step()
            self.graph = capture.graph
        wp.capture_launch(self.graph)

    def terms(self) -> np.ndarray:
        """Evaluate the current batch (no tape); its measured values (`measured`) [TERM_COUNT, N]."""
        evaluate(self.model, self.data, self.costs)
        return measured(self.data.terms.numpy(), self.data.worst.numpy())

    def run(self, *, deadline: float = float("inf")) -> OptimizeResult:
        """Steps until `satisfied_fraction` of the particles satisfy every term, the step budget runs out,
        time.perf_counter() passes `deadline`, or nothing is satisfied and the best particle's worst violation
        (`worst_violation`) has not shrunk by STALL_GAIN over the last `stall_steps` steps (a skeleton that
        cannot reach zero cost gives way to the next)."""
        t0, cfg, steps, history = time.perf_counter(), self.config, 0, []
        while steps < cfg.steps:
            for _ in range(min(cfg.check_every, cfg.steps - steps)):
                self.step()
                steps += 1
                if time.perf_counter() > deadline:
                    break
            terms = self.terms()
            ok = satisfied(terms, cfg)
            history.append((steps, worst_violation(terms, cfg).min()))
            if ok.mean() >= cfg.satisfied_fraction or time.perf_counter() > deadline or (
                    not ok.any() and _stalled(history, cfg.stall_steps)):
                break
        return OptimizeResult(terms, ok, steps, time.perf_counter() - t0)


def worst_violation(values: np.ndarray, config: TampConfig) -> np.ndarray:
    """Per particle, the largest measured value relative to its tolerance (<= 1: satisfied), [N]."""
    return (values / np.maximum(config.tolerance_array(), 1e-12)).max(axis=0)


def _stalled(history: list, window: int) -> bool:
    """The best worst-violation now is not STALL_GAIN below its value `window` steps ago."""
    steps, now = history[-1]
    before = [v for s, v in history if s <= steps - window]
    return bool(before) and now > (1.0 - STALL_GAIN) * before[-1]
