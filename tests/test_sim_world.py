"""SimWorld on the CPU: settling, the dynamics readout against the simulator, gripper, grasp, predicates.

One world (Franka + 5 objects) is built and settled per module; each test starts from `reset()`.
"""

import time

import numpy as np
import pytest
import trimesh

from tiptop_warp.errors import InputError
from tiptop_warp.robot import load_config, load_robot
from tiptop_warp.sim import SceneBuilder, SceneError, SimWorld, displacement, holding, on

BLOCK = (0.04, 0.04, 0.05)  # [m] the grasp target


@pytest.fixture(scope="module")
def config():
    return load_config("franka_panda")


@pytest.fixture(scope="module")
def world(config):
    scene = (SceneBuilder()
             .add_box("block", size=BLOCK, xy=(0.5, 0.0), mass=0.08, colour=(0.8, 0.1, 0.1), category="block")
             .add_cylinder("can", radius=0.03, height=0.1, xy=(0.65, -0.15), mass=0.1)
             .add_sphere("ball", radius=0.025, xy=(0.7, 0.15), mass=0.05)
             .add_tray("tray", xy=(0.45, 0.28), static=False, mass=0.3)
             .add_box("cube", size=(0.04, 0.04, 0.04), xy=(0.45, 0.28), on="tray", texture="checker")
             .build())
    w = SimWorld(scene, config)
    w.settle(0.5)
    return w


@pytest.fixture(autouse=True)
def _reset(world):
    world.reset()


TOP_DOWN = np.diag([1.0, -1.0, -1.0])  # TCP z down, closing along world y


def _ik_chain(robot, q0, rotations, points) -> list:
    """[q0, q1, ...]: each TCP pose (rotation [3, 3], point [3] [m]) solved by IK from the one before (asserted)."""
    qs = [q0]
    for R, p in zip(rotations, points):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, p
        res = robot.ik(T, q_init=qs[-1])
        assert res.success[0], p
        qs.append(res.q[0])
    return qs


def _move(world, q_goal, duration):
    """Quintic joint-space move with the world's PD + bias hold torque."""
    q_start, n = world.q(), int(round(duration / world.dt))
    for k in range(n):
        s = (k + 1) / n
        blend, rate = 10 * s**3 - 15 * s**4 + 6 * s**5, (30 * s**2 - 60 * s**3 + 30 * s**4) / duration
        world.step(world.hold_torque(q_start + blend * (q_goal - q_start), rate * (q_goal - q_start)))


def _hold(world, q, duration):
    for _ in range(int(round(duration / world.dt))):
        world.step(world.hold_torque(q))


def test_settled_objects_rest_where_the_scene_put_them(world):
    for name in ("block", "can", "ball", "tray"):
        assert on(world, name, "table"), name
    assert on(world, "cube", "tray") and not on(world, "cube", "table") and not on(world, "block", "tray")
    for spec in world.scene.objects:
        assert world.object_pose(spec.name)[2, 3] == pytest.approx(spec.world_from_object[2, 3], abs=2e-3)
        assert np.linalg.norm(world.object_velocity(spec.name)[:3]) < 2e-3
        assert displacement(world, spec.name) < 1e-9
    assert world.q() == pytest.approx(world.config.q_home, abs=1e-3)
    assert world.gripper_width() == pytest.approx(0.08, abs=1e-4)


def test_reset_is_deterministic(world):
    tau = np.array([5.0, -3.0, 2.0, 4.0, 1.0, -1.0, 0.5])
    runs = []
    for _ in range(2):
        world.reset()
        t0 = world.time
        for _ in range(100):
            world.step(world.bias_forces() + tau)
        runs.append((world.q(), world.qd(), world.object_pose("block"), world.time - t0))
    assert np.array_equal(runs[0][0], runs[1][0]) and np.array_equal(runs[0][1], runs[1][1])
    assert np.array_equal(runs[0][2], runs[1][2]) and runs[0][3] == pytest.approx(0.2)
    assert np.abs(runs[0][0] - world.config.q_home).max() > 1e-3  # the torques did move the arm


def test_dynamics_readout_follows_resets(world):
    readouts = []
    for push in (20.0, -20.0):
        world.reset()
        for _ in range(10):
            world.step(np.full(7, push) * (np.arange(7) < 4))
        readouts.append(world.bias_forces())
    assert np.abs(readouts[0] - readouts[1]).max() > 1e-3  # same step count, different state: not a stale cache


def test_bias_forces_alone_hold_the_arm(world):
    p0 = world.tcp_pose()[:3, 3]
    for _ in range(500):
        world.step(world.bias_forces())
    assert np.linalg.norm(world.tcp_pose()[:3, 3] - p0) < 1e-3
    world.reset()
    for _ in range(500):
        world.step(np.zeros(7))
    assert np.linalg.norm(world.tcp_pose()[:3, 3] - p0) > 1e-2  # without them it falls


def test_gravity_is_the_bias_at_rest(world):
    assert world.gravity_forces() == pytest.approx(world.bias_forces(), abs=1e-6)
    for _ in range(50):
        world.step(world.bias_forces() + np.array([20.0, 10, 10, -10, 2, 2, 2]))
    assert np.linalg.norm(world.bias_forces() - world.gravity_forces()) > 1e-3  # Coriolis while moving


@pytest.mark.parametrize("moving", [False, True])
def test_mass_matrix_is_spd_and_predicts_the_simulated_acceleration(world, moving):
    M = world.mass_matrix()
    assert np.abs(M - M.T).max() < 1e-12 and np.linalg.eigvalsh(M).min() > 0.05  # armature 0.1 on each joint
    for a in (np.array([1.0, -1, 1, 1, -1, 1, -1]), np.array([0.5, 0.5, 0.0, 0.0, 0.0, 2.0, 3.0])):
        world.reset()
        if moving:
            for _ in range(50):
                world.step(world.bias_forces() + world.mass_matrix() @ np.array([2.0, 1, 1, -1, 1, 1, 1]))
        qd0 = world.qd()
        world.step(world.mass_matrix() @ a + world.bias_forces())
        measured = (world.qd() - qd0) / world.dt
        assert np.linalg.norm(measured - a) < 0.02 * np.linalg.norm(a)


def test_newton_and_mujoco_agree_on_the_arm_coordinates(world):
    for _ in range(20):
        world.step(world.bias_forces() + 3.0)
    d = world.dynamics
    assert np.abs(world.solver.mj_data.qpos[d.mjc_qpos[:7]] - world.q()).max() < 1e-6
    assert np.abs(world.solver.mj_data.qvel[d.mjc_dofs[:7]] - world.qd()).max() < 1e-5


def test_torques_are_clipped_to_the_limits(world):
    assert not world.step(world.bias_forces())
    tau = world.bias_forces()
    tau[4] = 50.0  # joint 5 is rated 12 N m
    assert world.step(tau) and world.last_clipped
    with pytest.raises(InputError, match="7 finite torques"):
        world.step(np.zeros(6))


def test_gripper_moves_at_its_speed_limit(world):
    start = world.gripper_width()  # the ramp starts from the measured opening
    world.set_gripper(0.0)
    _hold(world, world.config.q_home, 0.1)
    assert world.gripper_target() == pytest.approx(start - 0.1 * 0.1, abs=1e-9)  # 0.1 m/s
    assert world.gripper_width() == pytest.approx(0.07, abs=3e-3)
    with pytest.raises(InputError, match="outside"):
        world.set_gripper(0.1)


def test_grasp_and_lift_a_block(world, config):
    robot = load_robot("franka_panda")
    block = world.object_pose("block")[:3, 3]
    # above, at the grasp (TCP at the block's centre), lifted
    qs = _ik_chain(robot, world.q(), [TOP_DOWN] * 3, [block + (0.0, 0.0, dz) for dz in (0.15, 0.0, 0.15)])
    _move(world, qs[1], 1.0)
    _move(world, qs[2], 1.0)
    assert displacement(world, "block") < 2e-3
    world.set_gripper(0.0)
    _hold(world, qs[2], 0.6)
    assert world.gripper_width() == pytest.approx(BLOCK[1], abs=1.5e-3)
    assert not holding(world, "block")  # still standing on the table
    assert holding(world, "block", lifted=False) and not on(world, "block", "table")
    _move(world, qs[3], 1.0)
    _hold(world, qs[3], 0.2)
    assert holding(world, "block")
    assert world.gripper_width() == pytest.approx(BLOCK[1], abs=1.5e-3)
    slip = world.tcp_pose()[2, 3] - world.object_pose("block")[2, 3]
    assert abs(slip) < 2e-3 and world.object_pose("block")[2, 3] > 0.15
    assert all(displacement(world, n) < 1e-3 for n in ("can", "ball", "tray", "cube"))
    assert not holding(world, "can")


def test_grip_force_holds_a_heavy_block(config):
    """Closing is a force grasp: the fingers press with GRIP_FORCE (20 N each) whatever the width, so with
    friction 1 a 4 cm block of 3 kg (29 N of weight, under the 40 N of friction the grip gives) stays in the
    hand while it is lifted; a spring grip of FINGER_KE x 2 cm per finger (16 N in all) would drop it."""
    from tiptop_warp.sim.franka import FINGER_KE
    from tiptop_warp.sim.world import GRIP_FORCE

    assert 2 * FINGER_KE * 0.5 * BLOCK[1] < 3.0 * 9.81 < 2 * GRIP_FORCE
    scene = SceneBuilder().add_box("block", size=BLOCK, xy=(0.5, 0.0), mass=3.0).build()
    w = SimWorld(scene, config)
    w.settle(0.3)
    robot = load_robot("franka_panda")
    block = w.object_pose("block")[:3, 3]
    qs = _ik_chain(robot, w.q(), [TOP_DOWN] * 3, [block + (0.0, 0.0, dz) for dz in (0.15, 0.0, 0.12)])
    _move(w, qs[1], 1.0)
    _move(w, qs[2], 1.0)
    w.set_gripper(0.0)
    _hold(w, qs[2], 0.8)
    _move(w, qs[3], 1.0)
    _hold(w, qs[3], 0.3)
    assert holding(w, "block")
    assert abs(w.tcp_pose()[2, 3] - w.object_pose("block")[2, 3]) < 3e-3


def test_a_pinched_ball_turns_with_the_hand(world):
    """The pads' contacts have torsional friction: a ball pinched between them turns with the hand when the hand
    turns 30 degrees about the closing axis (a rigid grasp's kinematics: the ball's rotation relative to the
    hand stays under 3 degrees); point contacts would leave the ball where it was, the hand turning around it."""
    robot = load_robot("franka_panda")
    ball = world.object_pose("ball")[:3, 3]
    down = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # TCP y (closing) along world x
    waypoints = ((0.15, 0.0), (0.0, 0.0), (0.15, 0.0), (0.15, np.radians(30.0)))  # (dz, turn about world x)
    rotations = [np.array([[1, 0, 0], [0, np.cos(t), -np.sin(t)], [0, np.sin(t), np.cos(t)]]) @ down
                 for _, t in waypoints]  # turned about the closing axis
    qs = _ik_chain(robot, world.q(), rotations, [ball + (0.0, 0.0, dz) for dz, _ in waypoints])
    _move(world, qs[1], 1.0)
    _move(world, qs[2], 1.0)
    world.set_gripper(0.0)
    _hold(world, qs[2], 0.5)
    _move(world, qs[3], 1.0)
    before = np.linalg.solve(world.tcp_pose()[:3, :3], world.object_pose("ball")[:3, :3])
    _move(world, qs[4], 1.0)
    _hold(world, qs[4], 0.2)
    assert holding(world, "ball")
    after = np.linalg.solve(world.tcp_pose()[:3, :3], world.object_pose("ball")[:3, :3])
    turned = np.degrees(np.arccos(np.clip(0.5 * (np.trace(after @ before.T) - 1.0), -1.0, 1.0)))
    assert turned < 3.0


def test_a_rolling_ball_stops_by_its_rolling_resistance(config):
    """A ball rolling at v0 on the table decelerates by rolling resistance: torque c r N about the contact
    gives a = c g / (1 + I / (m r^2)) = (5/7) c g for a solid sphere, so it stops after v0^2 / (2 a)
    (8.9 mm from 5 cm/s with c = 0.02), where without rolling friction it would roll on for ever."""
    from tiptop_warp.sim.assembly import ROLLING_RESISTANCE

    r, v0 = 0.025, 0.05
    w = SimWorld(SceneBuilder().add_sphere("ball", radius=r, xy=(0.6, 0.0), mass=0.05).build(), config)
    w.settle(0.3)
    body = w.objects["ball"].body
    start = int(w.model.joint_qd_start.numpy()[int(np.flatnonzero(w.model.joint_child.numpy() == body)[0])])
    w.state.joint_qd.numpy()[start:start + 6] = (v0, 0.0, 0.0, 0.0, v0 / r, 0.0)  # rolling without slip along +x
    w._invalidate()
    x0, q = w.object_pose("ball")[0, 3], w.q()
    a = 5.0 / 7.0 * ROLLING_RESISTANCE * 9.81
    _hold(w, q, 0.1)
    assert w.object_velocity("ball")[0] == pytest.approx(v0 - 0.1 * a, abs=0.15 * 0.1 * a)
    _hold(w, q, 1.0)
    assert np.linalg.norm(w.object_velocity("ball")[:3]) < 1e-3
    assert w.object_pose("ball")[0, 3] - x0 == pytest.approx(v0**2 / (2 * a), abs=2e-3)


def test_shape_owners_cover_table_objects_and_links(world):
    owners = set(world.shape_owner.values())
    assert {"table", "block", "can", "ball", "tray", "cube", "panda_hand", "panda_leftfinger"} <= owners
    assert set(world.shape_owner) == set(range(world.model.shape_count))
    assert world.shape_texture[world.table_shape] == "checker"
    assert {world.shape_owner[s] for s, t in world.shape_texture.items()} == {"table", "cube"}
    assert len(world.objects["tray"].shapes) == 5


def test_bad_names_and_start_configurations(world, config):
    with pytest.raises(SceneError, match="no object 'mug'"):
        world.object_pose("mug")
    with pytest.raises(SceneError, match="no robot link 'gripper'"):
        world.link_pose("gripper")
    scene = SceneBuilder().robot(np.full(7, 3.0)).build()
    with pytest.raises(SceneError, match="inside the joint limits"):
        SimWorld(scene, config)


def test_static_tray_and_mesh_object(config, tmp_path):
    path = str(tmp_path / "bar.obj")
    trimesh.creation.box(extents=(0.03, 0.1, 0.03)).export(path)
    scene = (SceneBuilder().add_tray("tray", xy=(0.5, 0.2))
             .add_box("cube", size=(0.04,) * 3, xy=(0.5, 0.2), on="tray")
             .add_mesh("bar", path, xy=(0.55, -0.15), yaw=0.4, mass=0.05).build())
    w = SimWorld(scene, config)
    w.settle(0.3)
    assert w.objects["tray"].body == -1 and not w.object_velocity("tray").any()
    assert on(w, "cube", "tray") and on(w, "bar", "table") and not on(w, "bar", "tray")
    assert w.object_pose("bar")[2, 3] == pytest.approx(0.015, abs=2e-3)
    assert float(w.model.body_mass.numpy()[w.objects["bar"].body]) == pytest.approx(0.05, rel=1e-6)


def test_steps_per_second(world):
    n = 1000
    start = time.perf_counter()
    for _ in range(n):
        world.step(world.hold_torque(world.config.q_home))
    elapsed = time.perf_counter() - start
    print(f"\nSolverMuJoCo CPU, Franka + {len(world.objects)} objects, dt {world.dt * 1e3:.0f} ms: "
          f"{n / elapsed:.0f} steps/s with PD + bias readout ({n * world.dt / elapsed:.2f}x real time)")
