"""OriPixelRealGoal-v0 on the virtual Ori-Pixel (in this process), and the goal task shared with OriPixelGoal-v0.

The virtual robot runs the small surface of small_envs.py (3 x 3 grid, object ii) in real time on
a thread; decisions are a quarter of a second, so an episode of four costs about a second.
"""

from __future__ import annotations

import ast
import math
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401 (the import registers the envs)
from oripixel_gym.core.config import GoalConfig, SurfaceConfig
from oripixel_gym.core.controller import CPGController, SurfaceLayout
from oripixel_gym.core.geometry import yaw_of, yaw_quat
from oripixel_gym.core.goal.commands import CommandSchedule, CPGCommand
from oripixel_gym.core.goal.rollout import run_goal_episode
from oripixel_gym.core.goal.task import GoalTask, PeriodMotion, residual_params
from oripixel_gym.core.published import PUBLISHED_PARAMS
from oripixel_gym.core.tasks import make_task
from oripixel_gym.real.env import HARDWARE_INFO_KEY
from oripixel_gym.real.errors import ServoHardwareError
from oripixel_gym.virtual.replay import running_virtual_robot, sim_and_virtual_episode
from oripixel_gym.virtual.servos import Faults

RATE = 20.0  # Hz, the hardware's control ticks
KW = dict(**SMALL_SURFACE, decision_period=0.25, settle=0.5)
N_DECISIONS = 4
START_XY = (0.12, 0.12)  # m, over the centre module


def towards_goal(obs: np.ndarray) -> np.ndarray:
    """The scripted policy: head for the goal (direction from the observation's goal_dx, goal_dy), no residual."""
    action = np.zeros(10, np.float32)
    action[8] = math.atan2(obs[1], obs[0]) / math.pi
    return action


def expected_commands(infos: list[dict], reset_info: dict, actions: list[np.ndarray]) -> list[np.ndarray]:
    """The leg angles of every tick as goal_task computes them from the actions and the tick poses logged."""
    surface = SurfaceConfig(rows=SMALL_SURFACE["rows"], cols=SMALL_SURFACE["cols"])
    task = GoalTask(GoalConfig(decision_period=KW["decision_period"]), surface)
    layout = SurfaceLayout.from_config(surface)
    schedule = CommandSchedule(layout, 1.0 / RATE, GoalConfig().transition)
    schedule.begin(oripixel_gym.OBJECTS[SMALL_SURFACE["obj"]])
    previous_xy = np.array(reset_info["object_xy"])
    out = []
    for action, info in zip(actions, infos):
        plan, _, _ = task.plan(action, layout, previous_xy)
        n_ticks = round(task.period(task.proposed_params(action)) * RATE)
        command, _ = schedule.fit_command(task.base_params, task.proposed_params(action), plan, n_ticks)
        schedule.set_command(command)
        targets = schedule.period_targets(n_ticks)
        log = info[HARDWARE_INFO_KEY]["log"]
        out.append(np.array([targets.module_targets(k, k + 1, pos[:2], yaw_of(quat))[0].reshape(-1)
                             for k, pos, quat in zip(log["tick"], log["pose_pos"], log["pose_quat"])]))
        schedule.advance(n_ticks)
        previous_xy = np.array(info["object_xy"])
    return out


def test_scripted_policy_drives_the_virtual_robot_towards_the_goal():
    robot_kw = {name: KW[name] for name in ("rows", "cols", "obj", "settle")}
    with running_virtual_robot(start_xy=START_XY, **robot_kw) as (_, path, pose_url):
        env = gym.make("OriPixelRealGoal-v0", port=path, pose_source=pose_url, record_trajectory=True, **KW)
        try:
            episode = run_goal_episode(env, towards_goal, seed=1, max_steps=N_DECISIONS)
        finally:
            env.close()
    sim = gym.make("OriPixelGoal-v0", **KW)
    assert env.action_space == sim.action_space and env.observation_space == sim.observation_space
    sim.close()
    assert all(obs in env.observation_space for obs in episode["obs"])
    np.testing.assert_allclose(episode["start_xy"], START_XY, atol=0.003)  # measured at reset
    # the goal of seed 1 drawn as OriPixelGoal-v0 draws it, around the measured start
    task = GoalTask(GoalConfig(decision_period=KW["decision_period"]),
                    SurfaceConfig(rows=SMALL_SURFACE["rows"], cols=SMALL_SURFACE["cols"]))
    task.draw_goal(np.random.default_rng(1), tuple(episode["start_xy"]), episode["start_yaw"], {})
    np.testing.assert_array_equal(episode["goal_xy"], task.goal_xy)
    infos = episode["infos"]
    assert len(infos) == N_DECISIONS and not episode["terminated"]
    # the object moved towards the goal: measured 6.6 -> 5.8 cm over 1 s (4 decisions)
    assert episode["distance"][-1] < episode["distance"][0] - 0.005, episode["distance"]
    for info, reward in zip(infos, episode["reward"]):
        assert set(info["reward_terms"]) == {"position_progress", "yaw_progress", "tilt", "z", "success", "failure"}
        assert reward == pytest.approx(sum(info["reward_terms"].values()))
        assert info["period"] == pytest.approx(0.25) and not info["clipped"]
        assert info[HARDWARE_INFO_KEY]["timing"]["n_ticks"] + info[HARDWARE_INFO_KEY]["timing"]["skipped"] == 5
        assert len(info["trajectory"]["t"]) > 0
    # progress telescopes: each step starts from the pose of the observation before it
    progress = sum(info["reward_terms"]["position_progress"] for info in infos)
    assert progress == pytest.approx(100.0 * (episode["distance"][0] - episode["distance"][-1]))
    # every tick's servo command is what goal_task's schedule computes for that tick's pose
    expected = expected_commands(infos, episode["reset_info"], list(episode["action"]))
    for info, theta in zip(infos, expected):
        np.testing.assert_array_equal(info[HARDWARE_INFO_KEY]["log"]["commanded_theta"], theta)


def test_same_episode_in_simulation_and_on_the_virtual_robot():
    both = sim_and_virtual_episode(towards_goal, seed=2, env_kwargs=dict(**KW, physics="fast"), max_steps=3)
    sim, virtual = both["sim"], both["virtual"]
    np.testing.assert_array_equal(sim["goal_xy"], virtual["goal_xy"])
    assert sim["goal_yaw"] == virtual["goal_yaw"]
    np.testing.assert_allclose(sim["start_xy"], virtual["start_xy"], atol=0.003)
    assert len(sim["action"]) == len(virtual["action"]) == 3
    for episode in (sim, virtual):
        assert episode["object_xy"].shape == (4, 2) and episode["distance"][-1] < episode["distance"][0]


# --- the shared goal task ---------------------------------------------------------------------------
def imported_modules(module: str) -> set[str]:
    """Every module importing ``oripixel_gym.<module>`` imports (the package's own by their dotted names
    below ``oripixel_gym``), following the package's own imports: the imports at module level (not those
    inside functions or under ``if TYPE_CHECKING``)."""
    root = Path(oripixel_gym.__file__).parent
    seen, todo = set(), [module]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        path = root / name.replace(".", "/")
        is_package = path.is_dir()
        if not (is_package or path.with_suffix(".py").is_file()):
            continue  # a name imported from a package, not a module
        tree = ast.parse((path / "__init__.py" if is_package else path.with_suffix(".py")).read_text())
        package = name.split(".") if is_package else name.split(".")[:-1]
        for node in tree.body:
            if isinstance(node, ast.ImportFrom) and node.level >= 1:
                base = package[:len(package) - node.level + 1]
                targets = [node.module] if node.module else [alias.name for alias in node.names]
                todo += [".".join(base + t.split(".")) for t in targets]
            elif isinstance(node, ast.Import):
                seen |= {alias.name for alias in node.names}
    return seen


def test_goal_task_imports_no_simulator():
    modules = imported_modules("core.goal")
    modules |= {m for name in ("task", "commands", "step", "rollout") for m in imported_modules(f"core.goal.{name}")}
    assert "mujoco" not in modules and not any(m.startswith(("sim.", "envs.")) for m in modules), modules


def test_schedule_at_tick_instants_is_the_open_loop_cpg_of_oripixel_real():
    """A constant command on the tick clock gives OriPixelReal-v0's cpg_command targets (phase 0 at tick 0)."""
    params = np.array(PUBLISHED_PARAMS[("fast", "Y-")])
    task = make_task("y+")
    layout = SurfaceLayout.from_config(SurfaceConfig(rows=3, cols=3))
    obj = oripixel_gym.OBJECTS["ii"]
    schedule = CommandSchedule(layout, 1.0 / RATE, transition=0.1)
    schedule.begin(obj)
    schedule.set_command(CPGCommand(params, task.plan))
    first = schedule.period_targets(7).targets
    schedule.advance(7)
    schedule.set_command(CPGCommand(params, task.plan))  # the same command: its clock runs on
    second = schedule.period_targets(5).targets
    open_loop = CPGController(params, task, layout, obj).role_targets(np.arange(12) / RATE)
    np.testing.assert_allclose(np.concatenate([first, second]), open_loop, rtol=0, atol=1e-12)


def test_blend_and_fit_on_the_tick_clock():
    layout = SurfaceLayout.from_config(SurfaceConfig(rows=3, cols=3))
    base = np.array(PUBLISHED_PARAMS[("fast", "Y-")])
    schedule = CommandSchedule(layout, 1.0 / RATE, transition=0.15)  # 3 ticks
    schedule.begin(oripixel_gym.OBJECTS["ii"])
    plan = make_task("y+").plan
    schedule.set_command(CPGCommand(base, plan))
    schedule.advance(4)
    faster = base.copy()
    faster[2] += 0.3  # f [Hz]
    schedule.set_command(CPGCommand(faster, plan))
    assert schedule.segment.anchor_step == 4 and schedule.segment.anchor_phase == pytest.approx(
        (2 * math.pi * base[2] * 4 / RATE) % (2 * math.pi))
    targets = schedule.period_targets(5)
    assert len(targets.weight) == 3 and targets.weight[-1] == 1.0 and 0.0 < targets.weight[0] < 0.5
    centre = np.array(START_XY)
    blended, _ = targets.module_targets(0, 1, centre, 0.0)
    new, _ = targets.segment.module_targets(targets.targets[:1], centre, 0.0)
    old, _ = targets.previous.module_targets(targets.old_targets[:1], centre, 0.0)
    np.testing.assert_allclose(blended, old + targets.weight[0] * (new - old))
    # a residual far outside the workspace is pulled back towards the base set, and the fit holds
    residual = residual_params(base, np.ones(8), 1.0)
    command, fit = schedule.fit_command(base, residual, plan, 5)
    assert fit.clipped and 0.0 <= fit.residual_fraction < 1.0 and schedule.feasible(command, 5)


def test_motion_velocity_success_and_reward_terms():
    task = GoalTask(GoalConfig(tilt_weight=1.0, z_weight=2.0), SurfaceConfig(rows=3, cols=3))
    task.draw_goal(np.random.default_rng(0), START_XY, 0.0, {"goal_xy": (0.13, 0.12), "goal_yaw": 0.0})
    tick_xy = np.array([[0.125, 0.12], [0.128, 0.12], [0.13, 0.12]])
    pos = np.column_stack([tick_xy, [0.090, 0.091, 0.092]])
    quat = np.array([yaw_quat(0.0)] * 3)
    motion = PeriodMotion(np.array([0.12, 0.12]), 0.0, tick_xy, np.zeros(3), pos, quat, 0.5)
    np.testing.assert_allclose(motion.velocity(), [0.02, 0.0, 0.0])
    assert task.success(motion)  # within 10 mm and 3 deg of the goal at every tick and at the end
    far = PeriodMotion(motion.start_xy, 0.0, tick_xy - [0.006, 0.0], np.zeros(3), pos, quat, 0.5)
    turned = PeriodMotion(motion.start_xy, 0.0, tick_xy, np.array([0.0, 0.1, 0.0]), pos, quat, 0.5)
    assert not task.success(far) and not task.success(turned)
    terms = task.reward_terms(task.errors(np.array(START_XY), 0.0), task.errors(tick_xy[-1], 0.0), motion, 0.09,
                              success=False, failed=False, unhealthy=False)
    assert terms["position_progress"] == pytest.approx(100.0 * 0.01) and terms["z"] == pytest.approx(-2.0 * 0.002)
    assert terms["tilt"] == 0.0 and terms["success"] == terms["failure"] == 0.0
    unhealthy = task.reward_terms((0.01, 0.0), (0.0, 0.0), motion, 0.09, False, True, True)
    assert unhealthy == {**dict.fromkeys(terms, 0.0), "failure": -10.0}


def test_run_goal_episode_in_simulation():
    env = gym.make("OriPixelGoal-v0", **KW, physics="fast")
    episode = run_goal_episode(env, towards_goal, seed=4, max_steps=2)
    env.close()
    assert episode["obs"].shape == (3, 16) and episode["action"].shape == (2, 10) and episode["reward"].shape == (2,)
    assert episode["time"].tolist() == pytest.approx([0.0, 0.25, 0.5])
    np.testing.assert_allclose(episode["obs"][:, :2], episode["goal_xy"] - episode["object_xy"], atol=1e-6)


def test_bad_arguments_name_the_env_and_its_arguments():
    with pytest.raises(TypeError, match=r"unknown argument\(s\) \['duration', 'start_xy'\] for OriPixelRealGoal-v0"):
        gym.make("OriPixelRealGoal-v0", port="/dev/null", start_xy=(0.1, 0.1), duration=2.0)


def test_servo_fault_mid_episode_stops_with_torque_off_and_needs_a_reset():
    faults = Faults(hardware_error={14: (1, 0.9)})  # overload 0.9 s after torque-on: in the second decision
    robot_kw = {name: KW[name] for name in ("rows", "cols", "obj", "settle")}
    with running_virtual_robot(start_xy=START_XY, faults=faults, **robot_kw) as (robot, path, pose_url):
        env = gym.make("OriPixelRealGoal-v0", port=path, pose_source=pose_url, rest_time=0.1, **KW)
        try:
            obs, _ = env.reset(seed=0)
            with pytest.raises(ServoHardwareError, match=r"servo id 14 \(module \(1, 1\), leg 1\) .*overload"):
                for _ in range(N_DECISIONS):
                    obs, *_ = env.step(towards_goal(obs))
            deadline = time.monotonic() + 1.0  # the broadcast torque-off has no answer: the servos take it in their time
            while robot.servos.goals(robot.ids)[1].any() and time.monotonic() < deadline:
                time.sleep(0.01)
            assert not robot.servos.goals(robot.ids)[1].any()
            with pytest.raises(RuntimeError, match=r"call reset\(\) before step\(\)"):
                env.step(towards_goal(obs))
        finally:
            env.close()
