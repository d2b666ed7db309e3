"""Visualization as self-contained offline Meshcat HTML pages: `meshcat_scene` (a robot with its collision
spheres and world primitives), `replay` (an executed episode, animated from its Recording) and `motion` (one
planned motion in its planning world, `tiptop-warp motion-view`)."""
