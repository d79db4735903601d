<?xml version="1.0"?>
<!-- The two-fan variant of the default air-boat: the same hull with two fixed 0.25 m fans side by
     side at the stern, steered by differential thrust. Meshes are shared with models/airboat.
     Body frame: x forward, y left, z up. Format: docs/boat-model-format.md. -->
<robot name="airboat_twin">
  <flotilla sidecar="airboat_twin.yaml"/>

  <material name="hull_white">
    <color rgba="0.92 0.92 0.88 1"/>
  </material>
  <material name="guard_grey">
    <color rgba="0.25 0.27 0.30 1"/>
  </material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10.5"/>
      <inertia ixx="0.30" ixy="0" ixz="0" iyy="0.95" iyz="0" izz="1.08"/>
    </inertial>

    <visual name="hull">
      <geometry>
        <mesh filename="../airboat/meshes/hull.obj"/>
      </geometry>
      <material name="hull_white"/>
    </visual>
    <!-- The guard mesh is made for a 0.30 m fan: scaled by 0.85 it fits a 0.25 m fan. -->
    <visual name="fan_guard_left">
      <origin xyz="-0.40 0.15 0.32" rpy="0 0 0"/>
      <geometry>
        <mesh filename="../airboat/meshes/fan_guard.obj" scale="0.85 0.85 0.85"/>
      </geometry>
      <material name="guard_grey"/>
    </visual>
    <visual name="fan_guard_right">
      <origin xyz="-0.40 -0.15 0.32" rpy="0 0 0"/>
      <geometry>
        <mesh filename="../airboat/meshes/fan_guard.obj" scale="0.85 0.85 0.85"/>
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
