"""What `plan_motion` is asked: `MotionOptions` (keyword-only settings, checked when built) and the value rules of
planner options (`OptionRule`), so that bad input is a named InputError before any work starts.

Planner options are declared by name in the registry (`PlannerSpec.options`); what values each one takes is
declared here, in `OPTION_RULES` (built-in sampling planners: from how rrt.py and prm.py read them; "trajopt":
from the field types of TrajOptConfig and its own `validate`). `register_option_rules` adds a user planner's.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Callable, Mapping

from tiptop_warp.errors import InputError, PlannerUnavailableError, short
from tiptop_warp.planning.motion.endpoints import REPAIR_THRESHOLD
from tiptop_warp.planning.motion.registry import auto_order, get_planner

PLANNING_BUFFER = 0.002  # [m] extra clearance while planning (see MotionOptions.planning_buffer)
MAX_SEED = 2**32 - 1  # seeds reach Warp kernels as 32-bit unsigned integers
MAX_TIME_BUDGET = 3600.0  # [s] one motion query; a larger budget is a typo (and an infeasible query would hang)
MAX_MARGIN = 0.5  # [m] clearance larger than the arm's reach is a typo
VALIDATE_MODES = ("certified", "dense")  # MotionOptions.validate
DT_RANGE = (1e-4, 1.0)  # [s] trajectory sample period: 0.1 ms keeps a long motion's samples in the 1e5s


def _real(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def check_number(name: str, value, *, least: float = -math.inf, positive: bool = False,
                 most: float = math.inf, unit: str = "") -> float:
    """`value` as a float if it is a finite real number >= least (> 0 when `positive`) and <= most; else InputError
    naming `name` (bools are not numbers here)."""
    ok = _real(value) and math.isfinite(value) and value >= least and value <= most and (value > 0 or not positive)
    if not ok:
        want = "> 0" if positive else (f">= {least:g}" if least > -math.inf else "finite")
        want += f" and <= {most:g}" if most < math.inf else ""
        raise InputError(f"{name} must be a number {want}{' ' + unit if unit else ''}, got {short(value)}")
    return float(value)


def check_int(name: str, value, *, least: int = 0, most: int | None = None) -> int:
    """`value` as an int if it is an integer (not a bool) in [least, most]; else InputError naming `name`."""
    ok = isinstance(value, numbers.Integral) and not isinstance(value, bool) and value >= least
    if not ok or (most is not None and value > most):
        bound = f">= {least}" + (f" and <= {most}" if most is not None else "")
        raise InputError(f"{name} must be an integer {bound}, got {short(value)}")
    return int(value)


@dataclasses.dataclass(frozen=True, kw_only=True)
class MotionOptions:
    """Settings of one `plan_motion` query (every field keyword-only; checked when built: InputError).

    Attributes:
        planner: a registered name ("rrtc", "rrtstar", "prm", "trajopt") or "auto" (registry.auto_order of the
            robot's device, in turn).
        time_budget: seconds for endpoint checks, search and shortcutting [s], finite and > 0; the planner raises
            at the deadline.
        seed: random seed, 0 .. 2**32 - 1 (same seed, same path on the same device).
        speed_scale: fraction of the velocity limit, in (0, 1] (acceleration and jerk scale by its square and cube).
        dt: sample period of the returned trajectory [s], 1e-4 .. 1.
        margin: required clearance [m], >= 0.
        repair_threshold: endpoints closer than `margin` by less than this [m] are moved out of collision by a
            local search (reported in MotionResult.repairs), deeper ones raise.
        planning_buffer: extra clearance [m] the planner and shortcutting require (halved down to the spare
            clearance of the endpoints), so that the final validation, whose samples fall elsewhere on the same
            segments, does not meet sub-millimetre penetrations between the planner's samples; doubled and
            replanned (up to twice) if the final validation fails anyway.
        smooth: shortcut the planner's path (sampling planners only).
        validate: how the final path is validated: "certified" (default) takes a planner's word that it
            certified every edge (PlannerOutput.certified: the kernel RRT-Connect, whose certification at the
            planning margin is never coarser than the checker's resolution) and checks every other path's
            dense samples; "dense" checks every path's dense samples at the checker's resolution.
        options: planner options by name (see each planner's module; values checked by `check_planner_options`).
        label: the returned TrajectoryStep's label.
    """

    planner: str = "auto"
    time_budget: float = 5.0
    seed: int = 0
    speed_scale: float = 1.0
    dt: float = 0.002
    margin: float = 0.0
    repair_threshold: float = REPAIR_THRESHOLD
    planning_buffer: float = PLANNING_BUFFER
    smooth: bool = True
    validate: str = "certified"
    options: Mapping | None = None
    label: str = "motion"

    def __post_init__(self) -> None:
        if not isinstance(self.planner, str) or not self.planner:
            raise InputError(f"planner must be a planner name, got {short(self.planner)}")
        check_number("time_budget", self.time_budget, positive=True, most=MAX_TIME_BUDGET, unit="s")
        check_int("seed", self.seed, least=0, most=MAX_SEED)
        check_number("speed_scale", self.speed_scale, positive=True, most=1.0)
        check_number("dt", self.dt, least=DT_RANGE[0], most=DT_RANGE[1], unit="s")
        check_number("margin", self.margin, least=0.0, most=MAX_MARGIN, unit="m")
        check_number("repair_threshold", self.repair_threshold, least=0.0, unit="m")
        check_number("planning_buffer", self.planning_buffer, least=0.0, unit="m")
        if not isinstance(self.smooth, bool):
            raise InputError(f"smooth must be True or False, got {short(self.smooth)}")
        if self.validate not in VALIDATE_MODES:
            raise InputError(f"validate must be one of {', '.join(VALIDATE_MODES)}, got {short(self.validate)}")
        if self.options is not None and (not isinstance(self.options, Mapping)
                                         or not all(isinstance(k, str) for k in self.options)):
            raise InputError(f"options must be a dict of planner options by name, got {short(self.options)}")
        if not isinstance(self.label, str):
            raise InputError(f"label must be a string, got {short(self.label)}")

    @classmethod
    def from_keywords(cls, base: MotionOptions | None = None, **keywords) -> MotionOptions:
        """`base` (or the defaults) with `keywords` replaced; InputError naming a keyword that is no field."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(keywords) - names)
        if unknown:
            raise InputError(f"plan_motion has no option {', '.join(map(repr, unknown))}; its options: "
                             f"{', '.join(sorted(names))}")
        return dataclasses.replace(base, **keywords) if base is not None else cls(**keywords)

    @property
    def planner_options(self) -> dict:
        """`options` as a new dict ({} when None)."""
        return dict(self.options or {})


# ---------------------------------------------------------------------------- planner option values
@dataclasses.dataclass(frozen=True)
class OptionRule:
    """The values a planner option takes.

    Attributes:
        kind: "int", "float", "bool" or "str" (an int is accepted for a float; a bool is never a number).
        least: smallest accepted value (numbers); positive: the value must be > 0 (numbers).
        choices: the accepted strings ("str"; empty: any string).
        unit: shown in the error message (e.g. "rad").
    """

    kind: str
    least: float | None = None
    positive: bool = False
    choices: tuple[str, ...] = ()
    unit: str = ""

    def check(self, planner: str, name: str, value) -> None:
        """InputError naming planner, option and value when `value` breaks this rule."""
        what = f"option {name!r} of planner {planner!r}"
        if self.kind == "int":
            check_int(what, value, least=int(self.least if self.least is not None else -2**63))
        elif self.kind == "float":
            check_number(what, value, least=-math.inf if self.least is None else self.least,
                         positive=self.positive, unit=self.unit)
        elif self.kind == "bool" and not isinstance(value, bool):
            raise InputError(f"{what} must be true or false, got {short(value)}")
        elif self.kind == "str" and (not isinstance(value, str) or (self.choices and value not in self.choices)):
            want = f"one of {', '.join(map(repr, self.choices))}" if self.choices else "a string"
            raise InputError(f"{what} must be {want}, got {short(value)}")


def _int(least: int) -> OptionRule:
    return OptionRule("int", least=least)


_RANGE = OptionRule("float", positive=True, unit="rad")  # longest tree edge
_SAMPLING_RULES = {
    "rrtc": {"range": _RANGE, "pairs": _int(1), "max_nodes": _int(2), "shortcut": _int(0),
             "certify": OptionRule("float", positive=True, unit="m"), "local": OptionRule("float", least=0.0),
             "sigma": OptionRule("float", positive=True, unit="rad"),
             "shortcut_gain": OptionRule("float", least=0.0, unit="rad"),
             "shortcut_on": OptionRule("str", choices=("kernel", "checker")), "lanes": _int(1)},
    "rrtc_host": {"range": _RANGE, "batch": _int(1), "max_nodes": _int(2)},
    "rrtstar": {"range": _RANGE, "k_max": _int(1), "refine_iterations": _int(0), "max_nodes": _int(2)},
    "prm": {"samples": _int(1), "grow": _int(1), "k": _int(1), "batch": _int(1), "max_samples": _int(1),
            "local": OptionRule("float", least=0.0), "sigma": OptionRule("float", positive=True, unit="rad")},
}


def _trajopt_rules() -> dict[str, OptionRule]:
    """Kinds from TrajOptConfig's field types; ranges are TrajOptConfig.validate's (see `_check_trajopt`)."""
    from tiptop_warp.planning.motion.trajopt.config import TrajOptConfig

    kinds = {"int": "int", "float": "float", "bool": "bool", "str": "str"}
    return {f.name: OptionRule(kinds[str(f.type)]) for f in dataclasses.fields(TrajOptConfig) if str(f.type) in kinds}


def _check_trajopt(options: dict, device) -> None:
    from tiptop_warp.planning.motion.trajopt.config import TrajOptConfig

    names = {f.name for f in dataclasses.fields(TrajOptConfig)}
    TrajOptConfig.for_device(str(device), **{k: v for k, v in options.items() if k in names}).validate()


OPTION_RULES: dict[str, Callable[[], dict[str, OptionRule]]] = {
    **{name: (lambda rules=rules: rules) for name, rules in _SAMPLING_RULES.items()},
    "trajopt": _trajopt_rules,
}
"""Planner name -> a function giving its options' rules (called when needed: trajopt's imports Warp's optimizer)."""
_EXTRA_CHECKS: dict[str, Callable[[dict, object], None]] = {"trajopt": _check_trajopt}


def register_option_rules(planner: str, rules: Mapping[str, OptionRule]) -> None:
    """Declare the values of a (user) planner's options; plan_motion and motion-bench then check them."""
    frozen = dict(rules)
    OPTION_RULES[planner] = lambda: frozen


def check_option_values(planner: str, options: Mapping, device) -> None:
    """InputError for an option value that `planner`'s rules refuse (options it has no rule for pass)."""
    rules = OPTION_RULES.get(planner, dict)()
    mine = {k: v for k, v in options.items() if k in rules}
    for name, value in mine.items():
        rules[name].check(planner, name, value)
    if planner in _EXTRA_CHECKS and mine:
        _EXTRA_CHECKS[planner](mine, device)


def check_planner_options(planner: str, options: Mapping, device) -> None:
    """InputError for an option that no planner to be tried reads, or a value its planner refuses
    (PlannerUnavailableError for an unknown planner); "auto" passes its options to each planner of its order, so
    any of theirs is accepted, and checked by each planner that reads it."""
    if planner != "auto":
        get_planner(planner).check_options(dict(options))
        check_option_values(planner, options, device)
        return
    accepted: set[str] = set()
    tried = []
    for name in auto_order(device):
        try:
            spec = get_planner(name)
        except PlannerUnavailableError:
            continue
        tried.append(name)
        if spec.options is None:
            accepted = None
            break
        accepted |= spec.options
    unknown = [] if accepted is None else sorted(set(options) - accepted)
    if unknown:
        raise InputError(f"no planner that 'auto' tries ({', '.join(auto_order(device))}) has option "
                         f"{', '.join(map(repr, unknown))}")
    for name in tried:
        check_option_values(name, options, device)
