<?xml version="1.0"?>
<!-- One TRV-80 rotor, described once and placed eight times by ../trv80.urdf:
     the individual-blade model (BladeElementRotor,
     include/colibri/blocks/blade_element_rotor.hpp). Every rotor parameter is
     here; ../README.md gives the reasoning. The same rotor in the disk model,
     for comparison, is trv80_rotor_disk.xml (used by ../trv80_disk.urdf).

     From ../../../shared/data/trv80.md (public parameter file of a UMD inflow
     model): 2 blades, R = 0.33782 m, constant chord c = 0.055474 m
     (solidity 0.1045), linear twist -12.35 deg root to tip
     (theta = theta0 + theta_tw r/R), lift slope 5.73 /rad, and the file's
     profile-drag polar delta = 0.01 + 350 C_T^2, mapped onto the section polar
     c_d = d0 + d2 alpha^2 through the hover relation C_T = sigma a alpha / 6:
     d2 = 350 (sigma a / 6)^2 = 3.49. Airfoil: this linear model (attached
     flow), not the generic table, because it is the file's own airfoil.
     Tip loss: none, as the disk model and the file's inflow model.

     Chosen (README.md): root cutout 0.15 R; collective 16.65 deg at the axis
     (7.39 deg at 0.75 R), so that the mean of the aircraft's eight hover
     speeds (Pitt-Peters inflow, coaxial interference) is the file's nominal
     418 rad/s (../choose_design.py recomputes it). A hingeless carbon blade as an equivalent offset hinge
     with a root spring: hinge offset e = 0.10 R, a uniform blade of 40 g
     outboard of it (I_beta = M ((1-e)R)^2 / 3 = 0.0012325 kg m^2,
     S_beta = M (1-e) R / 2 = 0.0060808 kg m), Lock number
     gamma = rho a c R^4 / I_beta = 4.11, and K_beta = 59 N m/rad:
     nu_beta^2 = 1 + 3e/(2(1-e)) + K_beta/(I_beta Omega^2), nu_beta = 1.200 /rev
     at 418 rad/s. Initial azimuth 0 for every rotor (README.md: the blades of
     each coaxial pair then cross over the body's x and y axes).

     Ownership: this rotor block owns the blades' mass and inertia (their
     weight and inertial loads, blade by blade); they are NOT in the URDF
     rotor links (../trv80.urdf), which would count them twice.
     rotor_inertia is the polar inertia of everything that spins with the
     rotor except the motor's bell (the propulsion model's J): two blades
     2 (M (eR)^2 + 2 eR S_beta + I_beta) = 0.003378 and the hub 0.00026:
     0.00364 kg m^2.

     Inflow: not set here, so uniform momentum inflow by default. The
     aircraft (../trv80.urdf) sets inflow="pitt_peters" on each of its eight
     rotor instances and pairs them with <colibri:coaxial>; the rotor stand
     (../../trv80_rotor_stand/), which shares this file, keeps the uniform
     inflow of a single isolated rotor. -->
<colibri:rotor xmlns:colibri="https://colibri.invalid/urdf/1" model="blades" flap="hinged"
               airfoil="linear" tip_loss="none">
  <colibri:param name="blades" value="2"/>
  <colibri:param name="radius" value="0.33782" unit="m"/>
  <colibri:param name="chord" value="0.055474" unit="m"/>
  <colibri:param name="twist" value="-12.35" unit="deg"/>
  <colibri:param name="root_cutout" value="0.15"/>
  <colibri:param name="theta0" value="16.65" unit="deg"/>
  <colibri:param name="lift_slope" value="5.73"/>
  <colibri:param name="drag0" value="0.01"/>
  <colibri:param name="drag2" value="3.49"/>
  <colibri:param name="hinge_offset" value="0.10"/>
  <colibri:param name="blade_mass" value="0.040" unit="kg"/>
  <colibri:param name="flap_stiffness" value="59" unit="N*m/rad"/>
  <colibri:param name="rotor_inertia" value="0.00364" unit="kg*m^2"/>
  <colibri:param name="azimuth0" value="0" unit="deg"/>
</colibri:rotor>
