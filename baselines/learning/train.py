"""``oripixel-train``: train the hybrid agent (SAC or PPO over the CPG of ``OriPixelGoal-v0``).

    oripixel-train --out runs/hybrid [--algo sac] [--timesteps 100000] [--n-envs N] [--seed 0]
                   [--prior scripted|none] [--env NAME=VALUE ...] [--hyperparams FILE] [--set NAME=VALUE ...]
                   [--checkpoint-every 5000] [--resume]

The learner's SB3 hyperparameters are data (:mod:`baselines.learning.hyperparams`): the shipped
``sac.yaml`` / ``ppo.yaml``, or the YAML file ``--hyperparams`` names instead, with ``--set NAME=VALUE``
(JSON values, repeatable) laid over them: ``--set learning_rate=1e-4 --set policy_kwargs='{"net_arch": [64, 64]}'``.

Writes into ``--out`` as it goes: ``train.json`` (everything the run was made with, the hyperparameters
included), ``monitor/``
(one SB3 ``*.monitor.csv`` per env: every training episode's return, length and success),
``progress.csv`` (SB3's training figures; a resumed run keeps the earlier ones as
``progress.before_<decisions>.csv``), ``checkpoints/`` (the model every ``--checkpoint-every``
decisions, the SAC replay buffer with the newest one), ``final.zip`` and ``learning_curve.png`` /
``.csv`` at the end. ``--resume`` continues from the newest checkpoint with the stored settings (a
Ctrl-C or SIGTERM saves one first, and the learning curve so far). Envs run in ``SubprocVecEnv``
workers, one per CPU by default. ``--env`` passes any ``OriPixelGoal-v0`` argument (JSON values:
``--env obj='"ii"'``, ``--env friction_range='[0.3, 0.7]'``); they are laid over
:data:`TRAINING_ENV`, the training distribution of the README.
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import re
import signal
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from oripixel_gym import jsonable

from .env_settings import TRAINING_ENV, parse_assignment, parse_env_argument
from .hybrid import ALGORITHMS, PRIORS, HybridConfig, load_agent, make_agent, make_hybrid_env
from .hyperparams import default_hyperparams, default_path, effective_hyperparams

CHECKPOINT_PREFIX = "hybrid"
CHECKPOINT_RE = re.compile(rf"{CHECKPOINT_PREFIX}_(\d+)_steps\.zip$")
# Settings that may differ on --resume (how, not what, is run).
EXECUTION_OPTIONS = ("n_envs", "checkpoint_every", "progress", "timesteps")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="oripixel-train", description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="run folder (created; with --resume: the run to continue)")
    p.add_argument("--algo", choices=ALGORITHMS, default="sac", help="learner (default: sac)")
    p.add_argument("--timesteps", type=int, default=100_000, help="total decisions over all envs (default: 100000)")
    p.add_argument("--n-envs", type=int, default=os.cpu_count() or 1, help="parallel envs (default: all CPUs)")
    p.add_argument("--seed", type=int, default=0, help="seed of the learner; env i is seeded seed + i")
    p.add_argument("--prior", choices=PRIORS, default="scripted",
                   help="scripted: the policy corrects ScriptedController (residual RL); none: it acts alone")
    p.add_argument("--direction-gain", type=float, default=HybridConfig.direction_gain,
                   help="heading correction [pi rad] per unit of policy action (prior scripted)")
    p.add_argument("--rotation-gain", type=float, default=HybridConfig.rotation_gain,
                   help="rotation-command correction per unit of policy action (prior scripted)")
    p.add_argument("--env", type=parse_env_argument, action="append", default=[], metavar="NAME=VALUE",
                   help="an OriPixelGoal-v0 argument over the training distribution (repeatable)")
    p.add_argument("--hyperparams", metavar="FILE",
                   help="YAML file of SB3 hyperparameters replacing the algorithm's shipped one "
                        "(baselines/learning/hyperparams/<algo>.yaml; a key left out takes SB3's default)")
    p.add_argument("--set", type=functools.partial(parse_assignment, option="--set"), action="append", default=[],
                   metavar="NAME=VALUE", dest="sets", help="a hyperparameter over those (JSON value; repeatable)")
    p.add_argument("--checkpoint-every", type=int, default=5_000, help="decisions between checkpoints (default: 5000)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out from its newest checkpoint")
    p.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bar")
    return p


def run_settings(args: argparse.Namespace) -> dict[str, Any]:
    """What a run is made with (``train.json``)."""
    hybrid = HybridConfig(args.prior, args.direction_gain, args.rotation_gain)
    for name, value in (("timesteps", args.timesteps), ("n_envs", args.n_envs), ("checkpoint_every", args.checkpoint_every)):
        if value < 1:
            raise ValueError(f"--{name.replace('_', '-')} must be a positive integer, got {value}")
    return {"algo": args.algo, "seed": args.seed, "hybrid": hybrid.to_dict(), "env": {**TRAINING_ENV, **dict(args.env)},
            "timesteps": args.timesteps, "n_envs": args.n_envs, "checkpoint_every": args.checkpoint_every,
            "progress": args.progress}


def check_settings(settings: dict[str, Any], args: argparse.Namespace) -> None:
    """Build one env and the learner on it: a bad env argument or a hyperparameter SB3 refuses fails
    here, named (``ValueError``), before the run folder is made."""
    from stable_baselines3.common.vec_env import DummyVecEnv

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


def resumed_settings(out: Path, given: dict[str, Any], explicit: set[str], args: argparse.Namespace) -> dict[str, Any]:
    """The stored settings of the run in ``out``, with the execution options given on this command line.
    ``ValueError`` if a setting that shapes what is learned was given with another value."""
    path = out / "train.json"
    if not path.exists():
        raise FileNotFoundError(f"--resume: no run in {out} (no train.json)")
    stored = json.loads(path.read_text())
    stored.setdefault("hyperparams", default_hyperparams(stored["algo"]))  # a run from before they were stored
    if explicit & {"hyperparams", "set"}:
        explicit.add("hyperparams")
        given["hyperparams"] = effective_hyperparams(stored["algo"], args.hyperparams, args.sets,
                                                     base=stored["hyperparams"])
    for name in ("algo", "seed", "hybrid", "env", "hyperparams"):
        if name in explicit and jsonable(given[name]) != stored[name]:
            raise ValueError(f"--resume: {name} was {stored[name]!r} in {out}, given {jsonable(given[name])!r}; "
                             f"start a new run to change it")
    return {**stored, **{k: given[k] for k in EXECUTION_OPTIONS if k in explicit}}


def explicit_options(argv: list[str]) -> set[str]:
    """Settings named on the command line (``--n-envs 2`` -> ``n_envs``; ``--prior``, gains -> ``hybrid``)."""
    named = {a.split("=")[0].lstrip("-").replace("-", "_") for a in argv if a.startswith("--")}
    if named & {"prior", "direction_gain", "rotation_gain"}:
        named.add("hybrid")
    if "no_progress" in named:
        named.add("progress")
    return named


def newest_checkpoint(folder: Path) -> tuple[Path, int] | None:
    """The checkpoint with the most decisions in ``folder`` and that number, or None."""
    found = [(int(m.group(1)), p) for p in folder.glob(f"{CHECKPOINT_PREFIX}_*_steps.zip")
             if (m := CHECKPOINT_RE.search(p.name))]
    if not found:
        return None
    steps, path = max(found)
    return path, steps


def replay_buffer_path(checkpoint: Path) -> Path:
    return checkpoint.with_name(checkpoint.name.replace("_steps.zip", "_replay_buffer.pkl"))


def save_checkpoint(model, folder: Path) -> Path:
    """The model (and a SAC replay buffer) at its current decision count, written atomically; older
    replay buffers are removed (only the newest is needed to resume)."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{CHECKPOINT_PREFIX}_{model.num_timesteps}_steps.zip"
    tmp = path.with_suffix(".tmp.zip")
    model.save(tmp)
    os.replace(tmp, path)
    if getattr(model, "replay_buffer", None) is not None:
        buffer = replay_buffer_path(path)
        tmp_buffer = buffer.with_suffix(".tmp.pkl")
        model.save_replay_buffer(tmp_buffer)
        os.replace(tmp_buffer, buffer)
        for old in folder.glob("*_replay_buffer.pkl"):
            if old != buffer:
                old.unlink()
    return path


def make_checkpoint_callback(folder: Path, every: int):
    from stable_baselines3.common.callbacks import BaseCallback

    class Checkpoint(BaseCallback):
        """Saves a checkpoint every ``every`` decisions (counted over all envs)."""

        def _init_callback(self) -> None:
            self.next_save = (self.model.num_timesteps // every + 1) * every

        def _on_step(self) -> bool:
            if self.model.num_timesteps >= self.next_save:
                save_checkpoint(self.model, folder)
                self.next_save += every
            return True

    return Checkpoint()


def make_training_venv(settings: dict[str, Any], out: Path, seed_offset: int = 0, append: bool = False):
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    n_envs = settings["n_envs"]
    env_fn = functools.partial(make_hybrid_env, settings["env"], settings["hybrid"])
    (out / "monitor").mkdir(parents=True, exist_ok=True)
    return make_vec_env(env_fn, n_envs=n_envs, seed=settings["seed"] + seed_offset,
                        vec_env_cls=SubprocVecEnv if n_envs > 1 else DummyVecEnv, monitor_dir=str(out / "monitor"),
                        monitor_kwargs={"info_keywords": ("is_success",), "override_existing": not append})


MONITOR_FIELDS = ("r", "l", "t", "is_success")


def read_monitor(folder: Path) -> list[list[dict[str, Any]]]:
    """Every training episode of the run's monitor files, one list per env in the order they ended:
    return ``r``, decisions ``l``, ``is_success`` (a resumed run appends to the same files)."""
    import csv

    per_env = []
    for path in sorted(folder.glob("*.monitor.csv")):
        with open(path) as f:
            rows = [line for line in f if not line.startswith("#") and not line.startswith("r,")]
        per_env.append([{"r": float(row["r"]), "l": int(row["l"]), "is_success": row["is_success"] == "True"}
                        for row in csv.DictReader(rows, fieldnames=MONITOR_FIELDS)])
    return per_env


def learning_curve(per_env: list[list[dict[str, Any]]], window: int = 50) -> dict[str, np.ndarray]:
    """Rolling success rate and mean return over ``window`` episodes against decisions (all envs).

    The envs of a vector env step in lockstep, so an episode ending after ``n`` decisions of its own
    env ends after about ``n_envs * n`` decisions of the run; episodes are merged in that order."""
    episodes = [(len(per_env) * int(np.cumsum([e["l"] for e in env])[i]), e) for env in per_env
                for i, e in enumerate(env)]
    episodes.sort(key=lambda pair: pair[0])
    n = len(episodes)
    if n == 0:
        return {"decisions": np.zeros(0), "success_rate": np.zeros(0), "mean_return": np.zeros(0)}
    kernel = np.ones(window)
    counts = np.convolve(np.ones(n), kernel)[:n]
    success = np.array([float(e["is_success"]) for _, e in episodes])
    returns = np.array([e["r"] for _, e in episodes])
    return {"decisions": np.array([d for d, _ in episodes], float),
            "success_rate": np.convolve(success, kernel)[:n] / counts,
            "mean_return": np.convolve(returns, kernel)[:n] / counts}


def write_learning_curve(out: Path, window: int = 50) -> dict[str, np.ndarray]:
    """``learning_curve.csv`` and ``learning_curve.png`` of the run in ``out``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curve = learning_curve(read_monitor(out / "monitor"), window)
    with open(out / "learning_curve.csv", "w") as f:
        f.write("decisions,success_rate,mean_return\n")
        for row in zip(curve["decisions"], curve["success_rate"], curve["mean_return"]):
            f.write(f"{int(row[0])},{row[1]:.4f},{row[2]:.4f}\n")
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax1.plot(curve["decisions"], curve["success_rate"])
    ax1.set_ylabel(f"success rate (last {window} episodes)")
    ax1.set_ylim(-0.02, 1.02)
    ax2.plot(curve["decisions"], curve["mean_return"])
    ax2.set_ylabel(f"episode return (mean of {window})")
    ax2.set_xlabel("decisions (all envs)")
    fig.suptitle(f"oripixel-train: {out.name}")
    fig.tight_layout()
    fig.savefig(out / "learning_curve.png", dpi=120)
    plt.close(fig)
    return curve


def train(settings: dict[str, Any], out: Path, resume: bool) -> Path:
    """Run (or continue) training; returns the path of ``final.zip``."""
    import torch
    from stable_baselines3.common.logger import configure

    torch.set_num_threads(1)  # the env workers use the other cores; more threads only contend for them
    checkpoints = out / "checkpoints"
    found = newest_checkpoint(checkpoints) if resume else None
    venv = make_training_venv(settings, out, seed_offset=found[1] if found else 0, append=found is not None)
    try:
        if found:
            path, steps = found
            model = load_agent(str(path), settings["algo"], venv)
            buffer = replay_buffer_path(path)
            if hasattr(model, "replay_buffer") and buffer.exists():
                model.load_replay_buffer(str(buffer))
            print(f"resuming from {path.name} ({steps} decisions)", flush=True)
        else:
            if resume:
                print(f"no checkpoint in {checkpoints} yet: starting from scratch", flush=True)
            model = make_agent(settings["algo"], venv, settings["seed"], settings["hyperparams"])
        progress = out / "progress.csv"
        if found and progress.exists():  # SB3's CSV logger starts the file anew
            progress.rename(out / f"progress.before_{found[1]}.csv")
        model.set_logger(configure(str(out), ["csv"]))
        remaining = settings["timesteps"] - model.num_timesteps
        if remaining > 0:
            start = time.perf_counter()
            try:
                model.learn(remaining, callback=make_checkpoint_callback(checkpoints, settings["checkpoint_every"]),
                            reset_num_timesteps=False, progress_bar=settings["progress"])
            except BaseException:
                saved = save_checkpoint(model, checkpoints)
                print(f"\ninterrupted: saved {saved} ({model.num_timesteps} decisions); continue with --resume",
                      flush=True)
                raise
            wall = time.perf_counter() - start
            print(f"{remaining} decisions in {wall:.0f} s ({remaining / wall:.1f} decisions/s)", flush=True)
        save_checkpoint(model, checkpoints)
        final = out / "final.zip"
        model.save(final)
        return final
    finally:
        venv.close()


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser()
    args = parser.parse_args(argv)
    out = Path(args.out)
    try:
        given = run_settings(args)
        if args.resume:
            settings = resumed_settings(out, given, explicit_options(argv), args)
        else:
            if (out / "train.json").exists():
                raise FileExistsError(f"{out} already holds a run: pass --resume to continue it or pick another --out")
            settings = {**given, "hyperparams": effective_hyperparams(args.algo, args.hyperparams, args.sets)}
            check_settings(settings, args)
    except (ValueError, TypeError, FileExistsError, FileNotFoundError) as exc:
        parser.error(str(exc))
    out.mkdir(parents=True, exist_ok=True)
    (out / "train.json").write_text(json.dumps(settings, indent=2) + "\n")
    signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        final = train(settings, out, args.resume)
    except KeyboardInterrupt:
        write_learning_curve(out)
        return 130
    curve = write_learning_curve(out)
    last = f", success rate of the last 50 episodes {curve['success_rate'][-1]:.2f}" if len(curve["decisions"]) else ""
    print(f"saved {final}; learning curve in {out / 'learning_curve.png'}{last}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
