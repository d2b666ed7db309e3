"""Planner registry: name -> planner function `plan(problem: MotionProblem) -> PlannerOutput`.

Built in: "rrtc" (RRT-Connect and its shortcutting inside Warp kernels, rrt_kernel.py), "rrtc_host" (the
RRT-Connect on the host, rrt.py: the reference it is compared with), "rrtstar" (RRT*), "prm" (lazy PRM).
"trajopt" is looked up lazily in tiptop_warp.planning.motion.trajopt (its module-level `PLANNER` PlannerSpec, or
a function `plan_trajopt(problem)`), so importing Warp's optimizer waits until it is asked for;
`register_planner` adds or replaces any other. Each spec names the options it reads, and plan_motion rejects
any other (`PlannerSpec.check_options`). "auto" tries the planners of `auto_order(device)` that are available,
in order, each on the time left.

Why the order depends on the device: trajectory optimization runs K seeds x T waypoints x iterations, wide
data-parallel work that a GPU does in a few CUDA-graph launches but the CPU runs one thread after another,
while RRT-Connect checks few configurations (a handful of short edges per pass). On the CPU rrtc is much the
faster: on the first 20 problems of benchmarks/motion_problems, a median of 19 ms per timed trajectory against
125 ms for trajopt (6.5 times; 15 times before trajopt's analytic gradients), so there rrtc goes first and
trajopt is the fallback (that comparison predates the in-kernel rrtc, which is several times faster again on
the CPU: benchmarks/rrtc_kernel.py). On a GPU both took about the same time (H200: 54 ms trajopt, 58 ms rrtc, before the
host-overhead work) and trajopt's blended motions are smoother, so trajopt goes first and rrtc is the fallback.
"""

from __future__ import annotations

import dataclasses
import importlib
from collections.abc import Callable

from tiptop_warp.errors import InputError, PlannerUnavailableError

AUTO_ORDER = ("trajopt", "rrtc")  # on a GPU
AUTO_ORDER_CPU = ("rrtc", "trajopt")


def auto_order(device) -> tuple[str, ...]:
    """The planners "auto" tries on a Warp device, in order: AUTO_ORDER on CUDA, AUTO_ORDER_CPU on the CPU."""
    return AUTO_ORDER if str(device).startswith("cuda") else AUTO_ORDER_CPU


@dataclasses.dataclass(frozen=True)
class PlannerSpec:
    """A registered planner: `fn(problem) -> PlannerOutput`, a one-line description, and the names of the
    `problem.options` it reads (None: it accepts any, e.g. a user's planner that did not declare them)."""

    name: str
    fn: Callable
    description: str = ""
    options: frozenset[str] | None = None

    def check_options(self, options: dict) -> None:
        """InputError naming any option this planner does not read (a typo would otherwise be ignored)."""
        if self.options is None:
            return
        unknown = sorted(set(options) - self.options)
        if unknown:
            raise InputError(f"planner {self.name!r} has no option {', '.join(map(repr, unknown))}; its options: "
                             f"{', '.join(sorted(self.options))}")


_PLANNERS: dict[str, PlannerSpec] = {}
_LAZY: dict[str, tuple[str, str]] = {"trajopt": ("tiptop_warp.planning.motion.trajopt", "plan_trajopt")}


def register_planner(name: str, fn: Callable, *, description: str = "", options=None,
                     replace: bool = False) -> PlannerSpec:
    """Register `fn(problem: MotionProblem) -> PlannerOutput` under `name` (not "auto"); `options`: the names of
    the problem options it reads (checked by plan_motion), None to accept any."""
    if name == "auto":
        raise ValueError('"auto" is reserved: it tries auto_order(device)')
    if name in _PLANNERS and not replace:
        raise ValueError(f"planner {name!r} is already registered (pass replace=True)")
    spec = PlannerSpec(name, fn, description, None if options is None else frozenset(options))
    _PLANNERS[name] = spec
    return spec


def get_planner(name: str) -> PlannerSpec:
    """The planner registered as `name`, importing lazily registered ones; PlannerUnavailableError if none."""
    if name in _PLANNERS:
        return _PLANNERS[name]
    if name in _LAZY:
        module_name, attr = _LAZY[name]
        try:
            module = importlib.import_module(module_name)
        except Exception as e:  # noqa: BLE001 - any import failure means "not available"
            raise PlannerUnavailableError(
                f"planner {name!r} is not available: importing {module_name} failed ({type(e).__name__}: {e})"
            ) from e
        if name in _PLANNERS:  # the module registered itself on import
            return _PLANNERS[name]
        spec = getattr(module, "PLANNER", None)
        if isinstance(spec, PlannerSpec):
            _PLANNERS[name] = spec
            return spec
        fn = getattr(module, attr, None)
        if not callable(fn):
            raise PlannerUnavailableError(
                f"planner {name!r} is not available: {module_name} defines neither PLANNER nor {attr}(problem)")
        return register_planner(name, fn, description=f"{module_name}.{attr}")
    raise PlannerUnavailableError(f"unknown planner {name!r}; known: {sorted(set(_PLANNERS) | set(_LAZY))} "
                                  "and 'auto'")


def planner_names() -> list[str]:
    """Names that `get_planner` may resolve (lazy ones may still fail to import), plus "auto"."""
    return sorted(set(_PLANNERS) | set(_LAZY)) + ["auto"]


def _register_builtin() -> None:
    from tiptop_warp.planning.motion import prm, rrt, rrt_kernel

    register_planner("rrtc", rrt_kernel.rrt_connect_kernel, description="RRT-Connect and shortcutting inside "
                     "Warp kernels, certified edge checks", options=rrt_kernel.RRTC_OPTIONS)
    register_planner("rrtc_host", rrt.rrt_connect, description="RRT-Connect on the host, batched extensions "
                     "(the reference of rrtc)", options=rrt.RRT_CONNECT_OPTIONS)
    register_planner("rrtstar", rrt.rrt_star, description="RRT*, k-nearest, batched edge checks",
                     options=rrt.RRT_STAR_OPTIONS)
    register_planner("prm", prm.lazy_prm, description="lazy PRM, batched samples and edge checks",
                     options=prm.PRM_OPTIONS)


_register_builtin()
