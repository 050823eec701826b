<?xml version="1.0"?>
<!-- One TRV-80 rotor in the disk model (DiskRotor), placed eight times by
     ../trv80_disk.urdf: the comparison version of trv80_rotor.xml (the
     individual-blade model, used by ../trv80.urdf). Same geometry, airfoil,
     collective, Lock number, hover flap frequency and rotor inertia; the disk
     model's blade is centrally hinged, so its spring carries the whole
     stiffness of the blade model's hinge offset and spring.

     From ../../../shared/data/trv80.md (public parameter file of a UMD inflow
     model): 2 blades, R = 0.33782 m, constant chord c = 0.055474 m
     (solidity 0.1045), linear twist -12.35 deg root to tip
     (theta = theta0 + theta_tw r/R), lift slope 5.73 /rad, and the file's
     profile-drag polar delta = 0.01 + 350 C_T^2, mapped onto the section polar
     c_d = d0 + d2 sin^2(alpha) through the hover relation
     C_T = sigma a alpha_mean / 6: d2 = 350 (sigma a / 6)^2 = 3.49.

     Chosen (README.md): root cutout 0.15 R (as the rotor-stand example);
     collective 16.65 deg at the axis (7.39 deg at 0.75 R), the blade rotor's
     (chosen there for a mean hover speed of 418 rad/s); the blades hinged at the
     centre with a root spring (a hingeless rotor as a stiff spring):
     I_beta = 0.0012325 kg m^2 per blade (the blade model's, about its hinge),
     Lock number gamma = rho a c R^4 / I_beta = 4.11 at sea level, and
     K_beta = 95 N m/rad, which gives nu_beta^2 = 1 + K_beta/(I_beta Omega^2),
     nu_beta = 1.200 /rev at 418 rad/s, the blade model's value there. Polar
     inertia of what spins with the rotor: 0.00364 kg m^2, as trv80_rotor.xml
     (blades 0.003378, hub 0.00026); the motor's bell is the propulsion
     model's J. -->
<colibri:rotor xmlns:colibri="https://colibri.invalid/urdf/1" model="disk" flap="hinged">
  <colibri:param name="blades" value="2"/>
  <colibri:param name="radius" value="0.33782" unit="m"/>
  <colibri:param name="chord" value="0.055474" unit="m"/>
  <colibri:param name="twist" value="-12.35" unit="deg"/>
  <colibri:param name="root_cutout" value="0.15"/>
  <colibri:param name="theta0" value="16.65" unit="deg"/>
  <colibri:param name="lift_slope" value="5.73"/>
  <colibri:param name="drag0" value="0.01"/>
  <colibri:param name="drag2" value="3.49"/>
  <colibri:param name="rotor_inertia" value="0.00364" unit="kg*m^2"/>
  <colibri:param name="flap_inertia" value="0.0012325" unit="kg*m^2"/>
  <colibri:param name="flap_stiffness" value="95" unit="N*m/rad"/>
</colibri:rotor>
