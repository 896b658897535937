"""Fault injection: what happens to the world, and before which action.

A fault is written ``KIND@N[:ARG[:ARG]]`` (CLI ``--fault``, repeatable) and
applies just before the N-th executed action (1-based, counted across
replans):

================================  ==============================================
``displace@N:OBJ:DX,DY,DZ``       push a loose object by an offset in metres
``displace@N:OBJ:random``         ... by a random horizontal offset (seeded)
``drop@N``                        the hand lets go of what it holds
``move-block@N:BLOCK:DX,DY,DZ``   move a block (and screws seated in it)
``slip@N:D``                      the held object slides D metres in the hand
``block@N:PLACE``                 a box obstacle appears in a place region
================================  ==============================================

An object pushed or dropped off the table lands on the floor, out of reach.
Offsets are at most ``MAX_OFFSET_M`` long and slips at most ``MAX_SLIP_M``. A fault
whose N is beyond the actions the run executes is never applied: the run logs a
warning and the report lists it under ``faults`` with ``"applied": false``.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from tooluse.errors import InputError, format_choices
from tooluse.scene import Scene

if TYPE_CHECKING:  # the simulator is imported only when a fault is applied
    from tooluse.sim import SimWorld

__all__ = ["Fault", "FaultSchedule", "FAULT_KINDS", "parse_fault", "apply_fault", "RANDOM_OFFSET_M", "MAX_OFFSET_M",
           "MAX_SLIP_M"]

FAULT_KINDS = ("displace", "drop", "move-block", "slip", "block")
RANDOM_OFFSET_M = 0.06  # m: largest horizontal offset of a random displacement
MAX_OFFSET_M = 1.0  # m: longest displace / move-block offset (beyond it the table ends)
MAX_SLIP_M = 0.1  # m: longest slip of a held object
log = logging.getLogger(__name__)

MAX_SPEC = 200  # characters of a fault spec an error line quotes


class FaultSpecError(InputError):
    def __init__(self, spec: str, message: str) -> None:
        shown = spec if len(spec) <= MAX_SPEC else spec[: MAX_SPEC - 3] + "..."
        super().__init__(f"--fault '{shown}': {message}")


@dataclass(frozen=True)
class Fault:
    kind: str
    at: int  # before the at-th executed action (1-based)
    target: str | None = None
    offset: tuple[float, float, float] | None = None  # None with kind displace = random
    distance: float = 0.0
    spec: str = field(default="", compare=False)

    def to_dict(self) -> dict[str, object]:
        return {
            "kind": self.kind,
            "at": self.at,
            "target": self.target,
            "offset": list(self.offset) if self.offset is not None else None,
            "distance": self.distance,
            "spec": self.spec,
        }


def _vector(spec: str, text: str) -> tuple[float, float, float]:
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise FaultSpecError(spec, f"expected DX,DY,DZ in metres, got '{text[:60]}'") from None
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise FaultSpecError(spec, f"expected three finite numbers DX,DY,DZ, got '{text[:60]}'")
    if math.hypot(*values) > MAX_OFFSET_M:
        raise FaultSpecError(spec, f"offset {math.hypot(*values):.4g} m is longer than {MAX_OFFSET_M:g} m")
    return values[0], values[1], values[2]


def parse_fault(spec: str, scene: Scene) -> Fault:
    """Read ``KIND@N[:ARG...]``; names are checked against the scene."""
    head, *args = spec.split(":")
    kind, sep, at_text = head.partition("@")
    if kind not in FAULT_KINDS:
        raise FaultSpecError(spec, f"unknown fault kind '{kind[:60]}'; valid choices: {format_choices(FAULT_KINDS)}")
    if not sep or not (at_text.isascii() and at_text.isdigit()) or len(at_text) > 9 or int(at_text) < 1:
        raise FaultSpecError(spec, "expected KIND@N with N >= 1, the action before which it happens")
    at = int(at_text)
    loose = [s.name for s in scene.screws] + [t.name for t in scene.tools]
    want = {"displace": 2, "drop": 0, "move-block": 2, "slip": 1, "block": 1}[kind]
    if len(args) != want:
        raise FaultSpecError(spec, f"'{kind}' takes {want} argument(s) after '@N', got {len(args)}")
    if kind == "displace":
        if args[0] not in loose:
            raise FaultSpecError(spec, f"unknown object '{args[0][:60]}'; valid choices: {format_choices(loose)}")
        offset = None if args[1] == "random" else _vector(spec, args[1])
        return Fault(kind, at, args[0], offset, spec=spec)
    if kind == "move-block":
        blocks = [b.name for b in scene.blocks]
        if args[0] not in blocks:
            raise FaultSpecError(spec, f"unknown block '{args[0][:60]}'; valid choices: {format_choices(blocks)}")
        return Fault(kind, at, args[0], _vector(spec, args[1]), spec=spec)
    if kind == "slip":
        try:
            distance = float(args[0])
        except ValueError:
            raise FaultSpecError(spec, f"expected a distance in metres, got '{args[0][:60]}'") from None
        if not math.isfinite(distance) or abs(distance) > MAX_SLIP_M:
            raise FaultSpecError(spec, f"slip distance must be finite and at most {MAX_SLIP_M:g} m, got {args[0][:60]}")
        return Fault(kind, at, None, None, distance, spec=spec)
    if kind == "block":
        places = [p.name for p in scene.places]
        if args[0] not in places:
            raise FaultSpecError(spec, f"unknown place '{args[0][:60]}'; valid choices: {format_choices(places)}")
        return Fault(kind, at, args[0], spec=spec)
    return Fault(kind, at, spec=spec)


def random_offset(rng: np.random.Generator) -> tuple[float, float, float]:
    r = RANDOM_OFFSET_M * math.sqrt(float(rng.uniform(0.0, 1.0)))
    a = float(rng.uniform(0.0, 2 * math.pi))
    return (r * math.cos(a), r * math.sin(a), 0.0)


def _target(fault: Fault) -> str:
    if fault.target is None:  # parse_fault gives every kind but drop and slip its target
        raise FaultSpecError(fault.spec, f"fault '{fault.kind}' needs a target")
    return fault.target


def apply_fault(world: SimWorld, fault: Fault, rng: np.random.Generator) -> tuple[Fault, str]:
    """Change the world; return the fault as applied (random offsets drawn) and what happened."""
    from tooluse.sim import edits as sim_edits

    if fault.kind == "displace":
        offset = fault.offset if fault.offset is not None else random_offset(rng)
        fault = Fault(fault.kind, fault.at, fault.target, offset, spec=fault.spec)
        if world.held == fault.target or fault.target in world.seated_in:
            return fault, f"{fault.target} is held or screwed in: not displaced"
        return fault, sim_edits.displace_object(world, _target(fault), np.array(offset))
    if fault.kind == "drop":
        return fault, sim_edits.drop_held(world)
    if fault.kind == "move-block":
        return fault, sim_edits.move_block(world, _target(fault), np.array(fault.offset))
    if fault.kind == "slip":
        return fault, sim_edits.slip_grasp(world, fault.distance)
    return fault, sim_edits.block_place(world, _target(fault))


class FaultSchedule:
    """A run's faults still to come; each applied once, just before the action it names."""

    def __init__(self, faults: tuple[Fault, ...], rng: np.random.Generator, record: list[dict[str, object]]) -> None:
        self.pending, self.rng, self.record = sorted(faults, key=lambda f: f.at), rng, record

    def apply(self, world: SimWorld, executed: int) -> bool:
        """Apply the faults due before action ``executed + 1``; whether there were any."""
        due = [f for f in self.pending if f.at == executed + 1]
        for fault in due:
            self.pending.remove(fault)
            applied, what = apply_fault(world, fault, self.rng)
            log.warning("fault before step %d: %s", executed + 1, what)
            self.record.append({**applied.to_dict(), "applied": True, "sim_time_s": world.time, "effect": what})
        return bool(due)

    def report_unapplied(self, executed: int) -> None:
        """Faults due after the last executed action: a warning each, and in the report."""
        for fault in self.pending:
            what = f"not applied: the run executed {executed} action(s), the fault was due before action {fault.at}"
            log.warning("fault %s %s", fault.spec, what)
            self.record.append({**fault.to_dict(), "applied": False, "sim_time_s": None, "effect": what})
        self.pending = []
