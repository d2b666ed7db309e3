"""`tiptop-warp motion-bench` on a few problems of benchmarks/motion_problems."""

import json
import os

import pytest

from tiptop_warp.cli import main
from tiptop_warp.errors import InputError
from tiptop_warp.planning.motion import registry
from tiptop_warp.planning.motion.bench import find_problems

PROBLEMS = os.path.join(os.path.dirname(__file__), "..", "benchmarks", "motion_problems")


def test_problem_set_is_complete():
    """The shipped set: every family of the generator, with the counts it documents, and every file present."""
    import collections
    import sys

    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "benchmarks"))
    from generate_motion_problems import COUNTS

    problems = find_problems(PROBLEMS)
    assert len(problems) >= 100
    assert collections.Counter(p["name"].split("/")[0] for p in problems) == COUNTS
    assert all(os.path.exists(p["scene"]) and os.path.exists(p["request"]) for p in problems)
    size = sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(PROBLEMS) for f in fs)
    assert size < 2_000_000


def test_motion_bench_cli(tmp_path, capsys):
    out = tmp_path / "bench.json"
    assert main(["motion-bench", PROBLEMS, "--limit", "3", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    assert "3/3 solved (100.0 %)" in text and "time per timed trajectory" in text and "max jerk" in text
    assert "world setup [ms]" in text and "collision-checker passes per query" in text
    result = json.loads(out.read_text())
    assert result["total"]["success_rate"] == 1.0 and len(result["problems"]) == 3
    fam = result["families"]  # the first three problems of the index are table_pick/0001 .. 0003
    assert list(fam) == ["table_pick"] and fam["table_pick"]["problems"] == fam["table_pick"]["solved"] == 3
    assert fam["table_pick"]["median_total_time"] == pytest.approx(result["total"]["total_time"]["median"])
    assert result["total"]["world_setup_time"]["median"] > 0
    for p in result["problems"]:
        assert p["success"] and p["start_error"] < 1e-6 and p["goal_error"] < 1e-6
        assert 0 < p["world_setup_time"] < p["wall_time"] and p["total_time"] < p["wall_time"]
        assert p["checker_transfers"] == 2 * p["checker_launches"] > 0
        assert p["max_jerk_ratio"] <= 1.001 and p["max_acceleration_ratio"] <= 1.001 and p["min_clearance"] > 0
        stages = [p[k] for k in ("stage_endpoints_time", "stage_planner_time", "stage_shortcut_time",
                                 "stage_timing_validation_time")]
        assert min(stages) >= 0 and sum(stages) <= p["total_time"] + 1e-9  # the stages add up to at most the total
        assert p["stage_timing_validation_time"] == pytest.approx(p["timing_time"], abs=2e-3)


def test_motion_bench_says_when_trajopt_is_missing(monkeypatch, capsys):
    monkeypatch.setattr(registry, "_PLANNERS", {k: v for k, v in registry._PLANNERS.items() if k != "trajopt"})
    monkeypatch.setattr(registry, "_LAZY", {"trajopt": ("tiptop_warp.planning.motion.no_such_module", "plan")})
    assert main(["motion-bench", PROBLEMS, "--planner", "trajopt", "--limit", "1"]) == 2
    err = capsys.readouterr().err
    assert "planner 'trajopt' is not available" in err


def test_find_problems_without_index(tmp_path):
    with pytest.raises(Exception, match="no problems"):
        find_problems(str(tmp_path))
    (tmp_path / "a").mkdir()
    for n in ("scene0007.yaml", "request0007.yaml"):
        (tmp_path / "a" / n).write_text("{}")
    (p,) = find_problems(str(tmp_path))
    assert p["name"] == os.path.join("a", "0007")


def test_motion_bench_passes_planner_options(tmp_path, capsys):
    """--option values reach the planner: trajopt with iterations=5 and check_every=5 runs 5 iterations a round."""
    out = tmp_path / "bench.json"
    assert main(["motion-bench", PROBLEMS, "--planner", "trajopt", "--limit", "2", "--json", str(out),
                 "--option", "iterations=5", "--option", "check_every=5", "--option", "straight_line_first=false"]) == 0
    assert "iterations=5" in capsys.readouterr().out
    result = json.loads(out.read_text())
    assert result["settings"]["options"] == {"iterations": 5, "check_every": 5, "straight_line_first": False}
    for p in result["problems"]:
        assert p["success"] and p["planner_stats"]["iterations"] % 5 == 0


def test_motion_bench_validate_dense_checks_what_certified_trusts(tmp_path, capsys):
    """--validate dense checks the kernel rrtc's paths again (one more checker pass per problem than the default,
    which trusts their certification), with the same paths and clearances; the CLI's choices are plan_motion's."""
    from tiptop_warp.planning.motion.options import VALIDATE_MODES

    results = {}
    for mode in VALIDATE_MODES:
        out = tmp_path / f"{mode}.json"
        assert main(["motion-bench", PROBLEMS, "--planner", "rrtc", "--limit", "3", "--json", str(out),
                     "--validate", mode]) == 0
        results[mode] = json.loads(out.read_text())
    assert "validate=dense" in capsys.readouterr().out
    for cert, dense in zip(results["certified"]["problems"], results["dense"]["problems"]):
        assert cert["success"] and dense["success"]
        assert dense["checker_launches"] == cert["checker_launches"] + 1
        assert cert["path_length"] == dense["path_length"] and cert["min_clearance"] == dense["min_clearance"]
    assert results["dense"]["settings"]["validate"] == "dense"


@pytest.mark.parametrize("planner,option,message", [
    ("rrtc", "rnage=0.3", "planner 'rrtc' has no option 'rnage'; its options: certify, lanes, local, max_nodes, "
                          "pairs, range, shortcut, shortcut_gain, shortcut_on, sigma"),
    ("trajopt", "iteration=5", "planner 'trajopt' has no option 'iteration'"),
    ("auto", "bogus=1", "no planner that 'auto' tries"),
    ("rrtc", "range", "--option wants NAME=VALUE, got 'range'"),
])
def test_motion_bench_rejects_unknown_options(capsys, planner, option, message):
    assert main(["motion-bench", PROBLEMS, "--planner", planner, "--limit", "1", "--option", option]) == 2
    assert message in capsys.readouterr().err


def test_by_family_counts_failures_and_times_only_solved():
    from tiptop_warp.planning.motion.bench import by_family

    recs = [{"name": "shelf/0001", "success": True, "total_time": 0.01},
            {"name": "shelf/0002", "success": False},
            {"name": "shelf/0003", "success": True, "total_time": 0.03},
            {"name": "cage/0001", "success": False, "error": "GoalInCollisionError"}]
    fam = by_family(recs)
    assert fam["shelf"] == {"problems": 3, "solved": 2, "invalid_endpoints": 0,
                            "median_total_time": pytest.approx(0.02), "p95_total_time": pytest.approx(0.029)}
    assert fam["cage"] == {"problems": 1, "solved": 0, "invalid_endpoints": 1, "median_total_time": None,
                           "p95_total_time": None}


def test_summary_counts_invalid_endpoints_apart():
    """A goal in collision or outside the limits makes the problem invalid, not the planner's failure."""
    from tiptop_warp.planning.motion.bench import STAGE_KEYS, summarize

    SUMMARY_KEYS = ("world_setup_time", "planning_time", "timing_time", "total_time", "path_length", "tcp_path_length",
                    "min_clearance", "duration", "max_jerk", "max_jerk_ratio", "max_acceleration_ratio",
                    "max_velocity_ratio", "checker_launches", "checker_transfers", *STAGE_KEYS)

    recs = [{"name": "a/1", "success": True, **{k: 0.01 for k in SUMMARY_KEYS}},
            {"name": "a/2", "success": False, "error": "NoPathError"},
            {"name": "a/3", "success": False, "error": "JointLimitError"},
            {"name": "a/4", "success": False, "error": "StartInCollisionError"}]
    t = summarize(recs)
    assert (t["solved"], t["invalid_endpoints"]) == (1, 2)
    assert t["success_rate"] == pytest.approx(0.25) and t["success_rate_valid"] == pytest.approx(0.5)


@pytest.mark.parametrize("content,words", [
    (b"problems: [", "cannot read it"),
    (b"\xff\xfe\x00binary", "cannot read it"),
    (b"- just a list", "a non-empty list under 'problems'"),
    (b"problems: []", "a non-empty list"),
    (b"problems: [{name: a, scene: s.yaml}]", "problem 0 needs name, scene and request"),
    (b"problems: [{name: a, scene: s.yaml, request: 3}]", "problem 0 needs"),
])
def test_malformed_index_is_a_named_error(tmp_path, content, words):
    (tmp_path / "index.yaml").write_bytes(content)
    with pytest.raises(InputError, match=words) as e:
        find_problems(str(tmp_path))
    assert "index.yaml" in str(e.value)


def test_problem_folder_that_is_missing_or_a_file(tmp_path, capsys):
    with pytest.raises(InputError, match="no folder"):
        find_problems(str(tmp_path / "missing"))
    (tmp_path / "f.yaml").write_text("{}")
    with pytest.raises(InputError, match="is not a folder"):
        find_problems(str(tmp_path / "f.yaml"))
    assert main(["motion-bench", str(tmp_path / "missing")]) == 2
    assert "no folder" in capsys.readouterr().err


def test_one_bad_problem_does_not_stop_the_benchmark(tmp_path):
    """A published-layout folder (no index) where one scene is binary junk: that problem is recorded as failed
    with the loader's named error, and the next one is still planned."""
    import shutil

    from tiptop_warp.planning.motion.bench import run_bench

    family = tmp_path / "table_pick"
    family.mkdir()
    for k, name in (("0001", "0001"), ("0002", "0002")):
        shutil.copy(os.path.join(PROBLEMS, "table_pick", f"scene{name}.yaml"), family / f"scene{k}.yaml")
        shutil.copy(os.path.join(PROBLEMS, "table_pick", f"request{name}.yaml"), family / f"request{k}.yaml")
    (family / "scene0001.yaml").write_bytes(b"\xff\xfe\x00\x01 not yaml")
    result = run_bench(str(tmp_path), planner="rrtc")
    by_name = {r["name"]: r for r in result["problems"]}
    assert not by_name["table_pick/0001"]["success"]
    assert by_name["table_pick/0001"]["error"] == "MoveItFormatError"
    assert "not a text file" in by_name["table_pick/0001"]["message"]
    assert by_name["table_pick/0002"]["success"]


def test_replay_refuses_a_10000_s_plan_before_building_a_scene(tmp_path, monkeypatch):
    """The plan that hung `tiptop-warp replay` (dt 10000 s on two samples) is refused by its limits check;
    nothing is simulated (the episode runner would fail the test if it were reached)."""
    import tiptop_warp.pipeline as pipeline
    from tiptop_warp.errors import PlanFormatError
    from tiptop_warp.scenario import replay_plan

    q = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    path = tmp_path / "long.json"
    path.write_text(json.dumps({"version": "1.0.0", "q_init": q, "steps": [
        {"type": "trajectory", "label": "wait", "dt": 10000, "positions": [q, q], "velocities": [[0] * 7] * 2}]}))
    monkeypatch.setattr(pipeline, "run_scripted_episode", lambda *a, **k: pytest.fail("a scene was simulated"))
    with pytest.raises(PlanFormatError, match="lasts 1e\\+04 s"):
        replay_plan(str(path))
    assert main(["replay", str(path)]) == 2
