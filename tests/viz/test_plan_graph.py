"""The plan's causal-link graph: the links of the demo plan, replans as rows, SVG and PNG files."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from PIL import Image

from tooluse.errors import InputError
from tooluse.viz.plan_graph import (
    causal_links, check_graph_path, draw_plan_graph, plan_graph, report_graph, run_graph, scene_task_builder,
)


def _edge(G, src: str, dst: str):  # type: ignore[no-untyped-def]
    names = {d["label"]: n for n, d in G.nodes(data=True) if d["row"] == 0}
    return G.edges[names[src], names[dst]]


def test_causal_links_of_the_demo_plan(demo_plan) -> None:  # type: ignore[no-untyped-def]
    task, actions = demo_plan.task, demo_plan.plan.actions
    G = plan_graph(task, actions)
    assert G.number_of_nodes() == len(actions) + 2
    assert _edge(G, "(pick screw1 tray1)", "(insert screw1 hole1)")["facts"] == ["(holding screw1)"]
    assert _edge(G, "(engage driver1 screw1 hole1)", "(drive driver1 screw1 hole1)")["facts"] == [
        "(engaged driver1 screw1)"]
    assert "(screwed screw1 hole1)" in _edge(G, "(drive driver1 screw1 hole1)", "goal")["facts"]
    assert _edge(G, "init", "(pick screw1 tray1)")["facts"] == ["(at screw1 tray1)", "(handempty)"]
    neg = _edge(G, "(disengage driver1 screw1)", "(return-tool driver1 rack1)")
    assert neg["kind"] == "negative" and neg["facts"] == ["(not (in-use driver1))"]
    # every positive precondition of every action has exactly one supporting link
    links = causal_links(task.atoms(task.init), actions, task.goal)
    for i, op in enumerate(actions, start=1):
        supported = {l.fact for l in links if l.dst == i and not l.negative}
        assert supported == {"(" + " ".join(p) + ")" for p in op.preconditions}


def test_replans_become_rows(demo_plan, demo_scene) -> None:  # type: ignore[no-untyped-def]
    task = demo_plan.task
    report = {
        "plan": [op.name for op in demo_plan.plan.actions],
        "replans": [{"at_step": 1, "facts_missing": ["(holding screw1)", "(clear tray1)"],
                     "facts_unexpected": ["(at screw1 tray1)", "(handempty)"],
                     "reason": "dropped", "plan": [op.name for op in demo_plan.plan.actions]}],
    }
    G = report_graph(report, task, scene_task_builder(demo_scene))
    rows = {d["row"] for _, d in G.nodes(data=True)}
    assert rows == {0, 1}
    replan_edges = [(u, v) for u, v, d in G.edges(data=True) if d["kind"] == "replan"]
    assert replan_edges == [("0:1", "1:init")]  # after step 1, (pick screw1 tray1)
    assert G.edges["1:init", "1:1"]["facts"] == ["(at screw1 tray1)", "(handempty)"]
    with pytest.raises(InputError, match=r"replans\[0\]\.plan: unknown action '\(fly away\)'"):
        report_graph({"plan": [], "replans": [{"at_step": 0, "plan": ["(fly away)"]}]}, task)


def test_run_graph_of_a_finished_run(demo_run, demo_scene) -> None:  # type: ignore[no-untyped-def]
    G = run_graph(demo_run, demo_scene)
    assert [d["label"] for _, d in sorted(G.nodes(data=True), key=lambda nd: nd[1]["col"])][1:-1] == demo_run.actions


def test_svg_has_the_action_names_as_text(demo_plan, tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = draw_plan_graph(plan_graph(demo_plan.task, demo_plan.plan.actions), tmp_path / "plan.svg")
    root = ET.parse(path).getroot()
    text = " ".join("".join(el.itertext()) for el in root.iter() if el.tag.endswith("text"))
    for op in demo_plan.plan.actions:
        schema, *args = op.name.strip("()").split()
        assert schema in text and " ".join(args) in text
    assert "(engaged driver1 screw1)" in text


def test_png_is_drawn_and_not_blank(demo_plan, tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = draw_plan_graph(plan_graph(demo_plan.task, demo_plan.plan.actions), tmp_path / "plan.png")
    im = Image.open(path)
    assert im.size[0] > 1000 and im.size[1] > 200
    assert np.asarray(im.convert("L"), dtype=float).std() > 10


def test_graph_formats_are_checked(tmp_path) -> None:  # type: ignore[no-untyped-def]
    assert check_graph_path(tmp_path / "g.PNG").name == "g.PNG"
    with pytest.raises(InputError, match=r"unknown graph format '\.pdf'; valid choices: \.png, \.svg"):
        check_graph_path(tmp_path / "g.pdf")
