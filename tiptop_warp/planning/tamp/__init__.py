"""Task and motion planning with particles (cuTAMP, Shen et al., RSS 2025), on Warp kernels.

problem (YAML problem files -> TampProblem) -> skeleton (plan skeletons over Pick / Place, breadth first)
-> particles (per skeleton, a batch of continuous parameters optimized by Adam on kernels/particles.py costs)
-> refine (the best satisfying particles into collision-free, Ruckig-timed motions) -> Plan.
"""
