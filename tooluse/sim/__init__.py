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
- :mod:`tooluse.sim.robot`      the arm: the DartArm kinematic model; :mod:`tooluse.sim.arm_loading` URDF loading
- :mod:`tooluse.sim.bodies`     table, blocks, screws, tools and obstacles as DART skeletons
- :mod:`tooluse.sim.collision`  robot-side vs world-side contact checks (:mod:`tooluse.sim.clearance`)
"""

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
