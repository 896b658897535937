"""Certified clearance (tooluse.sim.clearance): a skipped check never hides a contact.

The bound itself is checked against DART's forward kinematics; the whole task,
with faults, is run on both arms with a real check after every step to compare.
"""

from __future__ import annotations

import dataclasses

import dartpy as dart
import numpy as np
import pytest

from tests.helpers import DEMO_SCENE, ROOT
from tooluse.errors import CollisionError
from tooluse.execution import RunOptions, parse_fault, run_scene
from tooluse.scene import load_scene
from tooluse.sim import CollisionMonitor, SimWorld
from tooluse.sim.clearance import MARGIN, RESERVE, Clearance, inflated
from tooluse.sim.collision import contacts_in

SCENES = {"lwa4d": DEMO_SCENE, "panda": ROOT / "worlds" / "screwdriver_panda.toml"}


def pairs(contacts) -> set[tuple[str, str]]:  # type: ignore[no-untyped-def]
    return {(c.body_a, c.body_b) for c in contacts}


# ------------------------------------------------------------------ inflation
def _touch(shape_a, T_a: np.ndarray, shape_b, T_b: np.ndarray) -> bool:
    """Whether two shapes at world poses touch (FCL)."""
    det = dart.collision.FCLCollisionDetector()
    frames = []
    for shape, T in ((shape_a, T_a), (shape_b, T_b)):
        frame = dart.dynamics.SimpleFrame(dart.dynamics.Frame.World(), "f", dart.math.Isometry3(T))
        frame.setShape(shape)
        frames.append(frame)
    a, b = det.createCollisionGroup(), det.createCollisionGroup()
    a.addShapeFrame(frames[0])
    b.addShapeFrame(frames[1])
    return bool(a.collide(b, dart.collision.CollisionOption(), dart.collision.CollisionResult()))


@pytest.mark.parametrize("shape", [
    dart.dynamics.SphereShape(0.05),
    dart.dynamics.CylinderShape(0.03, 0.2),
    dart.dynamics.BoxShape(np.array([0.1, 0.04, 0.02])),
    dart.dynamics.EllipsoidShape(np.array([0.1, 0.06, 0.04])),  # grown as its bounding box
])
def test_an_inflated_shape_reaches_every_point_within_the_margin(shape) -> None:
    """A small probe sphere at distance < m from the shape touches the inflated shape."""
    m, probe = 0.02, 1e-4
    grown, offset = inflated(shape, m)
    T_grown = np.eye(4)
    if offset is not None:
        T_grown[:3, 3] = offset
    rng = np.random.default_rng(3)
    box = shape.getBoundingBox()
    lo, hi = np.asarray(box.getMin()), np.asarray(box.getMax())
    touched = missed = 0
    for _ in range(300):
        T_probe = np.eye(4)
        T_probe[:3, 3] = rng.uniform(lo - 1.5 * m, hi + 1.5 * m)
        ball = dart.dynamics.SphereShape(probe)
        near = _touch(dart.dynamics.SphereShape(m - 2 * probe), T_probe, shape, np.eye(4))
        if near:  # a point within m of the shape: inside the inflated shape
            assert _touch(ball, T_probe, grown, T_grown), T_probe[:3, 3]
            touched += 1
        else:
            missed += 1
    assert touched > 30 and missed > 30  # both kinds of probe were tried


# ------------------------------------------------------------------ the motion bound
@pytest.mark.parametrize("arm_name", sorted(SCENES))
def test_no_point_moves_farther_than_the_bound(arm_name: str) -> None:
    """Σ|Δq_j| R_j bounds the displacement of every corner of every robot shape's bounding
    box, for random configurations and random joint steps (DART's forward kinematics)."""
    world = SimWorld(load_scene(SCENES[arm_name]))
    arm, clearance = world.arm, world.collisions.clearance
    assert clearance is not None
    reach = clearance.reach
    assert reach is not None and np.all(reach > 0)
    rng = np.random.default_rng(11)

    def corners() -> np.ndarray:
        out = []
        for bn in arm.bodies():
            for i in range(bn.getNumShapeNodes()):
                sn = bn.getShapeNode(i)
                if sn.hasCollisionAspect():
                    box = sn.getShape().getBoundingBox()
                    lo, hi = np.asarray(box.getMin()), np.asarray(box.getMax())
                    T = sn.getWorldTransform().matrix()
                    for c in np.array(np.meshgrid(*zip(lo, hi))).reshape(3, -1).T:
                        out.append(T[:3, :3] @ c + T[:3, 3])
                del sn
        return np.array(out)

    worst = 0.0
    for _ in range(60):
        q = rng.uniform(arm.lower, arm.upper)
        dq = rng.normal(size=arm.n_dofs) * rng.choice([0.01, 0.1, 0.5])
        arm.set_positions(q)
        before = corners()
        arm.set_positions(q + dq)
        moved = np.linalg.norm(corners() - before, axis=1).max()
        bound = float(np.abs(dq) @ reach)
        assert moved <= bound + 1e-12
        worst = max(worst, moved / bound)
    assert worst > 0.2  # the bound is not vacuous: some point moves a good part of it


# ------------------------------------------------------------------ whole runs
PROBE = 0.005  # m


class _Probe:
    """The robot side inflated by PROBE, on a ghost of its own (rebuilt when the robot
    side changes), checked against a monitor's world side with the allowed pairs dropped
    after FCL reports them."""

    def __init__(self, monitor: CollisionMonitor, arm) -> None:  # type: ignore[no-untyped-def]
        self.monitor, self.arm, self.names, self.clearance = monitor, arm, None, None
        self.option = dart.collision.CollisionOption()
        self.option.maxNumContacts = 10000

    def contacts(self, allowed) -> set[tuple[str, str]]:  # type: ignore[no-untyped-def]
        m = self.monitor
        names = [b.getName() for b in m.robot_bodies]
        if names != self.names:
            self.clearance = Clearance(m.detector, self.arm, margin=PROBE)
            self.clearance.add_bodies(m.robot_bodies)
            self.names = names
        self.clearance.sync()
        result = dart.collision.CollisionResult()
        self.clearance.group.collide(m.world_group, self.option, result)
        found = pairs(contacts_in(result, self.clearance.group))
        ok = m.always_allowed | set(allowed)
        return {p for p in found if frozenset(p) not in ok}


@pytest.mark.parametrize("arm_name, faults", [
    ("lwa4d", ()),
    ("panda", ()),
    ("lwa4d", ("displace@1:screw1:0.0,-0.08,0",)),
    ("lwa4d", ("drop@2",)),
    ("lwa4d", ("move-block@3:block1:0.02,0.01,0",)),
    ("lwa4d", ("slip@2:0.006",)),
    ("lwa4d", ("block@2:spot1",)),
])
def test_a_skipped_check_would_have_found_nothing(arm_name: str, faults, monkeypatch) -> None:
    """On every step it skipped, the certificate claims more clearance than it has left:
    the robot side grown by PROBE (< that) touches nothing. A full check after every
    step agrees with check_step's answer; most steps are skipped; and the probe does
    touch things on the steps that were checked (grasps, insertion), so it can fail."""
    real = CollisionMonitor.check_step
    counts = {"steps": 0, "skipped": 0, "probed": 0, "near": 0}
    probes: dict[int, _Probe] = {}

    def checking(self, allowed, key_before, key_after, qdot, dt):  # type: ignore[no-untyped-def]
        probe = probes.get(id(self))
        if probe is None:
            probe = probes[id(self)] = _Probe(self, self.clearance.arm)
        skips = self.clearance.skips
        got = real(self, allowed, key_before, key_after, qdot, dt)
        assert pairs(got) == pairs(self.check(allowed))
        counts["steps"] += 1
        if self.clearance.skips > skips:
            counts["skipped"] += 1
            if self.clearance.budget > PROBE:
                assert probe.contacts(allowed) == set(), self.clearance.budget
                counts["probed"] += 1
        elif probe.contacts(allowed):
            counts["near"] += 1
        return got

    monkeypatch.setattr(CollisionMonitor, "check_step", checking)
    scene = load_scene(SCENES[arm_name])
    options = RunOptions(faults=tuple(parse_fault(s, scene) for s in faults))
    report = run_scene(scene, options=options)
    assert report.success
    assert counts["steps"] > 5000
    assert counts["skipped"] > 0.6 * counts["steps"]
    assert counts["probed"] > 0.5 * counts["skipped"]
    assert counts["near"] > 10, counts


# ------------------------------------------------------------------ what ends a certificate
def _certified_world() -> tuple[SimWorld, Clearance, tuple]:  # type: ignore[type-arg]
    world = SimWorld(load_scene(DEMO_SCENE))
    clearance = world.collisions.clearance
    assert clearance is not None
    qdot = np.zeros(world.arm.n_dofs)
    qdot[0] = 0.05
    allowed = world.expand_allowed(())
    world.step(qdot, 0.005, allowed)  # certifies (nothing is near the arm at home)
    skips = clearance.skips
    world.step(qdot, 0.005, allowed)
    assert clearance.skips == skips + 1
    return world, clearance, (qdot, allowed)


def test_an_obstacle_that_appears_is_found_at_once() -> None:
    world, clearance, (qdot, allowed) = _certified_world()
    world.add_obstacle("obstacle1", np.array([0.1, 0.1, 0.1]), world.arm.T_world_tip())
    with pytest.raises(CollisionError):
        world.step(qdot, 0.005, allowed)


def test_the_arm_set_from_outside_ends_the_certificate() -> None:
    world, clearance, (qdot, allowed) = _certified_world()
    world.arm.set_positions(world.arm.positions() + 0.01)
    skips = clearance.skips
    world.step(qdot, 0.005, allowed)
    assert clearance.skips == skips  # the step was checked


def test_other_allowed_pairs_end_the_certificate() -> None:
    world, clearance, (qdot, _) = _certified_world()
    skips = clearance.skips
    world.step(qdot, 0.005, world.expand_allowed([("screw1", "table")]))
    assert clearance.skips == skips


def test_the_budget_runs_out() -> None:
    """Skips go on exactly while the certified margin covers the bound of the motion."""
    world, clearance, (qdot, allowed) = _certified_world()
    left = MARGIN - RESERVE - 0.005 * float(np.abs(qdot) @ clearance.reach)  # after one skip
    fast = qdot * 20  # 1 rad/s on joint 1
    per_step = 0.005 * float(np.abs(fast) @ clearance.reach)
    skipped = 0
    for _ in range(100):
        skips = clearance.skips
        world.step(fast, 0.005, allowed)
        if clearance.skips == skips:
            break
        skipped += 1
    assert skipped == int(np.ceil(left / per_step)) - 1
    assert skipped >= 2


def test_grasps_put_the_held_object_on_the_ghost_and_take_it_off() -> None:
    world = SimWorld(load_scene(DEMO_SCENE))
    clearance = world.collisions.clearance
    names = sorted(g.getName() for g in clearance.ghost_bodies)
    assert "screw1" not in names
    for _ in range(3):
        world.grasp("screw1")
        ghost = next(g for g in clearance.ghost_bodies if g.getName() == "screw1")
        assert ghost.getNumShapeNodes() == 2  # the screw's two shapes, inflated
        world.release()
        assert sorted(g.getName() for g in clearance.ghost_bodies) == names
        assert ghost.getNumShapeNodes() == 0


def test_a_turning_screw_moves_no_farther_than_its_turn_distance() -> None:
    """The bound a seated screw's turn adds (world_moved) covers its shapes' corners."""
    from tests.sim.test_world import screw_at_hole_entry

    world = SimWorld(load_scene(DEMO_SCENE))
    world.cache.invalidate()
    screw_at_hole_entry(world, 0.002)
    world.seat_screw("screw1", "hole1")
    frames = world.screws.frame("screw1")
    bn = world.body("screw1")

    def corners() -> np.ndarray:
        out = []
        for i in range(bn.getNumShapeNodes()):
            sn = bn.getShapeNode(i)
            box = sn.getShape().getBoundingBox()
            T = sn.getWorldTransform().matrix()
            for c in np.array(np.meshgrid(*zip(box.getMin(), box.getMax()))).reshape(3, -1).T:
                out.append(T[:3, :3] @ c + T[:3, 3])
            del sn
        return np.array(out)

    worst = 0.0
    for angle in (0.01, 0.3, 1.0, 2.5):
        frames.skeleton.setPosition(frames.dof, 0.0)
        before = corners()
        frames.skeleton.setPosition(frames.dof, angle)
        moved = float(np.linalg.norm(corners() - before, axis=1).max())
        bound = frames.turn_distance(angle)
        assert moved <= bound
        worst = max(worst, moved / bound)
    assert worst > 0.5


def test_a_chain_with_a_prismatic_joint_is_checked_every_step() -> None:
    """The bound holds for revolute joints only: with a finger's slide in the chain the
    clearance stays off, and every step is checked."""
    from tooluse.sim.robot import load_scene_arm

    spec = load_scene(SCENES["panda"]).robot
    finger = dataclasses.replace(spec, tip_link="panda_leftfinger", locked_joints=("panda_finger_joint2",))
    arm = load_scene_arm(finger, visuals=False)
    assert "panda_finger_joint1" in arm.joint_names
    monitor = CollisionMonitor(arm.bodies(), [], filtered=True)
    clearance = monitor.enable_clearance(arm)
    assert clearance.reach is None
    qdot = np.zeros(arm.n_dofs)
    for _ in range(5):
        before = arm.applied_positions_bytes()
        arm.set_positions(arm.applied_positions() + 0.001)
        assert monitor.check_step((), before, arm.applied_positions_bytes(), qdot, 0.005) == []
    assert clearance.skips == 0 and clearance.checks == 0
