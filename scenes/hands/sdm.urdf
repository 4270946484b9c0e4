<?xml version="1.0"?>
<!-- SDM-like hand (Dollar & Howe): 4 fingers x 2 revolute joints, one tendon actuator.
     Hand frame = palm frame: origin on the palm face, +z approach, +x the closing axis.
     Rows of fingers at x = +-40 mm, interleaved (y = +38.1/-12.7 on +x, +12.7/-38.1 on -x).
     Links are boxes 15 mm thick (x) by 17 mm wide (y); proximal 70 mm, distal 50 mm, 20 g each.
     Joint angle 0 = link along +z; positive = flexion toward the palm centre line.
     Actuation (moment arms, springs, rest posture) is in sdm.yaml. -->
<robot name="sdm">
  <link name="palm">
    <inertial><origin xyz="0 0 -0.01"/><mass value="0.2"/>
      <inertia ixx="1.733333e-04" iyy="2.083333e-04" izz="3.683333e-04" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.01"/><geometry><box size="0.110 0.100 0.020"/></geometry></collision>
  </link>
  <link name="f1_proximal">
    <inertial><origin xyz="0 0 0.035"/><mass value="0.02"/>
      <inertia ixx="8.648333e-06" iyy="8.541667e-06" izz="8.566667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.035"/><geometry><box size="0.015 0.017 0.07"/></geometry></collision>
  </link>
  <joint name="f1_proximal" type="revolute">
    <parent link="palm"/><child link="f1_proximal"/>
    <origin xyz="0.04 0.0381 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="1.745329" effort="10" velocity="10"/>
  </joint>
  <link name="f1_distal">
    <inertial><origin xyz="0 0 0.025"/><mass value="0.02"/>
      <inertia ixx="4.648333e-06" iyy="4.541667e-06" izz="8.566667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.015 0.017 0.05"/></geometry></collision>
  </link>
  <joint name="f1_distal" type="revolute">
    <parent link="f1_proximal"/><child link="f1_distal"/>
    <origin xyz="0 0 0.070"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.919862" effort="10" velocity="10"/>
  </joint>
  <link name="f2_proximal">
    <inertial><origin xyz="0 0 0.035"/><mass value="0.02"/>
      <inertia ixx="8.648333e-06" iyy="8.541667e-06" izz="8.566667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.035"/><geometry><box size="0.015 0.017 0.07"/></geometry></collision>
  </link>
  <joint name="f2_proximal" type="revolute">
    <parent link="palm"/><child link="f2_proximal"/>
    <origin xyz="0.04 -0.0127 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="1.745329" effort="10" velocity="10"/>
  </joint>
  <link name="f2_distal">
    <inertial><origin xyz="0 0 0.025"/><mass value="0.02"/>
      <inertia ixx="4.648333e-06" iyy="4.541667e-06" izz="8.566667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.015 0.017 0.05"/></geometry></collision>
  </link>
  <joint name="f2_distal" type="revolute">
    <parent link="f2_proximal"/><child link="f2_distal"/>
    <origin xyz="0 0 0.070"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.919862" effort="10" velocity="10"/>
  </joint>
  <link name="f3_proximal">
    <inertial><origin xyz="0 0 0.035"/><mass value="0.02"/>
      <inertia ixx="8.648333e-06" iyy="8.541667e-06" izz="8.566667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.035"/><geometry><box size="0.015 0.017 0.07"/></geometry></collision>
  </link>
  <joint name="f3_proximal" type="revolute">
    <parent link="palm"/><child link="f3_proximal"/>
    <origin xyz="-0.04 0.0127 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.698132" upper="1.745329" effort="10" velocity="10"/>
  </joint>
  <link name="f3_distal">
    <inertial><origin xyz="0 0 0.025"/><mass value="0.02"/>
      <inertia ixx="4.648333e-06" iyy="4.541667e-06" izz="8.566667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.015 0.017 0.05"/></geometry></collision>
  </link>
  <joint name="f3_distal" type="revolute">
    <parent link="f3_proximal"/><child link="f3_distal"/>
    <origin xyz="0 0 0.070"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="1.919862" effort="10" velocity="10"/>
  </joint>
  <link name="f4_proximal">
    <inertial><origin xyz="0 0 0.035"/><mass value="0.02"/>
      <inertia ixx="8.648333e-06" iyy="8.541667e-06" izz="8.566667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.035"/><geometry><box size="0.015 0.017 0.07"/></geometry></collision>
  </link>
  <joint name="f4_proximal" type="revolute">
    <parent link="palm"/><child link="f4_proximal"/>
    <origin xyz="-0.04 -0.0381 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.698132" upper="1.745329" effort="10" velocity="10"/>
  </joint>
  <link name="f4_distal">
    <inertial><origin xyz="0 0 0.025"/><mass value="0.02"/>
      <inertia ixx="4.648333e-06" iyy="4.541667e-06" izz="8.566667e-07" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.025"/><geometry><box size="0.015 0.017 0.05"/></geometry></collision>
  </link>
  <joint name="f4_distal" type="revolute">
    <parent link="f4_proximal"/><child link="f4_distal"/>
    <origin xyz="0 0 0.070"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="1.919862" effort="10" velocity="10"/>
  </joint>
</robot>
