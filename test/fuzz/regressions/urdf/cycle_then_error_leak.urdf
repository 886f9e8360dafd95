<robot name="r"><link name="base"/><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="aa" type="fixed"><parent link="a"/><child link="a"/></joint>
<joint name="bad" type="fixed"><parent link="base"/></joint></robot>
