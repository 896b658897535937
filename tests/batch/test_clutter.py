"""The clutter generator: reproducible, valid, and cluttering near the tray, block and rack."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from tooluse.batch.clutter import DEFAULTS, anchors, clutter
from tooluse.batch.sampling import build_scene, draw_samples
from tooluse.batch.spec import load_spec
from tooluse.errors import SceneError
from tooluse.scene import load_scene
from tooluse.scene.checks import check_scene

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "worlds" / "batch_clutter.toml"
BASES = [ROOT / "worlds" / "screwdriver.toml", ROOT / "worlds" / "screwdriver_panda.toml",
         ROOT / "worlds" / "rack_on_stand.toml"]


def _fingerprint(scene) -> tuple:  # type: ignore[no-untyped-def]
    return (tuple((f.name, f.pose, f.size) for f in scene.fixtures), tuple((s.name, s.pose) for s in scene.screws),
            tuple((b.name, b.pose) for b in scene.blocks), tuple((p.name, p.center) for p in scene.places),
            tuple((t.name, t.pose) for t in scene.tools))


def test_the_same_seed_gives_the_same_scenes_and_another_seed_others() -> None:
    spec = load_spec(SPEC)
    a = [_fingerprint(build_scene(s)) for s in draw_samples(spec, 5, 8)]
    b = [_fingerprint(build_scene(s)) for s in reversed(draw_samples(spec, 5, 8))]
    assert a == b[::-1]
    c = [_fingerprint(build_scene(s)) for s in draw_samples(spec, 6, 8)]
    assert all(x != y for x, y in zip(a, c))
    assert len(set(a)) == len(a)


@pytest.mark.parametrize("base", BASES, ids=[b.stem for b in BASES])
def test_every_sample_passes_the_scene_checks_and_clutter_stands_near_an_anchor(base: Path) -> None:
    scene = load_scene(base)
    lo_gap, hi_gap = DEFAULTS["near"]
    boxes = loose = 0
    for i in range(30):
        out, drawn = clutter(scene, np.random.default_rng([0, i, 2]), {})
        check_scene(out, "sample")  # raises if the scene checks refuse it
        near = anchors(out)
        added = [f for f in out.fixtures if f.name.startswith("clutter_box")]
        extra = [s for s in out.screws if s.name.startswith("loose_screw")]
        assert drawn["fixtures"] == len(added) and drawn["loose"] == len(extra)
        assert drawn["near_tray"] + drawn["near_block"] + drawn["near_rack"] == len(added) + len(extra)
        for item, own in [(f, math.hypot(*f.size[:2]) / 2) for f in added] + [(s, s.head_radius) for s in extra]:
            xy = np.array(item.pose.xyz[:2])
            gaps = [float(np.linalg.norm(xy - c)) - half - own for _, _, c, half in near]
            assert any(lo_gap - 1e-9 <= g <= hi_gap + 1e-9 for g in gaps), (i, item.name, gaps)
        boxes, loose = boxes + len(added), loose + len(extra)
        base_r = np.array(out.robot.pose.xyz[:2])
        for b in out.blocks:
            assert DEFAULTS["reach"][0] <= float(np.linalg.norm(np.array(b.pose.xyz[:2]) - base_r)) <= DEFAULTS["reach"][1]
    assert boxes >= 30 and loose > 0  # 1-3 boxes a scene, 0-2 loose screws


def test_the_shifts_stay_in_their_ranges_and_move_what_stands_in_a_region() -> None:
    scene = load_scene(BASES[0])
    for i in range(20):
        out, drawn = clutter(scene, np.random.default_rng([1, i, 2]), {"fixtures": [0, 0], "loose": [0, 0]})
        assert abs(drawn["tray1.dx_m"]) <= DEFAULTS["tray_shift"] and abs(drawn["block1.yaw_deg"]) <= DEFAULTS["block_yaw"]
        d = np.array(out.screw("screw1").pose.xyz) - np.array(scene.screw("screw1").pose.xyz)
        assert d[:2] == pytest.approx([drawn["tray1.dx_m"], drawn["tray1.dy_m"]], abs=1e-4)
        assert out.place("tray1").contains(np.array(out.screw("screw1").pose.xyz))
        assert out.place("rack1").contains(np.array(out.tool("driver1").pose.xyz))


def test_a_stand_under_the_rack_moves_with_it() -> None:
    scene = load_scene(BASES[2])
    out, drawn = clutter(scene, np.random.default_rng(3), {"fixtures": [0, 0], "loose": [0, 0]})
    stand = next(f for f in out.fixtures if not f.name.startswith("clutter_box"))
    old = next(f for f in scene.fixtures if f.name == stand.name)
    assert stand.pose.xyz[0] - old.pose.xyz[0] == pytest.approx(drawn["rack1.dx_m"], abs=1e-4)


def test_impossible_ranges_end_with_one_error_naming_the_key() -> None:
    scene = load_scene(BASES[0])
    with pytest.raises(SceneError, match=r"max_tries: no valid clutter scene in 5 draws"):
        clutter(scene, np.random.default_rng(0), {"fixtures": [20, 20], "box_size": [0.3, 0.3], "max_tries": 5})
    with pytest.raises(SceneError, match=r"fixturez: unknown clutter parameter; valid choices: block_shift"):
        clutter(scene, np.random.default_rng(0), {"fixturez": 1})


def test_the_panda_spec_draws_the_same_clutter_on_the_panda_scene() -> None:
    lwa, panda = load_spec(SPEC), load_spec(ROOT / "worlds" / "batch_clutter_panda.toml")
    for a, b in zip(draw_samples(lwa, 0, 4), draw_samples(panda, 0, 4)):
        assert a.params == b.params and Path(b.scene).name == "screwdriver_panda.toml"
        sa, sb = build_scene(a), build_scene(b)
        assert [f.pose for f in sa.fixtures] == [f.pose for f in sb.fixtures]
        assert sb.robot.tip_link == "panda_hand_tcp"
