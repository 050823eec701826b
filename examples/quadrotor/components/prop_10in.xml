<?xml version="1.0"?>
<!-- A generic 10-inch two-bladed fixed-pitch propeller with its motor's rotor
     (the one of examples/host_app/quadrotor.hpp), described once and placed
     four times by quadrotor.urdf. An instance may override any parameter. -->
<colibri:rotor xmlns:colibri="https://colibri.invalid/urdf/1" model="disk" flap="rigid">
  <colibri:param name="blades" value="2"/>
  <colibri:param name="radius" value="0.127" unit="m"/>
  <colibri:param name="chord" value="0.02" unit="m"/>
  <colibri:param name="twist" value="-0.20" unit="rad"/>
  <colibri:param name="root_cutout" value="0.15"/>
  <colibri:param name="theta0" value="0.35" unit="rad"/>
  <colibri:param name="lift_slope" value="5.73"/>
  <colibri:param name="drag0" value="0.012"/>
  <colibri:param name="drag2" value="0.6"/>
  <colibri:param name="rotor_inertia" value="2.5e-5" unit="kg*m^2"/>
</colibri:rotor>
