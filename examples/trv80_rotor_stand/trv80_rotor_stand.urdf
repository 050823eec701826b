<?xml version="1.0"?>
<!-- One TRV-80 rotor with a DC motor on a clamped hover test stand (the
     setting of the HeliUM report's Figures 8 and 9). Rotor geometry from
     ../../shared/data/trv80.md (public parameter file of a UMD inflow model):
     R = 0.33782 m, c = 0.055474 m, 2 blades, linear twist -12.35 deg root to
     tip, lift slope 5.73 /rad, profile drag 0.01. The report's motor parameters
     were notional and unpublished; these are notional too (a direct-drive
     motor on a 4S battery), chosen so that about 14 V holds 2500 RPM.
     The disk rotor model serves here (individual blades: a later issue). -->
<robot name="trv80_rotor_stand" xmlns:colibri="https://colibri.invalid/urdf/1">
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

  <!-- No mixer drives motor1.voltage, so it is an input of the aircraft: a trim
       with the target rotor1.rpm = 2500 solves for it, as the report did. -->
  <colibri:propulsion name="motor1" rotor="rotor1" model="malpica_dc_motor" input="motor1.voltage">
    <colibri:param name="Ke" value="0.05" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.05" unit="ohm"/>
    <colibri:param name="B" value="1e-5" unit="N*m*s/rad"/>
    <colibri:param name="J" value="1e-4" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value="1"/>
  </colibri:propulsion>
</robot>
