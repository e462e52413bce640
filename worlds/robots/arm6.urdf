<?xml version="1.0"?>
<!-- A 6-DOF test arm for panelsim (issue 15): the ARM5E of arm5e.urdf with a two-axis wrist added before
     its roll. Written by scripts/make_models.py; edit that script, not this file. Not a real arm:
     masses and efforts are estimates; wrist_yaw's effort is 0 (unknown) on purpose. -->
<robot name="arm6">
  <link name="base_link">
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
  <link name="arm_base"/>
  <joint name="base_link_to_arm_base" type="fixed">
    <parent link="base_link"/>
    <child link="arm_base"/>
    <origin xyz="0 0 0.13" rpy="0 0 0"/>
  </joint>
  <link name="link1">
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
  <joint name="slew" type="revolute">
    <parent link="arm_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="0.5488" effort="60" velocity="1"/>
  </joint>
  <link name="link2">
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
  <joint name="shoulder" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.08052 0 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.58665" effort="120" velocity="1"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.0807295216806 0.00582330575895 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.00435026263565" ixy="-0.00218427860064" ixz="0" iyy="0.0383202158363" iyz="0" izz="0.0380995170357"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm6_link3.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm6_link3.obj"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.438492379277 0.0614700067987 0" rpy="0 0 0.139277274"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.15294" effort="80" velocity="1"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.00145499951457 0.000617610651954 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000529898472843" ixy="4.12998017468e-06" ixz="0" iyy="0.000521921921861" iyz="0" izz="0.000449067983672"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm6_link4.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm6_link4.obj"/></geometry>
    </collision>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.284681918417 0.0306723934979 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="1"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.00036571110588" ixy="0" ixz="0" iyy="0.00031142221176" iyz="0" izz="0.00036571110588"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../../meshes/arm6_link5.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="../../meshes/arm6_link5.obj"/></geometry>
    </collision>
  </link>
  <joint name="wrist_yaw" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.0322176698675 0.0136755895051 0" rpy="0 0 0.401425728205"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="0" velocity="1"/>
  </joint>
  <link name="palm">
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
  <joint name="wrist_roll" type="continuous">
    <parent link="link5"/>
    <child link="palm"/>
    <origin xyz="0.035 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="tool"/>
  <joint name="palm_to_tool" type="fixed">
    <parent link="palm"/>
    <child link="tool"/>
    <origin xyz="0 0 0.1485" rpy="0 0 0"/>
  </joint>
  <link name="jaw_lower">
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
  <joint name="jaw" type="revolute">
    <parent link="palm"/>
    <child link="jaw_lower"/>
    <origin xyz="-0.04 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.05816" upper="1.337696" effort="10" velocity="1"/>
  </joint>
  <link name="jaw_upper">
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
  <joint name="jaw_mimic" type="revolute">
    <parent link="palm"/>
    <child link="jaw_upper"/>
    <origin xyz="0.04 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05816" upper="1.337696" effort="10" velocity="1"/>
    <mimic joint="jaw" multiplier="1" offset="0"/>
  </joint>
</robot>
