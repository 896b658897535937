"""What failed motions teach the planner: excluded ground actions and `obstructs` facts.

When an action cannot be refined on the kinematic fork, or fails while it executes, its
cause becomes planner knowledge (docs/refinement.md):

- the motion touched a movable PDDL object ``o`` (a screw or tool the action does not take
  as an argument), ``o`` stands where it stood when the action was refined, and the domain
  declares ``(obstructs ?o ?x)``: the fact ``(obstructs o x)`` (``x`` the action's last
  argument) joins the facts the planner sees, until perception shows ``o`` moved (more than
  :data:`MOVED_M`, or held);
- otherwise the grounded action is excluded from planning for the rest of the run
  (:func:`tooluse.planning.ground`'s ``excluded``), which works with any PDDL domain.

Each item is kept with its geometric reason (the bodies that touched, the joint at its
limit) for the report's ``knowledge`` section.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from tooluse.atoms import Atom, format_atom
from tooluse.errors import CollisionError, JointLimitViolation, LineCollision, ToolUseError
from tooluse.planning import Domain, Operator
from tooluse.scene import Scene

if TYPE_CHECKING:
    from tooluse.skills.base import SkillWorld

__all__ = ["Knowledge", "MOVED_M", "OBSTRUCTS"]

log = logging.getLogger(__name__)

OBSTRUCTS = "obstructs"  # the domain predicate (?o - movable ?x - object) of the convention
MOVED_M = 0.005  # m: an obstructing object this far from where it was no longer obstructs


def _bodies(exc: BaseException) -> list[str]:
    if isinstance(exc, (CollisionError, LineCollision)):
        return [exc.body_a, exc.body_b]
    return []


def _joint(exc: BaseException) -> str | None:
    joint = getattr(exc, "joint", None)
    return joint if isinstance(exc, JointLimitViolation) or isinstance(joint, str) else None


@dataclass(frozen=True)
class _Obstruction:
    fact: Atom
    obj: str
    position: tuple[float, float, float]  # where obj stood when it was found in the way


class Knowledge:
    """The knowledge one run has learnt; the planner's extra facts and excluded actions."""

    def __init__(self, scene: Scene, domain: Domain) -> None:
        self.scene = scene
        self.movables = frozenset([s.name for s in scene.screws] + [t.name for t in scene.tools])
        pred = domain.predicates.get(OBSTRUCTS)
        self.has_obstructs = pred is not None and len(pred.params) == 2
        self.items: list[dict[str, Any]] = []  # the report's `knowledge` entries
        self.excluded: set[str] = set()
        self.obstructions: list[_Obstruction] = []

    def facts(self, world: SkillWorld) -> frozenset[Atom]:
        """The `obstructs` facts that still hold: their object stands where it was found."""
        return frozenset(o.fact for o in self.obstructions if not self._moved(o, world))

    def _moved(self, o: _Obstruction, world: SkillWorld) -> bool:
        if world.held == o.obj:
            return True
        p = world.T_world(o.obj)[:3, 3]
        return float(np.linalg.norm(p - np.asarray(o.position))) > MOVED_M

    def learn(self, op: Operator, exc: ToolUseError, phase: str, at_step: int,
              failed_world: SkillWorld, world: SkillWorld) -> dict[str, Any]:
        """Turn ``op``'s failure into knowledge; ``failed_world`` is where it failed (the fork,
        or the world itself), ``world`` the world the run goes on in. Returns the new item."""
        bodies, joint = _bodies(exc), _joint(exc)
        item: dict[str, Any] = {"phase": phase, "at_step": at_step, "action": op.name, "kind": "excluded",
                                "fact": None, "reason": str(exc), "bodies": bodies, "joint": joint}
        obstruction = self._obstruction(op, bodies, failed_world, world)
        if obstruction is not None:
            item["kind"], item["fact"] = "obstructs", format_atom(obstruction.fact)
            self.obstructions.append(obstruction)
        else:
            self.excluded.add(op.name)
        log.warning("%s of %s failed: %s; learnt %s", phase, op.name, exc, item["fact"] or f"exclude {op.name}")
        self.items.append(item)
        return item

    def _obstruction(self, op: Operator, bodies: list[str], failed_world: SkillWorld,
                     world: SkillWorld) -> _Obstruction | None:
        """An `obstructs` fact for a movable ``op`` does not take that is still where it was
        when it was hit, if the domain has the predicate and the fact is new."""
        if not self.has_obstructs or not op.args:
            return None
        for name in bodies:
            if name not in self.movables or name in op.args or world.held == name:
                continue
            p_failed = failed_world.T_world(name)[:3, 3]
            if float(np.linalg.norm(world.T_world(name)[:3, 3] - p_failed)) > MOVED_M:
                continue  # the plan moved it there first: the fact would not hold now
            fact: Atom = (OBSTRUCTS, name, op.args[-1])
            if fact in self.facts(world):
                continue  # known, and the planner still chose the action: exclude it instead
            return _Obstruction(fact, name, (float(p_failed[0]), float(p_failed[1]), float(p_failed[2])))
        return None

    def demote(self, item: dict[str, Any]) -> None:
        """An `obstructs` item that leaves no plan (its object cannot be taken away): exclude its
        action instead."""
        fact = item["fact"]
        self.obstructions = [o for o in self.obstructions if format_atom(o.fact) != fact]
        self.excluded.add(item["action"])
        item["kind"], item["fact"] = "excluded", None
        item["reason"] += f"; {fact} left no plan (the object cannot be moved away), so the action is excluded"

    def explain(self) -> str:
        """One line: the knowledge that rules plans out (for a NoPlanFound message)."""
        parts = [f"{i['fact']} ({i['action']}: {', '.join(i['bodies']) or i['joint'] or 'no motion'})"
                 if i["fact"] else f"{i['action']} excluded ({', '.join(i['bodies']) or i['joint'] or i['reason']})"
                 for i in self.items]
        return "; ".join(parts) if parts else "nothing learnt"
