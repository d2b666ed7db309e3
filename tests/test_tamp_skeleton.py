"""Plan skeletons: every returned skeleton is replayed by an independent checker on the abstract state the test
declares (what rests on what, from the builder's `on=`), which asserts each precondition and the goal at the end.
"""

import itertools

import numpy as np
import pytest

from tiptop_warp.planning.tamp.footprints import convex_hull_2d, grasp_neighbours, polygon_gap, support_region
from tiptop_warp.planning.tamp.skeleton import PickPlace, Skeleton, SkeletonError, initial_supports, plan_skeletons
from tiptop_warp.scene import SceneBuilder
from tiptop_warp.types import GoalAtom

BLOCK = (0.04, 0.04, 0.04)


def check(skeleton: Skeleton, on: dict, static: set, goal, *, twice: bool = False) -> None:
    """Replay `skeleton` on the abstract state `on` (object -> support) and assert every precondition."""
    on, moves = dict(on), skeleton.moves
    assert skeleton.actions() == tuple(a for m in moves for a in (
        "MoveFree", f"Pick({m.obj})", f"MoveHolding({m.obj})", f"Place({m.obj}, {m.support})"))
    for k, m in enumerate(moves):
        assert m.obj not in static, f"{m.obj} is fixed"
        assert m.obj not in on.values(), f"{m.obj} is picked with something on it"
        assert m.support != m.obj
        later = {n.obj for n in moves[k + 1:]}
        assert m.support not in later, f"{m.obj} goes on {m.support}, which moves later"
        if m.purpose == "clear":
            assert m.support == "table"
        on[m.obj] = m.support
    counts = {o: sum(m.obj == o for m in moves) for o in on}
    assert max(counts.values(), default=0) <= (2 if twice else 1)
    for a in goal:
        assert on[a.obj] == a.support, f"{a} does not hold at the end"
    goal_objs = {a.obj for a in goal}
    assert all((m.purpose == "goal") == (m.obj in goal_objs and m is moves[max(
        i for i, n in enumerate(moves) if n.obj == m.obj)]) for m in moves)


def supports_of(scene) -> dict:
    return {o.name: "table" for o in scene.objects}


def test_the_checker_rejects_a_wrong_order():
    on = {"a": "table", "b": "table", "c": "table"}
    goal = (GoalAtom("a", "b"), GoalAtom("b", "c"))
    check(Skeleton((PickPlace("b", "c"), PickPlace("a", "b"))), on, set(), goal)
    with pytest.raises(AssertionError):
        check(Skeleton((PickPlace("a", "b"), PickPlace("b", "c"))), on, set(), goal)


def test_single_goal_is_one_move_of_four_actions():
    scene = (SceneBuilder().add_box("a", size=BLOCK, xy=(0.5, -0.2))
             .add_tray("tray", xy=(0.6, 0.25)).build())
    goal = (GoalAtom("a", "tray"),)
    out = plan_skeletons(scene, goal)
    assert out == [Skeleton((PickPlace("a", "tray"),))]
    assert out[0].actions() == ("MoveFree", "Pick(a)", "MoveHolding(a)", "Place(a, tray)")
    check(out[0], {"a": "table", "tray": "table"}, {"tray"}, goal)


def test_two_goals_give_both_orders_file_order_first():
    scene = (SceneBuilder().add_box("a", size=BLOCK, xy=(0.5, -0.3)).add_box("b", size=BLOCK, xy=(0.5, -0.1))
             .add_tray("t1", xy=(0.7, 0.2)).add_tray("t2", xy=(0.45, 0.25)).build())
    goal = (GoalAtom("b", "t1"), GoalAtom("a", "t2"))
    out = plan_skeletons(scene, goal)
    assert [tuple(m.obj for m in s.moves) for s in out] == [("b", "a"), ("a", "b")]
    for s in out:
        check(s, supports_of(scene), {"t1", "t2"}, goal)


def test_stack_goes_bottom_first():
    scene = (SceneBuilder().add_box("a", size=BLOCK, xy=(0.5, -0.3)).add_box("b", size=BLOCK, xy=(0.5, 0.0))
             .add_box("c", size=BLOCK, xy=(0.5, 0.3)).build())
    goal = (GoalAtom("a", "b"), GoalAtom("b", "c"))
    out = plan_skeletons(scene, goal)
    assert out[0] == Skeleton((PickPlace("b", "c"), PickPlace("a", "b")))
    for s in out:
        check(s, supports_of(scene), set(), goal)
        assert [m.obj for m in s.moves if m.purpose == "goal"] == ["b", "a"]


def test_a_block_with_another_on_top_moves_the_top_one_first():
    scene = (SceneBuilder().add_box("bottom", size=BLOCK, xy=(0.5, -0.2)).add_box("top", size=BLOCK, xy=(0.5, -0.2),
                                                                                   on="bottom")
             .add_tray("tray", xy=(0.6, 0.25)).build())
    goal = (GoalAtom("bottom", "tray"),)
    on = {"bottom": "table", "top": "bottom", "tray": "table"}
    assert initial_supports(scene) == on
    out = plan_skeletons(scene, goal)
    assert out[0] == Skeleton((PickPlace("top", "table", "clear"), PickPlace("bottom", "tray")))
    assert str(out[0]) == "clear(top, table); Place(bottom, tray)" and str(Skeleton()) == "nothing to do"
    for s in out:
        check(s, on, {"tray"}, goal)


def test_undoing_a_stack_moves_an_object_twice_only_when_needed():
    scene = (SceneBuilder().add_box("b", size=BLOCK, xy=(0.5, -0.2)).add_box("a", size=BLOCK, xy=(0.5, -0.2), on="b")
             .add_box("c", size=BLOCK, xy=(0.5, 0.2)).build())
    goal = (GoalAtom("a", "b"), GoalAtom("b", "c"))  # On(a, b) holds already, but b must move
    on = {"b": "table", "a": "b", "c": "table"}
    out = plan_skeletons(scene, goal)
    assert out[0] == Skeleton((PickPlace("a", "table", "clear"), PickPlace("b", "c"), PickPlace("a", "b")))
    for s in out:
        check(s, on, set(), goal, twice=True)


def region_scene(occupant_xy):
    b = (SceneBuilder().add_box("square", size=(0.3, 0.3, 0.01), xy=(0.6, 0.2), static=True)
         .add_box("a", size=BLOCK, xy=(0.5, -0.3)))
    if occupant_xy is not None:
        b.add_box("occupant", size=BLOCK, xy=occupant_xy, on="square")
    return b.add_box("far", size=BLOCK, xy=(0.8, -0.35)).build()


def test_an_occupied_region_gives_a_cleared_skeleton_after_the_direct_one():
    scene = region_scene((0.62, 0.18))
    goal = (GoalAtom("a", "square"),)
    out = plan_skeletons(scene, goal)
    assert out[0] == Skeleton((PickPlace("a", "square"),))
    cleared = [s for s in out if s.clear_moves]
    assert cleared and {m.obj for s in cleared for m in s.moves if m.purpose == "clear"} == {"occupant"}
    assert out.index(cleared[0]) > 0 and all(s.clear_moves == 0 for s in out[:out.index(cleared[0])])
    on = {"square": "table", "a": "table", "occupant": "square", "far": "table"}
    assert initial_supports(scene) == on
    for s in out:
        check(s, on, {"square"}, goal)
    assert plan_skeletons(region_scene(None), goal) == [out[0]]  # nothing to clear in an empty region


def test_a_blocked_grasp_gives_clear_moves_for_the_neighbours_only():
    scene = (SceneBuilder().add_box("target", size=(0.05, 0.05, 0.1), xy=(0.55, -0.1))
             .add_cylinder("left", radius=0.03, height=0.12, xy=(0.55, -0.1 - 0.025 - 0.03 - 0.015))
             .add_box("right", size=BLOCK, xy=(0.55 + 0.025 + 0.02 + 0.02, -0.1), yaw=0.4)
             .add_box("far", size=BLOCK, xy=(0.55, 0.15)).add_tray("tray", xy=(0.75, 0.3)).build())
    goal = (GoalAtom("target", "tray"),)
    out = plan_skeletons(scene, goal)
    assert out[0] == Skeleton((PickPlace("target", "tray"),))
    cleared = [tuple(m.obj for m in s.moves if m.purpose == "clear") for s in out]
    assert cleared == [(), ("left",), ("right",), ("left", "right"), ("right", "left")]
    for s in out:
        check(s, supports_of(scene), {"tray"}, goal)
        assert s.moves[-1] == PickPlace("target", "tray")
    assert len(plan_skeletons(scene, goal, max_clear_moves=1)) == 3


def test_a_satisfied_goal_is_the_empty_skeleton():
    scene = SceneBuilder().add_box("a", size=BLOCK, xy=(0.5, 0.0)).add_tray("tray", xy=(0.6, 0.3)).build()
    out = plan_skeletons(scene, (GoalAtom("a", "table"),))
    assert out == [Skeleton()] and out[0].actions() == ()


def four_blocks():
    b = SceneBuilder().add_box("square", size=(0.3, 0.3, 0.01), xy=(0.65, 0.25), static=True)
    for k in range(4):
        b.add_box(f"b{k}", size=BLOCK, xy=(0.45 + 0.12 * k, -0.3))
    return b.build()


def test_cap_respected_and_results_deterministic():
    scene = four_blocks()
    goal = tuple(GoalAtom(f"b{k}", "square") for k in range(4))
    full = plan_skeletons(scene, goal, max_skeletons=100)
    assert [tuple(m.obj for m in s.moves) for s in full] == list(itertools.permutations(["b0", "b1", "b2", "b3"]))
    capped = plan_skeletons(scene, goal, max_skeletons=5)
    assert capped == full[:5] == plan_skeletons(scene, goal, max_skeletons=5)
    for s in full:
        check(s, supports_of(scene), {"square"}, goal)


def test_named_errors():
    scene = (SceneBuilder().add_box("a", size=BLOCK, xy=(0.5, -0.2)).add_box("b", size=BLOCK, xy=(0.5, 0.2))
             .add_box("wall", size=(0.05, 0.2, 0.1), xy=(0.8, 0.0), static=True).add_sphere("ball", radius=0.02,
                                                                                            xy=(0.7, -0.3)).build())
    for goal, words in [((GoalAtom("ghost", "table"),), "ghost"), ((GoalAtom("a", "ghost"),), "ghost"),
                        ((GoalAtom("a", "b"), GoalAtom("b", "a")), "cycle"), ((GoalAtom("wall", "a"),), "fixed"),
                        ((GoalAtom("a", "a"),), "on itself"), ((GoalAtom("a", "ball"),), "sphere"),
                        ((GoalAtom("a", "b"), GoalAtom("a", "table")), "two supports")]:
        with pytest.raises(SkeletonError, match=words):
            plan_skeletons(scene, goal)
    for bad in ["a", [("a",)], [["a", 3]], ["ab"]]:
        with pytest.raises(SkeletonError, match="goal"):
            plan_skeletons(scene, bad)
    with pytest.raises(SkeletonError, match="max_skeletons"):
        plan_skeletons(scene, (GoalAtom("a", "b"),), max_skeletons=0)
    with pytest.raises(ValueError, match="purpose"):
        PickPlace("a", "b", "tidy")


def test_no_skeleton_within_the_clear_budget_is_a_named_error():
    scene = (SceneBuilder().add_box("bottom", size=BLOCK, xy=(0.5, -0.2))
             .add_box("mid", size=BLOCK, xy=(0.5, -0.2), on="bottom")
             .add_box("top", size=BLOCK, xy=(0.5, -0.2), on="mid")
             .add_tray("tray", xy=(0.6, 0.25)).build())
    goal = (GoalAtom("bottom", "tray"),)
    with pytest.raises(SkeletonError, match="at most 1 clear"):
        plan_skeletons(scene, goal, max_clear_moves=1)
    out = plan_skeletons(scene, goal)
    assert out[0].moves == (PickPlace("top", "table", "clear"), PickPlace("mid", "table", "clear"),
                            PickPlace("bottom", "tray"))


def test_polygon_gap_matches_dense_boundary_samples():
    rng = np.random.default_rng(3)
    gaps = []
    for _ in range(30):
        P = convex_hull_2d(rng.normal(size=(7, 2)) * 0.05)
        Q = convex_hull_2d(rng.normal(size=(7, 2)) * 0.05 + rng.uniform(-0.12, 0.12, 2))

        def boundary(poly):
            t = np.linspace(0, 1, 120)[:, None]
            return np.concatenate([poly[i] + t * (poly[(i + 1) % len(poly)] - poly[i]) for i in range(len(poly))])

        bp, bq = boundary(P), boundary(Q)
        sampled = np.linalg.norm(bp[:, None] - bq[None], axis=2).min()
        gap = polygon_gap(P, Q)
        gaps.append(gap)
        if gap > 0:
            assert gap <= sampled + 1e-12 and sampled - gap < 1e-3
        else:  # overlapping convex polygons: their boundaries cross, or one holds a vertex of the other
            assert sampled < 1e-3 or inside(P[0], Q) or inside(Q[0], P)
    assert 5 < sum(g > 0 for g in gaps) < 28  # both branches are exercised


def inside(p, poly):
    edges = np.roll(poly, -1, axis=0) - poly
    return bool(np.all(edges[:, 0] * (p[1] - poly[:, 1]) - edges[:, 1] * (p[0] - poly[:, 0]) >= 0))


def test_a_neighbour_is_cleared_only_before_the_move_it_blocks():
    scene = (SceneBuilder().add_box("g0", size=BLOCK, xy=(0.5, -0.3)).add_box("n", size=BLOCK, xy=(0.5, -0.24))
             .add_box("g1", size=BLOCK, xy=(0.8, -0.3)).add_tray("tray", xy=(0.6, 0.25)).build())
    goal = (GoalAtom("g0", "tray"), GoalAtom("g1", "tray"))
    out = plan_skeletons(scene, goal)
    assert [s.clear_moves for s in out] == [0, 0, 1, 1, 1]
    for s in out:
        check(s, supports_of(scene), {"tray"}, goal)
        objs = [m.obj for m in s.moves]
        assert "n" not in objs or objs.index("n") < objs.index("g0")


def shortest_by_brute_force(on: dict, static: set, goal: dict, max_clears: int):
    """(fewest clear moves, then fewest moves) over every valid move sequence, by breadth-first search over
    abstract states, any movable object going to its goal support or to the table; None if none reaches the goal.
    An object moves once, or twice where no sequence with single moves exists."""
    movable = sorted(o for o in on if o not in static)
    for limit in (1, 2):
        for clears in range(max_clears + 1):
            start = (tuple(sorted(on.items())), tuple(0 for _ in movable), frozenset(), 0)
            frontier, seen, depth = [start], {start}, 0
            while frontier:
                for state, *_ in frontier:
                    now = dict(state)
                    if all(now[o] == s for o, s in goal.items()):
                        return clears, depth
                nxt = []
                for state, counts, under, used in frontier:
                    now = dict(state)
                    for i, x in enumerate(movable):
                        if counts[i] == limit or x in now.values() or x in under:
                            continue
                        for s in {goal.get(x, "table"), "table"}:
                            is_clear = s == "table" and goal.get(x) != "table"
                            if s == x or (is_clear and used == clears):
                                continue
                            after = dict(now, **{x: s})
                            key = (tuple(sorted(after.items())), counts[:i] + (counts[i] + 1,) + counts[i + 1:],
                                   under | {s}, used + is_clear)
                            if key not in seen:
                                seen.add(key)
                                nxt.append(key)
                frontier, depth = nxt, depth + 1
    return None


def test_random_towers_agree_with_brute_force():
    rng = np.random.default_rng(11)
    tried = 0
    for _ in range(40):
        names = [f"b{k}" for k in range(int(rng.integers(2, 5)))]
        b, on, spots = SceneBuilder().add_tray("tray", xy=(0.45, 0.3), size=(0.25, 0.2, 0.02)), {"tray": "table"}, []
        for k, name in enumerate(names):
            below = [n for n in names[:k] if n not in on.values()] if rng.random() < 0.5 else []
            if below:
                under = below[int(rng.integers(len(below)))]
                b.add_box(name, size=BLOCK, xy=spots[names.index(under)], on=under)
                spots.append(spots[names.index(under)])
                on[name] = under
            else:
                spots.append((0.4 + 0.15 * (k % 3), -0.35 + 0.15 * (k // 3)))
                b.add_box(name, size=BLOCK, xy=spots[-1])
                on[name] = "table"
        scene = b.build()
        goal = {}
        for name in rng.permutation(names)[: int(rng.integers(1, len(names) + 1))]:
            goal[str(name)] = str(rng.choice(["table", "tray", *[n for n in names if n != name]]))
        atoms = tuple(GoalAtom(o, s) for o, s in goal.items())
        assert initial_supports(scene) == on
        try:
            out = plan_skeletons(scene, atoms, max_skeletons=8)
        except SkeletonError as err:
            if "cycle" in str(err):
                continue
            assert shortest_by_brute_force(on, {"tray"}, goal, 2) is None, (on, goal)
            continue
        tried += 1
        twice = any(sum(m.obj == o for m in s.moves) > 1 for s in out for o in names)
        for s in out:
            check(s, on, {"tray"}, atoms, twice=twice)
        assert (out[0].clear_moves, len(out[0].moves)) == shortest_by_brute_force(on, {"tray"}, goal, 2), (on, goal)
    assert tried >= 20


@pytest.mark.parametrize("gap,near", [(0.029, True), (0.031, False)])
def test_grasp_neighbours_by_exact_gap(gap, near):
    # a 4 cm block turned 45 degrees beside a 5 cm one: its corner is half a diagonal from its centre
    half_diagonal = 0.02 * np.sqrt(2)
    scene = (SceneBuilder().add_box("t", size=(0.05, 0.05, 0.08), xy=(0.5, 0.0))
             .add_box("turned", size=BLOCK, xy=(0.5 + 0.025 + gap + half_diagonal, 0.0), yaw=np.pi / 4)
             .add_box("square_on", size=BLOCK, xy=(0.5, -0.025 - gap - 0.02))
             .add_box("shelf", size=(0.1, 0.1, 0.01), xy=(0.5, 0.1), z=0.3, static=True).build())
    assert sorted(grasp_neighbours(scene, "t")) == (["square_on", "turned"] if near else [])
    assert "shelf" not in grasp_neighbours(scene, "t", near=1.0)  # above it, not beside it
    assert initial_supports(scene)["shelf"] == ""


def test_support_region_of_a_turned_tray_and_a_cylinder():
    yaw, size = 0.3, (0.2, 0.15, 0.02)
    scene = (SceneBuilder().add_tray("tray", xy=(0.5, 0.1), size=size, yaw=yaw)
             .add_cylinder("can", radius=0.03, height=0.1, xy=(0.5, -0.25)).build())
    region, z = support_region(scene.object("tray"))
    half = 0.5 * np.asarray(size[:2]) - 0.006  # inside the 6 mm rim
    c, s = np.cos(yaw), np.sin(yaw)
    corners = np.array([[sx * half[0], sy * half[1]] for sx in (-1, 1) for sy in (-1, 1)]) @ [[c, s], [-s, c]]
    assert len(region) == 4 and z == pytest.approx(0.006)
    assert np.abs(np.sort(region, axis=0) - np.sort(corners + (0.5, 0.1), axis=0)).max() < 1e-12
    disc, top = support_region(scene.object("can"))
    assert top == pytest.approx(0.1) and len(disc) == 24
    mids = 0.5 * (disc + np.roll(disc, -1, axis=0))  # the 24-gon holds the disc: its edges touch the circle
    assert np.linalg.norm(mids - (0.5, -0.25), axis=1) == pytest.approx(np.full(24, 0.03))
