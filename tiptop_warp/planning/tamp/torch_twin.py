"""A plain PyTorch-autograd twin of the particle costs (kernels/particles.py): the same 10 terms [TERM_COUNT, N]
and weighted loss from the same q [N * C, dof], place [N * M, 4] and grasp [N * M], read from the same model
tables (a ParticleModel's wp arrays, `.numpy()`), with forward kinematics by pytorch-kinematics (its own URDF
parse, independent of our FK kernel; it agrees with Newton's FK to 2e-7 m, ../shared/DESIGN.md section 3).

It is the reference the kernels' terms and tape gradients are tested against, and the baseline the kernel step
is timed against (`TwinOptimizer.step`: forward, backward and torch Adam, as `ParticleOptimizer.step`).
Everything is batched torch over particles; Python loops run only over links (inside pytorch-kinematics) and
over the movable objects (a handful, for their solid kinds). Poses are rotation matrices; the rotation term's
1 - <qa, qb>^2 is computed as sin^2 of half the angle of Ra^T Rb (torch_geometry.half_angle_sin2).

The kernels' broadphases are not replicated: the self-collision one skips a link pair whose bounding spheres
do not overlap, the robot-vs-movable and object-vs-object ones a pair whose bounds are at least the hinge's
buffer apart; as long as each bound encloses what it stands for (the links' spheres; an object's spheres and
its exact solid), such pairs cost exactly 0, so evaluating every pair gives the same value. Where a bound does
not enclose, the twin's terms and the kernels' differ (tests/test_tamp_twin.py has such a case).
"""

from __future__ import annotations

import contextlib
import io

import numpy as np
import pytorch_kinematics as pkin
import torch

from tiptop_warp.errors import TiptopError
from tiptop_warp.kernels import particles as pk
from tiptop_warp.planning.tamp.torch_geometry import (
    apply,
    half_angle_sin2,
    quat_matrix,
    sdf_box,
    sdf_capsule,
    sdf_cylinder,
    soft_norm,
    to_local,
)


class TwinError(TiptopError, ValueError):
    """The robot's URDF and the particle model do not fit together (a joint pytorch-kinematics cannot set)."""


class TorchTwin:
    """The cost terms of one ParticleModel in torch.

    Args:
        robot: the tiptop_warp Robot the model was built for (URDF, link names, joint names, gripper opening).
        model: the ParticleModel (kernels.particles), read back from its device arrays once.
        device: torch device; dtype: torch.float64 for a reference, torch.float32 for timing.
    """

    def __init__(self, robot, model: pk.ParticleModel, *, device: str = "cpu", dtype=torch.float64):
        self.device, self.dtype, self.moves = torch.device(device), dtype, model.moves
        with open(robot.config.urdf_path, "rb") as f, contextlib.redirect_stderr(io.StringIO()):
            # (its URDF parser writes a line per unknown attribute, such as the Panda's friction parameters)
            self.chain = pkin.build_chain_from_urdf(f.read()).to(dtype=dtype, device=self.device)
        names = self.chain.get_joint_parameter_names()
        fingers = set(robot.config.finger_joints)
        for name in names:
            if name not in robot.joint_names and name not in fingers:
                raise TwinError(f"URDF joint {name!r} is neither an arm joint nor a finger joint of {robot.name}")
        dof = len(robot.joint_names)
        self.columns = torch.tensor([robot.joint_names.index(n) if n in robot.joint_names else dof for n in names],
                                    device=self.device)
        self.finger_value = 0.5 * robot.gripper_opening  # [m] each finger
        self.link_names = list(robot.link_names)
        self.tcp = int(model.settings.tcp_link)
        s, o, k, w = model.settings, model.objects, model.skeleton, model.world
        t = self._t
        self.sphere_link = t(model.sphere_link.numpy(), torch.long)
        self.sphere_local, self.sphere_radius = t(model.spheres.local.numpy()), t(model.spheres.radius.numpy())
        self.finger_axis = t(s.finger_axis.numpy())
        self.robot_buffer, self.object_buffer, self.release_gap = s.robot_buffer, s.object_buffer, s.release_gap
        self.opening = s.model_opening
        pairs = model.groups.pairs.numpy().reshape(-1, 2)
        self.pair_a, self.pair_b = t(pairs[:, 0], torch.long), t(pairs[:, 1], torch.long)
        self.pair_r = t(model.groups.radius.numpy()[pairs].sum(1))
        self.world = self._world(w)
        # movable objects: per-sphere and per-footprint-point owners
        J = model.object_count
        counts, feet = o.sphere_count.numpy(), o.foot_count.numpy()
        self.sphere_obj = t(np.repeat(np.arange(J), counts), torch.long)
        self.obj_local, self.obj_radius = t(o.local.numpy()), t(o.radius.numpy())
        init = o.initial.numpy()
        self.R0, self.p0 = t(quat_matrix(init[:, 3:])), t(init[:, :3])
        self.below = t(o.below.numpy())
        self.foot_obj, self.foot = t(np.repeat(np.arange(J), feet), torch.long), t(o.foot.numpy())
        frame = o.solid_frame.numpy()
        self.solid_R, self.solid_p = t(quat_matrix(frame[:, 3:])), t(frame[:, :3])
        self.solid_kind, self.solid_size = o.solid_kind.numpy(), t(o.solid_size.numpy())
        self.part_obj = t(np.repeat(np.arange(J), o.solid_count.numpy()), torch.long)  # owner of each solid part
        # skeleton
        self.move_object = t(k.move_object.numpy(), torch.long)
        self.support_object = t(k.support_object.numpy(), torch.long)
        face = k.support_face.numpy()
        self.face_R, self.face_p = t(quat_matrix(face[:, 3:])), t(face[:, :3])
        self.face_half, self.face_round = t(k.support_half.numpy()), t(k.support_round.numpy(), torch.bool)
        self.pose_source = t(k.pose_source.numpy(), torch.long)
        self.grasp_start = t(k.grasp_start.numpy(), torch.long)
        g = k.object_from_tcp.numpy()
        self.grasp_R, self.grasp_p = t(quat_matrix(g[:, 3:])), t(g[:, :3])
        self.grasp_width = t(k.grasp_width.numpy())
        self.lower, self.upper, self.weights = t(model.lower.numpy()), t(model.upper.numpy()), t(model.weights.numpy())

    def _t(self, a, dtype=None) -> torch.Tensor:
        return torch.as_tensor(np.asarray(a), dtype=dtype or self.dtype, device=self.device)

    def _world(self, w) -> dict:
        """The fixed world's primitives as tensors (quaternions as matrices)."""
        box, cyl = w.box_world_from_box.numpy().reshape(-1, 7), w.cylinder_world_from_cylinder.numpy().reshape(-1, 7)
        t = self._t
        return {"box": (t(quat_matrix(box[:, 3:])), t(box[:, :3]), t(w.box_half_extents.numpy().reshape(-1, 3))),
                "plane": (t(w.plane_normals.numpy().reshape(-1, 3)), t(w.plane_offsets.numpy())),
                "sphere": (t(w.sphere_centres.numpy().reshape(-1, 3)), t(w.sphere_radii.numpy())),
                "capsule": (t(w.capsule_a.numpy().reshape(-1, 3)), t(w.capsule_b.numpy().reshape(-1, 3)),
                            t(w.capsule_radii.numpy())),
                "cylinder": (t(quat_matrix(cyl[:, 3:])), t(cyl[:, :3]), t(w.cylinder_radii.numpy()),
                             t(w.cylinder_half_heights.numpy()))}

    # ------------------------------------------------------------------ geometry
    def link_poses(self, q: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """World R [B, L, 3, 3] and p [B, L, 3] of every link (robot.link_names order) by pytorch-kinematics."""
        fixed = torch.full((q.shape[0], 1), self.finger_value, dtype=q.dtype, device=q.device)
        th = torch.cat([q, fixed], 1)[:, self.columns]
        frames = self.chain.forward_kinematics(th)
        T = torch.stack([frames[name].get_matrix() for name in self.link_names], 1)
        return T[..., :3, :3], T[..., :3, 3]

    def object_poses(self, place: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """world_from_object of every movable object at every time: R [N, M + 1, J, 3, 3], p [N, M + 1, J, 3]."""
        src = self.pose_source  # [M + 1, J]
        pl = place[:, src.clamp(min=0)]  # [N, M + 1, J, 4]
        c, s = torch.cos(pl[..., 3]), torch.sin(pl[..., 3])
        zero, one = torch.zeros_like(c), torch.ones_like(c)
        Rz = torch.stack([c, -s, zero, s, c, zero, zero, zero, one], -1).reshape(*c.shape, 3, 3)
        moved = (src >= 0)[None, :, :]
        R = torch.where(moved[..., None, None], Rz @ self.R0, self.R0.expand_as(Rz))
        p = torch.where(moved[..., None], pl[..., :3], self.p0.expand(pl.shape[:-1] + (3,)))
        return R, p

    def solid_clearance(self, x, radius, R, p) -> torch.Tensor:
        """Clearance [m] of spheres (x [..., Q, 3], radius [Q]) to every part of the movable objects' exact
        solids (a tray's base and walls), the objects placed at R [..., J, 3, 3], p [..., J, 3] (leading dims of x
        and R match): shape [..., Q, P] (part k belongs to object part_obj[k])."""
        Ro, po = R[..., self.part_obj, :, :], p[..., self.part_obj, :]
        Rs, ps = Ro @ self.solid_R, apply(Ro, po, self.solid_p)  # world_from_part
        out = []
        for j, kind in enumerate(self.solid_kind):  # P parts, a handful
            Rj, pj, size = Rs[..., j, :, :], ps[..., j, :], self.solid_size[j]
            d = to_local(Rj.unsqueeze(-3), pj.unsqueeze(-2), x)  # [..., Q, 3]
            if kind == int(pk.SOLID_BOX):
                e = d.abs() - size
                out.append(torch.linalg.vector_norm(e.clamp(min=0.0), dim=-1) + e.max(-1).values.clamp(max=0.0))
            elif kind == int(pk.SOLID_CYLINDER):
                radial = torch.linalg.vector_norm(d[..., :2], dim=-1) - size[0]  # gradient 0, not NaN, on the axis
                axial = d[..., 2].abs() - size[2]
                outside = torch.stack([radial.clamp(min=0.0), axial.clamp(min=0.0)], -1)
                out.append(torch.linalg.vector_norm(outside, dim=-1) + torch.maximum(radial, axial).clamp(max=0.0))
            else:
                out.append(torch.linalg.vector_norm(d, dim=-1) - size[0])
        return torch.stack(out, -1) - radius.unsqueeze(-1)

    def world_clearance(self, x: torch.Tensor, radius: torch.Tensor) -> list[torch.Tensor]:
        """Clearances [m] of spheres (x [..., 3], radius broadcast to x[..., 0]) to each fixed primitive, one
        tensor [..., K] per kind."""
        w, r = self.world, radius.unsqueeze(-1)
        return [sdf_box(x, *w["box"]) - r, x @ w["plane"][0].T - w["plane"][1] - r,
                torch.linalg.vector_norm(x.unsqueeze(-2) - w["sphere"][0], dim=-1) - w["sphere"][1] - r,
                sdf_capsule(x, *w["capsule"]) - r, sdf_cylinder(x, *w["cylinder"]) - r]

    # ------------------------------------------------------------------ the terms
    def terms(self, q: torch.Tensor, place: torch.Tensor, grasp: torch.Tensor) -> torch.Tensor:
        """Every term of every particle, shape [TERM_COUNT, N] (rows kernels.particles.TERM_*).

        Args:
            q: [N * C, dof] [rad] (C = 2M, particle-major); place: [N * M, 4] (x, y, z [m], yaw [rad]);
            grasp: [N * M] grasp index within the moved object's candidates (integer tensor).
        """
        M = self.moves
        C, N = 2 * M, place.shape[0] // M
        grasp = grasp.reshape(N, M).long()
        R, p = self.link_poses(q)
        R, p = R.reshape(N, C, *R.shape[1:]), p.reshape(N, C, *p.shape[1:])
        oR, op = self.object_poses(place.reshape(N, M, 4))
        out = [None] * pk.TERM_COUNT
        # grasp poses: config c of move m = c // 2 at time t = m + c % 2
        m_of_c = torch.arange(C, device=self.device) // 2
        t_of_c = m_of_c + torch.arange(C, device=self.device) % 2
        j_of_c = self.move_object[m_of_c]
        g = self.grasp_start[j_of_c] + grasp[:, m_of_c]  # [N, C]
        Ro, po = oR[:, t_of_c, j_of_c], op[:, t_of_c, j_of_c]  # [N, C, 3, 3]
        R_target, p_target = Ro @ self.grasp_R[g], apply(Ro, po, self.grasp_p[g])
        dp = p[:, :, self.tcp] - p_target
        sin2 = half_angle_sin2(R[:, :, self.tcp].transpose(-1, -2) @ R_target)
        out[pk.TERM_POSITION] = soft_norm((dp * dp).sum(-1)).sum(1)
        out[pk.TERM_ROTATION] = soft_norm(sin2).sum(1)
        qn = q.reshape(N, C, -1)
        excess = (qn - self.upper).clamp(min=0.0) + (self.lower - qn).clamp(min=0.0)
        out[pk.TERM_LIMITS] = (excess * excess).sum((1, 2))
        # robot sphere centres; at a release the fingers close to the grasp width
        Rs, ps = R[:, :, self.sphere_link], p[:, :, self.sphere_link]  # [N, C, S, ...]
        centres = apply(Rs, ps, self.sphere_local)
        width = self.grasp_width[g] * (torch.arange(C, device=self.device) % 2)  # zero at picks, unused there
        shift = torch.where(torch.arange(C, device=self.device) % 2 == 1, 0.5 * (width - self.opening), 0.0 * width)
        centres = centres + shift[..., None, None] * (Rs * self.finger_axis.unsqueeze(-2)).sum(-1)
        gap = torch.linalg.vector_norm(centres[:, :, self.pair_a] - centres[:, :, self.pair_b], dim=-1) - self.pair_r
        out[pk.TERM_SELF] = (-gap).clamp(min=0.0).sum((1, 2))
        hinge = lambda clr, buf: (buf - clr).clamp(min=0.0)  # noqa: E731
        out[pk.TERM_ROBOT_WORLD] = sum(hinge(c, self.robot_buffer).sum((1, 2, 3))
                                       for c in self.world_clearance(centres, self.sphere_radius))
        clr = self.solid_clearance(centres, self.sphere_radius, oR[:, t_of_c], op[:, t_of_c])  # [N, C, S, P]
        other = self.part_obj[None, :] != j_of_c[:, None]  # [C, P]
        out[pk.TERM_ROBOT_MOVABLE] = (hinge(clr, self.robot_buffer) * other[:, None, :]).sum((1, 2, 3))
        # the released objects, after each move (time m + 1)
        after_R, after_p = oR[:, 1:], op[:, 1:]  # [N, M, J, ...]
        mine = self.sphere_obj == self.move_object[:, None]  # [M, Q]
        xo = apply(after_R[:, :, self.sphere_obj], after_p[:, :, self.sphere_obj], self.obj_local)  # [N, M, Q, 3]
        out[pk.TERM_OBJECT_WORLD] = sum((hinge(c, self.object_buffer) * mine[..., None]).sum((1, 2, 3))
                                        for c in self.world_clearance(xo, self.obj_radius))
        clr = self.solid_clearance(xo, self.obj_radius, after_R, after_p)  # [N, M, Q, P]
        b = self.part_obj
        others = (b != self.move_object[:, None]) & (b != self.support_object[:, None])  # [M, P]
        out[pk.TERM_OBJECT_OBJECT] = (hinge(clr, self.object_buffer) * (mine[:, :, None] & others[:, None, :])
                                      ).sum((1, 2, 3))
        out[pk.TERM_SUPPORT], out[pk.TERM_RESTING] = self._support(oR, op)
        return torch.stack(out)

    def _support(self, oR, op) -> tuple[torch.Tensor, torch.Tensor]:
        """SUPPORT [N] (footprint excess [m]) and RESTING [N] (soft height error [m])."""
        M = self.moves
        m = torch.arange(M, device=self.device)
        s = self.support_object.clamp(min=0)
        movable = (self.support_object >= 0)[None, :]
        FR = torch.where(movable[..., None, None], oR[:, m, s] @ self.face_R, self.face_R.expand(oR.shape[0], M, 3, 3))
        Fp = torch.where(movable[..., None], apply(oR[:, m, s], op[:, m, s], self.face_p),
                         self.face_p.expand(op.shape[0], M, 3))  # world_from_face [N, M]
        after_R, after_p = oR[:, 1:], op[:, 1:]
        xf = apply(after_R[:, :, self.foot_obj], after_p[:, :, self.foot_obj], self.foot)  # [N, M, F, 3]
        local = to_local(FR.unsqueeze(-3), Fp.unsqueeze(-2), xf)
        half = self.face_half[:, None, :]  # [M, 1, 2]
        disc = (torch.sqrt(local[..., 0] ** 2 + local[..., 1] ** 2 + 1.0e-12) - half[..., 0]).clamp(min=0.0)
        rect = (local[..., :2].abs() - half).clamp(min=0.0).sum(-1)
        outside = torch.where(self.face_round[:, None], disc, rect)
        mine = self.foot_obj == self.move_object[:, None]  # [M, F]
        j = self.move_object
        height = after_p[:, m, j, 2] - self.below[j] - Fp[..., 2]
        e = height - self.release_gap
        return (outside * mine).sum((1, 2)), soft_norm(e * e).sum(1)

    def loss(self, terms: torch.Tensor) -> torch.Tensor:
        """Sum over terms and particles of weight * term (kernels.particles.weighted_sum_kernel)."""
        return (self.weights[:, None] * terms).sum()


class TwinOptimizer:
    """`ParticleOptimizer`'s step in torch: terms, loss, autograd backward, torch Adam (lr_q for configurations,
    lr_place for placements, each decayed by lr_decay per step) and the same box projection.

    Args:
        twin: the TorchTwin; q [N * C, dof], place [N * M, 4], grasp [N * M]: starting values (NumPy or
        tensors, copied); config: the TampConfig (learning rates); place_range [m]: placement box half size.
    """

    def __init__(self, twin: TorchTwin, q, place, grasp, config, *, place_range: float = 2.0):
        t = twin._t
        self.twin, self.config, self.steps = twin, config, 0
        self.q = t(q).clone().requires_grad_(True)
        self.place = t(place).clone().requires_grad_(True)
        self.grasp = t(grasp, torch.long)
        rows = self.q.shape[0] // (2 * twin.moves)
        self.place_lo = t(np.tile([-place_range] * 3 + [-4 * np.pi], (rows * twin.moves, 1)))
        self.adam = torch.optim.Adam([{"params": [self.q], "lr": config.lr_q},
                                      {"params": [self.place], "lr": config.lr_place}], betas=(0.9, 0.999), eps=1e-8)

    def step(self) -> torch.Tensor:
        """One step of every particle; returns the loss before it (a device tensor: nothing is synchronized)."""
        self.adam.zero_grad(set_to_none=False)
        loss = self.twin.loss(self.twin.terms(self.q, self.place, self.grasp))
        loss.backward()
        decay = self.config.lr_decay ** self.steps
        self.adam.param_groups[0]["lr"], self.adam.param_groups[1]["lr"] = self.config.lr_q * decay, \
            self.config.lr_place * decay
        self.adam.step()
        with torch.no_grad():
            self.q.copy_(torch.maximum(torch.minimum(self.q, self.twin.upper), self.twin.lower))
            self.place.copy_(torch.maximum(torch.minimum(self.place, -self.place_lo), self.place_lo))
        self.steps += 1
        return loss.detach()


def twin_step(optimizer: TwinOptimizer) -> torch.Tensor:
    """One forward + backward + Adam step of the twin (what benchmarks/tamp.py times)."""
    return optimizer.step()
