<?xml version="1.0"?>
<!-- The rotor of trv80_rotor_stand.urdf with its speed prescribed: speed mode
     "constant" at 2500 RPM and no motor. Everything else (geometry, collective,
     stand) is identical, so that a trim of this file and a trim of the motor
     file trimmed to the target rotor1.rpm = 2500 must give the same rotor loads: the
     report's own check of its Figure 8 (see README.md). Rotor parameters from
     ../../shared/data/trv80.md; rotor_inertia is kept (unused at constant speed). -->
<robot name="trv80_rotor_stand_prescribed" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="stand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <link name="rotor_link"/>
  <joint name="rotor_mount" type="fixed">
    <parent link="stand"/>
    <child link="rotor_link"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
  </joint>

  <colibri:aircraft frame="FRD" base_link="stand">
    <colibri:environment>
      <colibri:param name="density" value="1.225" unit="kg/m^3"/>
    </colibri:environment>
    <colibri:test_stand/>
  </colibri:aircraft>

  <colibri:rotor name="rotor1" link="rotor_link" sense="ccw" model="disk">
    <colibri:speed mode="constant">
      <colibri:param name="omega" value="2500" unit="rpm"/>
    </colibri:speed>
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.33782" unit="m"/>
    <colibri:param name="chord" value="0.055474" unit="m"/>
    <colibri:param name="twist" value="-12.35" unit="deg"/>
    <colibri:param name="root_cutout" value="0.15"/>
    <colibri:param name="theta0" value="18" unit="deg"/>
    <colibri:param name="lift_slope" value="5.73"/>
    <colibri:param name="drag0" value="0.01"/>
    <colibri:param name="rotor_inertia" value="0.0038" unit="kg*m^2"/>
  </colibri:rotor>
</robot>
