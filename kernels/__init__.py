"""Hand-written Warp kernels with their host-side launch wrappers.

Kernels here import warp and numpy only, never `tiptop_warp`: the package calls them, not the other way.
"""
