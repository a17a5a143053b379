"""The benchmark: a ladder of registered goal tasks (rungs) on the surface, each a versioned env id whose
keyword arguments are its benchmark setting, with a fixed held-out set; plain data, no simulator imported.

One module per rung (MuJoCo Playground's style): its docstring says what the rung asks and why it is
hard; ``default_config()`` returns the ``OriPixelGoal-v0`` keyword arguments of its setting, beside its
env id, ``max_episode_steps``, ``reward_threshold`` (None where no return means solved) and held-out
set (:class:`~.rung.HeldOutSet`). Each rung is registered twice: as itself and in Gymnasium-Robotics'
goal-conditioned form (``...Dict-v0``: Dict observation, ``compute_reward``; for HER); reach, precision and
waypoints twice more on the hardware path (``OriPixelReal...-v0``, :attr:`~.rung.Rung.real_env_ids`). :data:`RUNGS`
lists them in ladder order; ``import oripixel_gym`` registers every rung (:func:`register_rungs`). The
baselines' rows are ``oripixel-benchmark``'s (docs/benchmark.md).
"""

from __future__ import annotations

from gymnasium.envs.registration import register, registry

from . import faulty_modules, precision, prototype, reach, two_objects, waypoints
from .rung import HELD_OUT_SEED, HeldOutSet, Rung

RUNGS: tuple[Rung, ...] = (reach.RUNG, precision.RUNG, waypoints.RUNG, two_objects.RUNG, faulty_modules.RUNG,
                           faulty_modules.HIDDEN_RUNG, prototype.REACH_RUNG, prototype.PRECISION_RUNG)

__all__ = ["HELD_OUT_SEED", "HeldOutSet", "RUNGS", "Rung", "register_rungs", "rung"]


def rung(name: str) -> Rung:
    """The rung named ``name`` (or registered as ``name``); ``KeyError`` naming the rungs otherwise."""
    for r in RUNGS:
        if name == r.name or name in r.env_ids + r.real_env_ids:
            return r
    raise KeyError(f"no rung {name!r}; the rungs are {', '.join(r.name for r in RUNGS)}")


def register_rungs() -> None:
    """Register every rung's env id with Gymnasium (the entry point is imported on ``gym.make`` only)."""
    for r in RUNGS:
        for env_id in r.env_ids + r.real_env_ids:
            if env_id not in registry:
                register(id=env_id, entry_point=r.entry_point_of(env_id), kwargs=r.config_of(env_id),
                         max_episode_steps=r.max_episode_steps, reward_threshold=r.reward_threshold)
