<?xml version="1.0"?>
<!-- The TRV-80 hover stand of ../trv80_rotor_stand (same rotor, same stand) with
     its motor replaced by the out-of-tree plugin of this folder:
     esc_brushless_motor, a brushless motor (Ke, Rm) behind an ESC whose output
     voltage lags the command with a time constant tau (esc_brushless_motor.cpp).
     The plugin is not installed with colibri: build this folder and put the
     build folder on COLIBRI_PLUGIN_PATH (README.md here). -->
<robot name="stand_with_custom_motor" xmlns:colibri="https://colibri.invalid/urdf/1">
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
    <colibri:speed mode="state" propulsion="motor1">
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

  <!-- No mixer drives motor1.voltage (the ESC command), so it is an input of the
       aircraft and a trim with the target rotor1.rpm = 2500 solves for it.
       Ke = 5.263 V/krpm is a Kv = 190 rpm/V motor (0.0503 V*s/rad); with
       Rm = 0.05 ohm about 14 V holds 2500 rpm, as on the Malpica stand. -->
  <colibri:propulsion name="motor1" rotor="rotor1" model="esc_brushless_motor" input="motor1.voltage">
    <colibri:param name="Ke" value="5.263" unit="V/krpm"/>
    <colibri:param name="Rm" value="50" unit="mohm"/>
    <colibri:param name="tau" value="20" unit="ms"/>
    <colibri:param name="J" value="1e-4" unit="kg*m^2"/>
  </colibri:propulsion>
</robot>
