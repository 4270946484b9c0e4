<?xml version="1.0"?>
<!-- The hand of two_finger/two_finger.xml as a URDF, written by hand for the kinematics test:
     joint frames at the joints, links along +z at angle 0, distal joints' origins turned by the
     45 deg rest flexion of the XML's theta offset (about -y on chain 0, +y on chain 1). -->
<robot name="two_finger">
  <link name="palm">
    <inertial><origin xyz="0 0 -0.01"/><mass value="0.2"/>
      <inertia ixx="3.3333333333333335e-05" iyy="1.1333333333333333e-04" izz="1.3333333333333334e-04" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.01"/><geometry><box size="0.08 0.04 0.02"/></geometry></collision>
  </link>
  <link name="chain0_link0">
    <inertial><origin xyz="0 0 0.035"/><mass value="0.02"/>
      <inertia ixx="8.648333333333334e-06" iyy="8.541666666666666e-06" izz="8.566666666666667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.035"/><geometry><box size="0.015 0.017 0.07"/></geometry></collision>
  </link>
  <joint name="chain0_joint0" type="revolute">
    <parent link="palm"/><child link="chain0_link0"/>
    <origin xyz="0.03 0.01 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.6981317007977318" upper="1.7453292519943295" effort="10" velocity="10"/>
  </joint>
  <link name="chain0_link1">
    <inertial><origin xyz="0 0 0.025"/><mass value="0.02"/>
      <inertia ixx="4.648333333333333e-06" iyy="4.541666666666667e-06" izz="8.566666666666667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.015 0.017 0.05"/></geometry></collision>
  </link>
  <joint name="chain0_joint1" type="revolute">
    <parent link="chain0_link0"/><child link="chain0_link1"/>
    <origin xyz="0 0 0.07" rpy="0 -0.7853981633974483 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.7853981633974483" upper="1.1344640137963142" effort="10" velocity="10"/>
  </joint>
  <link name="chain1_link0">
    <inertial><origin xyz="0 0 0.035"/><mass value="0.02"/>
      <inertia ixx="8.648333333333334e-06" iyy="8.541666666666666e-06" izz="8.566666666666667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.035"/><geometry><box size="0.015 0.017 0.07"/></geometry></collision>
  </link>
  <joint name="chain1_joint0" type="revolute">
    <parent link="palm"/><child link="chain1_link0"/>
    <origin xyz="-0.03 -0.01 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.6981317007977318" upper="1.7453292519943295" effort="10" velocity="10"/>
  </joint>
  <link name="chain1_link1">
    <inertial><origin xyz="0 0 0.025"/><mass value="0.02"/>
      <inertia ixx="4.648333333333333e-06" iyy="4.541666666666667e-06" izz="8.566666666666667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.015 0.017 0.05"/></geometry></collision>
  </link>
  <joint name="chain1_joint1" type="revolute">
    <parent link="chain1_link0"/><child link="chain1_link1"/>
    <origin xyz="0 0 0.07" rpy="0 0.7853981633974483 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.7853981633974483" upper="1.1344640137963142" effort="10" velocity="10"/>
  </joint>
</robot>
