"""SimWorld: a SceneSpec and a torque-controlled Franka simulated by Newton's SolverMuJoCo.

The solver is MuJoCo's C implementation on the CPU (device="cpu"), elliptic friction cones and impratio 10,
the settings that hold a grasped box. Arm joints take torques [N m] through `step(tau)`; the fingers are stiff
position drives whose target moves towards the `set_gripper` width at the gripper's speed limit. Closing is a
force grasp, as the Franka Hand's grasp command: the fingers close at the speed limit until something stops
them, then press with the grip force (GRIP_FORCE, 40 N for both fingers) whatever the width.
"""

from __future__ import annotations

import mujoco
import newton
import numpy as np
import warp as wp

from tiptop_warp.errors import InputError, SceneError, SimulationError
from tiptop_warp.robot.config import RobotConfig
from tiptop_warp.scene.builder import SceneSpec
from tiptop_warp.sim.assembly import ObjectHandles, add_object, add_table
from tiptop_warp.sim.dynamics import ArmDynamics
from tiptop_warp.sim.franka import FINGER_KE, add_franka
from tiptop_warp.sim.readout import WorldReadout

# Contact stiffness / damping of every shape: MuJoCo solref (timeconst 2/kd = 5 ms, damping ratio 1), stiffer than
# Newton's default (20 ms) so a grasped 4 cm box reads 0.3 mm narrower, not 2.5 mm. MuJoCo raises timeconst
# to 2 dt for larger steps.
CONTACT_KE = 4.0e4  # [N/m] (Newton's ke / kd pair, converted to solref by SolverMuJoCo)
CONTACT_KD = 400.0  # [N s/m]
SETTLE_SPEED = 2e-3  # [m/s] objects count as settled below this speed
# Grip force per finger [N] of a force grasp: 40 N for both fingers, within the Franka Hand's 70 N. With 35 N a
# finger, MuJoCo's soft pad contacts dug into a held soup can and it slipped out mid-carry (soup_can_to_tray 0).
GRIP_FORCE = 20.0
SQUEEZE = 2.0 * GRIP_FORCE / FINGER_KE  # [m] drive target inside the measured opening while pressing
BLOCKED = 5e-3  # [m] target this far inside the measured opening (free fingers lag 2.5 mm) ...
STOPPED = 5e-3  # [m/s] ... and the opening changing slower than this: both fingers are stopped by what they hold
FORCE_RATE = 500.0  # [N/s] per finger: how fast the grip force builds once the fingers are stopped


class SimWorld(WorldReadout):
    """A simulated scene with the robot at the world origin.

    Args:
        scene: the checked scene; robot_config: the robot's planning config (URDF, limits, gripper, gains).
        dt: physics step [s]; device: Warp device of the Newton model ("cpu": MuJoCo C; "cuda": MuJoCo Warp).

    Attributes:
        model, solver: the Newton model and SolverMuJoCo; time: simulated time [s]; steps: steps taken.
        objects: object name -> ObjectHandles (body index, shape indices); table_shape: the table's shape.
        shape_owner: shape index -> "table", an object name or a robot link name (for instance ids).
        shape_texture: shape index -> texture name, for shapes that have one.
        last_clipped: whether the last `step` clipped a torque to the limits.
    """

    def __init__(self, scene: SceneSpec, robot_config: RobotConfig, *, dt: float = 0.002, device: str = "cpu"):
        if not (np.isfinite(dt) and dt > 0):
            raise InputError(f"dt must be a positive time step [s], got {dt}")
        self.scene, self.config, self.dt, self.device = scene, robot_config, float(dt), _check_device(device)
        q0 = robot_config.q_home if scene.robot_q0 is None else scene.robot_q0
        lim = robot_config.limits
        if q0.shape != lim.lower.shape or np.any(q0 < lim.lower) or np.any(q0 > lim.upper):
            raise SceneError(f"robot_q0 {np.round(q0, 4).tolist()} is not a configuration inside the joint limits")
        if scene.gripper_opening0 > robot_config.gripper_max_opening:
            raise SceneError(f"gripper_opening0 {scene.gripper_opening0} m exceeds the gripper's "
                             f"{robot_config.gripper_max_opening} m")
        builder = newton.ModelBuilder()
        newton.solvers.SolverMuJoCo.register_custom_attributes(builder)
        builder.default_shape_cfg.ke, builder.default_shape_cfg.kd = CONTACT_KE, CONTACT_KD
        self.robot = add_franka(builder, robot_config, q0, scene.gripper_opening0)
        clash = set(scene.names) & set(self.robot.link_bodies)
        if clash:
            raise SceneError(f"object names {sorted(clash)} clash with robot link names")
        self.table_shape = add_table(builder, scene.table)
        self.objects: dict[str, ObjectHandles] = {o.name: add_object(builder, o) for o in scene.objects}
        self.model = builder.finalize(device=self.device)
        self._on_cpu = self.device == "cpu"
        # multiccd: up to 4 contacts per geom pair, or cylinders rock on one contact point and never settle
        self.solver = newton.solvers.SolverMuJoCo(self.model, use_mujoco_cpu=self._on_cpu, cone="elliptic",
                                                  impratio=10.0, enable_multiccd=True)
        self._state, self._next = self.model.state(), self.model.state()
        self.control = self.model.control()
        newton.eval_fk(self.model, self.model.joint_q, self.model.joint_qd, self._state)
        self._build_maps()
        robot_coords = np.concatenate([self.robot.arm_coords, self.robot.finger_coords])
        robot_dofs = np.concatenate([self.robot.arm_dofs, self.robot.finger_dofs])
        self.dynamics = ArmDynamics(self.solver.mj_model, self.solver.mjc_dof_to_newton_dof.numpy()[0],
                                    robot_coords, robot_dofs, np.arange(len(self.robot.arm_dofs)))
        # On the CPU, numpy() of a Warp array is a view: write controls in place instead of copying each step.
        self._joint_f = self.control.joint_f.numpy() if self._on_cpu else np.zeros_like(self.control.joint_f.numpy())
        self._target_q = self.control.joint_target_q.numpy() if self._on_cpu else \
            self.control.joint_target_q.numpy().copy()
        self.time, self.steps, self.last_clipped = 0.0, 0, False
        self._cache: dict[str, np.ndarray] = {}
        self._revision = 0  # bumped whenever the state changes; keys the dynamics readout cache
        self._grip_command = self._grip_target = float(scene.gripper_opening0)
        self._grip_closing = self._grip_pressing = False
        self._q_hold = np.array(q0, dtype=float)
        self._snapshot = self._take_snapshot()

    # ---------------------------------------------------------------- construction helpers
    def _build_maps(self) -> None:
        shape_body = self.model.shape_body.numpy()
        body_link = {b: n for n, b in self.robot.link_bodies.items()}
        body_object = {h.body: n for n, h in self.objects.items() if h.body >= 0}
        self.shape_owner: dict[int, str] = {}
        for s, b in enumerate(shape_body):
            if b >= 0:
                self.shape_owner[s] = body_link.get(int(b)) or body_object[int(b)]
        self.shape_owner[self.table_shape] = "table"
        self.shape_texture: dict[int, str] = {self.table_shape: self.scene.table.texture} \
            if self.scene.table.texture else {}
        for name, h in self.objects.items():
            spec = self.scene.object(name)
            for s in h.shapes:
                self.shape_owner[s] = name
                if spec.texture:
                    self.shape_texture[s] = spec.texture
        self._geom_owner = {g: self.shape_owner.get(int(s), "") for g, s in
                            enumerate(self.solver.mjc_geom_to_newton_shape.numpy()[0]) if s >= 0}

    @property
    def state(self) -> newton.State:
        """The current Newton state (the two state buffers swap every step: don't keep a reference)."""
        return self._state

    # ---------------------------------------------------------------- stepping
    def step(self, tau: np.ndarray) -> bool:
        """Apply arm torques `tau` [N m], shape [7], for one dt; returns whether any was clipped to the limits."""
        tau = np.asarray(tau, dtype=float)
        if tau.shape != (len(self.robot.arm_dofs),) or not np.isfinite(tau).all():
            raise InputError(f"tau must be {len(self.robot.arm_dofs)} finite torques [N m], got shape {tau.shape}")
        limit = self.config.limits.torque
        self.last_clipped = bool(np.any(np.abs(tau) > limit))
        self._joint_f[self.robot.arm_dofs] = np.clip(tau, -limit, limit)
        if not self._on_cpu:
            self.control.joint_f.assign(self._joint_f)
        self._grip_target += self._grip_step()
        self._target_q[self.robot.finger_coords] = 0.5 * self._grip_target
        if not self._on_cpu:
            self.control.joint_target_q.assign(self._target_q)
        self.solver.step(self._state, self._next, self.control, None, self.dt)
        self._state, self._next = self._next, self._state
        self.time += self.dt
        self.steps += 1
        self._invalidate()
        if not np.isfinite(self._array("joint_q")).all():
            raise SimulationError(f"the simulation diverged at t = {self.time:.3f} s (non-finite joint state)")
        return self.last_clipped

    def _grip_step(self) -> float:
        """This step's change of the finger drive target [m]: towards the command at the speed limit; closing,
        once both fingers are stopped short of the target, to SQUEEZE inside the fingers at FORCE_RATE and then
        following them, so each presses with GRIP_FORCE whatever the width (while one finger alone touches, the
        force builds at the speed limit's pace, not pushing the object away)."""
        rate, goal = self.config.gripper_max_speed * self.dt, self._grip_command
        if self._grip_closing:
            width = self.gripper_width()
            speed = abs(float(self._array("joint_qd")[self.robot.finger_dofs].sum()))
            self._grip_pressing |= width - self._grip_target > BLOCKED and speed < STOPPED
            if self._grip_pressing:
                goal, rate = width - SQUEEZE, 2.0 * FORCE_RATE / FINGER_KE * self.dt
        return float(np.clip(goal - self._grip_target, -rate, rate))

    def set_gripper(self, width: float) -> None:
        """Command a finger opening [m] in [0, max_opening]; the drive target moves there at max_speed,
        starting from the measured opening (as the real gripper's move command does), so opening after a
        grasp starts at once instead of first winding the target back from where the close left it."""
        if not (np.isfinite(width) and 0.0 <= width <= self.config.gripper_max_opening):
            raise InputError(f"gripper width {width} m is outside [0, {self.config.gripper_max_opening}] m")
        self._grip_command = float(width)
        self._grip_target = self.gripper_width()
        self._grip_closing = self._grip_command < self._grip_target
        self._grip_pressing = False

    def hold_torque(self, q_des: np.ndarray, qd_des: np.ndarray | None = None) -> np.ndarray:
        """Joint-impedance torque [N m] towards q_des [rad]: Kp, Kd of the robot config plus bias forces."""
        qd_des = np.zeros(len(q_des)) if qd_des is None else qd_des
        return (self.config.kp * (np.asarray(q_des) - self.q()) + self.config.kd * (qd_des - self.qd())
                + self.bias_forces())

    def settle(self, seconds: float = 0.5, *, max_seconds: float = 3.0) -> float:
        """Hold the arm at its start configuration for at least `seconds` [s] and until every free object moves
        slower than SETTLE_SPEED (at most `max_seconds`); the result becomes the state `reset()` returns to.
        Returns the simulated settling time [s]."""
        start = self.time
        while self.time - start < max_seconds:
            self.step(self.hold_torque(self._q_hold))
            if self.time - start >= seconds and all(
                    np.linalg.norm(self.object_velocity(n)[:3]) < SETTLE_SPEED for n in self.objects):
                break
        self._snapshot = self._take_snapshot()
        return self.time - start

    def come_to_rest(self, q_hold: np.ndarray, *, max_seconds: float = 2.0, on_step=None) -> float:
        """Hold the arm at q_hold [rad] until every free object moves slower than SETTLE_SPEED (at most
        `max_seconds` [s]): a released object may still roll or rock when the plan ends, and a goal is judged
        on the scene at rest. `on_step(t)` is called after each step. Returns the simulated time waited [s]."""
        start, q_hold = self.time, np.asarray(q_hold, float)
        while self.time - start < max_seconds and not all(
                np.linalg.norm(self.object_velocity(n)[:3]) < SETTLE_SPEED for n in self.objects):
            self.step(self.hold_torque(q_hold))
            if on_step is not None:
                on_step(self.time - start)
        return self.time - start

    def reset(self) -> None:
        """Return to the settled state (or the initial one before `settle`): poses, velocities, gripper, time."""
        snap = self._snapshot
        for name in ("joint_q", "joint_qd", "body_q", "body_qd"):
            getattr(self._state, name).assign(snap[name])
        if self._on_cpu:
            mujoco.mj_copyData(self.solver.mj_data, self.solver.mj_model, snap["mj_data"])
        else:
            self.solver.mjw_data.qacc_warmstart.assign(snap["warmstart"])
        self.time, self.steps = snap["time"], snap["steps"]
        self._grip_command, self._grip_target, self._grip_closing, self._grip_pressing = snap["grip"]
        self._invalidate()

    def _invalidate(self) -> None:
        """Forget cached readouts: the state changed (a step, or a reset)."""
        self._cache.clear()
        self._revision += 1

    def _take_snapshot(self) -> dict:
        snap = {n: getattr(self._state, n).numpy().copy() for n in ("joint_q", "joint_qd", "body_q", "body_qd")}
        if self._on_cpu:
            snap["mj_data"] = mujoco.MjData(self.solver.mj_model)
            mujoco.mj_copyData(snap["mj_data"], self.solver.mj_model, self.solver.mj_data)
        else:
            snap["warmstart"] = self.solver.mjw_data.qacc_warmstart.numpy().copy()
        snap.update(time=self.time, steps=self.steps, grip=(self._grip_command, self._grip_target, self._grip_closing,
                                                                 self._grip_pressing))
        self._invalidate()
        self.settled_body_q = snap["body_q"]
        return snap


def _check_device(device: str) -> str:
    if str(device).startswith("cuda") and not wp.is_cuda_available():
        raise InputError(f"device {device!r} requested but no CUDA device is available; use device='cpu'")
    try:
        return str(wp.get_device(device))
    except Exception as e:  # warp raises plain RuntimeError / ValueError for unknown device strings
        raise InputError(f"unknown device {device!r}: {e}") from None
