<?xml version="1.0"?>
<!--
  Linear-theory case A: McCoy's .308 168-grain bullet at Mach 2.2 (McCoy, Modern Exterior
  Ballistics, 1999, ch. 10), as a JSBSim aircraft. Constant coefficients, the same model as
  linear theory and HyperSpin's aero.model = coefficients (validation/jsbsim/README.md):

    q = 1/2 rho V^2 with rho = 1.225 kg/m^3 held constant (not the JSBSim atmosphere),
    S = pi d^2 / 4, d = 7.82e-3 m, (u, v, w) body-axis air velocity, V = |(u, v, w)|,
    body axes X forward, Y right, Z down (JSBSim body frame), CG = aero reference point.

    lift      F = q S C_La [x - (x.v) v]     -> X = q S C_La (1 - u^2/V^2)
                                                 Y = -q S C_La u v / V^2
                                                 Z = -q S C_La u w / V^2
    overturning  M = q S d C_Ma (v x x)      -> PITCH += q S d C_Ma w/V,  YAW += -q S d C_Ma v/V
    damping      M = q S d (d/V) (C_Mq + C_Mad) (0, q, r)
    Magnus moment M = q S d (p d/V) C_Mpa [v - (v.x) x]
                                             -> PITCH += q S d (p d/V) C_Mpa v/V
                                                YAW   += q S d (p d/V) C_Mpa w/V
    no drag, no Magnus force, no roll moment (constant spin), no gravity (planet GM = 1 ft^3/s^2),
    no planet rotation.

  Rates are normalised by d/V (McCoy's convention, and HyperSpin's), NOT by the d/(2V) of
  JSBSim's aero/ci2vel.
  Coefficients: C_La = 2.75, C_Ma = +2.63 (statically unstable, spin-stabilised),
  C_Mq + C_Mad = -8.2, C_Mpa = -0.22 (validation/hyperspin_validation/linear_theory.py CASE_308).
-->
<fdm_config name="MCCOY308" version="2.0" release="ALPHA">

  <fileheader>
    <author> HyperSpin validation (issue 13) </author>
    <filecreationdate> 2026-12-14 </filecreationdate>
    <version> 1.0 </version>
    <description> McCoy .308 168 gr bullet, Mach 2.2, constant linear-theory coefficients </description>
    <reference refID="McCoy1999" author="R. L. McCoy" title="Modern Exterior Ballistics, ch. 10"
               date="1999"/>
  </fileheader>

  <!-- No gravity and no planet rotation: a non-rotating spherical planet with GM = 1 ft^3/s^2
       (not 0: JSBSim divides by GM in its orbital diagnostics every step). Gravity at the
       bullet is then 1/r^2 = 2.3e-15 ft/s^2, i.e. none. -->
  <planet name="no_gravity">
    <semimajor_axis unit="M"> 6371008.8 </semimajor_axis>
    <semiminor_axis unit="M"> 6371008.8 </semiminor_axis>
    <rotation_rate unit="RAD/SEC"> 0.0 </rotation_rate>
    <GM unit="FT3/SEC2"> 1.0 </GM>
    <J2> 0.0 </J2>
  </planet>

  <metrics>
    <!-- reference area S = pi d^2/4 and reference length d -->
    <wingarea unit="M2"> 4.8028982647346124e-05 </wingarea>
    <wingspan unit="M"> 7.82e-3 </wingspan>
    <chord unit="M"> 7.82e-3 </chord>
    <htailarea unit="M2"> 0 </htailarea>
    <htailarm unit="M"> 0 </htailarm>
    <vtailarea unit="M2"> 0 </vtailarea>
    <vtailarm unit="M"> 0 </vtailarm>
    <location name="AERORP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="VRP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <mass_balance>
    <ixx unit="KG*M2"> 7.2131e-8 </ixx>
    <iyy unit="KG*M2"> 5.3743e-7 </iyy>
    <izz unit="KG*M2"> 5.3743e-7 </izz>
    <ixy unit="KG*M2"> 0 </ixy>
    <ixz unit="KG*M2"> 0 </ixz>
    <iyz unit="KG*M2"> 0 </iyz>
    <emptywt unit="KG"> 0.01088 </emptywt>
    <location name="CG" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>

  <!-- Required by JSBSim; no contact points (the bullet never touches the ground in 0.1 s). -->
  <ground_reactions/>

  <aerodynamics>
    <!-- pre-functions: dynamic pressure at constant density and the velocity direction -->
    <function name="aero/case-a/qbar-psf">
      <description> 1/2 rho V^2, rho = 1.225 kg/m^3 = 0.0023768924 slug/ft^3 (held constant) </description>
      <product>
        <value> 0.0011884462063674554 </value>
        <property> velocities/vt-fps </property>
        <property> velocities/vt-fps </property>
      </product>
    </function>
    <function name="aero/case-a/qS-lbs">
      <product>
        <property> aero/case-a/qbar-psf </property>
        <property> metrics/Sw-sqft </property>
      </product>
    </function>
    <function name="aero/case-a/qSd-lbsft">
      <product>
        <property> aero/case-a/qS-lbs </property>
        <property> metrics/cbarw-ft </property>
      </product>
    </function>
    <function name="aero/case-a/d-over-V-s">
      <quotient>
        <property> metrics/cbarw-ft </property>
        <property> velocities/vt-fps </property>
      </quotient>
    </function>
    <function name="aero/case-a/ux">
      <quotient> <property> velocities/u-aero-fps </property> <property> velocities/vt-fps </property> </quotient>
    </function>
    <function name="aero/case-a/vy">
      <quotient> <property> velocities/v-aero-fps </property> <property> velocities/vt-fps </property> </quotient>
    </function>
    <function name="aero/case-a/wz">
      <quotient> <property> velocities/w-aero-fps </property> <property> velocities/vt-fps </property> </quotient>
    </function>
    <function name="aero/case-a/spin-parameter">
      <description> p d / V </description>
      <product>
        <property> velocities/p-aero-rad_sec </property>
        <property> aero/case-a/d-over-V-s </property>
      </product>
    </function>

    <axis name="X">
      <function name="aero/force/X_lift">
        <description> lift C_La = 2.75 along x - (x.v)v: x component q S C_La (1 - u^2/V^2) </description>
        <product>
          <property> aero/case-a/qS-lbs </property>
          <value> 2.75 </value>
          <difference>
            <value> 1.0 </value>
            <product> <property> aero/case-a/ux </property> <property> aero/case-a/ux </property> </product>
          </difference>
        </product>
      </function>
    </axis>

    <axis name="Y">
      <function name="aero/force/Y_lift">
        <description> -q S C_La u v / V^2 </description>
        <product>
          <property> aero/case-a/qS-lbs </property>
          <value> -2.75 </value>
          <property> aero/case-a/ux </property>
          <property> aero/case-a/vy </property>
        </product>
      </function>
    </axis>

    <axis name="Z">
      <function name="aero/force/Z_lift">
        <description> -q S C_La u w / V^2 </description>
        <product>
          <property> aero/case-a/qS-lbs </property>
          <value> -2.75 </value>
          <property> aero/case-a/ux </property>
          <property> aero/case-a/wz </property>
        </product>
      </function>
    </axis>

    <axis name="PITCH">
      <function name="aero/moment/Pitch_overturning">
        <description> C_Ma = +2.63: q S d C_Ma w/V (nose-up for w > 0: destabilising) </description>
        <product>
          <property> aero/case-a/qSd-lbsft </property>
          <value> 2.63 </value>
          <property> aero/case-a/wz </property>
        </product>
      </function>
      <function name="aero/moment/Pitch_damping">
        <description> C_Mq + C_Mad = -8.2: q S d (q d/V) (C_Mq + C_Mad) </description>
        <product>
          <property> aero/case-a/qSd-lbsft </property>
          <value> -8.2 </value>
          <property> velocities/q-aero-rad_sec </property>
          <property> aero/case-a/d-over-V-s </property>
        </product>
      </function>
      <function name="aero/moment/Pitch_magnus">
        <description> C_Mpa = -0.22: q S d (p d/V) C_Mpa v/V </description>
        <product>
          <property> aero/case-a/qSd-lbsft </property>
          <value> -0.22 </value>
          <property> aero/case-a/spin-parameter </property>
          <property> aero/case-a/vy </property>
        </product>
      </function>
    </axis>

    <axis name="YAW">
      <function name="aero/moment/Yaw_overturning">
        <description> C_Ma = +2.63: -q S d C_Ma v/V </description>
        <product>
          <property> aero/case-a/qSd-lbsft </property>
          <value> -2.63 </value>
          <property> aero/case-a/vy </property>
        </product>
      </function>
      <function name="aero/moment/Yaw_damping">
        <description> C_Mq + C_Mad = -8.2: q S d (r d/V) (C_Mq + C_Mad) </description>
        <product>
          <property> aero/case-a/qSd-lbsft </property>
          <value> -8.2 </value>
          <property> velocities/r-aero-rad_sec </property>
          <property> aero/case-a/d-over-V-s </property>
        </product>
      </function>
      <function name="aero/moment/Yaw_magnus">
        <description> C_Mpa = -0.22: q S d (p d/V) C_Mpa w/V </description>
        <product>
          <property> aero/case-a/qSd-lbsft </property>
          <value> -0.22 </value>
          <property> aero/case-a/spin-parameter </property>
          <property> aero/case-a/wz </property>
        </product>
      </function>
    </axis>
  </aerodynamics>

</fdm_config>
