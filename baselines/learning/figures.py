"""The pictures of ``oripixel-evaluate-goal``: ``paths.png``, ``virtual.png`` and ``episode.mp4``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from .rollouts import CONTROLLERS, HELD_OUT_OBJECTS, held_out_env_kwargs, make_controller

PATH_EPISODES = 4  # episodes per object drawn in paths.png


def plot_paths(records: list[dict[str, Any]], path: Path) -> None:
    """The object paths of the first :data:`PATH_EPISODES` episodes per object, one panel per object."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    objects = sorted({r["object"] for r in records}, key=HELD_OUT_OBJECTS.index if all(
        r["object"] in HELD_OUT_OBJECTS for r in records) else str)
    controllers = [c for c in CONTROLLERS if any(r["controller"] == c for r in records)]
    fig, axes = plt.subplots(1, len(objects), figsize=(5 * len(objects), 5), squeeze=False)
    colours = dict(zip(CONTROLLERS, ("tab:blue", "tab:orange", "tab:green")))
    first = min(r["episode"] for r in records)
    for ax, obj in zip(axes[0], objects):
        for r in records:
            if r["object"] != obj or r["episode"] >= first + PATH_EPISODES:
                continue
            xy = np.array(r["path_xy"]) * 1e3
            ax.plot(xy[:, 0], xy[:, 1], color=colours[r["controller"]], lw=1.2,
                    label=r["controller"] if r["episode"] == first else None)
            ax.plot(*xy[0], "k.", ms=6)
            ax.plot(*(np.array(r["goal_xy"]) * 1e3), "rx", ms=8)
        ax.set_title(f"object {obj} (first {PATH_EPISODES} episodes; x: goal)")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
        ax.set_aspect("equal")
        ax.legend(handles=[plt.Line2D([], [], color=colours[c], label=c) for c in controllers])
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_virtual(summary: dict[str, Any], path: Path) -> None:
    """The paths and distances to the goal of the simulated and the virtual-robot run of
    :func:`~baselines.learning.virtual_comparison.virtual_comparison`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 5))
    for name, colour in (("sim", "tab:blue"), ("virtual", "tab:red")):
        xy = np.array(summary[name]["path_xy"]) * 1e3
        label = (f"{name}: {'success' if summary[name]['is_success'] else 'no success'}, "
                 f"{summary[name]['final_distance_mm']:.1f} mm, {summary[name]['decisions']} decisions")
        ax.plot(xy[:, 0], xy[:, 1], ".-", color=colour, ms=3, label=label)
        distance = np.hypot(*(xy - np.array(summary["goal_xy"]) * 1e3).T)
        ax2.plot(np.arange(len(distance)), distance, color=colour, label=name)
    ax.plot(*(np.array(summary["goal_xy"]) * 1e3), "kx", ms=10, label="goal")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.legend(fontsize=8)
    ax.set_title(f"object {summary['object']}, held-out episode {summary['episode']}")
    ax2.set_xlabel("decision")
    ax2.set_ylabel("distance to goal [mm]")
    ax2.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_video(path: Path, model_path: str, obj: str, seed: int, env_overrides: dict[str, Any]) -> dict[str, Any]:
    """An mp4 of one hybrid episode (one frame per decision, played at real time)."""
    import imageio.v2 as imageio

    env = gym.make("OriPixelGoal-v0", **held_out_env_kwargs(obj, env_overrides, render_mode="rgb_array"))
    policy = make_controller("hybrid", model_path, None, 0.0, goal=env.unwrapped.goal_config)
    frames = []
    obs, _ = env.reset(seed=seed)
    frames.append(env.render())
    while True:
        obs, _, terminated, truncated, info = env.step(policy(obs))
        frames.append(env.render())
        if terminated or truncated:
            break
    env.close()
    fps = 1.0 / env.unwrapped.goal_config.decision_period
    imageio.mimsave(path, frames, fps=fps, macro_block_size=1)
    return {"frames": len(frames), "fps": fps, "is_success": bool(info["is_success"]),
            "distance_mm": info["distance"] * 1e3}
