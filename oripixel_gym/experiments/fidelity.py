"""Fidelity gate: how far each physics preset lands from a converged reference.

    python -m oripixel_gym.experiments.fidelity --out runs/fidelity [--random 30] [--objects i ii iv] [--workers 2]
                                                [--backend ray --address auto]

Every case (a published set on each object, or a random feasible parameter set of one of the six
tasks on one of the objects in turn) runs as a 5 s trial under the reference (the paper's Euler integrator at 0.1 ms, where a
convergence study shows the motion no longer changes), under the ``paper`` preset and under each
candidate preset. Per case and variant it records the final object position, speed along the
task, yaw change and max roll / pitch / z, and prints the distance of each variant from the
reference: the gate's table (median and worst case over the published sets and the random sets).

Writes into ``--out``: ``run.json`` (the trial duration and the seed of the random sets: what a case
name means), ``trials.jsonl`` (one line per trial, appended and fsync'd as it ends: a journal,
:mod:`oripixel_gym.run_folder.journal`) and ``summary.json`` (the table of the command line's cases and
variants, written atomically). Running the same command again continues the run: the trials already
in ``trials.jsonl`` are not run again, a line a kill cut short is cut off and its trial run again, a
damaged line (or a trial on two lines) is an error naming the file and the line (exit status 2,
nothing run). ``--duration`` and ``--seed`` left out take the run's values, given they must equal them
(parsed values; exit status 2 naming each that differs); ``--random``, ``--objects`` and ``--variants``
choose which trials the table holds. One process at a time writes ``--out`` (``run.lock``: a second
one exits with status 2); Ctrl-C ends the running trials at once and exits with status 130, every
finished one kept. The trials run on ``--workers`` local processes, or with ``--backend ray --address ...``
as Ray tasks on a cluster (:mod:`oripixel_gym.run_folder.cluster`: the same trials, the files still
written here).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from ..core.config import EnvConfig
from ..core.cpg import cpg_feasible, parameter_bounds
from ..core.objects import OBJECTS
from ..core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from ..core.tasks import TASK_NAMES, make_task
from ..core.trial import TrialSettings
from ..run_folder.files import write_json_atomic
from ..run_folder.journal import Journal
from ..run_folder.lock import run_locked
from ..run_folder.options import argument_parser, given_options, run_settings
from ..run_folder.cluster import add_backend_options, check_backend_options, job_pool
from ..run_folder.workers import results_of
from ..sim.evaluation import evaluate_trial
from ..sim.simulation import SurfaceSimulator

REFERENCE = "reference"
# name -> physics settings of a variant; the reference is the paper's integrator, converged.
VARIANTS: dict[str, dict[str, Any]] = {
    REFERENCE: {"physics": "paper", "timestep": 1e-4},
    "paper": {"physics": "paper"},
    "fast": {"physics": "fast"},
    "fast-10ms": {"physics": "fast", "timestep": 1e-2},
}
FIGURES = ("x", "y", "v", "yaw_change", "max_roll", "max_pitch", "max_z")
TRIALS_FILE = "trials.jsonl"
RUN_FILE = "run.json"


def random_feasible_sets(n: int, seed: int) -> list[tuple[str, np.ndarray]]:
    """``n`` (task, parameters) pairs, tasks in turn, each set uniform in Table I and feasible (phi free)."""
    rng = np.random.default_rng(seed)
    sets = []
    while len(sets) < n:
        task = make_task(TASK_NAMES[len(sets) % len(TASK_NAMES)])
        low, high = parameter_bounds(task.sigma_sign)
        params = low + rng.random(len(low)) * (high - low)
        if cpg_feasible(params, task.plan.roles):
            sets.append((task.name, params))
    return sets


def cases(n_random: int, objects: list[str], seed: int) -> list[dict[str, Any]]:
    """The gate's cases: every published set on every object, and the random sets spread over the objects."""
    out = []
    for obj in objects:
        for (mode, label), params in PUBLISHED_PARAMS.items():
            out.append({"case": f"published {mode} {label} obj {obj}", "kind": "published", "task": PUBLISHED_TASK[label],
                        "mode": mode, "obj": obj, "params": params.tolist()})
    for k, (task, params) in enumerate(random_feasible_sets(n_random, seed)):
        obj = objects[k % len(objects)]
        out.append({"case": f"random {k} {task} obj {obj}", "kind": "random", "task": task, "mode": None,
                    "obj": obj, "params": params.tolist()})
    return out


_SIMULATORS: dict[str, tuple[SurfaceSimulator, EnvConfig]] = {}


def run_case(case: dict[str, Any], variant: str, duration: float, **surface: Any) -> dict[str, Any]:
    """One trial of ``case`` under ``variant`` (on the default surface, or ``surface``'s rows, cols, ...);
    the figures of :data:`FIGURES` and the wall time [s]."""
    physics = VARIANTS[variant]
    config = EnvConfig.from_kwargs(task=case["task"], mode=case["mode"], obj=case["obj"], duration=duration,
                                   **physics, **surface)
    key = json.dumps([case["obj"], physics, surface], sort_keys=True)
    if key not in _SIMULATORS:
        _SIMULATORS[key] = (SurfaceSimulator(config.surface, config.trial.obj), config)
    sim = _SIMULATORS[key][0]
    settings = TrialSettings.from_config(config)
    start = time.perf_counter()
    result = evaluate_trial(sim, settings, np.array(case["params"]))
    wall = time.perf_counter() - start
    info = result.info
    x0, y0 = settings.start_xy
    return {"case": case["case"], "kind": case["kind"], "variant": variant, "wall_s": wall,
            "feasible": bool(info["feasible"]), "healthy": bool(info.get("healthy", True)),
            "x": x0 + info["displacement_x"], "y": y0 + info["displacement_y"],
            **{name: float(info[name]) for name in FIGURES[2:]}}


def trial_key(row: dict[str, Any]) -> tuple[str, str]:
    """The (case, variant) of a ``trials.jsonl`` line; ``ValueError`` naming a bad one."""
    case, variant = row.get("case"), row.get("variant")
    if not isinstance(case, str):
        raise ValueError(f"case {case!r} is not a case name")
    if variant not in VARIANTS:
        raise ValueError(f"variant {variant!r} is not one of {', '.join(VARIANTS)}")
    return case, variant


def check_trial(row: dict[str, Any]) -> dict[str, Any]:
    """``row`` if it holds what :func:`compare` reads of a trial; ``ValueError`` naming the field otherwise."""
    if row.get("kind") not in ("published", "random"):
        raise ValueError(f"field 'kind' is {row.get('kind', 'missing')!r}, not 'published' or 'random'")
    for name in (*FIGURES, "wall_s"):
        value = row.get(name)
        if not isinstance(value, (float, int)) or isinstance(value, bool):
            raise ValueError(f"field {name!r} is {'missing' if name not in row else repr(value)}, not a number")
    for name in ("feasible", "healthy"):
        if not isinstance(row.get(name), bool):
            raise ValueError(f"field {name!r} is {row.get(name, 'missing')!r}, not true or false")
    return row


def compare(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Per variant and kind: median and max of |final position - reference| [mm], |v - v_ref| [mm/s],
    |yaw change - ref| [rad], |max z - ref| [mm]; and each variant's median wall time per trial."""
    by_case: dict[str, dict[str, dict[str, Any]]] = {}
    for row in rows:
        by_case.setdefault(row["case"], {})[row["variant"]] = row
    table: dict[str, Any] = {}
    for variant in VARIANTS:
        if variant == REFERENCE:
            continue
        entry: dict[str, Any] = {}
        for kind in ("published", "random"):
            diffs = []
            for case in by_case.values():
                ref, row = case.get(REFERENCE), case.get(variant)
                if ref is None or row is None or ref["kind"] != kind:
                    continue
                diffs.append((1e3 * np.hypot(row["x"] - ref["x"], row["y"] - ref["y"]), 1e3 * abs(row["v"] - ref["v"]),
                              abs(row["yaw_change"] - ref["yaw_change"]), 1e3 * abs(row["max_z"] - ref["max_z"]),
                              abs(row["v"] - ref["v"]) / max(abs(ref["v"]), 1e-3)))
            if diffs:
                d = np.array(diffs)
                names = ("position_mm", "speed_mm_s", "yaw_rad", "max_z_mm", "speed_rel")
                entry[kind] = {"cases": len(d), **{f"{n}_median": float(np.median(d[:, i])) for i, n in enumerate(names)},
                               **{f"{n}_max": float(d[:, i].max()) for i, n in enumerate(names)}}
        walls = [r["wall_s"] for r in rows if r["variant"] == variant]
        entry["wall_s_median"] = float(np.median(walls)) if walls else float("nan")
        entry["farther_than_paper"] = farther_than_paper(by_case, variant) if variant != "paper" else []
        table[variant] = entry
    ref_walls = [r["wall_s"] for r in rows if r["variant"] == REFERENCE]
    table[REFERENCE] = {"wall_s_median": float(np.median(ref_walls)) if ref_walls else float("nan")}
    return table


def farther_than_paper(by_case: dict[str, dict[str, dict[str, Any]]], variant: str) -> list[dict[str, Any]]:
    """Cases where ``variant`` lands farther from the reference than the paper preset (final
    position or speed, by more than 0.1 mm or 0.1 mm/s), with both errors."""
    out = []
    for name, case in by_case.items():
        ref, paper, row = case.get(REFERENCE), case.get("paper"), case.get(variant)
        if ref is None or paper is None or row is None:
            continue
        err = {v: (1e3 * np.hypot(r["x"] - ref["x"], r["y"] - ref["y"]), 1e3 * abs(r["v"] - ref["v"]))
               for v, r in (("paper", paper), (variant, row))}
        if err[variant][0] > err["paper"][0] + 0.1 or err[variant][1] > err["paper"][1] + 0.1:
            out.append({"case": name, "position_mm": err[variant][0], "paper_position_mm": err["paper"][0],
                        "speed_mm_s": err[variant][1], "paper_speed_mm_s": err["paper"][1]})
    return out


def format_table(table: dict[str, Any]) -> str:
    head = (f"{'variant':10s} {'kind':9s} {'n':>3s} {'pos mm med/max':>16s} {'v mm/s med/max':>16s} "
            f"{'v rel med/max':>14s} {'yaw rad med/max':>16s} {'z mm med/max':>14s} {'wall s':>7s}")
    lines = [head, "-" * len(head)]
    for variant, entry in table.items():
        for kind in ("published", "random"):
            e = entry.get(kind)
            if e is None:
                continue
            lines.append(f"{variant:10s} {kind:9s} {e['cases']:3d} {e['position_mm_median']:7.2f}/{e['position_mm_max']:7.2f} "
                         f"{e['speed_mm_s_median']:7.3f}/{e['speed_mm_s_max']:7.3f} "
                         f"{e['speed_rel_median']:6.3f}/{e['speed_rel_max']:6.3f} "
                         f"{e['yaw_rad_median']:7.4f}/{e['yaw_rad_max']:7.4f} "
                         f"{e['max_z_mm_median']:6.2f}/{e['max_z_mm_max']:6.2f} {entry['wall_s_median']:7.2f}")
    for variant, entry in table.items():
        if variant in (REFERENCE, "paper"):
            continue
        misses = entry.get("farther_than_paper", [])
        lines.append(f"{variant}: {len(misses)} case(s) farther from the reference than the paper preset"
                     + "".join(f"\n  {m['case']}: position {m['position_mm']:.2f} mm (paper {m['paper_position_mm']:.2f}), "
                               f"speed {m['speed_mm_s']:.3f} mm/s (paper {m['paper_speed_mm_s']:.3f})" for m in misses))
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    p = argument_parser(prog="python -m oripixel_gym.experiments.fidelity", description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, required=True, help="folder of trials.jsonl and summary.json (reused: the run "
                                                         "there is continued)")
    p.add_argument("--random", type=int, default=30, help="random feasible sets, the six tasks in turn (default 30)")
    p.add_argument("--objects", nargs="+", choices=list(OBJECTS), default=["i", "ii", "iv"],
                   help="Table II objects (default i ii iv)")
    p.add_argument("--variants", nargs="+", choices=tuple(VARIANTS), default=list(VARIANTS))
    p.add_argument("--duration", type=float, default=5.0, help="s of CPG per trial (default 5)")
    p.add_argument("--seed", type=int, default=0, help="seed of the random sets")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes (default: all CPUs)")
    add_backend_options(p)
    return p


def run_trials(out: Path, settings: dict[str, Any], args: argparse.Namespace) -> list[dict[str, Any]]:
    """Run the command line's trials that ``out/trials.jsonl`` lacks on its ``--backend``'s job pool,
    appending each as it ends; returns the command line's trials (each once, variants then cases)."""
    jobs = [(c, v) for v in args.variants for c in cases(args.random, args.objects, settings["seed"])]
    with Journal(out / TRIALS_FILE, trial_key, validate=check_trial, what="trial") as journal:
        todo = [(c, v) for c, v in jobs if (c["case"], v) not in journal]
        if todo:
            with job_pool(args.backend, min(args.workers, len(todo)), args.address) as pool:
                futures = [pool.submit(run_case, c, v, settings["duration"]) for c, v in todo]
                for row in tqdm(results_of(futures), total=len(futures), unit="trial", desc="fidelity"):
                    journal.append(row)
        by_key = {trial_key(row): row for row in journal.records}
    return [by_key[c["case"], v] for c, v in jobs]


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    p = build_parser()
    args = p.parse_args(argv)
    if args.random < 0 or args.workers < 1 or not (math.isfinite(args.duration) and args.duration > 0):
        p.error("--random must be >= 0, --workers >= 1, --duration > 0")
    check_backend_options(p, args)
    args.objects, args.variants = list(dict.fromkeys(args.objects)), list(dict.fromkeys(args.variants))
    args.out.mkdir(parents=True, exist_ok=True)
    def body() -> dict:
        try:
            settings = run_settings(args.out / RUN_FILE, {"duration": args.duration, "seed": args.seed},
                                    given_options(p, argv))
        except ValueError as exc:
            p.error(str(exc))
        table = compare(run_trials(args.out, settings, args))
        write_json_atomic(args.out / "summary.json", table)
        return table

    status, table = run_locked(p.prog, args.out, body, "trial", args.out / TRIALS_FILE)
    if status:
        return status
    print(format_table(table))
    return 0


if __name__ == "__main__":
    sys.exit(main())
