"""Goal checks: a conjunction of On(object, support) atoms that a pick-and-place planner can attempt.

`check_goal` names what is wrong before any work: an object or support the scene does not have (cuTAMP's
search hung on such a goal instead), moving the table or a fixed object, On(a, a), one object on two supports,
an atom listed twice, a cycle of supports (On(a, b), On(b, a)), a sphere as the support, an empty goal.
"""

from __future__ import annotations

from tiptop_warp.errors import TiptopError, short
from tiptop_warp.scene import SceneSpec
from tiptop_warp.types import GoalAtom

TABLE = "table"


class GoalError(TiptopError, ValueError):
    """A goal names an object the scene does not have, or asks for something no pick-and-place can do.

    Attributes:
        index: position of the atom at fault in the goal list, or None when the goal as a whole is at fault.
    """

    def __init__(self, message: str, index: int | None = None):
        super().__init__(message)
        self.index = index


def _atom(item, k: int) -> GoalAtom:
    if isinstance(item, GoalAtom):
        obj, support = item.obj, item.support
    elif isinstance(item, (list, tuple)) and len(item) == 2:
        obj, support = item
    else:
        raise GoalError(f"each goal atom must be a pair [object, support], got {short(item)}", k)
    for role, name in (("object", obj), ("support", support)):
        if not isinstance(name, str) or not name:
            raise GoalError(f"the {role} of a goal atom must be a name (a non-empty string), got {short(name)}", k)
    return GoalAtom(obj, support)


def _check_atom(scene: SceneSpec, atom: GoalAtom, k: int) -> None:
    names = scene.names
    if atom.obj == TABLE:
        raise GoalError(f"goal {atom} moves the table, which is fixed", k)
    for name in (atom.obj, atom.support):
        if name != TABLE and name not in names:
            raise GoalError(f"goal {atom} names unknown object {name!r}; the scene has "
                            f"[{', '.join([*names, TABLE])}]", k)
    if atom.obj == atom.support:
        raise GoalError(f"goal {atom} puts {atom.obj!r} on itself", k)
    if scene.object(atom.obj).static:
        raise GoalError(f"goal {atom} moves {atom.obj!r}, which is fixed (static; movable: false in a problem file)",
                        k)
    if atom.support != TABLE and scene.object(atom.support).shape == "sphere":
        raise GoalError(f"goal {atom}: {atom.support!r} is a sphere, which has no flat top to rest on", k)


def _check_cycles(atoms: tuple[GoalAtom, ...]) -> None:
    """Each object has one support here, so the supports form chains: follow each until the table, an object
    with no goal support, or a repeat (a cycle)."""
    support_of = {a.obj: a.support for a in atoms}
    for start in support_of:
        chain, name = [start], support_of[start]
        while name in support_of and name not in chain:
            chain.append(name)
            name = support_of[name]
        if name in chain:
            cycle = chain[chain.index(name):]
            shown = ", ".join(str(GoalAtom(o, support_of[o])) for o in cycle)
            k = min(i for i, a in enumerate(atoms) if a.obj in cycle)
            raise GoalError(f"goal atoms {shown} form a cycle: {name!r} would rest on itself", k)


def check_goal(scene: SceneSpec, goal) -> tuple[GoalAtom, ...]:
    """The goal as GoalAtoms, checked against the scene.

    Args:
        scene: the scene the goal is about.
        goal: a non-empty sequence of GoalAtom or (object, support) pairs; support is an object's name or "table".

    Returns:
        the atoms in the given order.

    Raises:
        GoalError: naming the first atom at fault (its position in `index`), or the goal as a whole.
    """
    if isinstance(goal, (str, bytes, dict)) or not hasattr(goal, "__len__"):
        raise GoalError(f"the goal must be a list of [object, support] pairs, got {short(goal)}")
    if len(goal) == 0:
        raise GoalError("the goal is empty: give at least one [object, support] pair")
    atoms = tuple(_atom(item, k) for k, item in enumerate(goal))
    first: dict[str, int] = {}
    for k, atom in enumerate(atoms):
        _check_atom(scene, atom, k)
        if atom.obj in first:
            before = atoms[first[atom.obj]]
            if before == atom:
                raise GoalError(f"goal {atom} is listed twice (goal[{first[atom.obj]}] and goal[{k}])", k)
            raise GoalError(f"goal {atom} conflicts with {before}: {atom.obj!r} cannot rest on two supports", k)
        first[atom.obj] = k
    _check_cycles(atoms)
    return atoms
