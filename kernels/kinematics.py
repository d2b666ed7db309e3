"""Batched forward kinematics of a kinematic tree, and world-frame collision-sphere centres.

The tree is a flat table of links in topological order (every parent before its children). Each link hangs
off its parent through a fixed transform `parent_from_joint` followed by the motion of one joint (fixed,
revolute about `axis`, or prismatic along `axis`). A joint's value is `q[i, q_index]` when the joint is
actuated (q_index >= 0) and `q_fixed` otherwise (e.g. the finger joints of a gripper held at one width).

Both kernels are differentiable with `wp.Tape`: the link loop reads poses it wrote earlier in the same
thread, and Warp's reverse pass visits links children-first, so every parent's adjoint is complete before
it is propagated on (checked against finite differences in tests/test_kinematics.py).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import warp as wp

from .poses import matrix_to_transform, transforms_to_matrices  # noqa: F401  (re-exported)

JOINT_FIXED = wp.constant(0)
JOINT_REVOLUTE = wp.constant(1)
JOINT_PRISMATIC = wp.constant(2)


@wp.func
def joint_motion(joint_type: int, axis: wp.vec3, value: float):
    """Transform from a joint frame to its child link frame for a joint value [rad or m]."""
    if joint_type == JOINT_REVOLUTE:
        return wp.transform(wp.vec3(0.0), wp.quat_from_axis_angle(axis, value))
    if joint_type == JOINT_PRISMATIC:
        return wp.transform(axis * value, wp.quat_identity())
    return wp.transform_identity()


@wp.func
def joint_value(q: wp.array2d(dtype=float), i: int, q_index: int, q_fixed: float):
    if q_index >= 0:
        return q[i, q_index]
    return q_fixed


@wp.func
def fk_tree(
    q: wp.array2d(dtype=float),
    i: int,
    base_pose: wp.transform,
    link_parent: wp.array(dtype=int),
    link_parent_from_joint: wp.array(dtype=wp.transform),
    link_joint_type: wp.array(dtype=int),
    link_joint_axis: wp.array(dtype=wp.vec3),
    link_q_index: wp.array(dtype=int),
    link_q_fixed: wp.array(dtype=float),
    link_pose: wp.array2d(dtype=wp.transform),
):
    """World pose of every link of configuration row i, written to link_pose[i, :] (parents first)."""
    for l in range(link_parent.shape[0]):
        value = joint_value(q, i, link_q_index[l], link_q_fixed[l])
        local = link_parent_from_joint[l] * joint_motion(link_joint_type[l], link_joint_axis[l], value)
        p = link_parent[l]
        if p < 0:
            link_pose[i, l] = base_pose * local
        else:
            link_pose[i, l] = link_pose[i, p] * local


@wp.struct
class LinkTree:
    """A robot's kinematic tree as one kernel argument (fields as fk_links_kernel's link_* arguments; built by
    `link_tree` over the same device arrays as a KinematicArrays, so a gripper-opening update reaches it)."""

    base_pose: wp.transform                        # world_from_root
    parent: wp.array(dtype=int)                    # [L], -1 for the root
    parent_from_joint: wp.array(dtype=wp.transform)  # [L]
    joint_type: wp.array(dtype=int)                # [L]
    joint_axis: wp.array(dtype=wp.vec3)            # [L] unit axis in the joint frame
    q_index: wp.array(dtype=int)                   # [L] column of q, -1 if not actuated
    q_fixed: wp.array(dtype=float)                 # [L] value of non-actuated joints


@wp.func
def fk_link_tree(q: wp.array2d(dtype=float), i: int, tree: LinkTree, link_pose: wp.array2d(dtype=wp.transform)):
    """`fk_tree` over a LinkTree: world pose of every link of configuration row i into link_pose[i, :]."""
    fk_tree(q, i, tree.base_pose, tree.parent, tree.parent_from_joint, tree.joint_type, tree.joint_axis,
            tree.q_index, tree.q_fixed, link_pose)


@wp.kernel
def fk_links_kernel(
    # In:
    q: wp.array2d(dtype=float),                          # [N, dof] joint positions [rad or m]
    base_pose: wp.transform,                             # world_from_root
    link_parent: wp.array(dtype=int),                    # [L], -1 for the root
    link_parent_from_joint: wp.array(dtype=wp.transform),  # [L]
    link_joint_type: wp.array(dtype=int),                # [L]
    link_joint_axis: wp.array(dtype=wp.vec3),            # [L] unit axis in the joint frame
    link_q_index: wp.array(dtype=int),                   # [L] column of q, -1 if not actuated
    link_q_fixed: wp.array(dtype=float),                 # [L] value of non-actuated joints
    # Out:
    link_pose: wp.array2d(dtype=wp.transform),           # [N, L] world_from_link
):
    fk_tree(q, wp.tid(), base_pose, link_parent, link_parent_from_joint, link_joint_type, link_joint_axis,
            link_q_index, link_q_fixed, link_pose)


@wp.kernel
def sphere_centres_kernel(
    # In:
    link_pose: wp.array2d(dtype=wp.transform),   # [N, L]
    sphere_link: wp.array(dtype=int),            # [S] link index of each sphere
    sphere_local: wp.array(dtype=wp.vec3),       # [S] centre in its link frame [m]
    # Out:
    centres: wp.array2d(dtype=wp.vec3),          # [N, S] world-frame centres [m]
):
    i, s = wp.tid()
    centres[i, s] = wp.transform_point(link_pose[i, sphere_link[s]], sphere_local[s])


@dataclasses.dataclass
class KinematicArrays:
    """Device-side tables of one robot's kinematic tree and sphere model (see the module docstring)."""

    link_parent: wp.array
    link_parent_from_joint: wp.array
    link_joint_type: wp.array
    link_joint_axis: wp.array
    link_q_index: wp.array
    link_q_fixed: wp.array
    sphere_link: wp.array
    sphere_local: wp.array
    sphere_radius: wp.array
    base_pose: wp.transform
    device: str

    @property
    def link_count(self) -> int:
        return self.link_parent.shape[0]

    @property
    def sphere_count(self) -> int:
        return self.sphere_link.shape[0]


def link_tree(arrays: KinematicArrays) -> LinkTree:
    """The LinkTree struct over a KinematicArrays' link tables (the same device arrays, not copies)."""
    out = LinkTree()
    out.base_pose = arrays.base_pose
    out.parent, out.parent_from_joint = arrays.link_parent, arrays.link_parent_from_joint
    out.joint_type, out.joint_axis = arrays.link_joint_type, arrays.link_joint_axis
    out.q_index, out.q_fixed = arrays.link_q_index, arrays.link_q_fixed
    return out


def joint_motion_matrix(joint_type: int, axis: np.ndarray, value: float) -> np.ndarray:
    """Host (NumPy, float64) twin of `joint_motion`: the 4x4 motion of a joint at `value` [rad or m]."""
    M = np.eye(4)
    if joint_type == int(JOINT_REVOLUTE):
        k = np.asarray(axis, np.float64) / np.linalg.norm(axis)
        K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
        M[:3, :3] = np.eye(3) + np.sin(value) * K + (1.0 - np.cos(value)) * (K @ K)  # Rodrigues
    elif joint_type == int(JOINT_PRISMATIC):
        M[:3, 3] = np.asarray(axis, np.float64) * value
    return M


@dataclasses.dataclass(frozen=True)
class FoldedChain:
    """A serial chain of links reduced to its actuated joints (`fold_chain`), as NumPy float64.

    FK along it is X = base; X = X @ joint_from_previous[j] @ motion(joint_type[j], joint_axis[j],
    q[q_column[j]]) for each joint j in order; X = X @ tip.

    Attributes:
        joint_from_previous: joint j's frame in the child frame of joint j - 1 (the chain's root frame for
            j = 0), every fixed transform and held joint between them folded in, shape [J, 4, 4].
        joint_axis [J, 3], joint_type [J], q_column [J]: axis (joint frame), type and q column of joint j.
        tip: the chain's last frame in the child frame of its last actuated joint, shape [4, 4].
    """

    joint_from_previous: np.ndarray
    joint_axis: np.ndarray
    joint_type: np.ndarray
    q_column: np.ndarray
    tip: np.ndarray


def fold_chain(chain, parent_from_joint, joint_type, joint_axis, q_index, q_fixed) -> FoldedChain:
    """Fold the links `chain` (indices root -> tip into the link table: parent_from_joint [L, 4, 4],
    joint_type [L], joint_axis [L, 3], q_index [L], q_fixed [L]) onto its actuated joints (q_index >= 0)."""
    pre, axes, types, cols, X = [], [], [], [], np.eye(4)
    for l in chain:
        X = X @ parent_from_joint[l]
        if q_index[l] >= 0:
            pre.append(X)
            axes.append(np.asarray(joint_axis[l], np.float64))
            types.append(int(joint_type[l]))
            cols.append(int(q_index[l]))
            X = np.eye(4)
        else:
            X = X @ joint_motion_matrix(int(joint_type[l]), joint_axis[l], float(q_fixed[l]))
    return FoldedChain(np.asarray(pre).reshape(-1, 4, 4), np.asarray(axes).reshape(-1, 3),
                       np.asarray(types, np.int32), np.asarray(cols, np.int32), X)


def fk_links(arrays: KinematicArrays, q: wp.array, link_pose: wp.array) -> None:
    """Launch batched FK: q [N, dof] -> link_pose [N, L] (world_from_link)."""
    wp.launch(fk_links_kernel, dim=q.shape[0], device=arrays.device,
              inputs=[q, arrays.base_pose, arrays.link_parent, arrays.link_parent_from_joint,
                      arrays.link_joint_type, arrays.link_joint_axis, arrays.link_q_index, arrays.link_q_fixed],
              outputs=[link_pose])


def sphere_centres(arrays: KinematicArrays, link_pose: wp.array, centres: wp.array) -> None:
    """Launch: link_pose [N, L] -> world sphere centres [N, S]."""
    wp.launch(sphere_centres_kernel, dim=(link_pose.shape[0], arrays.sphere_count), device=arrays.device,
              inputs=[link_pose, arrays.sphere_link, arrays.sphere_local], outputs=[centres])
