<?xml version="1.0"?>
<!-- Bad: joint "shoulder" has the unknown type "ball" (URDF has no ball joint). -->
<robot name="bad_joint_type">
  <link name="base"/>
  <link name="upper"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="shoulder" type="ball"><parent link="base"/><child link="upper"/></joint>
</robot>
