<?xml version="1.0"?>
<!-- ARM5E (CSIP Light-Weight ARM5E) for panelsim. Written by scripts/make_models.py; edit that script,
     not this file. Kinematics: ../shared/FACTS.md (UWSim g500ARM5.urdf, on the DH model of the ARM5E).
     Link masses are ESTIMATES (not published; whole arm about 29 kg in air); inertias follow from the
     collision meshes at uniform density. Efforts and velocities are estimates too. -->
<robot name="arm5e">
  <link name="base_link"/>
  <joint name="base_link_to_part0" type="fixed">
    <parent link="base_link"/>
    <child link="part0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="part0">
    <inertial>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.013097098562" ixy="0" ixz="0" iyy="0.013097098562" iyz="0" izz="0.0121108637907"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm5e_part0.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm5e_part0.obj"/></geometry>
    </collision>
  </link>
  <link name="kinematic_base"/>
  <joint name="part0_to_kinematic_base" type="fixed">
    <parent link="part0"/>
    <child link="kinematic_base"/>
    <origin xyz="0 0 0.13" rpy="0 0 0"/>
  </joint>
  <link name="part1">
    <inertial>
      <origin xyz="0.0286599952506 0 0.00783500118735" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.00669856609442" ixy="0" ixz="0.000898204387272" iyy="0.0109919613052" iyz="0" izz="0.011841425206"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm5e_part1.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm5e_part1.obj"/></geometry>
    </collision>
  </link>
  <joint name="Slew" type="revolute">
    <parent link="kinematic_base"/>
    <child link="part1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="0.5488" effort="60" velocity="1"/>
  </joint>
  <link name="part2">
    <inertial>
      <origin xyz="0.154993981063 0.0217278144843 0" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.010888976567" ixy="-0.0203866562293" ixz="0" iyy="0.152942415553" iyz="0" izz="0.155305253261"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm5e_part2.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm5e_part2.obj"/></geometry>
    </collision>
  </link>
  <joint name="Shoulder" type="revolute">
    <parent link="part1"/>
    <child link="part2"/>
    <origin xyz="0.08052 0 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.58665" effort="120" velocity="1"/>
  </joint>
  <link name="part3">
    <inertial>
      <origin xyz="0.118250862782 0.0197646843063 0" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.00678589205171" ixy="-0.0120045386977" ixz="0" iyy="0.0765852298944" iyz="0" izz="0.0782346602915"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm5e_part3.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm5e_part3.obj"/></geometry>
    </collision>
  </link>
  <joint name="Elbow" type="revolute">
    <parent link="part2"/>
    <child link="part3"/>
    <origin xyz="0.438492379277 0.0614700067987 0" rpy="0 0 0.139277274"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.15294" effort="80" velocity="1"/>
  </joint>
  <link name="part4_base">
    <inertial>
      <origin xyz="0 0 0.0148321608807" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.0027780521039" ixy="0" ixz="0" iyy="0.00330988262427" iyz="0" izz="0.0038046619916"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm5e_part4_base.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm5e_part4_base.obj"/></geometry>
    </collision>
  </link>
  <joint name="JawRotate" type="revolute">
    <parent link="part3"/>
    <child link="part4_base"/>
    <origin xyz="0.349117258152 0.058023572508 0" rpy="1.57079632679 0 1.972222055"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265359" upper="3.14159265359" effort="15" velocity="1"/>
  </joint>
  <link name="end_effector"/>
  <joint name="part4_base_to_end_effector" type="fixed">
    <parent link="part4_base"/>
    <child link="end_effector"/>
    <origin xyz="0 0 0.1485" rpy="0 0 0"/>
  </joint>
  <link name="part4_jaw1">
    <inertial>
      <origin xyz="0.0183256351039 0 0.0606016166282" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000408974545529" ixy="0" ixz="-2.98717524761e-05" iyy="0.00034447269991" iyz="0" izz="0.000173390687098"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm5e_part4_jaw1.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm5e_part4_jaw1.obj"/></geometry>
    </collision>
  </link>
  <joint name="JawOpening" type="revolute">
    <parent link="part4_base"/>
    <child link="part4_jaw1"/>
    <origin xyz="-0.04 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.05816" upper="1.337696" effort="10" velocity="1"/>
  </joint>
  <link name="part4_jaw2">
    <inertial>
      <origin xyz="-0.0135483870968 0 0.0604668458781" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.000525067247297" ixy="0" ixz="2.70811654527e-05" iyy="0.000420630306611" iyz="0" izz="0.000271250156087"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm5e_part4_jaw2.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm5e_part4_jaw2.obj"/></geometry>
    </collision>
  </link>
  <joint name="JawOpeningMimic" type="revolute">
    <parent link="part4_base"/>
    <child link="part4_jaw2"/>
    <origin xyz="0.04 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05816" upper="1.337696" effort="10" velocity="1"/>
    <mimic joint="JawOpening" multiplier="1" offset="0"/>
  </joint>
</robot>
