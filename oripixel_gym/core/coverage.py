"""Exact area of an object's footprint over every module's top plate (the paper's contact ratio).

Both footprints are exact: a convex polygon (the rotated rectangle of a box) by Green's theorem,
and a disc (an upright cylinder) in closed form. Both are vectorised over all modules.
"""

from __future__ import annotations

import numpy as np

from .constants import TOP_PLATE_SIZE


def rectangle_corners(centre_xy: np.ndarray, size_xy: tuple[float, float], yaw: float) -> np.ndarray:
    """Counter-clockwise corners (4, 2) [m] of a ``size_xy`` rectangle turned by ``yaw`` [rad]."""
    hx, hy = size_xy[0] / 2.0, size_xy[1] / 2.0
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    c, s = np.cos(yaw), np.sin(yaw)
    return local @ np.array([[c, s], [-s, c]]) + np.asarray(centre_xy, float)


def _polygon_quadrant_area(vertices: np.ndarray, corner_x: np.ndarray, corner_y: np.ndarray) -> np.ndarray:
    """Area of a CCW polygon inside {x <= X, y <= Y} for each corner (X, Y).

    Green's theorem with the field (0, min(x, X) [y <= Y]): the area is the sum over edges of
    the integral of min(x, X) dy over the part of the edge below Y.
    """
    xa, ya = vertices[:, 0], vertices[:, 1]
    following = np.arange(1, len(vertices) + 1) % len(vertices)
    xb, yb = xa[following], ya[following]
    big_x, big_y = corner_x[..., None], corner_y[..., None]
    u0, u1 = np.minimum(ya, big_y), np.minimum(yb, big_y)
    dy_edge = yb - ya
    slope = np.divide(xb - xa, dy_edge, out=np.zeros_like(dy_edge), where=dy_edge != 0.0)
    x0 = xa + (u0 - ya) * slope - big_x
    x1 = xa + (u1 - ya) * slope - big_x
    du = u1 - u0
    # integral of min(p, 0) ds over s in [0, 1] for p linear from x0 to x1 (coordinates minus X)
    span = np.abs(x1 - x0)
    mixed = -np.minimum(x0, x1) ** 2 / (2.0 * np.where(span > 0.0, span, 1.0))
    neg_part = np.where(
        (x0 <= 0.0) & (x1 <= 0.0), (x0 + x1) / 2.0, np.where((x0 >= 0.0) & (x1 >= 0.0), 0.0, mixed)
    )
    return ((neg_part + big_x) * du).sum(axis=-1)


def polygon_box_area(vertices: np.ndarray, box_min: np.ndarray, box_max: np.ndarray) -> np.ndarray:
    """Area [m^2] of a convex (or any simple) CCW polygon inside each axis-aligned box.

    Args:
        vertices: (V, 2) polygon corners, counter-clockwise.
        box_min, box_max: (..., 2) lower and upper corners of the boxes.
    """
    # the four corners of every box in one pass: (max, max), (min, max), (max, min), (min, min)
    corner_x = np.stack(np.broadcast_arrays(box_max[..., 0], box_min[..., 0], box_max[..., 0], box_min[..., 0]))
    corner_y = np.stack(np.broadcast_arrays(box_max[..., 1], box_max[..., 1], box_min[..., 1], box_min[..., 1]))
    a = _polygon_quadrant_area(vertices, corner_x, corner_y)
    return a[0] - a[1] - a[2] + a[3]


def _disc_strip_area(x0: np.ndarray, x1: np.ndarray, h: np.ndarray, radius: float) -> np.ndarray:
    """Area of the unit-centred disc inside x0 <= x <= x1 and y >= h, for h >= 0."""
    half_chord = np.sqrt(np.maximum(radius * radius - h * h, 0.0))

    def primitive(x: np.ndarray) -> np.ndarray:
        # integral of (sqrt(R^2 - x^2) - h) dx
        return 0.5 * (x * np.sqrt(np.maximum(radius * radius - x * x, 0.0))
                      + radius * radius * np.arcsin(np.clip(x / radius, -1.0, 1.0))) - h * x

    lo = np.clip(x0, -half_chord, half_chord)
    hi = np.clip(x1, -half_chord, half_chord)
    return primitive(hi) - primitive(lo)


def disc_box_area(centre_xy: np.ndarray, radius: float, box_min: np.ndarray, box_max: np.ndarray) -> np.ndarray:
    """Exact area [m^2] of a disc inside each axis-aligned box ``(..., 2)``."""
    lo = box_min - np.asarray(centre_xy, float)
    hi = box_max - np.asarray(centre_xy, float)
    x0, x1, y0, y1 = lo[..., 0], hi[..., 0], lo[..., 1], hi[..., 1]

    def above(h: np.ndarray) -> np.ndarray:  # disc area in [x0, x1] beyond |y| >= h, one half
        return _disc_strip_area(x0, x1, np.maximum(h, 0.0), radius)

    # area with y in [y0, y1], split at y = 0; the lower half is the upper half mirrored
    upper = np.where(y1 > 0.0, above(y0) - above(y1), 0.0)
    lower = np.where(y0 < 0.0, above(-y1) - above(-y0), 0.0)
    return upper + lower


def module_plate_boxes(module_xy: np.ndarray, plate_size: tuple[float, float] = TOP_PLATE_SIZE[:2]):
    """Lower and upper corners (M, 2) of every module's top-plate square."""
    half = np.asarray(plate_size, float) / 2.0
    return module_xy - half, module_xy + half
