"""One goal episode of a policy in simulation and the same episode on the virtual Ori-Pixel.

:func:`sim_and_virtual_episode` runs ``policy(obs) -> action`` on ``OriPixelGoal-v0``, then on
``OriPixelRealGoal-v0`` driving a :class:`~.virtual_robot.VirtualOriPixel` started in this process
with the simulated episode's start, and the goal of the simulated episode given as reset options,
and returns both trajectories (:func:`oripixel_gym.core.goal.rollout.run_goal_episode`).
"""

from __future__ import annotations

import socket
import threading
from contextlib import contextmanager
from typing import Any, Iterator

import gymnasium as gym

from ..core.config import field_names
from ..core.goal.rollout import Policy, run_goal_episode
from .robot import VirtualOriPixel

# Goal env arguments the virtual robot's simulated surface and object take.
ROBOT_SETTINGS = (*field_names("surface"), "obj", "settle")
# OriPixelGoal-v0 arguments OriPixelRealGoal-v0 does not take: the start, its randomisation, rendering.
SIM_ONLY = (*field_names("options"), *field_names("context"), "start_xy", "start_yaw")


def free_udp_port(host: str = "127.0.0.1") -> int:
    """A UDP port on ``host`` that nobody is bound to now."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind((host, 0))
        return s.getsockname()[1]


@contextmanager
def running_virtual_robot(pose_rate: float = 100.0, **robot_kwargs) -> Iterator[tuple[VirtualOriPixel, str, str]]:
    """A :class:`VirtualOriPixel` (``robot_kwargs``: its surface, object and start) stepping in real
    time on a thread of this process: yields (robot, serial port path, pose stream URL); stopped
    and closed on exit."""
    port = free_udp_port()
    robot = VirtualOriPixel(pose_to=("127.0.0.1", port), pose_rate=pose_rate, **robot_kwargs)
    stop = threading.Event()
    thread = None
    try:
        path = robot.open()
        thread = threading.Thread(target=robot.run, args=(stop,), kwargs={"report": lambda *a, **k: None},
                                  name="virtual-ori-pixel", daemon=True)
        thread.start()
        yield robot, path, f"udp://127.0.0.1:{port}"
    finally:
        stop.set()
        if thread is not None:
            thread.join(timeout=5.0)
        robot.close()


def sim_and_virtual_episode(policy: Policy, seed: int, env_kwargs: dict[str, Any] | None = None,
                            options: dict[str, Any] | None = None, max_steps: int | None = None,
                            hardware_kwargs: dict[str, Any] | None = None) -> dict[str, dict[str, Any]]:
    """The episode of ``seed`` (and reset ``options``) in simulation and on the virtual Ori-Pixel.

    ``env_kwargs``: ``OriPixelGoal-v0`` arguments of both envs (those the hardware env does not
    take, the start and randomisation, only shape the simulated episode); ``hardware_kwargs``:
    the hardware env's own (``control_rate``, ``stale_after``, ...). The virtual robot's object
    starts settled at the simulated episode's start, and the hardware episode gets its goal as
    reset options. Returns ``{"sim": episode, "virtual": episode}`` (see :func:`run_goal_episode`).
    """
    env_kwargs = dict(env_kwargs or {})
    sim = gym.make("OriPixelGoal-v0", **env_kwargs)
    try:
        sim_episode = run_goal_episode(sim, policy, seed, options, max_steps)
    finally:
        sim.close()
    start_xy, start_yaw = sim_episode["start_xy"], sim_episode["start_yaw"]
    robot_kwargs = {name: env_kwargs[name] for name in ROBOT_SETTINGS if name in env_kwargs}
    real_kwargs = {name: value for name, value in env_kwargs.items() if name not in SIM_ONLY}
    goal = {"goal_xy": tuple(float(v) for v in sim_episode["goal_xy"]), "goal_yaw": sim_episode["goal_yaw"]}
    with running_virtual_robot(start_xy=tuple(float(v) for v in start_xy), start_yaw=float(start_yaw),
                               **robot_kwargs) as (_, path, pose_url):
        real = gym.make("OriPixelRealGoal-v0", port=path, pose_source=pose_url, **real_kwargs,
                        **(hardware_kwargs or {}))
        try:
            virtual_episode = run_goal_episode(real, policy, seed, goal, max_steps)
        finally:
            real.close()
    return {"sim": sim_episode, "virtual": virtual_episode}
