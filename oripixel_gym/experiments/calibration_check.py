"""The calibration checked end to end without hardware: hidden settings, recorded episodes, recovered settings.

    python -m oripixel_gym.experiments.calibration_check [--out runs/calibration-check] [--episodes 10]
        [--held-out 3] [--duration 5] [--iterations 12] [--popsize 8] [--workers 2]

The virtual Ori-Pixel (in this process: :func:`~oripixel_gym.virtual.replay.running_virtual_robot`)
runs the simulation with hidden settings (:data:`HIDDEN`: the XL-320 with a 30 ms latency, a 0.3 N m
torque limit and friction 0.4); ``OriPixelReal-v0`` drives it through the servo protocol and the
pose stream, one published CPG set per episode, and writes its logs (``log_dir``). The calibration
(:func:`~oripixel_gym.calibration.calibrate`) is told the surface, the object and the actuation model
(xl320), not the hidden values, and fits servo gain, torque limit, latency and friction to the
first ``--episodes`` logs. Printed: hidden against recovered values with their uncertainty, the
prediction errors on the ``--held-out`` logs of the default simulation (``OriPixel-v0``'s defaults),
of the xl320 preset and of the fitted simulation, and the calibration's cost.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Sequence

import gymnasium as gym
import numpy as np
from tqdm import tqdm

from ..calibration import CalibrationConfig, calibrate
from ..calibration.episodes import load_episodes
from ..calibration.fit import replay_all
from ..core.config import EnvConfig, SurfaceConfig
from ..core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from ..virtual.replay import running_virtual_robot

HIDDEN = {"actuation": "xl320", "servo_delay": 0.03, "servo_force_limit": 0.3, "friction": 0.4}
BASE = {"actuation": "xl320", "physics": "fast"}  # what the calibration is told
FIT = ("servo_kp", "servo_force_limit", "servo_delay", "friction")
SURFACE = {"rows": 5, "cols": 5, "obj": "i"}
# The published sets in turn; each episode starts where OriPixel-v0 starts its task, shifted by these [m].
SETS = [("fast", "Y+"), ("fast", "X+"), ("fast", "Y-"), ("fast", "X-"), ("smooth", "Y+")]
OFFSETS = [(0.0, 0.0), (0.03, -0.02), (-0.02, 0.03)]


def start_of(task: str, surface: dict[str, Any], offset: tuple[float, float]) -> tuple[float, float]:
    """Where ``OriPixel-v0`` starts ``task`` on ``surface``, shifted by ``offset`` [m]."""
    start = EnvConfig.from_kwargs(task=task, **surface).start_xy()
    return float(start[0] + offset[0]), float(start[1] + offset[1])


def record_episodes(out: Path, n: int, duration: float, hidden: dict[str, Any], surface: dict[str, Any],
                    settle: float = 1.0, first: int = 0) -> list[Path]:
    """``n`` episodes of the published sets on the virtual Ori-Pixel with ``hidden`` settings, recorded by
    ``OriPixelReal-v0`` into ``out/episode_NNNN.npz`` (a fresh robot per episode, its object settled at
    the episode's start)."""
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for i in range(first, first + n):
        mode, label = SETS[i % len(SETS)]
        task = PUBLISHED_TASK[label]
        start = start_of(task, surface, OFFSETS[(i // len(SETS)) % len(OFFSETS)])
        path = out / f"episode_{i:04d}.npz"
        with running_virtual_robot(task=task, start_xy=start, settle=settle, physics="fast", **surface,
                                   **hidden) as (_, port, pose_url), tempfile.TemporaryDirectory() as log_dir:
            env = gym.make("OriPixelReal-v0", port=port, pose_source=pose_url, log_dir=log_dir, task=task, mode=mode,
                           duration=duration, settle=settle, **surface)
            try:
                env.reset()
                env.step(np.array(PUBLISHED_PARAMS[(mode, label)]))
            finally:
                env.close()
            shutil.move(next(Path(log_dir).glob("episode_*.npz")), path)
        paths.append(path)
    return paths


def prediction_errors(logs: Sequence[Path], settings: dict[str, Any], settle: float = 1.0) -> dict[str, float]:
    """Mean over ``logs`` of the replay errors of the simulation with ``settings``: final position and path
    rms [mm], final yaw [deg], read-back rms [deg]."""
    errors = replay_all(load_episodes(list(logs)), settings, settle).errors
    return {"final_mm": 1e3 * float(np.mean([e.final for e in errors])),
            "path_mm": 1e3 * float(np.mean([e.path_rms for e in errors])),
            "final_yaw_deg": float(np.degrees(np.mean([e.final_yaw for e in errors]))),
            "readback_deg": float(np.degrees(np.mean([e.readback_rms for e in errors])))}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", default="runs/calibration-check", help="folder of the logs and the calibration run")
    p.add_argument("--episodes", type=int, default=10, help="episodes the calibration fits")
    p.add_argument("--held-out", type=int, default=3, help="further episodes it predicts")
    p.add_argument("--duration", type=float, default=5.0, help="CPG time per episode [s]")
    p.add_argument("--iterations", type=int, default=12)
    p.add_argument("--popsize", type=int, default=8)
    p.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    args = p.parse_args(argv)
    out = Path(args.out)
    logs, held = out / "logs", out / "held_out"
    t = time.perf_counter()
    fit_logs = sorted(logs.glob("episode_*.npz")) or record_episodes(logs, args.episodes, args.duration, HIDDEN,
                                                                     SURFACE)
    held_logs = sorted(held.glob("episode_*.npz")) or record_episodes(held, args.held_out, args.duration, HIDDEN,
                                                                      SURFACE, first=args.episodes)
    recording = time.perf_counter() - t
    config = CalibrationConfig(tuple(map(str, fit_logs)), FIT, {**BASE, **SURFACE}, 1.0, args.iterations,
                               args.popsize)
    t, cpu = time.perf_counter(), time.process_time()
    with tqdm(unit="eval", desc="calibrate") as bar:
        def progress(done: int, total: int) -> None:
            bar.total, bar.n = total, done
            bar.refresh()
        result = calibrate(config, out / "calibration", args.workers, progress)
    wall = time.perf_counter() - t
    print(f"\nhidden against recovered ({len(fit_logs)} episodes of {args.duration:g} s; {result['uncertainty']})")
    print(f"{'setting':18s} {'hidden':>9s} {'start':>9s} {'fitted':>9s} {'+-':>8s} {'error / +-':>10s}  unit")
    truth = SurfaceConfig(**HIDDEN)
    for name, f in result["fitted"].items():
        hidden = getattr(truth, name)
        ratio = abs(f["value"] - hidden) / f["uncertainty"] if f["uncertainty"] > 0 else float("inf")
        print(f"{name:18s} {hidden:9.4g} {f['start']:9.4g} {f['value']:9.4g} {f['uncertainty']:8.2g} {ratio:10.1f}"
              f"  {f['unit']}")
    print(f"loss {result['loss']['start']:.4g} -> {result['loss']['fitted']:.4g}")
    print(f"\nprediction of the {len(held_logs)} held-out episodes (mean over them)")
    print(f"{'simulation':28s} {'final mm':>9s} {'path mm':>8s} {'final yaw deg':>13s} {'read-back deg':>13s}")
    rows = {"default (OriPixel-v0)": {**SURFACE, "physics": "fast"}, "xl320 preset": {**BASE, **SURFACE},
            "fitted": result["settings"], "hidden (the truth)": {**SURFACE, "physics": "fast", **HIDDEN}}
    for label, settings in rows.items():
        e = prediction_errors(held_logs, settings)
        print(f"{label:28s} {e['final_mm']:9.1f} {e['path_mm']:8.1f} {e['final_yaw_deg']:13.2f} "
              f"{e['readback_deg']:13.2f}")
    print(f"\ncost: recording {recording:.0f} s (real time); calibration {wall:.0f} s wall, "
          f"{result['evaluations']} evaluations of {len(fit_logs)} episodes, {args.workers} worker process(es), "
          f"{wall / result['evaluations']:.2f} s per evaluation (main process CPU {time.process_time() - cpu:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
