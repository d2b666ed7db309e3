"""Typed exceptions. Each says what was wrong in words a user can act on."""


def short(value) -> str:
    """`value` as an error message shows it: numbers with 6 significant digits, anything else cut to 40
    characters (a message names the problem; it does not print a 300-digit input back)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        try:
            return f"{float(value):.6g}"
        except OverflowError:  # an int beyond float range
            pass
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


class TiptopError(Exception):
    """Base class of every error this package raises on purpose."""


class RobotModelError(TiptopError):
    """A robot description (URDF, planning config, sphere file) is missing or malformed."""


class UnknownRobotError(TiptopError, KeyError):
    """`load_robot` was given a name that no folder under robots/ provides."""

    def __str__(self):  # KeyError would repr() the message
        return str(self.args[0])


class InputError(TiptopError, ValueError):
    """An array argument has the wrong shape or dtype, or holds NaN / infinite values."""


class JointLimitError(InputError):
    """A joint configuration lies outside the robot's position limits."""


class TimingError(TiptopError):
    """A path could not be time-parameterized under the robot's limits."""


class PlanFormatError(TiptopError, ValueError):
    """A plan file is malformed: wrong version, wrong joint count, NaN, bad dt or an unknown step type."""


class SceneError(TiptopError, ValueError):
    """A scene description is invalid: the message names the object and what is wrong with it."""


class SimulationError(TiptopError, RuntimeError):
    """The simulation diverged (non-finite state) or was asked for something it cannot do."""


class MotionPlanningError(TiptopError):
    """No collision-free motion could be planned or returned; the subclass says why."""


class StartInCollisionError(MotionPlanningError):
    """The start configuration is in collision by more than the repair threshold (the message says by how much
    and with what)."""


class GoalInCollisionError(MotionPlanningError):
    """The goal configuration is in collision by more than the repair threshold."""


class PlanningTimeoutError(MotionPlanningError):
    """The time budget ran out before a path was found."""


class NoPathError(MotionPlanningError):
    """The planner finished its search (or a straight Cartesian segment was blocked) without a valid path."""


class PlannerUnavailableError(MotionPlanningError):
    """The requested planner is unknown, or its module could not be imported."""


class MoveItFormatError(TiptopError, ValueError):
    """A MoveIt planning-scene or motion-plan-request YAML is malformed: the message names the field."""
