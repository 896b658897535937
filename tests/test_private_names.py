"""No test touches a private name of another module of tooluse (issue 13).

Every ``.py`` file under ``tests/`` is read as a syntax tree and refused if it
- imports an underscore name from ``tooluse`` (``from tooluse.x import _y``), or a private
  module (``tooluse.motion._kernels``) other than the one it is the unit test of
  (``test_kernels.py`` for ``_kernels``);
- reads, writes or deletes an attribute with an underscore name that ``tooluse`` defines
  (``world._carried``, ``module._private(...)``), or any underscore attribute of a ``tooluse``
  module it imported; attributes of ``self``/``cls`` and names the test file defines itself
  (its own helpers, fakes and their fields) are its own;
- names such an attribute by string in ``getattr``/``setattr``/``hasattr``/``delattr`` or
  ``monkeypatch.setattr`` (``"tooluse.x._y"`` too), or wraps one by an interrupt point
  (``"tooluse.x:_y=INT"``, ``"tooluse.x:Class._y=TERM"``: tests/interrupt_at.py).
Dunder names (``__dict__``, ``__name__``) are not private. Strings that hold code are not read.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
ATTRIBUTE_FUNCTIONS = {"getattr", "setattr", "hasattr", "delattr"}
INTERRUPT_POINT = re.compile(r"(tooluse(?:\.\w+)*):([\w.]+)")


def is_private(name: str) -> bool:
    return name.startswith("_") and name != "_" and not (name.startswith("__") and name.endswith("__"))


def tooluse_private_names(package: Path) -> set[str]:
    """Every underscore name the package defines: functions, classes, variables, attributes."""
    names: set[str] = set()
    for path in package.rglob("*.py"):
        names |= {n for n in defined_names(ast.parse(path.read_text(encoding="utf-8"))) if is_private(n)}
        names |= {part for part in path.relative_to(package.parent).with_suffix("").parts if is_private(part)}
    return names


def defined_names(tree: ast.AST) -> set[str]:
    """Names a module defines: defs, classes, assigned names, import aliases, attributes of ``self``/``cls``."""
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            names |= {a.asname for a in node.names if a.asname}
        elif (isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store)
              and isinstance(node.value, ast.Name) and node.value.id in ("self", "cls")):
            names.add(node.attr)
    return names


def private_uses(source: str, filename: str, tooluse_private: set[str]) -> list[str]:
    """``file:line: name`` for each touch of another module's private name in ``source``."""
    tree = ast.parse(source, filename)
    own = defined_names(tree)
    stem = Path(filename).stem
    modules: dict[str, str] = {}  # local name -> imported module
    found: list[tuple[int, str]] = []

    def private_module(module: str) -> str | None:
        parts = module.split(".")
        if parts[0] != "tooluse":
            return None
        bad = [p for p in parts if is_private(p) and stem != f"test{p}"]
        return bad[0] if bad else None

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.asname:
                    modules[a.asname] = a.name
                else:
                    modules[a.name.split(".")[0]] = a.name.split(".")[0]
                if private_module(a.name) is not None:
                    found.append((node.lineno, a.name))
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            if private_module(node.module) is not None:
                found.append((node.lineno, node.module))
            for a in node.names:
                modules[a.asname or a.name] = f"{node.module}.{a.name}"
                if node.module.startswith("tooluse") and is_private(a.name):
                    found.append((node.lineno, f"{node.module}.{a.name}"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            point = INTERRUPT_POINT.match(node.value)
            if point and any(is_private(p) for p in (*point[1].split("."), *point[2].split("."))):
                found.append((node.lineno, point[0]))
        elif isinstance(node, ast.Attribute) and is_private(node.attr):
            base = node.value
            if isinstance(base, ast.Name) and base.id in ("self", "cls"):
                continue
            module = modules.get(base.id) if isinstance(base, ast.Name) else None
            if module is not None and module.split(".")[0] == "tooluse":
                found.append((node.lineno, f"{module}.{node.attr}"))  # any private of a tooluse module
            elif module is None and node.attr in tooluse_private and node.attr not in own:
                found.append((node.lineno, node.attr))
        elif isinstance(node, ast.Call):
            func = node.func
            name = func.id if isinstance(func, ast.Name) else func.attr if isinstance(func, ast.Attribute) else ""
            if name not in ATTRIBUTE_FUNCTIONS:
                continue
            for arg in node.args[:2]:
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                    parts = arg.value.split(".")
                    last = parts[-1]
                    if len(parts) > 1 and parts[0] == "tooluse" and any(is_private(p) for p in parts):
                        found.append((node.lineno, arg.value))
                    elif is_private(last) and last in tooluse_private and last not in own:
                        found.append((node.lineno, arg.value))
    return [f"{filename}:{line}: {name}" for line, name in sorted(set(found))]


@pytest.fixture(scope="module")
def tooluse_private() -> set[str]:
    return tooluse_private_names(REPO / "tooluse")


def test_no_test_touches_a_private_name_of_tooluse(tooluse_private: set[str]) -> None:
    files = sorted(p for p in (REPO / "tests").rglob("*.py") if p != Path(__file__).resolve())  # this file's snippets are data
    assert len(files) > 50  # the whole suite is read
    offenders = [hit for path in files
                 for hit in private_uses(path.read_text(encoding="utf-8"), str(path.relative_to(REPO)),
                                         tooluse_private)]
    assert offenders == []


PRIVATE = {"_carried", "_turn_screw", "_collect", "_kernels"}


@pytest.mark.parametrize("snippet, line, name", [
    ("from tooluse.sim.world import _carried\n", 1, "tooluse.sim.world._carried"),
    ("from tooluse.execution import executor\nexecutor._collect(1)\n", 2, "tooluse.execution.executor._collect"),
    ("import tooluse.execution.executor as ex\nex._anything\n", 2, "tooluse.execution.executor._anything"),
    ("def test(world):\n    assert world._carried is None\n", 2, "_carried"),
    ("def test(world):\n    world._turn_screw(0.1)\n", 2, "_turn_screw"),
    ("def test(world):\n    world._carried = None\n", 2, "_carried"),
    ("def test(world):\n    getattr(world, '_carried')\n", 2, "_carried"),
    ("def test(monkeypatch):\n    monkeypatch.setattr('tooluse.execution.executor._collect', 1)\n", 2,
     "tooluse.execution.executor._collect"),
    ("from tooluse.motion._kernels import thin_svd\n", 1, "tooluse.motion._kernels"),
    ("import tooluse.motion._kernels\n", 1, "tooluse.motion._kernels"),
    ("POINTS = [\n    'tooluse.cli:_flush=TERM',\n]\n", 2, "tooluse.cli:_flush"),
    ("run('tooluse.execution.outputs:RunFolder._lock=INT')\n", 1, "tooluse.execution.outputs:RunFolder._lock"),
])
def test_the_scanner_finds_each_kind_of_touch(snippet: str, line: int, name: str) -> None:
    assert private_uses(snippet, "tests/test_bad.py", PRIVATE) == [f"tests/test_bad.py:{line}: {name}"]


@pytest.mark.parametrize("snippet", [
    "class Fake:\n    def __init__(self):\n        self._carried = 1\n    def get(self):\n        return self._carried\n",
    "def _carried():\n    pass\n\ndef test(world):\n    world._carried\n",  # the test's own helper name
    "def test(world):\n    world.__dict__, type(world).__name__\n",
    "import argparse\nargparse._SubParsersAction\n",  # not tooluse
    "from tooluse.motion._kernels import thin_svd\n",  # read as test_kernels.py: its own unit test
    "from tooluse.sim import world\nworld.carried\n",
    "POINTS = ['tooluse.cli:flush_stream=TERM', 'tooluse.execution.report:RunReport.write=INT']\n",
])
def test_the_scanner_lets_own_and_public_names_pass(snippet: str) -> None:
    assert private_uses(snippet, "tests/motion/test_kernels.py", PRIVATE) == []


def test_the_scanner_knows_the_private_names_of_tooluse(tooluse_private: set[str]) -> None:
    assert {"_main", "_kernels"} <= tooluse_private  # a function and a private module
    assert not any(name.startswith("__") and name.endswith("__") for name in tooluse_private)
