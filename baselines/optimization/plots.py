"""Convergence plots: one run's best reward so far, and several optimisers' median curves."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from oripixel_gym.core.constants import COST_UNITS  # noqa: E402
from oripixel_gym.core.metrics import infeasible_cost  # noqa: E402

from .journal import best_so_far  # noqa: E402

# The reward of a set that was not scored (infeasible or unhealthy), in each of J's units.
INFEASIBLE_REWARDS = tuple(-infeasible_cost(units) for units in COST_UNITS)


def _focus(ax, values: np.ndarray, reference: tuple[str, float] | None) -> float | None:
    """Limit the y axis to the rewards of scored trials (the reward of infeasible ones would flatten
    them); returns the lower limit, or None if nothing was scored."""
    values = np.asarray(values, float)
    shown = values[np.isfinite(values) & ~np.isin(values, INFEASIBLE_REWARDS)]
    if reference is not None:
        shown = np.append(shown, reference[1])
    if shown.size == 0:
        return None
    lo, hi = shown.min(), shown.max()
    pad = 0.08 * (hi - lo) if hi > lo else 0.1 * max(abs(hi), 1e-3)
    ax.set_ylim(lo - pad, hi + pad)
    return lo - pad


def _save(fig, path: Path) -> None:
    tmp = path.with_name(path.stem + ".tmp" + path.suffix)
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    os.replace(tmp, path)


def plot_convergence(records: list[dict[str, Any]], path: Path, title: str,
                     reference: tuple[str, float] | None = None) -> None:
    """Best reward so far (line) and every evaluation's reward (dots).

    The y axis covers the simulated trials; infeasible suggestions (not simulated) are
    crosses along its bottom edge. ``records`` in index order; ``reference`` is an optional
    (label, reward) horizontal line.
    """
    fig, ax = plt.subplots(figsize=(7, 4.2))
    n = np.arange(1, len(records) + 1)
    rewards = np.array([r["reward"] for r in records], dtype=float)
    feasible = np.array([bool(r["feasible"]) for r in records], dtype=bool)
    if reference is not None:
        ax.axhline(reference[1], color="C3", ls="--", lw=1, label=reference[0])
    if len(records):
        bottom = _focus(ax, rewards, reference)
        ax.plot(n[feasible], rewards[feasible], ".", color="0.45", label="evaluation")
        ax.plot(n[~feasible], rewards[~feasible] if bottom is None else np.full((~feasible).sum(), bottom), "x",
                color="0.6", ms=4, clip_on=False, label="infeasible (not simulated)")
        ax.step(n, best_so_far(records), where="post", color="C0", lw=2, label="best so far")
    _finish(fig, ax, path, "reward = -J", title)


def plot_median_curves(curves: Mapping[str, np.ndarray], path: Path, title: str,
                       reference: tuple[str, float] | None = None) -> None:
    """Median (line) and range over seeds (band) of best-so-far curves, one per optimiser.

    ``curves[name]`` has shape (seeds, evaluations); the y axis covers the rewards of scored trials.
    """
    fig, ax = plt.subplots(figsize=(7, 4.2))
    _focus(ax, np.concatenate([np.asarray(c, float).ravel() for c in curves.values()]), reference)
    for k, (name, runs) in enumerate(curves.items()):
        runs = np.asarray(runs, float)
        n = np.arange(1, runs.shape[1] + 1)
        ax.plot(n, np.median(runs, axis=0), color=f"C{k}", lw=2, label=f"{name} (median of {runs.shape[0]})")
        ax.fill_between(n, runs.min(axis=0), runs.max(axis=0), color=f"C{k}", alpha=0.15, lw=0)
    if reference is not None:
        ax.axhline(reference[1], color="k", ls="--", lw=1, label=reference[0])
    _finish(fig, ax, path, "best reward so far", title)


def _finish(fig, ax, path: Path, ylabel: str, title: str) -> None:
    """Labels, grid and legend shared by both plots, then write the figure."""
    ax.set_xlabel("evaluations")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    _save(fig, path)
