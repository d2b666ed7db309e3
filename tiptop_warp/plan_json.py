"""TiPToP plan JSON v1.0.0 (DESIGN.md section 5), read and written with validation.

    {"version": "1.0.0", "q_init": [7],
     "steps": [{"type": "trajectory", "label": str, "positions": [[7]...], "velocities": [[7]...], "dt": float},
               {"type": "gripper", "label": str, "action": "open" | "close"}, ...]}

A trajectory may also carry "accelerations" ([[7]...]), our extension that TiPToP readers ignore; without
it accelerations are differentiated from the velocities. Everything is checked before anything moves: the
file's form by `load_plan` / `plan_from_dict`, and the plan against the robot (its position, velocity and
acceleration limits, its own dt, and a bound on its length) by `check_plan_limits`.
"""

from __future__ import annotations

import json
import os

import numpy as np

from tiptop_warp.errors import PlanFormatError, short
from tiptop_warp.types import GripperStep, Plan, TrajectoryStep

VERSION = "1.0.0"
CONTINUITY_TOL = 1e-2  # [rad] largest jump allowed between consecutive trajectories (and from q_init)
MAX_PLAN_DURATION = 600.0  # [s] a table-top plan longer than ten minutes is a malformed file, not a plan
MAX_SAMPLES = 1_000_000  # samples over all trajectory steps (a 600 s plan at 1 ms)
MAX_FILE_BYTES = 256 * 2**20  # plan files larger than this are refused before they are parsed
LIMIT_TOL = 1e-3  # relative slack on the velocity and acceleration limits (Ruckig samples touch them)
POSITION_TOL = 1e-6  # [rad] slack on the joint position limits


def plan_to_dict(plan: Plan) -> dict:
    steps = []
    for s in plan.steps:
        if isinstance(s, GripperStep):
            steps.append({"type": "gripper", "label": s.label, "action": s.action})
        else:
            steps.append({"type": "trajectory", "label": s.label, "dt": float(s.dt),
                          "positions": s.positions.tolist(), "velocities": s.velocities.tolist(),
                          "accelerations": s.accelerations.tolist()})
    return {"version": VERSION, "q_init": np.asarray(plan.q_init).tolist(), "steps": steps}


def save_plan(plan: Plan, path: str) -> None:
    with open(path, "w") as f:
        json.dump(plan_to_dict(plan), f)


def load_plan(path: str, dof: int = 7) -> Plan:
    """Read and validate a plan file's form; raises PlanFormatError naming the problem."""
    try:
        if os.path.getsize(path) > MAX_FILE_BYTES:
            raise PlanFormatError(f"{path} is larger than {MAX_FILE_BYTES >> 20} MiB: not a plan file")
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except json.JSONDecodeError as e:
        raise PlanFormatError(f"{path} is not valid JSON: {e}") from None
    except UnicodeDecodeError:
        raise PlanFormatError(f"{path} is not a text file (not UTF-8)") from None
    except RecursionError:
        raise PlanFormatError(f"{path} is nested too deeply to be a plan") from None
    except FileNotFoundError:
        raise PlanFormatError(f"plan file not found: {path}") from None
    except OSError as e:  # a directory, no permission, ...
        raise PlanFormatError(f"cannot read plan file {path} ({e.strerror or e})") from None
    return plan_from_dict(data, dof)


def check_plan_limits(plan: Plan, limits, *, max_duration: float = MAX_PLAN_DURATION) -> None:
    """Check a plan against a robot before anything moves; raises PlanFormatError naming the first problem.

    Checks, per trajectory step: every position inside [limits.lower, limits.upper] (POSITION_TOL slack),
    every velocity and acceleration within limits.velocity / limits.acceleration (LIMIT_TOL relative slack),
    the positions consistent with the velocities and dt (each sample-to-sample move within what the limits
    allow in dt), and the plan no longer than `max_duration` [s] with at most MAX_SAMPLES samples.

    Args:
        limits: the robot's JointLimits (lower / upper [rad], velocity [rad/s], acceleration [rad/s^2]).
    """
    if not plan.duration <= max_duration:
        raise PlanFormatError(f"the plan lasts {plan.duration:.4g} s, more than the {max_duration:g} s allowed")
    samples = sum(len(s.positions) for s in plan.trajectories)
    if samples > MAX_SAMPLES:
        raise PlanFormatError(f"the plan has {samples} samples, more than the {MAX_SAMPLES} allowed")
    _check_in_range(np.asarray(plan.q_init)[None], limits.lower - POSITION_TOL, limits.upper + POSITION_TOL,
                    "q_init", "position", "rad")
    for k, step in enumerate(plan.steps):
        if isinstance(step, TrajectoryStep):
            _check_step_limits(step, f"step {k} ({step.label!r})", limits)


def _check_step_limits(step: TrajectoryStep, where: str, limits) -> None:
    vmax, amax = limits.velocity * (1 + LIMIT_TOL), limits.acceleration * (1 + LIMIT_TOL)
    _check_in_range(step.positions, limits.lower - POSITION_TOL, limits.upper + POSITION_TOL, where, "position",
                    "rad")
    _check_in_range(step.velocities, -vmax, vmax, where, "velocity", "rad/s")
    _check_in_range(step.accelerations, -amax, amax, where, "acceleration", "rad/s^2")
    if len(step.positions) > 1:  # the moves between samples must be what the velocities (and limits) allow
        move = np.abs(np.diff(step.positions, axis=0))
        allowed = vmax * step.dt + POSITION_TOL
        bad = np.argwhere(move > allowed)
        if len(bad):
            i, j = bad[0]
            raise PlanFormatError(f"{where}: joint {j + 1} moves {move[i, j]:.4g} rad between samples {i} and "
                                  f"{i + 1}, more than its velocity limit allows in dt = {step.dt:g} s")


def _check_in_range(values: np.ndarray, lower: np.ndarray, upper: np.ndarray, where: str, what: str,
                    unit: str) -> None:
    bad = np.argwhere((values < lower) | (values > upper))
    if len(bad):
        i, j = bad[0]
        bound = upper[j] if values[i, j] > upper[j] else lower[j]
        raise PlanFormatError(f"{where}: joint {j + 1} {what} {values[i, j]:.4g} {unit} at sample {i} is beyond "
                              f"the robot's limit {bound:.4g} {unit}")


def plan_from_dict(data, dof: int = 7) -> Plan:
    if not isinstance(data, dict):
        raise PlanFormatError("a plan must be a JSON object")
    if data.get("version") != VERSION:
        raise PlanFormatError(f"unsupported plan version {short(data.get('version'))}; expected {VERSION!r}")
    q_init = _matrix(data.get("q_init"), "q_init", dof, ndim=1)
    if not isinstance(data.get("steps"), list):
        raise PlanFormatError("plan has no 'steps' list")
    steps, q_prev = [], q_init
    for k, raw in enumerate(data["steps"]):
        step = _step(raw, k, dof)
        if isinstance(step, TrajectoryStep):
            jump = np.abs(step.positions[0] - q_prev).max()
            if jump > CONTINUITY_TOL:
                raise PlanFormatError(f"step {k} ({step.label!r}) starts {jump:.3f} rad away from where the plan "
                                      "is at that point")
            q_prev = step.positions[-1]
        steps.append(step)
    return Plan(q_init, tuple(steps))


def _step(raw, k: int, dof: int):
    where = f"step {k}"
    if not isinstance(raw, dict) or raw.get("type") not in ("trajectory", "gripper"):
        raise PlanFormatError(f"{where}: 'type' must be 'trajectory' or 'gripper'")
    label = str(raw.get("label", ""))[:80]
    if raw["type"] == "gripper":
        if raw.get("action") not in ("open", "close"):
            raise PlanFormatError(f"{where} ({label!r}): gripper action must be 'open' or 'close', "
                                  f"got {raw.get('action')!r}")
        return GripperStep(label, raw["action"])
    dt = raw.get("dt")
    if not _positive_seconds(dt):
        raise PlanFormatError(f"{where} ({label!r}): dt must be a positive number of seconds, got {short(dt)}")
    pos = _matrix(raw.get("positions"), f"{where} positions", dof)
    vel = _matrix(raw.get("velocities"), f"{where} velocities", dof)
    if pos.shape != vel.shape:
        raise PlanFormatError(f"{where} ({label!r}): {len(pos)} positions but {len(vel)} velocities")
    if "accelerations" in raw:
        acc = _matrix(raw["accelerations"], f"{where} accelerations", dof)
        if acc.shape != pos.shape:
            raise PlanFormatError(f"{where} ({label!r}): accelerations do not match positions in length")
    else:
        acc = np.gradient(vel, dt, axis=0) if len(vel) > 1 else np.zeros_like(vel)
    return TrajectoryStep(label, float(dt), pos, vel, acc)


def _positive_seconds(dt) -> bool:
    if isinstance(dt, bool) or not isinstance(dt, (int, float)):
        return False
    try:
        return bool(np.isfinite(float(dt)) and dt > 0)
    except OverflowError:
        return False


def _holds_bool(rows: list) -> bool:
    return any(isinstance(v, bool) or (isinstance(v, list) and any(isinstance(x, bool) for x in v)) for v in rows)


def _matrix(value, name: str, dof: int, ndim: int = 2) -> np.ndarray:
    if isinstance(value, bool) or (isinstance(value, list) and _holds_bool(value)):
        raise PlanFormatError(f"{name} must be numbers, not true / false")
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise PlanFormatError(f"{name} must be numbers") from None
    shape_ok = a.ndim == ndim and a.shape[-1] == dof and (ndim == 1 or a.shape[0] >= 1)
    if not shape_ok:
        want = f"[{dof}]" if ndim == 1 else f"[T >= 1][{dof}]"
        raise PlanFormatError(f"{name} must have shape {want} ({dof} joints), got {list(a.shape)}")
    if not np.isfinite(a).all():
        raise PlanFormatError(f"{name} contains NaN or infinite values")
    return a
