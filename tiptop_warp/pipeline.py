"""Episodes end to end: scene -> simulated world -> plan -> execution -> goal check.

Plans come from the particle planner (`planning.tamp.plan_tamp`, planner "tamp") or, as the baseline, from
`planning.scripted` (one top-down grasp per goal atom, placed at the support's centre; planner "scripted").

The particle planner plans in the scene perception reports (`perception.perceive`): by default from the
rendered stereo pair, photographed from the robot config's q_capture (the episode starts there unless the
scene sets robot_q0); perception "known" is the oracle, the declared scene with each object where the settled
simulation has it. The goal is grounded from the instruction when one is given, otherwise the expected goal is
carried over to the perceived objects they match. Success is always checked on the expected goal, in the
simulated final state. Planning never sees the simulator: this module reads pixels (or, for `known`, poses)
out of the world and hands plain data to the planner.
"""

from __future__ import annotations

import dataclasses
import functools
import time

import numpy as np

from tiptop_warp.control import ImpedanceController, execute_plan
from tiptop_warp.control.tracker import ExecutionReport
from tiptop_warp.errors import InputError, TiptopError, short
from tiptop_warp.perception.perceive import MODES as PERCEPTION_MODES
from tiptop_warp.perception.perceive import Perception, perceive_scene
from tiptop_warp.perception.types import PerceptionError
from tiptop_warp.planning.scripted import PickPlaceSettings, pick_and_place_plan, top_down_tcp
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.grasps import GraspCandidates
from tiptop_warp.planning.tamp.planner import plan_tamp
from tiptop_warp.planning.tamp.problem import GoalError, TampProblem, check_goal
from tiptop_warp.planning.tamp.scene_model import obstacles
from tiptop_warp.planning.world import PlanningWorld, box_spheres
from tiptop_warp.robot import Robot, load_robot
from tiptop_warp.sim import SceneSpec, SimWorld, displacement, on
from tiptop_warp.types import GoalAtom, Outcome, Plan

PLACE_CLEARANCE = 0.005  # [m] gap between the object's bottom and the support when the gripper opens
REPLAY_FPS = 30.0


@dataclasses.dataclass
class Recording:
    """World state sampled at REPLAY_FPS during execution: q [F, 7]; simulated robot link poses and object
    poses, name -> [F, 4, 4] (the simulated fingers, not the planning model's, so the replay shows grasps)."""

    time: list = dataclasses.field(default_factory=list)
    q: list = dataclasses.field(default_factory=list)
    links: dict = dataclasses.field(default_factory=dict)
    objects: dict = dataclasses.field(default_factory=dict)

    def sample(self, world: SimWorld, t: float) -> None:
        if self.time and t - self.time[-1] < 1.0 / REPLAY_FPS:
            return
        self.time.append(t)
        self.q.append(world.q())
        for name in world.robot.link_bodies:
            self.links.setdefault(name, []).append(world.link_pose(name))
        for name in world.objects:
            self.objects.setdefault(name, []).append(world.object_pose(name))


@dataclasses.dataclass
class Episode:
    scene: SceneSpec
    plan: Plan | None
    report: ExecutionReport | None
    outcome: Outcome
    recording: Recording
    perception: Perception | None = None


def grasp_pose(scene: SceneSpec, world: SimWorld, name: str) -> np.ndarray:
    """Top-down TCP pose at the object's centre, fingers closing across its narrower horizontal side."""
    spec = scene.object(name)
    T = world.object_pose(name)
    lo, hi = spec.local_bounds()
    width_x, width_y = hi[0] - lo[0], hi[1] - lo[1]
    yaw = np.arctan2(T[1, 0], T[0, 0])
    if width_x < width_y:  # close along the object's x: turn the fingers by 90 degrees
        yaw += np.pi / 2
    if min(width_x, width_y) >= world.config.gripper_max_opening:
        raise GoalError(f"{name!r} is {min(width_x, width_y) * 100:.1f} cm across its narrow side: wider than the "
                        f"gripper's {world.config.gripper_max_opening * 100:.0f} cm opening")
    yaw = (yaw + np.pi / 2) % np.pi - np.pi / 2  # the grasp is symmetric: keep the wrist turn small
    return top_down_tcp(T[:3, 3], yaw)


def place_pose(scene: SceneSpec, world: SimWorld, obj: str, support: str, grasp: np.ndarray) -> np.ndarray:
    """TCP pose that releases `obj` (held at its centre) just above the centre of `support`'s top face."""
    if support == "table":
        top = scene.table.top_z
        xy = world.object_pose(obj)[:2, 3]
    else:
        T = world.object_pose(support)
        top = float((T @ np.array([0, 0, scene.object(support).support().z, 1.0]))[2])
        xy = T[:2, 3]
    below = -scene.object(obj).local_bounds()[0][2]
    yaw = np.arctan2(grasp[1, 0], grasp[0, 0])
    return top_down_tcp([xy[0], xy[1], top + below + PLACE_CLEARANCE], yaw)


def planning_world(scene: SceneSpec, poses: dict[str, np.ndarray]) -> PlanningWorld:
    """The scene as planning obstacles: the table, and every object at `poses` (boxes and trays as their
    part boxes, named "name" or "name/k"; cylinders and spheres exact)."""
    return obstacles(scene, poses)


def held_spheres(scene: SceneSpec, name: str, world_from_object: np.ndarray, grasp: np.ndarray):
    """The object as spheres in the TCP frame at the grasp (its bounding box, covered)."""
    lo, hi = scene.object(name).local_bounds()
    centre = np.eye(4)
    centre[:3, 3] = 0.5 * (lo + hi)
    return box_spheres(name, hi - lo, np.linalg.solve(grasp, world_from_object @ centre))


def scripted_plan(robot: Robot, scene: SceneSpec, world: SimWorld, goal: tuple[GoalAtom, ...],
                  settings: PickPlaceSettings = PickPlaceSettings(), *, collision_free: bool = True) -> Plan:
    """One known-pose pick-and-place per goal atom, chained; with `collision_free`, the free-space moves
    avoid the table and the other objects (where earlier atoms put them) and carry the object."""
    q, steps = world.q(), []
    poses = {name: world.object_pose(name) for name in world.objects}
    for atom in goal:
        grasp = grasp_pose(scene, world, atom.obj)
        place = place_pose(scene, world, atom.obj, atom.support, grasp)
        obstacles = planning_world(scene, poses) if collision_free else None
        held = held_spheres(scene, atom.obj, poses[atom.obj], grasp) if collision_free else None
        support = () if atom.support == "table" else (atom.support,)
        sub = pick_and_place_plan(robot, q, grasp, place, settings, world=obstacles, held=held, support=support)
        steps.extend(sub.steps)
        q = sub.trajectories[-1].positions[-1]
        poses[atom.obj] = place @ np.linalg.solve(grasp, poses[atom.obj])  # where the release leaves it
    return Plan(world.q(), tuple(steps))


PLANNERS = ("tamp", "scripted")


def observed_scene(scene: SceneSpec, world: SimWorld) -> SceneSpec:
    """The scene with every object where the settled simulation has it, turned about z and moved in x, y only
    (resting objects keep their declared height and tilt): what perception will report, read as an oracle."""
    objects = []
    for spec in scene.objects:
        T0, T = spec.world_from_object, world.object_pose(spec.name)
        turn = np.arctan2(T[1, 0], T[0, 0]) - np.arctan2(T0[1, 0], T0[0, 0])
        c, s = np.cos(turn), np.sin(turn)
        pose = T0.copy()
        pose[:3, :3] = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ T0[:3, :3]
        pose[:2, 3] = T[:2, 3]
        objects.append(dataclasses.replace(spec, world_from_object=pose))
    return dataclasses.replace(scene, objects=tuple(objects), robot_q0=world.q())


def tamp_plan(robot: Robot, scene: SceneSpec, world: SimWorld, atoms: tuple[GoalAtom, ...], *,
              config: TampConfig | None = None, seed: int = 0) -> Plan:
    """The particle planner's plan from the world as it is now, with known poses (observed_scene)."""
    problem = TampProblem(observed_scene(scene, world), atoms, q_start=world.q())
    return plan_tamp(problem, robot, config=config or TampConfig(), seed=seed).plan


def perceived_grasps(perception: Perception) -> dict[str, GraspCandidates]:
    """Perceived grasps in each object's frame, for the planner (objects without any keep the planner's own)."""
    out = {}
    for o in perception.scene.objects:
        if o.grasps is not None and len(o.grasps):
            object_from_tcp = np.linalg.solve(o.spec.world_from_object, o.grasps.world_from_tcp)
            out[o.name] = GraspCandidates(object_from_tcp, o.grasps.width, o.grasps.score, o.grasps.kind)
    return out


def perceive_world(scene: SceneSpec, world: SimWorld, robot: Robot, mode: str, instruction: str,
                   config=None) -> Perception:
    """Photograph the world with the wrist camera (ground truth kept for measuring) and perceive it in `mode`;
    `known` reads the true scene at the settled poses instead."""
    from tiptop_warp.sim.camera import StereoCamera

    truth = observed_scene(scene, world)
    obs = StereoCamera(world).observe(instruction) if mode != "known" else None
    if obs is None:
        from tiptop_warp.perception.known import known_scene
        from tiptop_warp.perception.perceive import PerceptionReport

        return Perception(known_scene(truth), PerceptionReport("known"))
    return perceive_scene(obs, mode=mode, robot=robot, config=config, truth=truth)


def ground_goal(perception: Perception, instruction: str | None, atoms: tuple[GoalAtom, ...]):
    """The goal over the perceived objects: grounded from `instruction`, or (no instruction) the expected `atoms`
    carried over to the perceived objects matching their objects. Returns (perceived atoms, in true names)."""
    from tiptop_warp.perception.grounding.grounder import ground
    from tiptop_warp.perception.quality import in_true_names

    matches = perception.report.matches if perception.report.mode != "known" else {n: n for n in perception.scene.names}
    if instruction:
        grounded = ground(instruction, {o.name: o.attributes for o in perception.scene.objects}).atoms
    else:
        by_truth = {}
        for name, true in matches.items():
            by_truth.setdefault(true, name)
        missing = sorted({x for a in atoms for x in (a.obj, a.support) if x != "table" and x not in by_truth})
        if missing:
            raise PerceptionError(f"perception found no object matching {', '.join(missing)} (perceived: "
                                  f"{', '.join(perception.scene.names) or 'nothing'})")
        grounded = tuple(GoalAtom(by_truth.get(a.obj, a.obj), by_truth.get(a.support, a.support)) for a in atoms)
    return grounded, in_true_names(grounded, matches)


def run_scripted_episode(scene: SceneSpec, goal, **options) -> Episode:
    """`run_episode` with the scripted baseline planner."""
    return run_episode(scene, goal, planner="scripted", **options)


def run_episode(scene: SceneSpec, goal, *, robot: Robot | None = None, planner: str = "tamp",
                perception: str = "stereo", instruction: str | None = None, perception_config=None,
                tamp_config: TampConfig | None = None, seed: int = 0,
                settings: PickPlaceSettings = PickPlaceSettings(), plan: Plan | None = None,
                progress=None) -> Episode:
    """Build and settle the world, perceive and plan (unless `plan` is given), execute, check the goal atoms.

    Args:
        goal: the expected goal, (object, support) pairs over the scene's objects: what success is checked on.
        planner: "tamp" (the particle planner, with `tamp_config` and `seed`, planning in what `perception`
            reports) or "scripted" (the baseline, with `settings`; it reads true poses).
        perception: one of perception.perceive.MODES ("stereo" from the rendered pair; "known" the oracle).
        instruction: grounded into the goal the planner plans for; None plans the expected goal itself.
        progress: optional `progress(message: str)` called as each stage starts (the stages take seconds).
    """
    if planner not in PLANNERS:
        raise InputError(f"unknown planner {short(planner)}; planners: {', '.join(PLANNERS)}")
    if perception not in PERCEPTION_MODES:
        raise InputError(f"unknown perception mode {short(perception)}; modes: {', '.join(PERCEPTION_MODES)}")
    atoms = check_goal(scene, goal) if plan is None or len(goal) else ()  # replaying a plan needs no goal
    robot = robot or load_robot("franka_panda")
    say = progress or (lambda message: None)
    outcome, timings, recording = Outcome(atoms), {}, Recording()
    photographed = plan is None and planner == "tamp" and perception != "known"
    if photographed and scene.robot_q0 is None:
        scene = dataclasses.replace(scene, robot_q0=robot.config.camera.q_capture)
    say(f"building and settling the scene ({len(scene.objects)} objects)")
    t = time.perf_counter()
    world = SimWorld(scene, robot.config)
    world.settle(0.5)
    timings["sim_setup_s"] = time.perf_counter() - t
    report, seen = None, None
    if plan is None and planner == "tamp":
        try:
            t = time.perf_counter()
            say(f"perceiving the scene ({perception})")
            seen = perceive_world(scene, world, robot, perception, instruction or "", perception_config)
            timings["perception_s"] = time.perf_counter() - t
            outcome.perception = seen.report.to_dict()
            stage = "grounding"
            t = time.perf_counter()
            grounded, outcome.grounded = ground_goal(seen, instruction, atoms)
            timings["grounding_s"] = time.perf_counter() - t
            stage = "planning"
            t = time.perf_counter()
            say(f"planning {len(grounded)} goal atom(s) with the particle planner")
            problem = TampProblem(seen.scene.scene_spec(), grounded, q_start=world.q(), instruction=instruction or "",
                                  grasps=perceived_grasps(seen) or None)
            plan = plan_tamp(problem, robot, config=tamp_config or TampConfig(), seed=seed).plan
            timings["planning_s"] = time.perf_counter() - t
        except TiptopError as e:
            failed = "perception" if "perception_s" not in timings else stage
            outcome.failure_stage, outcome.failure_reason = failed, str(e)
    elif plan is None:
        try:
            t = time.perf_counter()
            say(f"planning {len(atoms)} goal atom(s) with the {planner} planner")
            plan = scripted_plan(robot, scene, world, atoms, settings)
            timings["planning_s"] = time.perf_counter() - t
        except TiptopError as e:
            outcome.failure_stage, outcome.failure_reason = "planning", str(e)
    if plan is not None and not outcome.failure_stage:
        try:
            t = time.perf_counter()
            say(f"executing the plan in simulation ({plan.duration:.1f} s of motion, {len(plan.steps)} steps)")
            controller = ImpedanceController.from_config(robot.config)
            # desired states interpolated between plan samples may overshoot a limit by a hair: FK them anyway
            tcp_fk = functools.partial(robot.tcp_pose, check_limits=False)
            report = execute_plan(plan, world, controller, tcp_fk, on_cycle=lambda tt: recording.sample(world, tt))
            timings["execution_wall_s"] = time.perf_counter() - t
            outcome.tracking = report.summary()
        except TiptopError as e:
            outcome.failure_stage, outcome.failure_reason = "execution", str(e)
    outcome.satisfied = tuple(on(world, a.obj, a.support) for a in atoms)
    outcome.displacement = {n: displacement(world, n) for n in world.objects}
    outcome.timings = timings
    return Episode(scene, plan, report, outcome, recording, seen)
