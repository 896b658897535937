"""The documentation runs: docs/python-api.md's examples and the README's commands.

The README's fenced command lines are read from README.md itself: the cheap ones
(``tooluse plan``, ``check``, ``validate``) run for real; the long ones (``run``, ``render``,
``view``, the benchmarks, ``make``) are checked to parse (``tooluse``'s own argument parser,
a tool's ``--help``, a make target that exists).
"""

from __future__ import annotations

import functools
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
    """A folder that looks like the repository's root after ``make demo`` (scenes, domain,
    and the ``runs`` folder that ``make demo`` makes: ``--out`` creates only its last folder)."""
    for name in ("worlds", "domain", "tools", "Makefile"):
        (tmp_path / name).symlink_to(ROOT / name)
    (tmp_path / "runs").mkdir()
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


def commands(doc: str) -> list[list[str]]:
    """The command lines of a document's fenced shell blocks, split as a shell would."""
    out = []
    for block in _fenced(ROOT / doc, {"", "sh", "bash", "console"}):
        for line in block.splitlines():
            words = shlex.split(line, comments=True)
            if words and (words[0] in {"tooluse", "make", "pip"} or words[0].startswith("tools/")):
                out.append(words)
    return out


def readme_commands() -> list[list[str]]:
    return commands("README.md")


def test_the_readme_is_a_front_page() -> None:
    assert (ROOT / "README.md").stat().st_size < 10_000


def _anchors(path: Path) -> set[str]:
    """GitHub's heading anchors: lower case, punctuation dropped, spaces as hyphens."""
    headings = re.findall(r"^#+ (.*)$", path.read_text(encoding="utf-8"), re.M)
    return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-") for h in headings}


@pytest.mark.parametrize("doc", ["README.md", *sorted(f"docs/{p.name}" for p in (ROOT / "docs").glob("*.md"))])
def test_links_between_documents_resolve(doc: str) -> None:
    path = ROOT / doc
    for target, anchor in re.findall(r"\]\(([^)#\s:]*)(?:#([\w-]+))?\)", path.read_text(encoding="utf-8")):
        file = (path.parent / target).resolve() if target else path
        if file.name in OTHER_HELPERS_DOCS and file.parent == ROOT / "docs" and not file.exists():
            continue
        assert file.exists(), f"{doc}: link to {target}"
        if anchor and file.suffix == ".md":
            assert anchor in _anchors(file), f"{doc}: link to {target}#{anchor}"


#: Documents the README links to that other work adds (they exist once it is merged).
OTHER_HELPERS_DOCS = {"planner.md", "batch.md", "outputs-and-interrupts.md", "scene-checks.md"}


def test_the_readme_shows_the_main_commands() -> None:
    shown = {(w[0], w[1] if len(w) > 1 else "") for w in readme_commands()}
    for command in ("plan", "run", "check", "validate", "render", "view"):
        assert ("tooluse", command) in shown, command
    assert ("make", "demo") in shown and ("make", "test") in shown


DOCS = ["README.md", *sorted(f"docs/{p.name}" for p in (ROOT / "docs").glob("*.md"))]


@pytest.mark.parametrize(("doc", "words"), [(d, w) for d in DOCS for w in commands(d) if w[0] == "tooluse"],
                         ids=lambda v: " ".join(v) if isinstance(v, list) else v)
def test_documented_tooluse_commands_parse(doc: str, words: list[str]) -> None:
    try:
        build_parser().parse_args(words[1:])
    except SystemExit as exc:
        pytest.fail(f"{doc}: command does not parse: {' '.join(words)} (exit {exc.code})")


def test_readme_cheap_commands_run_in_order(tmp_path: Path) -> None:
    """``plan``, ``check`` and ``validate`` run for real, in the README's order (a later
    command may read what an earlier one wrote), in a copy of the repository's layout."""
    work = _workdir(tmp_path)
    cheap = [w for w in readme_commands() if w[0] == "tooluse" and w[1] in CHEAP]
    assert {w[1] for w in cheap} == CHEAP
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    for words in cheap:
        proc = subprocess.run([sys.executable, "-m", "tooluse", *words[1:]], cwd=work,
                              capture_output=True, text=True, env=env, timeout=300)
        assert proc.returncode == 0, f"{' '.join(words)}: {proc.stderr}"
        if "-o" in words:  # the plan goes to the file instead of stdout
            assert proc.stdout == "" and (work / words[words.index("-o") + 1]).read_text().strip()
        else:
            assert proc.stdout.strip(), " ".join(words)


def test_readme_plan_output_is_what_plan_prints(tmp_path: Path) -> None:
    shown = next(b for b in _fenced(ROOT / "README.md", {""}) if b.startswith("(pick"))
    proc = subprocess.run([sys.executable, "-m", "tooluse", "plan", "worlds/screwdriver.toml"],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == shown


@pytest.mark.slow
def test_readme_python_example_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (block,) = _fenced(ROOT / "README.md", {"python"})
    monkeypatch.chdir(_workdir(tmp_path))
    namespace: dict[str, object] = {}
    exec(compile(block, "README.md", "exec"), namespace)  # noqa: S102
    report = namespace["report"]
    assert getattr(report, "success") is True
    assert (tmp_path / "runs" / "demo" / "report.json").is_file()


def _make_targets() -> set[str]:
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    return set(re.findall(r"^([\w-]+):", text, re.M))


_OTHER = [w for doc in DOCS for w in commands(doc) if w[0] != "tooluse"]


@pytest.mark.parametrize("words", _OTHER, ids=" ".join)
def test_documented_make_pip_and_tool_commands_exist(words: list[str]) -> None:
    if words[0] == "make":
        assert set(words[1:]) <= _make_targets()
    elif words[0] == "pip":
        extras = re.findall(r"\[(.*?)\]", " ".join(words))
        pyproject = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
        for extra in ",".join(extras).split(","):
            assert re.search(rf"^{re.escape(extra.strip())} = \[", pyproject, re.M), extra
    else:
        usage = _help(words[0])
        for flag in (w.split("=")[0] for w in words[1:] if w.startswith("--")):
            assert flag in usage, f"{words[0]} has no option {flag}"


@functools.lru_cache(maxsize=None)
def _help(script: str) -> str:
    proc = subprocess.run([sys.executable, str(ROOT / script), "--help"], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout
