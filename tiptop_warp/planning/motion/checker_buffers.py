"""Device buffers and the recorded kernel launch of the collision checker (checker.py).

An edge query writes one fixed-size record per edge (`_record_dtype`: both ends, first sample, visiting
stride, group and the group's preset failure) into one staging buffer that the kernel reads through strided
views (`_FIELDS`); a configuration query uses the configuration and clearance buffers. On a GPU the host side
is pinned staging memory, on the CPU it is the device memory itself (`Buffers`). The buffers are shared by
every checker of a robot and grown by doubling (`shared_buffers`); each checker records the fused kernel over
them once (kernels.validity.RecordedCheck, with `kernel_buffers` as the buffer arguments) and relaunches it
repacking only the scalars that changed.
"""

from __future__ import annotations

import weakref

import numpy as np
import warp as wp

MIN_SAMPLES, MIN_EDGES = 1 << 13, 1 << 10  # smallest device buffers [configurations], [edges]


def _record_dtype(dof: int) -> np.dtype:
    """One edge as the kernel reads it: ends [rad] (float32), first sample, stride, group, group failure."""
    return np.dtype([("qa", "<f4", (dof,)), ("qb", "<f4", (dof,)), ("offset", "<i4"), ("stride", "<i4"),
                     ("group", "<i4"), ("fail", "<i4")])


_FIELDS = {"edge_qa": "qa", "edge_qb": "qb", "edge_offsets": "offset", "edge_strides": "stride",
           "edge_group": "group", "group_fail": "fail"}


class Buffers:
    """Device buffers for `samples` configurations and `edges` edge records, and their host side (pinned
    staging on a GPU, the device memory itself on the CPU)."""

    def __init__(self, device, dof: int, n_links: int, samples: int, edges: int):
        self.samples, self.edges, self.dof = samples, edges, dof
        self.record = _record_dtype(dof)
        self.words = self.record.itemsize // 4
        self.device = wp.get_device(device)
        self.records = wp.zeros((edges + 1) * self.words, dtype=wp.int32, device=device)
        self.q = wp.zeros((samples, dof), dtype=float, device=device)
        self.clearance = wp.zeros(samples, dtype=float, device=device)
        self.link_pose = wp.empty((samples, n_links), dtype=wp.transform, device=device)
        self.running = wp.zeros(1, dtype=float, device=device)  # the kernel's running minimum (mode 2)
        self.fields = {arg: self._field(name) for arg, name in _FIELDS.items()}
        self.staged = not self.device.is_cpu
        self.stream = self.device.stream if self.staged else None
        host = self._pinned if self.staged else (lambda a: a)
        self._host = {"records": host(self.records), "q": host(self.q), "clearance": host(self.clearance)}
        self.host_records = self._host["records"].numpy().view(self.record)
        self.host_q = self._host["q"].numpy()
        self.host_clearance = self._host["clearance"].numpy()

    def _field(self, name: str) -> wp.array:
        """A strided device view of one record field: [edges (+1 for offsets)] or [edges, dof]."""
        dtype, offset = self.record.fields[name]
        rows = self.edges + 1 if name == "offset" else self.edges
        ptr = self.records.ptr + offset
        if dtype.shape:
            return wp.array(ptr=ptr, dtype=float, shape=(rows, self.dof), strides=(self.record.itemsize, 4),
                            device=self.device)
        return wp.array(ptr=ptr, dtype=int, shape=(rows,), strides=(self.record.itemsize,), device=self.device)

    @staticmethod
    def _pinned(a: wp.array) -> wp.array:
        return wp.empty(a.shape, dtype=a.dtype, device="cpu", pinned=True)

    def put(self, name: str, count: int) -> None:
        """Send the first `count` entries (records or configurations) of a staging buffer to the device."""
        if self.staged and count:
            dev = self.records if name == "records" else self.q
            wp.copy(dev, self._host[name], count=count * (self.words if name == "records" else self.dof))

    def get(self, name: str, count: int) -> np.ndarray:
        """The first `count` clearances [m] or records, copied to the host (waits for the device)."""
        words = self.words if name == "records" else 1
        if self.staged and count:
            wp.copy(self._host[name], self.records if name == "records" else self.clearance, count=count * words)
            wp.synchronize_stream(self.stream)
        host = self.host_records if name == "records" else self.host_clearance
        return host[:count].copy()


_BUFFERS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def shared_buffers(robot, samples: int, edges: int) -> Buffers:
    """The robot's device buffers, replaced by larger ones (capacities doubled) when too small."""
    buf = _BUFFERS.get(robot)
    if buf is None or buf.samples < samples or buf.edges < edges:
        grow = lambda need, have, least: max(have, least, 1 << int(np.ceil(np.log2(max(need, 1)))))
        have_s, have_e = (buf.samples, buf.edges) if buf is not None else (0, 0)
        buf = _BUFFERS[robot] = Buffers(robot.device, robot.dof, len(robot.link_names),
                                         grow(samples, have_s, MIN_SAMPLES), grow(edges, have_e, MIN_EDGES))
    return buf


def kernel_buffers(buffers: Buffers) -> dict:
    """The fused kernel's buffer arguments by name: configurations, scratch poses, clearances, running minimum,
    edge records."""
    return dict(q=buffers.q, link_pose=buffers.link_pose, clearance=buffers.clearance, running=buffers.running,
                **buffers.fields)
