"""tooluse: a robot arm uses a tool from a symbolic goal.

Layers (imports go one way, enforced by tests/test_layering.py):

- :mod:`tooluse.planning`  standard library only: PDDL, grounding, search
- :mod:`tooluse.geometry`  numpy/scipy: rotations, transforms, pose errors
- :mod:`tooluse.motion`    numpy + geometry: resolved-rate control
- :mod:`tooluse.sim`       the only dartpy importer: the scene as a DART world
- :mod:`tooluse.skills`, :mod:`tooluse.execution`, :mod:`tooluse.cli`
"""

__version__ = "0.1.0"
__all__ = ["__version__"]
