"""The public surface, file errors, determinism across hash seeds, and layering."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import tooluse.planning as planning
from tooluse.errors import InputError, PDDLError
from tooluse.planning import HEURISTICS, SEARCHES, PDDLFileError, format_atom, solve_files

from .conftest import DATA, replay


def test_every_exported_name_exists():
    for name in planning.__all__:
        assert hasattr(planning, name), name
    assert set(SEARCHES) >= {"bfs", "astar", "wastar", "gbfs", "lazy-gbfs"}
    assert set(HEURISTICS) >= {"blind", "hmax", "hadd", "hff", "lmcut", "lmcount", "lama"}
    assert set(SEARCHES) >= {"ucs", "ehc"}


def test_format_atom():
    assert format_atom(("holding", "screw1")) == "(holding screw1)"
    assert format_atom(("handempty",)) == "(handempty)"


def test_solve_files(tmp_path):
    task, result = solve_files(str(DATA / "gripper.pddl"), str(DATA / "gripper-p3.pddl"))
    replay(task, result)
    missing = tmp_path / "nope.pddl"
    with pytest.raises(PDDLFileError, match=rf"^{missing}: cannot read file: No such file") as info:
        solve_files(str(DATA / "gripper.pddl"), str(missing))
    assert isinstance(info.value, (InputError, PDDLError)) and info.value.exit_code == 2
    binary = tmp_path / "bin.pddl"
    binary.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(PDDLFileError, match="not UTF-8"):
        solve_files(str(binary), str(DATA / "gripper-p3.pddl"))


SCRIPT = """
import json, sys
from pathlib import Path
from tooluse.planning import ground, parse_domain, parse_problem, plan, write_plan
data = Path(sys.argv[1])
out = {}
for dom, prob in [("gripper.pddl", "gripper-p3.pddl"), ("blocks-neg.pddl", "blocks-neg-p3.pddl")]:
    d = parse_domain((data / dom).read_text(), dom)
    task = ground(d, parse_problem((data / prob).read_text(), prob, d))
    for search in ("gbfs", "lazy-gbfs", "astar", "bfs"):
        for h in ("hff", "hadd"):
            r = plan(task, search, h)
            out[f"{prob}/{search}/{h}"] = [write_plan(r.actions), r.stats.expanded,
                                           [op.name for op in task.operators]]
print(json.dumps(out, sort_keys=True))
"""


def test_plans_do_not_depend_on_the_hash_seed():
    outputs = []
    for seed in ("0", "4242", "987654"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        proc = subprocess.run([sys.executable, "-c", SCRIPT, str(DATA)], env=env,
                              capture_output=True, text=True, check=True)
        outputs.append(json.loads(proc.stdout))
    assert outputs[0] == outputs[1] == outputs[2]
    assert len(outputs[0]) == 16


def test_planning_imports_only_the_standard_library():
    # modules a site .pth file imports at start-up (e.g. another package's hook) are not ours
    base = ("import sys, json; print(json.dumps(sorted(sys.modules)))")
    proc = subprocess.run([sys.executable, "-c", base], capture_output=True, text=True, check=True)
    at_startup = set(json.loads(proc.stdout))
    code = ("import sys, json; import tooluse.planning; "
            "print(json.dumps(sorted(sys.modules)))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    modules = [m for m in json.loads(proc.stdout) if m not in at_startup]
    stdlib = set(sys.stdlib_module_names)
    foreign = [m for m in modules if m.split(".")[0] not in stdlib
               and not (m.startswith("tooluse.planning")
                        or m in ("tooluse", "tooluse.errors", "tooluse.atoms", "tooluse.input_files"))
               and not m.startswith("_")]
    assert foreign == []


def test_source_files_stay_small():
    root = Path(planning.__file__).parent
    sizes = {str(p.relative_to(root)): len(p.read_text().splitlines()) for p in root.rglob("*.py")}
    assert max(sizes.values()) <= 320, sizes
