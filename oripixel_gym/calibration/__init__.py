"""System identification: the simulation's physical settings fitted to recorded hardware episodes.

``oripixel-calibrate`` (:mod:`.cli`) replays the servo commands of the episodes the hardware envs
record (``log_dir``) in simulation (:mod:`.replay`, from :mod:`.episodes`) and fits the settings that
matter (servo gain, torque limit and latency, friction, ...) to the recorded object poses and
read-back servo angles with CMA-ES (:mod:`.fit`), each value with an uncertainty. It writes
``calibration.json``, whose settings any env takes:
``gym.make("OriPixel-v0", **fitted_settings("runs/cal/calibration.json"))``.
Imports the simulation layer and the core, never the envs.
"""

from .fit import DEFAULT_FIT, FIT_PARAMETERS, CalibrationConfig, calibrate, fitted_settings

__all__ = ["DEFAULT_FIT", "FIT_PARAMETERS", "CalibrationConfig", "calibrate", "fitted_settings"]
