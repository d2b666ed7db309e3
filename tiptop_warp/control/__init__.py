"""Execution: a joint-impedance controller and a tracker that runs a Plan on anything that looks like a
robot (the Newton simulation, or a real arm behind the same small interface)."""

from tiptop_warp.control.impedance import ImpedanceController, TorqueCommand
from tiptop_warp.control.interpolate import TrajectoryInterpolator
from tiptop_warp.control.tracker import ExecutionReport, RobotInterface, TrackingError, execute_plan

__all__ = ["ExecutionReport", "ImpedanceController", "RobotInterface", "TorqueCommand", "TrackingError",
           "TrajectoryInterpolator", "execute_plan"]
