"""RRT-Connect searched and shortcut inside Warp kernels (kernels/rrt_connect.py, kernels/shortcut.py): the
planner registered as "rrtc". The host only launches, watches the deadline and reads the path back.

The kernels check configurations and edges with kernels/certify.py against the problem checker's robot,
held object and world, at its margin (which includes plan_motion's planning buffer) and never more coarsely
than its resolution, so plan_motion's validation of the path at that resolution passes. A search launch runs
at most a bounded number of iterations per tree pair (8 at first, doubling up to 1024, and never more than
the time left allows at the rate measured so far), so the deadline is checked between launches; the state
stays on the device between launches, so the path does not depend on how the iterations were split. The
returned path is already shortcut (`smooth` False) and `certified`: every edge of it was certified by the
kernels (plan_motion does not check it again unless MotionOptions.validate is "dense").

Sampling: a fraction `local` of the samples is drawn around the root of the tree that extends (normal,
`sigma` per joint, clipped to the limits), the rest uniformly: start and goal often sit in narrow places
(a shelf compartment, a cage) that uniform samples rarely reach; on bookshelf problems of the published set
40 % at 0.5 rad found paths 5-100 times sooner than uniform sampling alone.

Options (MotionProblem.options): range [rad] (longest tree edge, 0.6, as rrtc_host), pairs (tree pairs racing, 1 on
the CPU where threads run one after another, 256 on a GPU: on the published problem set on an H100 the median went
39.8 -> 36.1 ms and the p95 268 -> 226 ms from 64 pairs), max_nodes (nodes per tree, 32768 on the CPU, 4096 on a
GPU), shortcut (random shortcut attempts, 32; 0: none), shortcut_gain [rad] (an attempt that would shorten the path
by less is not checked, 0.01: such attempts, certified near obstacles at the full resolution, took a quarter of the
shortcut's evaluations on the published set for 0.2 % of its length; 0.03 made paths 0.2 % longer for no time shown
in runs interleaved with 0.01), certify [m] (the largest certified radius looked for, 0.2: larger steps in free
space against less pruning of the checks), local (0.4) and sigma [rad] (0.5), shortcut_on ("kernel" on the CPU,
"checker" on a GPU: see below), lanes (threads per tree pair, kernels/rrt_connect.py "Lanes": 1 on the CPU, 32 on a
GPU, where on the published set on an H100 they took the median from 37.5 to 31.0 ms and the p95 from 227 to 100
ms). plan_motion's `smooth=False` does not reach a planner: pass shortcut=0.

Shortcutting. "kernel": kernels/shortcut.py, one thread that tries the attempts one after another with
certified edges; the path stays certified. "checker": planning/motion/shortcut.py's rounds, each of many
attempts and bypasses checked in one batched pass of the problem's CollisionChecker at its resolution; the
path is then validated by plan_motion like any other planner's. A GPU thread runs the serial kernel about 18
times slower than a CPU core (H100: 22 ms for the median path's 325 certified configurations), while a batched
round of 256 attempts costs one pass there; on the CPU the kernel is the faster of the two.
"""

from __future__ import annotations

import collections
import time
import weakref

import numpy as np
import warp as wp

from tiptop_warp.errors import InputError, NoPathError, PlanningTimeoutError
from tiptop_warp.kernels import certify, rrt_connect
from tiptop_warp.kernels import shortcut as kshortcut
from tiptop_warp.planning.motion.problem import MotionProblem, PlannerOutput, default_batch
from tiptop_warp.planning.motion.shortcut import smooth
from tiptop_warp.robot.urdf import JOINT_REVOLUTE

RRTC_OPTIONS = ("range", "pairs", "max_nodes", "shortcut", "shortcut_gain", "certify", "local", "sigma",
                "shortcut_on", "lanes")
RANGE = 0.6  # [rad]
SHORTCUT_ATTEMPTS = 32
SHORTCUT_GAIN = 0.01  # [rad] a random shortcut that would shorten the path by less is not checked
CERTIFY = 0.2  # [m]
LOCAL, SIGMA = 0.4, 0.5  # fraction of samples drawn around the extending tree's root, their std [rad]
FIRST_LAUNCH, MAX_LAUNCH = 8, 1024  # iterations per pair and launch
LANES = rrt_connect.LANES  # threads per tree pair on a GPU (kernels/lanes.py)

_STATES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # robot -> {(pairs, capacity): state}
_LIMITS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # robot -> (limits, (lower, upper) arrays)
_SCRATCH: dict = {}  # (device, dof, links) -> the shortcut kernel's arrays
_SEARCHES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # state -> (lower, upper, RecordedSearch)
MODEL_CACHE = 4
_MODELS: collections.OrderedDict = collections.OrderedDict()  # id(robot tables) -> [tables, CheckModel, structs set]
_BOUNDS: dict = {}  # (id(collision model), opening, held reach, pairs, held-vs-links) -> (model, term_bounds)
_ARRAYS: dict = {}  # the same key and the Lipschitz bound -> (model, (lipschitz, term_bounds, kappa_scale,
#                    centre_bounds) arrays)


def check_model(checker, *, cap: float = CERTIFY, rows: int = 1) -> certify.CheckModel:
    """The CheckModel of a CollisionChecker: its kernel structs (robot tables, held object, self-collision
    pairs, world), Lipschitz bounds, margin (collision at clearance <= margin) and resolution; certified radii
    capped at `cap` [m]; zeroed evaluation counters and scratch for `rows` threads. One model per robot, its
    robot tables set once and the checker's structs set again only when they change (a new world or held
    object: setting the structs had been 0.15 ms a query, most of a short search), so a model is valid until
    the next call (on the same thread)."""
    tables = checker.tables
    hit = _MODELS.get(id(tables))
    if hit is None or hit[0] is not tables:
        m = certify.CheckModel()
        m.tree, m.spheres, m.evaluations = tables.tree, tables.spheres, None
        hit = _MODELS[id(tables)] = [tables, m, None, None, None]  # tables, model, held, world, pairs set
        while len(_MODELS) > MODEL_CACHE:
            _MODELS.popitem(last=False)
    _MODELS.move_to_end(id(tables))
    m = hit[1]
    for slot, name, value in ((2, "held", checker.held), (3, "world", checker.primitives),
                              (4, "self_link_pairs", checker.self_link_pairs)):
        if hit[slot] is not value:
            setattr(m, name, value)
            hit[slot] = value
    m.lipschitz, m.term_bounds, m.kappa_scale, m.centre_bounds = _bound_arrays(checker)
    m.threshold, m.cap, m.cull = float(checker.margin), float(cap), 1
    m.resolution, m.angular_resolution = float(checker.resolution), float(checker.angular_resolution)
    certify.scratch(m, rows)
    m.evaluations.zero_()
    return m


def _bound_arrays(checker) -> tuple[wp.array, wp.array, wp.array, wp.array]:
    """The device arrays of CheckModel.lipschitz, term_bounds, kappa_scale and centre_bounds, uploaded once per
    collision model, gripper opening, held-object reach, pair lists and Lipschitz bound (a new checker of another
    world reuses them: uploading them took most of building a model)."""
    key = (*_bounds_key(checker), tuple(np.asarray(checker.lipschitz, np.float64)))
    hit = _ARRAYS.get(key)
    if hit is None or hit[0] is not checker.tables.model:
        lipschitz = np.asarray(checker.lipschitz)
        bounds = _cached_term_bounds(checker)
        kappa = (bounds / lipschitz).max(axis=1)
        device = checker.device
        hit = _ARRAYS[key] = (checker.tables.model, (
            wp.array(lipschitz.astype(np.float32), dtype=float, device=device),
            wp.array(bounds.astype(np.float32), dtype=float, device=device),
            wp.array((1.0 / np.maximum(kappa, 1e-3))[None].astype(np.float32), dtype=float, device=device),
            wp.array(centre_bounds(checker).astype(np.float32), dtype=float, device=device)))
        while len(_ARRAYS) > 4 * MODEL_CACHE:
            _ARRAYS.pop(next(iter(_ARRAYS)))
    return hit[1]


def _held_reach(checker) -> float:
    """The farthest held-object sphere surface from the TCP [m] (0 when nothing is held)."""
    att = checker.world.attached
    return 0.0 if att is None else float((np.linalg.norm(att.centres, axis=1) + att.radii).max())


def _bounds_key(checker) -> tuple:
    """What term_bounds depends on: the collision model, gripper opening, held-object reach and pair lists."""
    return (id(checker.tables.model), checker.robot.gripper_opening, _held_reach(checker),
            checker.self_link_pairs.shape[0], checker.held.vs_links.shape[0])


def _cached_term_bounds(checker) -> np.ndarray:
    """term_bounds, computed once per collision model, gripper opening, held-object reach and pair lists."""
    model = checker.tables.model
    key = _bounds_key(checker)
    hit = _BOUNDS.get(key)
    if hit is None or hit[0] is not model:
        hit = _BOUNDS[key] = (model, term_bounds(checker))
        while len(_BOUNDS) > 4 * MODEL_CACHE:
            _BOUNDS.pop(next(iter(_BOUNDS)))
    return hit[1]


def term_bounds(checker) -> np.ndarray:
    """Per clearance term of kernels/certify.py (L links vs the world, the K self-collision link pairs, the
    held object vs the world, the V held-object-vs-link pairs of the checker's structs) the Lipschitz bound
    [m/rad] of that clearance per joint, shape [T, dof], from the collision model's walk
    (CollisionModel.lipschitz): the points of a link (or of the held object) within their reach, moved by the
    actuated joints from the root down; for a pair, the sum of both parts' bounds counting only the joints
    below their deepest common ancestor link (the others move both rigidly together)."""
    r, c = checker.robot, checker.tables.model
    travel, tcp, held_reach = r.joint_fixed_values(), int(c.tcp_index), _held_reach(checker)
    # The checker's structs are the model's tables or empty (self-collision / held object vs robot off).
    pairs = c.self_link_pairs if checker.self_link_pairs.shape[0] else np.zeros((0, 2), np.int32)
    vs_links = c.held_vs_links if checker.held.vs_links.shape[0] else np.zeros(0, np.int32)
    if len(pairs) != checker.self_link_pairs.shape[0] or len(vs_links) != checker.held.vs_links.shape[0]:
        raise InputError("rrtc: the checker's pair lists are not its robot's collision model's")

    def bounds(link: int, reach: float, below: int = -1) -> np.ndarray:
        return c.joint_reach(link, reach, travel, below=below)

    def pair(a: int, ra: float, b: int, rb: float) -> np.ndarray:
        k = c.common_ancestor(a, b)
        return bounds(a, ra, k) + bounds(b, rb, k)

    rows = [bounds(l, c.reach[l]) for l in range(len(c.reach))]
    rows += [pair(int(a), c.reach[a], int(b), c.reach[b]) for a, b in pairs]
    rows.append(bounds(tcp, held_reach))
    rows += [pair(tcp, held_reach, int(l), c.reach[l]) for l in vs_links]
    return np.array(rows)


def centre_bounds(checker) -> np.ndarray:
    """CheckModel.centre_bounds [L, dof] [m/rad]: for each link l and joint column j, the largest distance of
    l's bounding-sphere centre from joint j's axis over all configurations, for the actuated joints above l
    (the chain of joint offsets from j's frame down to l's frame plus the centre's distance from l's origin,
    at the current finger travel), 1 for a prismatic joint (it moves every point of l by its own travel), 0
    for the joints that do not move l."""
    r, c = checker.robot, checker.tables.model
    out = np.stack([c.joint_reach(l, float(np.linalg.norm(c.link_bound_centre[l])), r.joint_fixed_values())
                    for l in range(c.link_count)])
    prismatic = (np.asarray(r.tree.joint_type) != JOINT_REVOLUTE) & (c.q_index >= 0)
    for x in np.flatnonzero(prismatic):
        out[c.ancestors[:, x], c.q_index[x]] = 1.0
    return out


def _state(robot, pairs: int, capacity: int) -> rrt_connect.RRTConnectState:
    """The robot's search arrays for this size, allocated once and reused by later searches (so, as the
    checker's buffers, not to be used from several threads at once)."""
    per_robot = _STATES.setdefault(robot, {})
    key = (pairs, capacity)
    if key not in per_robot:
        per_robot.clear()
        per_robot[key] = rrt_connect.RRTConnectState.allocate(pairs=pairs, capacity=capacity, dof=robot.dof,
                                                                links=len(robot.link_names), device=robot.device)
    return per_robot[key]


def _limits(robot) -> tuple[wp.array, wp.array]:
    """The robot's joint limits [rad] as device arrays (lower, upper), uploaded once per robot and limits."""
    lim = robot.joint_limits
    key = (tuple(lim.lower), tuple(lim.upper))
    hit = _LIMITS.get(robot)
    if hit is None or hit[0] != key:
        hit = _LIMITS[robot] = (key, tuple(wp.array(np.asarray(x, np.float32), dtype=float, device=robot.device)
                                           for x in (lim.lower, lim.upper)))
    return hit[1]


def rrt_connect_kernel(problem: MotionProblem) -> PlannerOutput:
    """RRT-Connect in one kernel launch per batch of iterations, then shortcutting in one launch (module
    docstring). Raises PlanningTimeoutError at the deadline, NoPathError when every tree pair is full."""
    robot, t0 = problem.robot, time.perf_counter()
    pairs = int(problem.option("pairs", default_batch(robot.device, 1, 256)))
    capacity = int(problem.option("max_nodes", default_batch(robot.device, 32768, 4096)))
    lanes = _lanes(problem)
    model = check_model(problem.checker, cap=float(problem.option("certify", CERTIFY)), rows=pairs)
    state = _state(robot, pairs, capacity)
    winner, launches = _search(problem, model, state, lanes)
    path, nodes = _path(state, winner, problem)
    t_search = time.perf_counter() - t0
    attempts = int(problem.option("shortcut", SHORTCUT_ATTEMPTS))
    where = problem.option("shortcut_on", "checker" if wp.get_device(robot.device).is_cuda else "kernel")
    raw, searched = len(path), int(model.evaluations.numpy().sum())
    certified = True  # every edge certified by the kernels
    if attempts > 0 and len(path) > 2 and problem.time_left() > 0:
        if where == "kernel":
            path = shortcut_path(model, path, seed=problem.seed, attempts=attempts,
                                 min_gain=float(problem.option("shortcut_gain", SHORTCUT_GAIN)))
        else:
            path = smooth(problem.checker, path, np.random.default_rng([problem.seed, 11]), deadline=problem.deadline)
            certified = False  # new edges checked at the checker's resolution: plan_motion validates the path
    stats = {"iterations": int(state.iteration.numpy()[winner]), "nodes": nodes, "kernel_launches": launches,
             "pairs": pairs, "lanes": lanes, "winner": winner, "direct": raw == 2, "search_time": t_search,
             "raw_waypoints": raw,
             "shortcut_time": time.perf_counter() - t0 - t_search, "search_evaluations": searched,
             "shortcut_evaluations": int(model.evaluations.numpy().sum()) - searched}
    return PlannerOutput(path, smooth=False, certified=certified, stats=stats)


def _lanes(problem: MotionProblem) -> int:
    """Threads per tree pair (option `lanes`): 1 on the CPU, where a block has one thread unless
    wp.config.enable_cpu_blocks is set (an InputError for more), 32 by default on a GPU."""
    cuda = wp.get_device(problem.robot.device).is_cuda
    lanes = int(problem.option("lanes", LANES if cuda else 1))
    if lanes > 1 and not cuda and not wp.config.enable_cpu_blocks:
        raise InputError(f"rrtc: option 'lanes' must be 1 on the CPU (one thread per block there), got {lanes}")
    if lanes > 1024:
        raise InputError(f"rrtc: option 'lanes' must be at most 1024 (a CUDA block), got {lanes}")
    return lanes


def _search(problem: MotionProblem, model: certify.CheckModel, state: rrt_connect.RRTConnectState,
            lanes: int) -> tuple[int, int]:
    """Launches search iterations until a tree pair connects: (the winning pair, launches). Each launch runs
    at most as many iterations as the time left allows at the rate measured so far (and 8, 16, ... 1024)."""
    t0 = time.perf_counter()
    search = _recorded_search(problem, model, state, lanes)
    rrt_connect.reset(state, problem.q_start, problem.q_goal)
    per_launch, done, launches = FIRST_LAUNCH, 0, 0
    while True:
        left = problem.time_left()
        if left < 0:
            raise PlanningTimeoutError(f"rrtc: time budget ran out before a path was found ({done} iterations "
                                       f"per pair, {launches} launches)")
        if done:
            rate = (time.perf_counter() - t0) / done
            per_launch = int(max(1, min(per_launch, left / max(rate, 1e-9))))
        search(per_launch)
        launches += 1
        done += per_launch
        per_launch = min(2 * per_launch, MAX_LAUNCH)
        winner = int(state.found.numpy()[0])
        if winner != int(rrt_connect.NO_PAIR):
            return winner, launches
        status = state.status.numpy()[:, 0]
        if (status == int(rrt_connect.BLOCKED)).any():
            raise NoPathError(f"rrtc: the start or the goal is in collision at the planning margin "
                              f"({1000 * problem.checker.margin:.1f} mm)")
        if (status == int(rrt_connect.FULL)).all():
            raise NoPathError(f"rrtc: no path within {state.capacity} nodes per tree ({state.pairs} tree pairs)")


def _recorded_search(problem: MotionProblem, model: certify.CheckModel, state: rrt_connect.RRTConnectState,
                     lanes: int) -> rrt_connect.RecordedSearch:
    """The search kernel's recorded launch over `state` and the robot's limits, recorded once per state, limits
    and lane count, set to this problem's model and settings."""
    lower, upper = _limits(problem.robot)
    settings = dict(seed=problem.seed, step=float(problem.option("range", RANGE)),
                    local=float(problem.option("local", LOCAL)), sigma=float(problem.option("sigma", SIGMA)))
    hit = _SEARCHES.get(state)
    if hit is None or hit[0] is not lower or hit[1] is not upper or hit[2] != lanes:
        hit = _SEARCHES[state] = (lower, upper, lanes, rrt_connect.RecordedSearch(state, model, lower, upper,
                                                                                   lanes=lanes, **settings))
    else:
        hit[3].configure(model, **settings)
    return hit[3]


def _path(state: rrt_connect.RRTConnectState, pair: int, problem: MotionProblem) -> tuple[np.ndarray, int]:
    """The winning pair's path start -> goal [M, dof] (float64, exact endpoints) and its two trees' size."""
    cap = state.capacity
    status = state.status.numpy()[pair]
    count = state.count.numpy()[pair]
    if status[1] < 0:
        return np.stack([problem.q_start, problem.q_goal]), int(count.sum())
    rows = slice(2 * pair * cap, (2 * pair + 2) * cap)
    nodes = state.nodes[rows].numpy()  # on the CPU a view of the device array, not a copy
    parent = state.parent[rows].numpy()

    def chain(tree: int, k: int) -> list[int]:
        out = []
        while k >= 0:
            out.append(tree * cap + k)
            k = int(parent[tree * cap + k])
        return out[::-1]

    rows0, rows1 = chain(0, int(status[1])), chain(1, int(status[2]))
    path = nodes[rows0 + rows1[::-1][1:]].astype(np.float64)  # the joining node is in both trees
    path[0], path[-1] = problem.q_start, problem.q_goal
    return path, int(count.sum())


def shortcut_path(model: certify.CheckModel, path: np.ndarray, *, seed: int, attempts: int,
                  min_gain: float = 1.0e-6) -> np.ndarray:
    """`path` [M, dof] shortened by kernels/shortcut.py (`attempts` random shortcuts, then bypasses); endpoints
    kept exact (float64)."""
    dof = path.shape[1]
    n_links = model.tree.parent.shape[0]
    s = _shortcut_scratch(model.lipschitz.device, len(path) + attempts + 1, dof, n_links)
    buf = np.zeros((len(path) + attempts + 1, dof), np.float32)
    buf[:len(path)] = path
    d_path = s["path"][:len(buf)]
    d_path.assign(buf)
    s["length"].assign(np.array([len(path)], np.int32))
    kshortcut.shortcut(model, d_path, s["length"], s["radius"][:len(buf)], s["pts"], s["q"], s["link_pose"],
                       seed=seed, attempts=attempts, min_gain=min_gain)
    out = d_path.numpy()[:int(s["length"].numpy()[0])].astype(np.float64)
    out[0], out[-1] = path[0], path[-1]
    out = out[np.concatenate([[True], np.abs(np.diff(out, axis=0)).max(axis=1) > 1e-9])]
    out[-1] = path[-1]  # a last waypoint equal to the goal was dropped: the one before it is the goal
    return out


def _shortcut_scratch(device, rows: int, dof: int, n_links: int) -> dict:
    """The shortcut kernel's arrays (path and radius rows, ends, configuration and pose scratch, length) for
    at least `rows` waypoints, allocated once per device and grown by doubling (not for several threads)."""
    key = (str(device), dof, n_links)
    s = _SCRATCH.get(key)
    if s is None or s["path"].shape[0] < rows:
        cap = 1 << int(np.ceil(np.log2(max(rows, 64))))
        s = _SCRATCH[key] = dict(
            path=wp.zeros((cap, dof), dtype=float, device=device), radius=wp.zeros(cap, dtype=float, device=device),
            pts=wp.zeros((2, dof), dtype=float, device=device), q=wp.zeros((1, dof), dtype=float, device=device),
            link_pose=wp.zeros((1, n_links), dtype=wp.transform, device=device),
            length=wp.zeros(1, dtype=int, device=device))
    return s
