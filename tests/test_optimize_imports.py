"""The modules of baselines/ import one another one way: no import loop, not even a deferred one."""

from __future__ import annotations

import ast
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def baselines_imports() -> dict[str, set[str]]:
    """Module (dotted, below baselines) -> the baselines modules it imports anywhere in its source (top level
    or inside a function)."""
    paths = {".".join(p.relative_to(REPO / "baselines").with_suffix("").parts): p
             for p in (REPO / "baselines").rglob("*.py") if p.name != "__init__.py"}
    graph = {}
    for name, path in sorted(paths.items()):
        package = name.split(".")[:-1]
        found = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level >= 1:
                base = package[:len(package) - (node.level - 1)]
                if node.module:
                    found.add(".".join(base + node.module.split(".")))
                found |= {".".join(base + ([node.module] if node.module else []) + [a.name]) for a in node.names}
            elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("baselines."):
                module = node.module.split(".", 1)[1]
                found |= {module} | {f"{module}.{a.name}" for a in node.names}
            elif isinstance(node, ast.Import):
                found |= {a.name.split(".", 1)[1] for a in node.names if a.name.startswith("baselines.")}
        graph[name] = found & set(paths)
    return graph


def import_loop(graph: dict[str, set[str]]) -> list[str] | None:
    """One loop of ``graph`` as a path of modules, or None."""
    state: dict[str, str] = {}

    def visit(node: str, path: list[str]) -> list[str] | None:
        state[node] = "open"
        for dep in sorted(graph[node]):
            if state.get(dep) == "open":
                return path[path.index(dep):] + [dep] if dep in path else [node, dep]
            if dep not in state and (loop := visit(dep, path + [dep])):
                return loop
        state[node] = "done"
        return None

    for start in sorted(graph):
        if start not in state and (loop := visit(start, [start])):
            return loop
    return None


def test_no_import_loop_in_baselines():
    graph = baselines_imports()
    assert graph["optimization.hebo_agent"] == {"optimization.optimizer_base", "optimization.space"}
    assert "optimization.hebo_agent" not in graph["optimization.optimizer_base"]
    assert import_loop(graph) is None, " -> ".join(import_loop(graph))

