"""Spec files: bad specs get one line naming file and key (exit 2); samples depend on (seed, index) only."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.batch.helpers import ROOT, SCENE, write_spec
from tooluse.batch.sampling import build_scene, draw_sample, draw_samples
from tooluse.batch.spec import load_spec
from tooluse.cli import main

BAD = [
    (f'scene = "{SCENE}"\nrunz = 3\n', "runz", "unknown key"),
    ('scene = "no_such_scene.toml"\n', "scene", "scene file not found"),
    (f'scene = "{SCENE}"\nruns = 2.5\n', "runs", "whole number"),
    (f'scene = "{SCENE}"\n[[pose]]\nobject = "screw9"\ndx = 0.01\n', "pose[0].object", "valid choices: block1, driver1, screw1"),
    (f'scene = "{SCENE}"\n[[pose]]\nobject = "screw1"\ndx = [0.02, -0.02]\n', "pose[0].dx", "low <= high"),
    (f'scene = "{SCENE}"\n[[screw]]\nname = "screw1"\npitch = [0.0, 0.004]\n', "screw[0].pitch", "positive"),
    (f'scene = "{SCENE}"\n[fault]\nkinds = ["explode"]\n', "fault.kinds", "valid choices: block, displace, drop"),
    (f'scene = "{SCENE}"\n[fault]\nfar = 2\n', "fault.far", "probability"),
    (f'scene = "{SCENE}"\ngoal = ["(screwed screw1 hole9)"]\n', "goal[0]", "hole9"),
    (f'scene = "{SCENE}"\nphysics = "yes"\n', "physics", "booleans"),
    (f'scene = "{SCENE}"\n[generator]\nname = "clutterz"\n', "generator.name", "valid choices: clutter"),
    (f'scene = "{SCENE}"\n[generator]\nname = "clutter"\nfixturez = 2\n', "generator.fixturez", "valid choices:"),
    (f'scene = "{SCENE}"\n[generator]\nname = "clutter"\nloose = [3, 1]\n', "generator.loose", "low <= high"),
    (f'scene = "{SCENE}"\n[grid]\nscenes = ["{SCENE}"]\n', "scene", "[grid]"),
    ('scene = "\n', "<toml>", "not valid TOML"),
]


@pytest.mark.parametrize("text,key,message", BAD, ids=[b[1] for b in BAD])
def test_a_bad_spec_gets_one_line_naming_file_and_key_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, key: str, message: str
) -> None:
    spec = write_spec(tmp_path, text)
    code = main(["batch", str(spec), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and err.startswith(f"tooluse: error: {spec}: {key}: ")
    assert message in err
    assert not (tmp_path / "out").exists()  # nothing started


def test_a_bad_spec_from_the_shell_is_one_line_without_traceback(tmp_path: Path) -> None:
    spec = write_spec(tmp_path, f'scene = "{SCENE}"\n[fault]\nat = [0, 3]\n')
    proc = subprocess.run([sys.executable, "-m", "tooluse", "batch", str(spec), "--out", str(tmp_path / "o")],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    assert proc.stderr.splitlines() == [proc.stderr.strip()] and "fault.at" in proc.stderr
    assert "Traceback" not in proc.stderr


def _as_data(samples: list) -> list:
    return [(repr(s), s.params) for s in samples]


def test_the_same_spec_and_seed_give_the_same_samples(tmp_path: Path) -> None:
    spec = load_spec(write_spec(tmp_path))
    first = draw_samples(spec, 5, 12)
    assert _as_data(first) == _as_data(draw_samples(load_spec(write_spec(tmp_path)), 5, 12))
    # sample i does not depend on how many are drawn, nor on the samples before it
    assert _as_data([draw_sample(spec, 5, 9)]) == _as_data(first[9:10])
    assert _as_data(draw_samples(spec, 5, 4)) == _as_data(first[:4])
    # another seed gives other samples; the samples of one seed are not all alike
    assert _as_data(draw_samples(spec, 6, 12)) != _as_data(first)
    assert len({json.dumps(s.params) for s in first}) == 12
    # and the scene a sample runs on carries its drawn offset
    dx = first[3].params["screw1.dx_m"]
    x0 = build_scene(draw_sample(spec, 5, 0)).screw("screw1").pose.xyz[0] - first[0].params["screw1.dx_m"]
    assert build_scene(first[3]).screw("screw1").pose.xyz[0] == pytest.approx(x0 + dx, abs=1e-12)


def test_samples_are_the_same_in_another_interpreter(tmp_path: Path) -> None:
    """No hash order, no process state: a fresh interpreter with another hash seed draws the same."""
    spec_file = write_spec(tmp_path)
    code = (
        "import json, sys\n"
        "from tooluse.batch.spec import load_spec\n"
        "from tooluse.batch.sampling import draw_samples\n"
        f"s = draw_samples(load_spec({str(spec_file)!r}), 11, 8)\n"
        "print(json.dumps([[repr(x), x.params] for x in s]))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                          env={**os.environ, "PYTHONHASHSEED": "12345"}, cwd=ROOT, check=True)
    here = [[repr(x), x.params] for x in draw_samples(load_spec(spec_file), 11, 8)]
    assert json.loads(proc.stdout) == json.loads(json.dumps(here))


def test_a_grid_cycles_through_its_cases(tmp_path: Path) -> None:
    spec = load_spec(write_spec(tmp_path, f'[grid]\nscenes = ["{SCENE}"]\ngoals = ["(at screw1 spot1)", '
                                          f'"(screwed screw1 hole1)"]\nseeds = [3, 4]\n'))
    assert spec.runs == 4
    samples = draw_samples(spec, 0, 8)
    assert [(s.goal, s.run_seed) for s in samples[:4]] == [("(at screw1 spot1)", 3), ("(at screw1 spot1)", 4),
                                                           ("(screwed screw1 hole1)", 3), ("(screwed screw1 hole1)", 4)]
    assert [(s.goal, s.run_seed) for s in samples[4:]] == [(s.goal, s.run_seed) for s in samples[:4]]


def test_the_shipped_specs_load() -> None:
    for name in ("batch_faults.toml", "batch_scenes.toml", "batch_grid.toml"):
        spec = load_spec(ROOT / "worlds" / name)
        assert draw_sample(spec, 0, 0).index == 0


@pytest.mark.parametrize("address,message", [("127.0.0.1:1", "no Ray cluster answers"), ("nonsense", "HOST:PORT")])
def test_an_address_without_a_cluster_is_one_line_and_exit_2_not_a_hang(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], address: str, message: str
) -> None:
    code = main(["batch", str(write_spec(tmp_path)), "--out", str(tmp_path / "out"), "--address", address])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and f"--address {address}: " in err and message in err


@pytest.mark.parametrize("option,value", [("--seed", "-1"), ("--runs", "0"), ("--workers", "0"), ("--only", "-2")])
def test_a_bad_option_is_one_line_naming_it_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], option: str, value: str
) -> None:
    code = main(["batch", str(write_spec(tmp_path)), "--out", str(tmp_path / "out"), option, value])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and f"{option}: " in err


def test_without_ray_installed_the_batch_says_how_to_get_it(tmp_path: Path) -> None:
    code = (
        "import sys\n"
        "sys.modules['ray'] = None  # as if not installed: importing it raises ImportError\n"
        "from tooluse.cli import main\n"
        f"raise SystemExit(main(['batch', {str(write_spec(tmp_path))!r}, '--out', {str(tmp_path / 'o')!r}]))\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 2 and len(proc.stderr.splitlines()) == 1
    assert "pip install 'tooluse[batch]'" in proc.stderr and not (tmp_path / "o").exists()


def test_an_out_folder_that_cannot_be_written_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder", encoding="utf-8")
    code = main(["batch", str(write_spec(tmp_path)), "--out", str(blocker / "sub"), "--serial"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and f"--out {blocker / 'sub'}: cannot write there" in err
