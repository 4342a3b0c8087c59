"""C++ errors arrive as Python exceptions with the same message."""
import pytest

import robodyn as rd

BAD = """<robot name="bad">
  <link name="a">
    <inertial>
      <mass value="-1"/>
      <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
</robot>
"""


def test_bad_urdf_names_file_and_line(tmp_path):
    path = tmp_path / "bad.urdf"
    path.write_text(BAD)
    with pytest.raises(rd.UrdfError) as info:
        rd.Mechanism.from_urdf(str(path), strict=True)
    assert str(info.value).startswith(f"{path}:4:")
    assert info.value.file == str(path) and info.value.line == 4
    assert isinstance(info.value, rd.Error) and isinstance(info.value, RuntimeError)
    # Lenient (the default, as urdfdom): the <inertial> is ignored, with the same located warning.
    lenient = rd.Mechanism.from_urdf(str(path))
    assert any(w.startswith(f"{path}:4:") and "negative mass" in w for w in lenient.warnings)


def test_bad_urdf_string_and_missing_file(tmp_path):
    with pytest.raises(rd.UrdfError, match=r"^mine\.urdf:4:"):
        rd.Mechanism.from_urdf_string(BAD, "mine.urdf", strict=True)
    with pytest.raises(rd.UrdfError, match="nothing.urdf"):
        rd.Mechanism.from_urdf(str(tmp_path / "nothing.urdf"))


def test_unknown_names_list_the_closest(atlas_path):
    mech = rd.Mechanism.from_urdf(atlas_path, floating=True)
    with pytest.raises(rd.Error, match="l_foot"):
        mech.find_body("l_fot")
    state = rd.MechanismState(mech)
    with pytest.raises(rd.Error, match="out of range"):
        rd.geometric_jacobian(state, 1000)
