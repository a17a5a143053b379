"""Gymnasium environments of Ori-Pixel."""

from ..config import default_config
from .oripixel_v0 import OriPixelEnv

__all__ = ["OriPixelEnv", "default_config"]
