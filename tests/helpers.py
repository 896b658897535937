"""Shared test helpers: the demo scene and modified copies of it.

The demo scene's ``urdf`` and ``domain`` are relative to the scene file's
folder, so a copy written elsewhere (``tmp_path``) gets both rewritten to
absolute paths; every other line is kept as written.
"""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEMO_SCENE = ROOT / "worlds" / "screwdriver.toml"
DEMO_URDF = ROOT / "worlds" / "robots" / "lwa4d.urdf"
DEMO_DOMAIN = ROOT / "domain" / "tooluse.pddl"

__all__ = ["ROOT", "DEMO_SCENE", "DEMO_URDF", "DEMO_DOMAIN", "demo_scene_text", "write_scene", "screw_table"]


def demo_scene_text() -> str:
    """The demo scene's TOML with ``urdf`` and ``domain`` made absolute."""
    text = DEMO_SCENE.read_text(encoding="utf-8")
    text = _replace_once(text, 'urdf = "robots/lwa4d.urdf"', f'urdf = "{DEMO_URDF.as_posix()}"')
    return _replace_once(
        text, 'domain = "../domain/tooluse.pddl"', f'domain = "{DEMO_DOMAIN.as_posix()}"'
    )


def _replace_once(text: str, old: str, new: str) -> str:
    count = text.count(old)
    if count != 1:
        raise AssertionError(f"expected exactly one {old!r} in the scene text, found {count}")
    return text.replace(old, new)


def write_scene(
    tmp_path: Path,
    *replacements: tuple[str, str],
    prepend: str = "",
    append: str = "",
    name: str = "scene.toml",
) -> Path:
    """Write a modified copy of the demo scene into ``tmp_path``; return its path.

    Each ``(old, new)`` replacement must match exactly once in the (absolute-path)
    demo text, so a test cannot silently edit nothing. ``prepend`` goes before the
    first line (top-level keys), ``append`` after the last (new tables).
    """
    text = demo_scene_text()
    for old, new in replacements:
        text = _replace_once(text, old, new)
    path = tmp_path / name
    path.write_text(prepend + text + append, encoding="utf-8")
    return path


def screw_table(name: str, xyz: tuple[float, float, float]) -> str:
    """A ``[[screw]]`` table like the demo's screw1 (hex4, 16 mm), standing head up at ``xyz`` (its tip)."""
    return (f'[[screw]]\nname = "{name}"\nxyz = [{xyz[0]}, {xyz[1]}, {xyz[2]}]\nrpy = [0.0, 0.0, 0.0]\n'
            "length = 0.016\nradius = 0.002\nhead_radius = 0.0045\nhead_height = 0.004\npitch = 0.005\n"
            'drive = "hex4"\nmass = 0.005\n')
