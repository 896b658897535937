"""The documentation runs: docs/python-api.md's examples and the README's commands.

The README's fenced command lines are read from README.md itself: the cheap ones
(``tooluse plan``, ``check``, ``validate``) run for real; the long ones (``run``, ``render``,
``view``, the benchmarks, ``make``) are checked to parse (``tooluse``'s own argument parser,
a tool's ``--help``, a make target that exists).
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from tooluse.cli import build_parser

ROOT = Path(__file__).resolve().parents[1]
CHEAP = {"plan", "check", "validate"}


def _fenced(path: Path, languages: set[str]) -> list[str]:
    """The fenced code blocks of a markdown file whose language is one of ``languages``."""
    text = path.read_text(encoding="utf-8")
    return [m.group(2) for m in re.finditer(r"^```(\w*)\n(.*?)^```", text, re.S | re.M)
            if m.group(1) in languages]


def _workdir(tmp_path: Path) -> Path:
    """A folder that looks like the repository's root (scenes, domain), for outputs."""
    for name in ("worlds", "domain", "tools", "Makefile"):
        (tmp_path / name).symlink_to(ROOT / name)
    return tmp_path


@pytest.mark.slow
def test_python_api_examples_run(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    blocks = _fenced(ROOT / "docs" / "python-api.md", {"python"})
    assert len(blocks) >= 5
    monkeypatch.chdir(_workdir(tmp_path))
    namespace: dict[str, object] = {"__name__": "python_api_md"}
    for i, block in enumerate(blocks):
        exec(compile(block, f"docs/python-api.md block {i + 1}", "exec"), namespace)  # noqa: S102
    assert (tmp_path / "runs" / "api-demo" / "report.json").is_file()


def readme_commands() -> list[list[str]]:
    commands = []
    for block in _fenced(ROOT / "README.md", {"", "sh", "bash", "console"}):
        for line in block.splitlines():
            words = shlex.split(line, comments=True)
            if words and (words[0] in {"tooluse", "make", "pip"} or words[0].startswith("tools/")):
                commands.append(words)
    return commands


def test_the_readme_shows_the_main_commands() -> None:
    shown = {(w[0], w[1] if len(w) > 1 else "") for w in readme_commands()}
    for command in ("plan", "run", "check", "validate", "render", "view"):
        assert ("tooluse", command) in shown, command
    assert ("make", "demo") in shown and ("make", "test") in shown


@pytest.mark.parametrize("words", [w for w in readme_commands() if w[0] == "tooluse"], ids=" ".join)
def test_readme_tooluse_commands(words: list[str], tmp_path: Path) -> None:
    try:
        build_parser().parse_args(words[1:])
    except SystemExit as exc:
        pytest.fail(f"README command does not parse: {' '.join(words)} (exit {exc.code})")
    if words[1] not in CHEAP:
        return
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, "-m", "tooluse", *words[1:]], cwd=_workdir(tmp_path),
                          capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip()


def _make_targets() -> set[str]:
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    return set(re.findall(r"^([\w-]+):", text, re.M))


@pytest.mark.parametrize("words", [w for w in readme_commands() if w[0] != "tooluse"], ids=" ".join)
def test_readme_other_commands_exist(words: list[str]) -> None:
    if words[0] == "make":
        assert set(words[1:]) <= _make_targets()
    elif words[0] == "pip":
        extras = re.findall(r"\[(.*?)\]", " ".join(words))
        pyproject = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
        for extra in ",".join(extras).split(","):
            assert re.search(rf"^{re.escape(extra.strip())} = \[", pyproject, re.M), extra
    else:
        script = ROOT / words[0]
        proc = subprocess.run([sys.executable, str(script), "--help"], capture_output=True, text=True,
                              timeout=120)
        assert proc.returncode == 0, proc.stderr
        for flag in (w.split("=")[0] for w in words[1:] if w.startswith("--")):
            assert flag in proc.stdout, f"{words[0]} has no option {flag}"
