"""tiptop-warp: table-top task-and-motion planning on hand-written Warp kernels, simulated in Newton."""

__version__ = "0.1.0"
