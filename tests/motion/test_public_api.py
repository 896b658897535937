"""The motion package's public surface and its import discipline."""

from __future__ import annotations

import subprocess
import sys

import tooluse.motion as motion


def test_every_name_in_all_exists() -> None:
    assert len(motion.__all__) == len(set(motion.__all__))
    for name in motion.__all__:
        assert hasattr(motion, name), name


def test_motion_imports_only_numpy_geometry_errors() -> None:
    code = (
        "import sys, tooluse.motion\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in "
        "('dartpy', 'matplotlib', 'networkx', 'scipy') or (m.startswith('tooluse.') and not "
        "(m.startswith(('tooluse.motion', 'tooluse.geometry')) or m in ('tooluse.errors', 'tooluse.bounds'))))\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""
