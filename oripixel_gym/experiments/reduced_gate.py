"""Fidelity gate of the reduced model: ``physics="reduced"`` against the full model's ``physics="fast"``.

    python -m oripixel_gym.experiments.reduced_gate --out runs/reduced-gate [--workers 2]
                                                    [--backend ray --address auto]

The gate, stated before it was first run and not changed after:

(a) Trials. The cases of the physics presets' fidelity gate (:func:`oripixel_gym.experiments.fidelity.cases`):
    the four published fast sets and the published smooth Y+ set, each on objects i, ii and iv (15
    published cases), and 30 random feasible CPG sets (seed 0, the six tasks in turn, objects i, ii
    and iv in turn); 5 x 5 surface, 5 s trials from the default starts. A case passes when both models'
    trials are healthy, the reduced model's mean speed along the task (Eq. 4's v: for cw / ccw the
    net planar distance per second) is within ``max(10 % of the full model's, 1 mm/s)`` of the full
    model's, and its final object position (x, y) within 10 mm of the full model's.
(b) Closed loop. The scripted controller (``baselines.learning.controllers.ScriptedController``) on
    ``OriPixelGoal-v0`` in the training setting (``baselines.learning.env_settings.TRAINING_ENV``),
    20 episodes reset with seeds 10000 .. 10019 (the held-out seed range): the reduced model's success
    rate within 5 percentage points of the full model's (with 20 episodes: at most one episode apart).

The gate passes only if every published case passes (a), at least 90 % of the random cases do, and
(b) passes. The reduced model's servo response, weld and lead were fitted and tuned on the published
sets only (:mod:`oripixel_gym.sim.reduced`); the random sets and the goal episodes were first run by
this gate.

Writes into ``--out``: ``run.json`` (the options that define the cases), ``trials.jsonl`` and
``episodes.jsonl`` (one line per trial or goal episode, appended and fsync'd as it ends: journals,
:mod:`oripixel_gym.run_folder.journal`), and ``gate.json`` (every case's figures and verdict and the
gate's, written atomically). Running the same command again continues the run: what the journals
hold is not run again, a line a kill cut short is cut off and run again, a damaged line is an error
naming the file and the line (exit status 2, nothing run); options left out take the run's values,
given ones must equal them (exit status 2 naming each that differs). One process at a time writes
``--out`` (``run.lock``); Ctrl-C ends the running jobs at once and exits with status 130, every
finished one kept. The jobs run on ``--workers`` local processes, or with ``--backend ray --address ...``
as Ray tasks on a cluster (:mod:`oripixel_gym.run_folder.cluster`); either way this process writes the journals.
Options other than the gate's defaults (``--random``, ``--episodes``,
``--duration``, ``--grid``, ``--objects``) run a smaller check, not the gate: the table says so.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from ..core.config import EnvConfig
from ..core.objects import OBJECTS
from ..core.trial import TrialSettings
from ..run_folder.cluster import DEFAULT_BACKEND, add_backend_options, check_backend_options, job_pool
from ..run_folder.files import write_json_atomic
from ..run_folder.journal import Journal
from ..run_folder.lock import run_locked
from ..run_folder.options import argument_parser, given_options, run_settings
from ..run_folder.workers import results_of
from ..sim.evaluation import evaluate_trial
from ..sim.simulation import SurfaceSimulator
from .fidelity import FIGURES, cases, check_trial

FULL, REDUCED = "fast", "reduced"  # the variants: physics presets
VARIANTS = (FULL, REDUCED)
SPEED_RELATIVE = 0.10  # (a): speed within this fraction of the full model's ...
SPEED_ABSOLUTE = 1.0  # mm/s, ... or within this, whichever is larger
POSITION_TOLERANCE = 10.0  # mm, (a): final position
SUCCESS_POINTS = 5.0  # percentage points, (b)
RANDOM_PASS_FRACTION = 0.9  # of the random cases that must pass (a)
EPISODE_SEED = 10_000  # (b): episode e is reset with seed EPISODE_SEED + e
GATE = {"random": 30, "episodes": 20, "duration": 5.0, "seed": 0, "grid": 5, "objects": ["i", "ii", "iv"]}
TRIALS_FILE, EPISODES_FILE, RUN_FILE, GATE_FILE = "trials.jsonl", "episodes.jsonl", "run.json", "gate.json"


# --- the decisions ---------------------------------------------------------------------------------
def speed_tolerance(v_full: float) -> float:
    """(a)'s speed tolerance [mm/s] for a case whose full-model speed is ``v_full`` [mm/s]."""
    return max(SPEED_RELATIVE * abs(v_full), SPEED_ABSOLUTE)


def case_verdict(full: dict[str, Any], reduced: dict[str, Any]) -> dict[str, Any]:
    """(a) for one case from its two trials (rows of :func:`run_trial`): the differences, the tolerance
    and whether each criterion holds."""
    v_full, v_reduced = 1e3 * full["v"], 1e3 * reduced["v"]
    speed_error, tolerance = abs(v_reduced - v_full), speed_tolerance(v_full)
    position_error = 1e3 * math.hypot(reduced["x"] - full["x"], reduced["y"] - full["y"])
    healthy = full["healthy"] and reduced["healthy"] and full["feasible"] and reduced["feasible"]
    speed_ok, position_ok = speed_error <= tolerance, position_error <= POSITION_TOLERANCE
    return {"case": full["case"], "kind": full["kind"], "v_full_mm_s": v_full, "v_reduced_mm_s": v_reduced,
            "speed_error_mm_s": speed_error, "speed_tolerance_mm_s": tolerance, "position_error_mm": position_error,
            "yaw_change_error_rad": abs(reduced["yaw_change"] - full["yaw_change"]), "healthy": healthy,
            "speed_ok": speed_ok, "position_ok": position_ok, "passed": healthy and speed_ok and position_ok}


def closed_loop_verdict(episodes: list[dict[str, Any]]) -> dict[str, Any]:
    """(b) from the goal episodes of both variants (rows of :func:`run_episode`): success rates [%] and
    whether they are within :data:`SUCCESS_POINTS`."""
    rates = {}
    for variant in VARIANTS:
        done = [e["success"] for e in episodes if e["variant"] == variant]
        rates[variant] = 100.0 * sum(done) / len(done) if done else float("nan")
    counts = {variant: sum(e["variant"] == variant for e in episodes) for variant in VARIANTS}
    gap = abs(rates[REDUCED] - rates[FULL])
    return {"episodes": counts, "success_full_pct": rates[FULL], "success_reduced_pct": rates[REDUCED],
            "gap_points": gap, "passed": bool(counts[FULL] and counts[FULL] == counts[REDUCED]
                                              and gap <= SUCCESS_POINTS)}


def gate_verdict(verdicts: list[dict[str, Any]], closed_loop: dict[str, Any]) -> dict[str, Any]:
    """The gate: every published case passes (a), at least :data:`RANDOM_PASS_FRACTION` of the random
    ones do, and (b) passes."""
    published = [v["passed"] for v in verdicts if v["kind"] == "published"]
    random = [v["passed"] for v in verdicts if v["kind"] == "random"]
    random_ok = not random or sum(random) >= math.ceil(RANDOM_PASS_FRACTION * len(random) - 1e-9)
    return {"published_passed": sum(published), "published_cases": len(published), "random_passed": sum(random),
            "random_cases": len(random), "random_needed": math.ceil(RANDOM_PASS_FRACTION * len(random) - 1e-9),
            "closed_loop_passed": closed_loop["passed"],
            "passed": all(published) and random_ok and closed_loop["passed"]}


# --- the jobs --------------------------------------------------------------------------------------
_SIMULATORS: dict[tuple, SurfaceSimulator] = {}
_ENVS: dict[tuple, Any] = {}


def run_trial(case: dict[str, Any], variant: str, duration: float, grid: int) -> dict[str, Any]:
    """One trial of ``case`` (:func:`~oripixel_gym.experiments.fidelity.cases`) under physics ``variant`` on a
    ``grid`` x ``grid`` surface: the figures of :data:`~oripixel_gym.experiments.fidelity.FIGURES`, its
    health, wall and CPU time [s]."""
    config = EnvConfig.from_kwargs(task=case["task"], mode=case["mode"], obj=case["obj"], duration=duration,
                                   physics=variant, rows=grid, cols=grid)
    key = (case["obj"], variant, grid)
    if key not in _SIMULATORS:
        _SIMULATORS[key] = SurfaceSimulator(config.surface, config.trial.obj)
    settings = TrialSettings.from_config(config)
    wall, cpu = time.perf_counter(), time.process_time()
    info = evaluate_trial(_SIMULATORS[key], settings, np.array(case["params"])).info
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    x0, y0 = settings.start_xy
    return {"case": case["case"], "kind": case["kind"], "variant": variant, "wall_s": wall, "cpu_s": cpu,
            "feasible": bool(info["feasible"]), "healthy": bool(info.get("healthy", True)),
            "x": x0 + info["displacement_x"], "y": y0 + info["displacement_y"],
            **{name: float(info[name]) for name in FIGURES[2:]}}


def run_episode(episode: int, variant: str, grid: int) -> dict[str, Any]:
    """Goal episode ``episode`` (seed ``EPISODE_SEED + episode``) of the scripted controller in the training
    setting under physics ``variant``: success, final distance [mm], decisions and CPU time [s]."""
    import gymnasium as gym

    from baselines.learning.controllers import ScriptedController
    from baselines.learning.env_settings import TRAINING_ENV
    from baselines.learning.rollouts import episode_record
    from ..core.goal.rollout import run_goal_episode

    key = (variant, grid)
    if key not in _ENVS:
        _ENVS[key] = gym.make("OriPixelGoal-v0", **{**TRAINING_ENV, "physics": variant, "rows": grid, "cols": grid})
    env = _ENVS[key]
    goal = env.unwrapped.goal_config
    controller = ScriptedController()
    controller.reset()
    start = time.process_time()
    result = run_goal_episode(env, controller.act, seed=EPISODE_SEED + episode)
    cpu = time.process_time() - start
    record = episode_record("scripted", "training", episode, EPISODE_SEED + episode, result, [],
                            {"success_distance": goal.success_distance, "success_yaw": goal.success_yaw})
    return {"episode": episode, "variant": variant, "success": record["success"],
            "final_distance_mm": record["final_distance_mm"], "decisions": record["decisions"],
            "healthy": record["healthy"], "cpu_s": cpu}


def trial_key(row: dict[str, Any]) -> tuple[str, str]:
    case, variant = row.get("case"), row.get("variant")
    if not isinstance(case, str) or variant not in VARIANTS:
        raise ValueError(f"case {case!r} / variant {variant!r} is not a case name and one of {', '.join(VARIANTS)}")
    return case, variant


def episode_key(row: dict[str, Any]) -> tuple[int, str]:
    episode, variant = row.get("episode"), row.get("variant")
    if isinstance(episode, bool) or not isinstance(episode, int) or variant not in VARIANTS:
        raise ValueError(f"episode {episode!r} / variant {variant!r} is not an episode number and one of "
                         f"{', '.join(VARIANTS)}")
    return episode, variant


def check_episode(row: dict[str, Any]) -> dict[str, Any]:
    """``row`` if it holds what :func:`closed_loop_verdict` reads; ``ValueError`` naming the field otherwise."""
    if not isinstance(row.get("success"), bool):
        raise ValueError(f"field 'success' is {row.get('success', 'missing')!r}, not true or false")
    return row


def run_jobs(out: Path, settings: dict[str, Any], workers: int, backend: str = DEFAULT_BACKEND,
             address: str | None = None) -> tuple[list[dict], list[dict]]:
    """Every trial and episode of the run that the journals lack, on ``backend``'s job pool (``workers`` local
    processes, or Ray tasks on the cluster at ``address``), each appended as it ends; returns the run's trials
    (cases, then variants) and episodes."""
    trial_jobs = [(c, v) for c in cases(settings["random"], settings["objects"], settings["seed"]) for v in VARIANTS]
    episode_jobs = [(e, v) for e in range(settings["episodes"]) for v in VARIANTS]
    with Journal(out / TRIALS_FILE, trial_key, validate=check_trial, what="trial") as trials, \
            Journal(out / EPISODES_FILE, episode_key, validate=check_episode, what="episode") as episodes:
        todo_trials = [(c, v) for c, v in trial_jobs if (c["case"], v) not in trials]
        todo_episodes = [(e, v) for e, v in episode_jobs if (e, v) not in episodes]
        if todo_trials or todo_episodes:
            with job_pool(backend, min(workers, len(todo_trials) + len(todo_episodes)), address) as pool:
                futures = [pool.submit(run_episode, e, v, settings["grid"]) for e, v in todo_episodes]
                futures += [pool.submit(run_trial, c, v, settings["duration"], settings["grid"])
                            for c, v in todo_trials]
                for row in tqdm(results_of(futures), total=len(futures), unit="job", desc="reduced gate"):
                    (episodes if "episode" in row else trials).append(row)
        by_trial = {trial_key(r): r for r in trials.records}
        by_episode = {episode_key(r): r for r in episodes.records}
    return ([by_trial[c["case"], v] for c, v in trial_jobs], [by_episode[e, v] for e, v in episode_jobs])


def evaluate(trials: list[dict[str, Any]], episodes: list[dict[str, Any]], settings: dict[str, Any]) -> dict[str, Any]:
    """The gate's table: every case's verdict, (b) and the gate's verdict, and the median CPU time of a trial
    and of a goal decision per variant."""
    rows: dict[str, dict[str, dict[str, Any]]] = {}
    for row in trials:
        rows.setdefault(row["case"], {})[row["variant"]] = row
    verdicts = [case_verdict(pair[FULL], pair[REDUCED]) for pair in rows.values()]
    closed_loop = closed_loop_verdict(episodes)
    cpu = {variant: {"trial_cpu_s_median": float(np.median([r["cpu_s"] for r in trials if r["variant"] == variant]))
                     if trials else float("nan"),
                     "decision_cpu_ms_median": float(np.median([1e3 * e["cpu_s"] / max(e["decisions"], 1)
                                                                for e in episodes if e["variant"] == variant]))
                     if episodes else float("nan")} for variant in VARIANTS}
    return {"settings": settings, "is_the_gate": settings == GATE, "cases": verdicts, "closed_loop": closed_loop,
            "gate": gate_verdict(verdicts, closed_loop), "cpu": cpu}


def format_table(table: dict[str, Any]) -> str:
    head = (f"{'case':34s} {'v fast':>7s} {'v red':>7s} {'|dv|':>6s} {'tol':>5s} {'dpos mm':>7s} "
            f"{'dyaw rad':>8s}  verdict")
    lines = [head, "-" * len(head)]
    for v in table["cases"]:
        why = [] if v["healthy"] else ["unhealthy"]
        why += [] if v["speed_ok"] else ["speed"]
        why += [] if v["position_ok"] else ["position"]
        lines.append(f"{v['case']:34s} {v['v_full_mm_s']:7.2f} {v['v_reduced_mm_s']:7.2f} {v['speed_error_mm_s']:6.2f} "
                     f"{v['speed_tolerance_mm_s']:5.2f} {v['position_error_mm']:7.2f} {v['yaw_change_error_rad']:8.4f}  "
                     + ("pass" if v["passed"] else "FAIL (" + ", ".join(why) + ")"))
    c, g, cpu = table["closed_loop"], table["gate"], table["cpu"]
    lines.append(f"(a) published: {g['published_passed']}/{g['published_cases']} pass (all needed); random: "
                 f"{g['random_passed']}/{g['random_cases']} pass ({g['random_needed']} needed)")
    lines.append(f"(b) scripted controller, training setting, {c['episodes'][FULL]} episodes: success fast "
                 f"{c['success_full_pct']:.0f} %, reduced {c['success_reduced_pct']:.0f} % "
                 f"(gap {c['gap_points']:.0f} points, at most {SUCCESS_POINTS:.0f}): {'pass' if c['passed'] else 'FAIL'}")
    lines.append(f"CPU s per trial (median): fast {cpu[FULL]['trial_cpu_s_median']:.3f}, reduced "
                 f"{cpu[REDUCED]['trial_cpu_s_median']:.3f}; CPU ms per goal decision: fast "
                 f"{cpu[FULL]['decision_cpu_ms_median']:.1f}, reduced {cpu[REDUCED]['decision_cpu_ms_median']:.1f}")
    verdict = "PASSES" if g["passed"] else "FAILS"
    lines.append(f"gate: the reduced model {verdict}" if table["is_the_gate"] else
                 f"not the gate (its settings are {GATE}): this check {verdict.lower()}")
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    p = argument_parser(prog="python -m oripixel_gym.experiments.reduced_gate", description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, required=True, help="folder of the journals and gate.json (reused: the run "
                                                         "there is continued)")
    p.add_argument("--random", type=int, default=GATE["random"], help="random feasible sets (default: the gate's 30)")
    p.add_argument("--episodes", type=int, default=GATE["episodes"], help="goal episodes (default: the gate's 20)")
    p.add_argument("--duration", type=float, default=GATE["duration"], help="s of CPG per trial (default: the gate's 5)")
    p.add_argument("--seed", type=int, default=GATE["seed"], help="seed of the random sets (default: the gate's 0)")
    p.add_argument("--grid", type=int, default=GATE["grid"], help="N x N modules (default: the gate's 5)")
    p.add_argument("--objects", nargs="+", choices=list(OBJECTS), default=GATE["objects"],
                   help="Table II objects (default: the gate's i ii iv)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes (default: all CPUs)")
    add_backend_options(p)
    return p


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    p = build_parser()
    args = p.parse_args(argv)
    if args.random < 0 or args.episodes < 0 or args.workers < 1 or args.grid < 2 \
            or not (math.isfinite(args.duration) and args.duration > 0):
        p.error("--random and --episodes must be >= 0, --workers >= 1, --grid >= 2, --duration > 0")
    check_backend_options(p, args)
    args.out.mkdir(parents=True, exist_ok=True)
    new = {name: getattr(args, name) for name in GATE}
    new["objects"] = list(dict.fromkeys(new["objects"]))

    def body() -> dict:
        try:
            settings = run_settings(args.out / RUN_FILE, new, given_options(p, argv))
        except ValueError as exc:
            p.error(str(exc))
        table = evaluate(*run_jobs(args.out, settings, args.workers, args.backend, args.address), settings)
        write_json_atomic(args.out / GATE_FILE, table)
        return table

    status, table = run_locked(p.prog, args.out, body, "trial and episode", args.out / TRIALS_FILE)
    if status:
        return status
    print(format_table(table))
    return 0


if __name__ == "__main__":
    sys.exit(main())
