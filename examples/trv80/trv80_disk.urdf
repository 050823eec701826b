<?xml version="1.0"?>
<!-- trv80_disk.urdf: trv80.urdf with the disk rotor model
     (components/trv80_rotor_disk.xml) instead of the individual-blade one,
     for comparison (README.md); nothing else differs. The comments below are
     trv80.urdf's.

     The Malloy TRV-80: eight rotors in four coaxial counter-rotating pairs, an
     RPM-controlled heavy-lift multirotor (27.99 kg). Parameters from
     ../../shared/data/trv80.md (the public parameter file of a University of
     Maryland multirotor inflow model); everything that file does not give is
     chosen and justified in README.md (in this folder).

     Axes: the file's hub coordinates are "body axes, with respect to CG"; they
     are read as FRD (x forward, y right, z down), so rotors 1, 3, 5, 7
     (z = +0.026822 m) are the LOWER rotors of their pairs and 2, 4, 6, 8
     (z = -0.026822 m) the upper ones. The file's sense pattern
     [+1 -1 +1 -1 +1 -1 +1 -1] is read as +1 = ccw seen from above:

       pair  position      lower (ccw)  upper (cw)
       A     front-right   rotor1       rotor2
       B     front-left    rotor3       rotor4
       C     rear-right    rotor5       rotor6
       D     rear-left     rotor7       rotor8

     Every rotor is the component components/trv80_rotor_disk.xml, driven by the
     Malpica DC motor plugin (speed mode 'state': the rotor speed is the
     motor's state motorN.omega, the armature voltage motorN.voltage its input,
     set by the mixer). Pilot inputs: lat (+ rolls right), lon (+ pitches nose
     up), col (+ climbs), ped (+ yaws nose right), as in examples/quadrotor.

     Mass breakdown (README.md derives the inertia from it): a fuselage box
     (battery, avionics, payload, structure) at the CG, four carbon arms from
     the CG to the pair axes, and eight motor stations (motor, rotor, hub, ESC)
     in the rotor links. URDF <inertia> values are tensor elements, SI.

     Inflow: Pitt-Peters on every rotor, and the four pairs coupled by
     <colibri:coaxial> (the coaxial interference; README.md).

     Rotors: the disk model (components/trv80_rotor_disk.xml); trv80.urdf is
     this file with the individual-blade model (components/trv80_rotor.xml). -->
<robot name="trv80_disk" xmlns:colibri="https://colibri.invalid/urdf/1">
  <!-- Fuselage: 19.99 kg box, 0.60 m long, 0.40 m wide, 0.30 m high, centred
       on the CG: I = m/12 (b^2 + c^2) about each axis. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="19.99"/>
      <inertia ixx="0.41646" ixy="0" ixz="0" iyy="0.74963" iyz="0" izz="0.86623"/>
    </inertial>
  </link>

  <!-- Arms: 0.5 kg carbon tubes (radius 20 mm) from the CG to each pair axis,
       L = 0.7645 m at 31.59 deg from the x axis; link x along the tube, centred at
       mid-length: ixx = m r^2, iyy = izz = m L^2 / 12. -->
  <link name="arm_front_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.50"/>
      <inertia ixx="0.000200" ixy="0" ixz="0" iyy="0.024355" iyz="0" izz="0.024355"/>
    </inertial>
  </link>
  <joint name="arm_front_right_mount" type="fixed">
    <parent link="base_link"/>
    <child link="arm_front_right"/>
    <origin xyz="0.32562 0.20026 0" rpy="0 0 0.551384"/>
  </joint>
  <link name="arm_front_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.50"/>
      <inertia ixx="0.000200" ixy="0" ixz="0" iyy="0.024355" iyz="0" izz="0.024355"/>
    </inertial>
  </link>
  <joint name="arm_front_left_mount" type="fixed">
    <parent link="base_link"/>
    <child link="arm_front_left"/>
    <origin xyz="0.32562 -0.20026 0" rpy="0 0 -0.551384"/>
  </joint>
  <link name="arm_rear_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.50"/>
      <inertia ixx="0.000200" ixy="0" ixz="0" iyy="0.024355" iyz="0" izz="0.024355"/>
    </inertial>
  </link>
  <joint name="arm_rear_right_mount" type="fixed">
    <parent link="base_link"/>
    <child link="arm_rear_right"/>
    <origin xyz="-0.32562 0.20026 0" rpy="0 0 2.590208"/>
  </joint>
  <link name="arm_rear_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.50"/>
      <inertia ixx="0.000200" ixy="0" ixz="0" iyy="0.024355" iyz="0" izz="0.024355"/>
    </inertial>
  </link>
  <joint name="arm_rear_left_mount" type="fixed">
    <parent link="base_link"/>
    <child link="arm_rear_left"/>
    <origin xyz="-0.32562 -0.20026 0" rpy="0 0 -2.590208"/>
  </joint>

  <!-- Motor stations: 0.75 kg each at the hub: the motor 0.60 kg (a cylinder
       of radius 50 mm and height 50 mm: ixx = m (3 r^2 + h^2) / 12 = 0.0005,
       izz = m r^2 / 2 = 0.00075), the two 40 g blades of
       components/trv80_rotor.xml (their whole mass is here, the rotor block
       adds only the loads of their flapping; the disk model's rotor likewise), hub, blade grips and ESC
       0.07 kg (polar inertia 0.00026). The blades as the time-mean of a
       two-bladed rotor: izz = 2 I_z, ixx = iyy = I_z with the polar inertia of
       one blade I_z = M (eR)^2 + 2 eR S_beta + I_beta = 0.001689 kg m^2; the
       hub as a flat ring (ixx = iyy = izz / 2). The rotor's rotor_inertia
       (0.00364) is the blades' and the hub's polar part of izz. Sums:
       ixx = iyy = 0.0005 + 0.001689 + 0.00013 = 0.002319,
       izz = 0.00075 + 0.003378 + 0.00026 = 0.004388.
       rpy 0: the shaft -z_L points up. -->
  <link name="rotor1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.002319" ixy="0" ixz="0" iyy="0.002319" iyz="0" izz="0.004388"/>
    </inertial>
  </link>
  <joint name="rotor1_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor1_link"/>
    <origin xyz="0.65124 0.40052 0.026822" rpy="0 0 0"/>
  </joint>
  <link name="rotor2_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.002319" ixy="0" ixz="0" iyy="0.002319" iyz="0" izz="0.004388"/>
    </inertial>
  </link>
  <joint name="rotor2_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor2_link"/>
    <origin xyz="0.65124 0.40052 -0.026822" rpy="0 0 0"/>
  </joint>
  <link name="rotor3_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.002319" ixy="0" ixz="0" iyy="0.002319" iyz="0" izz="0.004388"/>
    </inertial>
  </link>
  <joint name="rotor3_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor3_link"/>
    <origin xyz="0.65124 -0.40052 0.026822" rpy="0 0 0"/>
  </joint>
  <link name="rotor4_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.002319" ixy="0" ixz="0" iyy="0.002319" iyz="0" izz="0.004388"/>
    </inertial>
  </link>
  <joint name="rotor4_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor4_link"/>
    <origin xyz="0.65124 -0.40052 -0.026822" rpy="0 0 0"/>
  </joint>
  <link name="rotor5_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.002319" ixy="0" ixz="0" iyy="0.002319" iyz="0" izz="0.004388"/>
    </inertial>
  </link>
  <joint name="rotor5_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor5_link"/>
    <origin xyz="-0.65124 0.40052 0.026822" rpy="0 0 0"/>
  </joint>
  <link name="rotor6_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.002319" ixy="0" ixz="0" iyy="0.002319" iyz="0" izz="0.004388"/>
    </inertial>
  </link>
  <joint name="rotor6_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor6_link"/>
    <origin xyz="-0.65124 0.40052 -0.026822" rpy="0 0 0"/>
  </joint>
  <link name="rotor7_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.002319" ixy="0" ixz="0" iyy="0.002319" iyz="0" izz="0.004388"/>
    </inertial>
  </link>
  <joint name="rotor7_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor7_link"/>
    <origin xyz="-0.65124 -0.40052 0.026822" rpy="0 0 0"/>
  </joint>
  <link name="rotor8_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.002319" ixy="0" ixz="0" iyy="0.002319" iyz="0" izz="0.004388"/>
    </inertial>
  </link>
  <joint name="rotor8_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor8_link"/>
    <origin xyz="-0.65124 -0.40052 -0.026822" rpy="0 0 0"/>
  </joint>

  <colibri:aircraft frame="FRD" base_link="base_link">
    <colibri:environment>
      <colibri:param name="density" value="1.225" unit="kg/m^3"/>
    </colibri:environment>
    <colibri:fuselage>
      <colibri:param name="drag_area_x" value="0.06" unit="m^2"/>
      <colibri:param name="drag_area_y" value="0.06" unit="m^2"/>
      <colibri:param name="drag_area_z" value="0.25" unit="m^2"/>
    </colibri:fuselage>
  </colibri:aircraft>

  <!-- Eight instances of one rotor (components/trv80_rotor_disk.xml holds every
       rotor parameter), each with
       Pitt-Peters dynamic inflow (three states v0, v1c, v1s; apparent mass
       diag(8/(3 pi), 16/(45 pi), 16/(45 pi)), the values trv80.md quotes). The nominal speed 418 rad/s is
       the source file's; it sets the model's scales only, the trim finds the
       speed. -->
  <colibri:rotor name="rotor1" link="rotor1_link" sense="ccw" file="components/trv80_rotor_disk.xml" inflow="pitt_peters">
    <!-- front-right lower -->
    <colibri:speed mode="state" propulsion="motor1">
      <colibri:param name="omega" value="418" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor2" link="rotor2_link" sense="cw" file="components/trv80_rotor_disk.xml" inflow="pitt_peters">
    <!-- front-right upper -->
    <colibri:speed mode="state" propulsion="motor2">
      <colibri:param name="omega" value="418" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor3" link="rotor3_link" sense="ccw" file="components/trv80_rotor_disk.xml" inflow="pitt_peters">
    <!-- front-left lower -->
    <colibri:speed mode="state" propulsion="motor3">
      <colibri:param name="omega" value="418" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor4" link="rotor4_link" sense="cw" file="components/trv80_rotor_disk.xml" inflow="pitt_peters">
    <!-- front-left upper -->
    <colibri:speed mode="state" propulsion="motor4">
      <colibri:param name="omega" value="418" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor5" link="rotor5_link" sense="ccw" file="components/trv80_rotor_disk.xml" inflow="pitt_peters">
    <!-- rear-right lower -->
    <colibri:speed mode="state" propulsion="motor5">
      <colibri:param name="omega" value="418" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor6" link="rotor6_link" sense="cw" file="components/trv80_rotor_disk.xml" inflow="pitt_peters">
    <!-- rear-right upper -->
    <colibri:speed mode="state" propulsion="motor6">
      <colibri:param name="omega" value="418" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor7" link="rotor7_link" sense="ccw" file="components/trv80_rotor_disk.xml" inflow="pitt_peters">
    <!-- rear-left lower -->
    <colibri:speed mode="state" propulsion="motor7">
      <colibri:param name="omega" value="418" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="rotor8" link="rotor8_link" sense="cw" file="components/trv80_rotor_disk.xml" inflow="pitt_peters">
    <!-- rear-left upper -->
    <colibri:speed mode="state" propulsion="motor8">
      <colibri:param name="omega" value="418" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>

  <!-- Coaxial interference (SPEC 5.5, include/colibri/blocks/inflow.hpp): the
       lower rotor of each pair (1, 3, 5, 7) works in the upper one's wake,
       and the upper rotor (2, 4, 6, 8) in the lower one's upstream induced
       flow. The spacing is taken from the links: 2 x 0.026822 m = 0.159 R.
       The coefficients are the model's defaults at that spacing: 1 on the
       lower rotor (all of the upper wake's flux passes the lower disk) and
       delta_ul(0.159) = 0.704 on the upper one (README.md). -->
  <colibri:coaxial upper="rotor2" lower="rotor1"/>
  <colibri:coaxial upper="rotor4" lower="rotor3"/>
  <colibri:coaxial upper="rotor6" lower="rotor5"/>
  <colibri:coaxial upper="rotor8" lower="rotor7"/>

  <!-- Notional direct-drive motors for a 12S (44.4 V nominal, 50.4 V full)
       pack: K_e = 0.075 V s/rad (about 127 rpm/V), R_a = 0.105 ohm, B = 5e-5
       N m s/rad, J = 6e-4 kg m^2 (the outrunner bell). K_e chosen for a mean
       hover voltage of 75 % of the pack's nominal 44.4 V at the hover speeds
       (430 and 406 rad/s), R_a for the motor size K_e^2/R_a of the earlier
       0.08 V s/rad, 0.12 ohm motor (a rewind of it); README.md,
       choose_design.py.
       -->
  <colibri:propulsion name="motor1" rotor="rotor1" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.075" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.105" unit="ohm"/>
    <colibri:param name="B" value="5e-5" unit="N*m*s/rad"/>
    <colibri:param name="J" value="6e-4" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value="1"/>
  </colibri:propulsion>
  <colibri:propulsion name="motor2" rotor="rotor2" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.075" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.105" unit="ohm"/>
    <colibri:param name="B" value="5e-5" unit="N*m*s/rad"/>
    <colibri:param name="J" value="6e-4" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value="1"/>
  </colibri:propulsion>
  <colibri:propulsion name="motor3" rotor="rotor3" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.075" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.105" unit="ohm"/>
    <colibri:param name="B" value="5e-5" unit="N*m*s/rad"/>
    <colibri:param name="J" value="6e-4" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value="1"/>
  </colibri:propulsion>
  <colibri:propulsion name="motor4" rotor="rotor4" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.075" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.105" unit="ohm"/>
    <colibri:param name="B" value="5e-5" unit="N*m*s/rad"/>
    <colibri:param name="J" value="6e-4" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value="1"/>
  </colibri:propulsion>
  <colibri:propulsion name="motor5" rotor="rotor5" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.075" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.105" unit="ohm"/>
    <colibri:param name="B" value="5e-5" unit="N*m*s/rad"/>
    <colibri:param name="J" value="6e-4" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value="1"/>
  </colibri:propulsion>
  <colibri:propulsion name="motor6" rotor="rotor6" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.075" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.105" unit="ohm"/>
    <colibri:param name="B" value="5e-5" unit="N*m*s/rad"/>
    <colibri:param name="J" value="6e-4" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value="1"/>
  </colibri:propulsion>
  <colibri:propulsion name="motor7" rotor="rotor7" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.075" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.105" unit="ohm"/>
    <colibri:param name="B" value="5e-5" unit="N*m*s/rad"/>
    <colibri:param name="J" value="6e-4" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value="1"/>
  </colibri:propulsion>
  <colibri:propulsion name="motor8" rotor="rotor8" model="malpica_dc_motor">
    <colibri:param name="Ke" value="0.075" unit="V*s/rad"/>
    <colibri:param name="Ra" value="0.105" unit="ohm"/>
    <colibri:param name="B" value="5e-5" unit="N*m*s/rad"/>
    <colibri:param name="J" value="6e-4" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value="1"/>
  </colibri:propulsion>

  <!-- e = K delta + b: one row per motor voltage [V], columns lat lon col ped,
       in volts per unit input. RPM control: roll right speeds up the left
       pairs (B, D: rotors 3, 4, 7, 8); pitch up the front pairs (A, B: 1-4);
       yaw right speeds up the lower, ccw rotors (odd) and slows the upper, cw
       ones (even), whose drive torques then no longer cancel; col all eight.
       Bias: the mean hover voltage, 33.2 V (34.1 V lower, 32.4 V upper;
       choose_design.py). Limits: 0 V and a full 12S pack. -->
  <colibri:mixer name="mixer" inputs="lat lon col ped">
    <colibri:effector name="motor1.voltage" unit="V" bias="33.2" min="0" max="50.4" gains="-3 3 5 5"/>
    <colibri:effector name="motor2.voltage" unit="V" bias="33.2" min="0" max="50.4" gains="-3 3 5 -5"/>
    <colibri:effector name="motor3.voltage" unit="V" bias="33.2" min="0" max="50.4" gains="3 3 5 5"/>
    <colibri:effector name="motor4.voltage" unit="V" bias="33.2" min="0" max="50.4" gains="3 3 5 -5"/>
    <colibri:effector name="motor5.voltage" unit="V" bias="33.2" min="0" max="50.4" gains="-3 -3 5 5"/>
    <colibri:effector name="motor6.voltage" unit="V" bias="33.2" min="0" max="50.4" gains="-3 -3 5 -5"/>
    <colibri:effector name="motor7.voltage" unit="V" bias="33.2" min="0" max="50.4" gains="3 -3 5 5"/>
    <colibri:effector name="motor8.voltage" unit="V" bias="33.2" min="0" max="50.4" gains="3 -3 5 -5"/>
  </colibri:mixer>

  <!-- delta = delta_pilot - K_sas (y - y_trim): rate and attitude feedback on
       lat and lon, yaw-rate feedback on ped, none on col (README.md explains
       the gains). Per rad/s and per rad. -->
  <colibri:sas name="sas" feedback="body.p body.q body.r body.phi body.theta">
    <colibri:gains input="lat" values="0.6 0 0 2 0"/>
    <colibri:gains input="lon" values="0 0.9 0 0 3"/>
    <colibri:gains input="ped" values="0 0 4 0 0"/>
  </colibri:sas>
</robot>
