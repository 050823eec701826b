<?xml version="1.0"?>
<!-- Individual-blade rotors (model="blades"): every attribute and parameter
     that only that model takes, at least once. A coaxial-like test article:
     a hinged, offset-hinged upper rotor on the generic airfoil table with a
     tip-loss factor, and a rigid lower rotor reading the same table through a
     relative path, with Prandtl tip loss. Checked value by value in
     tests/blocks/blade_element_rotor_test.cpp (Description tests). -->
<robot name="blade_rotor" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="80"/>
      <inertia ixx="8" ixy="0" ixz="0" iyy="10" iyz="0" izz="6"/>
    </inertial>
  </link>
  <link name="upper_link"/>
  <joint name="upper_mount" type="fixed">
    <parent link="base_link"/>
    <child link="upper_link"/>
    <origin xyz="0 0 -0.8" rpy="0 0 0"/>
  </joint>
  <link name="lower_link"/>
  <joint name="lower_mount" type="fixed">
    <parent link="base_link"/>
    <child link="lower_link"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
  </joint>

  <colibri:aircraft frame="FRD" base_link="base_link">
    <colibri:environment>
      <colibri:param name="density" value="1.225" unit="kg/m^3"/>
    </colibri:environment>
  </colibri:aircraft>

  <colibri:rotor name="upper" link="upper_link" sense="ccw" model="blades" flap="hinged"
                 airfoil="generic" tip_loss="factor">
    <colibri:param name="blades" value="3"/>
    <colibri:param name="radius" value="2.0" unit="m"/>
    <colibri:param name="chord" value="20" unit="cm"/>
    <colibri:param name="tip_chord" value="10" unit="cm"/>
    <colibri:param name="thickness" value="0.24"/>
    <colibri:param name="tip_thickness" value="0.12"/>
    <colibri:param name="twist" value="-6" unit="deg"/>
    <colibri:param name="root_cutout" value="0.15"/>
    <colibri:param name="hinge_offset" value="0.05"/>
    <colibri:param name="blade_mass" value="4" unit="kg"/>
    <colibri:param name="flap_moment" value="3.8" unit="kg*m"/>  <!-- the uniform blade's M (1 - e) R / 2 -->
    <colibri:param name="flap_stiffness" value="500"/>
    <colibri:param name="flap_damping" value="20"/>
    <colibri:param name="precone" value="2" unit="deg"/>
    <colibri:param name="tip_loss_factor" value="0.97"/>
    <colibri:param name="induced_power_factor" value="1.15"/>
    <colibri:param name="azimuth0" value="30" unit="deg"/>
    <colibri:param name="rotor_inertia" value="20"/>
    <colibri:param name="theta0" value="10" unit="deg"/>
    <colibri:param name="radial_points" value="10"/>
    <colibri:speed mode="constant">
      <colibri:param name="omega" value="600" unit="rpm"/>
    </colibri:speed>
  </colibri:rotor>

  <colibri:rotor name="lower" link="lower_link" sense="cw" model="blades"
                 airfoil="../../../data/airfoils/generic_symmetric.csv" tip_loss="prandtl">
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="2.0" unit="m"/>
    <colibri:param name="chord" value="0.15" unit="m"/>
    <colibri:param name="drag1" value="0.001"/>
    <colibri:param name="theta0" value="8" unit="deg"/>
    <colibri:speed mode="constant">
      <colibri:param name="omega" value="600" unit="rpm"/>
    </colibri:speed>
  </colibri:rotor>
</robot>
