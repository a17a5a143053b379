"""One CPG trial on the simulated surface, at the cost of the physics engine.

The CPG is open loop in time, so every servo target of a trial is computed up front in one
vectorised IK pass over all roles and instants. Module activation is closed loop: at each control
tick (``control_rate`` Hz) the object's pose gives every module's contact ratio, and the chunk of
physics steps up to the next tick is driven with the precomputed targets of the active modules.
A chunk's targets are known when it starts, so its physics steps run in C (``mujoco.rollout``,
which records the sensors after every step) with no Python per step. The settled state of an
object start pose is computed once per simulator and reused. Every trial is checked for
simulation health (:mod:`oripixel_gym.sim.health`); a trial that went non-physical carries the
reason in :attr:`TrialRecord.problem`.
"""

from __future__ import annotations

import importlib
import threading
from collections import OrderedDict
from dataclasses import dataclass
from typing import Callable

import mujoco
import mujoco.rollout
import numpy as np

from ..core import constants as C
from ..core.config import SurfaceConfig
from ..core.controller import REST, CPGController, SurfaceLayout, module_targets
from ..core.geometry import yaw_of, yaw_quat
from ..core.metrics import Trajectory
from ..core.objects import SurfaceObject
from ..core.trial import TrialSettings, over_surface
from .health import (
    LIMITS,
    ConstraintMonitor,
    HealthLimits,
    TrialHealth,
    settle_problem,
    warning_counts,
    warning_problem,
)
from .model import build_model, hold_command_history

STATE_SPEC = mujoco.mjtState.mjSTATE_INTEGRATION
ROLLOUT_STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS  # what mujoco.rollout starts from (and records)
ROLLOUT_CONTROL = int(mujoco.mjtState.mjSTATE_CTRL)
_THREAD = threading.local()  # .rollout: each thread's mujoco.rollout.Rollout (no pool: it runs on that thread)

# The servo targets (last - first, nu) [rad] of a control tick's physics steps first .. last - 1, for the
# object at centre (3,) [m] / quat (4,) at the tick: tick_controls(tick, first, last, centre, quat).
TickControls = Callable[[int, int, int, np.ndarray, np.ndarray], np.ndarray]


def steps_per_tick(control_rate: float, dt: float) -> int:
    """Physics steps of ``dt`` [s] per control tick at ``control_rate`` [Hz] (at least one)."""
    return max(1, int(round(1.0 / (control_rate * dt))))


@dataclass
class TrialRecord:
    """What one trial produced: the object trajectory, its start pose and the activation log."""

    trajectory: Trajectory
    start_pos: np.ndarray  # (3,) m, object centre when the CPG starts
    start_quat: np.ndarray  # (4,)
    roles: np.ndarray  # (n_ticks, n_modules) role of every module at each control tick, REST if inactive
    steps_per_tick: int
    health: TrialHealth | None = None  # what the physics did (oripixel_gym.sim.health)
    limits: HealthLimits = LIMITS  # the bounds the health is judged against

    @property
    def problem(self) -> str | None:
        """Why the simulation is not healthy, or None."""
        return None if self.health is None else self.health.problem(self.limits)

    @property
    def active(self) -> np.ndarray:
        return self.roles != REST

    def controls(self, controller: CPGController, dt: float) -> np.ndarray:
        """The servo targets (n_steps, nu) [rad] applied at every physics step of the trial."""
        n_steps = len(self.trajectory.t)
        role_targets = controller.role_targets(np.arange(n_steps) * dt)
        per_tick = self.steps_per_tick
        chunks = [module_targets(role_targets[k * per_tick:(k + 1) * per_tick], roles)
                  for k, roles in enumerate(self.roles)]
        return np.concatenate(chunks).reshape(n_steps, -1)


@dataclass(frozen=True)
class SettledState:
    """A settled simulator state and, if the settle went wrong, why."""

    state: np.ndarray
    problem: str | None


class SettleCache:
    """Settled states keyed by object start pose, shared by the simulators of one model.

    Holds at most ``capacity`` start poses (the least recently used is dropped; one costs about
    32 KB and, recomputed, one settle). Pickles without its lock.
    """

    def __init__(self, capacity: int = 64):
        self.capacity = int(capacity)
        self._states: OrderedDict[tuple, SettledState] = OrderedDict()
        self._lock = threading.Lock()

    def get_or_compute(self, key: tuple, compute: Callable[[], SettledState]) -> SettledState:
        """The state stored under ``key``; computed (once, other threads wait) on first use."""
        with self._lock:
            if key in self._states:
                self._states.move_to_end(key)
            else:
                self._states[key] = compute()
                while len(self._states) > self.capacity:
                    self._states.popitem(last=False)
            return self._states[key]

    def __len__(self) -> int:
        return len(self._states)

    def __getstate__(self) -> dict:
        return {"capacity": self.capacity, "_states": self._states}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._lock = threading.Lock()


def simulator_for(obj: SurfaceObject) -> type[SurfaceSimulator]:
    """The simulator class ``obj.simulator`` names (``"module:Class"``, a :class:`SurfaceSimulator` or a subclass)."""
    module, _, name = obj.simulator.partition(":")
    cls = getattr(importlib.import_module(module), name, None)
    if not (isinstance(cls, type) and issubclass(cls, SurfaceSimulator)):
        raise TypeError(f"{type(obj).__name__}.simulator = {obj.simulator!r} names no SurfaceSimulator class")
    return cls


class SurfaceSimulator:
    """The compiled surface with one ``MjData``; :meth:`clone` gives another one on the same model.

    ``SurfaceSimulator(config, obj)`` is the simulator the object names,
    :attr:`~oripixel_gym.core.objects.base.SurfaceObject.simulator` (:func:`simulator_for`): this class for a rigid
    object, :class:`~oripixel_gym.sim.deformables.ClothSimulator` for a cloth (pose and activation
    from its vertices); under ``physics="reduced"`` :class:`~oripixel_gym.sim.reduced.ReducedSimulator`.
    """

    def __new__(cls, config: SurfaceConfig | None = None, obj: SurfaceObject | None = None, **kwargs):
        if cls is SurfaceSimulator and obj is not None:  # None: unpickling
            cls = simulator_for(obj)
            if config.physics == "reduced":  # a rigid object (a cloth needs physics="fast")
                cls = getattr(importlib.import_module(".reduced", __package__), "ReducedSimulator")
        return super().__new__(cls)

    def __init__(self, config: SurfaceConfig, obj: SurfaceObject, *, _model: mujoco.MjModel | None = None,
                 _settle_cache: SettleCache | None = None):
        self.config, self.obj = config, obj
        self.model = _model if _model is not None else build_model(config, obj)
        self.data = mujoco.MjData(self.model)
        self.settle_cache = _settle_cache if _settle_cache is not None else SettleCache()
        self.layout = SurfaceLayout.from_config(config)

    def clone(self) -> "SurfaceSimulator":
        """A simulator sharing this one's model and settle cache, with its own ``MjData``."""
        return SurfaceSimulator(self.config, self.obj, _model=self.model, _settle_cache=self.settle_cache)

    # --- the object: the hooks a simulator of another object type overrides ------------------------
    health_limits: HealthLimits = LIMITS

    def object_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Object centre (3,) [m] and orientation quaternion (4,) from the pose sensors."""
        return self.data.sensordata[:3].copy(), self.data.sensordata[3:7].copy()

    records_qpos = False  # whether :meth:`_stepped_poses` needs every step's qpos (else the sensors suffice)

    def _stepped_poses(self, sensordata: np.ndarray, qpos: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """The object's centre (n, 3) [m] and quaternion (n, 4) from the sensor values (n, nsensordata)
        and, with :attr:`records_qpos`, the qpos (n, nq) recorded after each of n physics steps."""
        return np.ascontiguousarray(sensordata[:, :3]), np.ascontiguousarray(sensordata[:, 3:7])

    def _place_object(self, start_xy: tuple[float, float], start_yaw: float) -> None:
        """Release the object above the rest-pose plates at ``start_xy`` [m], turned by ``start_yaw`` [rad]."""
        adr = self.model.jnt_qposadr[self.model.joint("object_free").id]
        self.data.qpos[adr:adr + 3] = [start_xy[0], start_xy[1], self.obj.spawn_z]
        self.data.qpos[adr + 3:adr + 7] = yaw_quat(start_yaw)

    def module_roles(self, controller: CPGController, settings: TrialSettings, centre: np.ndarray,
                     quat: np.ndarray) -> np.ndarray:
        """Role of every module (REST if inactive) for the object at ``centre`` / ``quat``."""
        return controller.module_roles(centre[:2], yaw_of(quat))

    # --- the servos: the hooks a simulator of another surface model overrides ---------------------
    control_spec: int = ROLLOUT_CONTROL  # what a physics step's controls are (mjtState bits of mjSTATE_USER)

    def _hold_servos(self, angle: float) -> None:
        """Command every servo to ``angle`` [rad], as if it had been commanded for ever."""
        self.data.ctrl[:] = angle
        hold_command_history(self.model, self.data, angle)

    def rollout_controls(self, targets: np.ndarray) -> np.ndarray:
        """The controls (:attr:`control_spec`, (n, ncontrol)) ``mujoco.rollout`` steps this model with for the
        servo targets ``targets`` (n, nu) [rad] from the state now (left as it is): the targets themselves."""
        return targets

    # --- settling --------------------------------------------------------------------------------
    def _settle(self, start_xy: tuple[float, float], start_yaw: float, settle_duration: float) -> SettledState:
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        warnings_before = warning_counts(d)
        self._place_object(start_xy, start_yaw)
        self._hold_servos(C.SETTLE_LEG_ANGLE)
        n_steps = int(round(settle_duration / m.opt.timestep))
        if n_steps:
            mujoco.mj_step(m, d, nstep=n_steps)
        else:
            mujoco.mj_forward(m, d)
        state = np.empty(mujoco.mj_stateSize(m, STATE_SPEC))
        mujoco.mj_getState(m, d, state, STATE_SPEC)
        pos, quat = self.object_pose()
        problem = warning_problem(warnings_before, warning_counts(d)) or settle_problem(
            pos, yaw_of(quat), start_xy, start_yaw, self.obj.height, self.health_limits)
        return SettledState(state, problem)

    def reset_to_settled(self, start_xy, start_yaw: float, settle_duration: float) -> str | None:
        """Put the simulator in the settled state of this start pose (computed on first use).

        Returns why the settle is not healthy, or None.
        """
        key = (float(start_xy[0]), float(start_xy[1]), float(start_yaw), float(settle_duration))
        settled = self.settle_cache.get_or_compute(key, lambda: self._settle(start_xy, start_yaw, settle_duration))
        mujoco.mj_setState(self.model, self.data, settled.state, STATE_SPEC)
        mujoco.mj_forward(self.model, self.data)
        return settled.problem

    # --- stepping --------------------------------------------------------------------------------
    def run_ticks(self, n_steps: int, per_tick: int, tick_controls: TickControls, constraints: ConstraintMonitor,
                  *, watch_off_surface: bool = False,
                  frame_callback: Callable[[mujoco.MjData], None] | None = None, frame_rate: float = 30.0,
                  steps_before: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """``n_steps`` physics steps in control ticks of ``per_tick`` steps (the last one may be short).

        At every tick: the object's pose (:meth:`object_pose`), the constraints read (taken into
        ``constraints`` for the ticks the object was over the surface, a fall off it being physics,
        unless ``watch_off_surface``), and ``tick_controls`` gives the servo targets of the tick's
        steps; then the steps (:meth:`_step_controls`) and, every ``1 / frame_rate`` s of the episode
        (``steps_before``: its physics steps before these), ``frame_callback(data)`` after the step
        that ends a frame.
        Returns the object's centre (n_steps, 3) [m] and quaternion (n_steps, 4) after every step.
        """
        m, d = self.model, self.data
        steps_per_frame = max(1, int(round(1.0 / (frame_rate * m.opt.timestep))))
        sensordata = np.empty((n_steps, m.nsensordata))
        start_state = np.empty((1, mujoco.mj_stateSize(m, ROLLOUT_STATE)))
        states = np.empty((n_steps, start_state.shape[1])) if self.records_qpos else None
        tick_centres, readings = [], []
        for tick, first in enumerate(range(0, n_steps, per_tick)):
            last = min(first + per_tick, n_steps)
            centre, q = self.object_pose()
            tick_centres.append(centre)
            readings.append(ConstraintMonitor.read(d))
            controls = tick_controls(tick, first, last, centre, q)
            start = first
            while start < last:
                end = last
                if frame_callback is not None:  # up to the step that ends the next frame
                    end = min(last, start + (-(steps_before + start)) % steps_per_frame + 1)
                self._step_controls(controls[start - first:end - first], start_state, sensordata[start:end],
                                    None if states is None else states[start:end])
                if frame_callback is not None and (steps_before + end - 1) % steps_per_frame == 0:
                    frame_callback(d)
                start = end
        watched = [True] * len(readings) if watch_off_surface else over_surface(self.config, np.array(tick_centres))
        for reading, over in zip(readings, watched):
            if over:
                constraints.fold(reading)
        return self._stepped_poses(sensordata, None if states is None else states[:, 1:1 + m.nq])

    def _step_controls(self, controls: np.ndarray, start_state: np.ndarray, sensordata: np.ndarray,
                       states: np.ndarray | None) -> None:
        """``len(controls)`` physics steps, the controls (:attr:`control_spec`) ``controls[i]`` at step i, in one
        ``mujoco.rollout`` on this thread (the GIL released); writes the sensor values (and, given ``states``, the
        ``mjSTATE_FULLPHYSICS`` state) after every step into ``sensordata`` (``states``), the state it
        starts from into ``start_state`` (1, nstate).

        The rollout clears MuJoCo's warning counters and stops stepping at a warning: the counters
        are put back, and steps that raised one are stepped again from where they began, one
        ``mj_step`` at a time, as the physics did it (an automatic reset included).
        """
        m, d = self.model, self.data
        mujoco.mj_getState(m, d, start_state[0], ROLLOUT_STATE)
        warmstart = d.qacc_warmstart.copy()
        warnings = d.warning.number.copy()
        n = len(controls)
        rollout = getattr(_THREAD, "rollout", None)
        if rollout is None:
            rollout = _THREAD.rollout = mujoco.rollout.Rollout(nthread=0)
        rollout.rollout([m], [d], start_state, controls, control_spec=self.control_spec, skip_checks=True, nstep=n,
                        initial_warmstart=warmstart, state=states, sensordata=sensordata)
        raised = np.count_nonzero(d.warning.number)
        d.warning.number[:] = warnings
        if raised:
            mujoco.mj_setState(m, d, start_state[0], ROLLOUT_STATE)
            d.qacc_warmstart[:] = warmstart
            for i in range(n):
                mujoco.mj_setState(m, d, controls[i], self.control_spec)
                mujoco.mj_step(m, d)
                sensordata[i] = d.sensordata
                if states is not None:
                    mujoco.mj_getState(m, d, states[i], ROLLOUT_STATE)

    # --- one trial -------------------------------------------------------------------------------
    def run_trial(
        self,
        params: np.ndarray,
        settings: TrialSettings,
        frame_callback: Callable[[mujoco.MjData], None] | None = None,
        frame_rate: float = 30.0,
    ) -> TrialRecord:
        """Settle (cached), then run ``settings.duration`` s of the CPG ``params`` under the task's
        motion plan (:meth:`run_ticks`, the activation of :meth:`module_roles` at every tick).

        ``frame_callback(data)`` is called at ``frame_rate`` Hz (for video) if given.
        """
        m, d = self.model, self.data
        settle_problem_found = self.reset_to_settled(settings.start_xy, settings.start_yaw, settings.settle)
        warnings_before = warning_counts(d)
        constraints = ConstraintMonitor()
        dt = m.opt.timestep
        n_steps = int(round(settings.duration / dt))
        per_tick = steps_per_tick(settings.control_rate, dt)
        t = np.arange(n_steps) * dt
        controller = CPGController(params, settings.task, self.layout, self.obj)
        role_targets = controller.role_targets(t)  # (n_steps, n_roles, 3)
        roles_log = np.empty(((n_steps + per_tick - 1) // per_tick, self.layout.n_modules), np.int8)

        def tick_controls(tick: int, first: int, last: int, centre: np.ndarray, q: np.ndarray) -> np.ndarray:
            roles = self.module_roles(controller, settings, centre, q)
            roles_log[tick] = roles
            return module_targets(role_targets[first:last], roles).reshape(last - first, -1)

        start_pos, start_quat = self.object_pose()
        pos, quat = self.run_ticks(n_steps, per_tick, tick_controls, constraints, frame_callback=frame_callback,
                                   frame_rate=frame_rate)
        on = over_surface(self.config, pos)
        until = len(pos) if on.all() else int(np.argmin(on))  # the object's motion until it left the surface
        health = TrialHealth.measure(pos[:until], quat[:until], start_pos[2], dt, constraints,
                                     warning_problem(warnings_before, warning_counts(d)), settle_problem_found)
        return TrialRecord(Trajectory(t + dt, pos, quat), start_pos, start_quat, roles_log, per_tick, health,
                           self.health_limits)
