<?xml version="1.0"?>
<!-- Flotilla's default air-boat: a 10 kg, 1.0 m x 0.5 m planing hull with one vectored fan at the
     stern (like the Platypus Lutra). Body frame: x forward, y left, z up; origin on the centre line,
     5 cm above the hull bottom. Format: docs/boat-model-format.md. -->
<robot name="airboat">
  <flotilla sidecar="airboat.yaml"/>

  <material name="hull_white">
    <color rgba="0.92 0.92 0.88 1"/>
  </material>
  <material name="guard_grey">
    <color rgba="0.25 0.27 0.30 1"/>
  </material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.25" ixy="0" ixz="0" iyy="0.9" iyz="0" izz="1.0"/>
    </inertial>

    <visual name="hull">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="meshes/hull.obj"/>
      </geometry>
      <material name="hull_white"/>
    </visual>
    <visual name="fan_guard">
      <origin xyz="-0.40 0 0.35" rpy="0 0 0"/>
      <geometry>
        <mesh filename="meshes/fan_guard.obj"/>
      </geometry>
      <material name="guard_grey"/>
    </visual>

    <collision name="hull_box">
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <box size="1.0 0.5 0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
