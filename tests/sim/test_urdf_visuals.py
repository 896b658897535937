"""A URDF without its visual elements (for simulated, never drawn arms)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from tooluse.sim.urdf_visuals import without_visuals

URDF = """<?xml version="1.0"?>
<robot name="two">
  <!-- a <visual> in a comment is not an element -->
  <link name="a">
    <visual><geometry><mesh filename="package://p/a.dae"/></geometry></visual>
    <collision><geometry><cylinder radius="0.1" length="0.2"/></geometry></collision>
    <inertial><mass value="1.0"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <link name="b">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
    <visual><geometry><sphere radius="0.1"/></geometry></visual>
  </link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>
"""


def test_visual_elements_are_removed_and_nothing_else() -> None:
    out = without_visuals(URDF)
    assert out is not None
    root = ET.fromstring(out)
    assert root.findall(".//visual") == []
    links = {link.get("name"): link for link in root.iter("link")}
    assert sorted(links) == ["a", "b"]
    assert [c.tag for c in links["a"]] == ["collision", "inertial"]
    assert links["a"].find("collision/geometry/cylinder").get("radius") == "0.1"
    joint = root.find("joint")
    assert joint.get("name") == "j" and joint.find("limit").get("upper") == "1"


def test_a_model_without_visuals_is_returned_as_it_is() -> None:
    text = "<robot name='r'><link name='a'/></robot>"
    assert without_visuals(text) == text


def test_not_a_urdf_gives_none() -> None:
    assert without_visuals("<robot><link></robot>") is None  # not well-formed
    assert without_visuals("<sdf><link name='a'><visual/></link></sdf>") is None
