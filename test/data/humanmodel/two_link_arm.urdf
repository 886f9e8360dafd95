<?xml version="1.0"?>
<!-- Planar two-link arm for the closed-form inverse-dynamics test (test/humanmodel).
     Base welded to ground; shoulder and elbow rotate about +z; links hang along -y at q = 0.
     Link 1: m1 = 2 kg, length l1 = 0.5 m, COM at 0.2 m, Izz about COM 0.05 kg m^2.
     Link 2: m2 = 1.5 kg, COM at 0.15 m from the elbow, Izz about COM 0.02 kg m^2.
     The inertial of link 2 is rotated (rpy) to check that inertial frames are honoured. -->
<robot name="two_link_arm">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0 -0.2 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <link name="lower">
    <inertial>
      <origin xyz="0 -0.15 0" rpy="1.5707963267948966 0 0"/>
      <mass value="1.5"/>
      <!-- in the rotated frame C (C's y axis is the link's z axis): Izz_link = iyy_C -->
      <inertia ixx="0.018" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="100" velocity="10"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0 -0.5 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="2.5" effort="50" velocity="10"/>
  </joint>
</robot>
