"""The plan as a causal-link graph (networkx), drawn with matplotlib to ``.svg`` or ``.png``.

Nodes: ``init``, the actions in order, ``goal`` (one row per plan: the first plan, then
each replan of a report). A causal link ``a -> b`` labelled ``f`` says that ``a`` is the
last step before ``b`` that made fact ``f`` true and ``b`` needs ``f`` (a positive fluent
precondition, or a goal fact); a dashed link labelled ``(not f)`` says that ``a`` deleted
``f`` and ``b`` needs it false. Static facts (``fits``) are checked while grounding and are
not drawn. A replan row starts at a node "replan k at step s" (the expected state after
step ``s`` of the row above, corrected by the facts perception found different), linked
from that step.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import networkx as nx
import numpy as np

from tooluse.atoms import Atom, format_atom
from tooluse.errors import InputError, format_choices
from tooluse.files import atomic_path
from tooluse.planning.replay import successor_atoms

__all__ = ["GRAPH_SUFFIXES", "Link", "causal_links", "plan_graph", "report_graph", "run_graph",
           "scene_task_builder", "draw_plan_graph", "check_graph_path"]

GRAPH_SUFFIXES = (".svg", ".png")


class Link(NamedTuple):
    """A causal link between positions in ``[init, action 1..n, goal]`` (0 = init, n+1 = goal)."""

    src: int
    dst: int
    fact: str
    negative: bool = False


def check_graph_path(path: str | Path) -> Path:
    p = Path(path)
    if p.suffix.lower() not in GRAPH_SUFFIXES:
        raise InputError(f"--graph: {p}: unknown graph format '{p.suffix}'; valid choices: "
                         f"{format_choices(GRAPH_SUFFIXES)}")
    return p


def causal_links(init: Iterable[Atom], actions: Sequence[Any], goal: Iterable[Atom] = ()) -> list[Link]:
    """Causal links of a totally ordered plan; ``actions`` are Operators (preconditions,
    negative_preconditions, add_effects, del_effects)."""
    producer: dict[Atom, int] = {a: 0 for a in init}
    deleter: dict[Atom, int] = {}
    links: list[Link] = []
    for i, op in enumerate(actions, start=1):
        for p in sorted(op.preconditions):
            if p in producer:
                links.append(Link(producer[p], i, format_atom(p)))
        for p in sorted(getattr(op, "negative_preconditions", ())):
            if p in deleter and p not in producer:
                links.append(Link(deleter[p], i, f"(not {format_atom(p)})", True))
        for d in op.del_effects:
            if d not in op.add_effects and d in producer:
                del producer[d]
                deleter[d] = i
        for a in op.add_effects:
            producer[a] = i
            deleter.pop(a, None)
    n = len(actions) + 1
    links += [Link(producer[g], n, format_atom(g)) for g in sorted(goal) if g in producer]
    return links


def _merge(links: Iterable[Link]) -> dict[tuple[int, int, bool], list[str]]:
    merged: dict[tuple[int, int, bool], list[str]] = {}
    for link in links:
        merged.setdefault((link.src, link.dst, link.negative), []).append(link.fact)
    return merged


def _add_row(G: nx.DiGraph, row: int, start_label: str, actions: Sequence[Any],
             init: frozenset[Atom], goal: frozenset[Atom]) -> list[str]:
    ids = [f"{row}:init"] + [f"{row}:{i}" for i in range(1, len(actions) + 1)] + [f"{row}:goal"]
    G.add_node(ids[0], label=start_label, kind="init" if row == 0 else "replan", row=row, col=0)
    for i, op in enumerate(actions, start=1):
        G.add_node(ids[i], label=op.name, kind="action", row=row, col=i, step=i - 1)
    G.add_node(ids[-1], label="goal", kind="goal", row=row, col=len(actions) + 1)
    for (s, d, neg), facts in _merge(causal_links(init, actions, goal)).items():
        G.add_edge(ids[s], ids[d], facts=facts, kind="negative" if neg else "causal")
    return ids


def _state_after(init: frozenset[Atom], actions: Sequence[Any]) -> frozenset[Atom]:
    state = init
    for op in actions:
        state = successor_atoms(op, state)
    return state


def _atom(text: str) -> Atom:
    return tuple(str(text).strip().strip("()").lower().split())


def _operator(by_name: Mapping[str, Any], name: str, row: int) -> Any:
    op = by_name.get(" ".join(str(name).split()).lower())
    if op is None:
        where = "plan" if row == 0 else f"replans[{row - 1}].plan"
        raise InputError(f"{where}: unknown action '{name}' (not a ground action of the task)")
    return op


def plan_graph(task: Any, actions: Sequence[Any], replans: Sequence[Mapping[str, Any]] = (),
               task_for: Callable[[frozenset[Atom]], Any] | None = None) -> nx.DiGraph:
    """The graph of ``actions`` (Operators of ``task``) and of each replan of a report.

    A replan is ``{"at_step": actions executed in the whole run before it, "plan": [names],
    "facts_missing", "facts_unexpected"}`` (also ``facts_differed``, ``reason``). Its row
    starts from the predicted state after the executed steps of the row above, corrected by
    the differing facts; ``task_for(facts)`` grounds a task from there (a replan may use
    actions the first grounding pruned), default ``task``.
    """
    init = task.basic_atoms(task.init)
    goal = frozenset(task.goal)
    G = nx.DiGraph(name=task.name)
    ids = _add_row(G, 0, "init", actions, init, goal)
    prev_state, prev_actions, prev_start = init, list(actions), 0
    for r, replan in enumerate(replans, start=1):
        done = int(np.clip(int(replan.get("at_step", prev_start)) - prev_start, 0, len(prev_actions)))
        missing = [_atom(f) for f in replan.get("facts_missing") or []]
        unexpected = [_atom(f) for f in replan.get("facts_unexpected") or []]
        state = (_state_after(prev_state, prev_actions[:done]) - set(missing)) | set(unexpected)
        row_task = task_for(state | task.static_atoms) if task_for is not None else task
        by_name = {op.name: op for op in row_task.operators}
        new = [_operator(by_name, name, r) for name in replan.get("plan") or []]
        notes = [f"- {format_atom(a)}" for a in missing] + [f"+ {format_atom(a)}" for a in unexpected]
        notes += [str(f) for f in replan.get("facts_differed") or []]
        label = f"replan {r}\nafter step {done}" + "".join(f"\n{n}" for n in notes[:4])
        new_ids = _add_row(G, r, label, new, row_task.basic_atoms(row_task.init) if task_for else state, goal)
        G.add_edge(ids[done], new_ids[0], facts=[], kind="replan", reason=str(replan.get("reason", "")))
        ids, prev_state, prev_actions = new_ids, state, new
        prev_start += done
    return G


def report_graph(report: Mapping[str, Any], task: Any,
                 task_for: Callable[[frozenset[Atom]], Any] | None = None) -> nx.DiGraph:
    """The graph of a report.json's ``plan`` and its ``replans`` (if any); ``task`` is the
    task grounded from the report's ``initial_facts``."""
    by_name = {op.name: op for op in task.operators}
    actions = [_operator(by_name, name, 0) for name in report.get("plan") or []]
    return plan_graph(task, actions, report.get("replans") or [], task_for)


def scene_task_builder(scene: Any, goal: str | None = None) -> Callable[[Iterable[Atom]], Any]:
    """``facts -> Task``: the scene's domain, objects and goal, grounded from ``facts``."""
    from tooluse import planning
    from tooluse.planning.api import read_text

    domain = planning.parse_domain(read_text(str(scene.domain)), str(scene.domain))
    goal_formula = planning.parse_goal(goal if goal is not None else scene.goal, domain, scene.pddl_objects())

    def build(facts: Iterable[Atom]) -> Any:
        problem = planning.make_problem(domain, scene.name, scene.pddl_objects(), frozenset(facts), goal_formula)
        return planning.ground(domain, problem)

    return build


def run_graph(run: Any, scene: Any) -> nx.DiGraph:
    """The graph of a finished run (:class:`tooluse.sim.viewer.run_data.RunData`): plan and replans."""
    build = scene_task_builder(scene, run.report.get("goal"))
    task = build(_atom(f) for f in run.report.get("initial_facts") or [])
    return report_graph(run.report, task, build)


_UNIT_IN = 0.6  # inches per data unit, both axes
_COLORS = {"init": "#d9ead3", "goal": "#fce5cd", "action": "#dde7f3", "replan": "#f4cccc"}


def _arc_height(span: int) -> float:
    return 0.55 + 0.42 * (span - 1)


def draw_plan_graph(G: nx.DiGraph, path: str | Path, title: str = "") -> Path:
    """Draw ``G`` (from :func:`plan_graph`) to ``path`` (.svg with real text, or .png)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyArrowPatch

    path = check_graph_path(path)
    X, HALF = 2.7, 0.33  # column spacing; half a node's height (data units)
    nodes = G.nodes
    rows = sorted({d["row"] for _, d in nodes(data=True)})

    def spans(r: int, kind: str) -> list[int]:
        return [abs(nodes[v]["col"] - nodes[u]["col"]) for u, v, d in G.edges(data=True)
                if d["kind"] == kind and nodes[u]["row"] == r]

    y, base = 0.0, {}
    for r in rows:
        y -= HALF + _arc_height(max(spans(r, "causal"), default=1)) + 0.35
        base[r] = y
        y -= HALF + (_arc_height(max(spans(r, "negative"))) + 0.3 if spans(r, "negative") else 0.2) + 0.5
    cols = max(d["col"] for _, d in nodes(data=True)) + 1
    pos = {n: (d["col"] * X, base[d["row"]]) for n, d in nodes(data=True)}
    x_lo, x_hi, y_lo, y_hi = -X / 2, (cols - 0.5) * X, y, 0.5
    with plt.rc_context({"svg.fonttype": "none"}):
        fig = plt.figure(figsize=((x_hi - x_lo) * _UNIT_IN, (y_hi - y_lo) * _UNIT_IN))
        ax = fig.add_axes((0, 0, 1, 1))
        for n, d in nodes(data=True):
            label = d["label"]
            if d["kind"] == "action":
                label = f"{d['col']}. " + label.strip("()").replace(" ", "\n", 1)
            ax.text(*pos[n], label, ha="center", va="center", fontsize=7.5, zorder=3,
                    bbox=dict(boxstyle="round,pad=0.35", fc=_COLORS[d["kind"]], ec="#555555", lw=0.8))
        for u, v, d in G.edges(data=True):
            (x1, y1), (x2, y2) = pos[u], pos[v]
            if d["kind"] == "replan":
                ax.add_patch(FancyArrowPatch((x1, y1 - HALF), (x2, y2 + HALF), arrowstyle="-|>",
                                             mutation_scale=10, ls="--", color="#cc0000", lw=1.0, zorder=2))
                continue
            up = 1.0 if d["kind"] == "causal" else -1.0
            h = _arc_height(abs(nodes[v]["col"] - nodes[u]["col"]))
            ya, yb = y1 + up * HALF, y2 + up * HALF
            rad = -2.0 * up * h / (x2 - x1)  # arc3: the bend's apex is rad * dx / 2 off the chord
            ax.add_patch(FancyArrowPatch((x1 + 0.25, ya), (x2 - 0.25, yb), connectionstyle=f"arc3,rad={rad}",
                                         arrowstyle="-|>", mutation_scale=10, shrinkA=0, shrinkB=0,
                                         color="#336699" if up > 0 else "#999999",
                                         ls="-" if up > 0 else "--", lw=0.9, zorder=1))
            ax.text((x1 + x2) / 2, (ya + yb) / 2 + up * h * (x2 - x1 - 0.5) / (x2 - x1), "\n".join(d["facts"]),
                    ha="center", va="center", fontsize=6.5, zorder=2,
                    color="#1d3d5c" if up > 0 else "#666666",
                    bbox=dict(boxstyle="round,pad=0.12", fc="white", ec="none", alpha=0.85))
        ax.set_xlim(x_lo, x_hi)
        ax.set_ylim(y_lo, y_hi)
        ax.axis("off")
        ax.text(x_lo + 0.1, y_hi - 0.1, title or f"plan of {G.graph.get('name', '')}: causal links",
                fontsize=9, va="top")
        try:
            with atomic_path(path) as tmp:  # the folder must exist: it is not created
                fig.savefig(tmp, dpi=110, format=path.suffix.lower().lstrip("."))
        finally:
            plt.close(fig)
    return path
