"""Per-episode context randomisation, MuJoCo Playground style: draw a context, write it into the model.

A *context* is what an episode is about besides the CPG: the object (footprint and mass), the
friction and the start pose. :func:`sample_context` draws one from the ranges of
:class:`~oripixel_gym.core.config.ContextRanges` with the env's reset generator (so it is reproducible
from the reset seed), and :func:`apply_context` writes it into a compiled ``MjModel`` in place (no
recompilation): the object geom's ``geom_size`` and its bounding sphere / box
(``geom_rbound``, ``geom_aabb``), the object body's ``body_mass`` and ``body_inertia``, the
``geom_friction`` of every colliding geom (plates, object, floor), then ``mj_setConst`` for the
constants derived from masses (``body_invweight0``, ``dof_invweight0``, ``stat``), so the model is
the one :func:`~oripixel_gym.sim.model.build_model` would compile for that context
(``tests/test_env_context.py`` checks it field by field and by trajectory).

The servo ranges (``servo_kp_scale_range``, ``servo_force_limit_range``, ``servo_delay_range`` and the
per-servo spreads) draw a :class:`~oripixel_gym.core.trial.ServoContext` after the seven draws above,
only when one of them is set (so they shift the reset generator's later draws, e.g. a goal's, only
then); :func:`apply_servos` writes it into the actuators' gains, force ranges and delays in place. A
drawn latency needs a model compiled with a command history (``servo_delay > 0``; the history holds
up to ``MAX_SERVO_DELAY``).

A dead module of the goal env's faults (``fault_kind`` limp) is a limp one: :meth:`ContextSimulator.apply`
sets its three servos' gains to 0 for the episode (``actuator_gainprm`` and the position term of
``actuator_biasprm``, so they exert no torque; the joints keep their damping) and puts them back at the
next apply, before anything else is written; the settle cache key then holds the limp modules too.

:class:`ContextSimulator` binds this to a :class:`~oripixel_gym.sim.simulation.SurfaceSimulator`:
its settle cache is keyed by the context as well as the start pose (friction, object size and mass
all change the settled state), and the simulator's ``obj`` and ``config`` follow the context so
module activation, scoring and the observation see it.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable

import mujoco
import numpy as np

from ..core import constants as C
from ..core.config import SERVO_RANGES, ContextRanges, SurfaceConfig
from ..core.objects import SurfaceObject
from ..core.trial import Context, ServoContext
from .model import servo_gains_and_delays
from .simulation import SettleCache, SettledState, SurfaceSimulator

N_DRAWS = 7  # uniform draws per context, always in this order: scale x, scale y, mass, friction, offset x, offset y, yaw
N_SERVO_DRAWS = len(SERVO_RANGES)  # then, only if a servo range is set, these and a seed


def _uniform(u: float, bounds: tuple[float, float] | None, nominal: float) -> float:
    if bounds is None:
        return nominal
    lo, hi = bounds
    return lo + u * (hi - lo)


def sample_context(rng: np.random.Generator, ranges: ContextRanges, nominal: Context, extent: np.ndarray) -> Context:
    """A context drawn from ``ranges`` (None: keep ``nominal``'s value) with ``rng``.

    Always takes :data:`N_DRAWS` uniforms from ``rng``, so which ranges are set does not change
    the draws of the others. The start offset is clipped onto the module centres' span
    ``extent`` (2,) [m], as ``start_noise`` is.
    """
    u = rng.random(N_DRAWS)
    obj = nominal.obj
    if ranges.object_scale_range is not None:
        obj = obj.scaled(_uniform(u[0], ranges.object_scale_range, 1.0), _uniform(u[1], ranges.object_scale_range, 1.0))
    if ranges.object_mass_range is not None:
        obj = replace(obj, mass=_uniform(u[2], ranges.object_mass_range, obj.mass))
    friction = _uniform(u[3], ranges.friction_range, nominal.friction)
    start = np.asarray(nominal.start_xy, float)
    if ranges.start_offset_range is not None:
        offset = np.array([_uniform(u[4], ranges.start_offset_range, 0.0), _uniform(u[5], ranges.start_offset_range, 0.0)])
        start = np.clip(start + offset, 0.0, extent)
    yaw = _uniform(u[6], ranges.start_yaw_range, nominal.start_yaw)
    servos = sample_servos(rng, ranges) if ranges.servo_active else None
    return Context(obj, float(friction), (float(start[0]), float(start[1])), float(yaw), servos)


def sample_servos(rng: np.random.Generator, ranges: ContextRanges) -> ServoContext:
    """The servo ranges' draw: always :data:`N_SERVO_DRAWS` uniforms (in the order of ``SERVO_RANGES``)
    and one integer, the seed of a fresh per-servo draw (used only if a spread range is set)."""
    u = rng.random(N_SERVO_DRAWS)
    seed = int(rng.integers(2**31))
    drawn = [None if bounds is None else _uniform(ui, bounds, 0.0)
             for ui, bounds in zip(u, (getattr(ranges, name) for name in SERVO_RANGES))]
    spread = ranges.servo_delay_spread_range is not None or ranges.servo_kp_spread_range is not None
    return ServoContext(1.0 if drawn[0] is None else float(drawn[0]), *drawn[1:], seed if spread else None)


def apply_servos(model: mujoco.MjModel, config: SurfaceConfig, servos: ServoContext | None) -> None:
    """Write the servos of ``config`` as ``servos`` draws them (None: as ``config`` builds them) into ``model``
    in place: gains, torque limits and latencies. A latency needs the history of a model built with one."""
    s = servos or ServoContext()
    delay = config.servo_delay if s.delay is None else s.delay
    delay_spread = config.servo_delay_spread if s.delay_spread is None else s.delay_spread
    kp_spread = config.servo_kp_spread if s.kp_spread is None else s.kp_spread
    seed = config.servo_spread_seed if s.pattern_seed is None else s.pattern_seed
    gains, delays = servo_gains_and_delays(model.nu, config.servo_kp * s.kp_scale, kp_spread, delay, delay_spread,
                                           seed)
    model.actuator_gainprm[:, 0] = gains
    model.actuator_biasprm[:, 1] = -gains
    limit = config.servo_force_limit if s.force_limit is None else s.force_limit
    model.actuator_forcelimited[:] = limit > 0.0
    model.actuator_forcerange[:] = [-limit, limit] if limit > 0.0 else [0.0, 0.0]
    if (delays > 0.0).any() and not (model.actuator_history[:, 0] > 0).all():
        raise ValueError("a servo latency needs a model built with one (servo_delay > 0)")
    if model.actuator_history[:, 0].any():
        model.actuator_delay[:] = delays


def limp_servos(modules: tuple[int, ...]) -> np.ndarray:
    """The actuator ids of the modules' servos (module m drives actuators 3 m .. 3 m + 2)."""
    return (3 * np.asarray(modules, int)[:, None] + np.arange(3)).ravel()


def colliding_geoms(model: mujoco.MjModel) -> np.ndarray:
    """Ids of the geoms that collide (the top plates, the object and the floor)."""
    return np.flatnonzero((model.geom_contype != 0) | (model.geom_conaffinity != 0))


def apply_context(model: mujoco.MjModel, data: mujoco.MjData, obj: SurfaceObject, friction: float) -> None:
    """Write ``obj``'s size and mass and the ``friction`` into ``model`` in place (``data``: scratch
    for ``mj_setConst``; reset it afterwards). ``obj`` must be of the type the model was built with, one
    that can be resized in place (:meth:`~oripixel_gym.core.objects.base.SurfaceObject.write_geom_size`:
    boxes and cylinders)."""
    geom, body = model.geom("object").id, model.body("object").id
    obj.write_geom_size(model, geom)
    model.body_mass[body] = obj.mass
    model.body_inertia[body] = obj.principal_inertia()
    model.geom_friction[colliding_geoms(model)] = [friction, C.TORSIONAL_FRICTION, C.ROLLING_FRICTION]
    mujoco.mj_setConst(model, data)
    # The compiler's statistics that depend on masses (the solver scales its tolerance by meaninertia),
    # summed in the compiler's order; meansize and extent (visualisation scales only) keep their values.
    model.stat.meanmass = sum(model.body_mass[1:].tolist()) / (model.nbody - 1)
    model.stat.meaninertia = sum(model.dof_M0.tolist()) / model.nv


class ContextSettleCache(SettleCache):
    """A :class:`SettleCache` whose keys also hold the current context (``context_key``)."""

    def __init__(self, capacity: int = 64):
        super().__init__(capacity)
        self.context_key: tuple = ()

    def get_or_compute(self, key: tuple, compute: Callable[[], SettledState]) -> SettledState:
        return super().get_or_compute(self.context_key + tuple(key), compute)

    def __getstate__(self) -> dict:
        return {**super().__getstate__(), "context_key": self.context_key}


class ContextSimulator:
    """Applies contexts to one :class:`SurfaceSimulator` (its model is changed in place).

    ``nominal``: the context of the model as compiled. :meth:`apply` writes a context into the
    model only when its physics differ from the one in place, points the settle cache at it,
    and sets the simulator's ``obj`` and ``config`` (friction) to it.
    """

    def __init__(self, sim: SurfaceSimulator, nominal: Context):
        self.sim, self.nominal = sim, nominal
        self.base_config: SurfaceConfig = sim.config
        cache = ContextSettleCache(sim.settle_cache.capacity)
        cache.context_key = nominal.physics_key()
        sim.settle_cache = cache
        self.current = nominal
        self.limp: tuple[int, ...] = ()  # the limp modules in place
        self._limp_gains = np.empty((0, 2))  # their servos' gainprm[0] and biasprm[1] before

    def apply(self, context: Context, limp: tuple[int, ...] = ()) -> None:
        """Write ``context`` into the model (see the class), with the modules ``limp`` (indices) limp."""
        model = self.sim.model
        if self.limp:
            servos = limp_servos(self.limp)
            model.actuator_gainprm[servos, 0], model.actuator_biasprm[servos, 1] = self._limp_gains.T
            self.limp = ()
        if context.physics_key() != self.current.physics_key():
            apply_context(self.sim.model, self.sim.data, context.obj, context.friction)
            if context.servos != self.current.servos:
                apply_servos(self.sim.model, self.base_config, context.servos)
        key = context.physics_key()
        if limp:
            servos = limp_servos(limp)
            self._limp_gains = np.stack([model.actuator_gainprm[servos, 0], model.actuator_biasprm[servos, 1]], axis=1)
            model.actuator_gainprm[servos, 0] = 0.0
            model.actuator_biasprm[servos, 1] = 0.0
            self.limp, key = tuple(limp), (*key, ("limp", tuple(limp)))
        self.sim.settle_cache.context_key = key
        self.sim.obj = context.obj
        if context.friction != self.sim.config.friction:
            self.sim.config = replace(self.base_config, friction=context.friction)
        self.current = context
