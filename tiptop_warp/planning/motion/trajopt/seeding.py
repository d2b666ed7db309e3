"""Via points of the seed trajectories: seed k starts on the straight joint-space line plus a smooth bump
(kernels/rollout.py `via_bump`) that passes through a via configuration at normalized time u_k.

`random_via_points` is the first round (seed 0 straight, seed 1 through home, the others towards random
configurations). `retry_seed_paths` builds the seeds of a retry round on the host: bump seeds through many
random vias and piecewise-linear paths through IK-solved retracts of both endpoints (back out of a shelf
compartment, up from a table) are checked for clearance in one batch, and the least penetrating are kept;
this pulls the seeds out of the walls that the first round was stuck in.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from tiptop_warp.planning.motion.trajopt.config import TrajOptConfig

ClearancesOf = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]
"""World and self clearance [m] of configurations [M, dof], each shape [M]."""


def random_via_points(robot, config: TrajOptConfig, q_start: np.ndarray, q_goal: np.ndarray,
                      rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Via offsets [K, dof] (via configuration minus the straight line at u) [rad] and via times [K] of the
    first round: seed 0 none (the straight line), seed 1 through home (`via_home`), seed k towards a random
    configuration by a fraction seed_noise * k / (K - 1)."""
    lim, K, dof = robot.joint_limits, config.seeds, robot.dof
    offsets, u = np.zeros((K, dof)), np.full(K, 0.5)
    if K == 1:
        return offsets, u
    # One draw for all seeds, in the order seed-by-seed calls would take them: u[k], then (except for the home
    # seed) a configuration uniform in the limits.
    k = np.arange(1, K)
    random_via = ~((k == 1) & config.via_home)
    used = 1 + dof * random_via  # numbers seed k takes from the stream
    start = np.cumsum(used) - used
    raw = rng.random(int(used.sum()))
    u[1:] = 0.3 + 0.4 * raw[start]
    line = (1.0 - u[1:, None]) * q_start + u[1:, None] * q_goal
    sample = lim.lower + (lim.upper - lim.lower) * raw[np.minimum(start[:, None] + 1 + np.arange(dof), len(raw) - 1)]
    alpha = (config.seed_noise * k / (K - 1))[:, None]
    via = np.where(random_via[:, None], line + alpha * (sample - line), robot.config.q_home)
    offsets[1:] = np.clip(via, lim.lower, lim.upper) - line
    return offsets, u


def via_bump(s: np.ndarray, u: np.ndarray) -> np.ndarray:
    """NumPy twin of kernels/rollout.py `via_bump`: 0 at s = 0 and 1, 1 with zero slope at s = u."""
    b = np.where(s < u, np.sin(0.5 * np.pi * s / u), np.sin(0.5 * np.pi * (1.0 - s) / (1.0 - u)))
    return b * b


RETRACT_DISTANCES = (0.15, 0.3)
"""[m] how far the TCP backs away from each endpoint in the retract knots of the retry seeds."""


def retract_configurations(robot, q: np.ndarray, distances=RETRACT_DISTANCES) -> np.ndarray:
    """Configurations [3 * len(distances), dof] near q [dof] whose TCP has backed away from q's TCP by each of
    `distances` [m] along three directions (direction-major): against its approach axis, towards the robot's
    base (horizontally) and up. Solved by IK from q; unconverged answers are kept (they are seeds, not
    constraints)."""
    tcp = robot.tcp_pose(q)[0]
    towards_base = -np.array([tcp[0, 3], tcp[1, 3], 0.0])
    towards_base /= max(np.linalg.norm(towards_base), 1e-9)
    directions = (-tcp[:3, 2], towards_base, np.array([0.0, 0.0, 1.0]))
    targets = np.repeat(tcp[None], len(directions) * len(distances), axis=0)
    for i, (d, dist) in enumerate((d, dist) for d in directions for dist in distances):
        targets[i, :3, 3] += dist * d
    ik = robot.ik(targets, q_init=np.repeat(q[None], len(targets), 0), num_seeds=4, max_iters=50, seed=0)
    lim = robot.joint_limits
    return np.clip(np.asarray(ik.q, np.float64), lim.lower, lim.upper)


def knot_path(knots: np.ndarray, times: np.ndarray, T: int) -> np.ndarray:
    """Piecewise-linear path [T, dof] through knots [N, dof] at normalized times [N] (0 first, 1 last)."""
    s = np.linspace(0.0, 1.0, T)
    return np.stack([np.interp(s, times, knots[:, j]) for j in range(knots.shape[1])], axis=1)


def endpoint_retracts(robot, q_start: np.ndarray, q_goal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Knot candidates next to each endpoint for `retry_seed_paths`: the endpoint itself, then its
    `retract_configurations` (one IK batch per endpoint; a query computes them once for all retry rounds)."""
    return (np.concatenate([q_start[None], retract_configurations(robot, q_start)]),
            np.concatenate([q_goal[None], retract_configurations(robot, q_goal)]))


def retry_seed_paths(robot, config: TrajOptConfig, q_start: np.ndarray, q_goal: np.ndarray,
                     rng: np.random.Generator, clearances_of: ClearancesOf,
                     retracts: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Seed trajectories [K, T, dof] [rad] of a retry round, chosen for their clearance.

    Candidates: `retry_candidates` bump seeds through random vias (a random fraction of the way from the line
    towards a random configuration), and piecewise-linear paths start -> knot near the start -> knot near the
    goal -> goal over every pair of `retracts` (`endpoint_retracts`). All are sampled at twice the waypoint
    density in one batch; the K that penetrate least (integrated penetration below `eta`, then the shortest)
    are kept, half from each family.
    """
    lim, K, T, n = robot.joint_limits, config.seeds, config.waypoints, max(config.retry_candidates, config.seeds)
    u = rng.uniform(0.25, 0.75, n)
    line = (1.0 - u)[:, None] * q_start + u[:, None] * q_goal
    alpha = rng.uniform(0.2, 1.0, (n, 1))
    via = np.clip(line + alpha * (rng.uniform(lim.lower, lim.upper, (n, robot.dof)) - line), lim.lower, lim.upper)
    s = np.linspace(0.0, 1.0, 2 * T - 1)
    bumps = q_start + s[None, :, None] * (q_goal - q_start) \
        + via_bump(s[None, :], u[:, None])[..., None] * (via - line)[:, None]
    near_start, near_goal = retracts
    times = np.array([0.0, 0.25, 0.75, 1.0])
    knots = [knot_path(np.stack([q_start, a, b, q_goal]), times, 2 * T - 1) for a in near_start for b in near_goal]
    paths = np.clip(np.concatenate([bumps, np.stack(knots)]), lim.lower, lim.upper)
    world, own = clearances_of(paths.reshape(-1, robot.dof))
    clearance = np.minimum(world, own).reshape(len(paths), len(s))
    penetration = np.minimum(clearance - config.eta, 0.0).sum(axis=1)
    length = np.abs(np.diff(paths, axis=1)).sum(axis=(1, 2))
    order = np.lexsort((length, -np.round(penetration, 3)))
    knotted = order >= n  # half the seeds from each family, so that neither crowds out the other
    pick = np.concatenate([order[knotted][:K - K // 2], order[~knotted][:K // 2]])
    x = paths[pick][:, ::2].copy()  # every other sample: the T waypoints
    x[:, 0], x[:, -1] = q_start, q_goal
    return x


def guide_waypoints(guide: np.ndarray, T: int) -> np.ndarray:
    """A joint path guide [M, dof] [rad] (e.g. a sampling planner's polyline) as T waypoints [T, dof].

    With M <= T every vertex of the guide becomes a waypoint (at indices spread by joint-space arc length, each
    segment at least one interval) and the waypoints between two vertices lie on their segment, so the T
    waypoints trace exactly the guide's polyline. Longer guides are resampled at T equal arc-length steps.
    """
    guide = np.asarray(guide, dtype=np.float64)
    seg = np.linalg.norm(np.diff(guide, axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    if arc[-1] <= 0.0:
        return np.repeat(guide[:1], T, axis=0)
    M = len(guide)
    if M > T:
        s = np.linspace(0.0, arc[-1], T)
        return np.stack([np.interp(s, arc, guide[:, j]) for j in range(guide.shape[1])], axis=1)
    index = np.round(arc / arc[-1] * (T - 1)).astype(int)
    for i in range(1, M):  # at least one interval per segment, the last vertex on T - 1
        index[i] = max(index[i], index[i - 1] + 1)
    index[-1] = T - 1
    for i in range(M - 2, -1, -1):
        index[i] = min(index[i], index[i + 1] - 1)
    return knot_path(guide, index / (T - 1), T)


def guide_seed_paths(robot, config: TrajOptConfig, guide: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Seed trajectories [K, T, dof] [rad] around a guide path [M, dof]: seed 0 is `guide_waypoints` itself,
    seed k adds a smooth bump through a random offset of up to 0.1 * seed_noise * k / (K - 1) of the joint
    ranges at a random time (endpoints pinned, clipped to the limits)."""
    lim, K, T = robot.joint_limits, config.seeds, config.waypoints
    base = guide_waypoints(guide, T)
    s = np.linspace(0.0, 1.0, T)
    x = np.repeat(base[None], K, axis=0)
    span = lim.upper - lim.lower
    for k in range(1, K):
        scale = 0.1 * config.seed_noise * k / max(1, K - 1)
        offset = scale * span * rng.uniform(-1.0, 1.0, robot.dof)
        x[k] += via_bump(s, rng.uniform(0.3, 0.7))[:, None] * offset
    x = np.clip(x, lim.lower, lim.upper)
    x[:, 0], x[:, -1] = base[0], base[-1]
    return x
