<?xml version="1.0"?>
<!-- Bad: link "upper" has principal moments 0.01, 0.01, 0.05: 0.01 + 0.01 < 0.05 violates the
     triangle inequality (no rigid body has this inertia; Simbody rejects it). -->
<robot name="bad_inertia">
  <link name="base"/>
  <link name="upper"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
