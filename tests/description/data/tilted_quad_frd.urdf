<?xml version="1.0"?>
<!-- A 1.5 kg X quadrotor with tilted rotors, a forward payload on a rotated
     mount and massive rotor links, written in FRD axes. tilted_quad_flu.urdf
     describes the same physical aircraft in FLU axes: positions (x, -y, -z),
     rpy (r, -p, -y), inertia ixy and ixz negated. -->
<robot name="tilted_quad" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.025" ixy="0" ixz="-0.001" iyy="0.027" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <link name="payload_link">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0.4"/>
      <mass value="0.1"/>
      <inertia ixx="0.0002" ixy="1e-05" ixz="0" iyy="0.00025" iyz="2e-05" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="payload_mount" type="fixed">
    <parent link="base_link"/>
    <child link="payload_link"/>
    <origin xyz="0.1 0.02 0.05" rpy="0 0.3 0"/>
  </joint>
  <link name="rotor1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.025"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="rotor1_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor1_link"/>
    <origin xyz="0.18 0.18 -0.03" rpy="0.05 0.03 0.2"/>
  </joint>
  <link name="rotor2_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.025"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="rotor2_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor2_link"/>
    <origin xyz="-0.18 -0.18 -0.03" rpy="-0.05 -0.03 0.2"/>
  </joint>
  <link name="rotor3_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.025"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="rotor3_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor3_link"/>
    <origin xyz="0.18 -0.18 -0.03" rpy="-0.05 0.03 -0.2"/>
  </joint>
  <link name="rotor4_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.025"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="rotor4_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor4_link"/>
    <origin xyz="-0.18 0.18 -0.03" rpy="0.05 -0.03 -0.2"/>
  </joint>

  <colibri:aircraft frame="FRD">
    <colibri:fuselage>
      <colibri:param name="drag_area_x" value="0.01" unit="m^2"/>
      <colibri:param name="drag_area_y" value="0.01" unit="m^2"/>
      <colibri:param name="drag_area_z" value="0.02" unit="m^2"/>
    </colibri:fuselage>
  </colibri:aircraft>

  <colibri:rotor name="rotor1" link="rotor1_link" sense="ccw" file="components/prop_9in.xml">
    <colibri:speed mode="control">
      <colibri:param name="omega" value="700" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor2" link="rotor2_link" sense="ccw" file="components/prop_9in.xml">
    <colibri:speed mode="control">
      <colibri:param name="omega" value="700" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor3" link="rotor3_link" sense="cw" file="components/prop_9in.xml">
    <colibri:speed mode="control">
      <colibri:param name="omega" value="700" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor4" link="rotor4_link" sense="cw" file="components/prop_9in.xml">
    <colibri:speed mode="control">
      <colibri:param name="omega" value="700" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>

  <colibri:mixer name="mixer" inputs="lat lon col ped">
    <colibri:effector name="rotor1.omega" unit="rad/s" bias="700" min="150" max="1500" gains="-50 50 100 50"/>
    <colibri:effector name="rotor2.omega" unit="rad/s" bias="700" min="150" max="1500" gains="50 -50 100 50"/>
    <colibri:effector name="rotor3.omega" unit="rad/s" bias="700" min="150" max="1500" gains="50 50 100 -50"/>
    <colibri:effector name="rotor4.omega" unit="rad/s" bias="700" min="150" max="1500" gains="-50 -50 100 -50"/>
  </colibri:mixer>

  <colibri:sas name="sas" feedback="body.p body.q body.r body.phi body.theta">
    <colibri:gains input="lat" values="0.5 0 0 2 0"/>
    <colibri:gains input="lon" values="0 0.5 0 0 2"/>
    <colibri:gains input="ped" values="0 0 3 0 0"/>
  </colibri:sas>
</robot>
