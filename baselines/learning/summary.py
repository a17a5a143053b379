"""The figures of ``oripixel-evaluate-goal``'s ``summary.json`` and ``table.md`` from its episode records."""

from __future__ import annotations

from typing import Any

import numpy as np


def summarize(records: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Per controller, per object and over all objects: success rate and mean / median figures."""
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in records:
        groups.setdefault((r["controller"], r["object"]), []).append(r)
        groups.setdefault((r["controller"], "all"), []).append(r)
    summary: dict[str, dict[str, Any]] = {}
    for (controller, obj), rs in sorted(groups.items()):
        times = [r["time_to_goal_s"] for r in rs if r["time_to_goal_s"] is not None]
        row = {"episodes": len(rs), "success_rate": float(np.mean([r["success"] for r in rs])),
               "mean_final_distance_mm": float(np.mean([r["final_distance_mm"] for r in rs])),
               "median_final_distance_mm": float(np.median([r["final_distance_mm"] for r in rs])),
               "mean_final_yaw_error_deg": float(np.mean([r["final_yaw_error_deg"] for r in rs])),
               "mean_time_to_goal_s": float(np.mean(times)) if times else None,
               "left_surface": int(sum(r["object_left_surface"] for r in rs)),
               "unhealthy": int(sum(not r["healthy"] for r in rs))}
        for name in ("completion", "tracking_error_mm"):  # on a path of waypoints
            values = [r[name] for r in rs if name in r]
            if values:
                row[f"mean_{name}"] = float(np.mean(values))
        for name in ("z_std_mm", "tilt_std_rad", "max_tilt_rad"):
            values = [r[name] for r in rs if name in r]
            row[f"mean_{name}"] = float(np.mean(values)) if values else None
        summary.setdefault(controller, {})[obj] = row
    return summary


def _fmt(value: Any, digits: int = 2) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def table_markdown(summary: dict[str, dict[str, Any]]) -> str:
    """``table.md``: one row per controller and object of :func:`summarize`."""
    lines = ["| controller | object | episodes | success rate | mean final error [mm] | median [mm] "
             "| mean yaw error [deg] | mean time to goal [s] | z std [mm] | roll/pitch std [rad] | left surface |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for controller, objects in summary.items():
        for obj, r in objects.items():
            lines.append(f"| {controller} | {obj} | {r['episodes']} | {r['success_rate']:.2f} | "
                         f"{_fmt(r['mean_final_distance_mm'], 1)} | {_fmt(r['median_final_distance_mm'], 1)} | "
                         f"{_fmt(r['mean_final_yaw_error_deg'], 1)} | {_fmt(r['mean_time_to_goal_s'])} | "
                         f"{_fmt(r['mean_z_std_mm'])} | {_fmt(r['mean_tilt_std_rad'], 4)} | {r['left_surface']} |")
    return "\n".join(lines) + "\n"
