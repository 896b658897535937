"""The DART simulation layer: the only package of tooluse that imports dartpy.

- :mod:`tooluse.sim.robot`      the arm: URDF loading and the DartArm kinematic model
- :mod:`tooluse.sim.bodies`     table, blocks, screws and tools as DART skeletons
- :mod:`tooluse.sim.collision`  robot-side vs world-side contact checks
- :mod:`tooluse.sim.world`      the scene's World: stepping (kinematic, or DART dynamics with
                                ``physics=True``), grasp welds, screw joints, dry-run collision checks
"""

from tooluse.interrupts import Deferred

with Deferred():  # a signal during dartpy's C initialisation would become "ImportError: initialization
    import dartpy  # noqa: F401  # failed"; it waits the second this takes, then acts as usual

from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.robot import DartArm, RobotModelError, load_arm
from tooluse.sim.world import HAND, SimWorld

__all__ = [
    "CollisionMonitor",
    "Contact",
    "DartArm",
    "HAND",
    "RobotModelError",
    "SimWorld",
    "load_arm",
]
