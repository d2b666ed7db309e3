"""Observation -> SceneModel + goal: depth, point cloud, table, objects, shapes, grasps and grounding."""
