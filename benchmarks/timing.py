"""time_parameterize: the per-sample `Trajectory.at_time` reference vs the vectorized closed-form sampler.

    .venv/bin/python benchmarks/timing.py [--paths 40] [--repeats 5] [--dt 0.002] [--seed 0]

Builds a fixed set of random Franka-like joint paths (random walks of 5-20 waypoints, 1-4 rad long, inside the
Panda's position limits, kept when their rest-to-rest duration is 1.5-3.5 s), times every path with
`time_parameterize(..., reference=True)` (one Ruckig solve per segment, one at_time call per sample) and
with the default vectorized path, rest-to-rest and blended, and prints ms per call side by side with the
ratio and the largest sample difference, all measured in this run on one CPU thread.
"""

import argparse
import time

import numpy as np

from tiptop_warp.planning.timing import time_parameterize
from tiptop_warp.robot.config import JointLimits, load_config


def franka_like_paths(limits: JointLimits, count: int, seed: int, dt: float) -> list[np.ndarray]:
    """`count` random-walk paths of 5-20 waypoints [rad] whose rest-to-rest duration is 1.5-3.5 s."""
    rng = np.random.default_rng(seed)
    mid, half = 0.5 * (limits.lower + limits.upper), 0.5 * (limits.upper - limits.lower)
    paths = []
    while len(paths) < count:
        m = int(rng.integers(5, 21))
        steps = rng.normal(size=(m - 1, len(mid)))  # random directions, lengths summing to 1-4 rad
        lengths = rng.uniform(0.2, 1.0, m - 1)
        steps *= (lengths * rng.uniform(1.0, 4.0) / lengths.sum() / np.linalg.norm(steps, axis=1))[:, None]
        start = mid + rng.uniform(-0.6, 0.6, len(mid)) * half
        path = np.clip(start + np.concatenate([np.zeros((1, len(mid))), np.cumsum(steps, axis=0)]),
                       limits.lower, limits.upper)
        if 1.5 <= time_parameterize(path, limits, dt=dt).duration <= 3.5:
            paths.append(path)
    return paths


def ms_per_call(paths, limits: JointLimits, repeats: int, **kwargs) -> float:
    """Median over repeats of the mean wall time [ms] of one time_parameterize call over all paths."""
    for path in paths[:3]:  # warm-up
        time_parameterize(path, limits, **kwargs)
    runs = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for path in paths:
            time_parameterize(path, limits, **kwargs)
        runs.append((time.perf_counter() - t0) / len(paths))
    return 1e3 * float(np.median(runs))


def largest_difference(paths, limits: JointLimits, **kwargs) -> float:
    """Largest |vectorized - reference| over all positions [rad], velocities [rad/s], accelerations [rad/s^2]."""
    worst = 0.0
    for path in paths:
        a = time_parameterize(path, limits, **kwargs)
        b = time_parameterize(path, limits, reference=True, **kwargs)
        for x, y in ((a.positions, b.positions), (a.velocities, b.velocities), (a.accelerations, b.accelerations)):
            worst = max(worst, float(np.abs(x - y).max()))
    return worst


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--paths", type=int, default=40)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--dt", type=float, default=0.002, help="sample period [s]")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    limits = load_config("franka_panda").limits
    paths = franka_like_paths(limits, args.paths, args.seed, args.dt)
    durations = [time_parameterize(p, limits, dt=args.dt).duration for p in paths]
    print(f"{len(paths)} paths, {min(map(len, paths))}-{max(map(len, paths))} waypoints, "
          f"rest-to-rest {min(durations):.2f}-{max(durations):.2f} s (mean {np.mean(durations):.2f} s), dt {args.dt} s")
    print(f"{'':14s}{'reference [ms]':>16s}{'vectorized [ms]':>17s}{'ratio':>8s}{'max |diff|':>12s}")
    for name, blend in (("rest-to-rest", False), ("blended", True)):
        ref = ms_per_call(paths, limits, args.repeats, dt=args.dt, blend=blend, reference=True)
        fast = ms_per_call(paths, limits, args.repeats, dt=args.dt, blend=blend)
        diff = largest_difference(paths, limits, dt=args.dt, blend=blend)
        print(f"{name:14s}{ref:16.3f}{fast:17.3f}{ref / fast:7.1f}x{diff:12.1e}")


if __name__ == "__main__":
    main()
