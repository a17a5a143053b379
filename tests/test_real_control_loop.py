"""The control loop's schedule and tick log, on a simulated clock: deterministic and instant."""

from __future__ import annotations

import numpy as np
import pytest

from oripixel_gym.core import constants as C
from oripixel_gym.real import control_loop
from oripixel_gym.real.calibration import Calibration
from oripixel_gym.real.control_loop import ControlLoop, TickRecord, rest_command
from oripixel_gym.real.errors import PoseStreamError
from oripixel_gym.real.pose import PoseSample

CALIB = Calibration.default(1, 2)
PERIOD = 0.05  # s, 20 Hz


class Clock:
    """A monotonic clock that only moves when the loop sleeps or the bus works."""

    def __init__(self):
        self.now = 100.0

    def monotonic(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        assert seconds > 0.0
        self.now += seconds


class Bus:
    """Ideal servos; a read-back costs ``durations.get(tick, 5 ms)`` of the clock."""

    def __init__(self, clock: Clock, durations: dict[int, float]):
        self.clock, self.durations, self.reads, self.goals = clock, durations, 0, None

    def write_goals(self, raw):
        self.goals = raw

    def read_positions(self):
        self.clock.now += self.durations.get(self.reads, 0.005)
        self.reads += 1
        return self.goals


class Poses:
    def __init__(self, clock: Clock, available: bool = True):
        self.clock, self.available = clock, available

    def latest(self) -> PoseSample:
        if not self.available:
            raise PoseStreamError("no pose received from test")
        return PoseSample(self.clock.now - 0.002, np.array([0.06, 0.0, 0.09]), np.array([1.0, 0.0, 0.0, 0.0]))


@pytest.fixture
def clock(monkeypatch) -> Clock:
    clock = Clock()
    monkeypatch.setattr(control_loop, "time", clock)
    return clock


def test_ticks_follow_their_deadlines_and_a_long_tick_skips_the_missed_one(clock):
    bus = Bus(clock, durations={3: 0.12})  # tick 3 takes 2.4 periods: it ends at 0.27 s, past tick 4's period
    loop = ControlLoop(bus, Poses(clock), CALIB, rate=1.0 / PERIOD)
    log = loop.run(rest_command(2), n_ticks=10)
    assert all(isinstance(tick, TickRecord) for tick in log.ticks)
    assert [tick.index for tick in log.ticks] == [0, 1, 2, 3, 5, 6, 7, 8, 9]
    assert log.skipped == 1 and log.overruns == 2  # tick 3 overran, tick 4 was skipped
    for tick in log.ticks:
        assert tick.scheduled == pytest.approx(tick.index * PERIOD)
        assert -1e-9 <= tick.start - tick.scheduled < PERIOD  # (1e-9 s: rounding of clock differences)
    assert log.ticks[4].start == pytest.approx(0.27)  # tick 5 runs at once, 20 ms late
    assert log.ticks[0].pose_age == pytest.approx(0.002)
    arrays = log.as_arrays(CALIB)
    np.testing.assert_array_equal(arrays["tick"], [0, 1, 2, 3, 5, 6, 7, 8, 9])
    assert arrays["commanded_raw"].shape == arrays["present_raw"].shape == (9, CALIB.n_servos)
    assert arrays["active"].shape == (9, 2) and arrays["pose_pos"].shape == (9, 3)
    timing = log.summary()
    assert timing["n_ticks"] == 9 and timing["max_jitter"] == pytest.approx(0.02)
    assert timing["max_tick_duration"] == pytest.approx(0.12)


def test_skips_never_run_past_the_last_tick(clock):
    bus = Bus(clock, durations={2: 0.5})  # ten periods late near the end of a 4-tick run
    log = ControlLoop(bus, Poses(clock), CALIB, rate=1.0 / PERIOD).run(rest_command(2), n_ticks=4)
    assert [tick.index for tick in log.ticks] == [0, 1, 2]
    assert log.skipped == 1 and len(log.ticks) + log.skipped == 4


def test_the_rest_pose_runs_without_a_pose_and_logs_none(clock):
    loop = ControlLoop(Bus(clock, {}), Poses(clock, available=False), CALIB, rate=1.0 / PERIOD)
    log = loop.run(rest_command(2), n_ticks=3, require_pose=False)
    assert [tick.pose for tick in log.ticks] == [None, None, None]
    assert np.isnan(log.as_arrays(CALIB)["pose_pos"]).all() and np.isnan(log.as_arrays(CALIB)["pose_age"]).all()
    with pytest.raises(PoseStreamError, match="no pose received"):
        loop.run(rest_command(2), n_ticks=3)


class CountingBus(Bus):
    def __init__(self, clock: Clock):
        super().__init__(clock, {})
        self.writes: list[float] = []

    def write_goals(self, raw):
        self.writes.append(self.clock.now)
        super().write_goals(raw)


def test_the_rest_pose_is_held_for_the_whole_rest_time(clock):
    """One write per period, and back only ``seconds`` after the first: torque goes off after the
    surface had the whole rest time to get there (it used to return after the last write)."""
    bus = CountingBus(clock)
    loop = ControlLoop(bus, Poses(clock), CALIB, rate=1.0 / PERIOD)
    t0 = clock.now
    loop.hold_rest(2, 0.2)
    assert np.allclose(np.array(bus.writes) - t0, [0.0, 0.05, 0.10, 0.15])
    assert clock.now - t0 == pytest.approx(0.2)
    np.testing.assert_array_equal(bus.goals, CALIB.command(np.full(6, C.SETTLE_LEG_ANGLE))[0])
    bus.writes.clear()
    loop.hold_rest(2, 0.0)
    assert len(bus.writes) == 1  # even without a rest time, the rest pose is sent once
