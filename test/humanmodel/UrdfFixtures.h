#pragma once
// URDF fixtures shared by the humanmodel tests.

namespace emusim_test {

// One joint of every URDF type in a chain of unit links. j1's axis is not unit length (the
// parser normalises it); j2 slides along +y; j3 puts c 1 m above b.
inline const char* jointTypesUrdf() {
  return R"(<robot name="types">
    <link name="base"/>
    <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="c"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="d"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="e"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <joint name="j1" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 2"/></joint>
    <joint name="j2" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="j3" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 0 1"/></joint>
    <joint name="j4" type="planar"><parent link="c"/><child link="d"/><axis xyz="0 0 1"/></joint>
    <joint name="j5" type="floating"><parent link="d"/><child link="e"/></joint>
  </robot>)";
}

}  // namespace emusim_test
