"""The virtual Ori-Pixel: 75 XL-320s on a pseudo-terminal driving the MuJoCo model in real time.

``oripixel-virtual-robot`` (or ``python -m oripixel_gym.virtual.robot``) opens a
pseudo-terminal, prints ``PTY <path>`` and answers on it as the servos of the calibration
(protocol 2.0, see :mod:`.virtual_servos`). Goal positions go through the calibration (raw ->
servo map angle -> IK leg angle) into the position servos of the ``OriPixel-v0`` model, which is
stepped against the wall clock; present positions come back from the B joints. The object's pose
is published as JSON over UDP (``--pose-to``, default 127.0.0.1:51001) at ``--pose-rate`` Hz.
The object starts settled at the start pose ``OriPixel-v0`` uses for ``--task``.

Every ``--report-every`` seconds it prints the real-time factor (simulated / wall time) and the
stepping load (share of wall time spent in ``mj_step``). When the model cannot keep up, the
simulation runs slower than real time (the lag beyond 50 ms is dropped and reported); use the
lighter options: ``--rows 3 --cols 3 --obj ii`` (3 x 3 grid, 200 mm plate) or ``--timestep 1e-3``.
``--benchmark S`` steps unthrottled for S simulated seconds, prints the achievable real-time
factor and exits.

Faults (see :func:`.virtual_servos.parse_fault`; T counts from the servo's first torque-on):
``--silent ID[@T]``, ``--corrupt ID[@T]`` with ``--corrupt-probability P``,
``--hw-error ID[:BITS][@T]`` (bits of Hardware Error Status: 1 overload, 2 overheating,
4 input voltage).
"""

from __future__ import annotations

import argparse
import json
import math
import numbers
import signal
import socket
import sys
import threading
import time

import mujoco
import numpy as np

from ..core import constants as C
from ..core.config import TRIAL_PARTS, EnvConfig, add_arguments, field_names, given_arguments
from ..core.trial import TrialSettings
from ..real import xl320
from ..real.calibration import Calibration, resolve_calibration
from ..sim.simulation import SurfaceSimulator
from .servos import Faults, PtyServer, ServoArray

CHUNK_TIME = 0.005  # s of simulation per mj_step call between servo updates (200 Hz)
MAX_LAG = 0.05  # s the simulation may fall behind the wall clock before the lag is dropped
MAX_POSE_RATE = 1.0 / CHUNK_TIME  # Hz: at most one pose per chunk of simulation


def check_positive(name: str, value: float, unit: str, high: float = math.inf) -> float:
    """``value`` if it is a number in (0, ``high``]; else ``ValueError`` naming ``name`` and that range."""
    if isinstance(value, bool) or not (isinstance(value, numbers.Real) and math.isfinite(value) and 0.0 < value <= high):
        upper = f"{high:g}]" if math.isfinite(high) else "inf)"
        raise ValueError(f"{name} = {value!r} {unit} is outside its valid range (0, {upper} {unit}")
    return float(value)


def check_pose_rate(rate: float) -> float:
    """The pose rate [Hz] if it is one the robot can publish: in (0, :data:`MAX_POSE_RATE`]."""
    return check_positive("pose_rate", rate, "Hz", MAX_POSE_RATE)


def _positive_option(name: str, unit: str, high: float = math.inf):
    """An argparse type: a number in (0, ``high``] (see :func:`check_positive`), else an error."""
    def parse(text: str) -> float:
        try:
            return check_positive(name, float(text), unit, high)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    parse.__name__ = name  # argparse names the type in some errors
    return parse


class VirtualOriPixel:
    """The simulated surface behind a :class:`ServoArray`, stepped in real time.

    Args:
        calibration: servo map (defaults to the default calibration of the grid).
        faults: injected bus faults.
        pose_to: (host, port) the object's pose is sent to, or None.
        pose_rate: poses per second [Hz] (of simulated time), in (0, :data:`MAX_POSE_RATE`].
        env_kwargs: ``OriPixel-v0`` arguments: ``task``, ``obj``, ``start_xy``, ``start_yaw``,
            ``settle``, ``rows``, ``cols``, ``timestep`` and the other physics arguments.
    """

    def __init__(self, calibration: Calibration | None = None, faults: Faults | None = None,
                 pose_to: tuple[str, int] | None = ("127.0.0.1", 51001), pose_rate: float = 100.0,
                 seed: int = 0, **env_kwargs):
        self.pose_to, self.pose_rate = pose_to, check_pose_rate(pose_rate)
        env_config = EnvConfig.from_kwargs(TRIAL_PARTS, **env_kwargs)
        self.config, self.obj = env_config.surface, env_config.trial.obj
        if self.config.physics == "reduced":
            raise ValueError("physics='reduced' has no servo joints to read back: the virtual Ori-Pixel runs "
                             "physics 'paper' or 'fast'")
        self.settings = TrialSettings.from_config(env_config)
        self.calibration = resolve_calibration(calibration, self.config.rows, self.config.cols)
        self.ids = [int(i) for i in self.calibration.ids]
        self.servos = ServoArray(self.ids, faults, seed=seed)  # checks the faults' ids before the slow part
        self.sim = SurfaceSimulator(self.config, self.obj)
        self.sim.reset_to_settled(self.settings.start_xy, self.settings.start_yaw, self.settings.settle)
        m = self.sim.model
        self._joint_qpos = m.jnt_qposadr[m.actuator_trnid[:, 0]]
        self._kp = m.actuator_gainprm[:, 0].copy()
        self._kv = m.actuator_biasprm[:, 2].copy()
        self._update_present()
        goal, _ = self.calibration.command(self.sim.data.qpos[self._joint_qpos])
        for sid, value in zip(self.ids, goal):
            self.servos.servos[sid].set(xl320.GOAL_POSITION, int(value))
        self._apply_torque(np.zeros(len(self.ids), bool))  # servos power up limp
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM) if pose_to else None
        self.server: PtyServer | None = None
        self.sim_time = 0.0
        self.poses_sent = 0

    # --- servo <-> model --------------------------------------------------------------------------
    def _apply_torque(self, torque: np.ndarray) -> None:
        m = self.sim.model
        m.actuator_gainprm[:, 0] = np.where(torque, self._kp, 0.0)
        m.actuator_biasprm[:, 1] = np.where(torque, -self._kp, 0.0)
        m.actuator_biasprm[:, 2] = np.where(torque, self._kv, 0.0)

    def _apply_goals(self) -> None:
        goal, torque = self.servos.goals(self.ids)
        self._apply_torque(torque)
        self.sim.data.ctrl[:] = np.clip(self.calibration.raw_to_theta(goal), *C.SERVO_CTRL_RANGE)

    def _update_present(self) -> None:
        theta = self.sim.data.qpos[self._joint_qpos]
        self.servos.set_present(self.ids, self.calibration.theta_to_raw(theta))

    def _publish_pose(self) -> None:
        pos, quat = self.sim.object_pose()
        message = {"t": time.time(), "sim_t": self.sim_time, "seq": self.poses_sent,
                   "pos": pos.tolist(), "quat": quat.tolist()}
        try:
            self._sock.sendto(json.dumps(message).encode(), self.pose_to)
        except OSError:  # nobody listening yet
            pass
        self.poses_sent += 1

    # --- running ----------------------------------------------------------------------------------
    def open(self) -> str:
        """Start serving the servos on a new pseudo-terminal; returns its path."""
        self.server = PtyServer(self.servos)
        return self.server.path

    def run(self, stop: threading.Event, duration: float | None = None, report_every: float = 2.0,
            report=print) -> None:
        """Step in real time until ``stop`` is set (or ``duration`` [s] of wall time)."""
        m, d = self.sim.model, self.sim.data
        dt = m.opt.timestep
        chunk = max(1, int(round(CHUNK_TIME / dt)))
        pose_every = 1.0 / self.pose_rate if self._sock else math.inf
        next_pose = self.sim_time
        wall0 = time.monotonic()
        sim0 = self.sim_time
        window = (wall0, self.sim_time, 0.0)  # wall, sim, stepping time at the window start
        stepping = 0.0
        dropped = 0.0
        while not stop.is_set():
            now = time.monotonic()
            if duration is not None and now - wall0 >= duration:
                break
            behind = (now - wall0) - (self.sim_time - sim0) - dropped
            if behind > MAX_LAG:
                dropped += behind - MAX_LAG
                behind = MAX_LAG
            if behind < chunk * dt:
                time.sleep(chunk * dt - behind)
                continue
            self._apply_goals()
            t = time.perf_counter()
            mujoco.mj_step(m, d, nstep=chunk)
            stepping += time.perf_counter() - t
            self.sim_time += chunk * dt
            self._update_present()
            if self.sim_time >= next_pose:
                self._publish_pose()
                next_pose += pose_every
            if now - window[0] >= report_every:
                wall = now - window[0]
                report(f"RTF {(self.sim_time - window[1]) / wall:.3f} load {(stepping - window[2]) / wall:.3f} "
                       f"sim_t {self.sim_time:.2f} s dropped {dropped:.3f} s", flush=True)
                window = (now, self.sim_time, stepping)

    def benchmark(self, sim_seconds: float) -> float:
        """Real-time factor of unthrottled stepping (servo updates included) over ``sim_seconds``."""
        m, d = self.sim.model, self.sim.data
        with self.servos.lock:  # torque on, holding the settled pose, as after the env's reset
            for servo in self.servos.servos.values():
                servo.set(xl320.TORQUE_ENABLE, 1)
        chunk = max(1, int(round(CHUNK_TIME / m.opt.timestep)))
        n_chunks = max(1, int(round(sim_seconds / (chunk * m.opt.timestep))))
        t = time.perf_counter()
        for _ in range(n_chunks):
            self._apply_goals()
            mujoco.mj_step(m, d, nstep=chunk)
            self._update_present()
        return n_chunks * chunk * m.opt.timestep / (time.perf_counter() - t)

    def close(self) -> None:
        if self.server is not None:
            self.server.close()
            self.server = None
        if self._sock is not None:
            self._sock.close()
            self._sock = None


def _host_port(text: str) -> tuple[str, int]:
    host, _, port = text.rpartition(":")
    if not host or not port.isdigit() or not 1 <= int(port) <= 65535:
        raise argparse.ArgumentTypeError(f"expected HOST:PORT with PORT in [1, 65535], got {text!r}")
    return host, int(port)


# OriPixel-v0 settings of the simulated surface and object: options, defaults and ranges from
# oripixel_gym.core.config (the same as OriPixel-v0's and the env's).
# Every surface setting (physics preset included) and where the object starts.
ENV_OPTIONS = (*field_names("surface"), "obj", "task", "start_xy", "start_yaw", "settle")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="oripixel-virtual-robot", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    add_arguments(p.add_argument_group("simulated surface and object (OriPixel-v0 settings; the object starts "
                                       "settled where an OriPixel-v0 episode of --task starts)"), ENV_OPTIONS)
    p.add_argument("--calibration", help="calibration JSON (default: the default calibration)")
    p.add_argument("--pose-to", type=_host_port, default=("127.0.0.1", 51001), metavar="HOST:PORT")
    p.add_argument("--pose-rate", type=_positive_option("pose_rate", "Hz", MAX_POSE_RATE), default=100.0,
                   help=f"pose messages per second, in (0, {MAX_POSE_RATE:g}] Hz (default: 100)")
    p.add_argument("--report-every", type=_positive_option("report_every", "s"), default=2.0,
                   help="real-time factor report period [s] (default: 2)")
    p.add_argument("--duration", type=_positive_option("duration", "s"),
                   help="exit after this many seconds of wall time")
    p.add_argument("--benchmark", type=_positive_option("benchmark", "s"), metavar="SECONDS",
                   help="print the unthrottled real-time factor over SECONDS of simulation and exit")
    p.add_argument("--silent", action="append", default=[], metavar="ID[@T]", help="servo that stops answering")
    p.add_argument("--corrupt", action="append", default=[], metavar="ID[@T]", help="servo whose status packets get a bad CRC")
    p.add_argument("--corrupt-probability", type=float, default=1.0,
                   help="chance in [0, 1] that a --corrupt servo's status packet is corrupted (default: 1)")
    p.add_argument("--hw-error", action="append", default=[], metavar="ID[:BITS][@T]", help="servo raising a hardware error")
    p.add_argument("--seed", type=int, default=0)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    env_kwargs = given_arguments(args, ENV_OPTIONS)
    try:  # every refusal before the model is built, as an argparse error (exit status 2)
        surface = EnvConfig.from_kwargs(TRIAL_PARTS, **env_kwargs).surface
        calibration = resolve_calibration(args.calibration, surface.rows, surface.cols)
        faults = Faults.from_specs(args.silent, args.corrupt, args.hw_error, args.corrupt_probability)
        faults.check_ids(calibration.ids)
    except ValueError as exc:
        parser.error(str(exc))
    robot = VirtualOriPixel(calibration, faults, pose_to=args.pose_to, pose_rate=args.pose_rate,
                            seed=args.seed, **env_kwargs)
    grid = (f"{robot.config.rows} x {robot.config.cols} grid, object {robot.obj.name}, "
            f"timestep {robot.config.timestep:g} s")
    if args.benchmark is not None:
        rtf = robot.benchmark(args.benchmark)
        print(f"BENCHMARK {grid}: real-time factor {rtf:.3f} (unthrottled, one core)", flush=True)
        robot.close()
        return 0
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    try:
        path = robot.open()
        print(f"PTY {path}", flush=True)
        print(f"POSE udp://{args.pose_to[0]}:{args.pose_to[1]} at {args.pose_rate:g} Hz; {grid}; "
              f"{len(robot.ids)} servos (ids {min(robot.ids)}..{max(robot.ids)})", flush=True)
        print("READY", flush=True)
        robot.run(stop, duration=args.duration, report_every=args.report_every)
    finally:
        robot.close()
    print(f"STOPPED after {robot.sim_time:.2f} s simulated, {robot.servos.packets_in} packets, "
          f"{robot.servos.corrupted_out} corrupted", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
