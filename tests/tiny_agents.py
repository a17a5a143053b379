"""A folder of agents as the package ships them (baselines/agents), for the tests of the loader and its commands:
``tiny``, an untrained SAC agent with the spaces of the reach rung, indexed with made-up training figures."""

import json
from pathlib import Path

from small_envs import SMALL_SURFACE

TINY_ENTRY = {"rung": "reach", "algo": "sac", "decisions": 100, "wall_s": 1.5, "machine": "test",
              "model": "tiny/model.zip"}


def make_agents(folder: Path) -> Path:
    """``folder`` holding ``index.json`` and ``tiny/model.zip`` with its ``train.json``; returns the index."""
    from stable_baselines3 import SAC
    from stable_baselines3.common.vec_env import DummyVecEnv

    from baselines.learning.hybrid import HybridConfig, make_hybrid_env

    env = {"physics": "fast", "decision_period": 0.25, "max_time": 1.0, "settle": 0.2, **SMALL_SURFACE}
    (folder / "tiny").mkdir(parents=True)
    SAC("MlpPolicy", DummyVecEnv([lambda: make_hybrid_env(env, HybridConfig())]), buffer_size=100,
        device="cpu").save(folder / "tiny" / "model.zip")
    (folder / "tiny" / "train.json").write_text(json.dumps({"algo": "sac", "hybrid": HybridConfig().to_dict(),
                                                            "env": env}))
    (folder / "index.json").write_text(json.dumps({"agents": {"tiny": TINY_ENTRY}}))
    return folder / "index.json"
