"""What an object looks like, in words: its colour name from its pixels, and its Attributes.

Colour is named in CIELAB (D65), computed here from sRGB with NumPy. A camera image of a textured, shaded object
spans a wide range of lightness (the rendered objects carry a checkerboard tinted by their colour, and faces turned
away from the light are dark), while its hue stays put. So the name is decided in two steps:

1. the object's *lit* colour: the mean Lab of its lightest quarter of pixels (the light squares on lit faces;
   a mean of a, b is the chroma-weighted circular mean of the hue);
2. achromatic (white / grey / black by lightness) when that colour's chroma is low, else the reference colour of
   nearest hue (red, orange, yellow, green, blue, purple, pink); orange or yellow hues that are dark are brown.

The hue bins are centred on the Lab hues of the sRGB references in REFERENCE_RGB (checked against cv2.cvtColor in
tests/test_grounding.py). Lightness thresholds are on the lit colour, which a dim render puts 10-20 L below the
colour's nominal lightness: a dark grey tray (0.3, 0.3, 0.3), L 32 nominally, is seen at L about 26.
"""

from __future__ import annotations

import numpy as np

from tiptop_warp.perception.types import Attributes, PerceptionError

COLOUR_NAMES = ("red", "orange", "yellow", "green", "blue", "purple", "pink", "brown", "white", "grey", "black")

# Typical sRGB of each name (floats in [0, 1]); what the hue bins below are centred on.
REFERENCE_RGB = {
    "red": (0.8, 0.1, 0.1), "orange": (1.0, 0.55, 0.1), "yellow": (0.95, 0.85, 0.15), "green": (0.15, 0.6, 0.2),
    "blue": (0.15, 0.35, 0.85), "purple": (0.5, 0.2, 0.65), "pink": (1.0, 0.6, 0.75), "brown": (0.45, 0.28, 0.12),
    "white": (0.95, 0.95, 0.95), "grey": (0.5, 0.5, 0.5), "black": (0.05, 0.05, 0.05),
}

# Lab hue angle bins [deg, in [-180, 180)], lower edges: a hue h gets the last bin whose edge is <= h (wrapping).
# References: blue -66 (pure sRGB blue -54, cyan -164), purple -43 (sRGB (0.5, 0, 0.5) -32), pink -4,
# red 37, orange 63, yellow 95, green 140.
_HUE_BINS = ((-180.0, "blue"), (-51.0, "purple"), (-22.0, "pink"), (20.0, "red"), (50.0, "orange"),
             (82.0, "yellow"), (105.0, "green"), (175.0, "blue"))

ACHROMATIC_CHROMA = 12.0  # lit chroma below this: white / grey / black (a blue-grey tray (0.25, 0.3, 0.35) is ~9)
BLACK_LIGHTNESS = 18.0  # lit L below this: black
WHITE_LIGHTNESS = 72.0  # lit L above this: white
BROWN_LIGHTNESS = {"orange": 40.0, "yellow": 30.0}  # lit L below this turns these hues brown
LIT_FRACTION = 0.25  # the lightest quarter of the pixels make the lit colour


def srgb_to_lab(rgb) -> np.ndarray:
    """CIELAB (D65 white) of sRGB colours; rgb: floats in [0, 1] [..., 3] (uint8 is divided by 255).

    Returns: L in [0, 100], a, b, float64 [..., 3] (what cv2.cvtColor(float32 RGB, COLOR_RGB2Lab) gives).
    """
    c = np.asarray(rgb)
    c = c / 255.0 if c.dtype == np.uint8 else c.astype(np.float64)
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    m = np.array([[0.412453, 0.357580, 0.180423], [0.212671, 0.715160, 0.072169], [0.019334, 0.119193, 0.950227]])
    xyz = lin @ m.T / np.array([0.950456, 1.0, 1.088754])
    f = np.where(xyz > 0.008856, np.cbrt(xyz), 7.787 * xyz + 16.0 / 116.0)
    L = np.where(xyz[..., 1] > 0.008856, 116.0 * f[..., 1] - 16.0, 903.3 * xyz[..., 1])
    return np.stack([L, 500.0 * (f[..., 0] - f[..., 1]), 200.0 * (f[..., 1] - f[..., 2])], axis=-1)


def _hue_name(hue: float) -> str:
    name = _HUE_BINS[0][1]
    for edge, bin_name in _HUE_BINS:
        if hue >= edge:
            name = bin_name
    return name


def name_lab(lab) -> str:
    """The colour name of one Lab colour (L, a, b), read as an object's lit colour (see the module docstring)."""
    L, a, b = (float(v) for v in lab)
    if np.hypot(a, b) < ACHROMATIC_CHROMA:
        return "black" if L < BLACK_LIGHTNESS else "white" if L > WHITE_LIGHTNESS else "grey"
    name = _hue_name(float(np.degrees(np.arctan2(b, a))))
    if name in BROWN_LIGHTNESS and L < BROWN_LIGHTNESS[name]:
        return "brown"
    return name


def colour_name(rgb_pixels) -> tuple[str, tuple[float, float, float]]:
    """Name the colour of an object from its pixels.

    Args:
        rgb_pixels: the object's pixels, uint8 [N, 3] (or floats in [0, 1]), N >= 1.

    Returns:
        (name, mean rgb): one of COLOUR_NAMES, decided from the lit colour (module docstring); the mean colour of
        all the pixels, floats in [0, 1].
    """
    px = np.asarray(rgb_pixels)
    if px.ndim != 2 or px.shape[1] != 3 or len(px) == 0:
        raise PerceptionError(f"colour_name needs pixels [N, 3] with N >= 1, got shape {px.shape}")
    px = px / 255.0 if px.dtype == np.uint8 else px.astype(np.float64)
    if not np.all(np.isfinite(px)):
        raise PerceptionError("colour_name: pixels hold NaN or infinite values")
    lab = srgb_to_lab(np.clip(px, 0.0, 1.0))
    k = max(1, int(np.ceil(LIT_FRACTION * len(lab))))
    lit = lab[np.argsort(lab[:, 0])[-k:]]
    mean = px.mean(axis=0)
    return name_lab(lit.mean(axis=0)), (float(mean[0]), float(mean[1]), float(mean[2]))


def describe(points, pixels_rgb, shape: str, container: bool, extents=None, height=None, volume=None,
             category: str = "") -> Attributes:
    """The Attributes of one perceived object.

    Args:
        points: its world points [m] [N, 3] (used for what is not given: extents as the xy principal axes' and
            z spans, height as the z span, volume as the product of the extents).
        pixels_rgb: its pixels' colours, uint8 [M, 3].
        shape: "box", "cylinder", "sphere" or "other"; container: a flat container (tray, plate, bowl).
        extents: full extents [m] (3,), any order (sorted largest first here); height [m]; volume [m^3].
        category: a known category name, or "".
    """
    if shape not in ("box", "cylinder", "sphere", "other"):
        raise PerceptionError(f"describe: shape must be box, cylinder, sphere or other, got {shape!r}")
    name, rgb = colour_name(pixels_rgb)
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if extents is None or height is None:
        if len(pts) == 0:
            raise PerceptionError("describe: no points to measure extents / height from")
        z_span = float(np.ptp(pts[:, 2]))
        xy = pts[:, :2] - pts[:, :2].mean(axis=0)
        _, _, axes = np.linalg.svd(xy, full_matrices=False) if len(xy) > 1 else (None, None, np.eye(2))
        spans = np.ptp(xy @ axes.T, axis=0) if len(xy) > 1 else np.zeros(2)
        extents = (float(spans[0]), float(spans[-1]), z_span) if extents is None else extents
        height = z_span if height is None else height
    ext = tuple(sorted((float(e) for e in np.asarray(extents, dtype=float).reshape(3)), reverse=True))
    volume = float(np.prod(ext)) if volume is None else float(volume)
    return Attributes(colour=name, rgb=rgb, shape=shape, container=bool(container), extents=ext,
                      height=float(height), volume=volume, category=category)
