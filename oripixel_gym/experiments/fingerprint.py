"""Fingerprints of the package's behaviour, to show that a change of shape changed no result.

``python -m oripixel_gym.experiments.fingerprint --out FILE.json`` runs, and hashes bit for bit:

* ``published``: ``OriPixel-v0``'s reward and info of every published set on its task, fast and
  paper physics;
* ``goal_episode``: a seeded ``OriPixelGoal-v0`` episode (fast physics, 0.25 s decisions, seeded
  random actions): observations, rewards, infos and every physics step's servo controls;
* ``hebo_journal``: a seeded 16-evaluation HEBO run (2 s trials): every journal line (in evaluation order) but
  its wall times;
* ``hardware_goal_episode``: ``OriPixelRealGoal-v0`` on the virtual Ori-Pixel (real protocol
  bytes on a pseudo-terminal) with the object's poses replayed from a fixed script instead of
  the wall-clock stream, so the episode is deterministic: observations, rewards, infos without
  timing, and every tick's commanded raw servo positions.

Two files of two versions of the code are compared with ``--compare A.json B.json``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

HARDWARE_TIMING_KEYS = ("timing", "bus_retries", "bus_retry_causes", "pose_rejected", "pose_source")


def digest(value: Any) -> str:
    """SHA-256 of ``value``'s exact content (floats by their bits)."""
    h = hashlib.sha256()

    def feed(v: Any) -> None:
        if isinstance(v, dict):
            h.update(b"{")
            for k in sorted(v, key=str):
                h.update(str(k).encode())
                feed(v[k])
            h.update(b"}")
        elif isinstance(v, (list, tuple)):
            h.update(b"[")
            for x in v:
                feed(x)
            h.update(b"]")
        elif isinstance(v, np.ndarray):
            h.update(str(v.dtype).encode() + str(v.shape).encode())
            h.update(np.ascontiguousarray(v).tobytes())
        elif isinstance(v, (bool, np.bool_)):
            h.update(b"T" if v else b"F")
        elif isinstance(v, (int, np.integer)):
            h.update(b"i" + str(int(v)).encode())
        elif isinstance(v, (float, np.floating)):
            h.update(b"f" + float(v).hex().encode())
        else:
            h.update(b"s" + str(v).encode())

    feed(value)
    return h.hexdigest()


def published_fingerprint() -> dict[str, Any]:
    import gymnasium as gym

    import oripixel_gym
    from oripixel_gym import PUBLISHED_PARAMS, PUBLISHED_TASK

    out = {}
    for physics in ("fast", "paper"):
        for (mode, label), params in PUBLISHED_PARAMS.items():
            env = gym.make("OriPixel-v0", task=PUBLISHED_TASK[label], mode=mode, physics=physics)
            env.reset(seed=0)
            _, reward, _, _, info = env.step(params)
            env.close()
            out[f"{physics}/{mode}/{label}"] = {"reward": float(reward).hex(), "v": info["v"],
                                                "info": digest(oripixel_gym.jsonable(info))}
    return out


def goal_episode_fingerprint() -> dict[str, Any]:
    import gymnasium as gym

    env = gym.make("OriPixelGoal-v0", physics="fast", decision_period=0.25, record_trajectory=True)
    rng = np.random.default_rng(11)
    obs, info = env.reset(seed=5)
    parts = {"obs": [obs], "reset_info": info, "rewards": [], "infos": [], "controls": []}
    for _ in range(8):
        action = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
        action[:8] *= 0.5
        obs, reward, terminated, truncated, info = env.step(action)
        parts["obs"].append(obs)
        parts["rewards"].append(float(reward))
        parts["controls"].append(info["trajectory"]["controls"])
        parts["infos"].append(info)
        if terminated or truncated:
            break
    env.close()
    return {name: digest(value) for name, value in parts.items()} | {
        "rewards_hex": [r.hex() for r in parts["rewards"]], "final_distance": parts["infos"][-1]["distance"]}


def hebo_fingerprint() -> dict[str, Any]:
    from baselines import optimize

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        optimize(task="x+", mode="fast", budget=16, batch=8, out=out, optimizer="hebo", seed=0, physics="fast",
                 duration=2.0, progress=False)
        lines = [json.loads(line) for line in (out / "journal.jsonl").read_text().splitlines()]
    lines.sort(key=lambda line: (line.get("i", -1), json.dumps(line, sort_keys=True)))  # workers finish in any order
    for line in lines:
        for key in ("wall_time", "elapsed", "timestamp"):
            line.pop(key, None)
    return {"journal": digest(lines), "n": len(lines), "rewards_hex": [float(r["reward"]).hex() for r in lines
                                                                        if "reward" in r]}


def hardware_goal_fingerprint() -> dict[str, Any]:
    import gymnasium as gym

    import oripixel_gym  # noqa: F401 (registers the envs)
    from oripixel_gym.core.geometry import yaw_quat
    from oripixel_gym.real.pose import PoseSample, PoseSource
    from oripixel_gym.virtual.replay import running_virtual_robot

    class ScriptedPoses(PoseSource):
        """Poses on a fixed path: the n-th pose handed out is a function of n alone."""

        def __init__(self):
            super().__init__("scripted", stale_after=1e9)
            self.n = 0
            self.handed: list[PoseSample] = []

        def _start(self) -> None:
            pass

        def _next_message(self):
            return None

        def _decode(self, message):
            raise NotImplementedError

        def _pose(self) -> PoseSample:
            n = self.n
            self.n += 1
            pos = np.array([0.12 + 0.0004 * n, 0.12 + 0.0002 * n * math.sin(0.3 * n), 0.0615])
            sample = PoseSample(time.monotonic(), pos, yaw_quat(0.002 * n))
            self.handed.append(sample)
            return sample

        def latest(self) -> PoseSample:
            return self._pose()

        def wait_fresh(self, timeout: float, since: float | None = None) -> PoseSample:
            return self._pose()

        def between(self, t0: float, t1: float) -> list[PoseSample]:
            return [s for s in self.handed if t0 <= s.t <= t1] or [self._pose()]

        def close(self) -> None:
            pass

    kw = dict(rows=3, cols=3, obj="ii", settle=0.5)
    with running_virtual_robot(start_xy=(0.12, 0.12), **kw) as (_, path, _url):
        env = gym.make("OriPixelRealGoal-v0", port=path, pose_source=ScriptedPoses(), decision_period=0.25, **kw)
        try:
            rng = np.random.default_rng(3)
            obs, reset_info = env.reset(seed=2)
            parts = {"obs": [obs], "reset_info": reset_info, "rewards": [], "infos": [], "commanded_raw": []}
            for _ in range(4):
                action = rng.uniform(-1.0, 1.0, 10).astype(np.float32)
                action[:8] *= 0.3
                obs, reward, terminated, truncated, info = env.step(action)
                hardware = info.pop("hardware")
                parts["commanded_raw"].append(np.asarray(hardware["log"]["commanded_raw"]))
                parts["obs"].append(obs)
                parts["rewards"].append(float(reward))
                parts["infos"].append({k: v for k, v in info.items() if k not in HARDWARE_TIMING_KEYS})
                if terminated or truncated:
                    break
        finally:
            env.close()
    return {name: digest(value) for name, value in parts.items()} | {
        "rewards_hex": [r.hex() for r in parts["rewards"]]}


PARTS = {"published": published_fingerprint, "goal_episode": goal_episode_fingerprint,
         "hebo_journal": hebo_fingerprint, "hardware_goal_episode": hardware_goal_fingerprint}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m oripixel_gym.experiments.fingerprint", description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, help="JSON file to write the fingerprints to")
    p.add_argument("--parts", nargs="+", choices=sorted(PARTS), default=list(PARTS))
    p.add_argument("--compare", nargs=2, type=Path, metavar=("A", "B"), help="compare two fingerprint files")
    args = p.parse_args(argv)
    if args.compare:
        a, b = (json.loads(path.read_text()) for path in args.compare)
        differ = [name for name in sorted(set(a) | set(b)) if a.get(name) != b.get(name)]
        for name in sorted(set(a) | set(b)):
            print(f"{name}: {'DIFFERENT' if name in differ else 'identical'}")
        return 1 if differ else 0
    result = {}
    for name in args.parts:
        t0 = time.perf_counter()
        result[name] = PARTS[name]()
        print(f"{name}: {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    text = json.dumps(result, indent=1, sort_keys=True)
    if args.out:
        args.out.write_text(text + "\n")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
