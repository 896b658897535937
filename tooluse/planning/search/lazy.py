"""Lazy greedy best-first search with preferred operators (Fast Downward's ``lazy_greedy``).

A successor is queued with its parent's h and evaluated only when popped, so a
state's children are never all evaluated (on a task with derived predicates the
successor state itself is made only when popped); preferred operators of the parent go
into a boosted second queue. A :class:`~..heuristics.base.MultiHeuristic`
(``evaluate_all(state) -> (values, preferred)``) gets one queue (and one preferred
queue) per value, as in LAMA; with ``preferred_kinds = k > 1``, ``preferred`` is a
tuple of ``k`` sets and each kind gets its own preferred queues (all boosted). A
:class:`~..heuristics.base.PathDependentHeuristic` is told each new transition
(``notify(parent, state)``) before the state is evaluated (the landmark count).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, cast

from ..heuristics.base import MultiHeuristic, multi_valued, notifier, preferred_evaluator
from ..lazy_logger import get_logger
from .open_lists import AlternatingOpenList, TieredOpenList
from .space import Counters, SearchOptions, SearchProblem, SearchResult, extract_path

__all__ = ["lazy_greedy_search"]

_log = get_logger(__name__)


def lazy_greedy_search(problem: SearchProblem, heuristic: Callable[[Any], float] | None,
                       options: SearchOptions = SearchOptions()) -> SearchResult:
    """Lazy GBFS; not optimal, few evaluations."""
    multi = multi_valued(heuristic)
    if multi is not None:
        return _lazy_tiered(problem, multi, options)
    counters = Counters("lazy-gbfs", options)
    evaluate, use_pref = preferred_evaluator(heuristic, options.preferred)
    notify = notifier(heuristic)
    init = problem.initial_state
    parents: dict[Any, tuple[Any, Any] | None] = {init: None}
    open_list = AlternatingOpenList(use_pref)
    open_list.push(0, (None, None, init))
    is_goal, successors = problem.is_goal, problem.successors
    first = True
    while open_list:
        _h, (parent, op, state) = open_list.pop()
        if not first:
            if state in parents:
                continue
            parents[state] = (parent, op)
            if notify is not None:
                notify(parent, state)
        if is_goal(state):
            _log.debug("lazy-gbfs: goal after %d expansions", counters.expanded)
            return counters.result(extract_path(parents, state))
        h, preferred = evaluate(state)
        counters.evaluated += 1
        if first:
            counters.initial_h = h
            first = False
        if h == math.inf:
            counters.dead_ends += 1
            continue
        open_list.report_h(h)
        counters.tick()
        for succ_op, succ in successors(state):
            counters.generated += 1
            if succ in parents:
                continue
            open_list.push(h, (state, succ_op, succ), succ_op in preferred)
    return counters.result(None)


def _lazy_tiered(problem: SearchProblem, heuristic: MultiHeuristic,
                 options: SearchOptions) -> SearchResult:
    counters = Counters("lazy-gbfs", options)
    evaluate_all = heuristic.evaluate_all
    notify = notifier(heuristic)
    use_pref = options.preferred
    # a heuristic with ``preferred_kinds = k > 1`` gives a tuple of k preferred sets
    kinds = heuristic.preferred_kinds
    init = problem.initial_state
    parents: dict[Any, tuple[Any, Any] | None] = {init: None}
    hs0, pref0 = evaluate_all(init)
    counters.evaluated += 1
    counters.initial_h = hs0[0]
    open_list = TieredOpenList(len(hs0), use_pref, kinds)
    open_list.push(hs0, (None, None, init, hs0, pref0))
    is_goal, successors = problem.is_goal, problem.successors
    # on a task with derived predicates a successor costs a fixpoint: made when popped
    deferred = bool(getattr(problem, "axiom_layers", None))
    apply: Any = getattr(problem, "apply", None)
    # the basic facts decide a state: a known successor is told before its derived facts
    apply_basic: Any = getattr(problem, "apply_basic", None) if deferred else None
    complete: Any = getattr(problem, "complete", None)
    basic = ~getattr(problem, "derived_mask", 0)
    seen_basic = {cast(int, init) & basic} if apply_basic is not None else set()
    while open_list:
        _h, (parent, op, state, hs, preferred) = open_list.pop()
        if parent is not None:
            if state is None and apply_basic is not None:
                succ = apply_basic(op, parent)
                if succ & basic in seen_basic:
                    continue
                seen_basic.add(succ & basic)
                state = complete(parent, succ)
            elif state is None:
                state = apply(op, parent)
            if state in parents:
                continue
            parents[state] = (parent, op)
            if notify is not None:
                notify(parent, state)
            if is_goal(state):
                return counters.result(extract_path(parents, state))
            hs, preferred = evaluate_all(state)
            counters.evaluated += 1
        elif is_goal(state):
            return counters.result(())
        if math.inf in hs:
            counters.dead_ends += 1
            continue
        open_list.report(hs)
        counters.tick()
        # preferred operators by identity: an operator's dataclass hash is slow
        if not use_pref:
            marks: dict[int, int] = {}
        elif kinds == 1:
            marks = {id(op): 1 for op in preferred}
        else:
            marks = {}
            for k, ops in enumerate(preferred):
                for o in ops:
                    marks[id(o)] = marks.get(id(o), 0) | 1 << k
        get = marks.get
        if deferred:
            for succ_op in problem.applicable(state):  # type: ignore[attr-defined]
                counters.generated += 1
                open_list.push(hs, (state, succ_op, None, None, None), get(id(succ_op), 0))
            continue
        for succ_op, succ in successors(state):
            counters.generated += 1
            if succ in parents:
                continue
            open_list.push(hs, (state, succ_op, succ, None, None), get(id(succ_op), 0))
    return counters.result(None)
