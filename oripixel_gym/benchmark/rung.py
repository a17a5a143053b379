"""What a rung of the benchmark is: its registered setting (:class:`Rung`) and its held-out episodes
(:class:`HeldOutSet`), as plain data (no simulator is imported)."""

from __future__ import annotations

import inspect
from dataclasses import dataclass, field
from typing import Any, Callable

from ..core.config import GOAL_SETTINGS
from ..core.objects import OBJECTS

GOAL_ENTRY_POINT = "oripixel_gym.envs.oripixel_goal_v0:OriPixelGoalEnv"
TWO_OBJECTS_ENTRY_POINT = "oripixel_gym.envs.oripixel_two_objects_v0:OriPixelTwoObjectsEnv"
REAL_GOAL_ENTRY_POINT = "oripixel_gym.real.goal_env:OriPixelRealGoalEnv"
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

    ``on_hardware``: the task makes physical sense on the prototype, so the rung is also registered on
    the hardware path (``OriPixelRealGoal-v0``) as :attr:`real_env_ids` (``OriPixelRealReach-v0`` and
    ``OriPixelRealReachDict-v0``) with the goal settings of its setting only (decision period, episode
    length, goal draw, tolerances, action entries, waypoints): the physics, the object's draws and the
    start are the prototype's, the object on it is the ``obj`` argument, ``port`` and ``pose_source``
    are the user's.

    ``two_objects``: the rung's env is ``OriPixelTwoObjects-v0``'s (:data:`TWO_OBJECTS_ENTRY_POINT`), whose
    held-out episodes put the held-out Table II object in both places; the hybrid agent (one object's
    prior) does not train on it.
    """

    name: str
    env_id: str
    summary: str
    default_config: Callable[[], dict[str, Any]]
    max_episode_steps: int
    reward_threshold: float | None
    held_out: HeldOutSet
    on_hardware: bool = False
    two_objects: bool = False

    @property
    def entry_point(self) -> str:
        """The simulated env's entry point."""
        return TWO_OBJECTS_ENTRY_POINT if self.two_objects else GOAL_ENTRY_POINT

    @property
    def dict_env_id(self) -> str:
        """The id of the goal-conditioned form (``OriPixelReach-v0``: ``OriPixelReachDict-v0``)."""
        name, version = self.env_id.rsplit("-", 1)
        return f"{name}Dict-{version}"

    @property
    def env_ids(self) -> tuple[str, ...]:
        """The simulated ids registered for this rung: its own and its goal-conditioned form's."""
        return self.env_id, self.dict_env_id

    @property
    def real_env_ids(self) -> tuple[str, ...]:
        """The hardware ids of the rung (``on_hardware``; none otherwise): its own and its goal-conditioned
        form's, ``OriPixel...`` as ``OriPixelReal...``."""
        if not self.on_hardware:
            return ()
        return tuple(env_id.replace("OriPixel", "OriPixelReal", 1) for env_id in self.env_ids)

    @property
    def real_dict_env_id(self) -> str | None:
        """The hardware id of the goal-conditioned form (None without ``on_hardware``)."""
        return self.real_env_ids[1] if self.on_hardware else None

    def entry_point_of(self, env_id: str) -> str:
        """The entry point registered for ``env_id`` (one of :attr:`env_ids` or :attr:`real_env_ids`)."""
        return REAL_GOAL_ENTRY_POINT if env_id in self.real_env_ids else self.entry_point

    def config_of(self, env_id: str) -> dict[str, Any]:
        """The keyword arguments registered for ``env_id`` (one of :attr:`env_ids` or :attr:`real_env_ids`)."""
        ids = self.env_ids + self.real_env_ids
        if env_id not in ids:
            raise KeyError(f"{env_id!r} is not an id of rung {self.name} ({', '.join(ids)})")
        config = self.default_config()
        if env_id in self.real_env_ids:
            config = {name: value for name, value in config.items() if name in GOAL_SETTINGS}
        goal_conditioned = env_id in (self.dict_env_id, self.real_dict_env_id)
        return {**config, **({"goal_conditioned": True} if goal_conditioned else {})}

    def held_out_env(self, obj: str) -> dict[str, Any]:
        """The keyword arguments of object ``obj``'s held-out episodes (over the rung's; with ``two_objects``,
        ``obj`` as both objects)."""
        return {**self.default_config(), **self.held_out.env, **({"objects": (obj, obj)} if self.two_objects
                                                                 else {"obj": obj})}


def summary_of(docstring: str | None) -> str:
    """The first paragraph of a docstring, on one line."""
    return " ".join(inspect.cleandoc(docstring or "").split("\n\n")[0].split())
