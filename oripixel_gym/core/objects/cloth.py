"""A rectangular cloth (Table II v, a polo shirt laid flat): a MuJoCo ``flexcomp`` shell.

The cloth is a square-gridded ``flexcomp`` (``type="grid"``, ``dim=2``) with shell elasticity
(``elastic2d="both"``: stretch and bend, Young's modulus ``young``). MuJoCo 4.0 integrates flex
elasticity only under the ``discrete`` integrator, so a cloth needs ``physics="fast"`` (a
``ValueError`` naming the setting otherwise). Its vertices collide with the plates and the floor
through ordinary contacts (condim 3, the plates' friction), no self-collision. Its pose, footprint
and settle bounds are the simulator's: :class:`~oripixel_gym.sim.deformables.ClothSimulator`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from .. import constants as C
from ..coverage import polygon_box_area, rectangle_corners
from ..geometry import top_plate_rest_z
from .base import MAX_MASS, OBJECT_BITS, SurfaceContact, SurfaceObject, check_lengths

if TYPE_CHECKING:
    import mujoco


CLOTH_PREFIX = "object_"
CLOTH_FLEX = CLOTH_PREFIX + "cloth"  # the flex's name in the surface's model
CLOTH_DROP = 0.005  # m above the rest-pose plates: a 20 mm drop at 5 ms steps tunnels through 4 mm plates


@dataclass(frozen=True)
class ClothObject(SurfaceObject):
    """A rectangular cloth: ``size`` (x, y) [m], ``mass`` [kg], ``resolution`` vertices along x and y,
    Young's modulus ``young`` [Pa], ``thickness`` [m] of the shell, ``radius`` [m] of its collision
    skin, ``damping`` of the elasticity [s]."""

    size: tuple[float, float]
    mass: float
    resolution: tuple[int, int] = (9, 9)
    young: float = 5e5
    thickness: float = 1e-3
    radius: float = 0.003
    damping: float = 0.002
    name: str = "cloth"
    type_name = "cloth"
    key_field = "resolution"
    is_deformable = True

    def __post_init__(self):
        check_lengths("size", self.size, 2)
        object.__setattr__(self, "size", tuple(float(v) for v in self.size))
        check_lengths("mass", self.mass, 1, MAX_MASS, "kg")
        res = tuple(self.resolution) if np.ndim(self.resolution) else (self.resolution, self.resolution)
        if len(res) != 2 or not all(isinstance(n, (int, np.integer)) and 2 <= n <= 40 for n in res):
            raise ValueError(f"cloth resolution must be two integers in [2, 40], got {self.resolution!r}")
        object.__setattr__(self, "resolution", tuple(int(n) for n in res))
        check_lengths("young", self.young, 1, 1e9, "Pa")
        check_lengths("thickness", self.thickness, 1, 0.05)
        check_lengths("radius", self.radius, 1, 0.05)
        if not (math.isfinite(self.damping) and 0.0 <= self.damping <= 1.0):
            raise ValueError(f"cloth damping must be in [0, 1] s, got {self.damping!r}")

    @property
    def footprint_xy(self) -> tuple[float, float]:
        return self.size

    @property
    def height(self) -> float:
        return 2.0 * self.radius

    @property
    def spawn_z(self) -> float:
        """Height [m] of the cloth's plane when released ``CLOTH_DROP`` above the rest-pose plates."""
        return top_plate_rest_z() + CLOTH_DROP + self.radius

    @property
    def spacing(self) -> tuple[float, float]:
        """Distance [m] between neighbouring vertices along x and y."""
        return tuple(s / (n - 1) for s, n in zip(self.size, self.resolution))

    def covered_area(self, centre_xy: np.ndarray, yaw: float, box_min: np.ndarray, box_max: np.ndarray) -> np.ndarray:
        """Area [m^2] of the cloth laid flat (its rectangle) inside each box (..., 2); the simulator
        counts the area of its vertices instead (``ClothSimulator.contact_ratio``)."""
        return polygon_box_area(rectangle_corners(centre_xy, self.size, yaw), box_min, box_max)

    def scaled(self, scale_x: float, scale_y: float) -> ClothObject:
        return replace(self, size=(self.size[0] * scale_x, self.size[1] * scale_y))

    def vertex_areas(self) -> np.ndarray:
        """Lumped area [m^2] of every vertex in flexcomp's order (x slowest), summing to the cloth's area."""
        wx = np.ones(self.resolution[0]); wx[[0, -1]] = 0.5
        wy = np.ones(self.resolution[1]); wy[[0, -1]] = 0.5
        sx, sy = self.spacing
        return (np.outer(wx, wy) * sx * sy).reshape(-1)

    def check_physics(self, physics: str) -> None:
        """``ValueError`` unless ``physics`` is ``"fast"``, the preset that integrates flex elasticity."""
        if physics != "fast":
            raise ValueError(f"obj {self.name!r} is a cloth (MuJoCo flex): it needs physics='fast' (flex "
                             f"elasticity is integrated only by the discrete integrator), got physics={physics!r}")

    def flexcomp_spec(self, friction: float) -> mujoco.MjSpec:
        """A spec holding only the cloth (flexcomp grid centred at the origin, ``spawn_z`` high)."""
        import mujoco

        nx, ny = self.resolution
        sx, sy = self.spacing
        xml = f"""<mujoco><worldbody>
<flexcomp name="cloth" type="grid" count="{nx} {ny} 1" spacing="{sx!r} {sy!r} {min(sx, sy)!r}" mass="{self.mass!r}"
 radius="{self.radius!r}" dim="2" pos="0 0 {self.spawn_z!r}" rgba="0.3 0.6 0.9 1">
 <contact condim="3" selfcollide="none" contype="{OBJECT_BITS['contype']}" conaffinity="{OBJECT_BITS['conaffinity']}"
  friction="{friction!r} {C.TORSIONAL_FRICTION!r} {C.ROLLING_FRICTION!r}" solref="{C.CONTACT_SOLREF[0]!r} {C.CONTACT_SOLREF[1]!r}"/>
 <elasticity young="{self.young!r}" poisson="0.3" thickness="{self.thickness!r}" damping="{self.damping!r}" elastic2d="both"/>
</flexcomp></worldbody></mujoco>"""
        return mujoco.MjSpec.from_string(xml)

    def build(self, spec: mujoco.MjSpec, config: SurfaceContact) -> None:
        """Attach :meth:`flexcomp_spec` with the prefix that names the flex :data:`CLOTH_FLEX`."""
        self.check_physics(config.physics)
        frame = spec.worldbody.add_frame(pos=[0.0, 0.0, 0.0])
        spec.attach(self.flexcomp_spec(config.friction), frame=frame, prefix=CLOTH_PREFIX)

    simulator: ClassVar[str] = "oripixel_gym.sim.deformables:ClothSimulator"  # pose and activation from its vertices
