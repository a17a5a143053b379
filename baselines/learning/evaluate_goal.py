"""``oripixel-evaluate-goal``: the hybrid agent and the two baselines on one fixed, seeded held-out set.

    oripixel-evaluate-goal --out runs/eval [--model runs/hybrid/final.zip] [--controllers hybrid open-loop scripted]
                           [--objects i ii iv] [--episodes 20] [--env NAME=VALUE ...] [--video] [--workers N]

The held-out set: Table II objects i, ii and iv (sizes and masses outside what
``oripixel-train`` draws, see the README), ``--episodes`` per object, each episode reset with
seed ``HELD_OUT_SEED + 1000 * k + episode`` for the k-th Table II object (i: 0, ii: 1, iv: 3) (friction, start offset and yaw, goal
drawn from it as :data:`HELD_OUT_ENV` says), so every controller meets the same episodes.
A controller succeeds when the env reports success (within ``success_distance`` and
``success_yaw`` of the goal over a whole decision period) or, for the open-loop controller, which
stops at its expected time, when its final pose is within both tolerances.

Writes into ``--out``: ``episodes.jsonl`` (one line per controller and episode, written as it
goes; a rerun skips what is there), ``summary.json`` and ``table.md`` (per controller and
object: success rate, final position and yaw error, time to goal, the paper's smoothness terms
z std and roll / pitch std), ``paths.png`` (object paths of the first episodes); with
``--video``, ``episode.mp4`` of the first object's first hybrid episode (``MUJOCO_GL=egl`` on a headless machine);
with ``--virtual [EPISODE]``, ``virtual.json`` / ``virtual.png``: that held-out episode of the first
object run by the hybrid agent in simulation and on the in-process virtual Ori-Pixel
(``OriPixelRealGoal-v0``, real time).
"""

from __future__ import annotations

import argparse
import functools
import json
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any, Callable

import gymnasium as gym
import numpy as np

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.core.geometry import quat_to_rpy
from oripixel_gym.core.goal_task import run_goal_episode
from oripixel_gym.core.objects import OBJECTS

from .controllers import GoalController, OpenLoopController, ScriptedController, calibrate_open_loop
from .env_settings import TRAINING_ENV, parse_env_argument
from .hybrid import HybridConfig, HybridPolicy, load_agent

CONTROLLERS = ("hybrid", "open-loop", "scripted")
HELD_OUT_OBJECTS = ("i", "ii", "iv")
HELD_OUT_SEED = 10_000  # training resets are seeded from small numbers; none reaches this range
# The held-out episodes: the training distribution's friction, start and goal ranges, on Table II objects as they are.
HELD_OUT_ENV: dict[str, Any] = {name: value for name, value in TRAINING_ENV.items()
                                if name not in ("obj", "object_scale_range", "object_mass_range")}
CONTEXT_RANGES = ("friction_range", "start_offset_range", "start_yaw_range")  # drawn per held-out episode
PATH_EPISODES = 4  # episodes per object drawn in paths.png
EPISODES_PER_JOB = 5  # episodes one worker runs before their results are written


def episode_seed(obj: str, episode: int) -> int:
    """The reset seed of held-out ``episode`` of Table II object ``obj`` (the same whatever else is evaluated)."""
    return HELD_OUT_SEED + 1000 * list(OBJECTS).index(obj) + episode


def smoothness(trajectory: list[dict[str, np.ndarray]]) -> dict[str, float]:
    """The paper's smoothness terms over a whole episode: std of the object's height [mm] and the
    mean of the std of roll and of pitch [rad]; and Eq. 4's tilt term max|roll| + max|pitch| [rad]."""
    pos = np.concatenate([t["pos"] for t in trajectory])
    rpy = quat_to_rpy(np.concatenate([t["quat"] for t in trajectory]))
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
    """One line of ``episodes.jsonl`` from an episode of :func:`~oripixel_gym.core.goal_task.run_goal_episode`."""
    info = {**result["reset_info"], **(result["infos"][-1] if result["infos"] else {})}
    reached = info["distance"] <= goal["success_distance"] and abs(info["yaw_error"]) <= goal["success_yaw"]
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
    return record


def held_out_env_kwargs(obj: str, env_overrides: dict[str, Any], **extra: Any) -> dict[str, Any]:
    """The ``OriPixelGoal-v0`` arguments of object ``obj``'s held-out episodes (``extra`` laid over them)."""
    return {**HELD_OUT_ENV, **env_overrides, "obj": obj, **extra}


def make_controller(controller: str, model_path: str | None, calibration: dict[str, float] | None,
                    decision_period: float, max_time: float = math.inf) -> GoalController | HybridPolicy:
    if controller == "scripted":
        return ScriptedController()
    if controller == "open-loop":
        return OpenLoopController(calibration["speed"], calibration["yaw_rate"], decision_period,
                                  max(1, int(min(max_time / decision_period, 10_000))))
    settings = json.loads(train_json_beside(model_path).read_text())
    return HybridPolicy(load_agent(model_path, settings["algo"]), HybridConfig(**settings["hybrid"]))


def evaluate_object(controller: str, obj: str, episodes: list[int], env_overrides: dict[str, Any],
                    model_path: str | None, calibration: dict[str, float] | None) -> list[dict[str, Any]]:
    """The given episodes of one controller on one object (one process)."""
    env = TrajectoryLog(gym.make("OriPixelGoal-v0", **held_out_env_kwargs(obj, env_overrides, record_trajectory=True)))
    goal = env.unwrapped.goal_config
    period = goal.decision_period if goal.decision_period is not None else 1.0 / float(goal.params[2])
    policy = make_controller(controller, model_path, calibration, period, goal.max_time)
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


def summarize(records: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Per controller, per object and over all objects: success rate and mean / median figures."""
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in records:
        groups.setdefault((r["controller"], r["object"]), []).append(r)
        groups.setdefault((r["controller"], "all"), []).append(r)
    summary: dict[str, dict[str, Any]] = {}
    for (controller, obj), rs in sorted(groups.items()):
        times = [r["time_to_goal_s"] for r in rs if r["time_to_goal_s"] is not None]
        row = {"episodes": len(rs), "success_rate": float(np.mean([r["success"] for r in rs])),
               "mean_final_distance_mm": float(np.mean([r["final_distance_mm"] for r in rs])),
               "median_final_distance_mm": float(np.median([r["final_distance_mm"] for r in rs])),
               "mean_final_yaw_error_deg": float(np.mean([r["final_yaw_error_deg"] for r in rs])),
               "mean_time_to_goal_s": float(np.mean(times)) if times else None,
               "left_surface": int(sum(r["object_left_surface"] for r in rs)),
               "unhealthy": int(sum(not r["healthy"] for r in rs))}
        for name in ("z_std_mm", "tilt_std_rad", "max_tilt_rad"):
            values = [r[name] for r in rs if name in r]
            row[f"mean_{name}"] = float(np.mean(values)) if values else None
        summary.setdefault(controller, {})[obj] = row
    return summary


def _fmt(value: Any, digits: int = 2) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def table_markdown(summary: dict[str, dict[str, Any]]) -> str:
    lines = ["| controller | object | episodes | success rate | mean final error [mm] | median [mm] | mean yaw error [deg] "
             "| mean time to goal [s] | z std [mm] | roll/pitch std [rad] | left surface |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for controller, objects in summary.items():
        for obj, r in objects.items():
            lines.append(f"| {controller} | {obj} | {r['episodes']} | {r['success_rate']:.2f} | "
                         f"{_fmt(r['mean_final_distance_mm'], 1)} | {_fmt(r['median_final_distance_mm'], 1)} | "
                         f"{_fmt(r['mean_final_yaw_error_deg'], 1)} | {_fmt(r['mean_time_to_goal_s'])} | "
                         f"{_fmt(r['mean_z_std_mm'])} | {_fmt(r['mean_tilt_std_rad'], 4)} | {r['left_surface']} |")
    return "\n".join(lines) + "\n"


def plot_paths(records: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    objects = sorted({r["object"] for r in records}, key=HELD_OUT_OBJECTS.index if all(
        r["object"] in HELD_OUT_OBJECTS for r in records) else str)
    controllers = [c for c in CONTROLLERS if any(r["controller"] == c for r in records)]
    fig, axes = plt.subplots(1, len(objects), figsize=(5 * len(objects), 5), squeeze=False)
    colours = dict(zip(CONTROLLERS, ("tab:blue", "tab:orange", "tab:green")))
    first = min(r["episode"] for r in records)
    for ax, obj in zip(axes[0], objects):
        for r in records:
            if r["object"] != obj or r["episode"] >= first + PATH_EPISODES:
                continue
            xy = np.array(r["path_xy"]) * 1e3
            ax.plot(xy[:, 0], xy[:, 1], color=colours[r["controller"]], lw=1.2,
                    label=r["controller"] if r["episode"] == first else None)
            ax.plot(*xy[0], "k.", ms=6)
            ax.plot(*(np.array(r["goal_xy"]) * 1e3), "rx", ms=8)
        ax.set_title(f"object {obj} (first {PATH_EPISODES} episodes; x: goal)")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
        ax.set_aspect("equal")
        ax.legend(handles=[plt.Line2D([], [], color=colours[c], label=c) for c in controllers])
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_video(path: Path, model_path: str, obj: str, seed: int, env_overrides: dict[str, Any]) -> dict[str, Any]:
    """An mp4 of one hybrid episode (one frame per decision, played at real time)."""
    import imageio.v2 as imageio

    policy = make_controller("hybrid", model_path, None, 0.0)
    env = gym.make("OriPixelGoal-v0", **held_out_env_kwargs(obj, env_overrides, render_mode="rgb_array"))
    frames = []
    obs, _ = env.reset(seed=seed)
    frames.append(env.render())
    while True:
        obs, _, terminated, truncated, info = env.step(policy(obs))
        frames.append(env.render())
        if terminated or truncated:
            break
    env.close()
    fps = 1.0 / env.unwrapped.goal_config.decision_period
    imageio.mimsave(path, frames, fps=fps, macro_block_size=1)
    return {"frames": len(frames), "fps": fps, "is_success": bool(info["is_success"]), "distance_mm": info["distance"] * 1e3}


def virtual_comparison(model_path: str, obj: str, episode: int, env_overrides: dict[str, Any],
                       out: Path) -> dict[str, Any]:
    """Held-out ``episode`` of ``obj`` with the hybrid agent in simulation and on the in-process virtual
    Ori-Pixel (the drawn friction, start and goal fixed for both; the hardware env at its 20 Hz ticks):
    ``virtual.json`` and ``virtual.png``."""
    from oripixel_gym.virtual.replay import sim_and_virtual_episode

    seed = episode_seed(obj, episode)
    kwargs = held_out_env_kwargs(obj, env_overrides)
    probe = gym.make("OriPixelGoal-v0", **kwargs)
    _, info = probe.reset(seed=seed)
    probe.close()
    context = info["context"]
    fixed = {**{k: v for k, v in kwargs.items() if k not in CONTEXT_RANGES}, "friction": context["friction"],
             "start_xy": tuple(context["start_xy"]), "start_yaw": context["start_yaw"]}
    goal = {"goal_xy": tuple(info["goal_xy"]), "goal_yaw": info["goal_yaw"]}
    period = fixed["decision_period"]
    start = time.perf_counter()
    both = sim_and_virtual_episode(make_controller("hybrid", model_path, None, period), seed, fixed, goal,
                                   max_steps=int(round(fixed["max_time"] / period)))
    wall = time.perf_counter() - start
    summary = {"object": obj, "episode": episode, "seed": seed, "goal_xy": goal["goal_xy"], "goal_yaw": goal["goal_yaw"],
               "friction": context["friction"], "wall_s": wall}
    for name, ep in both.items():
        final = ep["infos"][-1] if ep["infos"] else ep["reset_info"]
        summary[name] = {"is_success": ep["is_success"], "decisions": len(ep["infos"]),
                         "final_distance_mm": float(ep["distance"][-1] * 1e3),
                         "final_yaw_error_deg": math.degrees(abs(final["yaw_error"])), "time_s": float(ep["time"][-1]),
                         "path_xy": np.asarray(ep["object_xy"]).round(5).tolist(),
                         "path_yaw": np.asarray(ep["object_yaw"]).round(5).tolist()}
    (out / "virtual.json").write_text(json.dumps(summary, indent=2) + "\n")
    plot_virtual(summary, out / "virtual.png")
    return summary


def plot_virtual(summary: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 5))
    for name, colour in (("sim", "tab:blue"), ("virtual", "tab:red")):
        xy = np.array(summary[name]["path_xy"]) * 1e3
        label = (f"{name}: {'success' if summary[name]['is_success'] else 'no success'}, "
                 f"{summary[name]['final_distance_mm']:.1f} mm, {summary[name]['decisions']} decisions")
        ax.plot(xy[:, 0], xy[:, 1], ".-", color=colour, ms=3, label=label)
        distance = np.hypot(*(xy - np.array(summary["goal_xy"]) * 1e3).T)
        ax2.plot(np.arange(len(distance)), distance, color=colour, label=name)
    ax.plot(*(np.array(summary["goal_xy"]) * 1e3), "kx", ms=10, label="goal")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.legend(fontsize=8)
    ax.set_title(f"object {summary['object']}, held-out episode {summary['episode']}")
    ax2.set_xlabel("decision")
    ax2.set_ylabel("distance to goal [mm]")
    ax2.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def load_records(path: Path) -> list[dict[str, Any]]:
    if not path.exists():
        return []
    records = []
    for line in path.read_text().splitlines():
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            break  # a line cut by a kill: it is run again
    return records


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="oripixel-evaluate-goal", description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="results folder (reused: episodes already there are skipped)")
    p.add_argument("--model", help="a model saved by oripixel-train (final.zip or a checkpoint; train.json beside "
                                   "it or one folder up); needed for the hybrid controller")
    p.add_argument("--controllers", nargs="+", choices=CONTROLLERS, default=list(CONTROLLERS))
    p.add_argument("--objects", nargs="+", default=list(HELD_OUT_OBJECTS), choices=list(OBJECTS),
                   help="Table II objects (default: i ii iv)")
    p.add_argument("--episodes", type=int, default=20, help="episodes per object (default: 20)")
    p.add_argument("--first-episode", type=int, default=0,
                   help="index of the first episode (default 0; e.g. 100 for a validation set apart from the test set)")
    p.add_argument("--env", type=parse_env_argument, action="append", default=[], metavar="NAME=VALUE",
                   help="an OriPixelGoal-v0 argument over the held-out set's (repeatable)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes (default: all CPUs)")
    p.add_argument("--video", action="store_true", help="also write episode.mp4 of the first hybrid episode")
    p.add_argument("--virtual", type=int, nargs="?", const=0, metavar="EPISODE",
                   help="also run held-out episode EPISODE (default 0) of the first object with the hybrid agent on "
                        "the in-process virtual Ori-Pixel and in simulation: virtual.json, virtual.png")
    return p


def train_json_beside(model_path: str) -> Path:
    """The ``train.json`` of a model: in its folder or the one above (checkpoints/)."""
    for folder in (Path(model_path).parent, Path(model_path).parent.parent):
        if (folder / "train.json").exists():
            return folder / "train.json"
    raise FileNotFoundError(f"no train.json beside {model_path} or one folder up")


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.workers < 1 or args.first_episode < 0:
        parser.error("--episodes and --workers must be positive integers, --first-episode at least 0")
    if "hybrid" in args.controllers and not args.model:
        parser.error("the hybrid controller needs --model (or leave it out of --controllers)")
    model_path = None
    if args.model:
        if not Path(args.model).exists():
            parser.error(f"--model: no file {args.model}")
        model_path = str(Path(args.model).resolve())
        try:
            train_json_beside(model_path)
        except FileNotFoundError as exc:
            parser.error(f"--model: {exc}")
    env_overrides = dict(args.env)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    episodes_path = out / "episodes.jsonl"
    records = load_records(episodes_path)
    done = {(r["controller"], r["object"], r["episode"]) for r in records}
    calibrations: dict[str, dict[str, float]] = {}
    if "open-loop" in args.controllers:
        for obj in args.objects:
            nominal = held_out_env_kwargs(obj, env_overrides, **dict.fromkeys(CONTEXT_RANGES))
            make = functools.partial(gym.make, "OriPixelGoal-v0", **nominal)
            calibrations[obj] = calibrate_open_loop(make)
            print(f"open loop, object {obj}: {calibrations[obj]['speed'] * 1e3:.1f} mm/s heading straight, "
                  f"{calibrations[obj]['yaw_rate']:.3f} rad/s turning (nominal friction)", flush=True)
    episodes = range(args.first_episode, args.first_episode + args.episodes)
    jobs = []
    for controller in args.controllers:
        for obj in args.objects:
            todo = [e for e in episodes if (controller, obj, e) not in done]
            for i in range(0, len(todo), EPISODES_PER_JOB):
                jobs.append((controller, obj, todo[i:i + EPISODES_PER_JOB]))
    start = time.perf_counter()
    from tqdm import tqdm

    with ProcessPoolExecutor(max_workers=args.workers) as pool, open(episodes_path, "a") as log:
        futures = [pool.submit(evaluate_object, c, obj, eps, env_overrides, model_path if c == "hybrid" else None,
                               calibrations.get(obj)) for c, obj, eps in jobs]
        with tqdm(total=sum(len(j[2]) for j in jobs), desc="held-out episodes", unit="ep") as bar:
            for future in futures:
                for record in future.result():
                    log.write(json.dumps(record) + "\n")
                    log.flush()
                    records.append(record)
                    bar.update(1)
    wall = time.perf_counter() - start
    records = [r for r in records if r["controller"] in args.controllers and r["object"] in args.objects
               and r["episode"] in episodes]
    summary = summarize(records)
    (out / "summary.json").write_text(json.dumps({"summary": summary, "calibration": calibrations,
                                                  "held_out_env": {**HELD_OUT_ENV, **env_overrides},
                                                  "model": model_path, "wall_s": wall}, indent=2) + "\n")
    table = table_markdown(summary)
    (out / "table.md").write_text(table)
    plot_paths(records, out / "paths.png")
    print(table)
    print(f"{sum(len(j[2]) for j in jobs)} episodes run in {wall:.0f} s; {out / 'table.md'}, {out / 'paths.png'}")
    if args.video and model_path:
        first = args.objects[0]
        video = write_video(out / "episode.mp4", model_path, first, episode_seed(first, args.first_episode),
                            env_overrides)
        print(f"video: {out / 'episode.mp4'} ({video})")
    if args.virtual is not None and model_path:
        v = virtual_comparison(model_path, args.objects[0], args.virtual, env_overrides, out)
        for name in ("sim", "virtual"):
            r = v[name]
            print(f"{name}: success {r['is_success']}, final error {r['final_distance_mm']:.1f} mm / "
                  f"{r['final_yaw_error_deg']:.1f} deg after {r['decisions']} decisions")
        print(f"virtual robot comparison in {v['wall_s']:.0f} s: {out / 'virtual.json'}, {out / 'virtual.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
