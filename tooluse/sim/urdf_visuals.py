"""A URDF without its ``<visual>`` elements, for worlds that never draw the arm.

DART's URDF loader reads every visual mesh of a model (the Panda's 11 COLLADA
meshes of example-robot-data take 0.3–0.4 s to load, most of building its
world), although a simulated arm needs only its links, joints, inertias and
collision shapes. :func:`without_visuals` removes the visual elements of every
link; the rest of the file is unchanged, so the skeleton is the same except
for the visual-only shape nodes. Worlds that draw the arm (replay, viewer,
rendering) load the full model.
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET

__all__ = ["without_visuals"]

_LOG = logging.getLogger(__name__)


def without_visuals(urdf_text: str) -> str | None:
    """``urdf_text`` with every ``<link>``'s ``<visual>`` children removed.

    Returns ``None`` when the text is not well-formed XML with a ``<robot>`` root
    (the caller then loads the file as it is, and DART reports the problem), and
    the text itself when it has no visual elements.
    """
    try:
        root = ET.fromstring(urdf_text)
    except ET.ParseError as exc:
        _LOG.debug("URDF not parsed for stripping visuals: %s", exc)
        return None
    if root.tag != "robot":
        return None
    removed = 0
    for link in root.iter("link"):
        for visual in link.findall("visual"):
            link.remove(visual)
            removed += 1
    if not removed:
        return urdf_text
    return ET.tostring(root, encoding="unicode")
