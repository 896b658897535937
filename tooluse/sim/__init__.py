"""The DART simulation layer: the only package of tooluse that imports dartpy.

- :mod:`tooluse.sim.world`      the facade: :class:`SimWorld` builds, steps and edits a scene's World
- :mod:`tooluse.sim.building`   the scene as a DART World (arm, table, blocks, screws, tools)
- :mod:`tooluse.sim.stepping`   the kinematic and the physics stepper
- :mod:`tooluse.sim.grasp`      the held object, its hand weld and carrier, the controlled frame
- :mod:`tooluse.sim.screw_joints` seated screws on ScrewJoints and the seating rule
- :mod:`tooluse.sim.coupling`   tool-screw couplings
- :mod:`tooluse.sim.place_holds` physics: objects held upright in their places
- :mod:`tooluse.sim.pose_cache` kinematic mode's object poses and screw depths
- :mod:`tooluse.sim.kinematic_copy` the arm's copy for goal selection and dry runs
- :mod:`tooluse.sim.edits`      the world edits fault injection makes (through the facade)
- :mod:`tooluse.sim.fork`       a fresh kinematic world in another world's state (``SimWorld.fork``)
- :mod:`tooluse.sim.command_log` the commands a world's facade made, in segments (``SimWorld.logging``)
- :mod:`tooluse.sim.replay`     a command log applied to another world (``SimWorld.replay``)
- :mod:`tooluse.sim.robot`      the arm: the DartArm kinematic model (:mod:`.arm_chain`, :mod:`.arm_loading` from URDF)
- :mod:`tooluse.sim.bodies`     table, blocks, screws, tools and obstacles as DART skeletons
- :mod:`tooluse.sim.collision`  robot-side vs world-side contact checks (:mod:`tooluse.sim.clearance`)
"""

from tooluse.interrupts import Deferred

with Deferred():  # a signal during dartpy's C initialisation would become "ImportError: initialization
    import dartpy  # noqa: F401  # failed"; it waits the second this takes, then acts as usual

from tooluse.sim.collision import CollisionMonitor, Contact
from tooluse.sim.command_log import CommandLog, Segment, WorldState
from tooluse.sim.arm_loading import load_arm
from tooluse.sim.robot import DartArm, RobotModelError
from tooluse.sim.world import HAND, SimWorld

__all__ = [
    "CollisionMonitor",
    "CommandLog",
    "Contact",
    "DartArm",
    "HAND",
    "RobotModelError",
    "Segment",
    "SimWorld",
    "WorldState",
    "load_arm",
]
