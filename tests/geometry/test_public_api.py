"""The geometry package's public surface is curated and importable."""

from __future__ import annotations

import subprocess
import sys

import tooluse.geometry as geometry


def test_every_name_in_all_exists() -> None:
    assert len(geometry.__all__) == len(set(geometry.__all__))
    for name in geometry.__all__:
        assert hasattr(geometry, name), name


def test_geometry_imports_only_numpy_scipy_stdlib() -> None:
    code = (
        "import sys, tooluse.geometry\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in "
        "('dartpy', 'matplotlib', 'networkx') or (m.startswith('tooluse.') and not "
        "(m.startswith('tooluse.geometry') or m == 'tooluse.errors')))\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""
