"""Write modified copies of the demo scene for tests (paths made absolute)."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "worlds" / "screwdriver.toml"


def demo_text() -> str:
    text = DEMO.read_text(encoding="utf-8")
    text = text.replace('urdf = "robots/lwa4d.urdf"', f'urdf = "{ROOT / "worlds/robots/lwa4d.urdf"}"')
    return text.replace('domain = "../domain/tooluse.pddl"', f'domain = "{ROOT / "domain/tooluse.pddl"}"')


def write_scene(tmp_path: Path, *replacements: tuple[str, str], name: str = "scene.toml") -> Path:
    """The demo scene with each (regex, replacement) applied once; fails if one does not match."""
    text = demo_text()
    for pattern, repl in replacements:
        text, n = re.subn(pattern, repl, text, count=1, flags=re.MULTILINE)
        assert n == 1, f"pattern {pattern!r} not found in the demo scene"
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path
