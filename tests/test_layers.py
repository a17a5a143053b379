"""The layers: the hardware path and the core run without MuJoCo and import nothing of the simulation."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "oripixel_gym"
SIMULATION_LAYERS = ("sim", "envs", "virtual", "experiments")
CORE_MODULES = sorted(".".join(p.relative_to(PACKAGE.parent).with_suffix("").parts).removesuffix(".__init__")
                      for p in (PACKAGE / "core").rglob("*.py"))


def loaded_modules(*modules: str) -> set[str]:
    """The modules a fresh interpreter holds after importing ``modules``."""
    code = "import sys\n" + "".join(f"import {m}\n" for m in modules) + "print('\\n'.join(sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    return set(out.split())


def simulation_modules(loaded: set[str]) -> list[str]:
    return sorted(m for m in loaded if m == "mujoco" or m.startswith("mujoco.")
                  or any(m.startswith(f"oripixel_gym.{layer}") for layer in ("sim", "envs")))


def test_the_hardware_envs_import_no_simulator():
    loaded = loaded_modules("oripixel_gym.real.env", "oripixel_gym.real.goal_env")
    assert "oripixel_gym.real.goal_env" in loaded
    assert simulation_modules(loaded) == []


def test_the_core_imports_no_mujoco():
    loaded = loaded_modules("oripixel_gym.core", *CORE_MODULES)
    assert "oripixel_gym.core.objects.cloth" in loaded
    assert simulation_modules(loaded) == []


def imports_of(path: Path, *, in_functions: bool) -> list[tuple[int, str]]:
    """(line, absolute module) of every import in ``path`` but those under ``if TYPE_CHECKING:`` (annotations
    only) and, unless ``in_functions``, those inside functions."""
    package = ".".join(path.relative_to(PACKAGE.parent).with_suffix("").parts[:-1])
    found = []

    class Imports(ast.NodeVisitor):
        def visit_If(self, node):
            if not (isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING"):
                self.generic_visit(node)

        def visit_FunctionDef(self, node):
            if in_functions:
                self.generic_visit(node)

        visit_AsyncFunctionDef = visit_FunctionDef

        def visit_Import(self, node):
            found.extend((node.lineno, alias.name) for alias in node.names)

        def visit_ImportFrom(self, node):
            base = package.rsplit(".", node.level - 1)[0] if node.level else ""
            found.append((node.lineno, ".".join(p for p in (base, node.module) if p)))

    Imports().visit(ast.parse(path.read_text()))
    return found


def in_simulation_layer(module: str) -> bool:
    return module == "mujoco" or any(module == f"oripixel_gym.{layer}" or module.startswith(f"oripixel_gym.{layer}.")
                                     for layer in SIMULATION_LAYERS)


@pytest.mark.parametrize("layer", ["core", "real"])
def test_core_and_hardware_files_import_nothing_of_the_simulation(layer):
    """No module-level import of MuJoCo, sim/, envs/, virtual/ or experiments/ in core/ and real/; none at
    all in real/ and in core/ outside the objects, which import MuJoCo and their simulator inside the
    methods that build and name them."""
    offending = []
    for path in sorted((PACKAGE / layer).rglob("*.py")):
        for line, module in imports_of(path, in_functions=path.parent.name != "objects"):
            if in_simulation_layer(module):
                offending.append(f"{path.relative_to(PACKAGE.parent)}:{line} imports {module}")
    assert offending == []
