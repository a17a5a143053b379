"""The fit: the simulation's physical settings that best replay the recorded episodes.

A candidate is a point ``u`` of the unit box, one coordinate per fitted setting
(:data:`FIT_PARAMETERS`: its bounds and whether it is searched on a log scale). Its loss is the mean
over the episodes of :meth:`~.replay.EpisodeErrors.loss` of the replay on the surface built with the
base settings and the candidate's values. CMA-ES (the ``cma`` package) searches the box from the base
settings' values (``iterations`` generations of ``popsize`` candidates); Levenberg-Marquardt on the
residuals refines its best (at most ``refine`` steps, each from a Jacobian by central differences).

Uncertainty: a one-step Gauss-Newton bootstrap over the episodes. At the best candidate the residual
vector of every episode (:func:`~.replay.residuals`) and its Jacobian (central differences, step
``step`` of the box) give, for each of 1000 resamples of the episodes with replacement, the
Gauss-Newton step ``-(sum J'J)^+ sum J'r`` from the optimum: the refit of that resample, linearised.
The std of those refits, carried to the settings' units, is each value's uncertainty: it is what the
episode-to-episode differences leave undetermined (a setting the episodes do not constrain gets a
large one). The Gauss-Newton step of all episodes is reported too (small against the uncertainty
when the search converged).

The run folder holds ``run.json`` (what defines the run), ``evaluations.jsonl`` (one line per
evaluated candidate: a killed run resumes by replaying the search with the journaled losses),
``residuals_NNN.npz`` (the residual vectors of the evaluations the refinement uses) and, at the end,
``calibration.json`` (:func:`fitted_settings` reads its settings for any env).
"""

from __future__ import annotations

import math
import multiprocessing
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from ..core.config import TRIAL_PARTS, EnvConfig
from ..core.objects import resolve_object
from ..run_folder.files import atomic_write, read_json, write_json_atomic
from ..run_folder.journal import Journal
from ..run_folder.lock import RunLock
from ..sim.simulation import SurfaceSimulator
from .episodes import RecordedEpisode, load_episodes
from .replay import EpisodeErrors, replay_episode, residuals

PENALTY = 1e6  # loss of a candidate whose simulation diverged
N_BOOTSTRAP = 1000


@dataclass(frozen=True)
class FitParameter:
    """A setting the fit can search: its bounds, unit and scale."""

    name: str  # a surface setting, or "object_mass" (the object's mass)
    low: float
    high: float
    unit: str
    log: bool = False  # searched on a log scale

    def value(self, u: float) -> float:
        """The setting's value at box coordinate ``u`` in [0, 1]."""
        u = min(max(float(u), 0.0), 1.0)
        if self.log:
            return float(self.low * (self.high / self.low) ** u)
        return float(self.low + u * (self.high - self.low))

    def coordinate(self, value: float) -> float:
        """The box coordinate of ``value`` (clipped into the bounds)."""
        value = min(max(float(value), self.low), self.high)
        if self.log:
            return math.log(value / self.low) / math.log(self.high / self.low)
        return (value - self.low) / (self.high - self.low)

    def slope(self, u: float) -> float:
        """d value / d u at ``u`` (carries a spread in the box to the setting's unit)."""
        return self.value(u) * math.log(self.high / self.low) if self.log else self.high - self.low


FIT_PARAMETERS = {p.name: p for p in (
    FitParameter("servo_kp", 0.3, 30.0, "N m/rad", log=True),
    FitParameter("servo_force_limit", 0.05, 1.5, "N m", log=True),
    FitParameter("servo_delay", 0.0, 0.08, "s"),
    FitParameter("servo_delay_spread", 0.0, 0.05, "s"),
    FitParameter("servo_kp_spread", 0.0, 0.5, ""),
    FitParameter("servo_damping", 0.003, 0.3, "N m s/rad", log=True),
    FitParameter("joint_damping", 0.01, 0.5, "N m s/rad", log=True),
    FitParameter("joint_stiffness", 0.0, 1.0, "N m/rad"),
    FitParameter("friction", 0.05, 1.5, ""),
    FitParameter("object_mass", 0.02, 3.0, "kg", log=True),
)}
DEFAULT_FIT = ("servo_kp", "servo_force_limit", "servo_delay", "friction")


@dataclass(frozen=True)
class CalibrationConfig:
    """What defines a calibration run (``run.json``; a resume must not change it).

    ``logs``: the episode logs (files or folders); ``fit``: the settings fitted (names of
    :data:`FIT_PARAMETERS`); ``settings``: the recorded surface and object and the simulation's other
    settings (``OriPixel-v0`` surface settings and ``obj``; the fitted ones give the search's start);
    ``settle`` [s] before each replay; CMA-ES ``iterations`` x ``popsize`` and its ``seed``; ``step``:
    the Jacobian's finite-difference step in the unit box; ``refine``: Levenberg-Marquardt steps at most.
    """

    logs: tuple[str, ...]
    fit: tuple[str, ...] = DEFAULT_FIT
    settings: dict[str, Any] = field(default_factory=lambda: {"physics": "fast"})
    settle: float = 1.0
    iterations: int = 12
    popsize: int = 8
    seed: int = 0
    step: float = 0.02
    refine: int = 5

    def __post_init__(self):
        object.__setattr__(self, "logs", tuple(str(p) for p in self.logs))
        object.__setattr__(self, "fit", tuple(self.fit))
        unknown = [name for name in self.fit if name not in FIT_PARAMETERS]
        if unknown or not self.fit or len(set(self.fit)) != len(self.fit):
            raise ValueError(f"fit must name distinct settings of {list(FIT_PARAMETERS)}, got {list(self.fit)}")
        if not isinstance(self.settings.get("obj", ""), str):  # an object itself: its dict, for run.json
            obj = resolve_object(self.settings["obj"]).to_dict()
            object.__setattr__(self, "settings", {**self.settings, "obj": obj})
        if EnvConfig.from_kwargs(TRIAL_PARTS, **self.settings).surface.physics == "reduced":  # or a bad setting
            raise ValueError("physics='reduced' has no servos to replay the recorded commands on and no servo "
                             "settings to fit: calibrate with physics 'paper' or 'fast'")
        for name, value, low, high in (("settle", self.settle, 0.0, 60.0), ("iterations", self.iterations, 1, 10**4),
                                       ("popsize", self.popsize, 2, 1000), ("seed", self.seed, 0, 2**31 - 2),
                                       ("step", self.step, 1e-4, 0.25), ("refine", self.refine, 0, 100)):
            if isinstance(value, bool) or not (isinstance(value, (int, float)) and low <= value <= high):
                raise ValueError(f"{name} = {value!r} is outside its valid range [{low}, {high}]")
            if name in ("iterations", "popsize", "seed", "refine") and int(value) != value:
                raise ValueError(f"{name} must be an integer, got {value!r}")

    @property
    def parameters(self) -> list[FitParameter]:
        return [FIT_PARAMETERS[name] for name in self.fit]

    def as_json(self) -> dict[str, Any]:
        return {**asdict(self), "logs": list(self.logs), "fit": list(self.fit)}


@dataclass
class Evaluation:
    """One candidate's loss, its errors per episode and (if asked) its residual vectors."""

    loss: float
    errors: list[EpisodeErrors]
    residuals: list[np.ndarray] | None = None


class Evaluator:
    """Replays the episodes on the surface of a candidate (one simulator built per candidate)."""

    def __init__(self, episodes: Sequence[RecordedEpisode], config: CalibrationConfig):
        self.episodes, self.config = list(episodes), config

    def settings_at(self, u: Sequence[float]) -> dict[str, Any]:
        """The base settings with the fitted values of box point ``u``."""
        settings = dict(self.config.settings)
        for p, ui in zip(self.config.parameters, u):
            if p.name == "object_mass":
                settings["obj"] = replace(resolve_object(settings.get("obj", "i")), mass=p.value(ui))
            else:
                settings[p.name] = p.value(ui)
        return settings

    def evaluate(self, u: Sequence[float], with_residuals: bool = False) -> Evaluation:
        return replay_all(self.episodes, self.settings_at(u), self.config.settle, with_residuals)


def replay_all(episodes: Sequence[RecordedEpisode], settings: dict[str, Any], settle: float,
               with_residuals: bool = False) -> Evaluation:
    """The episodes replayed on the surface of ``settings`` (``OriPixel-v0`` surface settings and ``obj``)."""
    config = EnvConfig.from_kwargs(TRIAL_PARTS, **settings)
    sim = SurfaceSimulator(config.surface, config.trial.obj)
    errors, vectors = [], []
    for episode in episodes:
        replay = replay_episode(sim, episode, settle)
        errors.append(EpisodeErrors.of(episode, replay))
        if with_residuals:
            vectors.append(residuals(episode, replay))
    loss = float(np.mean([e.loss() for e in errors]))
    return Evaluation(loss if math.isfinite(loss) else PENALTY, errors, vectors if with_residuals else None)


_WORKER: Evaluator | None = None


def _start_worker(config: CalibrationConfig) -> None:
    global _WORKER
    _WORKER = Evaluator(load_episodes(list(config.logs)), config)


def _evaluate_in_worker(task: tuple[list[float], bool]) -> Evaluation:
    return _WORKER.evaluate(*task)


class Pool:
    """Candidates evaluated in ``workers`` processes (1: in this one)."""

    def __init__(self, evaluator: Evaluator, workers: int):
        self.evaluator, self._pool = evaluator, None
        if workers > 1:
            self._pool = ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("forkserver"),
                                             initializer=_start_worker, initargs=(evaluator.config,))

    def map(self, tasks: list[tuple[list[float], bool]]) -> list[Evaluation]:
        if self._pool is None:
            return [self.evaluator.evaluate(*task) for task in tasks]
        return list(self._pool.map(_evaluate_in_worker, tasks))

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown()


def _errors_summary(errors: Sequence[EpisodeErrors]) -> dict[str, float]:
    """Mean over the episodes of each error, in mm and rad."""
    return {"path_rms_mm": float(np.mean([e.path_rms for e in errors]) * 1e3),
            "final_mm": float(np.mean([e.final for e in errors]) * 1e3),
            "yaw_rms_rad": float(np.mean([e.yaw_rms for e in errors])),
            "final_yaw_rad": float(np.mean([e.final_yaw for e in errors])),
            "readback_rms_rad": float(np.mean([e.readback_rms for e in errors]))}


def _record(index: int, kind: str, u: Sequence[float], evaluation: Evaluation, config: CalibrationConfig) -> dict:
    return {"index": index, "kind": kind, "u": [float(v) for v in u],
            "values": {p.name: p.value(v) for p, v in zip(config.parameters, u)}, "loss": evaluation.loss,
            "errors": [e.as_dict() for e in evaluation.errors]}


def _check_record(record: dict) -> dict:
    for key in ("index", "kind", "u", "loss", "errors"):
        if key not in record:
            raise ValueError(f"lacks {key!r}")
    return record


def _start_point(config: CalibrationConfig) -> list[float]:
    """The box point of the base settings' values of the fitted settings."""
    env = EnvConfig.from_kwargs(TRIAL_PARTS, **config.settings)
    values = {p.name: (env.trial.obj.mass if p.name == "object_mass" else getattr(env.surface, p.name))
              for p in config.parameters}
    return [p.coordinate(values[p.name]) for p in config.parameters]


def _open_run(out: Path, config: CalibrationConfig) -> None:
    """Write ``run.json``, or check that the run already in ``out`` is this one."""
    run_file = out / "run.json"
    if run_file.exists():
        stored = read_json(run_file)
        if stored != config.as_json():
            differ = sorted(k for k in set(stored) | set(config.as_json()) if stored.get(k) != config.as_json().get(k))
            raise ValueError(f"{out} holds another calibration (run.json differs in {differ}); resume it with its "
                             f"own settings or choose another folder")
    else:
        write_json_atomic(run_file, config.as_json())


class _Run:
    """The evaluations of one calibration in order: each gets the next index; one the journal holds is
    read back (its residuals from ``residuals_NNN.npz``) instead of simulated, so a resumed run replays
    the same search."""

    def __init__(self, out: Path, config: CalibrationConfig, journal: Journal, pool: Pool,
                 progress: Callable[[int, int], Any] | None):
        self.out, self.config, self.journal, self.pool, self.progress = out, config, journal, pool, progress
        self.done = {r["index"]: r for r in journal.records}
        self.next = 0
        n = len(config.parameters)
        self.total = 1 + config.iterations * config.popsize + config.refine * (2 * n + 1) + 2 * n

    def evaluate(self, kind: str, points: list[list[float]], with_residuals: bool = False) -> list[dict]:
        """Records of ``points`` (evaluated in parallel where not journaled), with ``residuals`` if asked."""
        first, self.next = self.next, self.next + len(points)
        for i, u in enumerate(points):
            stored = self.done.get(first + i)
            if stored is not None and not (stored["kind"] == kind and np.allclose(stored["u"], u, rtol=0, atol=1e-12)):
                raise ValueError(f"{self.out}/evaluations.jsonl: evaluation {first + i} is not this run's candidate "
                                 f"(another cma version or a damaged journal)")
        todo = [(first + i, u) for i, u in enumerate(points) if first + i not in self.done]
        for (index, u), evaluation in zip(todo, self.pool.map([(u, with_residuals) for _, u in todo])):
            if with_residuals:
                with atomic_write(self.out / f"residuals_{index:03d}.npz") as fh:
                    np.savez(fh, *evaluation.residuals)
            self.done[index] = self.journal.append(_record(index, kind, u, evaluation, self.config))
            self.report()
        records = [dict(self.done[first + i]) for i in range(len(points))]
        if with_residuals:
            for record in records:
                with np.load(self.out / f"residuals_{record['index']:03d}.npz") as saved:
                    record["residuals"] = [saved[f"arr_{e}"] for e in range(len(saved.files))]
        return records

    def report(self) -> None:
        if self.progress is not None:
            self.total = max(self.total, len(self.done))
            self.progress(len(self.done), self.total)


def _jacobians(run: _Run, center: dict, step: float) -> list[np.ndarray]:
    """Per episode, the Jacobian (n_residuals, n) of the residuals at ``center`` by central differences
    in the box (one-sided at a bound)."""
    u, n = list(center["u"]), len(center["u"])
    points = []
    for i in range(n):
        for sign in (1.0, -1.0):
            p = list(u)
            p[i] = min(max(p[i] + sign * step, 0.0), 1.0)
            points.append(p)
    records = run.evaluate("jacobian", points, with_residuals=True)
    jacobians = []
    for e in range(len(center["residuals"])):
        columns = [(records[2 * i]["residuals"][e] - records[2 * i + 1]["residuals"][e])
                   / max(points[2 * i][i] - points[2 * i + 1][i], 1e-12) for i in range(n)]
        jacobians.append(np.column_stack(columns))
    return jacobians


def _refine(run: _Run, center: dict) -> tuple[dict, list[np.ndarray]]:
    """Levenberg-Marquardt from ``center`` (a record with residuals): up to ``refine`` steps, each from a
    fresh Jacobian, damping raised until a step lowers the loss (at most 3 tries). Returns the final
    point and its Jacobians."""
    config, damping = run.config, 1e-3
    jacobians = _jacobians(run, center, config.step)
    for _ in range(config.refine):
        jtj = sum(j.T @ j for j in jacobians)
        jtr = sum(j.T @ r for j, r in zip(jacobians, center["residuals"]))
        improved = False
        for _ in range(3):
            delta = -np.linalg.solve(jtj + damping * np.diag(np.diag(jtj) + 1e-12), jtr)
            trial = run.evaluate("refine", [list(np.clip(np.array(center["u"]) + delta, 0.0, 1.0))],
                                 with_residuals=True)[0]
            if trial["loss"] < center["loss"]:
                improved = (center["loss"] - trial["loss"]) > 1e-3 * center["loss"]
                center, damping = trial, damping / 3.0
                break
            damping *= 10.0
        else:
            break
        jacobians = _jacobians(run, center, config.step)
        if not improved:
            break
    return center, jacobians


def calibrate(config: CalibrationConfig, out: str | Path, workers: int = 1,
              progress: Callable[[int, int], Any] | None = None) -> dict[str, Any]:
    """Run (or resume) the calibration ``config`` in the folder ``out``; returns what ``calibration.json``
    holds. ``progress(done, total)`` is called after every evaluation (the CLI's progress bar; the total
    is an estimate while the refinement runs)."""
    import cma

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with RunLock(out):
        _open_run(out, config)
        episodes = load_episodes(list(config.logs))
        digests = {e.name: e.digest for e in episodes}
        if not (out / "episodes.json").exists():
            write_json_atomic(out / "episodes.json", digests)
        elif read_json(out / "episodes.json") != digests:
            raise ValueError(f"the episode logs changed since the calibration in {out} began (episodes.json)")
        n = len(config.parameters)
        pool = Pool(Evaluator(episodes, config), workers)
        try:
            with Journal(out / "evaluations.jsonl", key=lambda r: int(r["index"]), validate=_check_record,
                         what="evaluation") as journal:
                run = _Run(out, config, journal, pool, progress)
                run.report()
                start = run.evaluate("start", [_start_point(config)], with_residuals=True)[0]
                es = cma.CMAEvolutionStrategy(np.clip(start["u"], 0.05, 0.95), 0.25, {
                    "bounds": [[0.0] * n, [1.0] * n], "popsize": config.popsize, "seed": config.seed + 1,
                    "verbose": -9, "maxiter": config.iterations})
                searched = [start]
                for _ in range(config.iterations):
                    candidates = [list(map(float, x)) for x in es.ask()]
                    records = run.evaluate("cma", candidates)
                    es.tell([np.array(c) for c in candidates], [r["loss"] for r in records])
                    searched += records
                best = min(searched, key=lambda r: (r["loss"], r["index"]))
                best = best if "residuals" in best else run.evaluate("best", [best["u"]], with_residuals=True)[0]
                fitted, jacobians = _refine(run, best)
                if progress is not None:
                    progress(len(run.done), len(run.done))
        finally:
            pool.close()
        result = _result(config, episodes, start, fitted, jacobians, len(run.done))
        write_json_atomic(out / "calibration.json", result)
        return result


def _result(config: CalibrationConfig, episodes: Sequence[RecordedEpisode], start: dict, best: dict,
            jacobians: list[np.ndarray], evaluations: int) -> dict[str, Any]:
    """``calibration.json``: the fitted settings, each value with its uncertainty, and the fit's errors."""
    params, n_episodes = config.parameters, len(episodes)
    jtj = np.array([j.T @ j for j in jacobians])  # (episodes, n, n)
    jtr = np.array([j.T @ r for j, r in zip(jacobians, best["residuals"])])  # (episodes, n)
    rng = np.random.default_rng(config.seed)
    steps = []
    for _ in range(N_BOOTSTRAP):
        counts = np.bincount(rng.integers(n_episodes, size=n_episodes), minlength=n_episodes)
        steps.append(-np.linalg.pinv(np.tensordot(counts, jtj, 1)) @ (counts @ jtr))
    steps = np.array(steps)
    full_step = -np.linalg.pinv(jtj.sum(axis=0)) @ jtr.sum(axis=0)
    u = np.array(best["u"])
    fitted = {}
    for i, p in enumerate(params):
        slope = p.slope(u[i])
        fitted[p.name] = {"value": p.value(u[i]), "uncertainty": float(steps[:, i].std() * slope), "unit": p.unit,
                          "bounds": [p.low, p.high], "start": p.value(start["u"][i]),
                          "gauss_newton_step": float(full_step[i] * slope)}
    settings = Evaluator(episodes, config).settings_at(u)
    if not isinstance(settings.get("obj", ""), str):
        settings["obj"] = resolve_object(settings["obj"]).to_dict()
    return {
        "settings": settings,
        "fitted": fitted,
        "uncertainty": f"std of a one-step Gauss-Newton bootstrap over the {n_episodes} episodes ({N_BOOTSTRAP} "
                       f"resamples; Jacobian by central differences, step {config.step} of each setting's box)",
        "loss": {"start": start["loss"], "fitted": best["loss"]},
        "errors": {"start": _errors_summary([EpisodeErrors(**e) for e in start["errors"]]),
                   "fitted": _errors_summary([EpisodeErrors(**e) for e in best["errors"]]),
                   "episodes": [{"episode": ep.name, **err} for ep, err in zip(episodes, best["errors"])]},
        "evaluations": evaluations,
        "best_index": best["index"],
    }


def fitted_settings(path: str | Path) -> dict[str, Any]:
    """The settings of a ``calibration.json`` (checked), for any env:
    ``gym.make("OriPixel-v0", **fitted_settings(path))``. ``ValueError`` naming the file otherwise."""
    record = read_json(path)
    settings = record.get("settings") if isinstance(record, dict) else None
    if not isinstance(settings, dict):
        raise ValueError(f"{path} has no 'settings' entry (not an oripixel-calibrate calibration.json)")
    try:
        EnvConfig.from_kwargs(TRIAL_PARTS, **settings)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{path}: {exc}") from exc
    return settings
