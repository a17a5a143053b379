"""Every case the paper optimised, as named runs: one command runs them all and writes the table.

Cases (task, mode): ``fast-x+``, ``fast-x-``, ``fast-y+``, ``fast-y-``, ``smooth-x+``, ``smooth-x-``,
``smooth-y+``, ``smooth-y-``, ``rotation-cw``, ``rotation-ccw``. Each (case, optimiser, seed) is an
ordinary run folder ``OUT/<case>/<optimizer>-seed<seed>`` (run the same command again to continue
an interrupted table; ``oripixel-optimize --resume --out`` continues one run). The search uses the
fast physics preset and, by default, a budget of simulated trials (``--infeasible free``, see
:mod:`baselines.optimization.runner`; cap 40 x budget suggestions, 60 x for rotation, whose workspace is
smaller); the best set of every complete run is then re-scored with the paper physics
(``--rescore-physics paper``). Each case's J is in its mode's cost units (smooth: mm-deg, see
``cost_units``). References: the published set scored in the same env (both physics) where one
exists (:data:`oripixel_gym.PUBLISHED_TASK`), else the prototype's figures from the paper (smooth:
20 mm/s along Y, 17 along X; rotation: 0.079 rad/s cw, 0.063 ccw).

A second reference row, "mirrored published", is the published set of the opposite direction on
the same axis mapped onto the case by the surface's symmetry (:mod:`oripixel_gym.core.symmetry`:
exact for X, through the top plates' poses for Y), scored in the same env.

``--time`` gives every run the same wall time (the budget then defaults to none): the way to
compare optimisers at equal cost. ``--warm-start published`` evaluates, first in every run, the
published sets of the case's mode for the other directions mapped onto the case (never the case's
own; :func:`baselines.optimization.warm_start.published_warm_start`); ``--warm-start DIR`` (a finished
table of this command) the best sets of DIR's runs of the same seed on the other translation cases
of the mode, mapped onto the case (:func:`baselines.optimization.warm_start.warm_start_sets`): a
second stage that starts each direction from what the first found for the others.

Writes ``OUT/table.md`` and ``OUT/table.json`` (medians and worst seeds, references, paper-physics
re-scores, wall times, the best sets with psi in degrees too) and ``OUT/<case>/convergence.png``
(median and range over seeds of the best reward against simulated trials).

Example (all cores; ``--backend ray --address auto`` for a cluster)::

    python -m baselines.optimization.paper_cases --out runs/paper-cases --seeds 0 1 2 --optimizers hebo random \\
        --budget 200 --cases fast-x+ fast-y- --rescore-physics paper
    python -m baselines.optimization.paper_cases --out runs/equal-time --time 30m --optimizers hebo-cmaes hebo \\
        random --initial 50 --seeds 0 1 2
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from oripixel_gym.core.config import TrialConfig
from oripixel_gym.core.cpg import PARAM_NAMES
from oripixel_gym.core.published import PUBLISHED_PARAMS
from oripixel_gym.core.symmetry import task_map
from oripixel_gym.run_folder.lock import RunLockedError
from oripixel_gym.sim.evaluation import BatchEvaluator

from .cli import add_execution_options, argument_type, cli_message
from .compare import curve, published_label
from .journal import RUN_FILE, JournalError, params_vector, read_json, write_json_atomic
from .optimizers import OPTIMIZER_NAMES
from .plots import plot_median_curves
from .run_config import (
    DEFAULT_BUDGET,
    INFEASIBLE_MODES,
    RunConfig,
    options_for,
    parse_duration,
    same_run,
    validate_execution,
)
from .runner import OptimizationResult, create_run, load_run, resume
from .warm_start import published_warm_start, warm_start_sets

CAP_FACTOR = 40  # default cap on suggestions, times the budget (random search needs 8 on y-, 12 on x+)
# Rotation: 4.4 % of Table I's box is feasible for cw / ccw (5000 uniform points), so random search
# needs about 23 suggestions per simulated trial; 60 x leaves it 2.6 times that (12000 at budget 200).
ROTATION_CAP_FACTOR = 60


@dataclass(frozen=True)
class Case:
    """One optimisation of the paper: a task in a mode, and what the paper reports for it."""

    name: str
    task: str
    mode: str
    prototype: tuple[str, float] | None = None  # (metric, value) the paper's prototype measured
    cap_factor: int = CAP_FACTOR  # default cap on suggestions when only simulated trials count, times the budget

    @property
    def metric(self) -> str:
        """The figure the table reports: ``v`` [mm/s] for translations, ``omega`` [rad/s] for rotation."""
        return "omega" if self.mode == "rotation" else "v"


CASES: dict[str, Case] = {c.name: c for c in (
    Case("fast-x+", "x+", "fast"), Case("fast-x-", "x-", "fast"),
    Case("fast-y+", "y+", "fast"), Case("fast-y-", "y-", "fast"),
    Case("smooth-x+", "x+", "smooth", ("v", 0.017)), Case("smooth-x-", "x-", "smooth", ("v", 0.017)),
    Case("smooth-y+", "y+", "smooth", ("v", 0.020)), Case("smooth-y-", "y-", "smooth", ("v", 0.020)),
    Case("rotation-cw", "cw", "rotation", ("omega", 0.079), ROTATION_CAP_FACTOR),
    Case("rotation-ccw", "ccw", "rotation", ("omega", 0.063), ROTATION_CAP_FACTOR),
)}
# The cases the authors published a parameter set for (in our env's directions, PUBLISHED_TASK).
PUBLISHED_CASES = tuple(name for name, c in CASES.items() if published_label(c.task, c.mode) is not None)

TABLE_MD, TABLE_JSON, REFERENCE_FILE, RESCORE_FILE, TIMINGS_FILE = (
    "table.md", "table.json", "reference.json", "rescore.json", "timings.json")
DEG = 180.0 / math.pi


def case_env(case: Case, physics: str) -> dict[str, Any]:
    """The env ``case`` runs in with ``physics``, its cost units resolved (the caches are keyed by it)."""
    units = TrialConfig(task=case.task, mode=case.mode).resolved_cost_units()
    return {"task": case.task, "mode": case.mode, "physics": physics, "cost_units": units}


def warm_start(case: Case, seed: int, source: str, env: dict[str, Any]) -> list[dict[str, Any]] | None:
    """The warm-start sets of ``case`` for ``--warm-start source``: none, the mirrored published sets, or
    the best sets of the runs of ``seed`` on the mode's other translation cases in the table folder
    ``source``."""
    if source == "none":
        return None
    if source == "published":
        return published_warm_start(**env) or None
    if not Path(source).is_dir():
        raise ValueError(f"warm_start must be none, published or the folder of a table, got {source!r}")
    others = [c for c in CASES.values() if c.mode == case.mode and c.name != case.name and c.task in OPPOSITE]
    runs = sorted(folder for c in others for folder in (Path(source) / c.name).glob(f"*-seed{seed}")
                  if (folder / RUN_FILE).is_file())
    return warm_start_sets(runs, **env) or None


def run_config(case: Case, optimizer: str, seed: int, args: argparse.Namespace, workers: int) -> RunConfig:
    """The run of ``optimizer`` and ``seed`` on ``case`` that the command line ``args`` ask for."""
    budget = args.budget if args.budget is not None or args.time is not None else DEFAULT_BUDGET
    cap = args.max_suggestions
    if cap is None and args.infeasible != "count" and budget is not None:
        cap = case.cap_factor * budget
    env = case_env(case, args.physics)
    warm = warm_start(case, seed, args.warm_start, env)
    options = options_for(optimizer, {"initial": args.initial, "handover": args.handover})
    return RunConfig(env=env, optimizer=optimizer, budget=budget, time=args.time, batch=args.batch, seed=seed,
                     infeasible=args.infeasible, max_suggestions=cap, warm_start=warm or None,
                     **options).for_workers(workers).validated()


def run_folder(out: Path, case: Case, optimizer: str, seed: int) -> Path:
    return out / case.name / f"{optimizer}-seed{seed}"


def prepare(folder: Path, config: RunConfig, batch_given: bool) -> None:
    """Create the run folder, or check that the one there is this run (``ValueError`` if not)."""
    if (folder / RUN_FILE).exists():
        if not same_run(load_run(folder), config, batch_given):
            raise ValueError(f"out {str(folder)!r} holds a run with other settings; use another --out")
    else:
        create_run(folder, config)


def figures(info: dict[str, Any], reward: float) -> dict[str, float]:
    return {"reward": float(reward), "v": float(info["v"]), "omega": float(info["omega"]),
            "feasible": bool(info["feasible"]), "healthy": bool(info.get("healthy", True))}


def score_sets(env: dict[str, Any], params: list[np.ndarray], workers: int) -> list[dict[str, float]]:
    """Figures of parameter sets in ``env`` (one trial each, in parallel)."""
    with BatchEvaluator(workers=min(workers, max(1, len(params))), **env) as evaluator:
        return [figures(r.info, r.reward) for r in evaluator.evaluate(params)]


OPPOSITE = {"x+": "x-", "x-": "x+", "y+": "y-", "y-": "y+"}


def mirrored_published(case: Case) -> dict[str, Any] | None:
    """The published set of the opposite direction on the case's axis mapped onto the case
    (:func:`oripixel_gym.core.symmetry.task_map`), or None if the paper published none."""
    opposite = OPPOSITE.get(case.task)
    label = None if opposite is None else published_label(opposite, case.mode)
    if label is None:
        return None
    found = task_map(opposite, case.task)
    return {"label": f"{label} mirrored", "isometry": found.isometry, "exact": found.exact,
            "params": found.apply(PUBLISHED_PARAMS[(case.mode, label)])}


def reference(out: Path, case: Case, physics: Sequence[str], workers: int) -> dict[str, Any]:
    """The published set's figures in this env for each physics (cached), the mirrored published
    set's (:func:`mirrored_published`), and the prototype's."""
    label = published_label(case.task, case.mode)
    mirrored = mirrored_published(case)
    entry: dict[str, Any] = {"label": label, "prototype": None if case.prototype is None else
                             {"metric": case.prototype[0], "value": case.prototype[1]}, "published": {},
                             "mirrored": None}
    if label is None and mirrored is None:
        return entry
    path = out / case.name / REFERENCE_FILE
    cached = read_json(path) if path.exists() else {}
    sets = {}
    if label is not None:
        sets[""] = PUBLISHED_PARAMS[(case.mode, label)]
    if mirrored is not None:
        sets["mirrored/"] = mirrored["params"]
    for prefix, params in sets.items():
        for name in physics:
            env, key = case_env(case, name), prefix + name
            if cached.get(key, {}).get("params") != params.tolist() or cached[key].get("env") != env:
                cached[key] = {"env": env, "params": params.tolist(), **score_sets(env, [params], 1)[0]}
    path.parent.mkdir(parents=True, exist_ok=True)
    write_json_atomic(path, cached)
    entry["published"] = {k: v for k, v in cached.items() if not k.startswith("mirrored/") and label is not None}
    if mirrored is not None:
        entry["mirrored"] = {"label": mirrored["label"], "isometry": mirrored["isometry"],
                             "exact": mirrored["exact"], "params": mirrored["params"].tolist(),
                             "figures": {k.split("/", 1)[1]: v for k, v in cached.items() if k.startswith("mirrored/")}}
    return entry


def rescore(out: Path, case: Case, runs: dict[str, OptimizationResult], physics: str,
            workers: int) -> dict[str, dict[str, Any]]:
    """The best set of each complete run scored with ``physics`` (cached in ``<case>/rescore.json``)."""
    path = out / case.name / RESCORE_FILE
    cached = read_json(path) if path.exists() else {}
    env = case_env(case, physics)
    todo = {}
    for key, r in runs.items():
        if r.complete and r.records:
            have = cached.get(key, {})
            if have.get("params") != r.best_params.tolist() or have.get("env") != env:
                todo[key] = r.best_params
    if todo:
        for (key, params), scored in zip(todo.items(), score_sets(env, list(todo.values()), workers)):
            cached[key] = {"physics": physics, "env": env, "params": params.tolist(), **scored}
        write_json_atomic(path, cached)
    return cached


def _median(values: list[float]) -> float | None:
    return float(np.median(values)) if values else None


def summarize_case(case: Case, runs: dict[str, dict[int, OptimizationResult]],
                   ref: dict[str, Any], rescored: dict[str, dict[str, Any]] | None,
                   timings: dict[str, float], physics: str) -> dict[str, Any]:
    """One case's row of the table: per optimiser the best of each complete run (search physics),
    its re-score, the medians over seeds, and the wall time of each run."""
    row: dict[str, Any] = {"case": case.name, "task": case.task, "mode": case.mode, "metric": case.metric,
                           "reference": ref, "optimizers": {}}
    for name, by_seed in runs.items():
        done = {seed: r for seed, r in by_seed.items() if r.complete and r.records}
        seeds = []
        for seed, r in sorted(done.items()):
            best = r.best
            key = f"{name}-seed{seed}"
            seeds.append({"seed": seed, "reward": float(best["reward"]), "v": float(best["v"]),
                          "omega": float(best["omega"]), "simulated": r.n_simulated, "suggestions": len(r.records),
                          "projected": r.n_projected, "capped": r.capped, "wall_s": timings.get(key),
                          "params": dict(zip(PARAM_NAMES, params_vector(best).tolist())),
                          "rescore": None if rescored is None else rescored.get(key)})
        published = ref["published"].get(physics)
        beats = None
        if published and seeds:
            beats = [s["reward"] >= published["reward"] for s in seeds]
        row["optimizers"][name] = {
            "seeds": seeds, "incomplete": sorted(set(by_seed) - set(done)),
            "median_reward": _median([s["reward"] for s in seeds]),
            "worst_reward": min((s["reward"] for s in seeds), default=None),
            "median_metric": _median([s[case.metric] for s in seeds]),
            "worst_metric": min((s[case.metric] for s in seeds), default=None),
            "median_rescore_metric": _median([s["rescore"][case.metric] for s in seeds if s["rescore"]]),
            "median_rescore_reward": _median([s["rescore"]["reward"] for s in seeds if s["rescore"]]),
            "median_wall_s": _median([s["wall_s"] for s in seeds if s["wall_s"] is not None]),
            "beats_published": beats,
        }
    return row


def _metric_text(case_metric: str, value: float | None) -> str:
    if value is None:
        return "-"
    return f"{value * 1000:.2f} mm/s" if case_metric == "v" else f"{value:.4f} rad/s"


def format_markdown(table: dict[str, Any]) -> str:
    """The table as markdown: per case and optimiser the median and worst seed next to the references
    (published, mirrored published, prototype), then the best sets."""
    opts = table["optimizers"]
    search, paper = table["physics"], table["rescore_physics"]
    head = ["case", "reference", f"published ({search})", f"published ({paper})", f"mirrored published ({search})"]
    for name in opts:
        head += [f"{name} median / worst ({search})", f"{name} median ({paper} re-score)", f"{name} seeds",
                 f"{name} >= published, per seed"]
    head.append("wall s / run (median)")
    limits = (f"budget {table['budget']} simulated trials" if table["budget"] is not None else "no budget") + (
        f", time {table['time']:g} s per run" if table.get("time") is not None else "")
    lines = [f"{limits[0].upper() + limits[1:]}, batch {table['batch'] or 'auto'}, infeasible={table['infeasible']}, "
             f"search physics {search}. Figures: v along the task [mm/s] (fast, smooth), omega [rad/s] "
             f"(rotation), of each run's best-reward set; median and worst over the complete seeds. Mirrored "
             f"published: the opposite direction's published set mapped by the surface's symmetry.", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in table["cases"]:
        ref, m = row["reference"], row["metric"]
        proto = ref["prototype"]
        ref_text = " / ".join(([f"published {ref['label']}"] if ref["label"] else [])
                              + ([f"prototype {_metric_text(proto['metric'], proto['value'])}"] if proto else [])) or "-"
        pub, mirrored = ref["published"], ref.get("mirrored")
        cells = [row["case"], ref_text, _metric_text(m, pub.get(search, {}).get(m)) if pub else "-",
                 _metric_text(m, pub.get(paper, {}).get(m)) if pub and paper else "-",
                 f"{_metric_text(m, mirrored['figures'][search][m])} ({mirrored['label']})"
                 if mirrored and search in mirrored["figures"] else "-"]
        walls = []
        for name in opts:
            o = row["optimizers"].get(name)
            if o is None:
                cells += ["-", "-", "0", "-"]
                continue
            beats = o["beats_published"]
            cells += [f"{_metric_text(m, o['median_metric'])} / {_metric_text(m, o['worst_metric'])}",
                      _metric_text(m, o["median_rescore_metric"]),
                      f"{len(o['seeds'])}" + (f" (+{len(o['incomplete'])} incomplete)" if o["incomplete"] else ""),
                      "-" if beats is None else " ".join("yes" if b else "NO" for b in beats)]
            if o["median_wall_s"] is not None:
                walls.append(f"{name} {o['median_wall_s']:.0f}")
        cells.append(", ".join(walls) or "-")
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "Best sets (the best complete run of the first optimiser per case, search physics):", "",
              "| case | optimizer, seed | h_amp [mm] | psi_amp [rad] (deg) | f [Hz] | h_0 [mm] | psi_0 [rad] (deg) "
              "| sigma [rad] | phi [rad] | epsilon | figure | reward |", "|" + "---|" * 12]
    for row in table["cases"]:
        best = None
        for name in opts:
            for s in row["optimizers"].get(name, {}).get("seeds", []):
                if best is None or s["reward"] > best[1]["reward"]:
                    best = (name, s)
            if best is not None:
                break
        if best is None:
            continue
        name, s = best
        p = s["params"]
        lines.append(f"| {row['case']} | {name}, {s['seed']} | {p['h_amp'] * 1000:.2f} | {p['psi_amp']:.4f} "
                     f"({p['psi_amp'] * DEG:.2f}) | {p['f']:.4f} | {p['h_0'] * 1000:.2f} | {p['psi_0']:.4f} "
                     f"({p['psi_0'] * DEG:.2f}) | {p['sigma']:.4f} | {p['phi']:.4f} | {p['epsilon']:.4f} "
                     f"| {_metric_text(row['metric'], s[row['metric']])} | {s['reward']:.5f} |")
    return "\n".join(lines) + "\n"


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m baselines.optimization.paper_cases",
                                description="Optimise every case of the paper (fast and smooth along +-X, +-Y; "
                                            "rotation cw, ccw) and tabulate the best sets.")
    p.add_argument("--out", required=True, type=Path, help="folder of the table (one run folder per run)")
    p.add_argument("--cases", nargs="+", choices=list(CASES), default=list(CASES), help="cases (default: all)")
    p.add_argument("--optimizers", nargs="+", choices=OPTIMIZER_NAMES, default=["hebo", "random"],
                   help="optimisers (default: hebo random)")
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2], help="optimiser seeds (default: 0 1 2)")
    p.add_argument("--budget", type=int, help=f"simulated trials per run (default: {DEFAULT_BUDGET}, "
                                              "none with --time)")
    p.add_argument("--time", type=argument_type(parse_duration), metavar="DURATION",
                   help="wall time per run, e.g. 30m (every optimiser gets the same; default: none)")
    p.add_argument("--batch", type=int, help="suggestions per optimiser step (default: 4 x workers, fixed when a run "
                                             "is created)")
    p.add_argument("--initial", type=int, metavar="N",
                   help="HEBO optimisers' initial design (default: hebo HEBO's own, hebo-feasible / hebo-cmaes 50)")
    p.add_argument("--handover", type=int, metavar="N", help="hebo-cmaes: suggestions HEBO makes before CMA-ES")
    p.add_argument("--warm-start", default="none", metavar="none|published|DIR",
                   help="sets every run evaluates first, mapped onto its case by the surface's symmetries: the "
                        "published sets of the other directions, or the best sets of the same seed's runs on the "
                        "mode's other translation cases in the finished table folder DIR (default: none)")
    p.add_argument("--infeasible", choices=INFEASIBLE_MODES, default="free",
                   help="what an infeasible suggestion costs (default: free, the budget counts simulated trials; "
                        "see oripixel-optimize --help)")
    p.add_argument("--max-suggestions", type=int,
                   help=f"cap on suggestions per run, every case (default: {CAP_FACTOR} x budget, "
                        f"{ROTATION_CAP_FACTOR} x for rotation: random search needs about 1 / (feasible fraction), "
                        f"12 for fast x+, 23 for rotation)")
    p.add_argument("--physics", choices=("fast", "paper"), default="fast", help="physics of the search (default: fast)")
    p.add_argument("--rescore-physics", choices=("paper", "fast", "none"), default="paper",
                   help="physics the best sets are re-scored with (default: paper; none: no re-score)")
    p.add_argument("--table-only", action="store_true", help="write the table from the run folders, run nothing")
    add_execution_options(p)
    return p


def load_result(folder: Path) -> OptimizationResult | None:
    """What a run folder holds so far, without running it (None if the run was never started)."""
    from .journal import JOURNAL_FILE, checked_evaluation, read_journal

    if not (folder / RUN_FILE).exists():
        return None
    config = load_run(folder)
    records = read_journal(folder / JOURNAL_FILE, check=checked_evaluation)
    best = folder / "best.json"
    info = read_json(best) if best.exists() else {}
    complete = bool(info.get("complete", False)) and info.get("evaluations") == len(records)
    return OptimizationResult(folder, config, records, complete, bool(info.get("stopped_early", False)),
                              bool(info.get("capped", False)))


def write_table(args: argparse.Namespace, workers: int) -> dict[str, Any]:
    rescore_physics = None if args.rescore_physics == "none" else args.rescore_physics
    physics = [args.physics] + ([rescore_physics] if rescore_physics and rescore_physics != args.physics else [])
    budget = args.budget if args.budget is not None or args.time is not None else DEFAULT_BUDGET
    table: dict[str, Any] = {"budget": budget, "time": args.time, "batch": args.batch, "infeasible": args.infeasible,
                             "warm_start": args.warm_start,
                             "physics": args.physics, "rescore_physics": rescore_physics,
                             "optimizers": list(args.optimizers), "seeds": list(args.seeds), "cases": []}
    for name in args.cases:
        case = CASES[name]
        runs = {opt: {} for opt in args.optimizers}
        for opt in args.optimizers:
            for seed in args.seeds:
                folder = run_folder(args.out, case, opt, seed)
                result = load_result(folder)
                if result is not None and not same_run(result.config, run_config(case, opt, seed, args, workers),
                                                       args.batch is not None):
                    print(f"paper_cases: {folder} holds a run with other settings (e.g. an older cost_units); "
                          f"left out of the table", file=sys.stderr)
                elif result is not None:
                    runs[opt][seed] = result
        if not any(runs.values()):
            continue
        ref = reference(args.out, case, physics, workers)
        flat = {f"{opt}-seed{seed}": r for opt, by_seed in runs.items() for seed, r in by_seed.items()}
        rescored = rescore(args.out, case, flat, rescore_physics, workers) if rescore_physics else None
        timings_path = args.out / case.name / TIMINGS_FILE
        timings = read_json(timings_path) if timings_path.exists() else {}
        row = summarize_case(case, runs, ref, rescored, timings, args.physics)
        table["cases"].append(row)
        length = budget or max(1, *(sum(r.config.counted(x) for x in r.records) for rs in runs.values()
                                    for r in rs.values()))
        curves = {opt: np.array([curve(r, length) for r in by_seed.values()])
                  for opt, by_seed in runs.items() if by_seed}
        pub = ref["published"].get(args.physics)
        plot_median_curves(curves, args.out / case.name / "convergence.png",
                           f"{case.name} ({args.physics} physics), {len(args.seeds)} seeds",
                           None if not pub else (f"published {ref['label']}", pub["reward"]))
    write_json_atomic(args.out / TABLE_JSON, table)
    (args.out / TABLE_MD).write_text(format_markdown(table))
    return table


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        workers = validate_execution(args.workers, args.backend, args.address)
        configs = {(name, opt, seed): run_config(CASES[name], opt, seed, args, workers)
                   for seed in args.seeds for name in args.cases for opt in args.optimizers}
        if not args.table_only:
            for (name, opt, seed), config in configs.items():
                prepare(run_folder(args.out, CASES[name], opt, seed), config, args.batch is not None)
    except (ValueError, OSError) as exc:
        parser.error(cli_message(str(exc)))
    except JournalError as exc:
        print(f"paper_cases: error: {exc}", file=sys.stderr)
        return 1
    try:
        if not args.table_only:
            for (name, opt, seed), config in configs.items():  # one seed of every case first
                folder = run_folder(args.out, CASES[name], opt, seed)
                done = load_result(folder)
                if done is not None and done.complete:
                    continue
                start = time.perf_counter()
                result = resume(folder, workers=workers, backend=args.backend, address=args.address,
                                progress=not args.no_progress, overlap=not args.no_overlap)
                timings_path = args.out / name / TIMINGS_FILE
                timings = read_json(timings_path) if timings_path.exists() else {}
                key = f"{opt}-seed{seed}"
                timings[key] = timings.get(key, 0.0) + (time.perf_counter() - start)
                write_json_atomic(timings_path, timings)
                print(f"{name} {key}: best reward {result.best_reward:.5f}, {result.n_simulated} simulated of "
                      f"{len(result.records)} suggestions, {timings[key]:.0f} s", flush=True)
        table = write_table(args, workers)
    except RunLockedError as exc:
        print(f"paper_cases: error: {exc}", file=sys.stderr)
        return 2
    except JournalError as exc:
        print(f"paper_cases: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("\ninterrupted; run the same command again to continue", file=sys.stderr)
        return 130
    print((args.out / TABLE_MD).read_text())
    print(f"{len(table['cases'])} cases; table.md, table.json and <case>/convergence.png in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
