"""Planning: time-parameterization now; the cuTAMP particle planner and motion generation follow."""
