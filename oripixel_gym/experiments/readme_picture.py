"""The README's picture: one trial of a published CPG set on ``OriPixel-v0``, rendered by the package's own
renderer (:func:`oripixel_gym.sim.render.record_episode_video`) as a small animated GIF.

    MUJOCO_GL=egl python -m oripixel_gym.experiments.readme_picture [--out docs/images/surface.gif]

Defaults: object i on the full 5 x 5 surface, the published fast ``X+`` set on task ``x+`` (it drives
world +X), ``physics="fast"``, a 5 s trial at 5 frames per second, 320 x 240 px.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import gymnasium as gym

from ..core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from ..sim.render import record_episode_video


def make_picture(out: Path, label: str, width: int, height: int, fps: int, duration: float) -> Path:
    """Write the GIF of the published set ``label`` (``mode/set``, e.g. ``fast/X+``) to ``out``; returns the path."""
    mode, set_label = label.split("/")
    env = gym.make("OriPixel-v0", task=PUBLISHED_TASK[set_label], mode=mode, physics="fast", duration=duration,
                   render_mode="rgb_array", width=width, height=height)
    try:
        env.reset(seed=0)
        out.parent.mkdir(parents=True, exist_ok=True)
        record_episode_video(env, PUBLISHED_PARAMS[mode, set_label], out, fps=fps)
    finally:
        env.close()
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    labels = sorted(f"{mode}/{label}" for mode, label in PUBLISHED_PARAMS)
    parser.add_argument("--out", type=Path, default=Path("docs/images/surface.gif"), help="GIF to write")
    parser.add_argument("--set", dest="label", default="fast/X+", choices=labels, help="published set")
    parser.add_argument("--width", type=int, default=320, help="image width [px]")
    parser.add_argument("--height", type=int, default=240, help="image height [px]")
    parser.add_argument("--fps", type=int, default=5, help="frames per second of trial time")
    parser.add_argument("--duration", type=float, default=5.0, help="trial length [s]")
    args = parser.parse_args(argv)
    path = make_picture(args.out, args.label, args.width, args.height, args.fps, args.duration)
    print(f"{path}: {path.stat().st_size / 1024:.0f} KiB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
