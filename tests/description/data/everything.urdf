<?xml version="1.0"?>
<!-- Every element, attribute and parameter of the colibri extension at least
     once, except <colibri:test_stand/> (a clamped body has no accelerations for
     a hinged rotor to read; the tests use the stand elsewhere).
     tests/description/parse_aircraft_test.cpp checks each value, and that
     docs/aircraft-format.md documents nothing its good files leave out.
     A helicopter-like article: a hinged main rotor with mixed collective and
     cyclic pitch, and a tail rotor whose squared speed is mixed. -->
<robot name="everything" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="1.0" ixy="0" ixz="-0.1" iyy="3.0" iyz="0" izz="2.5"/>
    </inertial>
  </link>
  <link name="main_link"/>
  <joint name="main_mount" type="fixed">
    <parent link="base_link"/>
    <child link="main_link"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
  </joint>
  <link name="tail_link"/>
  <joint name="tail_mount" type="fixed">
    <parent link="base_link"/>
    <child link="tail_link"/>
    <origin xyz="-1.2 0 -0.3" rpy="1.5707963267948966 0 0"/>
  </joint>

  <colibri:aircraft frame="FRD" base_link="base_link">
    <colibri:environment>
      <colibri:param name="gravity" value="32.174" unit="ft/s^2"/>
      <colibri:param name="altitude" value="1000" unit="ft"/>
      <colibri:param name="delta_isa" value="10" unit="degC"/>
      <colibri:param name="density" value="0.0023769" unit="slug/ft^3"/>
      <colibri:param name="wind_north" value="10" unit="kt"/>
      <colibri:param name="wind_east" value="36" unit="km/h"/>
      <colibri:param name="wind_down" value="1" unit="ft/s"/>
    </colibri:environment>
    <colibri:fuselage>
      <colibri:param name="drag_area_x" value="1" unit="ft^2"/>
      <colibri:param name="drag_area_y" value="100" unit="in^2"/>
      <colibri:param name="drag_area_z" value="2000" unit="cm^2"/>
    </colibri:fuselage>
    <colibri:flight_condition>
      <colibri:param name="airspeed" value="20" unit="kt"/>
      <colibri:param name="climb_rate" value="5" unit="ft/s"/>
      <colibri:param name="sideslip" value="2" unit="deg"/>
      <colibri:param name="turn_rate" value="3" unit="deg/s"/>
      <colibri:param name="heading" value="90" unit="deg"/>
      <colibri:param name="altitude" value="150" unit="m"/>
    </colibri:flight_condition>
  </colibri:aircraft>

  <colibri:rotor name="main" link="main_link" sense="ccw" model="disk" flap="hinged" small_angle="true">
    <colibri:param name="blades" value="3"/>
    <colibri:param name="radius" value="1.2" unit="m"/>
    <colibri:param name="chord" value="8" unit="cm"/>
    <colibri:param name="twist" value="-8" unit="deg"/>
    <colibri:param name="root_cutout" value="0.2"/>
    <colibri:param name="lift_slope" value="6.0"/>
    <colibri:param name="drag0" value="0.011"/>
    <colibri:param name="drag2" value="0.4"/>
    <colibri:param name="rotor_inertia" value="0.4" unit="kg*m^2"/>
    <colibri:param name="flap_inertia" value="5e5" unit="g*cm^2"/>
    <colibri:param name="flap_stiffness" value="200" unit="N*m/rad"/>
    <colibri:param name="precone" value="2" unit="deg"/>
    <colibri:param name="omega_min" value="1" unit="Hz"/>
    <colibri:param name="radial_points" value="10"/>
    <colibri:param name="azimuth_points" value="36"/>
    <colibri:speed mode="constant">
      <colibri:param name="omega" value="400" unit="rpm"/>
    </colibri:speed>
    <colibri:controls theta0="main.theta0" theta1c="main.theta1c" theta1s="main.theta1s"/>
  </colibri:rotor>

  <!-- The sense (cw) and most parameters come from the component file; the
       instance overrides the collective pitch. -->
  <colibri:rotor name="tail" link="tail_link" file="components/tail_rotor.xml">
    <colibri:param name="theta0" value="0.15" unit="rad"/>
    <colibri:speed mode="control" effector="tail.w2" squared="true">
      <colibri:param name="omega" value="2000" unit="rpm"/>
      <colibri:param name="time_constant" value="35" unit="ms"/>
    </colibri:speed>
  </colibri:rotor>

  <colibri:mixer name="mix" inputs="lat lon col ped">
    <colibri:effector name="main.theta0" unit="deg" bias="8" min="0" max="16" gains="0 0 4 0"/>
    <colibri:effector name="main.theta1c" unit="deg" bias="0" min="-8" max="8" gains="5 0 0 0"/>
    <colibri:effector name="main.theta1s" unit="deg" bias="0" min="-8" max="8" gains="0 -5 0 0"/>
    <colibri:effector name="tail.w2" unit="rad^2/s^2" bias="40000" min="10000" max="90000" gains="0 0 0 20000"/>
  </colibri:mixer>

  <colibri:sas name="aug" feedback="body.p body.q body.r" engaged="false">
    <colibri:gains input="lat" values="0.1 0 0"/>
    <colibri:gains input="lon" values="0 0.1 0"/>
    <colibri:gains input="ped" values="0 0 0.2"/>
  </colibri:sas>
</robot>
