"""Size rules of the package: files of at most 350 lines unless their first line says why,
functions of at most 80 lines unless their docstring documents a hot loop."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "tooluse"
MAX_FILE_LINES = 350
MAX_FUNCTION_LINES = 80


def long_functions(source: str) -> list[str]:
    """Names and lengths of the functions of ``source`` over the limit, hot loops excepted."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            lines = (node.end_lineno or node.lineno) - node.lineno + 1
            if lines > MAX_FUNCTION_LINES and "hot loop" not in (ast.get_docstring(node) or "").lower():
                out.append(f"{node.name} ({lines} lines)")
    return out


def test_no_file_is_over_350_lines_without_a_reason_at_its_top() -> None:
    long = {}
    for path in PACKAGE.rglob("*.py"):
        lines = path.read_text(encoding="utf-8").splitlines()
        if len(lines) > MAX_FILE_LINES and "over 350 lines" not in lines[0]:
            long[str(path.relative_to(PACKAGE))] = len(lines)
    assert long == {}


def test_no_function_is_over_80_lines_except_documented_hot_loops() -> None:
    long = [f"{p.relative_to(PACKAGE)}:{f}" for p in PACKAGE.rglob("*.py")
            for f in long_functions(p.read_text(encoding="utf-8"))]
    assert long == []


def test_the_rule_finds_a_long_function_and_spares_a_documented_hot_loop() -> None:
    body = "\n".join(f"    x{i} = {i}" for i in range(MAX_FUNCTION_LINES))
    plain = f"def f():\n{body}\n"
    hot = f'def g():\n    """A documented hot loop: per control step."""\n{body}\n'
    short = "def h():\n    return 1\n"
    assert long_functions(plain) == [f"f ({MAX_FUNCTION_LINES + 1} lines)"]
    assert long_functions(hot) == [] and long_functions(short) == []
