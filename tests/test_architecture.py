"""The package's shape: small files, and imports that only go down the layers."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).parents[1] / "src" / "taskdecomp"
#: lowest first; a module may import its own layer and the ones below it
LAYERS = [
    {"errors", "files", "inputs", "outputs", "cachefile", "reward_names"},
    {"scene"},
    {"task", "ltl", "registry"},
    {"simulator"},
    {"abstraction"},
    {"planner"},
    {"reward", "wrappers", "observations", "curriculum"},
    {"verify"},
    {"problem"},
    {"train"},
    {"experiments", "executor"},
    {"web"},
    {"cli", "__main__"},
]
LEVEL = {name: level for level, names in enumerate(LAYERS) for name in names}
MODULES = sorted(p for p in SRC.rglob("*.py") if p.name != "__init__.py" or p.parent != SRC)


def _top(path: Path) -> str:
    return path.relative_to(SRC).parts[0].removesuffix(".py")


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_no_module_imports_a_layer_above_its_own(path):
    own = LEVEL[_top(path)]
    for node in ast.walk(ast.parse(path.read_text())):
        if (
            isinstance(node, ast.ImportFrom)
            and node.module
            and node.module.startswith("taskdecomp.")
        ):
            target = node.module.split(".")[1]
            assert LEVEL[target] <= own, (
                f"{path.relative_to(SRC)} imports {node.module} (line {node.lineno})"
            )


def test_no_source_file_is_over_400_lines():
    long = {
        str(p.relative_to(SRC)): n for p in MODULES if (n := len(p.read_text().splitlines())) > 400
    }
    assert long == {}


def test_a_second_copy_of_the_package_module_leaves_imports_working():
    """pytest's doctests import ``taskdecomp/__init__.py`` afresh: its import hooks must not
    stack with the first copy's (they asked each other for the spec, without end)."""
    import subprocess
    import sys

    import taskdecomp

    script = (
        "import importlib.util, sys\n"
        "import taskdecomp\n"
        f"spec = importlib.util.spec_from_file_location('taskdecomp_again', {taskdecomp.__file__!r})\n"
        "spec.loader.exec_module(importlib.util.module_from_spec(spec))\n"
        "import gymnasium, textworld.generator.data\n"
        "hooks = [f for f in sys.meta_path if getattr(type(f), 'TASKDECOMP_HOOK', False)]\n"
        "assert hooks == [], hooks\n"
        "assert 'taskdecomp/Medium-Dense-v0' in gymnasium.registry\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr[-2000:]


def test_networkx_runs_only_when_used_and_then_whole():
    # MiniGrid's package imports networkx for an env of its own; a plan never uses it
    code = (
        "import sys, taskdecomp, minigrid\n"
        "print('networkx.algorithms' in sys.modules)\n"
        "import networkx.algorithms.shortest_paths as paths\n"  # a submodule: the package first
        "import networkx as nx\n"
        "g = nx.Graph(); g.add_edge(1, 2)\n"
        "print(nx.shortest_path(g, 1, 2) == [1, 2], 'networkx.algorithms' in sys.modules)\n"
        "import textworld.generator.world\n"  # which reads networkx.Graph as it is defined
        "print(type(sys.modules['networkx']).__name__)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True, env={**os.environ, "PYTHONPATH": str(SRC.parent)})  # fmt: skip
    assert done.stdout.split() == ["False", "True", "True", "module"]
