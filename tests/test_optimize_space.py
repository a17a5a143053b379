"""Search space narrowing and the three optimisers' ask/tell/restore behaviour (no simulation)."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from small_envs import SMALL_SURFACE

import oripixel_gym  # noqa: F401  (registers OriPixel-v0)
from baselines.optimization.hebo_agent import HEBOAgent, design_space
from baselines.optimization.optimizers import CMAES, PrivateNumpyStream, RandomSearch, make_optimizer
from baselines.optimization.space import SearchSpace, action_space
from oripixel_gym.core.cpg import PARAM_NAMES

TINY = dict(**SMALL_SURFACE, duration=0.3, settle=0.1)


def test_fast_mode_fixes_phi_at_pi_and_sigma_follows_direction():
    for task, sigma in (("x+", (0.0, math.pi)), ("y+", (math.pi, 2 * math.pi)), ("x-", (math.pi, 2 * math.pi)),
                        ("y-", (0.0, math.pi))):
        space = SearchSpace.for_env(task=task, mode="fast")
        assert space.dim == 7 and "phi" not in space.names
        assert space.fixed == {"phi": math.pi}
        i = space.names.index("sigma")
        assert (space.low[i], space.high[i]) == pytest.approx(sigma)
        params = space.to_params(space.low)
        assert params.shape == (8,) and params[PARAM_NAMES.index("phi")] == math.pi


def test_smooth_mode_searches_all_eight_parameters():
    space = SearchSpace.for_env(task="y-", mode="smooth")
    assert space.names == PARAM_NAMES and space.fixed == {}
    i = space.names.index("phi")
    assert (space.low[i], space.high[i]) == pytest.approx((0.0, 2 * math.pi))


def test_space_is_the_envs_action_space():
    env = gym.make("OriPixel-v0", task="x+", mode="fast", **TINY)
    box, mode = action_space(task="x+", mode="fast", **TINY)
    assert mode == "fast"
    np.testing.assert_array_equal(box.low, env.action_space.low)
    np.testing.assert_array_equal(box.high, env.action_space.high)
    space = SearchSpace.from_action_space(env.action_space, "fast")
    free = [i for i, n in enumerate(PARAM_NAMES) if n != "phi"]
    np.testing.assert_array_equal(space.low, env.action_space.low[free])
    np.testing.assert_array_equal(space.high, env.action_space.high[free])
    env.close()


def test_to_params_round_trip_and_clip():
    space = SearchSpace.for_env(task="y+", mode="fast")
    x = (space.low + space.high) / 2
    np.testing.assert_array_equal(space.from_params(space.to_params(x)), x)
    np.testing.assert_array_equal(space.to_params(space.high + 1.0), space.to_params(space.high))


def test_hebo_design_space_matches_search_space():
    space = SearchSpace.for_env(task="x+", mode="fast")
    ds = design_space(space)
    assert ds.para_names == list(space.names)
    np.testing.assert_array_equal(ds.opt_lb.numpy(), space.low.astype(np.float32))
    np.testing.assert_array_equal(ds.opt_ub.numpy(), space.high.astype(np.float32))


def bowl(space: SearchSpace, free: np.ndarray) -> np.ndarray:
    """A cheap cost: squared distance to a point inside the box, in range-normalised units."""
    target = space.low + 0.3 * (space.high - space.low)
    u = (np.asarray(free) - target) / (space.high - space.low)
    return (u ** 2).sum(axis=1)


def drive(opt, space, batches: int, batch: int) -> list[tuple[np.ndarray, np.ndarray, dict]]:
    """Run ``batches`` ask/tell rounds on the bowl; returns (coords, costs, state after ask) per round."""
    rounds = []
    for _ in range(batches):
        coords = opt.ask(batch)
        state = opt.state()
        costs = bowl(space, opt.decode(coords))
        opt.tell(coords, costs)
        rounds.append((coords, costs, state))
    return rounds


@pytest.mark.parametrize("name", ["random", "cmaes", "hebo"])
def test_suggestions_stay_in_bounds_and_are_deterministic(name):
    space = SearchSpace.for_env(task="x+", mode="fast")
    a = drive(make_optimizer(name, space, 3, 4), space, 3, 4)
    b = drive(make_optimizer(name, space, 3, 4), space, 3, 4)
    c = drive(make_optimizer(name, space, 4, 4), space, 1, 4)
    for (ca, _, _), (cb, _, _) in zip(a, b):
        np.testing.assert_array_equal(ca, cb)
    assert not np.array_equal(a[0][0], c[0][0])
    opt = make_optimizer(name, space, 3, 4)
    for coords, _, _ in a:
        free = opt.decode(coords)
        assert free.shape == (4, space.dim)
        assert np.all(free >= space.low) and np.all(free <= space.high)
    assert len({tuple(row) for coords, _, _ in a for row in coords}) == 12  # no repeated suggestion


@pytest.mark.parametrize("name,rand_sample", [("random", None), ("cmaes", None), ("hebo", None), ("hebo", 16)])
def test_restore_continues_exactly_where_the_run_was(name, rand_sample):
    """A fresh optimiser restored from (told batches, pending batch, state) asks what the original would.

    hebo with rand_sample=16 is interrupted inside the Sobol phase: the sequence must continue,
    not start over (which would repeat evaluations)."""
    space = SearchSpace.for_env(task="x+", mode="fast")

    def new():
        return HEBOAgent(space, 1, 4, rand_sample=rand_sample) if name == "hebo" else make_optimizer(name, space, 1, 4)

    original = new()
    rounds = drive(original, space, 3, 4)
    next_original = original.ask(4)
    restored = new()
    restored.restore([(c, j) for c, j, _ in rounds[:2]], rounds[2][0], rounds[2][2])
    restored.tell(rounds[2][0], rounds[2][1])
    np.testing.assert_array_equal(restored.ask(4), next_original)
    asked = {tuple(r) for c, _, _ in rounds for r in c}
    assert not asked & {tuple(r) for r in next_original}


def test_hebo_improves_on_a_cheap_objective_and_beats_random():
    space = SearchSpace.for_env(task="x+", mode="fast")
    hebo = drive(HEBOAgent(space, 0, 8), space, 5, 8)
    rand = drive(RandomSearch(space, 0, 8), space, 5, 8)
    hebo_best = min(j.min() for _, j, _ in hebo)
    assert hebo_best < hebo[0][1].min()  # better than its initial Sobol design
    assert hebo_best < min(j.min() for _, j, _ in rand)


def test_random_search_does_not_depend_on_batch_size():
    space = SearchSpace.for_env(task="y+", mode="fast")
    a = np.vstack([c for c, _, _ in drive(RandomSearch(space, 5, 2), space, 3, 2)])
    b = np.vstack([c for c, _, _ in drive(RandomSearch(space, 5, 3), space, 2, 3)])
    np.testing.assert_array_equal(a, b)


def test_optimizers_leave_the_global_random_state_alone():
    space = SearchSpace.for_env(task="x+", mode="fast")
    np.random.seed(123)
    expected = np.random.rand()
    np.random.seed(123)
    drive(CMAES(space, 0, 4), space, 2, 4)
    drive(HEBOAgent(space, 0, 4), space, 1, 4)
    assert np.random.rand() == expected


def test_a_private_numpy_stream_is_its_own():
    """Two streams of one seed give the same draws, each continues where it stopped, and the
    process's global state is left as it was."""
    np.random.seed(5)
    a, b = PrivateNumpyStream(3), PrivateNumpyStream(3)
    with a.active():
        first = np.random.rand(2)
    with b.active():
        other = np.random.rand(2)
    with a.active():
        second = np.random.rand(2)
    np.testing.assert_array_equal(np.concatenate([first, second]), np.random.RandomState(3).rand(4))
    np.testing.assert_array_equal(other, first)
    assert np.random.rand() == np.random.RandomState(5).rand()


def test_cmaes_needs_a_population_and_rejects_oversized_asks():
    space = SearchSpace.for_env(task="x+", mode="fast")
    with pytest.raises(ValueError, match="batch >= 2"):
        CMAES(space, 0, 1)
    with pytest.raises(ValueError, match="1..4"):
        CMAES(space, 0, 4).ask(5)
    with pytest.raises(ValueError, match="optimizer must be one of"):
        make_optimizer("bayes", space, 0, 4)


def test_hebo_copes_with_all_costs_equal(capsys):
    """Early on, every suggestion may be infeasible (J = 1): HEBO must still suggest valid new points, quietly."""
    space = SearchSpace.for_env(task="x+", mode="fast")
    agent = HEBOAgent(space, 0, 4)
    seen = []
    for _ in range(2):  # HEBO's initial design: 1 + 7 points, so the next ask fits its GP on constant costs
        coords = agent.ask(4)
        seen += [tuple(r) for r in coords]
        agent.tell(coords, np.ones(4))
    coords = agent.ask(4)
    free = agent.decode(coords)
    assert np.all(free >= space.low) and np.all(free <= space.high)
    assert len(set(seen) | {tuple(r) for r in coords}) == 12
    assert capsys.readouterr().out == ""
