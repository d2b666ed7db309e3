"""TiPToP plan JSON v1.0.0 (DESIGN.md section 5), read and written with validation.

    {"version": "1.0.0", "q_init": [7],
     "steps": [{"type": "trajectory", "label": str, "positions": [[7]...], "velocities": [[7]...], "dt": float},
               {"type": "gripper", "label": str, "action": "open" | "close"}, ...]}

A trajectory may also carry "accelerations" ([[7]...]), our extension that TiPToP readers ignore; without
it accelerations are differentiated from the velocities. Everything is checked before anything moves.
"""

from __future__ import annotations

import json

import numpy as np

from tiptop_warp.errors import PlanFormatError
from tiptop_warp.types import GripperStep, Plan, TrajectoryStep

VERSION = "1.0.0"
CONTINUITY_TOL = 1e-2  # [rad] largest jump allowed between consecutive trajectories (and from q_init)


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
    """Read and validate a plan file; raises PlanFormatError naming the problem."""
    try:
        with open(path) as f:
            data = json.load(f)
    except json.JSONDecodeError as e:
        raise PlanFormatError(f"{path} is not valid JSON: {e}") from None
    except FileNotFoundError:
        raise PlanFormatError(f"plan file not found: {path}") from None
    return plan_from_dict(data, dof)


def plan_from_dict(data, dof: int = 7) -> Plan:
    if not isinstance(data, dict):
        raise PlanFormatError("a plan must be a JSON object")
    if data.get("version") != VERSION:
        raise PlanFormatError(f"unsupported plan version {data.get('version')!r}; expected {VERSION!r}")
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
    label = str(raw.get("label", ""))
    if raw["type"] == "gripper":
        if raw.get("action") not in ("open", "close"):
            raise PlanFormatError(f"{where} ({label!r}): gripper action must be 'open' or 'close', "
                                  f"got {raw.get('action')!r}")
        return GripperStep(label, raw["action"])
    dt = raw.get("dt")
    if not isinstance(dt, (int, float)) or not np.isfinite(dt) or dt <= 0:
        raise PlanFormatError(f"{where} ({label!r}): dt must be a positive number of seconds, got {dt!r}")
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


def _matrix(value, name: str, dof: int, ndim: int = 2) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise PlanFormatError(f"{name} must be numbers") from None
    shape_ok = a.ndim == ndim and a.shape[-1] == dof and (ndim == 1 or a.shape[0] >= 1)
    if not shape_ok:
        want = f"[{dof}]" if ndim == 1 else f"[T >= 1][{dof}]"
        raise PlanFormatError(f"{name} must have shape {want} ({dof} joints), got {list(a.shape)}")
    if not np.isfinite(a).all():
        raise PlanFormatError(f"{name} contains NaN or infinite values")
    return a
