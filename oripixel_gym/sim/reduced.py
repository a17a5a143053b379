"""The reduced model (``physics="reduced"``): the top plates alone, driven through a fitted servo response.

For pre-training and search only; results are confirmed under ``physics="fast"`` (or ``"paper"``).

The full model simulates every module's closed-chain linkage (21 DoF and 3 welds a module, 531 DoF
and 75 welds on 5 x 5). This one keeps what the object touches: each module's top plate is a free
body (the full model's plate geom, mass and contact), welded to a mocap target, with no legs. A
plate is a dynamic body, so it carries the object by friction as the full model's plates do (a
mocap plate would touch the object with zero velocity). 25 plates and the object are 156 DoF.

A physics step's controls are the same 75 servo targets [rad] as the full model's (three leg
angles per module, module ``k``'s servos ``3 k + leg``), so the envs, the closed loop and
:class:`~oripixel_gym.sim.evaluation.BatchEvaluator` run it unchanged. Every chunk of targets goes,
one physics step at a time (:class:`ResponseSteps`), through

1. the servo response (:class:`ServoResponse`): the angle the full model's B joint reaches,
   modelled as a first-order lag per mode of the module, heave (the mean of its three legs) and
   tilt (each leg's difference from that mean), each with its own time constant and gain, heave
   with an offset, from the target clipped to the servo's control range. It is fitted once to the
   full model (``physics="fast"``, ideal actuation, the published sets on objects i, ii and iv;
   :data:`FITTED_RESPONSE`, ``python -m oripixel_gym.experiments.reduced_fit``); its state, the
   modelled leg angles, is in ``MjData.userdata``, so a settled state and ``mj_getState`` carry it;
2. the symmetric Canfield pose of those leg angles (:func:`plate_poses`: the top plate is the
   mirror image of the base through the plane of the three knees, the pose of
   :func:`~oripixel_gym.core.kinematics.canfield_fk_top_pose`), the full model's plate pose to
   within 0.35 mm over a published trial;
3. each plate's mocap target, the pose ``WELD_LEAD`` s ahead along the response (the weld,
   ``WELD_SOLREF``, trails its target), then one ``mujoco.rollout`` over the chunk with the mocap poses
   as its controls (``control_spec`` ``mjSTATE_MOCAP_POS | mjSTATE_MOCAP_QUAT``;
   :meth:`ReducedSimulator.rollout_controls` gives them for any targets).

The response was fitted under the defaults it models and no others: ``physics="reduced"`` refuses
another actuation, servo setting, linkage stiffness or damping, ``plate_on_leg`` and the servo
context ranges (:mod:`oripixel_gym.core.config`). The fidelity gate against the full
model, stated before it was run, is in :mod:`oripixel_gym.experiments.reduced_gate`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from ..core import constants as C
from ..core.config import SurfaceConfig
from ..core.geometry import B_JOINT_HEIGHT, LEGS_PER_MODULE, REST_HEIGHT
from ..core.objects.base import NO_COLLISION
from .model import WELD_AT_REST_POSE, add_top_plate_geom
from .simulation import SurfaceSimulator

SERVO_STATE_SIZE = LEGS_PER_MODULE  # MjData.userdata per module: the modelled leg angles [rad]
# The weld of a plate to its target: the stiffest MuJoCo keeps stable (time constant 2 physics steps of 5 ms),
# critically damped. Its reference acceleration, -b v - k e, trails a target moving at speed v by b / k = 2 x the
# time constant (20 ms). Impedance 0.95 (the full model's welds: 0.9999) lets a plate give under the object as the
# full model's compliant legs do, and WELD_LEAD sets the target ahead of the response; both were tuned on the
# published sets only (objects i, ii, iv): with a hard weld and a 20 ms lead object iv under the smooth Y+ set ran
# 1.2 mm/s slower than in the full model, with these 0.8 mm/s.
WELD_SOLREF = (0.01, 1.0)
WELD_SOLIMP = (0.95, 0.95, 0.001, 0.5, 2.0)
WELD_LEAD = 0.03  # s
MOCAP_CONTROL = int(mujoco.mjtState.mjSTATE_MOCAP_POS | mujoco.mjtState.mjSTATE_MOCAP_QUAT)


@dataclass(frozen=True)
class ServoResponse:
    """The B-joint angles [rad] of one module's three legs under their targets u [rad]: per mode, a first-order lag.

    Heave (the legs' mean) ``tau_h y' = gain_h u + offset_h - y``; tilt (a leg's difference from the
    mean) ``tau_t y' = gain_t u - y``; the targets clipped to the servos' control range first, as
    MuJoCo clips the full model's. Between physics steps of ``dt`` the target is held (zero-order
    hold), so the response is exact at the steps for any ``dt``: ``y_k = A y_(k-1) + B u_k + c``
    (:meth:`step_maps`).
    """

    heave_time_constant: float  # s
    heave_gain: float
    heave_offset: float  # rad
    tilt_time_constant: float  # s
    tilt_gain: float

    def steady(self, targets: np.ndarray) -> np.ndarray:
        """The angles (..., 3) [rad] that targets (..., 3) [rad] held for ever reach."""
        u = np.clip(targets, *C.SERVO_CTRL_RANGE)
        mean = u.mean(axis=-1, keepdims=True)
        return self.heave_gain * mean + self.heave_offset + self.tilt_gain * (u - mean)

    def step_maps(self, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(A, B, c)`` (3, 3), (3, 3), (3,) of one step of ``dt`` [s] on a module's three angles."""
        heave = np.full((3, 3), 1.0 / 3.0)  # projection onto the legs' mean
        tilt = np.eye(3) - heave
        decay_h, decay_t = math.exp(-dt / self.heave_time_constant), math.exp(-dt / self.tilt_time_constant)
        a = decay_h * heave + decay_t * tilt
        b = (1.0 - decay_h) * self.heave_gain * heave + (1.0 - decay_t) * self.tilt_gain * tilt
        return a, b, np.full(3, (1.0 - decay_h) * self.heave_offset)

    def rate_maps(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(R_y, R_u, r)``: the angles' rate [rad/s] is ``R_y y + R_u u + r`` at angles y under targets u."""
        heave = np.full((3, 3), 1.0 / 3.0)
        tilt = np.eye(3) - heave
        th, tt = self.heave_time_constant, self.tilt_time_constant
        return (-heave / th - tilt / tt, self.heave_gain * heave / th + self.tilt_gain * tilt / tt,
                np.full(3, self.heave_offset / th))


class ResponseSteps:
    """:class:`ServoResponse` stepped at physics steps of ``dt`` [s]: from the angles before some steps and
    their targets, the angles after them and, at each step, the angles ``lead`` s ahead along the response.
    One step at a time, so a run split into chunks anywhere gives the same numbers bit for bit."""

    def __init__(self, response: ServoResponse, dt: float, lead: float):
        a, b, c = response.step_maps(dt)
        ry, ru, r = response.rate_maps()
        self.a, self.b, self.c = a.T, b.T, c  # transposed: applied to row vectors of angles
        self.lead_y, self.lead_u, self.lead_c = (np.eye(3) + lead * ry).T, (lead * ru).T, lead * r

    def run(self, angles: np.ndarray, targets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """From ``angles`` (M, 3) [rad] under ``targets`` (n, M, 3) [rad]: the angles after the steps (M, 3) and
        the lead angles (n, M, 3) [rad] of each step."""
        u = np.minimum(np.maximum(targets, C.SERVO_CTRL_RANGE[0]), C.SERVO_CTRL_RANGE[1])  # np.clip's, cheaper
        lead = np.empty(u.shape)
        for k in range(len(u)):
            angles = angles @ self.a + u[k] @ self.b + self.c
            lead[k] = angles @ self.lead_y + u[k] @ self.lead_u + self.lead_c
        return angles, lead


# Fitted by `python -m oripixel_gym.experiments.reduced_fit` (its defaults: physics="fast", ideal actuation, the five
# published sets on objects i, ii and iv, 5 s trials from the default starts, the first 0.25 s of each left out).
FITTED_RESPONSE = ServoResponse(heave_time_constant=0.2776, heave_gain=0.4517, heave_offset=0.4185,
                                tilt_time_constant=0.2174, tilt_gain=0.5352)


_HALF_SQRT3 = math.sqrt(3.0) / 2.0  # |sin| of the legs' azimuths, 120 and 240 deg


def mid_plane(theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit normal (..., 3) (upwards) and distance d (...,) [m] from O_B of the plane through the three knees of
    leg angles ``theta`` (..., 3) [rad], kinematic frame.

    The knees (:func:`~oripixel_gym.core.kinematics.knee_positions`) sit at radius
    ``rho_k = r + l cos theta_k`` and height ``z_k = l sin theta_k`` at the leg azimuths 0, 120 and 240 deg.
    """
    rho = C.JOINT_RADIUS + C.LINK_LENGTH * np.cos(theta)
    z = C.LINK_LENGTH * np.sin(theta)
    r0, r1, r2 = rho[..., 0], rho[..., 1], rho[..., 2]
    dz1, dz2 = z[..., 1] - z[..., 0], z[..., 2] - z[..., 0]
    # (knee 1 - knee 0) x (knee 2 - knee 0), written out for the three azimuths
    n = np.empty(theta.shape)
    n[..., 0] = _HALF_SQRT3 * (r1 * dz2 + r2 * dz1)
    n[..., 1] = (0.5 * r1 + r0) * dz2 - (0.5 * r2 + r0) * dz1
    n[..., 2] = _HALF_SQRT3 * (r1 * r2 + r0 * (r1 + r2))
    n /= np.sqrt((n * n).sum(axis=-1, keepdims=True))
    return n, n[..., 0] * r0 + n[..., 2] * z[..., 0]


def leg_fk(theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Top-plate centre O_R (..., 3) [m] relative to O_B and unit normal (..., 3), kinematic frame, of the
    symmetric Canfield pose with leg angles ``theta`` (..., 3) [rad].

    The knees lie in the mid-plane and the top plate is the base's mirror image through it: with the
    plane's unit normal n and distance d (:func:`mid_plane`), ``O_R = 2 d n`` and the normal
    ``2 n_z n - z``, which is :func:`~oripixel_gym.core.kinematics.canfield_fk_top_pose` of
    (H = 2 d n_z, psi = 2 acos n_z, delta = the azimuth of n).
    """
    n, d = mid_plane(theta)
    normal = 2.0 * n[..., 2:3] * n
    normal[..., 2] -= 1.0
    return 2.0 * d[..., None] * n, normal


def plate_poses(theta: np.ndarray, module_xy: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """World pose of every top plate's body origin (O_R) for leg angles ``theta`` (..., M, 3) [rad] of the modules
    centred at ``module_xy`` (M, 2) [m]: positions (..., 3 M) [m], then quaternions (..., 4 M), in ``out``
    (..., 7 M) if given.

    The mirror image turns the plate by psi about the horizontal axis ``z x n`` (:func:`leg_fk`; a
    Canfield joint does not twist it), whose quaternion is ``(n_z, -n_y, n_x, 0)`` of the mid-plane's
    unit normal n.
    """
    n, d = mid_plane(theta)
    lead, m = theta.shape[:-2], theta.shape[-2]
    out = np.empty(lead + (7 * m,)) if out is None else out
    pos = out[..., :3 * m].reshape(lead + (m, 3))
    quat = out[..., 3 * m:].reshape(lead + (m, 4))
    c, s = math.cos(C.IK_FRAME_YAW), math.sin(C.IK_FRAME_YAW)
    nx, ny = c * n[..., 0] - s * n[..., 1], s * n[..., 0] + c * n[..., 1]  # world frame
    twice_d = 2.0 * d
    pos[..., 0] = twice_d * nx + module_xy[:, 0]
    pos[..., 1] = twice_d * ny + module_xy[:, 1]
    pos[..., 2] = twice_d * n[..., 2] + B_JOINT_HEIGHT
    quat[..., 0] = n[..., 2]
    quat[..., 1] = -ny
    quat[..., 2] = nx
    quat[..., 3] = 0.0
    return out


def reduced_module_spec(config: SurfaceConfig) -> mujoco.MjSpec:
    """One module of the reduced model, centred at the origin, ready to be attached: the base (drawn only),
    the free top plate in its rest pose and the mocap target it is welded to."""
    spec = mujoco.MjSpec()
    spec.compiler.degree = False
    world = spec.worldbody
    base = world.add_body(name="base")
    base.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=np.array(C.BASE_SIZE) / 2, pos=[0, 0, C.BASE_SIZE[2] / 2],
                  mass=C.BASE_MASS, rgba=[0.3, 0.3, 0.35, 1.0], **NO_COLLISION)
    plate_pos = [0.0, 0.0, B_JOINT_HEIGHT + REST_HEIGHT]
    plate = world.add_body(name="plate", pos=plate_pos)
    plate.add_freejoint(name="plate_free")
    add_top_plate_geom(plate, config)
    world.add_body(name="plate_target", pos=plate_pos, mocap=True)
    spec.add_equality(type=mujoco.mjtEq.mjEQ_WELD, name="plate_drive", name1="plate_target", name2="plate",
                      objtype=mujoco.mjtObj.mjOBJ_BODY, solref=WELD_SOLREF, solimp=WELD_SOLIMP,
                      data=WELD_AT_REST_POSE)
    return spec


class ReducedSimulator(SurfaceSimulator):
    """:class:`~oripixel_gym.sim.simulation.SurfaceSimulator` on the reduced model: servo targets become
    the plates' mocap poses through :data:`FITTED_RESPONSE` and :func:`plate_poses`."""

    control_spec = MOCAP_CONTROL
    response: ServoResponse = FITTED_RESPONSE

    def __init__(self, config: SurfaceConfig, obj, **kwargs):
        super().__init__(config, obj, **kwargs)
        m = self.model
        names = [f"m{ix}_{iy}_" for ix, iy in self.layout.grid_index]
        mocap = [int(m.body_mocapid[m.body(p + "plate_target").id]) for p in names]
        if mocap != list(range(m.nmocap)):
            raise RuntimeError(f"the plates' mocap targets are not in module order: {mocap}")
        self._plate_joints = [m.joint(p + "plate_free").id for p in names]
        self._steps = ResponseSteps(self.response, m.opt.timestep, WELD_LEAD)

    def _hold_servos(self, angle: float) -> None:
        """Every leg at the angle ``angle`` [rad] held for ever reaches, each plate at its pose there, at rest."""
        m, d = self.model, self.data
        theta = self.response.steady(np.full((self.layout.n_modules, 3), float(angle)))
        d.userdata[:] = theta.ravel()
        pose = plate_poses(theta, self.layout.module_xy)
        d.mocap_pos[:], d.mocap_quat[:] = pose[:d.mocap_pos.size].reshape(-1, 3), pose[d.mocap_pos.size:].reshape(-1, 4)
        for k, joint in enumerate(self._plate_joints):
            adr, dof = m.jnt_qposadr[joint], m.jnt_dofadr[joint]
            d.qpos[adr:adr + 3], d.qpos[adr + 3:adr + 7] = d.mocap_pos[k], d.mocap_quat[k]
            d.qvel[dof:dof + 6] = 0.0

    def _mocap_controls(self, angles: np.ndarray, targets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """From modelled leg angles ``angles`` (M, 3) [rad] under servo targets ``targets`` (n, 3 M) [rad]: the
        mocap poses (n, 7 nmocap) of the steps and the leg angles (M, 3) after them."""
        n, n_modules = len(targets), self.layout.n_modules
        after, lead = self._steps.run(angles, targets.reshape(n, n_modules, 3))
        return plate_poses(lead, self.layout.module_xy), after

    def rollout_controls(self, targets: np.ndarray) -> np.ndarray:
        """The plates' mocap poses (n, 7 nmocap) for the servo targets (n, 3 M) [rad] from the servo response's
        state now (left as it is)."""
        return self._mocap_controls(self.data.userdata.reshape(self.layout.n_modules, 3), targets)[0]

    def _step_controls(self, controls: np.ndarray, start_state: np.ndarray, sensordata: np.ndarray,
                       states: np.ndarray | None) -> None:
        """The steps of servo targets ``controls`` (n, 3 M) [rad]: the plates' mocap poses through the servo
        response (its state in ``userdata`` advanced), then the steps."""
        d = self.data
        poses, after = self._mocap_controls(d.userdata.reshape(self.layout.n_modules, 3), controls)
        super()._step_controls(poses, start_state, sensordata, states)
        d.userdata[:] = after.ravel()
