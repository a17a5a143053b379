"""Gymnasium environments of Ori-Pixel: ``OriPixel-v0`` (one CPG trial per episode)."""

from ..config import default_config
from .common import jsonable
from .oripixel_v0 import OriPixelEnv

__all__ = ["OriPixelEnv", "default_config", "jsonable"]
