"""``oripixel-train``: train the hybrid agent (SAC or PPO over the CPG of ``OriPixelGoal-v0``).

    oripixel-train --out runs/hybrid [--algo sac] [--timesteps 100000] [--n-envs N] [--vec native|subproc|ray]
                   [--address auto] [--seed 0] [--rung reach]
                   [--prior scripted|none] [--env NAME=VALUE ...] [--hyperparams FILE] [--set NAME=VALUE ...]
                   [--checkpoint-every 5000] [--resume]

The learner's SB3 hyperparameters are data (:mod:`baselines.learning.hyperparams`): the shipped
``sac.yaml`` / ``ppo.yaml``, or the YAML file ``--hyperparams`` names instead, with ``--set NAME=VALUE``
(JSON values, repeatable) laid over them: ``--set learning_rate=1e-4 --set policy_kwargs='{"net_arch": [64, 64]}'``.

Writes into ``--out`` as it goes: ``train.json`` (everything the run was made with, the hyperparameters
included), ``monitor/`` (one ``<env>.monitor.csv`` per env in SB3's monitor format: every training
episode's return ``r``, length ``l``, the run's training time ``t`` [s] and ``is_success`` at its end, and
``decisions``, the run's decision count over all envs then), ``progress.csv`` (SB3's training figures; a
resumed run keeps the earlier ones as ``progress.before_<decisions>.csv``), ``checkpoints/`` (the model
every ``--checkpoint-every`` decisions, the SAC replay buffer with the newest one), ``final.zip`` and
``learning_curve.png`` / ``.csv`` at the end. The files a resume reads are written atomically and
fsync'd, and one process at a time writes a run folder (``run.lock``: a second one exits with status 2).

``--rung NAME`` trains on a rung of the benchmark (:data:`oripixel_gym.benchmark.RUNGS`, by name:
``reach``, the default, ``precision``, ``waypoints``, ``faulty-modules``, ...): its benchmark setting,
the ``default_config()`` of its registered env id, is the training distribution, and the hybrid agent
takes its action and observation sizes and its prior from that env (:mod:`baselines.learning.hybrid`:
the amplitude entry of ``precision``, the dead-module mask of ``faulty-modules``). The rung is stored in
``train.json``; ``oripixel-benchmark --rung NAME --baseline RUN/final.zip`` scores the model on its
held-out set.

``--resume`` continues from the newest checkpoint that loads, with the stored settings (the rung
included; a run from before ``--rung`` is ``reach``'s): an option may be repeated but not changed,
except ``--timesteps``, ``--n-envs``, ``--vec``, ``--checkpoint-every`` and ``--no-progress``.
A damaged checkpoint (or, with SAC, one whose replay buffer is damaged or missing) is set aside as
``<name>.damaged`` and the one before it used, said on stderr. The run keeps only what the model kept:
episodes that ended after that checkpoint leave ``monitor/`` and ``progress.csv``. The resumed envs are
seeded from ``--seed`` and the decisions done, so they replay no episode, and the learner's random
generators continue from where the checkpoint saved them. Ctrl-C or SIGTERM stops at the next decision,
saves a checkpoint and the learning curve so far and exits with status 130 (the env workers ignore
both signals). The envs, one per CPU by default, run in ``SubprocVecEnv`` workers (``--vec subproc``, the
default), on threads of the learner's process (``--vec native``,
:class:`~baselines.learning.vec_env.NativeVecEnv`: MuJoCo steps without the GIL, but the goal env's Python
between physics steps does not) or in Ray actors on the cluster at ``--address`` (``--vec ray``,
:class:`~baselines.learning.vec_env.RayVecEnv`; ``--address`` as for the other commands'
``--backend ray``, :mod:`oripixel_gym.run_folder.cluster`, given anew on each resume); all three give the
same envs the same calls. ``--env`` passes any
``OriPixelGoal-v0`` argument (JSON values: ``--env obj='"ii"'``, ``--env friction_range='[0.3, 0.7]'``);
they are laid over the rung's setting (``reach``'s is ``baselines.learning.env_settings.TRAINING_ENV``,
the training distribution: docs/learning.md#the-training-distribution).
"""

from __future__ import annotations

import argparse
import csv
import functools
import io
import json
import os
import random
import re
import signal
import sys
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from oripixel_gym import jsonable
from oripixel_gym.run_folder.cluster import check_ray
from oripixel_gym.run_folder.files import RunFolderError, atomic_write, read_json, write_json_atomic, write_text_atomic
from oripixel_gym.run_folder.lock import RunLock, RunLockedError
from oripixel_gym.run_folder.options import argument_parser, conflicts_message, given_options, option_conflicts
from oripixel_gym.run_folder.workers import end_with_parent

from .env_settings import DEFAULT_RUNG, RUNG_NAMES, parse_assignment, parse_env_argument, training_env
from .hybrid import ALGORITHMS, PRIORS, HybridConfig, load_agent, make_agent, make_hybrid_env
from .hyperparams import default_hyperparams, default_path, effective_hyperparams

CHECKPOINT_PREFIX = "hybrid"
CHECKPOINT_RE = re.compile(rf"{CHECKPOINT_PREFIX}_(\d+)_steps\.zip$")
HYBRID_OPTIONS = ("prior", "direction_gain", "rotation_gain", "amplitude_gain")
# Settings that may differ on --resume (how, not what, is run).
EXECUTION_OPTIONS = ("timesteps", "n_envs", "vec", "checkpoint_every", "progress")
MONITOR_FIELDS = ("r", "l", "t", "is_success", "decisions")
SEED_LIMIT = 2**32  # NumPy's global seed is below it


def build_parser() -> argparse.ArgumentParser:
    p = argument_parser(prog="oripixel-train", description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="run folder (created; with --resume: the run to continue)")
    p.add_argument("--algo", choices=ALGORITHMS, default="sac", help="learner (default: sac)")
    p.add_argument("--timesteps", type=int, default=100_000, help="total decisions over all envs (default: 100000)")
    p.add_argument("--n-envs", type=int, default=os.cpu_count() or 1, help="parallel envs (default: all CPUs)")
    p.add_argument("--vec", choices=("native", "subproc", "ray"), default="subproc",
                   help="subproc: one worker process per env (default, 10-20 %% faster on 2 cores: the goal env's "
                        "Python per control tick contends for the GIL on threads); native: threads of this process; "
                        "ray: one Ray actor per env on the cluster at --address")
    p.add_argument("--address", help="the Ray cluster of --vec ray: 'auto', 'HOST:PORT', 'ray://HOST:10001' or 'local' "
                                     "(a private instance of --n-envs CPUs); default: RAY_ADDRESS, else a cluster "
                                     "started here by 'ray start', else a private instance")
    p.add_argument("--seed", type=int, default=0, help=f"seed of the learner in [0, {SEED_LIMIT}); env i is seeded "
                                                       "seed + i (default: 0)")
    p.add_argument("--rung", choices=RUNG_NAMES, default=DEFAULT_RUNG,
                   help=f"the benchmark rung whose setting is the training distribution (default: {DEFAULT_RUNG})")
    p.add_argument("--prior", choices=PRIORS, default="scripted",
                   help="scripted: the policy corrects ScriptedController (residual RL); none: it acts alone")
    p.add_argument("--direction-gain", type=float, default=HybridConfig.direction_gain,
                   help="heading correction [pi rad] per unit of policy action (prior scripted)")
    p.add_argument("--rotation-gain", type=float, default=HybridConfig.rotation_gain,
                   help="rotation-command correction per unit of policy action (prior scripted)")
    p.add_argument("--amplitude-gain", type=float, default=HybridConfig.amplitude_gain,
                   help="amplitude-entry correction per unit of policy action (prior scripted, a rung with the "
                        "amplitude entry)")
    p.add_argument("--env", type=parse_env_argument, action="append", default=[], metavar="NAME=VALUE",
                   help="an OriPixelGoal-v0 argument over the rung's setting (repeatable)")
    p.add_argument("--hyperparams", metavar="FILE",
                   help="YAML file of SB3 hyperparameters replacing the algorithm's shipped one "
                        "(baselines/learning/hyperparams/<algo>.yaml; a key left out takes SB3's default)")
    p.add_argument("--set", type=functools.partial(parse_assignment, option="--set"), action="append", default=[],
                   metavar="NAME=VALUE", dest="sets", help="a hyperparameter over those (JSON value; repeatable)")
    p.add_argument("--checkpoint-every", type=int, default=5_000, help="decisions between checkpoints (default: 5000)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out from its newest checkpoint")
    p.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bar")
    return p


# --- settings (train.json) ------------------------------------------------------------------------------
def check_execution(args: argparse.Namespace) -> None:
    """``ValueError`` naming the option if a count is not a positive integer or the seed is out of range."""
    for name in ("timesteps", "n_envs", "checkpoint_every"):
        if getattr(args, name) < 1:
            raise ValueError(f"--{name.replace('_', '-')} must be a positive integer, got {getattr(args, name)}")
    if not 0 <= args.seed < SEED_LIMIT:
        raise ValueError(f"--seed must be in [0, {SEED_LIMIT}), got {args.seed}")
    if not args.resume:
        check_address(args.address, args.vec)


def check_address(address: str | None, vec: str) -> None:
    """``ValueError`` if ``--address`` is given without ``--vec ray``, or ``--vec ray`` without Ray installed."""
    if address is not None and vec != "ray":
        raise ValueError(f"--address is only used with --vec ray, not --vec {vec}")
    if vec == "ray":
        check_ray("--vec ray")


def new_run_settings(args: argparse.Namespace) -> dict[str, Any]:
    """What a new run is made with (``train.json``), checked: one env and the learner are built on
    them, so a bad env argument or a hyperparameter SB3 refuses fails here, named (``ValueError``)."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    settings = {"algo": args.algo, "seed": args.seed, "rung": args.rung,
                "hybrid": HybridConfig(args.prior, args.direction_gain, args.rotation_gain,
                                       args.amplitude_gain).to_dict(),
                "env": {**training_env(args.rung), **dict(args.env)},
                "hyperparams": effective_hyperparams(args.algo, args.hyperparams, args.sets),
                **{name: getattr(args, name) for name in EXECUTION_OPTIONS}}
    env = make_hybrid_env(settings["env"], settings["hybrid"])
    try:
        make_agent(settings["algo"], DummyVecEnv([lambda: env]), settings["seed"], settings["hyperparams"])
    except (ValueError, TypeError, AssertionError) as exc:
        source = (f"--hyperparams {args.hyperparams}" if args.hyperparams else
                  f"the hyperparameters of {default_path(args.algo)}")
        sets = " with " + " ".join(f"--set {name}" for name, _ in args.sets) if args.sets else ""
        raise ValueError(f"{source}{sets}: SB3's {settings['algo'].upper()} refuses them: {exc}") from None
    finally:
        env.close()
    return settings


def resume_conflicts(stored: dict[str, Any], given: dict[str, Any]) -> list[str]:
    """The options ``given`` (parsed values, by destination) that would change what the run in
    ``train.json`` ``stored`` learns, each as ``--name VALUE (the run has STORED)``."""
    conflicts = option_conflicts({k: given[k] for k in ("algo", "seed", "rung") if k in given}, stored)
    conflicts += option_conflicts({k: given[k] for k in HYBRID_OPTIONS if k in given}, stored["hybrid"])
    for name, value in given.get("env", []):
        if name not in stored["env"] or jsonable(value) != stored["env"][name]:
            has = json.dumps(stored["env"][name]) if name in stored["env"] else "the env's default"
            conflicts.append(f"--env {name}={json.dumps(jsonable(value))} (the run has {has})")
    if "hyperparams" in given or "sets" in given:
        sets = dict(given.get("sets", []))
        effective = effective_hyperparams(stored["algo"], given.get("hyperparams"), sets.items(),
                                          base=stored["hyperparams"])
        for name in dict.fromkeys([*effective, *stored["hyperparams"]]):
            if effective.get(name, ...) != stored["hyperparams"].get(name, ...):  # ...: not given, SB3's default
                option = f"--set {name}" if name in sets else f"--hyperparams {given['hyperparams']}"
                gives = json.dumps(effective[name]) if name in effective else "SB3's default"
                has = json.dumps(stored["hyperparams"][name]) if name in stored["hyperparams"] else "SB3's default"
                conflicts.append(f"{option} gives {name} = {gives} (the run has {has})")
    return conflicts


def resumed_settings(out: Path, given: dict[str, Any]) -> dict[str, Any]:
    """The stored settings of the run in ``out`` with the execution options ``given`` on this command
    line; ``ValueError`` if a given option would change what is learned."""
    path = out / "train.json"
    stored = read_json(path)
    missing = [k for k in ("algo", "seed", "hybrid", "env") if not isinstance(stored, dict) or k not in stored]
    if missing:
        raise RunFolderError(f"{path}: not the train.json of an oripixel-train run (no {', '.join(missing)})")
    stored.setdefault("hyperparams", default_hyperparams(stored["algo"]))  # a run from before they were stored
    stored.setdefault("rung", DEFAULT_RUNG)  # a run from before --rung trained on reach's setting
    stored["hybrid"] = HybridConfig(**stored["hybrid"]).to_dict()  # a gain added since takes its default
    conflicts = resume_conflicts(stored, given)
    if conflicts:
        raise ValueError(conflicts_message(out, conflicts))
    return {**stored, **{k: given[k] for k in EXECUTION_OPTIONS if k in given}}


# --- the training monitor ---------------------------------------------------------------------------------
class TrainingMonitor:
    """``monitor/<env>.monitor.csv``, written by the learner's process: a row per training episode as it
    ends, in SB3's monitor format (a JSON header line, the column names, then ``r,l,t,is_success``)
    plus ``decisions``, the run's decision count over all envs at its end. ``t`` is the run's training
    time [s]; a resumed run starts from ``seconds``, the time its checkpoint was saved at."""

    def __init__(self, folder: Path, seconds: float = 0.0):
        folder.mkdir(parents=True, exist_ok=True)
        self.folder, self.started = folder, time.perf_counter() - seconds
        self._files: dict[int, Any] = {}

    def seconds(self) -> float:
        """The run's training time so far [s]."""
        return time.perf_counter() - self.started

    def record(self, env: int, episode: dict[str, Any], decisions: int) -> None:
        """The episode SB3's ``Monitor`` reported for env ``env`` (``r``, ``l``, ``is_success``)."""
        if env not in self._files:
            fh = self._files[env] = open(self.folder / f"{env}.monitor.csv", "a", encoding="utf-8", newline="")
            if fh.tell() == 0:
                header = {"t_start": time.time() - self.seconds(), "env_id": "OriPixelGoal-v0"}
                fh.write(f"#{json.dumps(header)}\n{','.join(MONITOR_FIELDS)}\n")
        row = (episode["r"], episode["l"], round(self.seconds(), 6), bool(episode["is_success"]), decisions)
        self._files[env].write(",".join(str(v) for v in row) + "\n")
        self._files[env].flush()

    def close(self) -> None:
        for fh in self._files.values():
            fh.close()
        self._files.clear()


def _monitor_file(path: Path, n_files: int) -> tuple[str, list[dict[str, Any]]]:
    """The header line and the rows of one monitor file. A row an older oripixel-train wrote without
    ``decisions`` gets the lockstep count (``n_files`` times its env's decisions so far). A last line
    a kill cut short is dropped; any other bad line is a :class:`RunFolderError` naming the file and line."""
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    header = lines[0] if lines and lines[0].startswith("#") else ""
    body = lines[1:] if header else lines
    if not body:
        return header, []
    columns = body[0].strip().split(",")
    rows, env_decisions = [], 0
    for number, line in enumerate(body[1:], start=3 if header else 2):
        try:
            row = dict(zip(columns, next(csv.reader([line])), strict=True))
            episode = {"r": float(row["r"]), "l": int(row["l"]), "t": float(row["t"]),
                       "is_success": row["is_success"] == "True"}
            env_decisions += episode["l"]
            episode["decisions"] = int(row["decisions"]) if "decisions" in row else n_files * env_decisions
        except (ValueError, KeyError, StopIteration) as exc:
            if number == len(lines) and not line.endswith("\n"):
                break  # cut by a kill while it was written
            raise RunFolderError(f"{path}, line {number}: not a monitor row ({line.strip()!r}: {exc})") from None
        rows.append(episode)
    return header, rows


def read_monitor(folder: Path) -> list[list[dict[str, Any]]]:
    """Every training episode of the run's monitor files, one list per env in the order they ended:
    return ``r``, decisions ``l`` of its own, training time ``t`` [s], ``is_success`` and ``decisions``
    (the run's, over all envs, at its end)."""
    paths = sorted(folder.glob("*.monitor.csv"))
    return [_monitor_file(path, len(paths))[1] for path in paths]


def keep_monitor_until(folder: Path, decisions: int) -> tuple[int, float]:
    """Drop the episodes that ended after ``decisions`` from the monitor files (each rewritten
    atomically); the number dropped and the latest training time ``t`` [s] kept."""
    paths = sorted(folder.glob("*.monitor.csv"))
    dropped, last_t = 0, 0.0
    for path in paths:
        header, rows = _monitor_file(path, len(paths))
        kept = [row for row in rows if row["decisions"] <= decisions]
        dropped += len(rows) - len(kept)
        last_t = max([last_t, *(row["t"] for row in kept)])
        lines = [",".join(str(row[name]) for name in MONITOR_FIELDS) + "\n" for row in kept]
        write_text_atomic(path, header + ",".join(MONITOR_FIELDS) + "\n" + "".join(lines))
    return dropped, last_t


def keep_progress_until(out: Path, decisions: int) -> None:
    """SB3's ``progress.csv`` (its logger starts the file anew) becomes ``progress.before_<decisions>.csv``,
    its rows of later decisions dropped. A resume from the same checkpoint again keeps the first one:
    a run that went no further holds no row of its own up to ``decisions``."""
    path, kept = out / "progress.csv", out / f"progress.before_{decisions}.csv"
    if not path.exists():
        return
    if not kept.exists():
        with open(path, encoding="utf-8", newline="") as f:
            reader = csv.DictReader(f)
            fields = reader.fieldnames
            rows = [row for row in reader if _logged_decisions(row) <= decisions]
        text = io.StringIO()
        if fields:
            writer = csv.DictWriter(text, fields, lineterminator="\n")
            writer.writeheader()
            writer.writerows(rows)
        write_text_atomic(kept, text.getvalue())
    path.unlink()


def _logged_decisions(row: dict[str, str]) -> float:
    try:
        return float(row["time/total_timesteps"])
    except (KeyError, TypeError, ValueError):
        return float("inf")  # no count (a row cut by a kill): not kept


# --- checkpoints ------------------------------------------------------------------------------------------
def checkpoint_files(folder: Path) -> list[tuple[int, Path]]:
    """The checkpoints in ``folder`` as (decisions, path), oldest first."""
    return sorted((int(m.group(1)), p) for p in folder.glob(f"{CHECKPOINT_PREFIX}_*_steps.zip")
                  if (m := CHECKPOINT_RE.search(p.name)))


def newest_checkpoint(folder: Path) -> tuple[Path, int] | None:
    """The checkpoint with the most decisions in ``folder`` and that number, or None."""
    found = checkpoint_files(folder)
    return (found[-1][1], found[-1][0]) if found else None


def replay_buffer_path(checkpoint: Path) -> Path:
    return checkpoint.with_name(checkpoint.name.replace("_steps.zip", "_replay_buffer.pkl"))


def generator_states(model) -> dict[str, Any]:
    """The states of the random generators the learner draws from: Python's, NumPy's and torch's
    global ones (minibatches, replay samples, policy noise) and its action space's (SAC's random
    actions before ``learning_starts``)."""
    import torch

    return {"python": random.getstate(), "numpy": np.random.get_state(), "torch": torch.get_rng_state().numpy(),
            "action_space": model.action_space.np_random.bit_generator.state}


def restore_generator_states(model, states: dict[str, Any]) -> None:
    import torch

    random.setstate(states["python"])
    np.random.set_state(states["numpy"])
    torch.set_rng_state(torch.from_numpy(states["torch"]))
    model.action_space.np_random.bit_generator.state = states["action_space"]


def segment_seed(seed: int, decisions: int) -> int:
    """The env seed of the part of a run that starts after ``decisions``: the run's ``seed`` at 0, else
    one drawn from both, so that no env of a resumed run replays an episode of an earlier part."""
    return seed if decisions == 0 else int(np.random.SeedSequence([seed, decisions]).generate_state(1)[0])


def save_checkpoint(model, folder: Path, training_seconds: float) -> Path:
    """The model at its decision count, with what a resume continues from (``model.training_state``:
    the learner's random generators and the training time [s]) and, with SAC, the replay buffer beside
    it. Each file is written atomically and fsync'd, the buffer first, so that a checkpoint never lacks
    its buffer; the older buffers are removed once both are written."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{CHECKPOINT_PREFIX}_{model.num_timesteps}_steps.zip"
    model.training_state = {"generators": generator_states(model), "training_seconds": training_seconds}
    buffer = replay_buffer_path(path) if getattr(model, "replay_buffer", None) is not None else None
    if buffer is not None:
        with atomic_write(buffer) as fh:
            model.save_replay_buffer(fh)
    with atomic_write(path) as fh:
        model.save(fh)
    if buffer is not None:
        for old in folder.glob("*_replay_buffer.pkl"):
            if old != buffer:
                old.unlink()
    return path


def _say(message: str) -> None:
    print(f"oripixel-train: {message}", file=sys.stderr, flush=True)


def _set_aside(path: Path, why: str) -> None:
    """Rename a checkpoint that cannot be resumed (and its replay buffer) to ``<name>.damaged``, saying why
    (``why``: what is wrong with it, e.g. ``does not load (...)``)."""
    for file in (path, replay_buffer_path(path)):
        if file.exists():
            os.replace(file, file.with_name(file.name + ".damaged"))
    _say(f"{path}: {why}: set aside as {path.name}.damaged")


def _load_replay_buffer(model, checkpoint: Path) -> str | None:
    """Load the replay buffer beside ``checkpoint`` into ``model`` (SAC); None if it did (or PPO has
    none), else what is wrong with it."""
    if getattr(model, "replay_buffer", None) is None:
        return None
    buffer = replay_buffer_path(checkpoint)
    if not buffer.exists():
        return f"its replay buffer {buffer.name} is missing"
    try:
        model.load_replay_buffer(buffer)
    except Exception as exc:  # a damaged pickle raises whatever its first bad byte gives
        return f"its replay buffer {buffer.name} does not load ({type(exc).__name__}: {exc})"
    return None


def load_checkpoint(folder: Path, algo: str, venv) -> tuple[Any, int, Path] | None:
    """The newest checkpoint in ``folder`` that loads, with its replay buffer (SAC), on ``venv``: (model,
    decisions, path), or None if there is no checkpoint. The newer ones that do not are set aside
    (:func:`_set_aside`). If no SAC checkpoint has a usable replay buffer, the newest model that loads
    is resumed with an empty one, said on stderr. :class:`RunFolderError` naming each if none loads."""
    failed: list[tuple[int, Path, str]] = []
    fallback = None  # the newest SAC model that loads without its replay buffer, and why
    for steps, path in reversed(checkpoint_files(folder)):
        try:
            model = load_agent(str(path), algo, venv)
            if model.num_timesteps != steps:
                raise ValueError(f"it holds {model.num_timesteps} decisions")
        except Exception as exc:  # a damaged zip raises whatever its first bad byte gives
            failed.append((steps, path, f"does not load ({type(exc).__name__}: {exc})"))
            continue
        why = _load_replay_buffer(model, path)
        if why is None:
            for _, damaged, reason in failed:
                _set_aside(damaged, reason)
            return model, steps, path
        failed.append((steps, path, why))
        fallback = fallback or (model, steps, path, why)
    if fallback is None:
        if failed:
            raise RunFolderError(f"no checkpoint in {folder} loads: "
                                 + "; ".join(f"{path.name}: {why}" for _, path, why in failed))
        return None
    model, steps, path, why = fallback
    for newer, damaged, reason in failed:
        if newer > steps:
            _set_aside(damaged, reason)
    _say(f"{path}: {why}, and no other checkpoint has one: resuming it with an empty replay buffer")
    return model, steps, path


# --- training ---------------------------------------------------------------------------------------------
class StopRequest:
    """SIGINT / SIGTERM: while the learner runs (:attr:`armed`), the first one stops it at the next
    decision (:attr:`signum`); at any other time, or a second one, they raise ``KeyboardInterrupt``."""

    def __init__(self):
        self.signum: int | None = None
        self.armed = False

    def __call__(self, signum, frame) -> None:
        if not self.armed or self.signum is not None:
            raise KeyboardInterrupt(f"signal {signum}")
        self.signum = signum

    @contextmanager
    def handling(self) -> Iterator[StopRequest]:
        previous = {s: signal.signal(s, self) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            yield self
        finally:
            for s, handler in previous.items():
                signal.signal(s, handler)


def make_recorder(monitor: TrainingMonitor, checkpoints: Path, every: int, stop: StopRequest):
    from stable_baselines3.common.callbacks import BaseCallback

    class RunRecorder(BaseCallback):
        """After each step of the envs: the episodes that ended into the monitor, a checkpoint every
        ``every`` decisions (counted over all envs), and the end of learning if a signal asked for it."""

        def _init_callback(self) -> None:
            self.next_save = (self.model.num_timesteps // every + 1) * every

        def _on_step(self) -> bool:
            for env, info in enumerate(self.locals["infos"]):
                if "episode" in info:
                    monitor.record(env, info["episode"], self.model.num_timesteps)
            if self.model.num_timesteps >= self.next_save:
                save_checkpoint(self.model, checkpoints, monitor.seconds())
                self.next_save = (self.model.num_timesteps // every + 1) * every
            return stop.signum is None

    return RunRecorder()


def make_worker_env(env_kwargs: dict[str, Any], hybrid: dict[str, Any]):
    """A hybrid env in a ``SubprocVecEnv`` worker, deaf to SIGINT and SIGTERM: a Ctrl-C reaches the
    whole process group, and the learner's process stops the run and then closes its workers. A worker
    whose learner is killed ends without a word (:func:`~oripixel_gym.run_folder.workers.end_with_parent`)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    end_with_parent()
    return make_hybrid_env(env_kwargs, hybrid)


def make_training_venv(settings: dict[str, Any]):
    """The run's vector env (envs seeded ``seed + i``; SB3's ``Monitor`` on each, writing no file): a
    :class:`~baselines.learning.vec_env.NativeVecEnv`, or ``SubprocVecEnv`` workers with ``vec`` "subproc"."""
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    from .vec_env import NativeVecEnv, RayVecEnv

    n_envs, vec = settings["n_envs"], settings.get("vec", "subproc")  # a train.json from before --vec: subproc
    subproc = n_envs > 1 and vec == "subproc"
    env_fn = functools.partial(make_worker_env if subproc else make_hybrid_env, settings["env"], settings["hybrid"])
    vec_env_cls, vec_env_kwargs = ((RayVecEnv, {"address": settings.get("address")}) if vec == "ray" else
                                   (SubprocVecEnv if subproc else NativeVecEnv, None))
    return make_vec_env(env_fn, n_envs=n_envs, seed=settings["seed"], vec_env_cls=vec_env_cls,
                        vec_env_kwargs=vec_env_kwargs, monitor_kwargs={"info_keywords": ("is_success",)})


def learning_curve(per_env: list[list[dict[str, Any]]], window: int = 50) -> dict[str, np.ndarray]:
    """Rolling success rate and mean return over ``window`` episodes against the run's decisions at
    their end (all envs); episodes of all envs merged in the order they ended."""
    episodes = sorted((e for env in per_env for e in env), key=lambda e: e["decisions"])
    n = len(episodes)
    if n == 0:
        return {"decisions": np.zeros(0), "success_rate": np.zeros(0), "mean_return": np.zeros(0)}
    kernel = np.ones(window)
    counts = np.convolve(np.ones(n), kernel)[:n]
    success = np.array([float(e["is_success"]) for e in episodes])
    returns = np.array([e["r"] for e in episodes])
    return {"decisions": np.array([e["decisions"] for e in episodes], float),
            "success_rate": np.convolve(success, kernel)[:n] / counts,
            "mean_return": np.convolve(returns, kernel)[:n] / counts}


def write_learning_curve(out: Path, window: int = 50) -> dict[str, np.ndarray]:
    """``learning_curve.csv`` and ``learning_curve.png`` of the run in ``out``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curve = learning_curve(read_monitor(out / "monitor"), window)
    rows = [f"{int(d)},{s:.4f},{r:.4f}\n" for d, s, r in zip(curve["decisions"], curve["success_rate"],
                                                              curve["mean_return"])]
    write_text_atomic(out / "learning_curve.csv", "decisions,success_rate,mean_return\n" + "".join(rows))
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax1.plot(curve["decisions"], curve["success_rate"])
    ax1.set_ylabel(f"success rate (last {window} episodes)")
    ax1.set_ylim(-0.02, 1.02)
    ax2.plot(curve["decisions"], curve["mean_return"])
    ax2.set_ylabel(f"episode return (mean of {window})")
    ax2.set_xlabel("decisions (all envs)")
    fig.suptitle(f"oripixel-train: {out.name}")
    fig.tight_layout()
    with atomic_write(out / "learning_curve.png") as fh:
        fig.savefig(fh, format="png", dpi=120)
    plt.close(fig)
    return curve


def resume_model(settings: dict[str, Any], out: Path, venv) -> tuple[Any, float]:
    """The model of the run in ``out`` at its newest usable checkpoint (a fresh one if there is none),
    its envs and random generators set to continue, and the run cut back to what that checkpoint
    kept; the model and the training time [s] it had."""
    loaded = load_checkpoint(out / "checkpoints", settings["algo"], venv)
    done = 0 if loaded is None else loaded[1]
    dropped, last_t = keep_monitor_until(out / "monitor", done)
    keep_progress_until(out, done)
    if dropped:
        _say(f"dropped {dropped} training episode{'s' * (dropped != 1)} that ended after decision {done} from "
             f"{out / 'monitor'} (the model never kept them)")
    if loaded is None:
        print(f"no checkpoint in {out / 'checkpoints'} yet: starting from scratch", flush=True)
        return make_agent(settings["algo"], venv, settings["seed"], settings["hyperparams"]), 0.0
    model, _, path = loaded
    model.set_random_seed(segment_seed(settings["seed"], done))  # the envs' seeds, and the generators' fallback
    state = getattr(model, "training_state", None)
    if state is None:
        _say(f"{path.name} holds no random-generator state (an older oripixel-train wrote it): they are seeded "
             f"from --seed and its {done} decisions")
    else:
        restore_generator_states(model, state["generators"])
    print(f"resuming from {path.name} ({done} decisions)", flush=True)
    return model, last_t if state is None else state["training_seconds"]


def train(settings: dict[str, Any], out: Path, resume: bool, stop: StopRequest) -> Path | None:
    """Run (or continue) training; the path of ``final.zip``, or None if a signal stopped it first (a
    checkpoint saved)."""
    import torch
    from stable_baselines3.common.logger import configure

    torch.set_num_threads(1)  # the env workers use the other cores; more threads only contend for them
    checkpoints = out / "checkpoints"
    venv = make_training_venv(settings)
    monitor = None
    try:
        if resume:
            model, seconds = resume_model(settings, out, venv)
        else:
            for stale in (out / "monitor").glob("*.monitor.csv"):  # of a run whose train.json was removed
                stale.unlink()
            model, seconds = make_agent(settings["algo"], venv, settings["seed"], settings["hyperparams"]), 0.0
        monitor = TrainingMonitor(out / "monitor", seconds)
        model.set_logger(configure(str(out), ["csv"]))
        remaining = settings["timesteps"] - model.num_timesteps
        if remaining > 0:
            start = time.perf_counter()
            recorder = make_recorder(monitor, checkpoints, settings["checkpoint_every"], stop)
            stop.armed = True
            try:
                model.learn(remaining, callback=recorder, reset_num_timesteps=False, progress_bar=settings["progress"])
            except BaseException:
                saved = save_checkpoint(model, checkpoints, monitor.seconds())
                _say(f"interrupted: saved {saved} ({model.num_timesteps} decisions); continue with --resume")
                raise
            finally:
                stop.armed = False
            if stop.signum is not None:
                saved = save_checkpoint(model, checkpoints, monitor.seconds())
                _say(f"stopped by {signal.Signals(stop.signum).name}: saved {saved} ({model.num_timesteps} "
                     f"decisions); continue with --resume")
                return None
            wall = time.perf_counter() - start
            print(f"{remaining} decisions in {wall:.0f} s ({remaining / wall:.1f} decisions/s)", flush=True)
        save_checkpoint(model, checkpoints, monitor.seconds())
        final = out / "final.zip"
        with atomic_write(final) as fh:
            model.save(fh)
        return final
    finally:
        if monitor is not None:
            monitor.close()
        venv.close()


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser()
    args = parser.parse_args(argv)
    out = Path(args.out)
    try:
        check_execution(args)
        if not args.resume:
            settings = new_run_settings(args)
        elif not (out / "train.json").is_file():
            raise FileNotFoundError(f"--resume: no run in {out} (no train.json)")
    except (ValueError, TypeError, FileNotFoundError) as exc:
        parser.error(str(exc))
    out.mkdir(parents=True, exist_ok=True)
    lock = RunLock(out)
    try:
        lock.acquire()
    except RunLockedError as exc:
        _say(f"error: {exc}")
        return 2
    try:
        try:
            if args.resume:
                settings = resumed_settings(out, given_options(parser, argv))
                check_address(args.address, settings.get("vec", "subproc"))
            elif (out / "train.json").exists():
                raise FileExistsError(f"{out} already holds a run: pass --resume to continue it or pick another --out")
        except (ValueError, TypeError, FileExistsError) as exc:
            parser.error(str(exc))
        write_json_atomic(out / "train.json", settings)
        stop = StopRequest()
        with stop.handling():
            try:
                final = train({**settings, "address": args.address}, out, args.resume, stop)
            except KeyboardInterrupt:
                final = None
            curve = write_learning_curve(out)
        if final is None:
            return 130
        last = (f", success rate of the last 50 episodes {curve['success_rate'][-1]:.2f}"
                if len(curve["decisions"]) else "")
        print(f"saved {final}; learning curve in {out / 'learning_curve.png'}{last}", flush=True)
        return 0
    except RunFolderError as exc:
        _say(f"error: {exc}")
        return 1
    finally:
        lock.release()


if __name__ == "__main__":
    sys.exit(main())
