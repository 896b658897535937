"""Read a scene TOML file into a :class:`~tooluse.scene.specs.Scene`.

Strict: unknown keys, missing keys, wrong types, non-finite numbers, zero
axes, non-positive sizes and pitches, duplicate names and dangling references
are all :class:`~tooluse.errors.SceneError` naming the file and the key.
The format is documented in ``docs/scene-format.md``.
"""

from __future__ import annotations

import os
from pathlib import Path

from tooluse.errors import SceneError, format_choices
from tooluse.input_files import UnreadableFile, read_text_bounded
from tooluse.scene.specs import (
    TABLE_PLACE,
    BlockSpec,
    ExecutionSpec,
    FixtureSpec,
    HoleSpec,
    PlaceSpec,
    Pose,
    RobotSpec,
    Scene,
    ScrewSpec,
    TableSpec,
    ToolSpec,
)
from tooluse.scene.checks import check_scene, problem_name_from
from tooluse.scene.packages import PACKAGE_SCHEME, find_package_dir
from tooluse.scene.schema import MAX_ECHO, Table, read_toml_file

__all__ = ["load_scene", "PLACE_KINDS", "MAX_SCENE_BYTES", "MAX_OBJECTS"]

PLACE_KINDS = ("spot", "rack")
MAX_SCENE_BYTES = 1_000_000  # a scene file larger than this is refused before parsing
MAX_OBJECTS = 500  # screws + blocks + holes + tools + places + fixtures
MAX_DOMAIN_BYTES = 64 * 1024 * 1024  # as tooluse.planning.api.MAX_PDDL_BYTES


def _pose(t: Table, prefix: str = "") -> Pose:
    return Pose(t.vector3(prefix + "xyz"), t.vector3(prefix + "rpy", (0.0, 0.0, 0.0)))


def _robot(t: Table, base_dir: Path) -> RobotSpec:
    pkg = t.table("package_dirs", required=False)
    dirs: dict[str, str] = {}
    if pkg is not None:
        for name in sorted(pkg.data):
            d = (base_dir / pkg.string(name)).resolve()
            if not d.is_dir():
                raise pkg.error(name, f"package directory not found: {d}")
            dirs[name] = str(d)
        pkg.done()
    text = t.string("urdf")
    if text.startswith(PACKAGE_SCHEME):
        # package://NAME/path: NAME from [robot.package_dirs] or an installed distribution
        name, _, rest = text[len(PACKAGE_SCHEME):].partition("/")
        if name not in dirs:
            try:
                dirs[name] = find_package_dir(name)
            except LookupError as exc:
                raise t.error("urdf", str(exc)) from None
        package_root = Path(dirs[name]).resolve()
        urdf = (package_root / rest).resolve()
        if not urdf.is_relative_to(package_root):
            raise t.error("urdf", f"'{text[:MAX_ECHO]}' leaves its package folder {package_root}")
    else:
        urdf = (base_dir / text).resolve()
    if not urdf.is_file():
        what = "not a regular file" if urdf.exists() else "robot model file not found"
        raise t.error("urdf", f"{what}: {urdf}")
    package_dirs = tuple(sorted(dirs.items()))
    spec = RobotSpec(
        urdf=urdf,
        tip_link=t.string("tip_link", "tcp"),
        base_link=t.string("base_link") if t.has("base_link") else None,
        pose=Pose(t.vector3("xyz", (0, 0, 0)), t.vector3("rpy", (0, 0, 0))),
        home_deg=t.numbers("home"),
        package_dirs=package_dirs,
        locked_joints=t.strings("lock", ()),
    )
    t.done()
    return spec


def _screw(t: Table) -> ScrewSpec:
    spec = ScrewSpec(
        name=t.string("name"),
        pose=_pose(t),
        length=t.number("length", positive=True),
        radius=t.number("radius", positive=True),
        head_radius=t.number("head_radius", positive=True),
        head_height=t.number("head_height", positive=True),
        pitch=t.number("pitch", positive=True),
        drive=t.string("drive"),
        mass=t.number("mass", 0.005, positive=True),
    )
    if spec.head_radius <= spec.radius:
        raise t.error("head_radius", f"must exceed radius {spec.radius}, got {spec.head_radius}")
    t.done()
    return spec


def _hole(t: Table, block: str) -> HoleSpec:
    spec = HoleSpec(
        name=t.string("name"),
        block=block,
        xyz=t.vector3("xyz"),
        axis=t.vector3("axis", (0.0, 0.0, -1.0), unit=True),
        radius=t.number("radius", positive=True),
        depth=t.number("depth", positive=True),
        seated_depth=t.number("seated_depth", positive=True),
    )
    if spec.seated_depth > spec.depth:
        raise t.error(
            "seated_depth", f"{spec.seated_depth} is deeper than the hole's depth {spec.depth}"
        )
    t.done()
    return spec


def _block(t: Table) -> BlockSpec:
    name = t.string("name")
    spec = BlockSpec(
        name=name,
        pose=_pose(t),
        size=_size(t),
        mass=t.number("mass", 0.5, positive=True),
        holes=tuple(_hole(h, name) for h in t.tables("hole", required=True)),
    )
    if not spec.holes:
        raise t.error("hole", "a block needs at least one [[block.hole]]")
    t.done()
    return spec


def _tool(t: Table) -> ToolSpec:
    spec = ToolSpec(
        name=t.string("name"),
        pose=_pose(t),
        shaft_length=t.number("shaft_length", positive=True),
        shaft_radius=t.number("shaft_radius", positive=True),
        handle_length=t.number("handle_length", positive=True),
        handle_radius=t.number("handle_radius", positive=True),
        mass=t.number("mass", 0.1, positive=True),
        grip=_pose(t, "grip_"),
        tip=Pose(t.vector3("tip_xyz", (0, 0, 0)), t.vector3("tip_rpy", (180.0, 0, 0))),
        fits=t.strings("fits"),
    )
    t.done()
    return spec


def _fixture(t: Table) -> FixtureSpec:
    color = t.vector3("color") if t.has("color") else None
    if color is not None and not all(0.0 <= c <= 1.0 for c in color):
        raise t.error("color", f"expected three numbers in [0, 1] (red, green, blue), got {list(color)}")
    spec = FixtureSpec(name=t.string("name"), pose=_pose(t), size=_size(t), color=color)
    t.done()
    return spec


def _size(t: Table) -> tuple[float, float, float]:
    size = t.vector3("size")
    if any(v <= 0 for v in size):
        raise t.error("size", f"expected three positive extents, got {list(size)}")
    return size


def _place(t: Table) -> PlaceSpec:
    kind = t.string("kind", "spot")
    if kind not in PLACE_KINDS:
        raise t.error("kind", f"unknown place kind '{kind}'; valid choices: {format_choices(PLACE_KINDS)}")
    spec = PlaceSpec(name=t.string("name"), kind=kind, center=t.vector3("xyz"), size=_size(t))
    t.done()
    return spec


def _execution(t: Table | None) -> ExecutionSpec:
    if t is None:
        return ExecutionSpec()
    d = ExecutionSpec()
    spec = ExecutionSpec(
        dt=t.number("dt", d.dt, positive=True),
        linear_speed=t.number("linear_speed", d.linear_speed, positive=True),
        angular_speed=t.number("angular_speed", d.angular_speed, positive=True),
        drive_speed=t.number("drive_speed", d.drive_speed, positive=True),
        approach_distance=t.number("approach_distance", d.approach_distance, positive=True),
        lift_height=t.number("lift_height", d.lift_height, positive=True),
        insert_depth=t.number("insert_depth", d.insert_depth, positive=True),
        ratchet_margin=t.number("ratchet_margin", d.ratchet_margin, positive=True),
        seed=int(t.number("seed", d.seed, nonnegative=True)),
    )
    if spec.dt > 0.05:
        raise t.error("dt", f"control step {spec.dt} s is too coarse; use at most 0.05 s")
    t.done()
    return spec


def load_scene(path: str | os.PathLike[str]) -> Scene:
    """Read and check a scene file; every problem is a SceneError naming file and key."""
    path = Path(path)
    file = str(path)
    _, data = read_toml_file(path, "scene", MAX_SCENE_BYTES)
    top = Table(data, file, "")
    base_dir = path.resolve().parent
    robot = _robot(top.required_table("robot"), base_dir)
    table_t = top.required_table("table")
    table = TableSpec(pose=_pose(table_t), size=_size(table_t))
    table_t.done()
    domain = (base_dir / top.string("domain", "../domain/tooluse.pddl")).resolve()
    if not domain.exists():
        raise top.error("domain", f"PDDL domain file not found: {domain}")
    try:
        read_text_bounded(domain, MAX_DOMAIN_BYTES)
    except UnreadableFile as exc:
        raise top.error("domain", f"cannot read PDDL domain {domain}: {exc.reason}") from None
    scene = Scene(
        file=path,
        name=top.string("name") if top.has("name") else problem_name_from(path.stem),
        domain=domain,
        goal=top.string("goal"),
        robot=robot,
        table=table,
        screws=tuple(_screw(t) for t in top.tables("screw")),
        blocks=tuple(_block(t) for t in top.tables("block")),
        tools=tuple(_tool(t) for t in top.tables("tool")),
        places=tuple(_place(t) for t in top.tables("place")),
        execution=_execution(top.table("execution", required=False)),
        fixtures=tuple(_fixture(t) for t in top.tables("fixture")),
    )
    top.done()
    count = (len(scene.screws) + len(scene.blocks) + len(scene.holes) + len(scene.tools) + len(scene.places)
             + len(scene.fixtures))
    if count > MAX_OBJECTS:
        raise SceneError(file, "<top>", f"{count} objects; the limit is {MAX_OBJECTS}")
    _check_references(scene, file)
    check_scene(scene, file)
    return scene


def _check_references(scene: Scene, file: str) -> None:
    drives = {s.drive for s in scene.screws}
    for i, tool in enumerate(scene.tools):
        for kind in tool.fits:
            if kind not in drives:
                raise SceneError(
                    file,
                    f"tool[{i}].fits",
                    f"no screw has drive '{kind}'; screw drives in this scene: {format_choices(drives)}",
                )
