"""Planning: everything between the scene's objects and a Plan the controller executes.

`timing` (Ruckig time-parameterization), `world` (PlanningWorld: MoveIt-style primitives and a held object),
`moveit_yaml` (MoveIt planning-scene / MotionPlanRequest loaders), `scripted` (the scripted pick-and-place
planner of the scenarios) and `motion/` (collision-free motion generation: checker, sampling planners,
trajectory optimization, `plan_motion`, motion-bench). The cuTAMP particle planner comes next (see the issues).
"""
