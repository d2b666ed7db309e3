"""Count what arbitrary input does to each input surface: valid, a named TiptopError, or another exception.

    python benchmarks/fuzz_inputs.py [--examples N] [--seed S]

Draws N inputs per surface from the strategies of tests/input_surfaces.py (the property tests' own) and prints
the count of each outcome, with the first example of each kind of unnamed failure. The contract is that
'other' never appears.
"""

from __future__ import annotations

import argparse
import collections
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", type=int, default=2000, help="inputs drawn per surface")
    ap.add_argument("--seed", type=int, default=0, help="random seed of the draws")
    args = ap.parse_args()
    import input_surfaces as surfaces
    import warp as wp

    from tiptop_warp.robot import load_robot

    wp.config.quiet = True
    robot = load_robot("franka_panda")
    tmp = tempfile.mkdtemp()
    table = dict(surfaces.SURFACES)
    table["plan file (load_plan)"] = (surfaces.plan_file_inputs,
                                      lambda c, r: surfaces.feed_plan_file(c, r, tmp))
    for name, (strategy, feed) in table.items():
        counts, first, slowest = _count(strategy, feed, robot, args)
        total = sum(counts.values())
        print(f"{name}: {total} inputs, slowest {slowest * 1e3:.0f} ms: "
              + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
        for kind, example in sorted(first.items()):
            if kind.startswith("other"):
                print(f"    {kind}: e.g. {example}")


def _count(strategy, feed, robot, args):
    """(outcome counts, first example per outcome, slowest input [s]) over args.examples draws."""
    import input_surfaces as surfaces
    from hypothesis import HealthCheck, given, seed, settings

    counts, first, slowest = collections.Counter(), {}, [0.0]

    @seed(args.seed)
    @settings(max_examples=args.examples, deadline=None, database=None, suppress_health_check=list(HealthCheck))
    @given(strategy)
    def draw(value):
        t = time.perf_counter()
        kind = surfaces.outcome(feed, value, robot)
        slowest[0] = max(slowest[0], time.perf_counter() - t)
        counts[kind] += 1
        first.setdefault(kind, repr(value)[:160])

    draw()
    return counts, first, slowest[0]


if __name__ == "__main__":
    main()
