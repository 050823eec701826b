<?xml version="1.0"?>
<!-- Two TRV-80 rotors (the rotor of ../trv80_rotor_stand) on one clamped stand,
     each driven by an esc_dc_motor, both fed by one battery pack: the plugin of
     this folder (libcolibri_battery.so, README.md here) provides both the
     <colibri:battery> element and the esc_dc_motor model. Build the plugin and
     put its folder on COLIBRI_PLUGIN_PATH (or copy the library and its manifest
     next to this file). A trim with the targets rotor1.rpm = 2500 and
     rotor2.rpm = 2200 and the derivative of pack.soc left free (README.md here
     has the command) solves the two throttles, the motor currents, the bus
     voltage and the rate at which the pack discharges. -->
<robot name="two_rotor_stand" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="stand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="8.0"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.2"/>
    </inertial>
  </link>
  <link name="rotor1_link"/>
  <link name="rotor2_link"/>
  <joint name="rotor1_mount" type="fixed">
    <parent link="stand"/>
    <child link="rotor1_link"/>
    <origin xyz="0.5 0 -0.5" rpy="0 0 0"/>
  </joint>
  <joint name="rotor2_mount" type="fixed">
    <parent link="stand"/>
    <child link="rotor2_link"/>
    <origin xyz="-0.5 0 -0.5" rpy="0 0 0"/>
  </joint>

  <colibri:aircraft frame="FRD" base_link="stand">
    <colibri:environment>
      <colibri:param name="density" value="1.225" unit="kg/m^3"/>
    </colibri:environment>
    <colibri:test_stand/>
  </colibri:aircraft>

  <colibri:rotor name="rotor1" link="rotor1_link" sense="ccw" model="disk">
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
  <colibri:rotor name="rotor2" link="rotor2_link" sense="cw" model="disk">
    <colibri:speed mode="state" propulsion="motor2">
      <colibri:param name="omega" value="2200" unit="rpm"/>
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

  <!-- Kv = 190 rpm/V motors (Ke = 5.263 V/krpm), 50 mohm windings. No mixer
       drives motor1.throttle and motor2.throttle: they are inputs of the
       aircraft (dimensionless, in [0, 1]) that a trim solves for. Each reads
       its supply, motorN.supply_voltage, from the pack that lists it. -->
  <colibri:propulsion name="motor1" rotor="rotor1" model="esc_dc_motor">
    <colibri:param name="Ke" value="5.263" unit="V/krpm"/>
    <colibri:param name="Rm" value="50" unit="mohm"/>
    <colibri:param name="J" value="1e-4" unit="kg*m^2"/>
  </colibri:propulsion>
  <colibri:propulsion name="motor2" rotor="rotor2" model="esc_dc_motor">
    <colibri:param name="Ke" value="5.263" unit="V/krpm"/>
    <colibri:param name="Rm" value="50" unit="mohm"/>
    <colibri:param name="J" value="1e-4" unit="kg*m^2"/>
  </colibri:propulsion>

  <!-- A 4S lithium-polymer pack: 4.2 V per cell full, 3.3 V empty (linear in
       between: the plugin's open-circuit law), 5 A h, 20 mohm. -->
  <colibri:battery name="pack" loads="motor1 motor2">
    <colibri:param name="capacity" value="5" unit="A*h"/>
    <colibri:param name="voltage_full" value="16.8" unit="V"/>
    <colibri:param name="voltage_empty" value="13.2" unit="V"/>
    <colibri:param name="internal_resistance" value="20" unit="mohm"/>
    <colibri:param name="state_of_charge" value="0.9"/>
  </colibri:battery>
</robot>
