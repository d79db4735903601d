<?xml version="1.0"?>
<!-- Test model of tests/mission/boat_lost_test.cc: the default air-boat's body (mass, inertia,
     collision box) with a box for its look and the sidecar tippy.yaml. -->
<robot name="tippy">
  <flotilla sidecar="tippy.yaml"/>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.25" ixy="0" ixz="0" iyy="0.9" iyz="0" izz="1.0"/>
    </inertial>
    <visual name="hull">
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <box size="1.0 0.5 0.2"/>
      </geometry>
    </visual>
    <collision name="hull_box">
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <box size="1.0 0.5 0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
