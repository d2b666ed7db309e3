"""Plan skeletons: the task layer of the particle planner.

A skeleton is a sequence of pick-and-place moves, MoveFree / Pick(a) / MoveHolding(a) / Place(a, s) each,
with every continuous parameter (grasp, configurations, placement pose) left unbound for the particles to
fill in, as cuTAMP (Shen et al., RSS 2025, section IV) enumerates them breadth first from an abstract
state: what rests on what. Preconditions: only movable objects are picked, and only with nothing resting on
them; nothing is placed on an object that will move later in the same skeleton (so On(a, b), On(b, c) puts
b on c first). Each object moves once, except that when no skeleton exists that way a goal object may first
go to the table (undoing a stack) before its goal move.

Skeletons come in tiers by their number of "clear" moves (a non-goal object moved to the table, out of the
way; see footprints.clear_candidates): all direct skeletons first, then those with one clear move, then two;
within a tier shortest first, and within a length clear moves before goal moves and goal atoms in the order
given: the order the planner tries them in.
"""

from __future__ import annotations

import collections
import dataclasses

from tiptop_warp.errors import short
from tiptop_warp.planning.tamp.footprints import TABLE, clear_candidates, initial_supports
from tiptop_warp.planning.tamp.goal import GoalError, check_goal
from tiptop_warp.scene import SceneSpec
from tiptop_warp.types import GoalAtom

__all__ = ["PickPlace", "Skeleton", "SkeletonError", "initial_supports", "plan_skeletons"]
PURPOSES = ("goal", "clear")


class SkeletonError(GoalError):
    """No plan skeleton can reach the goal: it names a missing or fixed object, a cycle, or why search failed."""


@dataclasses.dataclass(frozen=True)
class PickPlace:
    """Pick `obj` and place it on `support` ("table" or an object's name).

    Attributes:
        purpose: "goal" (the move achieves obj's goal atom) or "clear" (it moves obj out of the way, to the table).
    """

    obj: str
    support: str
    purpose: str = "goal"

    def __post_init__(self):
        if self.purpose not in PURPOSES:
            raise SkeletonError(f"a move's purpose is one of {PURPOSES}, got {short(self.purpose)}")

    def actions(self) -> tuple[str, ...]:
        """The four abstract actions of this move."""
        return ("MoveFree", f"Pick({self.obj})", f"MoveHolding({self.obj})", f"Place({self.obj}, {self.support})")


@dataclasses.dataclass(frozen=True)
class Skeleton:
    """A plan skeleton: pick-and-place moves in execution order (empty when the goal already holds)."""

    moves: tuple[PickPlace, ...] = ()

    def actions(self) -> tuple[str, ...]:
        """MoveFree, Pick(a), MoveHolding(a), Place(a, s) for each move, in order."""
        return tuple(a for m in self.moves for a in m.actions())

    def __str__(self) -> str:
        """One line for reports: "clear(c, table); Place(a, tray)", or "nothing to do"."""
        return "; ".join(f"{'clear' if m.purpose == 'clear' else 'Place'}({m.obj}, {m.support})" for m in self.moves
                         ) or "nothing to do"

    @property
    def clear_moves(self) -> int:
        """How many moves only clear the way."""
        return sum(m.purpose == "clear" for m in self.moves)


def _applicable(move: PickPlace, on: dict[str, str], goal: dict[str, str], moved: set, under: set,
                serves: dict[str, frozenset[str]]) -> bool:
    """Preconditions of `move` in the abstract state `on` (obj -> support), given the objects `moved` so far
    ((obj, purpose) pairs), those `under` something placed earlier in this skeleton, and for each clear
    candidate the goal objects it `serves` (a clear move after all of their goal moves is no use)."""
    x, s = move.obj, move.support
    if (x, move.purpose) in moved or (x, "goal") in moved or x in under or x in on.values():
        return False  # moved already for this purpose, or done; a placement on it would be undone; not clear
    if move.purpose == "goal":
        return on[x] != s and (s == TABLE or s not in goal or on[s] == goal[s])
    return x not in serves or any((g, "goal") not in moved for g in serves[x])


def _search(moves: list[PickPlace], on0: dict[str, str], goal: dict[str, str], serves: dict, clears: int,
            want: int) -> list:
    """Breadth first over sequences of `moves` with exactly `clears` clear moves, until `want` reach the goal."""
    found: list[Skeleton] = []
    queue = collections.deque([((), dict(on0), frozenset(), frozenset())])
    while queue and len(found) < want:
        seq, on, moved, under = queue.popleft()
        if all(on[o] == s for o, s in goal.items()):
            if sum(m.purpose == "clear" for m in seq) == clears:
                found.append(Skeleton(seq))
            continue
        used = sum(m.purpose == "clear" for m in seq)
        for m in moves:
            if (m.purpose == "clear" and used == clears) or not _applicable(m, on, goal, moved, under, serves):
                continue
            after = dict(on)
            after[m.obj] = m.support
            queue.append((seq + (m,), after, moved | {(m.obj, m.purpose)}, under | {m.support}))
    return found


def plan_skeletons(scene: SceneSpec, goal: tuple[GoalAtom, ...], *, max_skeletons: int = 32,
                   max_clear_moves: int = 2) -> list[Skeleton]:
    """Plan skeletons that reach `goal` from the scene as given, in the order the planner should try them.

    Args:
        scene: the scene; its objects' resting relations are read with `initial_supports`.
        goal: On(obj, support) atoms (GoalAtom or (obj, support) pairs); atoms that hold already need no move.
        max_skeletons: at most this many skeletons are returned.
        max_clear_moves: at most this many clear moves per skeleton.

    Returns:
        skeletons: direct ones, then those with 1, 2... clear moves; each tier shortest first. [Skeleton()]
        when the goal holds already.

    Raises:
        SkeletonError: a goal names an unknown or fixed object, or a cycle of supports; or no skeleton exists
            within max_clear_moves (the message names the objects that could be cleared).
    """
    if isinstance(max_skeletons, bool) or not isinstance(max_skeletons, int) or max_skeletons < 1:
        raise SkeletonError(f"max_skeletons must be an int >= 1, got {short(max_skeletons)}")
    if isinstance(max_clear_moves, bool) or not isinstance(max_clear_moves, int) or max_clear_moves < 0:
        raise SkeletonError(f"max_clear_moves must be an int >= 0, got {short(max_clear_moves)}")
    on = initial_supports(scene)
    try:
        atoms = check_goal(scene, goal)
    except GoalError as e:  # the problem files' goal check, raised as the task layer's error
        raise SkeletonError(str(e), e.index) from None
    target = {a.obj: a.support for a in atoms}
    candidates = clear_candidates(scene, target, on)
    goal_moves = [PickPlace(a.obj, a.support) for a in atoms]
    for twice in (False, True):  # a goal object to the table before its goal move, only when nothing else works
        clearing = [*candidates, *(a.obj for a in atoms if twice and a.support != TABLE
                                   and not scene.object(a.obj).static)]
        moves = [PickPlace(o, TABLE, "clear") for o in clearing] + goal_moves
        found: list[Skeleton] = []
        for clears in range(max_clear_moves + 1):
            found += _search(moves, on, target, candidates, clears, max_skeletons - len(found))
        if found:
            return found
    raise SkeletonError(f"no plan skeleton with at most {max_clear_moves} clear moves reaches "
                        f"{', '.join(map(str, atoms))}; objects that may be cleared: {', '.join(candidates) or 'none'}")
