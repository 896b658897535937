"""A short real campaign for the batch tests: the demo scene, a two-action goal, one fault each."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "worlds" / "screwdriver.toml"

SHORT_SPEC = f'''
scene = "{SCENE}"
runs = 6
goal = "(at screw1 spot1)"

[[pose]]
object = "screw1"
dx = [-0.01, 0.01]

[fault]
kinds = ["displace", "slip", "drop"]
at = [1, 2]
'''


def write_spec(folder: Path, text: str = SHORT_SPEC, name: str = "spec.toml") -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def without_timings(rows: list[dict]) -> list[dict]:
    from tooluse.batch.task import VOLATILE_KEYS

    return [{k: v for k, v in r.items() if k not in VOLATILE_KEYS} for r in sorted(rows, key=lambda r: r["index"])]
