"""The wrist stereo camera of a SimWorld: a rectified RGB pair, ground-truth depth and instance ids, rendered by
Newton's ray-traced SensorCamera and packed into an Observation.

Frames: the mount gives the left camera's OpenCV optical frame (x right, y down, z forward) in the hand link;
SensorCamera looks down its local -Z with +Y up (OpenGL), so a camera of world rotation R_cv is handed to it as
R_gl = R_cv @ diag(1, -1, -1). The right camera has the left one's rotation, `baseline` metres along its +x.

Pixels: Newton casts the ray of pixel (u, v) through the image point (u + 0.5, v + 0.5); the rays are built with
the principal point shifted by half a pixel so that pixel (u, v) sees exactly the ray of K^-1 [u, v, 1] (OpenCV's
pixel-centre convention, the one Observation documents).

Textures: stereo matching needs texture (flat colours gave > 80 mm SGBM error). The table gets a checkerboard
and every object a finer one, tinted by its colour; square brightnesses are jittered at random (seeded by the
owner's name) and carry fine noise, so the patterns are not periodic and the matcher has no false minima a
period away.
"""

from __future__ import annotations

import time
import warnings
import zlib

import numpy as np
import warp as wp
from newton.sensors import SensorCamera

from tiptop_warp.errors import SceneError
from tiptop_warp.observation import BACKGROUND_ID, ROBOT_ID, Observation
from tiptop_warp.robot.config import CameraMount

TEXTURES = ("checker", "speckle")  # texture names a table or object may declare ("" or None: flat colour)
TABLE_SQUARE = 0.025  # [m] checker square on the table
OBJECT_SQUARE = 0.01  # [m] checker square on objects
GL_FROM_CV = np.diag([1.0, -1.0, -1.0])


def texture_image(name: str, seed: int, square: float, subdivisions: int = 4) -> np.ndarray:
    """An RGBA texture covering 1 m x 1 m of a surface (SensorCamera maps local metres to texture coordinates).

    Args:
        name: "checker" (alternating light / dark squares) or "speckle" (squares of random brightness).
        seed: random seed of the brightness jitter and the fine noise.
        square: side of a square [m] (rounded so that a whole number of squares spans 1 m).
        subdivisions: texels per square side; each texel gets a little noise of its own.

    Returns:
        uint8 grey texels, shape [n * subdivisions, n * subdivisions, 4] with n = round(1 / square).
    """
    if name not in TEXTURES:
        raise SceneError(f"unknown texture {name!r}; known textures: {', '.join(TEXTURES)}")
    rng = np.random.default_rng(seed)
    n = max(2, int(round(1.0 / square)))
    if name == "checker":
        light = (np.add.outer(np.arange(n), np.arange(n)) % 2).astype(bool)
        level = np.where(light, rng.uniform(0.75, 1.0, (n, n)), rng.uniform(0.35, 0.6, (n, n)))
    else:
        level = rng.uniform(0.35, 1.0, (n, n))
    level = np.kron(level, np.ones((subdivisions, subdivisions)))
    level = np.clip(level + rng.uniform(-0.06, 0.06, level.shape), 0.0, 1.0)
    grey = np.round(255 * level).astype(np.uint8)
    return np.ascontiguousarray(np.stack([grey, grey, grey, np.full_like(grey, 255)], axis=-1))


def _seed(name: str, seed: int) -> int:
    return zlib.crc32(name.encode()) ^ (int(seed) & 0xFFFFFFFF)


class StereoCamera:
    """The stereo pair on the robot's hand, rendering the world's current state.

    Args:
        world: the SimWorld to look at (tiptop_warp.sim.world.SimWorld).
        mount: where the camera sits and its intrinsics; None: the robot config's camera.
        object_texture: texture of objects whose spec declares none ("checker", "speckle", or None for flat).
        seed: varies the random texture jitter (per owner it is also seeded by the owner's name).
        shadows: cast shadows from the default directional light (costs render time).

    Attributes:
        width, height: image size [px]; K: intrinsics [px], shape [3, 3]; baseline [m].
        instance_names: instance id -> "table" / object name (objects numbered in scene order from 1).
        shape_instance: instance id of each shape, int32, shape [shape_count].
        textured: whether per-owner textures are in use (False: Newton's grey checker fallback).
        last_render_seconds: wall time of the last render (both views, all outputs) [s].
    """

    def __init__(self, world, mount: CameraMount | None = None, *, object_texture: str | None = "checker",
                 seed: int = 0, shadows: bool = False):
        self.world = world
        self.mount = mount = world.config.camera if mount is None else mount
        self.width, self.height = int(mount.width), int(mount.height)
        self.K = np.array(mount.intrinsics, dtype=np.float64)
        self.baseline = float(mount.baseline)
        self.ee_from_cam = np.array(mount.ee_from_cam, dtype=np.float64)
        world.link_pose(mount.ee_link)  # SceneError now if the mount names a link the robot lacks
        model = world.model
        self._sensor = SensorCamera(model)
        self._sensor.create_default_light(enable_shadows=shadows)
        self._config = SensorCamera.RenderConfig(enable_textures=True, enable_shadows=shadows)
        self.textured = self._install_textures(object_texture, seed)
        device = self._sensor.device
        fx, fy, cx, cy = self.K[0, 0], self.K[1, 1], self.K[0, 2], self.K[1, 2]
        self._rays = SensorCamera.compute_camera_rays_pinhole_opencv(
            self.width, self.height, float(fx), float(fy), float(cx) + 0.5, float(cy) + 0.5, device=device)
        self._xforms = wp.zeros(2, dtype=wp.transformf, device=device)
        self._worlds = wp.zeros(2, dtype=wp.int32, device=device)  # both views render world 0
        self._color = self._sensor.allocate_image_color(2, self.width, self.height)
        self._depth = self._sensor.allocate_image_depth_forward(2, self.width, self.height)
        self._shape = self._sensor.allocate_image_shape_index(2, self.width, self.height)
        self.instance_names = {0: "table"} | {i + 1: name for i, name in enumerate(world.objects)}
        ids = {v: k for k, v in self.instance_names.items()}
        robot_links = set(world.robot.link_bodies)
        self.shape_instance = np.full(model.shape_count, BACKGROUND_ID, dtype=np.int32)
        for s, owner in world.shape_owner.items():
            self.shape_instance[s] = ids.get(owner, ROBOT_ID if owner in robot_links else BACKGROUND_ID)
        self.last_render_seconds = float("nan")

    # ---------------------------------------------------------------- textures
    def _owner_textures(self, object_texture: str | None) -> dict[int, tuple[str, str, float]]:
        """shape -> (texture name, owner, square [m]) for every textured shape."""
        world, out = self.world, {}
        table = world.scene.table.texture
        if table:
            out[world.table_shape] = (table, "table", TABLE_SQUARE)
        for name, handles in world.objects.items():
            texture = world.scene.object(name).texture or object_texture
            if texture:
                for s in handles.shapes:
                    out[s] = (texture, name, OBJECT_SQUARE)
        return out

    def _install_textures(self, object_texture: str | None, seed: int) -> bool:
        """Give each textured owner its own pattern; returns False if only Newton's grey checker could be set."""
        wanted = self._owner_textures(object_texture)
        images = {}
        for name, owner, square in set(wanted.values()):
            images[(name, owner)] = texture_image(name, _seed(owner, seed), square,
                                                  subdivisions=4 if owner == "table" else 2)
        if not wanted:
            return True
        # The public API: one grey checkerboard (3.1 cm squares) for the whole selection.
        self._sensor.assign_checkerboard_material(shape_indices=sorted(wanted), resolution=64, checker_size=2)
        try:  # Newton 1.8 has no public per-shape texture call: extend the table assign_checkerboard fills.
            rc = self._sensor._render_context
            texture_data = rc._texture_data.dtype  # the TextureData wp.struct
            shape_ids = rc._shape_texture_ids.numpy().copy()
            slots = {}
            for key, image in images.items():
                data = texture_data()
                data.texture = wp.Texture2D(image, filter_mode=wp.TextureFilterMode.CLOSEST,
                                            address_mode=wp.TextureAddressMode.WRAP, normalized_coords=True,
                                            dtype=wp.uint8, num_channels=4, device=rc.device)
                data.repeat = wp.vec2f(1.0, 1.0)
                slots[key] = len(rc._texture_data_source)
                rc._texture_data_source.append(data)
            for s, (name, owner, _) in wanted.items():
                shape_ids[s] = slots[(name, owner)]
            rc._texture_data = wp.array(rc._texture_data_source, dtype=texture_data, device=rc.device)
            rc._shape_texture_ids = wp.array(shape_ids, dtype=wp.int32, device=rc.device)
            return True
        except (AttributeError, IndexError, TypeError) as e:
            warnings.warn(f"per-object camera textures unavailable in this Newton version ({e}); textured shapes "
                          f"show Newton's grey checkerboard", RuntimeWarning, stacklevel=3)
            return False

    # ---------------------------------------------------------------- rendering
    def poses(self) -> tuple[np.ndarray, np.ndarray]:
        """world_from_cam of the left and the right camera (OpenCV optical frames) now, each shape [4, 4]."""
        left = self.world.link_pose(self.mount.ee_link) @ self.ee_from_cam
        right = left.copy()
        right[:3, 3] += self.baseline * left[:3, 0]
        return left, right

    def render(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Render both views of the current state.

        Returns:
            (rgb, depth, instance_ids): uint8 [2, H, W, 3]; depth along the optical axis [m], float32 [2, H, W]
            (0 where nothing is seen); int32 [2, H, W]. Views of reused buffers: valid until the next render.
        """
        start = time.perf_counter()
        xf = np.empty((2, 7), dtype=np.float32)
        for k, T in enumerate(self.poses()):
            R = T[:3, :3] @ GL_FROM_CV
            xf[k, :3] = T[:3, 3]
            xf[k, 3:] = list(wp.quat_from_matrix(wp.mat33(*R.ravel().tolist())))
        self._xforms.assign(xf)
        state = self.world.state
        self.world.model.bvh_refit_shapes(state)
        self._sensor.update(state, self._xforms, self._rays, color_image=self._color,
                            forward_depth_image=self._depth, shape_index_image=self._shape,
                            world_indices=self._worlds, render_config=self._config)
        wp.synchronize_device(self._sensor.device)
        rgba = self._color.numpy().view(np.uint8).reshape(2, self.height, self.width, 4)
        shape = self._shape.numpy()
        ids = np.where(shape < len(self.shape_instance),
                       self.shape_instance[np.minimum(shape, len(self.shape_instance) - 1)], BACKGROUND_ID)
        self.last_render_seconds = time.perf_counter() - start
        return rgba[..., :3], self._depth.numpy(), ids.astype(np.int32, copy=False)

    def observe(self, instruction: str, *, oracle: bool = True) -> Observation:
        """Render the pair now and pack it with the camera pose, the arm configuration and `instruction`;
        `oracle` adds the left camera's ground-truth depth and instance ids."""
        rgb, depth, ids = self.render()
        world_from_cam, _ = self.poses()
        extra = dict(depth=depth[0], instance_ids=ids[0], instance_names=self.instance_names) if oracle else {}
        return Observation(rgb=rgb, K=self.K, baseline=self.baseline, world_from_cam=world_from_cam,
                           q0=self.world.q(), instruction=instruction, **extra)
