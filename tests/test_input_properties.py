"""Property tests (hypothesis): arbitrary input to the loaders and the scene builder either loads into something
valid or raises a TiptopError naming the problem; never another exception, never a hang (a deadline per
example). The surfaces and their strategies are in input_surfaces.py; benchmarks/fuzz_inputs.py counts the
outcomes over many more examples."""

import input_surfaces as surfaces
import pytest
from hypothesis import HealthCheck, given, settings

PROPERTY = settings(max_examples=150, deadline=2000, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


@pytest.mark.parametrize("surface", list(surfaces.SURFACES))
def test_arbitrary_input_loads_or_raises_a_named_error(surface, robot_cpu):
    strategy, feed = surfaces.SURFACES[surface]

    @PROPERTY
    @given(strategy)
    def check(value):
        assert surfaces.outcome(feed, value, robot_cpu) in ("valid", "named error"), repr(value)[:300]

    check()


@PROPERTY
@given(content=surfaces.plan_file_inputs)
def test_arbitrary_plan_files_load_or_raise_a_named_error(content, robot_cpu, tmp_path):
    feed = lambda c, robot: surfaces.feed_plan_file(c, robot, str(tmp_path))  # noqa: E731
    assert surfaces.outcome(feed, content, robot_cpu) in ("valid", "named error"), content[:200]


def test_the_valid_seeds_are_valid(robot_cpu):
    """The documents the mutations start from load (so a mutation that breaks them is what is being tested)."""
    surfaces.feed_plan(surfaces.VALID_PLAN, robot_cpu)
    surfaces.feed_scene(surfaces.VALID_SCENE, robot_cpu)
    surfaces.feed_request(surfaces.VALID_REQUEST, robot_cpu)
    surfaces.feed_builder(("box", "obj", {"xy": (0.5, 0.0), "size": (0.04, 0.04, 0.04)}), robot_cpu)
    surfaces.feed_problem(surfaces.VALID_PROBLEM, robot_cpu)
    surfaces.feed_problem_text(repr(surfaces.VALID_PROBLEM) + "\n", robot_cpu)
