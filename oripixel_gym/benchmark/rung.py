"""What a rung of the benchmark is: its registered setting (:class:`Rung`) and its held-out episodes
(:class:`HeldOutSet`), as plain data (no simulator is imported)."""

from __future__ import annotations

import inspect
from dataclasses import dataclass, field
from typing import Any, Callable

from ..core.objects import OBJECTS

GOAL_ENTRY_POINT = "oripixel_gym.envs.oripixel_goal_v0:OriPixelGoalEnv"
HELD_OUT_SEED = 10_000  # training resets are seeded from small numbers; none reaches this range


@dataclass(frozen=True)
class HeldOutSet:
    """A rung's fixed, seeded held-out episodes: ``episodes`` per object of ``objects`` (Table II names).

    Episode ``e`` of the k-th Table II object is reset with seed :meth:`episode_seed`
    ``= seed + 1000 k + e``, which draws what the rung randomises (friction, start, goal, ...), so
    every controller meets the same episodes. ``env``: arguments laid over the rung's for these
    episodes (the object is always the held-out one).
    """

    objects: tuple[str, ...]
    episodes: int  # per object
    seed: int = HELD_OUT_SEED
    env: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        unknown = [obj for obj in self.objects if obj not in OBJECTS]
        if unknown or not self.objects:
            raise ValueError(f"held-out objects must be Table II names {tuple(OBJECTS)}, got {self.objects!r}")
        if self.episodes < 1:
            raise ValueError(f"held-out episodes must be at least 1 per object, got {self.episodes!r}")

    def episode_seed(self, obj: str, episode: int) -> int:
        """The reset seed of episode ``episode`` of object ``obj``."""
        return self.seed + 1000 * list(OBJECTS).index(obj) + episode

    @property
    def size(self) -> int:
        """Episodes in the set (over all objects)."""
        return self.episodes * len(self.objects)


@dataclass(frozen=True)
class Rung:
    """One rung: a registered env id whose keyword arguments are the rung's benchmark setting.

    ``default_config`` returns those arguments (a fresh dict each call); ``summary`` is the first
    paragraph of the rung module's docstring. Every rung is also registered in Gymnasium-Robotics'
    goal-conditioned form as :attr:`dict_env_id` (``goal_conditioned=True``: Dict observation,
    ``compute_reward``, success does not end the episode), for relabelling learners (HER).
    """

    name: str
    env_id: str
    summary: str
    default_config: Callable[[], dict[str, Any]]
    max_episode_steps: int
    reward_threshold: float | None
    held_out: HeldOutSet
    entry_point: str = GOAL_ENTRY_POINT

    @property
    def dict_env_id(self) -> str:
        """The id of the goal-conditioned form (``OriPixelReach-v0``: ``OriPixelReachDict-v0``)."""
        name, version = self.env_id.rsplit("-", 1)
        return f"{name}Dict-{version}"

    @property
    def env_ids(self) -> tuple[str, ...]:
        """The ids registered for this rung: its own and its goal-conditioned form's."""
        return self.env_id, self.dict_env_id

    def config_of(self, env_id: str) -> dict[str, Any]:
        """The keyword arguments registered for ``env_id`` (one of :attr:`env_ids`)."""
        if env_id not in self.env_ids:
            raise KeyError(f"{env_id!r} is not an id of rung {self.name} ({', '.join(self.env_ids)})")
        return {**self.default_config(), **({"goal_conditioned": True} if env_id == self.dict_env_id else {})}

    def held_out_env(self, obj: str) -> dict[str, Any]:
        """The keyword arguments of object ``obj``'s held-out episodes (over the rung's)."""
        return {**self.default_config(), **self.held_out.env, "obj": obj}


def summary_of(docstring: str | None) -> str:
    """The first paragraph of a docstring, on one line."""
    return " ".join(inspect.cleandoc(docstring or "").split("\n\n")[0].split())
