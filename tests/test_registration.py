"""A bare ``import oripixel_gym`` registers every environment with gymnasium."""

import json
import subprocess
import sys
import textwrap

from small_envs import SMALL_SURFACE


def test_bare_import_registers_every_env():
    """In a fresh interpreter, so no other test's import or registration can stand in for it."""
    code = textwrap.dedent(f"""
        import json
        import gymnasium as gym
        import oripixel_gym
        from gymnasium.envs.registration import load_env_creator, registry
        ids = sorted(k for k in registry if k.startswith("OriPixel"))
        classes = {{k: load_env_creator(registry[k].entry_point).__name__ for k in ids}}
        env = gym.make("OriPixel-v0", **{SMALL_SURFACE!r}, duration=0.05, settle=0.0)
        real_is_env = all(issubclass(load_env_creator(registry[k].entry_point), gym.Env) for k in ids)
        print(json.dumps({{"ids": ids, "classes": classes, "made": type(env.unwrapped).__name__,
                          "all_are_envs": real_is_env}}))
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    found = json.loads(out.stdout.strip().splitlines()[-1])
    assert {"OriPixel-v0", "OriPixelGoal-v0", "OriPixelReal-v0", "OriPixelRealGoal-v0"} <= set(found["ids"]), found["ids"]
    assert found["classes"]["OriPixel-v0"] == "OriPixelEnv"
    assert found["classes"]["OriPixelGoal-v0"] == "OriPixelGoalEnv"
    assert found["classes"]["OriPixelReal-v0"] == "OriPixelRealEnv"
    assert found["classes"]["OriPixelRealGoal-v0"] == "OriPixelRealGoalEnv"
    assert found["made"] == "OriPixelEnv" and found["all_are_envs"]
