"""Videos of the goal env as users record them, with the motion between decisions.

``OriPixelGoal-v0`` with ``render_mode="rgb_array_list"`` renders a frame every ``1 / render_fps`` s of
the episode and returns the last period's frames from each ``render()``. Gymnasium's
``gymnasium.wrappers.RecordVideo`` takes such a list but keeps only its last frame in the video (one
frame per decision); :class:`RecordPeriodVideo` is the same wrapper keeping every frame, so the video
plays the episode in real time at ``render_fps``.
"""

from __future__ import annotations

import numpy as np
from gymnasium import logger
from gymnasium.wrappers import RecordVideo


class RecordPeriodVideo(RecordVideo):
    """``gymnasium.wrappers.RecordVideo`` (same arguments; the ``moviepy`` of the ``video`` extra) recording
    every frame a ``render()`` list holds, not only its last one."""

    def _capture_frame(self):
        assert self.recording, "Cannot capture a frame, recording wasn't started."
        frames = self.env.render()
        frames = frames if isinstance(frames, list) else [frames]
        if all(isinstance(frame, np.ndarray) for frame in frames):
            self.recorded_frames += frames
        else:
            self.stop_recording()
            logger.warn(f"Recording stopped: expected render() to return numpy arrays, got {frames!r:.200}")
