"""Stable-Baselines3 PPO and SAC on ``OriPixelGoal-v0`` through ``make_vec_env`` and ``SubprocVecEnv``
(and random actions through Gymnasium's ``make_vec``).

    python -m oripixel_gym.experiments.sb3_smoke [--steps 300] [--n-envs 2] [--rows 5] [--physics fast]

A smoke run, not a training recipe: each algorithm learns for ``--steps`` closed-loop steps (one
decision period of 0.25 s each) in ``--n-envs`` subprocesses, with the action wrapped in
``RescaleAction(-1, 1)`` (the env's action space is already ``Box(-1, 1)``; the wrapper is the
one RL code puts in front of any env), then the policy is evaluated for one episode. Needs the
``rl`` extra.
"""

from __future__ import annotations

import argparse
import os
import time

import gymnasium as gym
import numpy as np

import oripixel_gym  # noqa: F401  (registers the envs)


def run(algo: str, steps: int, n_envs: int, env_kwargs: dict, seed: int = 0) -> dict:
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    # "module:id": each subprocess (forkserver) imports oripixel_gym, which registers the env
    venv = make_vec_env("oripixel_gym:OriPixelGoal-v0", n_envs=n_envs, seed=seed, vec_env_cls=SubprocVecEnv,
                        env_kwargs=env_kwargs, wrapper_class=gym.wrappers.RescaleAction,
                        wrapper_kwargs={"min_action": np.float32(-1.0), "max_action": np.float32(1.0)})
    if algo == "ppo":
        n_steps = max(8, steps // (2 * n_envs))
        model = PPO("MlpPolicy", venv, n_steps=n_steps, batch_size=n_steps * n_envs // 2, n_epochs=2, seed=seed,
                    device="cpu", verbose=0)
    else:
        model = SAC("MlpPolicy", venv, learning_starts=min(64, steps // 2), batch_size=64, train_freq=1,
                    gradient_steps=1, buffer_size=10_000, seed=seed, device="cpu", verbose=0)
    start = time.perf_counter()
    model.learn(total_timesteps=steps)
    wall = time.perf_counter() - start
    done_steps = int(model.num_timesteps)
    venv.close()
    env = gym.make("OriPixelGoal-v0", **env_kwargs)
    obs, _ = env.reset(seed=123)
    episode_return, n = 0.0, 0
    while True:
        action, _ = model.predict(obs, deterministic=True)
        obs, reward, terminated, truncated, info = env.step(action)
        episode_return, n = episode_return + reward, n + 1
        if terminated or truncated:
            break
    return {"algo": algo.upper(), "timesteps": done_steps, "wall_s": wall, "steps_per_s": done_steps / wall,
            "eval_return": episode_return, "eval_steps": n, "eval_success": info["is_success"],
            "eval_final_distance_mm": info["distance"] * 1e3}


def gym_vector_run(steps: int, n_envs: int, env_kwargs: dict, seed: int = 0) -> dict:
    """Random actions through Gymnasium's own ``make_vec`` (asynchronous, ``RescaleAction`` per env)."""
    wrap = lambda env: gym.wrappers.RescaleAction(env, np.float32(-1.0), np.float32(1.0))  # noqa: E731
    venv = gym.make_vec("OriPixelGoal-v0", num_envs=n_envs, vectorization_mode="async", wrappers=[wrap],
                        vector_kwargs={"autoreset_mode": gym.vector.AutoresetMode.SAME_STEP}, **env_kwargs)
    venv.reset(seed=seed)
    venv.action_space.seed(seed)
    start, episodes = time.perf_counter(), 0
    for _ in range(steps // n_envs):
        _, _, terminated, truncated, _ = venv.step(venv.action_space.sample())
        episodes += int(np.sum(terminated | truncated))
    wall = time.perf_counter() - start
    venv.close()
    return {"timesteps": steps // n_envs * n_envs, "wall_s": wall, "episodes_ended": episodes}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--n-envs", type=int, default=2)
    parser.add_argument("--rows", type=int, default=5)
    parser.add_argument("--obj", default="i")
    parser.add_argument("--physics", default="fast")
    parser.add_argument("--algos", nargs="+", default=["ppo", "sac"])
    args = parser.parse_args(argv)
    env_kwargs = dict(rows=args.rows, cols=args.rows, obj=args.obj, physics=args.physics, decision_period=0.25,
                      max_time=10.0, friction_range=(0.4, 0.6), object_mass_range=(0.2, 0.3))
    print(f"OriPixelGoal-v0 {env_kwargs}, {args.n_envs} workers, load {os.getloadavg()[0]:.2f}")
    r = gym_vector_run(args.steps, args.n_envs, env_kwargs)
    print(f"gym.make_vec (async, RescaleAction, SAME_STEP), random actions: {r['timesteps']} closed-loop steps in "
          f"{r['wall_s']:.1f} s ({r['timesteps'] / r['wall_s']:.1f} steps/s), {r['episodes_ended']} episodes ended")
    for algo in args.algos:
        r = run(algo, args.steps, args.n_envs, env_kwargs)
        print(f"{r['algo']}: {r['timesteps']} closed-loop steps in {r['wall_s']:.1f} s ({r['steps_per_s']:.1f} steps/s "
              f"incl. learning); greedy episode: {r['eval_steps']} steps, return {r['eval_return']:.2f}, "
              f"final distance {r['eval_final_distance_mm']:.1f} mm, success {r['eval_success']}")


if __name__ == "__main__":
    main()
