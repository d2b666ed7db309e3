"""Straight TCP segments for grasps and placements: `approach_retreat` (IK along the line in one batch, or with
q_init chaining where that fails; fewest joint-space waypoints that keep the TCP on the line, collision-checked,
Ruckig-timed)."""

from __future__ import annotations

import time

import numpy as np

from tiptop_warp.errors import InputError, MotionPlanningError, NoPathError, StartInCollisionError
from tiptop_warp.planning.motion import reference
from tiptop_warp.planning.motion.api import MotionResult, tcp_length
from tiptop_warp.planning.motion.checker import CollisionChecker
from tiptop_warp.planning.motion.endpoints import endpoint_configuration
from tiptop_warp.planning.motion.host_kinematics import tcp_positions
from tiptop_warp.planning.motion.options import check_number
from tiptop_warp.planning.motion.problem import path_length
from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.planning.world import PlanningWorld

MAX_LINE_POINTS = 10_000  # IK points along one line (0.08 m at the default 5 mm step is 16)


def approach_retreat(robot, world: PlanningWorld, q, distance: float = 0.08, direction="tcp_z", *,
                     towards_q: bool = False, step: float = 0.005, tolerance: float = 0.002,
                     speed_scale: float = 1.0, dt: float = 0.002, margin: float = 0.0,
                     checker: CollisionChecker | None = None, label: str = "approach") -> MotionResult:
    """A straight-line TCP segment of `distance` [m] from the TCP pose at q, orientation kept.

    IK runs at every `step` [m] along the line (one batched solve from q; per point, seeded with the previous
    answer, where that is not continuous), and the joint path is then reduced to the fewest waypoints whose
    joint-space segments keep the TCP within `tolerance` [m] of the line; every segment is collision-checked at
    the checker's resolution.

    Args:
        q: configuration [rad] at the line's start (or its end when `towards_q`).
        distance: signed length [m] along `direction`.
        direction: "tcp_z" (the gripper axis, towards the fingertips), "-tcp_z", "world_z", "-world_z", or a
            world-frame 3-vector.
        towards_q: return the motion that ends at q (an approach), i.e. the retreat reversed.

    Raises:
        NoPathError: IK fails or jumps branches along the line, or the line is in collision (the message says
            where and with what). StartInCollisionError: q itself is in collision. InputError: a non-finite
            distance, step, tolerance or margin, a negative margin, or more than MAX_LINE_POINTS IK points.
    """
    t0 = time.perf_counter()
    check_number("distance", distance, unit="m")
    check_number("step", step, positive=True, unit="m")
    if abs(distance) / step > MAX_LINE_POINTS:
        raise InputError(f"{label}: {abs(distance):g} m in steps of {step:g} m is over {MAX_LINE_POINTS} IK points")
    check_number("tolerance", tolerance, positive=True, unit="m")
    check_number("margin", margin, least=0.0, unit="m")
    q = endpoint_configuration(robot, q, "start")
    if checker is None:
        checker = CollisionChecker(robot, world, margin=margin)
    if not checker.valid(q)[0]:
        why = reference.explain(robot, world, q, checker.margin, rigid_with_tcp=checker.rigid_with_tcp)
        raise StartInCollisionError(f"{label}: q is in collision ({why})")
    T0 = robot.tcp_pose(q)[0]
    axis = _direction(direction, T0)
    n = max(1, int(np.ceil(abs(distance) / step)))
    offsets = np.linspace(0.0, distance, n + 1)
    targets = np.repeat(T0[None], n + 1, axis=0)
    targets[:, :3, 3] += offsets[:, None] * axis
    qs = _line_ik(robot, q, targets, offsets, step, label)
    path = _fewest_waypoints(robot, qs, T0[:3, 3], axis, tolerance, checker)
    ok = checker.edges_valid(path[:-1], path[1:])
    if not ok.all():
        bad = int(np.flatnonzero(~ok)[0])
        dense = checker.interpolate(path[bad], path[bad + 1])[0]
        worst = dense[np.argmin(checker.clearance(dense))]
        why = reference.explain(robot, world, worst, checker.margin, rigid_with_tcp=checker.rigid_with_tcp)
        raise NoPathError(f"{label}: the straight line is in collision near waypoint {bad + 1} of {len(path)} ({why})")
    planning_time = time.perf_counter() - t0
    t1 = time.perf_counter()
    traj = time_parameterize(path, robot.joint_limits, speed_scale=speed_scale, dt=dt, label=label)
    check = checker.check_paths([path, traj.positions], exact=True)  # clearance of both, samples' validity
    if not check.valid[1]:
        raise MotionPlanningError(f"{label}: the timed trajectory failed validation")
    result = MotionResult(path, traj, "cartesian", planning_time, time.perf_counter() - t1,
                          path_length(traj.positions), tcp_length(robot, traj.positions), float(check.clearance.min()),
                          stats={"ik_points": n + 1, "waypoints": len(path)})
    return result.reversed() if towards_q else result


def _line_ik(robot, q: np.ndarray, targets: np.ndarray, offsets: np.ndarray, step: float, label: str) -> np.ndarray:
    """IK configurations [n + 1, dof] for the line's TCP targets [n + 1, 4, 4], the first being q.

    First all targets in one batched solve, each from q (the line is short, so Levenberg-Marquardt from q
    stays on q's branch); if any fails or neighbours jump, the targets are solved one by one, each seeded with
    the previous answer (q_init chaining), which raises NoPathError where the line has no continuous solution.
    """
    n = len(targets) - 1
    jump_limit = max(0.1, 20 * step)  # [rad] between neighbouring IK points
    batch = robot.ik(targets[1:], q_init=np.repeat(q[None], n, axis=0), num_seeds=1, seed=0)
    qs = np.concatenate([q[None], np.asarray(batch.q, np.float64)])
    if batch.success.all() and np.abs(np.diff(qs, axis=0)).max() <= jump_limit:
        return qs
    chain = [q]
    for k in range(1, n + 1):
        res = robot.ik(targets[k], q_init=chain[-1], num_seeds=1, seed=k)
        if not res.success[0]:
            res = robot.ik(targets[k], q_init=chain[-1], num_seeds=16, seed=k)
        if not res.success[0]:
            raise NoPathError(f"{label}: no IK solution {abs(offsets[k]) * 1000:.0f} mm along the line "
                              f"(error {res.pos_err[0] * 1000:.1f} mm)")
        jump = np.abs(res.q[0] - chain[-1]).max()
        if jump > jump_limit:
            raise NoPathError(f"{label}: IK jumps {jump:.2f} rad between {abs(offsets[k - 1]) * 1000:.0f} and "
                              f"{abs(offsets[k]) * 1000:.0f} mm along the line (a branch switch or singularity)")
        chain.append(res.q[0])
    return np.asarray(chain)


def _direction(direction, T0: np.ndarray) -> np.ndarray:
    named = {"tcp_z": T0[:3, 2], "-tcp_z": -T0[:3, 2], "world_z": np.array([0.0, 0.0, 1.0]),
             "-world_z": np.array([0.0, 0.0, -1.0])}
    if isinstance(direction, str):
        if direction not in named:
            raise InputError(f"direction must be one of {sorted(named)} or a 3-vector, got {direction!r}")
        return named[direction]
    v = np.asarray(direction, dtype=np.float64)
    if v.shape != (3,) or not np.isfinite(v).all() or np.linalg.norm(v) < 1e-9:
        raise InputError(f"direction vector must be 3 finite numbers, not all zero, got {direction!r}")
    return v / np.linalg.norm(v)


def _fewest_waypoints(robot, qs: np.ndarray, origin: np.ndarray, axis: np.ndarray, tol: float,
                      checker: CollisionChecker) -> np.ndarray:
    """Greedy: from each kept waypoint, jump to the farthest IK point whose joint-space segment keeps the TCP
    within `tol` [m] of the line (checked on the segment's validation samples, by host forward kinematics)."""
    keep, i = [0], 0
    while i < len(qs) - 1:
        j = len(qs) - 1
        while j > i + 1:
            dense = checker.interpolate(qs[i], qs[j])[0]
            p = tcp_positions(robot, dense) - origin
            off_line = np.linalg.norm(p - (p @ axis)[:, None] * axis, axis=1).max()
            if off_line <= tol:
                break
            j = i + 1 + (j - i - 1) // 2
        keep.append(j)
        i = j
    return qs[keep]
