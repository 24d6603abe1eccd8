<?xml version="1.0"?>
<!--
  Initial state of linear-theory case A, mirroring start_values(CASE_308) of
  validation/hyperspin_validation/linear_theory.py: 1000 m over the equator, heading east,
  flight-path angle 0, V = 792.48 m/s with alpha = 1 deg (theta = 1 deg, body-axis velocity
  u = V cos 1 deg, w = V sin 1 deg), spin p = 16336.3 rad/s, q = r = 0.
  Version 2.0 format: the version 1 format cannot set body rates (it zeroes p, q, r).
-->
<initialize name="reset_case_a" version="2.0">
  <position frame="ECEF">
    <latitude unit="DEG" type="geodetic"> 0.0 </latitude>
    <longitude unit="DEG"> 0.0 </longitude>
    <altitudeMSL unit="M"> 1000.0 </altitudeMSL>
  </position>
  <orientation unit="DEG" frame="LOCAL">
    <roll> 0.0 </roll>
    <pitch> 1.0 </pitch>
    <yaw> 90.0 </yaw>
  </orientation>
  <velocity unit="M/SEC" frame="BODY">
    <x> 792.359301457537 </x>
    <y> 0.0 </y>
    <z> 13.830683053418438 </z>
  </velocity>
  <attitude_rate unit="RAD/SEC" frame="BODY">
    <x> 16336.3 </x>
    <y> 0.0 </y>
    <z> 0.0 </z>
  </attitude_rate>
</initialize>
