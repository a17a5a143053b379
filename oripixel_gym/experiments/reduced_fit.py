"""Fit the reduced model's servo response to the full model's B-joint tracking.

    python -m oripixel_gym.experiments.reduced_fit [--objects i ii iv] [--duration 5] [--skip 0.25]

Runs every published set on the task it drives here (``PUBLISHED_TASK``, its mode's weights) on each
object, full model (``physics="fast"``, ideal actuation, default starts), records every servo's
commanded target (clipped to the servo range, as MuJoCo clips it) and its B joint's angle after every
physics step, and fits :class:`~oripixel_gym.sim.reduced.ServoResponse` by least squares on one step
ahead, per mode of a module: heave (the mean of its three legs) ``y_k = a y_(k-1) + b u_k + c`` and tilt
(each leg's difference from the mean) ``y_k = a y_(k-1) + b u_k``, over all trials, the first ``--skip``
s of each left out; then ``tau = -dt / ln a``, ``gain = b / (1 - a)``, ``offset = c / (1 - a)``. Prints
the fitted response (as :data:`~oripixel_gym.sim.reduced.FITTED_RESPONSE` holds it), the response
fitted to each trial alone (how much the tracking depends on the set and the load), and per trial the
rms error of the fitted response run free from the settled angles against the full model's angles.
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from ..core.config import TRIAL_PARTS, EnvConfig
from ..core import constants as C
from ..core.controller import CPGController
from ..core.objects import OBJECTS
from ..core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from ..core.trial import TrialSettings
from ..sim.reduced import ServoResponse
from ..sim.simulation import SurfaceSimulator


def tracking(mode: str, label: str, obj: str, duration: float) -> dict[str, np.ndarray]:
    """One published set's full-model trial: the settled B-joint angles (M, 3), and per physics step the
    clipped targets (n, M, 3) and the B-joint angles after the step (n, M, 3) [rad]; and ``dt`` [s]."""
    config = EnvConfig.from_kwargs(TRIAL_PARTS, task=PUBLISHED_TASK[label], mode=mode, obj=obj, duration=duration,
                                   physics="fast")
    settings = TrialSettings.from_config(config)
    sim = SurfaceSimulator(config.surface, config.trial.obj)
    m = sim.model
    joints = m.jnt_qposadr[m.actuator_trnid[:, 0]]
    sim.reset_to_settled(settings.start_xy, settings.start_yaw, settings.settle)
    settled = sim.data.qpos[joints].copy()
    angles = []
    params = PUBLISHED_PARAMS[mode, label]
    dt = m.opt.timestep
    record = sim.run_trial(params, settings, frame_callback=lambda d: angles.append(d.qpos[joints].copy()),
                           frame_rate=1.0 / dt)
    targets = np.clip(record.controls(CPGController(params, settings.task, sim.layout, sim.obj), dt),
                      *C.SERVO_CTRL_RANGE)
    shape = (-1, sim.layout.n_modules, 3)
    return {"settled": settled.reshape(shape[1:]), "targets": targets.reshape(shape),
            "angles": np.array(angles).reshape(shape), "dt": dt}


def fit(trials: list[dict[str, np.ndarray]], skip: float) -> ServoResponse:
    """The least-squares :class:`ServoResponse` of ``trials`` (:func:`tracking`), the first ``skip`` s of each left out."""
    heave_x, heave_y, tilt_x, tilt_y = [], [], [], []
    dt = trials[0]["dt"]
    for t in trials:
        first = int(round(skip / dt))
        y = np.concatenate([t["settled"][None], t["angles"]])[first:]  # y[k] before step first + k
        u = t["targets"][first:]
        mean, u_mean = y.mean(axis=-1), u.mean(axis=-1)
        heave_x.append(np.column_stack([mean[:-1].ravel(), u_mean.ravel(), np.ones(u_mean.size)]))
        heave_y.append(mean[1:].ravel())
        tilt, u_tilt = y - mean[..., None], u - u_mean[..., None]
        tilt_x.append(np.column_stack([tilt[:-1].ravel(), u_tilt.ravel()]))
        tilt_y.append(tilt[1:].ravel())
    (a_h, b_h, c_h), *_ = np.linalg.lstsq(np.vstack(heave_x), np.concatenate(heave_y), rcond=None)
    (a_t, b_t), *_ = np.linalg.lstsq(np.vstack(tilt_x), np.concatenate(tilt_y), rcond=None)
    return ServoResponse(heave_time_constant=-dt / math.log(a_h), heave_gain=b_h / (1.0 - a_h),
                         heave_offset=c_h / (1.0 - a_h), tilt_time_constant=-dt / math.log(a_t),
                         tilt_gain=b_t / (1.0 - a_t))


def free_run_error(response: ServoResponse, trial: dict[str, np.ndarray], skip: float) -> float:
    """rms [rad] of ``response`` run from the settled angles under the trial's targets against its angles,
    after the first ``skip`` s."""
    a, b, c = response.step_maps(trial["dt"])
    y, modelled = trial["settled"], []
    for u in trial["targets"]:
        y = y @ a.T + u @ b.T + c
        modelled.append(y)
    first = int(round(skip / trial["dt"]))
    return float(np.sqrt(np.mean((np.array(modelled)[first:] - trial["angles"][first:]) ** 2)))


def response_text(r: ServoResponse) -> str:
    return (f"ServoResponse(heave_time_constant={r.heave_time_constant:.4f}, heave_gain={r.heave_gain:.4f}, "
            f"heave_offset={r.heave_offset:.4f}, tilt_time_constant={r.tilt_time_constant:.4f}, "
            f"tilt_gain={r.tilt_gain:.4f})")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m oripixel_gym.experiments.reduced_fit",
                                     description=__doc__.split("\n\n")[0], allow_abbrev=False)
    parser.add_argument("--objects", nargs="+", choices=list(OBJECTS), default=["i", "ii", "iv"],
                        help="Table II objects (default i ii iv)")
    parser.add_argument("--duration", type=float, default=C.TRIAL_DURATION, help="s of CPG per trial (default 5)")
    parser.add_argument("--skip", type=float, default=0.25, help="s left out at the start of each trial (default 0.25)")
    args = parser.parse_args(argv)
    if not (args.duration > 0 and 0 <= args.skip < args.duration):
        parser.error("--duration must be > 0 s and --skip in [0, duration) s")
    names, trials = [], []
    for obj in dict.fromkeys(args.objects):
        for mode, label in PUBLISHED_PARAMS:
            names.append(f"{mode} {label} obj {obj}")
            trials.append(tracking(mode, label, obj, args.duration))
    response = fit(trials, args.skip)
    print(f"fitted over {len(trials)} trials: {response_text(response)}")
    print(f"{'trial':18s} {'rms rad':>8s}  fitted to the trial alone")
    for name, trial in zip(names, trials):
        alone = fit([trial], args.skip)
        print(f"{name:18s} {free_run_error(response, trial, args.skip):8.4f}  {response_text(alone)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
