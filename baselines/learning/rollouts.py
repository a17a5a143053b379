"""The held-out episodes of ``oripixel-evaluate-goal`` and the record each one leaves in ``episodes.jsonl``.

The held-out set: Table II objects i, ii and iv (sizes and masses outside what ``oripixel-train``
draws), episode ``e`` of the k-th Table II object (i: 0, ii: 1, iv: 3) reset with seed
:func:`episode_seed` ``= HELD_OUT_SEED + 1000 * k + e``, which draws friction, start offset and yaw,
and goal as :data:`HELD_OUT_ENV` says; so every controller meets the same episodes.
:func:`evaluate_object` runs some episodes of one controller on one object in one process;
:func:`run_jobs` spreads such jobs over a job pool (:mod:`oripixel_gym.run_folder.cluster`: local worker
processes, or Ray tasks on a cluster, whose nodes get the model's files from this process:
:class:`ModelFiles`).

``episodes.jsonl`` is a journal (:mod:`oripixel_gym.run_folder.journal`) keyed by
:func:`episode_key` (controller, object, episode): a line a kill cut short is healed, and a damaged
line, a record :func:`check_record` refuses (a field missing or of the wrong type, a NaN or infinite
number, a seed that is not the episode's) or an episode on two lines is an error naming the file
and the line(s). :func:`check_env_settings` and :func:`check_hybrid_model` check a run's env
arguments and model in the calling process, before any worker starts.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator

import gymnasium as gym
import numpy as np

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.benchmark import reach
from oripixel_gym.core.config import GoalConfig
from oripixel_gym.core.geometry import quat_to_rpy
from oripixel_gym.core.goal.rollout import run_goal_episode
from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.run_folder.files import read_json
from oripixel_gym.run_folder.journal import Journal, JournalError, read_journal
from oripixel_gym.run_folder.cluster import DEFAULT_BACKEND, job_pool
from oripixel_gym.run_folder.workers import results_of

from .controllers import GoalController, OpenLoopController, PairController, ScriptedController, calibrate_open_loop
from .env_settings import TRAINING_ENV
from .hybrid import ALGORITHMS, HybridConfig, HybridPolicy, load_agent

CONTROLLERS = ("hybrid", "open-loop", "scripted")
HELD_OUT_OBJECTS = reach.HELD_OUT.objects  # the held-out set of the benchmark's first rung, OriPixelReach-v0
HELD_OUT_SEED = reach.HELD_OUT.seed  # training resets are seeded from small numbers; none reaches this range
# The held-out episodes: the training distribution's friction, start and goal ranges, on Table II objects as they are.
HELD_OUT_ENV: dict[str, Any] = {name: value for name, value in TRAINING_ENV.items()
                                if name not in ("obj", *reach.HELD_OUT.env)}
CONTEXT_RANGES = ("friction_range", "start_offset_range", "start_yaw_range")  # drawn per held-out episode
EPISODES_PER_JOB = 5  # episodes one worker runs before their results are written
EPISODES_FILE = "episodes.jsonl"

EpisodeKey = tuple[str, str, int]  # controller, object, episode
Job = tuple[str, str, list[int]]  # controller, object, episodes


def episode_seed(obj: str, episode: int) -> int:
    """The reset seed of held-out ``episode`` of Table II object ``obj`` (the same whatever else is evaluated)."""
    return HELD_OUT_SEED + 1000 * list(OBJECTS).index(obj) + episode


def held_out_env_kwargs(obj: str, env_overrides: dict[str, Any], **extra: Any) -> dict[str, Any]:
    """The ``OriPixelGoal-v0`` arguments of object ``obj``'s held-out episodes (``extra`` laid over them); where
    ``env_overrides`` name two objects (``objects``: the two-object rung), the ``OriPixelTwoObjects-v0``
    arguments with ``obj`` as both objects."""
    objects = {"objects": (obj, obj)} if "objects" in env_overrides else {"obj": obj}
    return {**HELD_OUT_ENV, **env_overrides, **objects, **extra}


def held_out_env_id(kwargs: dict[str, Any]) -> str:
    """The env of held-out episodes with the arguments ``kwargs``: ``OriPixelTwoObjects-v0`` where they name two
    objects, else ``OriPixelGoal-v0``."""
    return "OriPixelTwoObjects-v0" if "objects" in kwargs else "OriPixelGoal-v0"


def smoothness(trajectory: list[dict[str, np.ndarray]]) -> dict[str, float]:
    """The paper's smoothness terms over a whole episode: std of the object's height [mm] and the
    mean of the std of roll and of pitch [rad]; and Eq. 4's tilt term max|roll| + max|pitch| [rad]."""
    pos = np.concatenate([t["pos"].reshape(-1, 3) for t in trajectory])  # two objects: both objects' samples
    rpy = quat_to_rpy(np.concatenate([t["quat"].reshape(-1, 4) for t in trajectory]))
    return {"z_std_mm": float(pos[:, 2].std() * 1e3), "tilt_std_rad": float((rpy[:, 0].std() + rpy[:, 1].std()) / 2.0),
            "max_tilt_rad": float(np.abs(rpy[:, 0]).max() + np.abs(rpy[:, 1]).max())}


class TrajectoryLog(gym.Wrapper):
    """Keeps ``info["trajectory"]`` of every step (the env runs with ``record_trajectory=True``) out of the
    returned info, so an episode's infos stay small."""

    def reset(self, **kwargs):
        self.trajectory: list[dict[str, np.ndarray]] = []
        return self.env.reset(**kwargs)

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self.trajectory.append(info.pop("trajectory"))
        return obs, reward, terminated, truncated, info


def episode_record(controller: str, obj: str, episode: int, seed: int, result: dict[str, Any],
                   trajectory: list[dict[str, np.ndarray]], goal: dict[str, float]) -> dict[str, Any]:
    """One line of ``episodes.jsonl`` from an episode of :func:`~oripixel_gym.core.goal.rollout.run_goal_episode`."""
    info = {**result["reset_info"], **(result["infos"][-1] if result["infos"] else {})}
    reached = (info["distance"] <= goal["success_distance"] and abs(info["yaw_error"]) <= goal["success_yaw"]
               and info.get("final_waypoint", True))
    success = bool(info.get("is_success", False) or (result["stopped"] and reached))
    record = {"controller": controller, "object": obj, "episode": episode, "seed": seed, "success": success,
              "final_distance_mm": info["distance"] * 1e3, "final_yaw_error_deg": math.degrees(abs(info["yaw_error"])),
              "time_to_goal_s": info["time"] if success else None, "time_s": info["time"],
              "decisions": len(result["infos"]), "stopped": result["stopped"], "return": float(result["reward"].sum()),
              "object_left_surface": bool(info.get("object_left_surface", False)),
              "healthy": bool(info.get("healthy", True)), "context": info.get("context"),
              "goal_xy": info["goal_xy"], "goal_yaw": info["goal_yaw"],
              "path_xy": np.asarray(result["object_xy"]).round(5).tolist(),
              "path_yaw": np.asarray(result["object_yaw"]).round(5).tolist()}
    if trajectory:
        record.update(smoothness(trajectory))
    if "completion" in info:  # a path of waypoints
        record.update(completion=info["completion"], tracking_error_mm=info["tracking_error"] * 1e3)
    return record


def train_json_beside(model_path: str) -> Path:
    """The ``train.json`` of a model: in its folder or the one above (checkpoints/)."""
    for folder in (Path(model_path).parent, Path(model_path).parent.parent):
        if (folder / "train.json").exists():
            return folder / "train.json"
    raise FileNotFoundError(f"no train.json beside {model_path} or one folder up")


def make_controller(controller: str, model_path: str | None, calibration: dict[str, float] | None,
                    decision_period: float, max_time: float = math.inf,
                    goal: GoalConfig | None = None) -> GoalController | HybridPolicy:
    """One of :data:`CONTROLLERS`: the open-loop one runs on ``calibration``, the hybrid one is the model at
    ``model_path`` with the settings of its ``train.json``; ``goal``: the env's goal settings (with
    ``amplitude_action`` the scripted and open-loop controllers and the hybrid agent's prior use the amplitude
    entry)."""
    if controller == "scripted":
        return ScriptedController.for_goal(goal) if goal is not None else ScriptedController()
    if controller == "open-loop":
        return OpenLoopController(calibration["speed"], calibration["yaw_rate"], decision_period,
                                  max(1, int(min(max_time / decision_period, 10_000))),
                                  amplitude=goal is not None and goal.amplitude_action)
    settings = json.loads(train_json_beside(model_path).read_text())
    return HybridPolicy(load_agent(model_path, settings["algo"]), HybridConfig(**settings["hybrid"]), goal)


def open_loop_calibrations(objects: list[str], env_overrides: dict[str, Any]) -> dict[str, dict[str, float]]:
    """The open-loop controller's speed [m/s] and yaw rate [rad/s] per object, at nominal friction (printed)."""
    calibrations = {}
    for obj in objects:
        nominal = held_out_env_kwargs(obj, env_overrides, **dict.fromkeys(CONTEXT_RANGES))
        if "objects" in nominal:  # two objects: each one's rates alone on the same surface
            nominal = {**{k: v for k, v in nominal.items() if k not in ("objects", "starts")}, "obj": obj}
        calibrations[obj] = calibrate_open_loop(functools.partial(gym.make, "OriPixelGoal-v0", **nominal))
        print(f"open loop, object {obj}: {calibrations[obj]['speed'] * 1e3:.1f} mm/s heading straight, "
              f"{calibrations[obj]['yaw_rate']:.3f} rad/s turning (nominal friction)", flush=True)
    return calibrations


def evaluate_object(controller: str, obj: str, episodes: list[int], env_overrides: dict[str, Any],
                    model_path: str | None, calibration: dict[str, float] | None) -> list[dict[str, Any]]:
    """The given episodes of one controller on one object (one process; on the two-object rung, one controller
    per object, :class:`~baselines.learning.controllers.PairController`)."""
    kwargs = held_out_env_kwargs(obj, env_overrides, record_trajectory=True)
    env = TrajectoryLog(gym.make(held_out_env_id(kwargs), **kwargs))
    goal = env.unwrapped.goal_config
    period = goal.decision_period if goal.decision_period is not None else 1.0 / float(goal.params[2])
    if "objects" in kwargs:
        if controller == "hybrid":
            raise ValueError("the two-object rung has no hybrid agent (its prior acts on one object)")
        policy = PairController(*(make_controller(controller, None, calibration, period, goal.max_time, goal)
                                  for _ in range(2)))
    else:
        policy = make_controller(controller, model_path, calibration, period, goal.max_time, goal)
    act = policy.act if hasattr(policy, "act") else policy
    records = []
    for episode in episodes:
        seed = episode_seed(obj, episode)
        if hasattr(policy, "reset"):
            policy.reset()
        result = run_goal_episode(env, act, seed=seed)
        records.append(episode_record(controller, obj, episode, seed, result, env.trajectory,
                                      {"success_distance": goal.success_distance, "success_yaw": goal.success_yaw}))
    env.close()
    return records


def episode_jobs(controllers: list[str], objects: list[str], episodes: range,
                 done: set[tuple[str, str, int]]) -> list[Job]:
    """The episodes not in ``done`` (controller, object, episode), in jobs of at most :data:`EPISODES_PER_JOB`."""
    jobs = []
    for controller in controllers:
        for obj in objects:
            todo = [e for e in episodes if (controller, obj, e) not in done]
            for i in range(0, len(todo), EPISODES_PER_JOB):
                jobs.append((controller, obj, todo[i:i + EPISODES_PER_JOB]))
    return jobs


@dataclass(frozen=True)
class ModelFiles:
    """A model saved by ``oripixel-train`` (``name``, its bytes) and its ``train.json``: what a worker on
    another machine needs of ``--model``."""

    name: str
    model: bytes
    train_json: bytes

    @classmethod
    def read(cls, model_path: str) -> ModelFiles:
        return cls(Path(model_path).name, Path(model_path).read_bytes(), train_json_beside(model_path).read_bytes())

    def path(self) -> str:
        """The model as a file on this machine, its ``train.json`` beside it: written once per process,
        into a temporary folder removed when the process ends."""
        key = hashlib.sha256(self.model + b"\0" + self.train_json).hexdigest()
        if key not in _MODEL_COPIES:
            folder = tempfile.TemporaryDirectory(prefix="oripixel-model-")
            (Path(folder.name) / self.name).write_bytes(self.model)
            (Path(folder.name) / "train.json").write_bytes(self.train_json)
            _MODEL_COPIES[key] = folder
        return str(Path(_MODEL_COPIES[key].name) / self.name)


_MODEL_COPIES: dict[str, tempfile.TemporaryDirectory] = {}  # this worker's copies of the models it was sent


def evaluate_job(controller: str, obj: str, episodes: list[int], env_overrides: dict[str, Any],
                 model: ModelFiles | None, calibration: dict[str, float] | None) -> list[dict[str, Any]]:
    """:func:`evaluate_object` as a job of :func:`run_jobs`, in a worker that may be on another machine:
    the hybrid controller's model from ``model``'s bytes."""
    return evaluate_object(controller, obj, episodes, env_overrides, None if model is None else model.path(),
                           calibration)


def run_jobs(jobs: list[Job], env_overrides: dict[str, Any], model_path: str | None,
             calibrations: dict[str, dict[str, float]], workers: int, backend: str = DEFAULT_BACKEND,
             address: str | None = None) -> Iterator[dict[str, Any]]:
    """The records of ``jobs`` run on ``backend``'s job pool (:func:`~oripixel_gym.run_folder.cluster.job_pool`:
    ``workers`` spawned processes, which hold no copy of the run folder's lock nor of the torch the checks
    loaded, or Ray tasks on the cluster at ``address``), in the order of the jobs, with a progress bar.
    The model at ``model_path`` goes to the workers as :class:`ModelFiles`, once per pool. On a Ctrl-C the
    records of the jobs already done come first, then the ``KeyboardInterrupt``; the running jobs are
    ended at once."""
    from tqdm import tqdm

    with job_pool(backend, workers, address) as pool:
        hybrid = any(c == "hybrid" for c, _, _ in jobs)
        model = pool.share(ModelFiles.read(model_path)) if model_path and hybrid else None
        futures = [pool.submit(evaluate_job, c, obj, eps, env_overrides, model if c == "hybrid" else None,
                               calibrations.get(obj)) for c, obj, eps in jobs]
        with tqdm(total=sum(len(eps) for _, _, eps in jobs), desc="held-out episodes", unit="ep") as bar:
            for records in results_of(futures, in_order=True):
                for record in records:
                    yield record
                    bar.update(1)


def episode_key(record: dict[str, Any]) -> EpisodeKey:
    """The (controller, object, episode) of an ``episodes.jsonl`` record; ``ValueError`` naming a bad one."""
    controller, obj, episode = record.get("controller"), record.get("object"), record.get("episode")
    if controller not in CONTROLLERS:
        raise ValueError(f"controller {controller!r} is not one of {', '.join(CONTROLLERS)}")
    if obj not in OBJECTS:
        raise ValueError(f"object {obj!r} is not one of {', '.join(OBJECTS)}")
    if not isinstance(episode, int) or isinstance(episode, bool) or episode < 0:
        raise ValueError(f"episode {episode!r} is not an episode index (an integer >= 0)")
    return controller, obj, episode


# Fields of a record that the summary and the figures read, and their types (a float field may hold an int).
RECORD_FIELDS: dict[str, tuple[type, ...]] = {
    "seed": (int,), "success": (bool,), "final_distance_mm": (float, int), "final_yaw_error_deg": (float, int),
    "time_to_goal_s": (float, int, type(None)), "time_s": (float, int), "object_left_surface": (bool,),
    "healthy": (bool,), "goal_xy": (list, tuple), "path_xy": (list, tuple)}


def non_finite_field(value: Any, name: str) -> str | None:
    """The name of the first NaN or infinite number in ``value`` (nested lists, tuples and dicts), or None."""
    if isinstance(value, float) and not math.isfinite(value):
        return name
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, (list, tuple)) else ()
    for key, item in items:
        if (found := non_finite_field(item, f"{name}.{key}" if isinstance(value, dict) else f"{name}[{key}]")):
            return found
    return None


def check_record(record: dict[str, Any]) -> dict[str, Any]:
    """``record`` if it is a whole episode record of the held-out set; ``ValueError`` naming the field otherwise."""
    for name, types in RECORD_FIELDS.items():
        if name not in record:
            raise ValueError(f"no field {name!r}")
        value = record[name]
        if not isinstance(value, types) or (isinstance(value, bool) and bool not in types):
            raise ValueError(f"field {name!r} is {value!r}, not of type {' or '.join(t.__name__ for t in types)}")
    for name, value in record.items():
        if (found := non_finite_field(value, name)):
            raise ValueError(f"field {found} is not a finite number")
    controller, obj, episode = episode_key(record)
    if record["seed"] != episode_seed(obj, episode):
        raise ValueError(f"seed {record['seed']} is not the seed of held-out episode {episode} of object {obj} "
                         f"({episode_seed(obj, episode)})")
    return record


def load_records(path: Path) -> list[dict[str, Any]]:
    """The records of an ``episodes.jsonl`` in key order, read as :class:`~oripixel_gym.run_folder.journal.Journal`
    does (a cut last line is left out, with a warning) without changing the file."""
    return read_journal(path, episode_key, validate=check_record, what="episode")


def open_episode_journal(out: Path) -> Journal:
    """``out``'s ``episodes.jsonl`` open for appending, healed and checked (a :class:`JournalError` that says
    what to do otherwise)."""
    try:
        return Journal(out / EPISODES_FILE, episode_key, validate=check_record, what="episode")
    except JournalError as exc:
        raise JournalError(f"{exc}. Fix or delete the line(s) it names (an episode without a line is run again) "
                           f"and rerun") from exc


def check_env_settings(objects: list[str], env_overrides: dict[str, Any],
                       first_episode: int) -> tuple[gym.Space, gym.Space]:
    """Build each object's held-out env as a worker does and reset it to its first episode: the env's
    ``TypeError`` / ``ValueError`` names an argument it refuses. Returns the observation and action spaces."""
    for obj in objects:
        kwargs = held_out_env_kwargs(obj, env_overrides, record_trajectory=True)
        env = gym.make(held_out_env_id(kwargs), **kwargs)
        try:
            env.reset(seed=episode_seed(obj, first_episode))
            spaces = env.observation_space, env.action_space
        finally:
            env.close()
    return spaces


def check_hybrid_model(model_path: str, observation_space: gym.Space, action_space: gym.Space) -> None:
    """Load the model at ``model_path`` once as the algorithm its ``train.json`` names and check its spaces'
    shapes against the goal env's; ``ValueError`` (or :class:`~oripixel_gym.run_folder.files.RunFolderError`)
    naming the file otherwise."""
    train_json = train_json_beside(model_path)
    settings = read_json(train_json)
    try:
        algo = settings["algo"]
        HybridConfig(**settings["hybrid"])
        if algo not in ALGORITHMS:
            raise ValueError(f"algo {algo!r} is not one of {', '.join(ALGORITHMS)}")
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{train_json}: not the train.json of an oripixel-train run "
                         f"({type(exc).__name__}: {exc})") from exc
    try:
        model = load_agent(model_path, algo)
    except Exception as exc:  # SB3 fails on a damaged zip or another algorithm's model in many ways
        for other in ALGORITHMS:
            if other != algo and loads_as(model_path, other):
                raise ValueError(f"--model {model_path} is a {other} model, but {train_json} says "
                                 f"algo {algo!r}") from exc
        raise ValueError(f"--model {model_path} is not a {algo} model ({type(exc).__name__}: {exc})") from exc
    for name, env_space, model_space in (("observation", observation_space, model.observation_space),
                                         ("action", action_space, model.action_space)):
        if model_space.shape != env_space.shape:
            raise ValueError(f"--model {model_path}: its {name} space has shape {model_space.shape}, "
                             f"the held-out OriPixelGoal-v0's has {env_space.shape}")


def loads_as(model_path: str, algo: str) -> bool:
    """Whether the model at ``model_path`` loads as an ``algo`` model."""
    try:
        load_agent(model_path, algo)
    except Exception:
        return False
    return True
