"""Data passed between pipeline stages (DESIGN.md section 1). Plain frozen dataclasses of NumPy arrays."""

from __future__ import annotations

import dataclasses

import numpy as np


@dataclasses.dataclass(frozen=True)
class TrajectoryStep:
    """A joint trajectory sampled at a fixed period.

    Attributes:
        label: what the motion is for ("approach can", "transit", ...).
        dt: sample period [s].
        positions: joint positions [rad], shape [T, dof]; sample k is at time k * dt.
        velocities: joint velocities [rad/s], shape [T, dof].
        accelerations: joint accelerations [rad/s^2], shape [T, dof] (the controller's feed-forward); when a
            plan file carries none they are differentiated from the velocities.
    """

    label: str
    dt: float
    positions: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray

    @property
    def duration(self) -> float:
        """Time of the last sample [s]."""
        return (len(self.positions) - 1) * self.dt


@dataclasses.dataclass(frozen=True)
class GripperStep:
    """Open or close the gripper; `action` is "open" or "close"."""

    label: str
    action: str


@dataclasses.dataclass(frozen=True)
class Plan:
    """What the planner hands to execution: a start configuration and a sequence of steps.

    Attributes:
        q_init: configuration the plan starts from [rad], shape [dof].
        steps: TrajectoryStep and GripperStep items, executed in order.
    """

    q_init: np.ndarray
    steps: tuple[TrajectoryStep | GripperStep, ...]

    @property
    def trajectories(self) -> list[TrajectoryStep]:
        return [s for s in self.steps if isinstance(s, TrajectoryStep)]

    @property
    def duration(self) -> float:
        """Total trajectory time [s] (gripper actions take extra time when executed)."""
        return sum(s.duration for s in self.trajectories)


@dataclasses.dataclass(frozen=True)
class GoalAtom:
    """On(obj, support): `obj` resting on `support` at the end."""

    obj: str
    support: str

    def __str__(self) -> str:
        return f"On({self.obj}, {self.support})"


@dataclasses.dataclass
class Outcome:
    """What an episode achieved, checked in the simulated final state.

    Attributes:
        goal: the goal atoms; satisfied: per atom, whether it holds at the end.
        failure_stage / failure_reason: where and why the episode stopped early ("" when it did not).
        timings: wall time per stage [s]; tracking: the tracker's error summary; displacement: how far each
        object moved [m].
        grounded: the goal perception grounded from the instruction, in the true objects' names (an atom naming a
            perceived object that matches no true one keeps the perceived name), to compare with `goal`.
        perception: the perception report (mode, stage times, quality figures) as a dict; {} when none ran.
    """

    goal: tuple[GoalAtom, ...]
    satisfied: tuple[bool, ...] = ()
    failure_stage: str = ""
    failure_reason: str = ""
    timings: dict = dataclasses.field(default_factory=dict)
    tracking: dict = dataclasses.field(default_factory=dict)
    displacement: dict = dataclasses.field(default_factory=dict)
    grounded: tuple[GoalAtom, ...] = ()
    perception: dict = dataclasses.field(default_factory=dict)

    @property
    def success(self) -> bool:
        return not self.failure_stage and len(self.satisfied) == len(self.goal) and all(self.satisfied)
