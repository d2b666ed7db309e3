"""The particle-cost kernels (kernels/particles.py) against their PyTorch-autograd twin (torch_twin.py, float64,
forward kinematics by pytorch-kinematics): every term [TERM_COUNT, N], the loss and its tape gradients w.r.t.
the configurations and placements, on small batches of three skeletons perturbed so that every term is non-zero
somewhere; the twin's own gradient against central finite differences; and that the comparison catches a
changed weight, a dropped term, the float32 rotation error and a broadphase bound that misses a box's corner.

Tolerances (float32 kernels vs a float64 reference): terms within 1e-4 relative + 2e-5 absolute ([m], [m^2] or
sine); gradients within 1e-3 relative + GRAD_ATOL = 3 absolute: the loss weights are 1e3 and, where a TCP error
is inside the pose terms' soft zone (SOFT = 1e-4 m), their gradient is weight * dp / SOFT * (lever arm ~1 m), so
float32 FK noise of ~1e-7 m in dp shows as ~1 there (gradient components reach 1e4 elsewhere).
"""

from __future__ import annotations

import dataclasses
import os

import numpy as np
import pytest
import torch
import warp as wp

from tiptop_warp.kernels import particles as pk
from tiptop_warp.planning.tamp.config import TampConfig
from tiptop_warp.planning.tamp.costs import COSTS, evaluate
from tiptop_warp.planning.tamp.grasps import GripperModel
from tiptop_warp.planning.tamp.particles import build_model, initialize
from tiptop_warp.planning.tamp.problem import load_problem
from tiptop_warp.planning.tamp.scene_model import build_scene
from tiptop_warp.planning.tamp.skeleton import plan_skeletons
from tiptop_warp.planning.tamp.torch_twin import TorchTwin, TwinOptimizer

EXAMPLES = os.path.join(os.path.dirname(os.path.dirname(__file__)), "benchmarks", "tamp_problems")
CONFIG = TampConfig(particles=8, ik_seeds=4)
TERM_RTOL, TERM_ATOL = 1e-4, 2e-5
GRAD_RTOL, GRAD_ATOL = 1e-3, 3.0
N = 8


@dataclasses.dataclass
class Case:
    model: pk.ParticleModel
    data: pk.ParticleData
    twin: TorchTwin


def _perturb(robot, scene, model, data, twin) -> None:
    """Particle 0 as initialized; 1: configurations into the table, folded onto itself and past a limit;
    2: footprint off the face and lifted; 3: sunk into the support; 4: onto another movable object (a cylinder
    in two_trays); 5: the first moved object put into the gripper of the next pick; 6, 7: jittered."""
    rng = np.random.default_rng(7)
    M, J = model.moves, model.object_count
    q = data.q.numpy().reshape(N, 2 * M, -1).astype(np.float64)
    place = data.place.numpy().reshape(N, M, 4).astype(np.float64)
    # equal blocks are sampled exactly onto each other's faces (footprint on the face's edges, where the support
    # term has a kink and float32 and float64 take different sides): move every placement off it a little
    place[..., :2] += rng.uniform(-2e-3, 2e-3, place[..., :2].shape)
    place[..., 3] += rng.uniform(-0.02, 0.02, place[..., 3].shape)
    q[1, :, 1] += 0.7  # shoulder down: the hand into the table
    q[1, 0] = (0.57, 1.09, 0.33, -2.89, -0.78, 1.62, -1.15)  # folded onto itself (found by random search)
    q[1, -1, 0] = robot.joint_limits.upper[0] + 0.2
    place[2, 0, :2] += (0.12, -0.05)
    place[2, 0, 2] += 0.03
    place[3, :, 2] -= 0.03
    place[3, 0, 2] = min(place[3, 0, 2], 0.01)  # a stacked object: into the table
    first = (int(model.skeleton.move_object.numpy()[0]), int(model.skeleton.support_object.numpy()[0]))
    others = [j for j in range(J) if j not in first]
    if others:
        b = scene.movable[others[-1]].spec.world_from_object
        place[4, 0, :3] = b[:3, 3] + (0.02, 0.0, 0.01)
    if M >= 2:
        R, p = twin.link_poses(torch.tensor(q[5, 2:3]))
        place[5, 0, :3] = p[0, twin.tcp].numpy() - 0.06 * R[0, twin.tcp, :, 2].numpy()  # against the palm
    q[6:] += rng.normal(0.0, 0.25, q[6:].shape)
    place[6:, :, :3] += rng.normal(0.0, 0.02, place[6:, :, :3].shape)
    place[6:, :, 3] += rng.normal(0.0, 0.5, place[6:, :, 3].shape)
    data.q.assign(q.reshape(N * 2 * M, -1).astype(np.float32))
    data.place.assign(place.reshape(N * M, 4).astype(np.float32))


@pytest.fixture(scope="module")
def cases(robot):
    """Perturbed batches of the three skeletons on each device (the kernels run there; the twin on the CPU)."""
    out = {}
    for name in ("pick_place", "stack_3", "two_trays", "can_ball_tray"):
        path = os.path.join(EXAMPLES, f"{name}.yaml")
        if not os.path.exists(path):  # a cylinder and a ball into a movable tray: multi-part solids, round feet
            path = os.path.join(os.path.dirname(__file__), "data", f"tamp_{name}.yaml")
        problem = load_problem(path)
        scene = build_scene(problem.scene, GripperModel.from_robot(robot))
        skeleton = plan_skeletons(problem.scene, problem.goal)[0]
        model = build_model(robot, scene, skeleton, CONFIG)
        data = initialize(robot, scene, skeleton, model, N, seed=0, config=CONFIG)
        twin = TorchTwin(robot, model)
        _perturb(robot, scene, model, data, twin)
        out[name] = Case(model, data, twin)
    return out


def _inputs(data: pk.ParticleData):
    q = torch.tensor(data.q.numpy(), dtype=torch.float64, requires_grad=True)
    place = torch.tensor(data.place.numpy(), dtype=torch.float64, requires_grad=True)
    return q, place, torch.tensor(data.grasp.numpy())


def _kernel(case: Case, costs=COSTS) -> tuple[np.ndarray, float, np.ndarray, np.ndarray]:
    """Terms, loss and tape gradients (q, place) of the kernels."""
    case.data.zero_grads()
    tape = wp.Tape()
    with tape:
        evaluate(case.model, case.data, costs)
    tape.backward(case.data.loss)
    d = case.data
    out = d.terms.numpy().copy(), float(d.loss.numpy()[0]), d.q.grad.numpy().copy(), d.place.grad.numpy().copy()
    tape.zero()
    return out


def _twin(case: Case, twin: TorchTwin | None = None):
    twin = twin or case.twin
    q, place, grasp = _inputs(case.data)
    terms = twin.terms(q, place, grasp)
    loss = twin.loss(terms)
    loss.backward()
    return terms.detach().numpy(), loss.item(), q.grad.numpy(), place.grad.numpy()


def assert_terms_match(kernel: np.ndarray, twin: np.ndarray) -> None:
    for k, name in enumerate(pk.TERM_NAMES):
        np.testing.assert_allclose(kernel[k], twin[k], rtol=TERM_RTOL, atol=TERM_ATOL, err_msg=name)


def assert_gradients_match(kernel: np.ndarray, twin: np.ndarray, what: str) -> None:
    np.testing.assert_allclose(kernel, twin, rtol=GRAD_RTOL, atol=GRAD_ATOL, err_msg=what)


@pytest.mark.parametrize("name", ["pick_place", "stack_3", "two_trays", "can_ball_tray"])
def test_terms_loss_and_gradients_match_the_twin(cases, name):
    case = cases[name]
    k_terms, k_loss, k_gq, k_gp = _kernel(case)
    t_terms, t_loss, t_gq, t_gp = _twin(case)
    assert_terms_match(k_terms, t_terms)
    assert k_loss == pytest.approx(t_loss, rel=1e-5)
    assert_gradients_match(k_gq, t_gq, "d loss / d q")
    assert_gradients_match(k_gp, t_gp, "d loss / d place")
    structural = {"pick_place": {"robot_movable", "object_object"}}.get(name, set())  # one movable object
    for k, term in enumerate(pk.TERM_NAMES):
        if term not in structural:
            assert (t_terms[k] > 1e-4).any(), f"{name}: the perturbations leave '{term}' zero everywhere"


def test_twin_gradient_matches_central_differences(cases):
    """d loss / d (q, place) of the float64 twin at 24 coordinates of stack_3 against (L(x + h) - L(x - h)) / 2h."""
    case = cases["stack_3"]
    _, _, gq, gp = _twin(case)
    q0, p0, grasp = (t.detach() for t in _inputs(case.data))
    rng = np.random.default_rng(3)
    h = 1e-7
    for x0, g in ((q0, gq), (p0, gp)):
        for flat in rng.choice(x0.numel(), 12, replace=False):
            idx = np.unravel_index(flat, x0.shape)
            loss = []
            for sign in (1, -1):
                x = x0.clone()
                x[idx] += sign * h
                args = (x, p0) if x0 is q0 else (q0, x)
                with torch.no_grad():
                    loss.append(case.twin.loss(case.twin.terms(*args, grasp)).item())
            fd = (loss[0] - loss[1]) / (2 * h)
            assert fd == pytest.approx(g[idx], rel=1e-4, abs=1e-3), (idx, fd, g[idx])


def test_the_comparison_catches_a_changed_weight_or_a_dropped_term(cases):
    case = cases["two_trays"]
    k_terms, k_loss, _, k_gp = _kernel(case)
    twin = TorchTwin.__new__(TorchTwin)
    twin.__dict__.update(case.twin.__dict__)
    twin.weights = case.twin.weights * torch.tensor([1.0] * 7 + [1.01] + [1.0] * 2, dtype=torch.float64)
    _, t_loss, _, t_gp = _twin(case, twin)
    assert k_loss != pytest.approx(t_loss, rel=1e-5)
    with pytest.raises(AssertionError):
        assert_gradients_match(k_gp, t_gp, "place")
    for dropped in range(len(COSTS)):
        terms = _kernel(case, COSTS[:dropped] + COSTS[dropped + 1:])[0]
        with pytest.raises(AssertionError):
            assert_terms_match(terms, _twin(case)[0])


def test_rotation_term_resolves_small_angles(cases):
    """The kernel's ROTATION term at TCP errors of 0 to 3 mrad equals the float64 soft norm of sin^2(angle / 2).
    It used to compute 1 - <qa, qb>^2 in float32, which rounds to noise of ~1e-7 below a sine of ~3e-4 (the
    term then read up to 5e-4 per configuration at zero error, and its gradient was noise)."""
    case = cases["pick_place"]
    model, data = case.model, case.data
    M = model.moves
    angles = np.array([0.0, 1e-4, 2e-4, 5e-4, 1e-3, 3e-3, 0.0, 2e-4])
    q = data.q.numpy().reshape(N, 2 * M, -1).copy()
    q[:, 1] = q[:, 0]
    R, p = case.twin.link_poses(torch.tensor(q[:, 0], dtype=torch.float64))
    j = int(model.skeleton.move_object.numpy()[0])
    T0 = np.eye(4)
    init = model.objects.initial.numpy()[j].astype(np.float64)
    T0[:3, :3], T0[:3, 3] = _quat(init[3:]), init[:3]
    start = int(model.skeleton.grasp_start.numpy()[j])
    saved = model.skeleton.object_from_tcp.numpy().copy()
    saved_batch = [a.numpy().copy() for a in (data.q, data.place, data.grasp)]
    table = saved.copy()
    for i, a in enumerate(angles):  # particle i uses grasp i: the TCP turned by angle a about an oblique axis
        tcp = np.eye(4)
        tcp[:3, :3], tcp[:3, 3] = R[i, case.twin.tcp].numpy(), p[i, case.twin.tcp].numpy()
        axis = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
        turn = np.eye(4)
        turn[:3, :3] = _axis_angle(axis, a)
        table[start + i] = _transform(np.linalg.inv(T0) @ tcp @ turn)
    yaw_free = np.c_[np.repeat(init[None, :3], N, 0), np.zeros(N)]  # released where it is: same target
    try:
        model.skeleton.object_from_tcp.assign(table)
        data.q.assign(q.reshape(N * 2 * M, -1))
        data.place.assign(yaw_free.astype(np.float32))
        data.grasp.assign(np.arange(N, dtype=np.int32))
        evaluate(model, data)
        got = data.terms.numpy()[pk.TERM_ROTATION]
    finally:
        model.skeleton.object_from_tcp.assign(saved)
        for a, v in zip((data.q, data.place, data.grasp), saved_batch):
            a.assign(v)
    s2 = np.sin(angles / 2) ** 2
    np.testing.assert_allclose(got, 2 * (np.sqrt(s2 + 1e-8) - 1e-4), atol=2e-6)


def _quat(xyzw: np.ndarray) -> np.ndarray:
    x, y, z, w = xyzw / np.linalg.norm(xyzw)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _axis_angle(axis: np.ndarray, a: float) -> np.ndarray:
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


def _transform(T: np.ndarray) -> np.ndarray:
    """[7] position, quaternion (x, y, z, w) of a rigid transform (as wp.transform's numpy())."""
    from scipy.spatial.transform import Rotation

    return np.r_[T[:3, 3], Rotation.from_matrix(T[:3, :3]).as_quat()].astype(np.float32)


def test_broadphase_bounds_enclose_the_solids(cases):
    """stack_3's first move releases b1 corner to corner onto b0 (same turn, overlapping along the cube's
    diagonal by 0 to 8 mm): OBJECT_OBJECT equals the twin's (no broadphase) at every overlap. With each
    object's bound enclosing only its spheres, a cube's corners stuck out of it by 2 mm and overlaps of 2 to
    3.7 mm (up to 1.7 mm of penetration, over the 1 mm tolerance) cost nothing."""
    case = cases["stack_3"]
    model, data = case.model, case.data
    saved = data.place.numpy().copy()
    b0 = model.objects.initial.numpy()[0].astype(np.float64)
    R0 = _quat(b0[3:])
    yaw0 = np.arctan2(R0[1, 0], R0[0, 0])
    R1 = _quat(model.objects.initial.numpy()[1].astype(np.float64)[3:])
    half = float(model.objects.solid_size.numpy()[0][0])
    place = saved.reshape(N, 2, 4).copy()
    overlaps = np.linspace(0.0, 0.008, N)
    for i, d in enumerate(overlaps):
        s = 2 * half - d / np.sqrt(3)
        place[i, 0, :3] = b0[:3] + R0 @ np.array([s, s, s])
        place[i, 0, 3] = yaw0 - np.arctan2(R1[1, 0], R1[0, 0])
    try:
        data.place.assign(place.reshape(-1, 4).astype(np.float32))
        k_terms = _kernel(case)[0]
        t_terms = _twin(case)[0]
    finally:
        data.place.assign(saved)
    assert (t_terms[pk.TERM_OBJECT_OBJECT][overlaps > 0.0025] > 4e-4).all()
    np.testing.assert_allclose(k_terms[pk.TERM_OBJECT_OBJECT], t_terms[pk.TERM_OBJECT_OBJECT], atol=TERM_ATOL)


def test_twin_step_descends(cases):
    """TwinOptimizer (forward, backward, torch Adam, projection) lowers the loss of the perturbed batch."""
    case = cases["pick_place"]
    q, place, grasp = (t.detach() for t in _inputs(case.data))
    opt = TwinOptimizer(case.twin, q, place, grasp, CONFIG)
    first = opt.step().item()
    for _ in range(20):
        last = opt.step().item()
    assert last < 0.8 * first
    assert (opt.q >= case.twin.lower - 1e-12).all() and (opt.q <= case.twin.upper + 1e-12).all()
