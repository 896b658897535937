"""Find ``package://`` directories of robot descriptions installed with pip.

A URDF names its meshes ``package://NAME/...``. A scene may map NAME to a
directory (``[robot.package_dirs]``); a NAME it does not map is looked up among
the installed Python distributions: ``share/NAME`` under the distribution's
``cmeel.prefix`` (how ``example-robot-data`` and other cmeel wheels install) or
under the interpreter's prefix. Nothing is ever downloaded.
"""

from __future__ import annotations

import importlib.metadata
import sys
from pathlib import Path

__all__ = ["find_package_dir", "PACKAGE_SCHEME"]

PACKAGE_SCHEME = "package://"


def find_package_dir(name: str) -> str:
    """The installed directory of ROS-style package ``name``; LookupError if none is installed."""
    candidates: list[Path] = []
    try:
        dist = importlib.metadata.distribution(name)
    except importlib.metadata.PackageNotFoundError:
        dist = None
    if dist is not None:
        candidates.append(Path(str(dist.locate_file(f"cmeel.prefix/share/{name}"))))
    for prefix in dict.fromkeys((sys.prefix, sys.base_prefix)):
        candidates.append(Path(prefix) / "share" / name)
        for site in Path(prefix).glob("lib/python*/site-packages"):
            candidates.append(site / "cmeel.prefix" / "share" / name)
    for c in candidates:
        if c.is_dir():
            return str(c.resolve())
    raise LookupError(
        f"package '{name}' is not installed (looked in: {', '.join(str(c) for c in candidates)}); "
        f"install it with pip or map it in [robot.package_dirs]"
    )
