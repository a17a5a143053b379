"""The baselines: CPG parameter search for OriPixel-v0 (:mod:`.optimization`: the paper's HEBO agent,
CMA-ES, random search and two HEBO variants that keep to the IK workspace) and the goal controllers of
OriPixelGoal-v0 (:mod:`.learning`: the SB3 hybrid agent and its scripted and open-loop references).

Python API (the ``oripixel-optimize`` command runs the same)::

    from baselines import optimize, resume
    result = optimize(task="x+", mode="fast", budget=50, batch=8, out="runs/x", optimizer="hebo", seed=0)
    result.best_reward, result.best_params, result.history
    result = resume("runs/x")                    # continue an interrupted run

Lower level: :class:`SearchSpace` (the env's action space narrowed per mode), the optimisers'
ask/tell interface (:class:`Optimizer`, :func:`make_optimizer`, :class:`HEBOAgent`), the run
journal, and the run folder's lock (a second writer gets :class:`RunLockedError`).
"""

from oripixel_gym.run_folder.lock import RunLockedError

from .optimization.optimizer_base import Optimizer
from .optimization.optimizers import CMAES, OPTIMIZER_NAMES, RandomSearch, make_optimizer
from .optimization.run_config import RunConfig
from .optimization.runner import OptimizationResult, create_run, optimize, resume
from .optimization.space import SearchSpace

__all__ = ["CMAES", "HEBOAgent", "OPTIMIZER_NAMES", "OptimizationResult", "Optimizer", "RandomSearch", "RunConfig",
           "RunLockedError", "SearchSpace", "create_run", "make_optimizer", "optimize", "resume"]


def __getattr__(name: str):
    if name == "HEBOAgent":  # imported on demand: it loads torch
        from .optimization.hebo_agent import HEBOAgent

        return HEBOAgent
    raise AttributeError(f"module 'baselines' has no attribute {name!r}")
