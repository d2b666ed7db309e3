"""Scripted pick-and-place with collision-free free-space moves: a wall between the block and the tray
blocks the straight joint-space carry; the planned carry clears it (checked independently on the samples)."""

import pytest

from tiptop_warp.pipeline import observed_scene, planning_world
from tiptop_warp.planning.scripted import scripted_plan
from tiptop_warp.sim import SceneBuilder, SimWorld
from tiptop_warp.types import GoalAtom


@pytest.fixture(scope="module")
def walled(robot_cpu):
    scene = (SceneBuilder()
             .add_box("block", size=(0.04, 0.045, 0.05), xy=(0.5, -0.15), mass=0.08)
             .add_box("wall", size=(0.30, 0.03, 0.40), xy=(0.5, 0.04), static=True)
             .add_tray("tray", xy=(0.5, 0.24))
             .build())
    world = SimWorld(scene, robot_cpu.config)
    world.settle(0.3)
    return scene, world


def carry_clearance(robot, scene, world, plan):
    obstacles = planning_world(scene, {n: world.object_pose(n) for n in world.objects}).without_object("block")
    carry = next(s for s in plan.trajectories if s.label == "carry")
    _, clearance = robot.world_collision(carry.positions, obstacles.collision_world())
    return clearance.min()


def test_carry_goes_around_the_wall(robot_cpu, walled):
    scene, world = walled
    goal = (GoalAtom("block", "tray"),)
    known = observed_scene(scene, world)
    straight = scripted_plan(robot_cpu, known, world.q(), goal, collision_free=False)
    assert carry_clearance(robot_cpu, scene, world, straight) < 0, "the test needs a blocked straight carry"
    planned = scripted_plan(robot_cpu, known, world.q(), goal)
    assert carry_clearance(robot_cpu, scene, world, planned) > 0
    labels = [s.label for s in planned.steps]
    assert labels == ["approach", "descend", "grasp", "lift", "carry", "lower", "release", "retreat"]
