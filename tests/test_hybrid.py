"""The hybrid agent's pieces: the goal controllers, the residual prior, oripixel-train and oripixel-evaluate-goal."""

import json
import math

import gymnasium as gym
import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from baselines.learning import evaluate_goal, rollouts, train, virtual_comparison  # noqa: E402
from baselines.learning.controllers import DIRECTION, ROTATION, OpenLoopController, ScriptedController, goal_errors  # noqa: E402
from baselines.learning.hybrid import OBSERVATION_SCALE, HybridConfig, ResidualPrior, ScaledObservation, make_hybrid_env  # noqa: E402
from baselines.learning.summary import summarize, table_markdown  # noqa: E402
from oripixel_gym.core.goal.rollout import run_goal_episode  # noqa: E402


def goal_obs(dx: float, dy: float, yaw_error: float) -> np.ndarray:
    obs = np.zeros(16, np.float32)
    obs[:4] = dx, dy, math.sin(yaw_error), math.cos(yaw_error)
    return obs


SMALL_GOAL_ENV = {"physics": "fast", "decision_period": 0.25, "max_time": 1.0, "obj": "ii", "settle": 0.2}


# --- controllers --------------------------------------------------------------------------------------
def test_scripted_controller_heads_for_the_goal_and_turns_with_the_yaw_error():
    c = ScriptedController()
    far = c.act(goal_obs(-0.05, 0.05, 0.05))
    assert far[DIRECTION] == pytest.approx(0.75, abs=1e-6)  # bearing 135 deg
    assert np.all(far[:8] == 0.0)
    assert far[ROTATION] == pytest.approx(c.min_turn_share * 0.05 / c.yaw_full_turn, abs=1e-6)
    near = c.act(goal_obs(0.0, -0.005, -0.2))
    assert near[DIRECTION] == pytest.approx(-0.5, abs=1e-6)
    assert near[ROTATION] == -1.0  # full turn once close, clockwise for a negative yaw error
    assert goal_errors(goal_obs(0.03, 0.04, 0.1)) == pytest.approx((0.05, math.atan2(0.04, 0.03), 0.1), abs=1e-6)


def test_far_from_the_goal_the_turn_stays_within_the_share_but_the_prior_keeps_the_rule_it_was_trained_on():
    from baselines.learning.hybrid import scripted_prior

    far = goal_obs(0.09, 0.0, 0.5)  # 90 mm away, 0.5 rad to turn: the turn share is min_turn_share
    scripted = ScriptedController().act(far)
    assert scripted[ROTATION] == pytest.approx(ScriptedController.min_turn_share)  # most of the push translates
    prior = scripted_prior(None)
    assert prior.act(far)[ROTATION] == 1.0  # clip(0.3 * 0.5 / 0.1): a turn on the spot
    env = ResidualPrior(LastAction(far), HybridConfig())
    env.reset()
    env.step(np.zeros(10, np.float32))
    assert env.unwrapped.action[ROTATION] == 1.0  # the agents' prior
    near = goal_obs(0.0, -0.005, -0.2)
    np.testing.assert_array_equal(prior.act(near), ScriptedController().act(near))  # the rules agree within w * 0.1


def test_open_loop_turns_then_moves_for_the_expected_times_then_stops():
    c = OpenLoopController(speed=0.02, yaw_rate=0.1, decision_period=0.25)
    c.reset()
    first = goal_obs(0.06, 0.0, -0.05)  # 2 decisions of turning (0.05 rad at 0.1 rad/s), 12 of moving (60 mm at 20 mm/s)
    actions = [c.act(first)]
    while actions[-1] is not None:
        actions.append(c.act(goal_obs(1.0, 1.0, 1.0)))  # later observations are ignored
    actions = actions[:-1]
    assert len(actions) == 14
    assert [a[ROTATION] for a in actions[:2]] == [-1.0, -1.0]
    assert all(a[ROTATION] == 0.0 and a[DIRECTION] == 0.0 for a in actions[2:])
    c.reset()
    assert c.act(goal_obs(0.0, 0.02, 0.0))[DIRECTION] == pytest.approx(0.5)
    with pytest.raises(ValueError, match="yaw_rate"):
        OpenLoopController(speed=0.02, yaw_rate=0.0, decision_period=0.25)
    hardly_turns = OpenLoopController(speed=0.02, yaw_rate=1e-4, decision_period=0.25, max_decisions=80)
    plan = hardly_turns.plan(goal_obs(0.06, 0.0, 0.3))  # the turn would take 12000 decisions: skipped
    assert len(plan) == 12 and all(a[ROTATION] == 0.0 for a in plan)


# --- the hybrid wrappers --------------------------------------------------------------------------------
class LastAction(gym.Env):
    """Echoes nothing; keeps the action it was given."""

    observation_space = gym.spaces.Box(-10, 10, (16,), np.float32)
    action_space = gym.spaces.Box(-1, 1, (10,), np.float32)

    def __init__(self, obs):
        self.obs, self.action = obs, None

    def reset(self, *, seed=None, options=None):
        return self.obs, {}

    def step(self, action):
        self.action = np.array(action)
        return self.obs, 0.0, False, False, {}


def test_residual_prior_corrects_the_scripted_action_and_wraps_the_heading():
    obs = goal_obs(-0.05, 0.005, 0.0)  # bearing just under 180 deg: prior direction about 0.97
    env = ResidualPrior(LastAction(obs), HybridConfig(direction_gain=0.25, rotation_gain=0.5))
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(10))
    env.reset()
    prior = ScriptedController().act(obs)
    env.step(np.zeros(10, np.float32))
    np.testing.assert_allclose(env.unwrapped.action, prior, atol=1e-6)
    policy = np.full(10, 0.5, np.float32)
    policy[DIRECTION], policy[ROTATION] = 1.0, 1.0
    _, _, _, _, info = env.step(policy)
    sent = env.unwrapped.action
    np.testing.assert_allclose(sent[:8], 0.5)
    assert sent[DIRECTION] == pytest.approx(prior[DIRECTION] + 0.25 - 2.0, abs=1e-6)  # wrapped onto [-1, 1]
    assert sent[ROTATION] == pytest.approx(min(1.0, prior[ROTATION] + 0.5), abs=1e-6)
    assert info["env_action"] == pytest.approx(sent.tolist())


def test_scaled_observation_divides_by_the_scales_and_stays_in_its_space():
    raw = np.linspace(-0.5, 0.5, 16).astype(np.float32)
    env = ScaledObservation(LastAction(raw))
    obs, _ = env.reset()
    np.testing.assert_allclose(obs, raw / OBSERVATION_SCALE, rtol=1e-6)
    assert env.observation_space.contains(obs)
    with pytest.raises(ValueError, match="prior"):
        HybridConfig(prior="pid")
    with pytest.raises(ValueError, match="direction_gain"):
        HybridConfig(direction_gain=-1.0)


def test_hybrid_env_observation_is_the_goal_env_observation_scaled():
    raw_env = gym.make("OriPixelGoal-v0", **SMALL_GOAL_ENV)
    hybrid = make_hybrid_env(SMALL_GOAL_ENV, {"prior": "scripted"})
    raw, _ = raw_env.reset(seed=3)
    scaled, _ = hybrid.reset(seed=3)
    np.testing.assert_allclose(scaled, raw / OBSERVATION_SCALE, rtol=1e-5)
    assert hybrid.observation_space.contains(scaled)
    raw_env.close()
    hybrid.close()


# --- oripixel-train -------------------------------------------------------------------------------------
def test_learning_curve_merges_envs_in_lockstep_order():
    per_env = [[{"r": 1.0, "l": 10, "is_success": True, "decisions": 20},
                {"r": 3.0, "l": 10, "is_success": False, "decisions": 40}],
               [{"r": 2.0, "l": 15, "is_success": False, "decisions": 30}]]
    curve = train.learning_curve(per_env, window=2)
    np.testing.assert_array_equal(curve["decisions"], [20, 30, 40])
    np.testing.assert_allclose(curve["success_rate"], [1.0, 0.5, 0.0])
    np.testing.assert_allclose(curve["mean_return"], [1.0, 1.5, 2.5])


TRAIN_ARGS = ["--n-envs", "1", "--no-progress", "--env", "max_time=1.0", "--env", "settle=0.2", "--env", 'obj="ii"',
              "--env", "object_scale_range=null", "--env", "object_mass_range=null"]


def test_train_writes_checkpoints_and_resumes_after_an_interrupt(tmp_path, monkeypatch):
    out = tmp_path / "run"
    make_recorder = train.make_recorder

    def interrupt_at_12(*args):
        callback = make_recorder(*args)
        original = callback._on_step

        def on_step():
            if callback.model.num_timesteps >= 12:
                raise KeyboardInterrupt
            return original()

        callback._on_step = on_step
        return callback

    monkeypatch.setattr(train, "make_recorder", interrupt_at_12)
    assert train.main(["--out", str(out), "--timesteps", "30", "--checkpoint-every", "5", *TRAIN_ARGS]) == 130
    steps = sorted(int(train.CHECKPOINT_RE.search(p.name).group(1)) for p in (out / "checkpoints").glob("*_steps.zip"))
    assert steps == [5, 10, 12]  # every 5 decisions, and the interrupted one
    assert len(list((out / "checkpoints").glob("*_replay_buffer.pkl"))) == 1
    assert (out / "learning_curve.csv").exists()  # the curve so far, written on the interrupt
    monkeypatch.setattr(train, "make_recorder", make_recorder)
    with pytest.raises(SystemExit):
        train.main(["--out", str(out), "--resume", "--algo", "ppo", *TRAIN_ARGS])  # would change what is learned
    with pytest.raises(SystemExit):
        train.main(["--out", str(out), "--timesteps", "30", *TRAIN_ARGS])  # the folder holds a run
    assert train.main(["--out", str(out), "--resume", "--timesteps", "20"]) == 0
    from stable_baselines3 import SAC

    assert SAC.load(out / "final.zip").num_timesteps == 20
    assert train.newest_checkpoint(out / "checkpoints")[1] == 20
    assert (out / "progress.before_12.csv").exists() and (out / "progress.csv").exists()
    stored = json.loads((out / "train.json").read_text())
    assert stored["timesteps"] == 20 and stored["env"]["obj"] == "ii" and stored["env"]["physics"] == "fast"
    assert (out / "learning_curve.png").exists()
    lines = (out / "learning_curve.csv").read_text().splitlines()
    assert lines[0] == "decisions,success_rate,mean_return" and len(lines) >= 2  # episodes of 4 decisions ended


def test_hyperparams_are_data_checked_stored_and_kept_on_resume(tmp_path):
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.vec_env import DummyVecEnv

    from baselines.learning.hybrid import make_agent
    from baselines.learning.hyperparams import default_hyperparams, effective_hyperparams

    todays_sac = dict(learning_rate=3e-4, buffer_size=200_000, learning_starts=1_000, batch_size=256, gamma=0.98,
                      train_freq=1, gradient_steps=1, policy_kwargs=dict(net_arch=[128, 128]))
    assert default_hyperparams("sac") == todays_sac
    assert default_hyperparams("ppo") == dict(learning_rate=3e-4, n_steps=512, batch_size=128, n_epochs=5, gamma=0.98,
                                              gae_lambda=0.95, policy_kwargs=dict(net_arch=[128, 128], log_std_init=-1.0))
    venv = DummyVecEnv([lambda: make_hybrid_env(SMALL_GOAL_ENV, {"prior": "scripted"})])
    shipped = make_agent("sac", venv, 3, default_hyperparams("sac")).get_parameters()
    literal = SAC("MlpPolicy", venv, seed=3, device="cpu", **todays_sac).get_parameters()
    for part in literal:
        for name, tensor in literal[part].items():
            if hasattr(tensor, "numpy"):
                np.testing.assert_array_equal(shipped[part][name].numpy(), tensor.numpy())
    venv.close()
    bad = tmp_path / "bad.yaml"
    bad.write_text("learning_rate: 1e-4\nbatch_sise: 64\n")
    with pytest.raises(ValueError, match=r"--hyperparams .*bad.yaml: unknown hyperparameter 'batch_sise' for sac"):
        effective_hyperparams("sac", bad)
    with pytest.raises(ValueError, match=r"--set gamma: gamma = 1.5 must be a number in \(0, 1\]"):
        effective_hyperparams("sac", sets=[("gamma", 1.5)])
    mine = tmp_path / "mine.yaml"
    mine.write_text("learning_rate: 1e-4  # 3e-4 is read as a number too\nn_steps: 8\nbatch_size: 8\n")
    out = tmp_path / "run"
    args = ["--out", str(out), "--algo", "ppo", "--timesteps", "8", "--hyperparams", str(mine),
            "--set", 'policy_kwargs={"net_arch": [16]}', *TRAIN_ARGS]
    assert train.main(args) == 0
    stored = json.loads((out / "train.json").read_text())["hyperparams"]
    assert stored == {"learning_rate": 1e-4, "n_steps": 8, "batch_size": 8, "policy_kwargs": {"net_arch": [16]}}
    model = PPO.load(out / "final.zip", device="cpu")
    assert (model.learning_rate, model.n_steps, model.policy_kwargs["net_arch"]) == (1e-4, 8, [16])
    with pytest.raises(SystemExit):
        train.main(["--out", str(out), "--resume", "--set", "learning_rate=2e-4"])  # would change what is learned
    assert train.main(["--out", str(out), "--resume", "--set", "learning_rate=1e-4", "--timesteps", "16"]) == 0
    assert PPO.load(out / "final.zip", device="cpu").num_timesteps == 16


def test_train_names_a_bad_env_argument():
    with pytest.raises(SystemExit):
        train.main(["--out", "/nonexistent/never-made", "--env", "friction_range=[0.7, 0.3]", "--no-progress"])
    assert train.parse_env_argument('obj="ii"') == ("obj", "ii")
    assert train.parse_env_argument("obj=ii") == ("obj", "ii")
    with pytest.raises(Exception, match="NAME=VALUE"):
        train.parse_env_argument("no-equals")


# --- oripixel-evaluate-goal ----------------------------------------------------------------------------
def record(controller, obj, success, distance_mm, time_s=None):
    return {"controller": controller, "object": obj, "success": success, "final_distance_mm": distance_mm,
            "final_yaw_error_deg": 1.0, "time_to_goal_s": time_s, "object_left_surface": False, "healthy": True,
            "z_std_mm": 2.0, "tilt_std_rad": 0.01, "max_tilt_rad": 0.05}


def test_summary_counts_success_and_averages_over_objects():
    records = [record("scripted", "i", True, 2.0, 4.0), record("scripted", "i", False, 40.0),
               record("scripted", "ii", True, 6.0, 8.0), record("open-loop", "i", False, 30.0)]
    summary = summarize(records)
    assert summary["scripted"]["i"]["success_rate"] == 0.5
    assert summary["scripted"]["all"]["success_rate"] == pytest.approx(2 / 3)
    assert summary["scripted"]["all"]["mean_final_distance_mm"] == pytest.approx(16.0)
    assert summary["scripted"]["all"]["mean_time_to_goal_s"] == pytest.approx(6.0)  # successes only
    assert summary["open-loop"]["i"]["mean_time_to_goal_s"] is None
    table = table_markdown(summary)
    assert "| scripted | all | 3 | 0.67 | 16.0 |" in table


def test_a_stopped_controller_succeeds_only_within_both_tolerances():
    goal = {"success_distance": 0.01, "success_yaw": math.radians(3.0)}
    info = {"distance": 0.008, "yaw_error": math.radians(2.0), "time": 3.0, "goal_xy": (0, 0), "goal_yaw": 0.0}
    result = {"reset_info": {}, "infos": [info], "stopped": True, "reward": np.ones(1), "object_xy": np.zeros((2, 2)),
              "object_yaw": np.zeros(2)}
    assert rollouts.episode_record("open-loop", "i", 0, 1, result, [], goal)["success"]
    info["yaw_error"] = math.radians(4.0)
    assert not rollouts.episode_record("open-loop", "i", 0, 1, result, [], goal)["success"]
    info["yaw_error"], result["stopped"] = 0.0, False  # ran out of time near the goal: not a success
    assert not rollouts.episode_record("open-loop", "i", 0, 1, result, [], goal)["success"]


def test_evaluate_goal_runs_every_controller_on_the_same_seeded_episodes(tmp_path):
    out = tmp_path / "eval"
    args = ["--out", str(out), "--controllers", "open-loop", "scripted", "--objects", "ii", "--episodes", "2",
            "--workers", "1", "--env", "max_time=1.0", "--env", "settle=0.2"]
    assert evaluate_goal.main(args) == 0
    records = rollouts.load_records(out / "episodes.jsonl")
    assert len(records) == 4
    by = {(r["controller"], r["episode"]): r for r in records}
    for episode in range(2):
        a, b = by[("open-loop", episode)], by[("scripted", episode)]
        assert a["seed"] == b["seed"] == rollouts.episode_seed("ii", episode)
        assert a["goal_xy"] == b["goal_xy"] and a["context"] == b["context"]
        assert a["path_xy"][0] == b["path_xy"][0]
        assert a["z_std_mm"] >= 0.0 and b["tilt_std_rad"] >= 0.0
    assert by[("scripted", 0)]["seed"] != by[("scripted", 1)]["seed"]
    summary = json.loads((out / "summary.json").read_text())["summary"]
    assert summary["scripted"]["ii"]["episodes"] == 2
    assert (out / "table.md").exists() and (out / "paths.png").exists()
    assert evaluate_goal.main(args) == 0  # nothing left to run: the same four episodes
    assert len(rollouts.load_records(out / "episodes.jsonl")) == 4
    assert evaluate_goal.main([*args, "--first-episode", "1"]) == 0  # episodes 1 and 2: only 2 is new
    records = rollouts.load_records(out / "episodes.jsonl")
    assert sorted(r["episode"] for r in records if r["controller"] == "scripted") == [0, 1, 2]
    assert json.loads((out / "summary.json").read_text())["summary"]["scripted"]["ii"]["episodes"] == 2


def test_an_episode_stops_when_the_controller_returns_none():
    env = gym.make("OriPixelGoal-v0", **SMALL_GOAL_ENV)
    calls = []

    def two_steps(obs):
        calls.append(obs)
        return np.zeros(10, np.float32) if len(calls) <= 2 else None

    result = run_goal_episode(env, two_steps, seed=0)
    assert result["stopped"] and len(result["infos"]) == 2 and len(calls) == 3
    assert result["object_xy"].shape == (3, 2) and result["time"][-1] == pytest.approx(0.5)
    env.close()


class FixedModel:
    """Stands in for an SB3 model: remembers what it was shown, answers with one action."""

    def __init__(self, action):
        self.action, self.seen = np.asarray(action, np.float32), None

    def predict(self, obs, deterministic=False):
        self.seen = obs
        return self.action, None


def test_hybrid_policy_is_the_wrapped_env_around_the_model():
    from baselines.learning.hybrid import HybridPolicy, combine_actions

    obs = goal_obs(0.02, -0.04, 0.1)
    model = FixedModel(np.linspace(-1, 1, 10))
    config = HybridConfig()
    action = HybridPolicy(model, config)(obs)
    np.testing.assert_allclose(model.seen, obs / OBSERVATION_SCALE, rtol=1e-6)
    np.testing.assert_allclose(action, combine_actions(ScriptedController().act(obs), model.action, config), atol=1e-7)
    env = ResidualPrior(LastAction(obs), config)
    env.reset()
    env.step(model.action)
    np.testing.assert_allclose(action, env.unwrapped.action, atol=1e-7)
    alone = HybridPolicy(model, HybridConfig(prior="none"))(obs)
    np.testing.assert_allclose(alone, model.action)


def test_virtual_comparison_runs_one_held_out_episode_in_both(tmp_path, monkeypatch):
    goals = []

    def make_controller(*args, goal=None):
        goals.append(goal)
        return ScriptedController().act

    monkeypatch.setattr(virtual_comparison, "make_controller", make_controller)
    summary = virtual_comparison.virtual_comparison("unused.zip", "ii", 1, {"max_time": 0.5, "settle": 0.2}, tmp_path)
    assert len(goals) == 1 and goals[0].max_time == 0.5  # the agent gets the env's goal settings
    assert summary["seed"] == rollouts.episode_seed("ii", 1) == 11001
    sim, virtual = summary["sim"], summary["virtual"]
    assert sim["decisions"] == virtual["decisions"] == 2
    np.testing.assert_allclose(sim["path_xy"][0], virtual["path_xy"][0], atol=2e-3)  # the same settled start
    env = gym.make("OriPixelGoal-v0", **rollouts.held_out_env_kwargs("ii", {"settle": 0.2}))  # its held-out draw
    _, info = env.reset(seed=summary["seed"])
    env.close()
    assert tuple(summary["goal_xy"]) == pytest.approx(info["goal_xy"])
    assert summary["friction"] == pytest.approx(info["context"]["friction"])
    assert (tmp_path / "virtual.png").exists() and json.loads((tmp_path / "virtual.json").read_text())["episode"] == 1


def test_validation_checkpoints_are_spread_over_the_run_and_include_the_newest(tmp_path):
    from baselines.learning.validation_curve import spread_checkpoints

    for steps in (5, 10, 15, 20, 25, 30, 35):
        (tmp_path / f"hybrid_{steps}_steps.zip").write_bytes(b"")
    (tmp_path / "hybrid_35_replay_buffer.pkl").write_bytes(b"")
    assert [s for s, _ in spread_checkpoints(tmp_path, 3)] == [5, 20, 35]
    assert [s for s, _ in spread_checkpoints(tmp_path, 20)] == [5, 10, 15, 20, 25, 30, 35]
    with pytest.raises(FileNotFoundError):
        spread_checkpoints(tmp_path / "none", 3)
