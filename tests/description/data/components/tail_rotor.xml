<?xml version="1.0"?>
<!-- A four-bladed tail rotor, placed by everything.urdf. It sets the sense, so
     the instance may leave it out; every length and angle is in a non-SI unit
     to exercise the conversion. -->
<colibri:rotor xmlns:colibri="https://colibri.invalid/urdf/1" sense="cw" model="disk" flap="rigid" small_angle="false">
  <colibri:param name="blades" value="4"/>
  <colibri:param name="radius" value="10" unit="in"/>
  <colibri:param name="chord" value="1.5" unit="in"/>
  <colibri:param name="twist" value="0" unit="rad"/>
  <colibri:param name="root_cutout" value="0.1" unit="-"/>
  <colibri:param name="theta0" value="8" unit="deg"/>
  <colibri:param name="theta1c" value="0.5" unit="deg"/>
  <colibri:param name="theta1s" value="-0.5" unit="deg"/>
  <colibri:param name="rotor_inertia" value="0.01" unit="lb*ft^2"/>
</colibri:rotor>
