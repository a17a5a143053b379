"""``oripixel-calibrate``: fit the simulation's physical settings to recorded hardware episodes.

    oripixel-calibrate LOG [LOG ...] --out DIR [--fit servo_kp servo_force_limit servo_delay friction]
        [--iterations 12] [--popsize 8] [--refine 5] [--seed 0] [--workers 1] [SURFACE SETTINGS ...]
    oripixel-calibrate --out DIR --resume

LOG: ``episode_NNNN.npz`` files the hardware envs write with ``log_dir``, or folders of them. The
surface settings (``--rows``, ``--cols``, ``--obj``, ``--actuation``, ...) describe the recorded surface
and the simulation the fit starts from (fast physics unless ``--physics`` says otherwise); the
fitted settings are searched from their values. The run folder is resumable (``--resume`` may
repeat an option, never change it); at the end it holds ``calibration.json``, whose ``settings``
any env takes: ``gym.make("OriPixel-v0", **oripixel_gym.calibration.fitted_settings(path))``, or
as the command-line options printed here.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from ..core.config import TRIAL_PARTS, EnvConfig, add_arguments, field_names, given_arguments, option_name
from ..run_folder.files import read_json
from ..run_folder.lock import RunLockedError
from ..run_folder.options import argument_parser, conflicts_message, given_options, option_conflicts
from .fit import DEFAULT_FIT, FIT_PARAMETERS, CalibrationConfig, calibrate

SETTING_OPTIONS = (*field_names("surface"), "obj")
DEFAULT_SETTINGS = {"physics": "fast"}
RUN_OPTIONS = ("logs", "fit", "settle", "iterations", "popsize", "seed", "step", "refine")


def build_parser() -> argparse.ArgumentParser:
    p = argument_parser(prog="oripixel-calibrate", description=__doc__.split("\n\n")[0],
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("logs", nargs="*", metavar="LOG", help="episode logs (.npz) or folders of them")
    p.add_argument("--out", required=True, help="run folder (created; resumable)")
    p.add_argument("--resume", action="store_true", help="continue the calibration in --out")
    p.add_argument("--fit", nargs="+", choices=tuple(FIT_PARAMETERS), default=list(DEFAULT_FIT),
                   help=f"settings to fit (default: {' '.join(DEFAULT_FIT)})")
    p.add_argument("--settle", type=float, default=1.0, help="settle before each replay [s] (default: 1)")
    p.add_argument("--iterations", type=int, default=12, help="CMA-ES generations (default: 12)")
    p.add_argument("--popsize", type=int, default=8, help="CMA-ES candidates per generation (default: 8)")
    p.add_argument("--seed", type=int, default=0, help="CMA-ES and bootstrap seed (default: 0)")
    p.add_argument("--step", type=float, default=0.02,
                   help="Jacobian step, as a fraction of each setting's search range (default: 0.02)")
    p.add_argument("--refine", type=int, default=5, help="Levenberg-Marquardt steps at most after CMA-ES (default: 5)")
    p.add_argument("--workers", type=int, default=1, help="processes evaluating candidates (default: 1)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_arguments(p.add_argument_group("the recorded surface and the simulation fitted (OriPixel-v0 settings)"),
                  SETTING_OPTIONS, overrides=DEFAULT_SETTINGS)
    return p


def config_of(args: argparse.Namespace) -> CalibrationConfig:
    settings = {**DEFAULT_SETTINGS, **given_arguments(args, SETTING_OPTIONS)}
    return CalibrationConfig(tuple(args.logs), tuple(args.fit), settings, args.settle, args.iterations, args.popsize,
                             args.seed, args.step, args.refine)


def resume_conflicts(given: dict[str, Any], stored: CalibrationConfig) -> list[str]:
    """Options given with ``--resume`` that change the stored run (settings compared as resolved)."""
    run = {name: getattr(stored, name) for name in RUN_OPTIONS}
    conflicts = option_conflicts({k: (tuple(v) if isinstance(v, list) else v) for k, v in given.items()
                                  if k in RUN_OPTIONS}, run)
    resolved = EnvConfig.from_kwargs(TRIAL_PARTS, **stored.settings).flat(TRIAL_PARTS)

    def same(name: str, value: Any) -> bool:
        return EnvConfig.from_kwargs(TRIAL_PARTS, **{**stored.settings, name: value}).flat(TRIAL_PARTS) == resolved

    settings = {k: v for k, v in given.items() if k in SETTING_OPTIONS}
    return conflicts + option_conflicts(settings, {k: stored.settings.get(k, resolved[k]) for k in settings}, same)


def report(result: dict[str, Any], out: str) -> str:
    lines = [f"{'setting':18s} {'start':>10s} {'fitted':>10s} {'+-':>9s}  unit", "-" * 56]
    for name, f in result["fitted"].items():
        lines.append(f"{name:18s} {f['start']:10.4g} {f['value']:10.4g} {f['uncertainty']:9.2g}  {f['unit']}")
    e0, e1 = result["errors"]["start"], result["errors"]["fitted"]
    lines += ["", f"loss {result['loss']['start']:.4g} -> {result['loss']['fitted']:.4g} "
                  f"({result['evaluations']} evaluations; uncertainty: {result['uncertainty']})",
              "mean over the episodes, start -> fitted: " + ", ".join(
                  f"{k} {e0[k]:.4g} -> {e1[k]:.4g}" for k in e0)]
    fitted_object = not isinstance(result["settings"].get("obj", ""), str)
    options = " ".join(f"{option_name(k)} {v:.6g}" if isinstance(v, float) else f"{option_name(k)} {v}"
                       for k, v in result["settings"].items() if not (k == "obj" and fitted_object))
    lines += ["", f"wrote {out}/calibration.json; use it with",
              f"  gym.make(\"OriPixel-v0\", **oripixel_gym.calibration.fitted_settings(\"{out}/calibration.json\"))",
              f"  or the options {options}" + (" (and the fitted object of its settings)" if fitted_object else "")]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser()
    args = parser.parse_args(argv)
    run_file = Path(args.out) / "run.json"
    try:
        if args.resume:
            try:
                stored = CalibrationConfig(**{k: v for k, v in read_json(run_file).items()})
            except FileNotFoundError:
                parser.error(f"--resume: {args.out} holds no calibration (no run.json)")
            given = {k: v for k, v in given_options(parser, argv).items()
                     if k not in ("out", "resume", "workers", "no_progress") and not (k == "logs" and not v)}
            conflicts = resume_conflicts(given, stored)
            if conflicts:
                parser.error(conflicts_message(args.out, conflicts))
            config = stored
        else:
            if not args.logs:
                parser.error("give the episode logs (LOG ...), or --resume")
            config = config_of(args)
            if Path(run_file).exists():
                parser.error(f"{args.out} already holds a calibration: --resume it, or choose another --out")
        if args.workers < 1:
            parser.error(f"--workers must be at least 1, got {args.workers}")
    except ValueError as exc:
        parser.error(str(exc))
    bar = None
    if not args.no_progress:
        from tqdm import tqdm
        bar = tqdm(unit="eval", desc="calibrate")

    def progress(done: int, total: int) -> None:
        bar.total = total
        bar.n = done
        bar.refresh()

    try:
        result = calibrate(config, args.out, args.workers, progress if bar is not None else None)
    except RunLockedError as exc:
        print(f"oripixel-calibrate: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"oripixel-calibrate: {exc}", file=sys.stderr)
        return 2
    finally:
        if bar is not None:
            bar.close()
    print(report(result, args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
