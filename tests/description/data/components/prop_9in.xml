<?xml version="1.0"?>
<!-- A generic 9-inch two-bladed fixed-pitch propeller (radius 4.5 in), placed
     four times by tilted_quad_frd.urdf and tilted_quad_flu.urdf. -->
<colibri:rotor xmlns:colibri="https://colibri.invalid/urdf/1" model="disk" flap="rigid">
  <colibri:param name="blades" value="2"/>
  <colibri:param name="radius" value="4.5" unit="in"/>
  <colibri:param name="chord" value="0.02" unit="m"/>
  <colibri:param name="twist" value="-0.22" unit="rad"/>
  <colibri:param name="root_cutout" value="0.15"/>
  <colibri:param name="theta0" value="0.36" unit="rad"/>
  <colibri:param name="drag0" value="0.012"/>
  <colibri:param name="drag2" value="0.6"/>
  <colibri:param name="rotor_inertia" value="2e-5" unit="kg*m^2"/>
</colibri:rotor>
