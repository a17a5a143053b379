"""Exact contact ratio: footprint area over every module's top plate."""

import numpy as np
import pytest

from oripixel_gym.core.config import SurfaceConfig
from oripixel_gym.core.controller import SurfaceLayout
from oripixel_gym.core.coverage import disc_box_area, polygon_box_area, rectangle_corners
from oripixel_gym.core.objects import OBJECTS, BoxObject, CylinderObject


def _interval_overlap(a0, a1, b0, b1):
    return np.clip(np.minimum(a1, b1) - np.maximum(a0, b0), 0, None)


def test_axis_aligned_rectangle_matches_interval_product():
    rng = np.random.default_rng(1)
    for _ in range(50):
        c, size = rng.uniform(-1, 1, 2), rng.uniform(0.05, 1.0, 2)
        lo, hi = rng.uniform(-1, 1, (20, 2)), None
        hi = lo + rng.uniform(0.01, 0.5, (20, 2))
        area = polygon_box_area(rectangle_corners(c, size, 0.0), lo, hi)
        ox = _interval_overlap(c[0] - size[0] / 2, c[0] + size[0] / 2, lo[:, 0], hi[:, 0])
        oy = _interval_overlap(c[1] - size[1] / 2, c[1] + size[1] / 2, lo[:, 1], hi[:, 1])
        np.testing.assert_allclose(area, ox * oy, atol=1e-13)


def test_coincident_edges_are_counted_once():
    lo, hi = np.array([[-0.05, -0.05]]), np.array([[0.05, 0.05]])
    assert polygon_box_area(rectangle_corners([0, 0], (0.1, 0.1), 0.0), lo, hi)[0] == pytest.approx(0.01, abs=1e-15)
    assert polygon_box_area(rectangle_corners([0.05, 0], (0.1, 0.1), 0.0), lo, hi)[0] == pytest.approx(0.005, abs=1e-15)


@pytest.mark.parametrize("yaw", [0.1, np.pi / 4, 1.3, -2.0])
def test_rotated_rectangle_partitions_its_area_and_matches_raster(yaw):
    corners = rectangle_corners([0.013, -0.021], (0.3, 0.17), yaw)
    edges = np.linspace(-0.4, 0.4, 17)
    gx, gy = np.meshgrid(edges[:-1], edges[:-1], indexing="ij")
    lo = np.stack([gx.ravel(), gy.ravel()], -1)
    hi = lo + (edges[1] - edges[0])
    area = polygon_box_area(corners, lo, hi)
    assert area.sum() == pytest.approx(0.3 * 0.17, rel=1e-12)
    assert area.min() >= -1e-15
    # raster estimate on one partially covered cell
    k = int(np.argmax((area > 1e-4) & (area < 0.045**2)))
    xs = np.linspace(lo[k, 0], hi[k, 0], 801)
    ys = np.linspace(lo[k, 1], hi[k, 1], 801)
    px, py = np.meshgrid(xs, ys, indexing="ij")
    c, s = np.cos(yaw), np.sin(yaw)
    u = (px - 0.013) * c + (py + 0.021) * s
    v = -(px - 0.013) * s + (py + 0.021) * c
    inside = (np.abs(u) <= 0.15) & (np.abs(v) <= 0.085)
    assert area[k] == pytest.approx(inside.mean() * (edges[1] - edges[0]) ** 2, rel=0.01)


def test_disc_areas_are_exact():
    r = 0.05
    full = disc_box_area([0, 0], r, np.array([[-1, -1]]), np.array([[1, 1]]))[0]
    quarter = disc_box_area([0, 0], r, np.array([[0, 0]]), np.array([[1, 1]]))[0]
    half = disc_box_area([0.3, 0.2], r, np.array([[0.3, -1]]), np.array([[1, 1]]))[0]
    assert full == pytest.approx(np.pi * r * r, rel=1e-12)
    assert quarter == pytest.approx(np.pi * r * r / 4, rel=1e-12)
    assert half == pytest.approx(np.pi * r * r / 2, rel=1e-12)
    edges = np.linspace(-0.06, 0.07, 9)
    gx, gy = np.meshgrid(edges[:-1], edges[:-1], indexing="ij")
    lo = np.stack([gx.ravel(), gy.ravel()], -1)
    parts = disc_box_area([0.004, -0.007], r, lo, lo + (edges[1] - edges[0]))
    assert parts.sum() == pytest.approx(np.pi * r * r, rel=1e-12)


def test_disc_segments_beyond_a_chord_are_exact():
    """Above y = 30 mm (h / r = 0.6): r^2 acos(0.6) - h sqrt(r^2 - h^2) = 1.11823804500403e-3 m^2;
    a sum over a partition would hide an error in a single strip (it telescopes)."""
    r, far = 0.05, 1.0
    above = disc_box_area([0.2, 0.1], r, np.array([[0.2 - far, 0.13], [0.2, 0.13]]), np.array([[0.2 + far, 0.1 + far]] * 2))
    np.testing.assert_allclose(above, [1.11823804500403e-3, 0.5 * 1.11823804500403e-3], rtol=1e-12)
    below = disc_box_area([0.2, 0.1], r, np.array([[0.2 - far, 0.1 - far]]), np.array([[0.2 + far, 0.07]]))
    assert below[0] == pytest.approx(1.11823804500403e-3, rel=1e-12)


def test_contact_ratio_of_object_i_over_the_grid():
    layout = SurfaceLayout.from_config(SurfaceConfig())
    ratio = layout.contact_ratio(OBJECTS["i"], np.array([0.24, 0.12]), 0.0).reshape(5, 5)  # [ix, iy]
    # plate spans x 0.09..0.39, y -0.03..0.27; module squares are 100 mm around the centres
    expected_x = np.array([0, 0.8, 1.0, 0.8, 0])
    expected_y = np.array([0.8, 1.0, 0.8, 0, 0])
    np.testing.assert_allclose(ratio, np.outer(expected_x, expected_y), atol=1e-12)


def test_upright_cylinder_uses_its_disc_footprint():
    layout = SurfaceLayout.from_config(SurfaceConfig())
    cyl = CylinderObject(radius=0.04, length=0.1, mass=0.1, upright=True)
    ratio = layout.contact_ratio(cyl, np.array([0.12, 0.12]), 0.7)
    assert ratio.max() == pytest.approx(np.pi * 0.04**2 / 0.01, rel=1e-12)
    assert np.count_nonzero(ratio) == 1
    lying = OBJECTS["iii"]
    assert lying.footprint_xy == pytest.approx((0.14, 0.036))


def test_bad_objects_are_rejected():
    with pytest.raises(ValueError, match="size"):
        BoxObject((0.1, -0.1, 0.01), 0.1)
    with pytest.raises(ValueError, match="mass"):
        BoxObject((0.1, 0.1, 0.01), 0.0)
