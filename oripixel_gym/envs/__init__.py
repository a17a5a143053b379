"""Gymnasium environments of Ori-Pixel."""

from .oripixel_v0 import OriPixelEnv, default_config

__all__ = ["OriPixelEnv", "default_config"]
