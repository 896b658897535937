"""The state space without the facts that cannot matter for the goal (as Fast Downward's
translator drops its unnecessary variables).

A fact is *relevant* when it is a goal (or a negated goal), or a condition of something
that changes a relevant fact: a precondition (positive or negative) of an operator with
an effect on a relevant fact, the condition of such a conditional effect, or a body
literal of a derived-predicate rule whose head is relevant. Everything else is
forgotten: :class:`RelevantProblem`'s states are the task's states with the irrelevant
facts cleared, and operators that change no relevant fact are never applied.

Why it is sound: every operator kept has only relevant conditions and every relevant
derived fact only relevant body literals, so whether a kept operator applies, what it
does to the relevant facts and whether the goal holds depend on the relevant facts
alone. A plan found here is therefore a plan of the task. It matters where many
operators differ only in what they do to irrelevant facts (e.g. recording a delivery
under every possible deadline): without it each one makes a new state, each evaluated
and often a dead end; here they are one state.
"""

from __future__ import annotations

from .task import Operator, State, Task

__all__ = ["relevant_facts", "RelevantProblem", "without_irrelevant_facts"]


def _changed(op: Operator) -> int:
    """The facts ``op`` may add or delete (its conditional effects included)."""
    out = op.add_mask | (~op.keep_mask if op.keep_mask != -1 else 0)
    for _pre, _neg, add, dele in op.cond_masks:
        out |= add | dele
    return out


def relevant_facts(task: Task) -> int:
    """The mask of the facts relevant for ``task``'s goal (a fixpoint, see the module)."""
    relevant = task._goal_mask | task._neg_goal_mask
    ops = [(op, _changed(op)) for op in task.operators]
    rules = [rule for layer in task.axiom_layers for rule in layer]
    while True:
        before = relevant
        for op, changed in ops:
            if not changed & relevant:
                continue
            relevant |= op.pre_mask | op.neg_mask
            for pre, neg, add, dele in op.cond_masks:
                if (add | dele) & relevant:
                    relevant |= pre | neg
        for head, pre, neg in rules:
            if head & relevant:
                relevant |= pre | neg
        if relevant == before:
            return relevant


class RelevantProblem:
    """``task``'s state space over its relevant facts (a
    :class:`~.search.space.SearchProblem`, with ``applicable``, ``apply``, ``apply_basic``
    and ``complete`` for lazy searches). Its operators are the task's own, so a path is a
    plan of the task."""

    def __init__(self, task: Task, relevant: int) -> None:
        self.task = task
        self.relevant = relevant
        self.axiom_layers = task.axiom_layers
        self.derived_mask = task.derived_mask
        self.initial_state = State(task.init & relevant)
        self._useful = bytes(1 if _changed(op) & relevant else 0 for op in task.operators)
        self._plain = not (task.has_conditional_effects or task.axiom_layers)

    def is_goal(self, state: State) -> bool:
        return self.task.is_goal(state)

    def applicable(self, state: State) -> list[Operator]:
        useful = self._useful
        return [op for op in self.task.applicable(state) if useful[op.index]]

    def apply(self, op: Operator, state: State) -> State:
        return State(self.task.apply(op, state) & self.relevant)

    def apply_basic(self, op: Operator, state: State) -> int:
        """:meth:`.Task.apply_basic` over the relevant facts."""
        return self.task.apply_basic(op, state) & self.relevant

    def complete(self, parent: State, succ: int) -> State:
        """:meth:`.Task.complete` over the relevant facts (relevant derived facts have
        relevant bodies only, so irrelevant changes cannot touch them)."""
        return State(self.task.complete(parent, succ) & self.relevant)

    def successors(self, state: State) -> list[tuple[Operator, State]]:
        relevant = self.relevant
        if self._plain:
            return [(op, State(((state & op.keep_mask) | op.add_mask) & relevant))
                    for op in self.applicable(state)]
        apply = self.task.apply
        return [(op, State(apply(op, state) & relevant)) for op in self.applicable(state)]


def without_irrelevant_facts(task: Task) -> Task | RelevantProblem:
    """``task`` itself when every fact is relevant, else its :class:`RelevantProblem`."""
    relevant = relevant_facts(task)
    if relevant == (1 << len(task.facts)) - 1:
        return task
    return RelevantProblem(task, relevant)
