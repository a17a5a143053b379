"""The objects of the paper's Table II, by their index ``"i"`` .. ``"vi"``."""

from __future__ import annotations

import math

from .base import SurfaceObject
from .box import BoxObject
from .cloth import ClothObject
from .cylinder import CylinderObject
from .hat import HatObject

# The shirt is laid flat as a 400 x 400 mm cloth (9 x 9 vertices, 50 mm spacing; 11 x 11 costs about
# 1.7x as much per step). The trilby: its 270 x 250 mm oval brim as a rectangle of the same area and
# aspect (239 x 222 mm), 10 mm thick (thinner tunnels through the 4 mm plates in the 20 mm drop at
# 5 ms steps); crown 150 mm across and 100 mm high (straw: thin, so the mass is split evenly between
# brim and crown).
_BRIM_SCALE = math.sqrt(math.pi / 4.0)  # a rectangle of an ellipse's area, same aspect
POLO_SHIRT = ClothObject((0.400, 0.400), 0.280, name="polo shirt 400x400 (fabric)")
TRILBY_HAT = HatObject((0.270 * _BRIM_SCALE, 0.250 * _BRIM_SCALE), 0.075, 0.100, 0.055,
                       name="trilby hat 270x250 (straw)")

# i-iv: the rigid objects; thickness is not given for the plates, 10 mm as in the authors' model.
# v: the polo shirt, a cloth (needs physics="fast"); vi: the trilby, a rigid shell.
OBJECTS: dict[str, SurfaceObject] = {
    "i": BoxObject((0.300, 0.300, 0.010), 0.254, "acrylic plate 300x300"),
    "ii": BoxObject((0.200, 0.200, 0.010), 0.172, "wood plate 200x200"),
    "iii": CylinderObject(0.018, 0.140, 0.009, upright=False, name="foam cylinder 36x140"),
    "iv": BoxObject((1.000, 0.300, 0.010), 1.000, "acrylic plate 1000x300"),
    "v": POLO_SHIRT,
    "vi": TRILBY_HAT,
}
