<?xml version="1.0"?>
<!-- The example quadrotor: a small fixed-pitch, RPM-controlled X quadrotor
     (1.5 kg, 10-inch propellers), the same aircraft examples/host_app builds in
     C++. Body axes FRD; hubs 0.18 m forward/aft and left/right of the CG and
     3 cm above it.
       rotor1 front-right ccw   rotor3 front-left cw
       rotor4 rear-right  cw    rotor2 rear-left  ccw
     Pilot inputs: lat (+ rolls right), lon (+ pitches nose up), col (+ climbs),
     ped (+ yaws nose right). The format is documented in docs/aircraft-format.md. -->
<robot name="quadrotor" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.029" ixy="0" ixz="0" iyy="0.029" iyz="0" izz="0.055"/>
    </inertial>
  </link>
  <link name="rotor1_link"/>
  <joint name="rotor1_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor1_link"/>
    <origin xyz="0.18 0.18 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="rotor2_link"/>
  <joint name="rotor2_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor2_link"/>
    <origin xyz="-0.18 -0.18 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="rotor3_link"/>
  <joint name="rotor3_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor3_link"/>
    <origin xyz="0.18 -0.18 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="rotor4_link"/>
  <joint name="rotor4_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor4_link"/>
    <origin xyz="-0.18 0.18 -0.03" rpy="0 0 0"/>
  </joint>

  <colibri:aircraft frame="FRD" base_link="base_link">
    <colibri:fuselage>
      <colibri:param name="drag_area_x" value="0.01" unit="m^2"/>
      <colibri:param name="drag_area_y" value="0.01" unit="m^2"/>
      <colibri:param name="drag_area_z" value="0.02" unit="m^2"/>
    </colibri:fuselage>
  </colibri:aircraft>

  <colibri:rotor name="rotor1" link="rotor1_link" sense="ccw" file="components/prop_10in.xml">
    <colibri:speed mode="control">
      <colibri:param name="omega" value="620" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor2" link="rotor2_link" sense="ccw" file="components/prop_10in.xml">
    <colibri:speed mode="control">
      <colibri:param name="omega" value="620" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor3" link="rotor3_link" sense="cw" file="components/prop_10in.xml">
    <colibri:speed mode="control">
      <colibri:param name="omega" value="620" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor4" link="rotor4_link" sense="cw" file="components/prop_10in.xml">
    <colibri:speed mode="control">
      <colibri:param name="omega" value="620" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>

  <!-- e = K delta + b: columns lat lon col ped, in rad/s per unit input. -->
  <colibri:mixer name="mixer" inputs="lat lon col ped">
    <colibri:effector name="rotor1.omega" unit="rad/s" bias="620" min="150" max="1200" gains="-50 50 100 50"/>
    <colibri:effector name="rotor2.omega" unit="rad/s" bias="620" min="150" max="1200" gains="50 -50 100 50"/>
    <colibri:effector name="rotor3.omega" unit="rad/s" bias="620" min="150" max="1200" gains="50 50 100 -50"/>
    <colibri:effector name="rotor4.omega" unit="rad/s" bias="620" min="150" max="1200" gains="-50 -50 100 -50"/>
  </colibri:mixer>

  <!-- delta = delta_pilot - K_sas (y - y_trim); gains per rad/s and per rad. -->
  <colibri:sas name="sas" feedback="body.p body.q body.r body.phi body.theta">
    <colibri:gains input="lat" values="0.5 0 0 2 0"/>
    <colibri:gains input="lon" values="0 0.5 0 0 2"/>
    <colibri:gains input="ped" values="0 0 3 0 0"/>
  </colibri:sas>
</robot>
