"""How well the simulated servos follow their commands, and what the published sets do, per servo model.

    python -m oripixel_gym.experiments.servo_tracking [--actuations ideal xl320] [--duration 5] [--SETTING VALUE ...]

Runs every published CPG set on the task it drives here (``PUBLISHED_TASK``, its mode's weights) for
each ``actuation`` preset (fast physics and object i unless told otherwise; any surface setting can be
given and overrides the presets, e.g. ``--servo-kp 20``), and prints per set: the object's speed and
z std (Eq. 4's metrics) and the servo tracking after the first second of CPG, over the servos whose
command moves (std above 0.01 rad): the median amplitude ratio (std of the simulated B-joint angle
over the std of its command), the rms tracking error (lag included) and the peak actuator torque
(the position loop's, damping not counted), to compare with the XL-320's stall torque, 0.39 N m.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from ..core.config import (
    ACTUATION_PRESETS,
    TRIAL_PARTS,
    XL320_STALL_TORQUE,
    EnvConfig,
    add_arguments,
    field_names,
    given_arguments,
)
from ..core.controller import CPGController
from ..core.published import PUBLISHED_PARAMS, PUBLISHED_TASK
from ..core.trial import TrialSettings, score_trial
from ..sim.simulation import SurfaceSimulator

TRANSIENT = 1.0  # s of CPG left out of the tracking figures
MOVING = 0.01  # rad: a servo whose command has a smaller std is not counted
SURFACE_OPTIONS = (*field_names("surface"), "obj", "duration", "settle")
DEFAULTS = {"physics": "fast"}


def servo_tracking(mode: str, label: str, **env_kwargs) -> dict:
    """One published set's trial: speed, z std and the tracking figures of its servos."""
    config = EnvConfig.from_kwargs(TRIAL_PARTS, task=PUBLISHED_TASK[label], mode=mode, **env_kwargs)
    settings = TrialSettings.from_config(config)
    sim = SurfaceSimulator(config.surface, config.trial.obj)
    m = sim.model
    joints = m.jnt_qposadr[m.actuator_trnid[:, 0]]
    angles, torques = [], []

    def record_step(d) -> None:
        angles.append(d.qpos[joints].copy())
        torques.append(d.actuator_force.copy())

    params = np.asarray(PUBLISHED_PARAMS[(mode, label)], float)
    dt = m.opt.timestep
    start = time.perf_counter()
    record = sim.run_trial(params, settings, frame_callback=record_step, frame_rate=1.0 / dt)
    wall = time.perf_counter() - start
    result = score_trial(settings, sim.config, params, record.trajectory, record.start_pos, record.start_quat,
                         record.active, record.problem, record.health.figures())
    commanded = record.controls(CPGController(params, settings.task, sim.layout, sim.obj), dt)
    after = slice(int(round(TRANSIENT / dt)), None)
    command, angle = commanded[after], np.array(angles)[after]
    moving = command.std(axis=0) > MOVING
    ratio = angle[:, moving].std(axis=0) / command[:, moving].std(axis=0)
    return {"mode": mode, "label": label, "task": settings.task.name, "v": result.info["v"],
            "z_std": result.info["z_std"], "healthy": result.info["healthy"],
            "amplitude_ratio": float(np.median(ratio)) if moving.any() else float("nan"),
            "rms_error": float(np.sqrt(np.mean((angle[:, moving] - command[:, moving]) ** 2))),
            "peak_torque": float(np.abs(np.array(torques)[after]).max()), "n_moving": int(moving.sum()),
            "wall": wall}


def format_table(rows: list[dict]) -> str:
    header = (f"{'actuation':10s} {'set':9s} {'task':4s} {'v mm/s':>7s} {'z std mm':>8s} {'amp ratio':>9s} "
              f"{'rms rad':>7s} {'rms deg':>7s} {'peak N m':>8s} {'x stall':>7s} {'wall s':>6s}")
    lines = [header, "-" * len(header)]
    for r in rows:
        lines.append(f"{r['actuation']:10s} {r['mode'] + '/' + r['label']:9s} {r['task']:4s} {r['v'] * 1e3:7.1f} "
                     f"{r['z_std'] * 1e3:8.2f} {r['amplitude_ratio']:9.2f} {r['rms_error']:7.3f} "
                     f"{np.degrees(r['rms_error']):7.1f} {r['peak_torque']:8.3f} "
                     f"{r['peak_torque'] / XL320_STALL_TORQUE:7.2f} {r['wall']:6.1f}"
                     + ("" if r["healthy"] else "  (unhealthy)"))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--actuations", nargs="+", choices=tuple(ACTUATION_PRESETS), default=list(ACTUATION_PRESETS),
                        help="servo models to compare (default: all)")
    add_arguments(parser.add_argument_group("surface (OriPixel-v0 settings; they override the presets)"),
                  SURFACE_OPTIONS, overrides=DEFAULTS)
    args = parser.parse_args(argv)
    env_kwargs = {**DEFAULTS, **given_arguments(args, SURFACE_OPTIONS)}
    env_kwargs.pop("actuation", None)
    rows = []
    try:
        for actuation in args.actuations:
            for mode, label in PUBLISHED_PARAMS:
                rows.append({"actuation": actuation, **servo_tracking(mode, label, actuation=actuation, **env_kwargs)})
    except ValueError as err:
        print(f"servo_tracking: {err}", file=sys.stderr)
        return 2
    print(format_table(rows))
    given = ", ".join(f"{k} {v}" for k, v in env_kwargs.items())
    print(f"(tracking after the first {TRANSIENT:g} s of CPG, servos whose command std > {MOVING} rad; {given}; "
          f"stall torque {XL320_STALL_TORQUE} N m)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
