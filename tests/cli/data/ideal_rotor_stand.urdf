<?xml version="1.0"?>
<!-- A rotor for closed-form checks of the command line's environment settings:
     a constant-speed disk rotor with uniform inflow and no profile drag
     (drag0 = drag2 = 0) on a test stand, in the ISA (no <colibri:environment>:
     sea level, standard day). In hover every blade element's force is normal
     to its resultant velocity, so dQ/dT = v_i/Omega element by element and the
     shaft power is P = T v_i, with v_i = sqrt(T/(2 rho A)) from the momentum
     row: P = T^1.5/sqrt(2 rho A), A = pi R^2 (momentum theory; Johnson,
     Helicopter Theory, §2.3). Geometry is that of the TRV-80 stand. -->
<robot name="ideal_rotor_stand" xmlns:colibri="https://colibri.invalid/urdf/1">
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
    <colibri:param name="drag0" value="0"/>
    <colibri:param name="drag2" value="0"/>
  </colibri:rotor>
</robot>
