"""A recorded hardware episode, as the calibration replays it.

The hardware envs write one ``episode_NNNN.npz`` per episode with ``log_dir`` (``OriPixelReal-v0``
and ``OriPixelRealGoal-v0``): per control tick its start time [s from tick 0's deadline] (``start``),
when its read-back was in (``end``), the leg angles commanded (``commanded_theta``, before the
servo range clamps them) and read back (``present_theta``), and the object poses streamed during the
episode (``stream_t`` [s, same clock], ``stream_pos`` [m], ``stream_quat``).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core import constants as C
from ..core.geometry import yaw_of

LOG_KEYS = ("start", "end", "commanded_theta", "present_theta", "stream_t", "stream_pos", "stream_quat")


@dataclass(frozen=True)
class RecordedEpisode:
    """One episode's commands, read-backs and poses; times [s] from tick 0's deadline."""

    name: str  # the file's path, as given
    digest: str  # sha256 of the file (a resumed calibration checks its episodes are the same)
    command_t: np.ndarray  # (n_ticks,) when each tick's command was sent
    command: np.ndarray  # (n_ticks, n_servos) leg angles [rad], clamped to the servo range
    readback_t: np.ndarray  # (n_ticks,) when each tick's read-back was in
    readback: np.ndarray  # (n_ticks, n_servos) leg angles [rad] read back
    pose_t: np.ndarray  # (n_poses,) when each pose arrived
    pose_pos: np.ndarray  # (n_poses, 3) object centre [m]
    pose_yaw: np.ndarray  # (n_poses,) object yaw [rad], unwrapped

    @property
    def n_servos(self) -> int:
        return self.command.shape[1]

    @property
    def start_xy(self) -> tuple[float, float]:
        """The first streamed pose's centre x, y [m]: where the replay settles the object."""
        return float(self.pose_pos[0, 0]), float(self.pose_pos[0, 1])

    @property
    def start_yaw(self) -> float:
        return float(self.pose_yaw[0])

    @property
    def duration(self) -> float:
        """Time [s] the replay covers: up to the last pose or read-back."""
        return float(max(self.pose_t[-1], self.readback_t[-1]))


def load_episode(path: str | Path) -> RecordedEpisode:
    """The episode of a hardware log ``path``; ``ValueError`` naming the file if it is not one."""
    path = Path(path)
    data = path.read_bytes()
    try:
        with np.load(path) as log:
            missing = [key for key in LOG_KEYS if key not in log.files]
            if missing:
                raise ValueError(f"{path} is not a hardware episode log: it lacks {missing}")
            arrays = {key: np.asarray(log[key], float) for key in LOG_KEYS}
    except (OSError, EOFError) as exc:
        raise ValueError(f"{path} is not a hardware episode log ({exc})") from exc
    n_ticks, n_poses = len(arrays["start"]), len(arrays["stream_t"])
    if n_ticks < 2 or n_poses < 2:
        raise ValueError(f"{path}: {n_ticks} ticks and {n_poses} poses; a replay needs at least 2 of each")
    keep = np.isfinite(arrays["stream_pos"]).all(axis=1) & np.isfinite(arrays["stream_quat"]).all(axis=1)
    yaw = np.unwrap([yaw_of(q) for q in arrays["stream_quat"][keep]])
    if arrays["commanded_theta"].shape != arrays["present_theta"].shape:
        raise ValueError(f"{path}: commanded_theta {arrays['commanded_theta'].shape} and present_theta "
                         f"{arrays['present_theta'].shape} differ in shape")
    return RecordedEpisode(str(path), hashlib.sha256(data).hexdigest(), arrays["start"],
                           np.clip(arrays["commanded_theta"], *C.SERVO_CTRL_RANGE), arrays["end"],
                           arrays["present_theta"], arrays["stream_t"][keep], arrays["stream_pos"][keep], yaw)


def load_episodes(paths: list[str | Path]) -> list[RecordedEpisode]:
    """The episodes of ``paths`` (files, or folders whose ``episode_*.npz`` are taken in name order)."""
    files: list[Path] = []
    for path in map(Path, paths):
        if path.is_dir():
            found = sorted(path.glob("episode_*.npz"))
            if not found:
                raise ValueError(f"{path} holds no episode_*.npz")
            files += found
        elif path.is_file():
            files.append(path)
        else:
            raise ValueError(f"{path}: no such file or folder")
    episodes = [load_episode(f) for f in files]
    servos = {e.n_servos for e in episodes}
    if len(servos) > 1:
        raise ValueError(f"the episodes drive different numbers of servos: {sorted(servos)}")
    return episodes
