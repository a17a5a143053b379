"""The servo model fitted to the prototype's published figures, where no recorded episodes exist.

    python -m oripixel_gym.experiments.prototype_fit [--out runs/prototype-fit] [--fit NAME ...]
        [--iterations 10] [--popsize 8] [--seed 0] [--workers N] [--backend ray --address auto] [--no-progress]

``oripixel-calibrate`` fits the simulation to recorded episodes; of the paper's prototype there are
only its figures for object i (Sec. IV; ``oripixel-report``'s prototype rows): the speed along Y and
X in fast and smooth mode, the z std and the rotation (yaw) std of each mode. This fits settings to
those eight figures instead: CMA-ES in the unit box of
:data:`~oripixel_gym.calibration.fit.FIT_PARAMETERS` over the settings ``--fit`` names (default
:data:`DEFAULT_FIT`), from the ``actuation="xl320"`` preset, minimising the mean squared log ratio of
simulation to prototype (:func:`figure_loss`), every figure measured as ``oripixel-report`` measures
it (each direction's published set, smooth mode's Y+ set turned by pi where it must; object i, 5 s
from the task's default start) but in fast physics. A set that leaves the IK workspace or goes
unhealthy costs :data:`PENALTY`.

The per-servo spreads are what can give the perfectly symmetric simulated surface a yaw std at all:
each servo's gain or latency differs (drawn from ``servo_spread_seed``, kept at its default).

``OUT/trials.jsonl`` holds one line per trial, appended as it ends: a resumed (or repeated) fit replays
the same search from it and simulates only what is missing. ``OUT/run.json`` holds what defines the
fit (a resume must not change it); ``OUT/prototype_fit.json``, written at the end, the figures at the
start and at the best candidate and, under ``settings``, the fitted simulation in the form
:func:`oripixel_gym.calibration.fitted_settings` reads, so that any env takes it:
``gym.make("OriPixel-v0", **fitted_settings("OUT/prototype_fit.json"))``. The package ships one such
file (:data:`~oripixel_gym.experiments.report.SHIPPED_FIT`); ``oripixel-report`` puts its rows beside the
default simulation's.

The trials of a generation run on ``--workers`` local processes, or with ``--backend ray --address ...`` as Ray
tasks on a cluster (:mod:`oripixel_gym.run_folder.cluster`); this process writes every file.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from contextlib import nullcontext
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..calibration.fit import FIT_PARAMETERS
from ..core.config import TRIAL_PARTS, EnvConfig
from ..run_folder.cluster import DEFAULT_BACKEND, RayPool, add_backend_options, check_backend_options, job_pool
from ..run_folder.files import read_json, write_json_atomic
from ..run_folder.journal import Journal
from ..run_folder.lock import run_locked
from ..run_folder.workers import WorkerPool, results_of
from . import sweeps
from .report import (
    PROTOTYPE_ROTATION_STD_RAD,
    PROTOTYPE_SPEED_MM_S,
    PROTOTYPE_Z_STD_MM,
    run_trial,
    trial_key,
    trial_spec,
)

DEFAULT_FIT = ("servo_kp", "servo_force_limit", "servo_kp_spread", "servo_delay_spread")
BASE_SETTINGS: dict[str, Any] = {"actuation": "xl320"}
PENALTY = 25.0  # loss of a candidate one of whose trials is infeasible or unhealthy (a log ratio of 5 on each figure)
# The prototype's figures the fit matches: name -> (mode, what, value in the figure's unit).
FIGURES: dict[str, tuple[str, str, float]] = {
    **{f"{mode} speed {axis.upper()} [mm/s]": (mode, f"speed {axis}", PROTOTYPE_SPEED_MM_S[mode, axis])
       for mode in sweeps.MODES for axis in "yx"},
    **{f"{mode} z std [mm]": (mode, "z std", PROTOTYPE_Z_STD_MM[mode]) for mode in sweeps.MODES},
    **{f"{mode} yaw std [rad]": (mode, "yaw std", PROTOTYPE_ROTATION_STD_RAD[mode]) for mode in sweeps.MODES},
}


def candidate_specs(settings: dict[str, Any]) -> dict[tuple[str, str], dict]:
    """The eight trials (mode, direction) measuring the figures of the simulation ``settings``."""
    return {(mode, d): trial_spec(d, mode, sweeps.sweep_params(d, mode), physics="fast", settings=settings)
            for mode in sweeps.MODES for d in sweeps.DIRECTIONS}


def figures_of(trials: dict[tuple[str, str], dict]) -> dict[str, float] | None:
    """The :data:`FIGURES` of the eight trials, as ``oripixel-report`` computes them (speed: mean signed
    speed along the task direction of a direction pair; z and yaw std: mean of the mode's four
    trials); None when any trial is infeasible or unhealthy."""
    if not all(t["healthy"] and t["feasible"] for t in trials.values()):
        return None
    out = {}
    for name, (mode, what, _) in FIGURES.items():
        if what.startswith("speed"):
            axis = what[-1]
            out[name] = float(np.mean([trials[mode, axis + s]["v"] for s in "+-"])) * 1e3
        else:
            key, scale = ("z_std", 1e3) if what == "z std" else ("yaw_std", 1.0)
            out[name] = float(np.mean([trials[mode, d][key] for d in sweeps.DIRECTIONS])) * scale
    return out


def figure_loss(figures: dict[str, float] | None) -> float:
    """Mean over :data:`FIGURES` of ``log(simulation / prototype) ** 2`` (a figure at or below 0 counts as
    a hundredth of the prototype's); :data:`PENALTY` for None."""
    if figures is None:
        return PENALTY
    return float(np.mean([math.log(max(figures[n], 0.01 * ref) / ref) ** 2 for n, (_, _, ref) in FIGURES.items()]))


def settings_at(fit: tuple[str, ...], u: np.ndarray) -> dict[str, Any]:
    """The simulation's settings at box point ``u`` (rounded to 6 significant digits: they are cache keys)."""
    values = {name: float(f"{FIT_PARAMETERS[name].value(x):.6g}") for name, x in zip(fit, u)}
    return {**BASE_SETTINGS, **values}


def start_point(fit: tuple[str, ...]) -> np.ndarray:
    """The box point of the base simulation's values (the xl320 preset's and the surface's defaults)."""
    surface = EnvConfig.from_kwargs(TRIAL_PARTS, **BASE_SETTINGS).surface
    return np.array([FIT_PARAMETERS[n].coordinate(getattr(surface, n)) for n in fit])


class TrialCache:
    """The trials of the fit by :func:`~oripixel_gym.experiments.report.trial_key`: read from the journal
    ``trials.jsonl``, or run (on ``pool``, or here when it is None) and appended as each ends."""

    def __init__(self, journal: Journal, pool: WorkerPool | RayPool | None):
        self.journal, self.pool = journal, pool
        self.done = {r["key"]: r["figures"] for r in journal.records}

    def run(self, specs: list[dict]) -> list[dict]:
        todo = list({trial_key(s): s for s in specs if trial_key(s) not in self.done}.values())
        if self.pool is None:
            results = map(run_trial, todo)
        else:
            results = results_of([self.pool.submit(run_trial, s) for s in todo], in_order=True)
        for spec, figures in zip(todo, results):
            self.done[trial_key(spec)] = self.journal.append({"key": trial_key(spec), "figures": figures})["figures"]
        return [self.done[trial_key(s)] for s in specs]


def evaluate(cache: TrialCache, fit: tuple[str, ...], points: list[np.ndarray]) -> list[dict[str, Any]]:
    """Settings, figures and loss of each box point (their trials run as one batch)."""
    settings = [settings_at(fit, u) for u in points]
    specs = [candidate_specs(s) for s in settings]
    figures = cache.run([spec for per in specs for spec in per.values()])
    records = []
    for i, (s, per) in enumerate(zip(settings, specs)):
        found = figures_of(dict(zip(per, figures[8 * i:8 * (i + 1)])))
        records.append({"settings": s, "figures": found, "loss": figure_loss(found)})
    return records


def prototype_fit(out: Path, fit: tuple[str, ...] = DEFAULT_FIT, iterations: int = 10, popsize: int = 8,
                  seed: int = 0, workers: int = 1, progress: Callable[[int, int], Any] | None = None,
                  backend: str = DEFAULT_BACKEND, address: str | None = None) -> dict:
    """Run (or resume) the fit in ``out`` (the caller holds its lock; trials on ``backend``'s job pool:
    ``workers`` local processes, here when 1, or Ray tasks on the cluster at ``address``); returns what
    ``prototype_fit.json`` holds."""
    import cma

    run = {"fit": list(fit), "iterations": iterations, "popsize": popsize, "seed": seed, "base": BASE_SETTINGS}
    run_file = out / "run.json"
    if run_file.exists() and read_json(run_file) != run:
        raise ValueError(f"{out} holds another fit (run.json differs); resume it with its own options or choose "
                         f"another folder")
    write_json_atomic(run_file, run)
    total = 1 + iterations * popsize
    with Journal(out / "trials.jsonl", key=lambda r: str(r["key"]), what="trial") as journal, \
            (job_pool(backend, workers, address, "forkserver") if workers > 1 or backend != "local"
             else nullcontext()) as pool:
        cache = TrialCache(journal, pool)
        start = evaluate(cache, fit, [start_point(fit)])[0]
        history = [start]
        es = cma.CMAEvolutionStrategy(np.clip(start_point(fit), 0.05, 0.95), 0.25, {
            "bounds": [[0.0] * len(fit), [1.0] * len(fit)], "popsize": popsize, "seed": seed + 1, "verbose": -9})
        for _ in range(iterations):
            if progress is not None:
                progress(len(history), total)
            candidates = es.ask()
            records = evaluate(cache, fit, [np.asarray(u) for u in candidates])
            es.tell(candidates, [r["loss"] for r in records])
            history += records
        if progress is not None:
            progress(len(history), total)
    best = min(history, key=lambda r: r["loss"])
    result = {"fit": list(fit), "base": BASE_SETTINGS, "prototype": {n: ref for n, (_, _, ref) in FIGURES.items()},
              "start": start, "best": best, "settings": best["settings"], "evaluations": len(history),
              "trials": len(cache.done), "physics": "fast", "command": "python -m oripixel_gym.experiments.prototype_fit "
              + " ".join(sys.argv[1:])}
    write_json_atomic(out / "prototype_fit.json", result)
    return result


def table(result: dict) -> str:
    lines = ["| figure | prototype | xl320 preset | fitted |", "|---|---|---|---|"]
    for name, ref in result["prototype"].items():
        cells = [("-" if r["figures"] is None else f"{r['figures'][name]:.4g}") for r in (result["start"], result["best"])]
        lines.append(f"| {name} | {ref:.4g} | {cells[0]} | {cells[1]} |")
    lines.append(f"| loss | 0 | {result['start']['loss']:.4f} | {result['best']['loss']:.4f} |")
    lines.append("")
    lines.append("fitted: " + ", ".join(f"{k} = {v}" for k, v in result["settings"].items()))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m oripixel_gym.experiments.prototype_fit",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=Path("runs/prototype-fit"), help="run folder (reused: resumed)")
    parser.add_argument("--fit", nargs="+", default=list(DEFAULT_FIT), choices=sorted(FIT_PARAMETERS),
                        help=f"settings fitted (default {' '.join(DEFAULT_FIT)})")
    parser.add_argument("--iterations", type=int, default=10, help="CMA-ES generations (default 10)")
    parser.add_argument("--popsize", type=int, default=8, help="candidates per generation (default 8)")
    parser.add_argument("--seed", type=int, default=0, help="CMA-ES seed (default 0)")
    parser.add_argument("--workers", type=int, default=None, help="worker processes (default: all cores)")
    add_backend_options(parser)
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    for name, value, low in (("--iterations", args.iterations, 1), ("--popsize", args.popsize, 2),
                             ("--seed", args.seed, 0)):
        if value < low:
            parser.error(f"{name} must be at least {low}, got {value}")
    if len(set(args.fit)) < 2:
        parser.error(f"--fit must name at least 2 different settings (CMA-ES searches 2 or more dimensions), got "
                     f"{' '.join(args.fit)}")
    if args.workers is not None and args.workers < 1:
        parser.error(f"--workers must be at least 1, got {args.workers}")
    check_backend_options(parser, args)
    from tqdm import tqdm

    args.out.mkdir(parents=True, exist_ok=True)
    bar = tqdm(total=1 + args.iterations * args.popsize, desc="prototype fit", unit="candidate",
               disable=args.no_progress)

    def progress(done: int, total: int) -> None:
        bar.update(done - bar.n)

    code, result = run_locked("prototype_fit", args.out, lambda: prototype_fit(
        args.out, tuple(dict.fromkeys(args.fit)), args.iterations, args.popsize, args.seed, args.workers or os.cpu_count() or 1,
        progress, args.backend, args.address), "trial", args.out / "trials.jsonl")
    bar.close()
    if result is not None:
        print(table(result))
    return code


if __name__ == "__main__":
    sys.exit(main())
