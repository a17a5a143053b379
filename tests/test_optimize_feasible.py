"""The optimisers that keep to the IK workspace (no simulation): the workspace test, hebo-feasible
(feasible design, constrained acquisition, asking ahead, restore) and hebo-cmaes (the handover to a
local CMA-ES, its restarts, restore across the handover)."""

from __future__ import annotations

import numpy as np
import pytest
from test_optimize_space import bowl

from baselines.optimization.feasibility import Workspace
from baselines.optimization.optimizers import CMAES, make_optimizer
from baselines.optimization.portfolio import STALL_GENERATIONS, HEBOThenCMAES, LocalCMAES
from baselines.optimization.space import SearchSpace
from baselines.optimization.workspace_hebo import WorkspaceHEBO


def workspace_of(task: str, mode: str) -> tuple[SearchSpace, Workspace]:
    space = SearchSpace.for_env(task=task, mode=mode)
    return space, Workspace.for_env(space, task=task, mode=mode)


@pytest.mark.parametrize("task,mode", [("x+", "fast"), ("cw", "rotation"), ("y-", "smooth")])
def test_the_vectorised_violation_agrees_with_the_envs_test(task, mode):
    space, workspace = workspace_of(task, mode)
    free = space.low + np.random.default_rng(0).random((600, space.dim)) * (space.high - space.low)
    inside = np.array([workspace.contains(x) for x in free])
    violation = workspace.violation(free)
    assert 0 < inside.sum() < len(free) and np.all((violation >= 0) & (violation <= 1))
    assert not np.any(inside & (violation > 0))  # the sampled test never rejects a feasible set
    assert np.mean(inside == (violation == 0)) > 0.99


def drive_ahead(opt, space, rounds: int, batch: int):
    """The runner's order for an optimiser that asks ahead: ask 0; then ask k + 1 (pending k), tell k.
    Returns the asked batches, their costs and the state after each ask."""
    asked, costs, states = [opt.ask(batch)], [], [opt.state()]
    for k in range(rounds):
        asked.append(opt.ask(batch, pending=asked[k]))
        states.append(opt.state())
        costs.append(bowl(space, opt.decode(asked[k])))
        opt.tell(asked[k], costs[k])
    return asked, costs, states


def test_hebo_feasible_suggests_inside_the_workspace_and_restores_exactly():
    """Initial design of 4, batches of 4, asked ahead: every suggestion feasible, none repeated, the same
    for the same seed; a fresh optimiser restored with two batches outstanding asks what the original does."""
    space, workspace = workspace_of("x+", "fast")
    a = drive_ahead(WorkspaceHEBO(space, 3, 4, workspace, initial=4), space, 3, 4)
    b = drive_ahead(WorkspaceHEBO(space, 3, 4, workspace, initial=4), space, 3, 4)
    for x, y in zip(a[0], b[0]):
        np.testing.assert_array_equal(x, y)
    rows = np.vstack(a[0])
    assert all(workspace.contains(x) for x in rows) and len({tuple(x) for x in rows}) == len(rows)
    assert np.all(rows >= space.low) and np.all(rows <= space.high)

    original = WorkspaceHEBO(space, 3, 4, workspace, initial=4)
    asked, costs, states = drive_ahead(original, space, 2, 4)  # batches 0..2 asked, 0 and 1 told
    restored = WorkspaceHEBO(space, 3, 4, workspace, initial=4)
    restored.restore([(asked[0], costs[0])], asked[2], states[2])  # interrupted while batch 1 ran, 2 asked
    restored.tell(asked[1], costs[1])
    np.testing.assert_array_equal(restored.ask(4, pending=asked[2]), original.ask(4, pending=asked[2]))


def test_hebo_feasible_tells_the_gp_feasible_points_only_and_keeps_clear_of_pending():
    space, workspace = workspace_of("x+", "fast")
    opt = WorkspaceHEBO(space, 0, 4, workspace, initial=4)
    coords = opt.ask(4)
    outside = space.high.copy()  # the largest amplitudes at the highest rest: outside the workspace
    assert not workspace.contains(outside)
    opt.tell(np.vstack([coords, outside]), np.append(bowl(space, coords), 1.0))
    assert len(opt.hebo.y) == 4
    pending = opt.ask(4)
    with_pending = opt.ask(4, pending=pending)
    assert not {tuple(x) for x in with_pending} & {tuple(x) for x in pending}
    assert len(opt.hebo.y) == 4 and len(opt.hebo.X) == 4  # the liar is gone after the step


def test_hebo_cmaes_hands_over_to_a_local_cmaes_and_restores_across_it():
    """Handover after 8 suggestions (initial 4, batches of 4): HEBO asks ahead, CMA-ES does not; CMA-ES
    starts at the best point told, its candidates stay in the workspace; a fresh optimiser restored
    after the handover asks the same next generation."""
    space, workspace = workspace_of("y+", "fast")

    def new():
        return make_optimizer("hebo-cmaes", space, 2, 4, initial=4, handover=8, workspace=workspace)

    def run(opt, rounds):
        asked, told, states = [opt.ask(4)], [], [opt.state()]
        for k in range(rounds):
            if opt.asks_ahead():
                asked.append(opt.ask(4, pending=asked[k]))
                states.append(opt.state())
            told.append((asked[k], bowl(space, opt.decode(asked[k]))))
            opt.tell(*told[-1])
            if len(asked) == k + 1:
                asked.append(opt.ask(4))
                states.append(opt.state())
        return asked, told, states

    original = new()
    assert isinstance(original, HEBOThenCMAES) and original.asks_ahead()
    asked, told, states = run(original, 4)
    assert not original.in_hebo_phase and not original.asks_ahead() and original.local is not None
    costs = np.concatenate([c for _, c in told[:2]])
    best = np.vstack([x for x, _ in told[:2]])[int(np.argmin(costs))]
    np.testing.assert_allclose(original.local.es.x0, (best - space.low) / (space.high - space.low))
    cma_rows = np.vstack(asked[2:])
    assert all(workspace.contains(x) for x in cma_rows)
    assert np.max(np.abs(cma_rows - best) / (space.high - space.low)) < 0.5  # a local search around it
    restored = new()
    restored.restore(told[:3], asked[3], states[3])  # interrupted while CMA-ES's second generation ran
    restored.tell(*told[3])
    np.testing.assert_array_equal(restored.ask(4), asked[4])


def test_hebo_observes_warm_start_points():
    space, workspace = workspace_of("x+", "fast")
    points = space.low + np.random.default_rng(0).random((3, space.dim)) * (space.high - space.low)
    agent = make_optimizer("hebo", space, 0, 4, initial=6)
    agent.warm(points, bowl(space, points))
    assert len(agent.hebo.y) == 3 and agent.hebo.rand_sample == 6


def test_local_cmaes_converges_on_a_stall_and_cmaes_starts_at_a_warm_point():
    space, workspace = workspace_of("x+", "fast")
    x0 = np.full(space.dim, 0.3)
    local = LocalCMAES(space, workspace, x0, 0.05, 4, seed=1)
    for _ in range(STALL_GENERATIONS + 1):
        local.tell(local.ask(4), np.ones(4))
    assert local.converged
    cmaes = CMAES(space, 0, 4)
    warm = np.array([[0.2] * space.dim, [0.7] * space.dim])
    cmaes.warm(warm, np.array([1.0, 0.5]))
    np.testing.assert_allclose(cmaes._es.mean, warm[1])
