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

import numpy as np

from tiptop_warp.control import ImpedanceController, execute_plan
from tiptop_warp.control.tracker import ExecutionReport
from tiptop_warp.errors import InputError, TiptopError, short
from tiptop_warp.perception.known import known_scene, settled_scene
from tiptop_warp.perception.perceive import MODES as PERCEPTION_MODES
from tiptop_warp.perception.perceive import Perception, PerceptionReport, perceive_scene
from tiptop_warp.perception.types import PerceptionError
from tiptop_warp.planning.scripted import PickPlaceSettings, scripted_plan
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.grasps import GraspCandidates
from tiptop_warp.planning.tamp.planner import plan_tamp
from tiptop_warp.planning.tamp.problem import TampProblem, check_goal
from tiptop_warp.planning.tamp.scene_model import obstacles
from tiptop_warp.planning.world import PlanningWorld
from tiptop_warp.robot import Robot, load_robot
from tiptop_warp.sim import SceneSpec, SimWorld, displacement, on
from tiptop_warp.timeline import Timeline
from tiptop_warp.types import GoalAtom, Outcome, Plan

REPLAY_FPS = 30.0
REST_WAIT = 2.0  # [s] longest the arm holds still after the plan for the scene to come to rest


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


def planning_world(scene: SceneSpec, poses: dict[str, np.ndarray]) -> PlanningWorld:
    """The scene as planning obstacles: the table, and every object at `poses` (boxes and trays as their
    part boxes, named "name" or "name/k"; cylinders and spheres exact)."""
    return obstacles(scene, poses)


PLANNERS = ("tamp", "scripted")


def observed_scene(scene: SceneSpec, world: SimWorld) -> SceneSpec:
    """The true scene as the settled simulation has it (perception.known.settled_scene of the world's poses)."""
    return settled_scene(scene, {n: world.object_pose(n) for n in world.objects}, world.q())


def perceived_grasps(perception: Perception) -> dict[str, GraspCandidates]:
    """Perceived grasps in each object's frame, for the planner (objects without any keep the planner's own)."""
    out = {}
    for o in perception.scene.objects:
        if o.grasps is not None and len(o.grasps):
            object_from_tcp = np.linalg.solve(o.spec.world_from_object, o.grasps.world_from_tcp)
            out[o.name] = GraspCandidates(object_from_tcp, o.grasps.width, o.grasps.score, o.grasps.kind)
    return out


def capture_scene(scene: SceneSpec, robot: Robot) -> SceneSpec:
    """The scene with the arm at the robot config's q_capture (the photograph's pose) unless it sets robot_q0."""
    return scene if scene.robot_q0 is not None else dataclasses.replace(scene, robot_q0=robot.config.camera.q_capture)


def photograph(scene: SceneSpec, robot: Robot, instruction: str = ""):
    """Build and settle the scene with the arm at capture_scene's pose and render the wrist stereo pair (with
    ground truth); returns (world, observation, the true settled scene)."""
    from tiptop_warp.sim.camera import StereoCamera

    world = SimWorld(capture_scene(scene, robot), robot.config)
    world.settle(0.5)
    return world, StereoCamera(world).observe(instruction), observed_scene(world.scene, world)


def perceive_world(scene: SceneSpec, world: SimWorld, robot: Robot, mode: str, instruction: str,
                   config=None) -> Perception:
    """Photograph the world with the wrist camera (ground truth kept for measuring) and perceive it in `mode`;
    `known` reads the true scene at the settled poses instead."""
    from tiptop_warp.sim.camera import StereoCamera

    truth = observed_scene(scene, world)
    obs = StereoCamera(world).observe(instruction) if mode != "known" else None
    if obs is None:
        return Perception(known_scene(truth), PerceptionReport("known"))
    return perceive_scene(obs, mode=mode, robot=robot, config=config, truth=truth)


def ground_goal(perception: Perception, instruction: str | None, atoms: tuple[GoalAtom, ...]):
    """The goal over the perceived objects: grounded from `instruction`, or (no instruction) the expected `atoms`
    carried over to the perceived objects matching their objects. Returns (perceived atoms, in true names)."""
    from tiptop_warp.perception.grounding import ground_instruction
    from tiptop_warp.perception.quality import in_true_names

    matches = perception.report.matches if perception.report.mode != "known" else {n: n for n in perception.scene.names}
    if instruction:
        grounded = ground_instruction(instruction, {o.name: o.attributes for o in perception.scene.objects}).atoms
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


def _plan(planner: str, robot: Robot, seen: Perception, q0, goal, instruction, tamp_config, seed, settings) -> Plan:
    """The plan of `planner` in the perceived scene from q0."""
    scene = seen.scene.scene_spec()
    if planner == "scripted":
        return scripted_plan(robot, scene, q0, goal, settings)
    problem = TampProblem(scene, goal, q_start=q0, instruction=instruction or "", grasps=perceived_grasps(seen) or None)
    return plan_tamp(problem, robot, config=tamp_config or TampConfig(), seed=seed).plan


def run_scripted_episode(scene: SceneSpec, goal, **options) -> Episode:
    """`run_episode` with the scripted baseline planner."""
    return run_episode(scene, goal, planner="scripted", **options)


def run_episode(scene: SceneSpec, goal, *, robot: Robot | None = None, planner: str = "tamp",
                perception: str = "stereo", instruction: str | None = None, perception_config=None,
                tamp_config: TampConfig | None = None, seed: int = 0,
                settings: PickPlaceSettings = PickPlaceSettings(), plan: Plan | None = None,
                progress=None, timeline: Timeline | None = None) -> Episode:
    """Build and settle the world, perceive and plan (unless `plan` is given), execute, check the goal atoms.

    Args:
        goal: the expected goal, (object, support) pairs over the scene's objects: what success is checked on;
            None (with an instruction): the grounded goal, in the true objects' names, is checked instead.
        planner: "tamp" (the particle planner, with `tamp_config` and `seed`) or "scripted" (the baseline: one
            top-down grasp per atom, with `settings`), each planning in what `perception` reports.
        perception: one of perception.perceive.MODES ("stereo" from the rendered pair; "known" the oracle).
        instruction: grounded into the goal the planner plans for; None plans the expected goal itself.
        progress: optional `progress(message: str)` called as each stage starts (the stages take seconds); if it
            has `advance(t, total)`, that is called during execution with the simulated time t of the plan's total
            [s] (tiptop_warp.progress.StageProgress).
        timeline: a fresh tiptop_warp.timeline.Timeline to record each stage's span in (None: a private one);
            its timings are the outcome's.
    """
    if planner not in PLANNERS:
        raise InputError(f"unknown planner {short(planner)}; planners: {', '.join(PLANNERS)}")
    if perception not in PERCEPTION_MODES:
        raise InputError(f"unknown perception mode {short(perception)}; modes: {', '.join(PERCEPTION_MODES)}")
    if goal is None and not instruction:
        raise InputError("an episode needs a goal to check, or an instruction to ground one from")
    goal = () if goal is None else goal
    # replaying a plan needs no goal; with an instruction and no goal, success is checked on the grounded one
    atoms = check_goal(scene, goal) if len(goal) or (plan is None and not instruction) else ()
    robot = robot or load_robot("franka_panda")
    say = progress or (lambda message: None)
    timeline = Timeline() if timeline is None else timeline
    outcome, timings, recording = Outcome(atoms), timeline.timings, Recording()
    if plan is None and perception != "known":
        scene = capture_scene(scene, robot)  # photographed from there
    say(f"building and settling the scene ({len(scene.objects)} objects)")
    timeline.begin("sim setup")
    world = SimWorld(scene, robot.config)
    world.settle(0.5)
    timeline.end("sim_setup_s")
    report, seen, stage = None, None, "perception"
    if plan is None:
        try:
            timeline.begin("perception")
            say(f"perceiving the scene ({perception})")
            seen = perceive_world(scene, world, robot, perception, instruction or "", perception_config)
            timeline.end("perception_s")
            outcome.perception = seen.report.to_dict() | {"perceived": list(seen.scene.names)}
            stage = timeline.begin("grounding")
            grounded, outcome.grounded = ground_goal(seen, instruction, atoms)
            if not atoms:
                atoms = outcome.goal = check_goal(scene, outcome.grounded)
            timeline.end("grounding_s")
            stage = timeline.begin("planning")
            say(f"planning {len(grounded)} goal atom(s) with the {planner} planner")
            plan = _plan(planner, robot, seen, world.q(), grounded, instruction, tamp_config, seed, settings)
            timeline.end("planning_s")
        except TiptopError as e:
            outcome.failure_stage, outcome.failure_reason = stage, str(e)
    if plan is not None and not outcome.failure_stage:
        try:
            timeline.begin("execution")
            say(f"executing the plan in simulation ({plan.duration:.1f} s of motion, {len(plan.steps)} steps)")
            controller = ImpedanceController.from_config(robot.config)
            # desired states interpolated between plan samples may overshoot a limit by a hair: FK them anyway
            tcp_fk = functools.partial(robot.tcp_pose, check_limits=False)
            tick = getattr(progress, "advance", None)

            def on_cycle(tt: float) -> None:
                recording.sample(world, tt)
                if tick is not None:
                    tick(tt, plan.duration)

            report = execute_plan(plan, world, controller, tcp_fk, on_cycle=on_cycle)
            # the goal is judged on the scene at rest: a released ball may still roll, a tall can rock
            world.come_to_rest(world.q(), max_seconds=REST_WAIT,
                               on_step=lambda tt: recording.sample(world, report.duration + tt))
            timeline.end("execution_wall_s")
            outcome.tracking = report.summary()
        except TiptopError as e:
            outcome.failure_stage, outcome.failure_reason = "execution", str(e)
    outcome.satisfied = tuple(on(world, a.obj, a.support) for a in atoms)
    outcome.displacement = {n: displacement(world, n) for n in world.objects}
    outcome.timings = timings
    return Episode(scene, plan, report, outcome, recording, seen)
