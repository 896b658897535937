"""Imports go one way: each layer imported alone in a fresh interpreter loads nothing above it."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "tooluse"

# layer -> modules it must NOT pull in
FORBIDDEN = {
    "tooluse.errors": ["numpy", "dartpy", "scipy", "tooluse.planning", "tooluse.sim"],
    "tooluse.atoms": ["numpy", "dartpy", "scipy", "tooluse.planning", "tooluse.sim", "tooluse.errors"],
    "tooluse.machine_info": ["numpy", "dartpy", "scipy", "tooluse.planning", "tooluse.sim"],
    # shared by every layer, like tooluse.errors: standard library only
    "tooluse.bounds": ["numpy", "dartpy", "scipy", "tooluse.planning", "tooluse.sim", "tooluse.motion"],
    "tooluse.input_files": ["numpy", "dartpy", "scipy", "tooluse.planning", "tooluse.sim", "tooluse.scene"],
    "tooluse.planning": ["numpy", "scipy", "dartpy", "networkx", "tooluse.sim", "tooluse.motion"],
    "tooluse.geometry": ["dartpy", "tooluse.sim", "tooluse.motion", "tooluse.planning", "matplotlib"],
    "tooluse.motion": ["dartpy", "tooluse.sim", "tooluse.planning", "tooluse.skills", "matplotlib"],
    "tooluse.transit": ["dartpy", "tooluse.sim", "tooluse.planning", "tooluse.skills", "matplotlib", "ompl"],
    "tooluse.scene": ["dartpy", "tooluse.sim", "tooluse.planning", "matplotlib"],
    "tooluse.perception": ["dartpy", "tooluse.sim", "tooluse.planning", "matplotlib"],
    "tooluse.snapshot": ["dartpy", "tooluse.sim", "tooluse.perception", "tooluse.planning", "matplotlib"],
    # the simulator and perception meet only in tooluse.snapshot
    "tooluse.sim": ["tooluse.perception", "tooluse.planning", "tooluse.skills", "tooluse.execution"],
    "tooluse.batch": ["ray", "numpy", "dartpy", "tooluse.execution"],
    # the batch layer itself loads Ray only when a batch runs on it
    "tooluse.batch.runner": ["ray", "pyarrow", "matplotlib"],
    "tooluse.batch.summary": ["ray", "numpy", "dartpy"],
}


def test_the_cli_does_not_load_ray() -> None:
    """Building the parser (every command, batch included) and planning never import Ray."""
    code = (
        "import sys, tooluse.cli\n"
        "tooluse.cli.build_parser()\n"
        "tooluse.cli.main(['plan', 'worlds/screwdriver.toml'])\n"
        "print(','.join(m for m in ('ray', 'pyarrow') if m in sys.modules), file=sys.stderr)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=PACKAGE.parent)
    assert out.stderr.strip() == ""


@pytest.mark.parametrize("layer", sorted(FORBIDDEN))
def test_layer_imports_nothing_above_it(layer: str) -> None:
    code = (
        f"import sys, {layer}\n"
        f"bad = [m for m in {FORBIDDEN[layer]!r} if m in sys.modules]\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"{layer} imported {out.stdout.strip()}"


def _imports(path: Path, top_level: bool = False) -> set[str]:
    """Modules imported anywhere in the file (or only at module level)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names: set[str] = set()
    for node in tree.body if top_level else ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module.split(".")[0])
    return names


def test_only_sim_imports_dartpy() -> None:
    offenders = [
        str(p.relative_to(PACKAGE))
        for p in PACKAGE.rglob("*.py")
        if "dartpy" in _imports(p) and p.relative_to(PACKAGE).parts[0] != "sim"
    ]
    assert offenders == []


def test_sim_never_imports_perception() -> None:
    """Also the imports inside functions: the simulator's own rules (seating) are its own."""
    offenders = [
        str(p.relative_to(PACKAGE))
        for p in (PACKAGE / "sim").rglob("*.py")
        if any(n == "tooluse.perception" or n.startswith("tooluse.perception.") for n in _full_imports(p))
    ]
    assert offenders == []


def _full_imports(path: Path) -> set[str]:
    """The full dotted names a module imports, at any depth of its code."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names.update(f"{node.module}.{a.name}" for a in node.names)
    return names


def test_planning_is_standard_library_only() -> None:
    allowed = set(sys.stdlib_module_names) | {"tooluse"}
    offenders = {
        str(p.relative_to(PACKAGE)): sorted(_imports(p) - allowed)
        for p in (PACKAGE / "planning").rglob("*.py")
        if _imports(p) - allowed
    }
    assert offenders == {}


def test_only_the_ray_pool_imports_ray_and_lazily() -> None:
    users = {str(p.relative_to(PACKAGE)) for p in PACKAGE.rglob("*.py") if "ray" in _imports(p)}
    assert users == {"batch/ray_pool.py"}
    assert "ray" not in _imports(PACKAGE / "batch" / "ray_pool.py", top_level=True)


def test_matplotlib_only_in_plotting() -> None:
    offenders = [
        str(p.relative_to(PACKAGE))
        for p in PACKAGE.rglob("*.py")
        if "matplotlib" in _imports(p) and p.name not in {"plot.py", "render.py", "plan_graph.py"}
    ]
    assert offenders == []
