"""A baseline's episodes on a rung of the benchmark as a Minari dataset, the offline-RL format of the Farama
ecosystem (``oripixel-benchmark --minari DATASET_ID``; needs the ``minari`` extra).

One dataset is one env setting, recorded as its ``EnvSpec``, so that ``minari.load_dataset(DATASET_ID)
.recover_environment()`` builds the env the episodes ran on (the rung's registered id with every keyword
argument it ran with). The episodes are either ``n`` episodes of the rung's own setting (its registered
env: the training distribution), reset with seeds ``seed, seed + 1, ...``, or the first ``n`` held-out
episodes of one Table II object (:meth:`~oripixel_gym.benchmark.rung.Rung.held_out_env`, reset with the
held-out set's seeds, the same episodes ``oripixel-benchmark`` scores). The episodes run in ``workers``
processes (:mod:`oripixel_gym.run_folder.cluster`), the controller as ``oripixel-benchmark`` makes it
(:func:`~baselines.learning.rollouts.make_controller`: the env's goal settings make the scripted
controller, the open-loop one and the hybrid agent's prior).

Each episode of ``n`` decisions holds, as Minari stores them: ``observations`` (n + 1, the reset's
first), ``actions`` (n: the env's action, for the hybrid agent the prior and the policy combined),
``rewards``, ``terminations`` and ``truncations`` (n; a controller that stops, the open-loop one
without the amplitude entry, ends its episode truncated, since the env did not end it), the reset
``seed`` and ``infos`` (n + 1 entries of :data:`INFO_KEYS` and those of :data:`PATH_INFO_KEYS` the
rung's env reports, each a number or a vector of one shape: the pose and goal, time, success, falls
off the surface, health; the reset's entries that only a step reports are :data:`RESET_DEFAULTS`).
Datasets go below the folder ``datasets_path`` (Minari's ``MINARI_DATASETS_PATH``:
``<datasets_path>/<dataset id>/``), never into Minari's default under the home folder unless named.
"""

from __future__ import annotations

import functools
import importlib.metadata
import os
import warnings
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator

import gymnasium as gym
import numpy as np

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.benchmark import Rung
from oripixel_gym.core.config import SERVO_RANGES
from oripixel_gym.core.goal.rollout import run_goal_episode
from oripixel_gym.run_folder.cluster import job_pool
from oripixel_gym.run_folder.workers import results_of

from .controllers import calibrate_open_loop
from .rollouts import CONTEXT_RANGES, EPISODES_PER_JOB, ModelFiles, make_controller

MINARI_INSTALL = "pip install 'oripixel-gym[minari]'"
DATASETS_PATH_VARIABLE = "MINARI_DATASETS_PATH"
# The infos kept at the reset and every decision: what the reset and the steps of every rung report.
INFO_KEYS = ("distance", "yaw_error", "object_xy", "object_yaw", "goal_xy", "goal_yaw", "time")
# Kept where the steps report them: every rung's step outcome, and precision's hold and a path's progress.
STEP_INFO_KEYS = ("is_success", "object_left_surface", "healthy")
PATH_INFO_KEYS = ("held", "waypoint", "waypoints_reached", "completion", "tracking_error")
# What the reset's entry is of an info that only the steps report: no success, on the surface, healthy, nothing
# held nor reached yet.
RESET_DEFAULTS: dict[str, Any] = {"is_success": False, "object_left_surface": False, "healthy": True, "held": 0.0,
                                  "waypoint": 0, "waypoints_reached": 0, "completion": 0.0, "tracking_error": 0.0}


def import_minari():
    """The ``minari`` module; ``ImportError`` naming the extra that brings it otherwise."""
    try:
        import minari
    except ImportError as exc:
        raise ImportError(f"Minari datasets need the minari extra: {MINARI_INSTALL}") from exc
    return minari


@contextmanager
def datasets_path_set(datasets_path: str | os.PathLike) -> Iterator[Path]:
    """Minari's datasets folder (``MINARI_DATASETS_PATH``) set to ``datasets_path`` (created) while inside."""
    path = Path(datasets_path).resolve()
    path.mkdir(parents=True, exist_ok=True)
    before = os.environ.get(DATASETS_PATH_VARIABLE)
    os.environ[DATASETS_PATH_VARIABLE] = str(path)
    try:
        yield path
    finally:
        if before is None:
            del os.environ[DATASETS_PATH_VARIABLE]
        else:
            os.environ[DATASETS_PATH_VARIABLE] = before


def check_dataset_id(dataset_id: str, datasets_path: str | os.PathLike) -> Path:
    """The folder the dataset ``dataset_id`` will be in; ``ValueError`` if the id is not Minari's
    ``(namespace/)name-v<version>`` or a dataset of that id is in ``datasets_path`` already."""
    from minari.dataset.minari_dataset import parse_dataset_id

    try:
        parse_dataset_id(dataset_id)
    except (ValueError, TypeError):
        raise ValueError(f"--minari {dataset_id!r} is not a Minari dataset id: (namespace/)name-v<version>, "
                         f"e.g. oripixel/reach/scripted-v0") from None
    folder = Path(datasets_path) / dataset_id
    if folder.exists():
        raise ValueError(f"--minari {dataset_id}: {folder} holds a dataset already (a Minari dataset is never "
                         f"overwritten: pick another id or version, or delete it)")
    return folder


def export_env(r: Rung, held_out_object: str | None) -> dict[str, Any]:
    """The keyword arguments of the rung's env the episodes run on: its own setting, or the held-out episodes'
    of Table II object ``held_out_object``."""
    return r.default_config() if held_out_object is None else r.held_out_env(held_out_object)


def export_seeds(r: Rung, episodes: int, seed: int, held_out_object: str | None) -> list[int]:
    """The reset seeds of the episodes: ``seed`` on, or the first ``episodes`` held-out seeds of the object;
    ``ValueError`` naming the parameter if there are not that many."""
    if episodes < 1:
        raise ValueError(f"--episodes must be a positive integer, got {episodes}")
    if held_out_object is None:
        if not 0 <= seed < 2**32 - episodes:
            raise ValueError(f"--seed must be in [0, {2**32 - episodes}) for {episodes} episodes, got {seed}")
        return [seed + e for e in range(episodes)]
    if held_out_object not in r.held_out.objects:
        raise ValueError(f"--object {held_out_object!r} is not a held-out object of rung {r.name} "
                         f"({', '.join(r.held_out.objects)})")
    if episodes > r.held_out.episodes:
        raise ValueError(f"--episodes {episodes}: rung {r.name} holds {r.held_out.episodes} held-out episodes per "
                         f"object")
    return [r.held_out.episode_seed(held_out_object, e) for e in range(episodes)]


def open_loop_calibration(env_id: str, env_kwargs: dict[str, Any]) -> dict[str, float]:
    """The open-loop controller's speed [m/s] and yaw rate [rad/s] on the env's nominal surface: no drawn
    friction, start, object size or mass, dead modules nor servos."""
    nominal = {**env_kwargs, **dict.fromkeys((*CONTEXT_RANGES, "object_scale_range", "object_mass_range",
                                              "fault_count_range", *SERVO_RANGES))}
    return calibrate_open_loop(functools.partial(gym.make, env_id, **nominal))


def step_infos(reset_info: dict[str, Any], infos: list[dict[str, Any]]) -> dict[str, np.ndarray]:
    """The kept infos of an episode (module docstring) as arrays of n + 1 entries, the reset's first."""
    kept = [*INFO_KEYS, *(key for key in (*STEP_INFO_KEYS, *PATH_INFO_KEYS) if infos and key in infos[0])]
    return {key: np.array([reset_info.get(key, RESET_DEFAULTS.get(key)), *(info[key] for info in infos)])
            for key in kept}


def record_episodes(controller: str, env_id: str, env_kwargs: dict[str, Any], seeds: list[int],
                    model: ModelFiles | None, calibration: dict[str, float] | None) -> list[dict[str, Any]]:
    """The episodes of ``controller`` on ``gym.make(env_id, **env_kwargs)`` reset with ``seeds``, in one
    process: each a dict of ``seed``, ``observations``, ``actions``, ``rewards``, ``terminations``,
    ``truncations`` and ``infos`` (arrays, module docstring)."""
    env = gym.make(env_id, **env_kwargs)
    goal = env.unwrapped.goal_config
    period = goal.decision_period if goal.decision_period is not None else 1.0 / float(goal.params[2])
    policy = make_controller(controller, None if model is None else model.path(), calibration, period,
                             goal.max_time, goal)
    act = policy.act if hasattr(policy, "act") else policy
    episodes = []
    try:
        for seed in seeds:
            if hasattr(policy, "reset"):
                policy.reset()
            result = run_goal_episode(env, act, seed=seed)
            n = len(result["reward"])
            terminations, truncations = np.zeros(n, bool), np.zeros(n, bool)
            if n:
                terminations[-1] = result["terminated"]
                truncations[-1] = result["truncated"] or result["stopped"]
            episodes.append({"seed": seed, "observations": result["obs"], "actions": result["action"],
                             "rewards": result["reward"], "terminations": terminations, "truncations": truncations,
                             "infos": step_infos(result["reset_info"], result["infos"])})
    finally:
        env.close()
    return episodes


def episode_buffer(index: int, episode: dict[str, Any]):
    """One recorded episode as Minari's ``EpisodeBuffer`` of id ``index``."""
    from minari.data_collector import EpisodeBuffer

    return EpisodeBuffer(id=index, seed=episode["seed"], observations=episode["observations"],
                         actions=episode["actions"], rewards=list(episode["rewards"]),
                         terminations=list(episode["terminations"]), truncations=list(episode["truncations"]),
                         infos=episode["infos"])


def export_dataset(dataset_id: str, datasets_path: str | os.PathLike, r: Rung, controller: str,
                   model_path: str | None, seeds: list[int], held_out_object: str | None = None,
                   workers: int = 1, baseline: str | None = None):
    """Record ``controller`` (``open-loop``, ``scripted`` or ``hybrid``, the model at ``model_path``) on rung
    ``r``'s env (:func:`export_env`) for the episodes reset with ``seeds`` in ``workers`` processes, and write
    them as the Minari dataset ``dataset_id`` below ``datasets_path``; returns the ``MinariDataset``.
    ``baseline``: what the dataset's ``algorithm_name`` says (default: ``controller``)."""
    minari = import_minari()
    env_kwargs = export_env(r, held_out_object)
    with datasets_path_set(datasets_path) as root:
        check_dataset_id(dataset_id, root)
        env = gym.make(r.env_id, **env_kwargs)
        try:
            env.reset(seed=seeds[0])
            spec, observation_space, action_space = env.spec, env.observation_space, env.action_space
        finally:
            env.close()
        try:
            spec.to_json()
        except TypeError as exc:
            raise ValueError(f"the env's spec cannot be stored as JSON, so the dataset could not recover its env: "
                             f"{exc}") from None
        calibration = open_loop_calibration(r.env_id, env_kwargs) if controller == "open-loop" else None
        with job_pool("local", workers) as pool:
            model = pool.share(ModelFiles.read(model_path)) if model_path else None
            futures = [pool.submit(record_episodes, controller, r.env_id, env_kwargs,
                                   seeds[i:i + EPISODES_PER_JOB], model, calibration)
                       for i in range(0, len(seeds), EPISODES_PER_JOB)]
            episodes = [episode for job in results_of(futures, in_order=True) for episode in job]
        what = f"the held-out episodes of Table II object {held_out_object}" if held_out_object else "its own setting"
        description = (f"{baseline or controller} on {r.env_id} (rung {r.name} of the oripixel-gym benchmark), "
                       f"{what}: {len(seeds)} episodes reset with seeds {seeds[0]}..{seeds[-1]}")
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=r"`(author|author_email|code_permalink)` is set to None")
            return minari.create_dataset_from_buffers(
                dataset_id, [episode_buffer(i, e) for i, e in enumerate(episodes)], env=spec, eval_env=spec,
                algorithm_name=baseline or controller, description=description,
                observation_space=observation_space, action_space=action_space,
                requirements=[f"oripixel-gym=={importlib.metadata.version('oripixel-gym')}"])
