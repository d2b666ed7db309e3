"""Which cells of an object's height-map grid other objects hide from the camera.

A can standing in a tray hides the floor and the rim behind it: the tray's points stop at the can's shadow, and
the footprint they leave has a corner cut off. A cell is hidden when the camera ray to its centre at a given
height meets a pixel of another object (objects stand on the table, so such a pixel is nearer the camera than
the cell) or leaves the image; the container fit (shapes._fit_container) then neither fits its outline to the
boundary there nor scores its shapes on those cells.
"""

from __future__ import annotations

import numpy as np

from tiptop_warp.perception.outline import CameraView, project


def hidden_cells(shape: tuple[int, int], origin: np.ndarray, cell: float, height: float,
                 world_from_table: np.ndarray, own_pixels: np.ndarray, view: CameraView) -> np.ndarray:
    """Cells [nx, ny] of a height-map grid (cell (0, 0)'s corner at table-frame `origin` [2], side `cell` [m]) whose
    centre `height` [m] above the table projects onto a pixel another object takes (view.taken, less the object's
    own pixels `own_pixels`, flat indices) or outside the image; bool [nx, ny]."""
    H, W = view.lab.shape[:2]
    i, j = np.meshgrid(np.arange(shape[0]), np.arange(shape[1]), indexing="ij")
    local = np.column_stack([origin[0] + (i.ravel() + 0.5) * cell, origin[1] + (j.ravel() + 0.5) * cell,
                             np.full(i.size, height), np.ones(i.size)])
    uv = np.floor(project((local @ world_from_table.T)[:, :3], view)).astype(int)
    inside = (uv[:, 0] >= 0) & (uv[:, 0] < W) & (uv[:, 1] >= 0) & (uv[:, 1] < H)
    others = view.taken.copy()
    others[np.asarray(own_pixels, int)] = False
    hidden = ~inside
    hidden[inside] = others[uv[inside, 1] * W + uv[inside, 0]]
    return hidden.reshape(shape)
