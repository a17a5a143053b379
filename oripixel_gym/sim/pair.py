"""Two rigid objects on one simulated surface: the physics of the two-object rung.

:class:`PairSimulator` is a :class:`~oripixel_gym.sim.simulation.SurfaceSimulator` whose model holds a
second rigid object beside the first: the same builder
(:meth:`~oripixel_gym.core.objects.base.RigidObject.build`) attached under the prefix
:data:`SECOND_PREFIX`, so the second object's body, free joint, geoms, site and pose sensors are the first
one's names with that prefix, its sensors after the first one's. Besides the plates and the floor the two
objects touch each other (the second one's geoms also collide with the first one's contact bits).
:meth:`object_pose` is the first object's (what the inherited tick loop reads at every tick);
:meth:`object_poses` and the poses a stepped period returns hold both, first object first.
"""

from __future__ import annotations

from contextlib import nullcontext

import mujoco
import numpy as np

from ..core import constants as C
from ..core.config import SurfaceConfig
from ..core.controller import REST
from ..core.geometry import LEGS_PER_MODULE, yaw_of, yaw_quat
from ..core.goal.commands import CommandSchedule
from ..core.goal.step import PeriodResult
from ..core.objects.base import OBJECT_BITS, RigidObject
from .health import ConstraintMonitor, TrialHealth, settle_problem, warning_counts, warning_problem
from .model import surface_spec
from .randomization import colliding_geoms
from .simulation import STATE_SPEC, SettledState, SurfaceSimulator, steps_per_tick

SECOND_PREFIX = "second_"
POSE_SIZE = 7  # sensor values of one object's pose: centre (3) and quaternion (4)

Start = tuple[float, float, float]  # x, y [m], yaw [rad] of an object's start


def pair_model(config: SurfaceConfig, objects: tuple[RigidObject, RigidObject]) -> mujoco.MjModel:
    """The surface with ``objects[0]`` built as in a one-object model and ``objects[1]`` attached beside it
    under :data:`SECOND_PREFIX`, colliding with the first."""
    spec = surface_spec(config, objects[0])
    second = mujoco.MjSpec()
    objects[1].build(second, config)
    spec.attach(second, frame=spec.worldbody.add_frame(), prefix=SECOND_PREFIX)
    for geom in spec.geoms:
        if geom.name.startswith(SECOND_PREFIX) and geom.contype & OBJECT_BITS["contype"]:
            geom.conaffinity |= OBJECT_BITS["contype"]
    return spec.compile()


class PairSimulator(SurfaceSimulator):
    """The compiled surface with two rigid objects (``objects``, first and second) and one ``MjData``."""

    def __init__(self, config: SurfaceConfig, objects: tuple[RigidObject, RigidObject], *,
                 _model: mujoco.MjModel | None = None, _settle_cache=None):
        if config.physics == "reduced":
            raise ValueError("physics='reduced' has no second object: use 'paper' or 'fast'")
        if len(objects) != 2 or not all(isinstance(o, RigidObject) for o in objects):
            raise ValueError(f"objects must be two rigid objects (Table II i, ii, iii, iv, vi), got {objects!r}")
        self.objects = tuple(objects)
        super().__init__(config, objects[0], _model=_model if _model is not None else pair_model(config, objects),
                         _settle_cache=_settle_cache)
        self._second_start: Start = (0.0, 0.0, 0.0)

    def clone(self) -> PairSimulator:
        return PairSimulator(self.config, self.objects, _model=self.model, _settle_cache=self.settle_cache)

    def object_poses(self) -> tuple[np.ndarray, np.ndarray]:
        """Both objects' centres (2, 3) [m] and quaternions (2, 4) from the pose sensors."""
        values = self.data.sensordata[:2 * POSE_SIZE].reshape(2, POSE_SIZE)
        return values[:, :3].copy(), values[:, 3:].copy()

    def _stepped_poses(self, sensordata: np.ndarray, qpos: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """Both objects' centres (n, 2, 3) [m] and quaternions (n, 2, 4) after each of n physics steps."""
        values = sensordata[:, :2 * POSE_SIZE].reshape(len(sensordata), 2, POSE_SIZE)
        return np.ascontiguousarray(values[:, :, :3]), np.ascontiguousarray(values[:, :, 3:])

    def _place_object(self, start_xy: tuple[float, float], start_yaw: float) -> None:
        super()._place_object(start_xy, start_yaw)
        x, y, yaw = self._second_start
        adr = self.model.jnt_qposadr[self.model.joint(SECOND_PREFIX + "object_free").id]
        self.data.qpos[adr:adr + 3] = [x, y, self.objects[1].spawn_z]
        self.data.qpos[adr + 3:adr + 7] = yaw_quat(yaw)

    def reset_to_settled(self, start_xy, start_yaw: float, settle_duration: float) -> str | None:
        raise TypeError("a PairSimulator starts from two poses: reset_pair_to_settled((first, second), settle)")

    def reset_pair_to_settled(self, starts: tuple[Start, Start], settle_duration: float,
                              friction: float | None = None) -> str | None:
        """Put the simulator in the settled state of the two objects released at ``starts`` (x, y [m], yaw
        [rad] each; computed on first use) with the sliding ``friction`` of every contact (None: the
        surface's ``friction``); returns why the settle is not healthy (naming the object), or None."""
        friction = self.config.friction if friction is None else float(friction)
        self.model.geom_friction[colliding_geoms(self.model)] = [friction, C.TORSIONAL_FRICTION, C.ROLLING_FRICTION]
        first, second = (tuple(float(v) for v in s) for s in starts)
        key = (*first, *second, float(settle_duration), friction)
        settled = self.settle_cache.get_or_compute(key, lambda: self._settle_pair(first, second, settle_duration))
        mujoco.mj_setState(self.model, self.data, settled.state, STATE_SPEC)
        mujoco.mj_forward(self.model, self.data)
        return settled.problem

    def _settle_pair(self, first: Start, second: Start, settle_duration: float) -> SettledState:
        self._second_start = second
        settled = self._settle(first[:2], first[2], settle_duration)
        pos, quat = self.object_poses()
        problem = settle_problem(pos[1], yaw_of(quat[1]), second[:2], second[2], self.objects[1].height,
                                 self.health_limits)
        if settled.problem is None and problem is not None:
            return SettledState(settled.state, f"second object: {problem}")
        return settled


class PairClosedLoop:
    """Steps one :class:`PairSimulator` a decision period at a time, each object under the commands of its own
    :class:`~oripixel_gym.core.goal.commands.CommandSchedule` (both on the physics step ``dt`` [s], one clock).

    At every control tick each schedule gives the servo targets of its object's modules: the modules whose
    plates that object's footprint covers by the command's contact ratio (the paper's rule, per object). A
    module under both objects takes the command of the object whose centre is nearer; a module under neither
    is retracted at rest. :meth:`view` is one object's side of the loop as the goal step's
    :class:`~oripixel_gym.core.goal.step.PeriodRunner` sees it (its schedule and its pose); the period itself
    runs here, for both (:meth:`run_period`).
    """

    def __init__(self, sim: PairSimulator, control_rate: float, transition: float = 0.1,
                 record_trajectory: bool = False):
        self.sim = sim
        self.dt = sim.model.opt.timestep
        self.steps_per_tick = steps_per_tick(control_rate, self.dt)
        self.tick_time = self.steps_per_tick * self.dt  # s
        self.schedules = tuple(CommandSchedule(sim.layout, self.dt, transition) for _ in sim.objects)
        self.record_trajectory = record_trajectory
        self.start_z = np.zeros(2)  # m, each object's centre height at the episode's start
        self.settle_problem: str | None = None

    def view(self, index: int) -> ObjectView:
        """Object ``index`` (0: first, 1: second) as a period runner sees it."""
        return ObjectView(self, index)

    def ticks_for(self, period: float) -> int:
        """Whole control ticks closest to ``period`` [s] (at least one)."""
        return max(1, int(round(period / self.tick_time)))

    def begin(self, settle_problem: str | None) -> None:
        """Start an episode from the simulator's current (settled) state; ``settle_problem``: why the settle is
        not healthy, or None."""
        for schedule, obj in zip(self.schedules, self.sim.objects):
            schedule.begin(obj)
        self.start_z = self.sim.object_poses()[0][:, 2].copy()
        self.settle_problem = settle_problem

    def pose(self, index: int) -> tuple[np.ndarray, float]:
        """Object ``index``'s centre (3,) [m] and yaw [rad] from the pose sensors."""
        pos, quat = self.sim.object_poses()
        return pos[index], yaw_of(quat[index])

    def run_period(self, n_ticks: int) -> tuple[PeriodResult, PeriodResult]:
        """Run ``n_ticks`` control ticks of both schedules' commands; one result per object (the health of
        either object's physics is both results' ``problem``, the first object's named first)."""
        sim, d = self.sim, self.sim.data
        per_tick, k0 = self.steps_per_tick, self.schedules[0].k
        n_steps = n_ticks * per_tick
        targets = [schedule.period_targets(n_steps) for schedule in self.schedules]
        warnings_before = warning_counts(d)
        constraints = ConstraintMonitor()
        start_pos, start_quat = sim.object_poses()
        tick_pos, tick_yaw = np.empty((2, n_ticks + 1, 3)), np.empty((2, n_ticks + 1))
        active = np.zeros((2, n_ticks, sim.layout.n_modules), bool)
        controls_log = np.empty((n_steps, LEGS_PER_MODULE * sim.layout.n_modules)) if self.record_trajectory else None
        module_xy = sim.layout.module_xy

        def tick_controls(tick: int, first: int, last: int, centre: np.ndarray, quat: np.ndarray) -> np.ndarray:
            pos, quats = sim.object_poses()
            moved = []
            for i in range(2):
                tick_pos[i, tick], tick_yaw[i, tick] = pos[i], yaw_of(quats[i])
                moved.append(targets[i].module_targets(first, last, pos[i, :2], tick_yaw[i, tick]))
            (controls, roles_first), (second, roles_second) = moved
            on_first, on_second = roles_first != REST, roles_second != REST
            to_second = on_second & ~on_first
            both = np.flatnonzero(on_first & on_second)
            if len(both):  # under both: the object whose centre is nearer
                xy = module_xy[both]
                to_second[both] = np.hypot(*(xy - pos[1, :2]).T) < np.hypot(*(xy - pos[0, :2]).T)
            controls[:, to_second] = second[:, to_second]
            active[0, tick], active[1, tick] = on_first & ~to_second, to_second
            controls = controls.reshape(last - first, -1)
            if controls_log is not None:
                controls_log[first:last] = controls
            return controls

        pos, quat = sim.run_ticks(n_steps, per_tick, tick_controls, constraints, watch_off_surface=True,
                                  steps_before=k0)
        for schedule in self.schedules:
            schedule.advance(n_steps)
        end_pos, end_quat = sim.object_poses()
        warnings = warning_problem(warnings_before, warning_counts(d))
        results, problems = [], []
        for i in range(2):
            tick_pos[i, n_ticks], tick_yaw[i, n_ticks] = end_pos[i], yaw_of(end_quat[i])
            health = TrialHealth.measure(np.vstack([start_pos[i], pos[:, i]]), np.vstack([start_quat[i], quat[:, i]]),
                                         self.start_z[i], self.dt, constraints, warnings, self.settle_problem)
            problems.append(health.problem())
            results.append((health, pos[:, i], quat[:, i]))
        problem = next((f"{name} object: {p}" for name, p in zip(("first", "second"), problems) if p), None)
        duration = n_steps * self.dt
        out = []
        for i, (health, p, q) in enumerate(results):
            trajectory = None
            if controls_log is not None:
                t0 = self.schedules[i].time - duration
                trajectory = {"t": t0 + self.dt * np.arange(1, n_steps + 1), "pos": p, "quat": q,
                              "controls": controls_log, "active": active[i]}
            out.append(PeriodResult(tick_pos[i, :, :2], tick_yaw[i], p, q, duration, active[i], problem,
                                    health.figures(), trajectory))
        return out[0], out[1]


class ObjectView:
    """One object of a :class:`PairClosedLoop` as the goal step's
    :class:`~oripixel_gym.core.goal.step.PeriodRunner` (its schedule, its pose; the loop runs the period)."""

    def __init__(self, loop: PairClosedLoop, index: int):
        self.loop, self.index = loop, index
        self.schedule = loop.schedules[index]
        self.steps_per_tick = loop.steps_per_tick

    def ticks_for(self, period: float) -> int:
        return self.loop.ticks_for(period)

    def pose(self) -> tuple[np.ndarray, float]:
        return self.loop.pose(self.index)

    def safety(self) -> nullcontext:
        return nullcontext()

    def run_period(self, n_ticks: int) -> PeriodResult:
        raise RuntimeError("a PairClosedLoop runs both objects' period at once: PairClosedLoop.run_period")
