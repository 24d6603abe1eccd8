<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HyperSpin" guid="{a79548a9-3b5f-6f16-f11d-01adbcebe704}" description="6-DOF atmospheric transit of a hypersonic, axisymmetric, spin-stabilized vehicle over a rotating Earth (after Kaloupis)" author="HyperSpin developers" version="0.1.0" generationTool="fmi-glue" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HyperSpin" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="km" factor="0.001"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kPa" factor="0.001"/>
      <DisplayUnit name="MPa" factor="1E-6"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/s" factor="0.001"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
      <DisplayUnit name="1/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="W/m2">
      <BaseUnit kg="1" s="-3"/>
      <DisplayUnit name="kW/cm2" factor="1E-7"/>
    </Unit>
    <Unit name="J/kg">
      <BaseUnit m="2" s="-2"/>
      <DisplayUnit name="MJ/kg" factor="1E-6"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
      <DisplayUnit name="MW" factor="1E-6"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="MJ" factor="1E-6"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
      <DisplayUnit name="1/cm" factor="0.01"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Atmosphere" description="Atmosphere model">
      <Enumeration>
        <Item name="us1976" value="1" description="US Standard Atmosphere 1976"/>
        <Item name="exponential" value="2" description="exponential density (thesis A.13) with environment.exponential.*"/>
        <Item name="constant_sea_level" value="3" description="constant sea-level air"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Earth" description="Earth model (shape, gravitation, rotation)">
      <Enumeration>
        <Item name="wgs84_j2" value="1" description="WGS-84 ellipsoid with J2 gravitation, rotating"/>
        <Item name="sphere_rotating" value="2" description="sphere with central gravitation, rotating (thesis)"/>
        <Item name="sphere_fixed" value="3" description="sphere with central gravitation, not rotating"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="AeroModel" description="Aerodynamic model">
      <Enumeration>
        <Item name="vacuum" value="0" description="none (vacuum)"/>
        <Item name="coefficients" value="1" description="constant linear-theory coefficients aero.coeff.*"/>
        <Item name="embedded_newtonian" value="2" description="Embedded Newtonian surface pressure with damping and Magnus (thesis Ch. 4, App. B)"/>
        <Item name="modified_newtonian" value="3" description="modified Newtonian surface pressure with damping and Magnus"/>
        <Item name="table" value="4" description="user table of coefficients over Mach, alpha_t and spin parameter (aero.table_file)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="AeroEvaluation" description="How the surface-pressure coefficients are evaluated (aero.model embedded_newtonian, modified_newtonian)">
      <Enumeration>
        <Item name="table" value="1" description="table built at initialization"/>
        <Item name="direct" value="2" description="direct surface integration at every evaluation (slow; for verification)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="AlphaDotReading" description="Reading of the alpha-dot (convective time-lag) terms of App. B.2c/d">
      <Enumeration>
        <Item name="convective_lag" value="1" description="convective time lag carries 1/g* (reading of App. B.2c/d)"/>
        <Item name="as_printed" value="2" description="as printed in App. B.2c/d (times g*)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MagnusModel" description="Magnus force and moment model (thesis 4.2.1)">
      <Enumeration>
        <Item name="integrated" value="1" description="loading 4.2.1.1-2 integrated along the body about the actual cg"/>
        <Item name="thesis_closed_form" value="2" description="thesis closed forms 4.2.1.7-8 as printed (wrong-sign transfer term)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MagnusReferenceTemperature" description="Mach number and temperature in Eckert's reference temperature 4.2.1.4">
      <Enumeration>
        <Item name="edge_mach" value="1" description="Eckert reference temperature with the boundary-layer edge Mach number and temperature"/>
        <Item name="free_stream_mach" value="2" description="with the free-stream Mach number and temperature (closest to the printed form)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MagnusSpinBound" description="Bound of the spin parameter (p d/2V)(L/d) in the Magnus factor h (thesis 4.2.1.3)">
      <Enumeration>
        <Item name="theory_range" value="1" description="spin parameter bounded at 2.69, the stationary point of the spin polynomial (end of its monotone range)"/>
        <Item name="thesis_reading" value="2" description="spin parameter bounded at 5.5, just above the thesis launch value 5.41 (the fit extrapolated as the thesis uses it)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="CpMaxModel" description="Stagnation pressure coefficient C_pmax of the Newtonian pressure (aero.model embedded_newtonian, modified_newtonian)">
      <Enumeration>
        <Item name="perfect_gas" value="1" description="perfect gas gamma = 1.4 at the flight Mach number (thesis 4.1.1.4 / Rayleigh pitot)"/>
        <Item name="equilibrium_air" value="2" description="equilibrium air: the equilibrium normal-shock C_pmax at the launch condition, held at every Mach number"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FrictionModel" description="Skin friction and roll damping of the Newtonian surface models (aero.model embedded_newtonian, modified_newtonian)">
      <Enumeration>
        <Item name="boundary_layer" value="1" description="compressible boundary layer (reference enthalpy, laminar/turbulent with transition): skin-friction axial force and roll damping"/>
        <Item name="off" value="2" description="no skin friction and no roll damping (thesis)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="LowMachModel" description="Aerodynamics below the hypersonic range (aero.model embedded_newtonian, modified_newtonian)">
      <Enumeration>
        <Item name="blended" value="1" description="slender body + viscous crossflow + zero-yaw drag curve, blended into the Newtonian model over aero.low_mach.mach_low..mach_high"/>
        <Item name="frozen_newtonian" value="2" description="Newtonian model at every Mach number, held at its Mach-2 values below Mach 2 (thesis)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SmallSlopeCorrection" description="Correction of the Newtonian pressure on cones and cylinders where the local inclination is small against 1/Mach">
      <Enumeration>
        <Item name="none" value="1" description="Newtonian pressure only (thesis)"/>
        <Item name="tangent_wedge" value="2" description="tangent-wedge / Prandtl-Meyer hypersonic-similarity pressure beyond its Newtonian limit (piston theory 2 delta/M for small M delta)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ShockDensity" description="Shock-layer density in the Park-Bowen opacity 5.2.2 (the thesis does not say which)">
      <Enumeration>
        <Item name="perfect_gas_shock" value="1" description="perfect-gas normal shock and isentropic compression to the stagnation point"/>
        <Item name="equation_of_state" value="2" description="equation of state with the stagnation pressure and the 5.2.3 temperature (upper bound)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RadiationModel" description="Temperature profile of the shock layer assumed by the absorbed radiative flux">
      <Enumeration>
        <Item name="thick_layer_slab" value="1" description="thesis 5.2.1 times the slab factor (1 - 2 E3(tau)): Rosseland for tau &gt;&gt; 1, optically thin limit 2 tau eps sigma T^4 (lower reading)"/>
        <Item name="isothermal_slab" value="2" description="isothermal grey slab at the post-shock temperature, eps sigma T^4 (1 - 2 E3(tau)) (upper reading)"/>
        <Item name="thesis" value="3" description="Probstein radiation slip 5.2.1 as in the thesis (optically thick; wrong thin limit)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SurfaceRegime" description="Surface regime of the graphite nose above its triple-point pressure">
      <Enumeration>
        <Item name="melting_above_triple_point" value="1" description="melting above the triple-point pressure (surface at the triple-point temperature, heat_of_ablation_melting)"/>
        <Item name="sublimation" value="2" description="sublimation at every pressure (thesis)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="GasModel" description="Gas model of the stagnation state behind the bow shock (heating and radiation)">
      <Enumeration>
        <Item name="perfect_gas" value="1" description="perfect gas gamma = 1.4 (pitot pressure, shock density, Billig stand-off) with the 5.2.3 temperature (thesis)"/>
        <Item name="equilibrium_air" value="2" description="air in chemical equilibrium (10 species): equilibrium normal shock and stagnation state"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SolverMethod" description="Integration method">
      <Enumeration>
        <Item name="dopri54" value="1" description="Dormand-Prince 5(4), adaptive step"/>
        <Item name="rk4" value="2" description="classical RK4 with the fixed step solver.max_step"/>
        <Item name="dop853" value="3" description="Dormand-Prince 8(5,3), adaptive step (DOP853)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ControlFrame" description="Frame in which the control force and moment inputs are read">
      <Enumeration>
        <Item name="body" value="1" description="body axes (x forward, y starboard, z down; rotate with the spin)"/>
        <Item name="nonrolling" value="2" description="non-rolling frame: x along the body axis, y and z do not roll with the spin (body axes at t = 0)"/>
        <Item name="ned" value="3" description="local North-East-Down at the vehicle"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ControlForcePoint" description="Where the control force acts">
      <Enumeration>
        <Item name="cg" value="1" description="through the centre of gravity (no moment)"/>
        <Item name="thruster_station" value="2" description="at control.thruster_station: the force also makes the moment r x F about the cg"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="StressModel" description="Elastic solution for the stress of the spinning body">
      <Enumeration>
        <Item name="thin_disk" value="0" description="thin rotating disk, plane stress (Timoshenko &amp; Goodier 32)"/>
        <Item name="long_cylinder" value="1" description="long rotating cylinder with free ends, plane strain"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="AeroTableExtrapolation" description="Query of a user aero table outside its axes">
      <Enumeration>
        <Item name="clamp" value="1" description="hold the coefficients at the edge of the table, flag it and warn once per crossing"/>
        <Item name="error" value="2" description="refuse: initialization or the step ends with an error naming the axis"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard, and model-validity warnings"/>
    <Category name="logEvents" description="Events: initialization, tumbling onset, ground impact"/>
    <Category name="logVerbose" description="Details of the FMI calls (experiment setup, state save/restore)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="vehicle.mass" valueReference="100" description="Vehicle mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1E-6" max="1000000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="vehicle.diameter" valueReference="101" description="Base (cylinder) diameter d; aerodynamic reference length, reference area pi d^2/4. Default 0.65 m: the thesis does not state it; its C_A ~ 0.17 and 65% velocity retention imply 0.63-0.71 m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="100.0" start="0.65"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="vehicle.length_to_diameter" valueReference="102" description="Body length over diameter L/d (the nose cone must fit in the length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="1000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="vehicle.nose_radius_ratio" valueReference="103" description="Nose radius over base radius r_n/r_b (thesis d_n/d); 0 is a sharp cone" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.999" start="0.13"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="vehicle.cone_half_angle" valueReference="104" description="Half-angle of the nose cone (tangent to the spherical cap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.001" max="1.5697963267948967" start="0.17453292519943295"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="vehicle.cg_to_length" valueReference="105" description="Centre of gravity behind the nose tip, as a fraction of the length x_cg/L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="0.999" start="0.7"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="vehicle.inertia_from_shape" valueReference="110" description="True: inertias of a homogeneous body of the given shape and mass about its own centroid (thesis reading); false: vehicle.inertia_x/y/z" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="vehicle.inertia_x" valueReference="111" description="Principal (roll) inertia I_x, used when vehicle.inertia_from_shape is false" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1E-12" max="1000000000000.0" start="100.9"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="vehicle.inertia_y" valueReference="112" description="Principal inertia I_y about the body y axis, used when vehicle.inertia_from_shape is false" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1E-12" max="1000000000000.0" start="5231.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="vehicle.inertia_z" valueReference="113" description="Principal inertia I_z about the body z axis, used when vehicle.inertia_from_shape is false" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1E-12" max="1000000000000.0" start="5231.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="vehicle.layered_mass" valueReference="120" description="True: mass, cg and inertias come from the layered mass model vehicle.mass_model.* (overriding vehicle.mass, vehicle.cg_to_length and the inertias)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="vehicle.mass_model.shell_thickness" valueReference="121" description="Layered model: radial wall thickness of the shell (side wall, no base plate); at most the base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.006"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="vehicle.mass_model.shell_density" valueReference="122" description="Layered model: shell density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="vehicle.mass_model.core_density" valueReference="123" description="Layered model: density of the cylindrical core on the axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="vehicle.mass_model.core_start" valueReference="124" description="Layered model: axial start of the core behind the nose tip" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="4.3543"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="vehicle.mass_model.core_length" valueReference="125" description="Layered model: axial length of the core (the core must end inside the body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="2.1457"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="vehicle.mass_model.core_radius" valueReference="126" description="Layered model: core radius (at most the shell's inner radius)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.14"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="vehicle.mass_model.fill_density" valueReference="127" description="Layered model: density of the rest of the interior (may be 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" max="100000.0" start="256.51"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="vehicle.derived.mass" valueReference="190" description="Mass in use (vehicle.mass, or the layered model's)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="vehicle.derived.cg_to_length" valueReference="191" description="Centre of gravity in use, as a fraction of the length behind the nose tip" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="vehicle.derived.inertia_x" valueReference="192" description="Roll inertia I_x in use (homogeneous body, explicit, or layered)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="vehicle.derived.inertia_y" valueReference="193" description="Inertia I_y about the cg in use" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="vehicle.derived.inertia_z" valueReference="194" description="Inertia I_z about the cg in use" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="vehicle.derived.base_diameter" valueReference="195" description="Diameter of the base at the aft end (vehicle.diameter without boattail or flare)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="vehicle.derived.cylinder_length" valueReference="196" description="Length of the cylindrical section between the nose cone and the boattail/flare (or the base)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="vehicle.boattail_length_to_diameter" valueReference="130" description="Boattail length over diameter l_bt/d: a frustum at the aft end whose radius decreases from d/2 by tan(vehicle.boattail_angle) per metre; it takes the end of the body length L (before the flare), the cylinder is shortened. 0 (default): no boattail" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="vehicle.boattail_angle" valueReference="131" description="Boattail half-angle (body angle -vehicle.boattail_angle); the end radius d/2 - l_bt tan(angle) must stay positive. Used when vehicle.boattail_length_to_diameter &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5697963267948967" start="0.12217304763960307"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="vehicle.flare_length_to_diameter" valueReference="132" description="Flare length over diameter l_fl/d: a frustum at the very aft end (behind the cylinder and any boattail) whose radius increases by tan(vehicle.flare_angle) per metre; it takes the end of the body length L. 0 (default): no flare" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="vehicle.flare_angle" valueReference="133" description="Flare half-angle (body angle +vehicle.flare_angle). Used when vehicle.flare_length_to_diameter &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5697963267948967" start="0.17453292519943295"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="initial.altitude" valueReference="200" description="Initial altitude above the reference surface (WGS-84 ellipsoid or sphere)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="km" min="0.0" max="2000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="initial.latitude" valueReference="201" description="Initial latitude (geodetic on WGS-84, geocentric on the sphere)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="initial.longitude" valueReference="202" description="Initial longitude, east positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="initial.speed" valueReference="203" description="Initial speed relative to the Earth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/s" min="0.0" max="30000.0" start="10000.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="initial.flight_path_angle" valueReference="204" description="Initial flight-path angle of the Earth-relative velocity above the local horizontal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="initial.heading" valueReference="205" description="Initial heading of the Earth-relative velocity, clockwise from north (pi/2 = east)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="initial.angle_of_attack" valueReference="206" description="Initial angle of attack alpha = atan(w/u) of the Earth-relative velocity in body axes (used when initial.attitude_from_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.017453292519943295"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="initial.sideslip" valueReference="207" description="Initial sideslip beta = asin(v/V) (used when initial.attitude_from_velocity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="initial.roll_rate" valueReference="210" description="Initial body rate p about x, relative to inertial space, body axes. Default 17000 rad/s: the spin the thesis finds necessary for S_g = 1 (Ch. 7.1.2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-100000.0" max="100000.0" start="17000.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="initial.pitch_rate" valueReference="211" description="Initial body rate q about y, relative to inertial space, body axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="initial.yaw_rate" valueReference="212" description="Initial body rate r about z, relative to inertial space, body axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="initial.attitude_from_velocity" valueReference="220" description="True: attitude from flight-path angle, heading, alpha, beta and the bank angle initial.phi; false: from initial.phi/theta/psi" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="initial.phi" valueReference="221" description="Initial roll Euler angle relative to local NED (3-2-1); when initial.attitude_from_velocity it is the bank angle of the wind axes about the velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="initial.theta" valueReference="222" description="Initial pitch Euler angle relative to local NED (used when initial.attitude_from_velocity is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="initial.psi" valueReference="223" description="Initial yaw Euler angle relative to local NED (used when initial.attitude_from_velocity is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="environment.atmosphere" valueReference="300" description="Atmosphere model" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Atmosphere" start="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="environment.earth" valueReference="301" description="Earth model" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Earth" start="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="environment.gravity" valueReference="302" description="Gravitation on (true) or off" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="environment.exponential.sea_level_density" valueReference="303" description="Sea-level density rho_0 of the exponential atmosphere (thesis A.13)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" max="1000.0" start="1.225"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="environment.exponential.scale_height" valueReference="304" description="Scale height H = 1/beta of the exponential atmosphere (thesis A.13); 7160 m is the 0-30 km secant of US76" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1.0" max="1000000.0" start="7160.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="aero.model" valueReference="400" description="Aerodynamic model (tunable: may change at a communication point)" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="AeroModel" start="2"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="aero.evaluation" valueReference="401" description="How the surface-pressure coefficients are evaluated (aero.model embedded_newtonian, modified_newtonian)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="AeroEvaluation" start="1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="aero.alphadot_reading" valueReference="402" description="Reading of the alpha-dot (convective time-lag) terms of App. B.2c/d" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="AlphaDotReading" start="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="aero.magnus.model" valueReference="410" description="Magnus force and moment model (thesis 4.2.1)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="MagnusModel" start="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="aero.magnus.reference_temperature" valueReference="411" description="Mach number and temperature in Eckert's reference temperature 4.2.1.4" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="MagnusReferenceTemperature" start="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="aero.magnus.wall_temperature" valueReference="412" description="Side-wall temperature T_w in 4.2.1.4 (default 4000 K: the ablating wall)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="1.0" max="20000.0" start="4000.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="aero.magnus.spin_bound" valueReference="480" description="Bound of the spin parameter nu = (p d/2V)(L/d) in the Magnus factor h of thesis 4.2.1.3: theory_range (nu &lt;= 2.69, the stationary point of the spin polynomial 1 - 0.23 nu^2 + 0.0159 nu^4, end of its monotone range) or thesis_reading (nu &lt;= 5.5, the fit extrapolated as the thesis uses it at launch, nu = 5.41)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="MagnusSpinBound" start="1"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="aero.cp_max_model" valueReference="481" description="Stagnation pressure coefficient C_pmax of the Newtonian pressure: perfect_gas (gamma = 1.4 at the flight Mach number, thesis) or equilibrium_air (equilibrium normal shock at the launch condition initial.speed / initial.altitude, held at every Mach number; a launch below the sound speed keeps the perfect-gas value)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="CpMaxModel" start="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="aero.ablation_side_force_ratio" valueReference="420" description="Ablation side force as a fraction of the normal force, opposite to the Magnus force, at the forebody planform centroid (thesis 3.2.2.3; default 0, 'may be neglected')" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="aero.friction" valueReference="440" description="Skin friction and roll damping of the surface models: boundary_layer (default: reference-enthalpy boundary layer, laminar/turbulent with transition; axial friction force and C_lp) or off (the thesis: none, the spin never decays)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FrictionModel" start="1"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="aero.bl.transition_re_theta_over_me" valueReference="441" description="Boundary-layer transition where the laminar momentum-thickness Reynolds number over the edge Mach number Re_theta/M_e reaches this value (default 150, within the 100-250 used for re-entry bodies; large values keep the layer laminar)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="10000.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="aero.low_mach.model" valueReference="450" description="Aerodynamics below the hypersonic range: blended (slender body + viscous crossflow + zero-yaw drag curve, blended into the Newtonian model over aero.low_mach.mach_low..mach_high) or frozen_newtonian (the thesis: Newtonian at every Mach number, held at Mach 2 below Mach 2)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="LowMachModel" start="1"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="aero.low_mach.mach_low" valueReference="451" description="Mach number at and below which the low-speed model alone is used (Newtonian weight 0); must be below aero.low_mach.mach_high" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="30.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="aero.low_mach.mach_high" valueReference="452" description="Mach number at and above which the Newtonian model alone is used (weight 1; C1 smoothstep in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="36.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="aero.low_mach.crossflow_factor" valueReference="453" description="Allen-Perkins finite-length factor eta of the viscous crossflow for subsonic crossflow (rises to 1 for supersonic crossflow); default 0.7 for a fineness ratio of about 10" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.3" max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="aero.low_mach.crossflow_reynolds" valueReference="454" description="Reduce the crossflow drag coefficient at supercritical crossflow Reynolds numbers (1.2 below 2e5 to 0.7 above 3.5e6, Roshko 1961) at crossflow Mach numbers below 0.6" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="aero.small_slope_correction" valueReference="455" description="Correction of the Newtonian pressure on the cone and cylinder where the local inclination is small against 1/Mach: none (thesis) or tangent_wedge (tangent-wedge/Prandtl-Meyer in hypersonic-similarity form, piston theory 2 delta/M for small M delta)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SmallSlopeCorrection" start="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="aero.dispersion.static_moment" valueReference="490" description="Dispersion factor on the moment of the steady pressure loads about the cg (C_m, C_mα; moves the centre of pressure), for uncertainty studies; 1 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="aero.dispersion.damping" valueReference="491" description="Dispersion factor on the pitch-damping contribution (C_mq + C_mα̇, force and moment), for uncertainty studies; 1 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="aero.dispersion.magnus" valueReference="492" description="Dispersion factor on the Magnus force and moment (C_Npα, C_Mpα), for uncertainty studies of the Magnus model outside its theory's range; 1 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="aero.coeff.cd0" valueReference="430" description="Zero-yaw drag coefficient C_D0 (reference area pi d^2/4)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="-10000.0" max="10000.0" start="0.17"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="aero.coeff.cd_alpha2" valueReference="431" description="Yaw-drag coefficient C_D,delta2 (C_D = C_D0 + C_D,delta2 sin^2 alpha_t)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="aero.coeff.cl_alpha" valueReference="432" description="Lift-force slope C_L,alpha per rad" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/rad" min="-10000.0" max="10000.0" start="1.6"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="aero.coeff.cm_alpha" valueReference="433" description="Overturning-moment slope C_M,alpha per rad about the cg (positive: statically unstable); reference length d" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/rad" min="-10000.0" max="10000.0" start="9.5"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="aero.coeff.cm_damping" valueReference="434" description="Pitch-damping sum C_Mq + C_M,alphadot (rates normalised by d/V)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="-10000.0" max="10000.0" start="-45.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="aero.coeff.cn_p_alpha" valueReference="435" description="Magnus-force coefficient C_Np,alpha (spin normalised by d/V)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="aero.coeff.cm_p_alpha" valueReference="436" description="Magnus-moment coefficient C_Mp,alpha (spin normalised by d/V)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="aero.coeff.cl_p" valueReference="437" description="Roll-damping coefficient C_lp (spin normalised by d/V)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="thermal.ablation" valueReference="500" description="True: the graphite nose ablates (blowing, mass loss at the tip, shape-preserving recession: r_n grows); false: a non-ablating hot wall" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="thermal.radiation" valueReference="501" description="True: shock-layer radiation (thermal.radiation_model with the Park-Bowen opacity 5.2.2 and the post-shock temperature) heats and ablates the nose" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="thermal.wall_temperature" valueReference="502" description="Wall (ablation) temperature T_w of the subliming surface in the hot-wall Tauber form (5.1.1), the radiation and the re-radiation; thesis: about 4000 K (above the triple-point pressure the melting surface is at thermal.triple_point_temperature). Where it reaches the post-shock temperature the radiative heating is set to 0 (a warning once per crossing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="1.0" max="20000.0" start="4000.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="thermal.heat_of_ablation" valueReference="503" description="Heat of ablation of the subliming nose (below the triple-point pressure, or at every pressure with thermal.surface_regime = sublimation); default graphite sublimation to C(g), 59.7 MJ/kg, the upper bound (effective values for C3-dominated vapour 20-60 MJ/kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/kg" displayUnit="MJ/kg" min="100000.0" max="1000000000.0" start="59700000.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="thermal.nose_density" valueReference="504" description="Density of the nose material (bulk graphite 1800 kg/m3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="1.0" max="30000.0" start="1800.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="thermal.emissivity" valueReference="505" description="Grey-wall emissivity (= absorptivity) of the nose in 5.2.1 (graphite 0.85-0.9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.85"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="thermal.chemistry_enthalpy_ratio" valueReference="506" description="Chemistry term Delta H_c / H_e of the Putz-Bartlett blowing correction (5.1.6); 0: no correction (the thesis gives no value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="thermal.opacity_reference" valueReference="507" description="Reference absorption coefficient alpha_r of the Park-Bowen opacity correlation (5.2.2) at sea-level ambient conditions; thesis 0.16 1/cm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="0.0" max="1000000.0" start="16.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="thermal.shock_density" valueReference="508" description="Shock-layer density used in the Park-Bowen opacity 5.2.2 (the thesis does not say which)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ShockDensity" start="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="thermal.radiation_model" valueReference="510" description="Temperature profile of the shock layer in the absorbed radiative flux: 5.2.1 times the slab factor (default, lower reading), isothermal grey slab (upper reading), or thesis 5.2.1 as printed" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RadiationModel" start="1"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="thermal.reradiation" valueReference="511" description="True: the wall's emission eps sigma T_w^4 is subtracted from the absorbed heating in the ablation energy balance (radiation on or off); false: the thesis's reading (only the -T_w^4 term inside 5.2.1)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="thermal.surface_regime" valueReference="512" description="Surface regime above graphite's triple-point pressure: melting (default) or sublimation at every pressure (thesis)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SurfaceRegime" start="1"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="thermal.triple_point_pressure" valueReference="513" description="Pressure of graphite's solid-liquid-vapour triple point (about 10 MPa); above it the surface melts (status.surface_above_triple_point)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="100000.0" max="1000000000.0" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="thermal.triple_point_temperature" valueReference="514" description="Temperature of graphite's triple point (about 4800 K): the surface temperature above the triple-point pressure in the melting regime" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="1.0" max="20000.0" start="4800.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="thermal.heat_of_ablation_melting" valueReference="515" description="Effective heat of ablation of the melting surface above the triple point (default 25 MJ/kg, an engineering estimate in the 20-30 MJ/kg range: melt removal with partial vaporisation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/kg" displayUnit="MJ/kg" min="100000.0" max="1000000000.0" start="25000000.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="thermal.sidewall" valueReference="460" description="True (default): the cone, cylinder and aft segments are heated by the boundary layer (reference enthalpy, laminar/turbulent, Reynolds analogy, hot wall at thermal.wall_temperature) and, with thermal.ablation, ablate with thermal.heat_of_ablation; false: only the nose cap is heated (thesis)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="thermal.gas_model" valueReference="516" description="Gas model of the stagnation state behind the bow shock: perfect gas with the 5.2.3 temperature (thesis, default) or air in chemical equilibrium (equilibrium normal shock: stagnation pressure, temperature, density, stand-off)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="GasModel" start="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="dynamics.point_mass" valueReference="310" description="True: point-mass (3-DOF) flight with the body axis held along the air-relative velocity (alpha_total = 0, rotational state frozen, zero-incidence axial force only, control moments ignored), e.g. for the thesis's alpha = 0 heating transit" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="solver.method" valueReference="600" description="Integration method" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="SolverMethod" start="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="solver.relative_tolerance" valueReference="601" description="Relative tolerance of the adaptive solver (absolute scales: 1 m, 1 m/s, 1 rad/s, 1 rad times this)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="1E-14" max="0.01" start="1E-9"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="solver.max_step" valueReference="602" description="Maximum step of the adaptive solver; the fixed step of RK4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="1E-9" max="1000.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="solver.max_steps_per_second" valueReference="603" description="Step budget: a call that needs more than this many solver steps per simulated second (plus 1000 per call) stops with an error naming what limits the step, instead of running on" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="100.0" max="1000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="analysis.tumble_threshold" valueReference="650" description="status.tumbling latches true once the total angle of attack exceeds this (default 90 deg: the vehicle is flying sideways or backwards)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" min="1E-6" max="3.141592653589793" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="control.frame" valueReference="700" description="Frame in which control.force_* and control.moment_* are read (transformed to body axes at every evaluation of the equations of motion)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ControlFrame" start="2"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="control.force_point" valueReference="701" description="Where the control force acts" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ControlForcePoint" start="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="control.thruster_station" valueReference="702" description="Station of the lateral thruster, metres behind the nose tip (control.force_point = thruster_station); must lie on the body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="control.force_limit_x" valueReference="710" description="Authority limit of the control force along x of control.frame: the command is clipped to +-this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000000.0" start="1000000000.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="control.force_limit_y" valueReference="711" description="Authority limit of the control force along y of control.frame: the command is clipped to +-this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000000.0" start="1000000000.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="control.force_limit_z" valueReference="712" description="Authority limit of the control force along z of control.frame: the command is clipped to +-this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000000.0" start="1000000000.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="control.moment_limit_x" valueReference="713" description="Authority limit of the control moment about x of control.frame: the command is clipped to +-this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="10000000000.0" start="10000000000.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="control.moment_limit_y" valueReference="714" description="Authority limit of the control moment about y of control.frame: the command is clipped to +-this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="10000000000.0" start="10000000000.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="control.moment_limit_z" valueReference="715" description="Authority limit of the control moment about z of control.frame: the command is clipped to +-this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="10000000000.0" start="10000000000.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="control.force_time_constant" valueReference="720" description="Time constant of the first-order lag of the control force (0: applied at once); the applied force starts at 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="control.moment_time_constant" valueReference="721" description="Time constant of the first-order lag of the control moment (0: applied at once); the applied moment starts at 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="navigation.reference_from_launch" valueReference="800" description="True: position.downrange/crossrange are measured from the launch point along the initial heading; false: along navigation.reference_heading" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="navigation.reference_heading" valueReference="801" description="Azimuth of the downrange reference line at the launch point, clockwise from north (used when navigation.reference_from_launch is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="structure.density" valueReference="670" description="Density of the spinning structure (default 1600 kg/m3: an isotropic idealisation of a filament-wound carbon-fibre rotor)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="1.0" max="30000.0" start="1600.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="structure.allowable_stress" valueReference="671" description="Allowable stress of the structure against the spin stress (for a wound rotor its hoop strength; default 1.4 GPa, a rim-speed limit of 1.43 km/s for the solid long cylinder)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="1000000000000.0" start="1400000000.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="structure.poisson_ratio" valueReference="672" description="Poisson ratio of the structure (default 0.3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.49" start="0.3"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="structure.inner_radius_ratio" valueReference="673" description="Bore radius over the outer radius of the spinning structure: 0 for a solid body, else a hollow cylinder (the stress at the bore is about twice the solid body's for a small bore)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.99" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="structure.stress_model" valueReference="674" description="Elastic solution of the spin stress: a long cylinder with free ends (plane strain, default) or a thin disk (plane stress), Timoshenko &amp; Goodier 32" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="StressModel" start="1"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="structure.axial_load_limit" valueReference="675" description="Allowable axial load factor |loads.axial_load_factor|, in g (default 20 000 g, representative of gun-hardened projectiles)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="10000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="structure.lateral_load_limit" valueReference="676" description="Allowable lateral load factor loads.lateral_load_factor, in g (default 5 000 g)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="10000000.0" start="5000.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="aero.table_extrapolation" valueReference="471" description="What a query of the user aero table (aero.model = table) outside its Mach, alpha_t or spin axis does: clamp (hold the edge, set status.aero_table_extrapolated, warn once per crossing) or error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="AeroTableExtrapolation" start="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="aero.table_file" valueReference="470" description="CSV file of the user aero table of aero.model = table (columns mach, alpha_t_deg, optional spin_pd_v, ca, cn, cm, cm_damping, cn_p_alpha, cm_p_alpha, cl_p; format in the documentation); absolute, or relative to the FMU's resources directory, then the current directory; read and checked when set; &quot;&quot; for none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="wind.north" valueReference="1000" description="Wind velocity relative to the Earth, north component (NED)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="wind.east" valueReference="1001" description="Wind velocity relative to the Earth, east component (NED)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="wind.down" valueReference="1002" description="Wind velocity relative to the Earth, down component (NED)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="control.force_x" valueReference="1010" description="Commanded control force, x axis of control.frame (through the cg, or at control.thruster_station); clipped to control.force_limit_x, lagged by control.force_time_constant" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="control.force_y" valueReference="1011" description="Commanded control force, y axis of control.frame (through the cg, or at control.thruster_station); clipped to control.force_limit_y, lagged by control.force_time_constant" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="control.force_z" valueReference="1012" description="Commanded control force, z axis of control.frame (through the cg, or at control.thruster_station); clipped to control.force_limit_z, lagged by control.force_time_constant" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="control.moment_x" valueReference="1013" description="Commanded control moment about the cg, x axis of control.frame; clipped to control.moment_limit_x, lagged by control.moment_time_constant" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="control.moment_y" valueReference="1014" description="Commanded control moment about the cg, y axis of control.frame; clipped to control.moment_limit_y, lagged by control.moment_time_constant" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="control.moment_z" valueReference="1015" description="Commanded control moment about the cg, z axis of control.frame; clipped to control.moment_limit_z, lagged by control.moment_time_constant" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="position.altitude" valueReference="2000" description="Altitude above the reference surface (WGS-84 ellipsoid or sphere)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="km"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="position.latitude" valueReference="2001" description="Latitude (geodetic on WGS-84, geocentric on the sphere)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="position.longitude" valueReference="2002" description="Longitude, east positive" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="velocity.airspeed" valueReference="2010" description="Speed relative to the air" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/s"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="velocity.mach" valueReference="2011" description="Mach number (airspeed over local speed of sound)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="velocity.dynamic_pressure" valueReference="2012" description="Dynamic pressure 0.5 rho V^2 (air-relative)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="velocity.flight_path_angle" valueReference="2013" description="Flight-path angle of the Earth-relative velocity above the local horizontal" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="velocity.heading" valueReference="2014" description="Heading of the Earth-relative velocity, clockwise from north" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="velocity.north" valueReference="2015" description="Earth-relative velocity, north (NED)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="velocity.east" valueReference="2016" description="Earth-relative velocity, east (NED)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="velocity.down" valueReference="2017" description="Earth-relative velocity, down (NED)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="attitude.phi" valueReference="2030" description="Roll Euler angle relative to local NED (3-2-1)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="attitude.theta" valueReference="2031" description="Pitch Euler angle relative to local NED (3-2-1)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="attitude.psi" valueReference="2032" description="Yaw Euler angle relative to local NED (3-2-1)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="attitude.alpha" valueReference="2033" description="Angle of attack atan2(w, u) of the air-relative velocity in body axes" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="attitude.beta" valueReference="2034" description="Sideslip asin(v/V) of the air-relative velocity in body axes" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="attitude.alpha_total" valueReference="2035" description="Total angle of attack between the body axis and the air-relative velocity" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="rates.p" valueReference="2050" description="Body rate about x (spin), relative to inertial space, body axes" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="rates.q" valueReference="2051" description="Body rate about y, relative to inertial space, body axes" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="rates.r" valueReference="2052" description="Body rate about z, relative to inertial space, body axes" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="atmosphere.density" valueReference="2060" description="Free-stream air density" causality="output" variability="continuous">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="atmosphere.temperature" valueReference="2061" description="Free-stream air temperature" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="atmosphere.pressure" valueReference="2062" description="Free-stream static pressure" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="kPa"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="atmosphere.speed_of_sound" valueReference="2063" description="Free-stream speed of sound" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="aero.force_x" valueReference="2100" description="Aerodynamic force, body x axis" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="aero.force_y" valueReference="2101" description="Aerodynamic force, body y axis" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="aero.force_z" valueReference="2102" description="Aerodynamic force, body z axis" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="aero.moment_x" valueReference="2103" description="Aerodynamic moment about the cg, body x axis" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="aero.moment_y" valueReference="2104" description="Aerodynamic moment about the cg, body y axis" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="aero.moment_z" valueReference="2105" description="Aerodynamic moment about the cg, body z axis" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="aero.ca" valueReference="2110" description="Axial-force coefficient C_A (positive rearward; reference area pi d^2/4)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="aero.cn" valueReference="2111" description="Normal-force coefficient C_N in the plane of the total angle of attack (positive away from the windward side)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="aero.cm" valueReference="2112" description="Pitching-moment coefficient C_m about the cg in the plane of the total angle of attack (positive nose-up, i.e. increasing alpha_total; reference length d)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="aero.cn_alpha" valueReference="2113" description="Normal-force derivative dC_N/dalpha at the current state, per rad" causality="output" variability="continuous">
      <Real unit="1/rad"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="aero.cm_alpha" valueReference="2114" description="Pitching-moment derivative dC_m/dalpha about the cg, per rad (positive: statically unstable)" causality="output" variability="continuous">
      <Real unit="1/rad"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="aero.cm_q" valueReference="2115" description="Pitch-damping derivative C_mq, per unit q d/V" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="aero.cm_alphadot" valueReference="2116" description="Convective time-lag derivative C_m,alphadot, per unit alphadot d/V" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="aero.cm_damping" valueReference="2117" description="Damping sum C_mq + C_m,alphadot, per unit rate d/V (thesis Fig. 12 C_m,thetadot uses rate d/U: same thing for U = V)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="aero.cy_p_alpha" valueReference="2118" description="Magnus FORCE coefficient (thesis C_Yp,alpha; McCoy C_Np,alpha): F = qbar S (p d/V) C sin(alpha_total) along v x x_body / |v x x_body|; negative for the classical direction" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="aero.cn_p_alpha" valueReference="2119" description="Magnus MOMENT coefficient about the cg (thesis C_Np,alpha; McCoy C_Mp,alpha): M = qbar S d (p d/V) C sin(alpha_total) along the crossflow direction" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="aero.x_cp" valueReference="2120" description="Centre of pressure of the normal force, behind the nose tip: x_cg - C_m d / C_N" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="aero.power" valueReference="2140" description="Aerodynamic power F_aero . v_air + M_aero . (omega - Omega_Earth): the rate of work of the aerodynamic loads on the vehicle in the frame of the (co-rotating) air; negative when they take energy out" causality="output" variability="continuous">
      <Real unit="W" displayUnit="MW"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="aero.work_pressure" valueReference="2141" description="Cumulative work of the steady surface pressure (axial and normal force, overturning moment, ablation side force) and of the rate-dependent normal forces (C_Nq, rate part of the low-speed crossflow force), since the start" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="aero.work_damping" valueReference="2142" description="Cumulative work of the damping moments (C_mq, C_m,alphadot, rate part of the low-speed crossflow moment) since the start; never positive in still air" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="aero.work_magnus" valueReference="2143" description="Cumulative work of the Magnus force and moment since the start" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="aero.work_friction" valueReference="2144" description="Cumulative work of skin friction and roll damping (C_lp) since the start; never positive in still air" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="aero.ca_friction" valueReference="2130" description="Skin-friction part of aero.ca (boundary layer at zero incidence times cos alpha_t; aero.friction); 0 for models without a boundary layer" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="aero.cl_p" valueReference="2131" description="Roll-damping coefficient C_lp (roll moment q S d (p d/V) C_lp; negative: the spin decays): the boundary layer's circumferential wall shear, or the coefficient of the coefficient/table models" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="aero.low_mach_weight" valueReference="2145" description="Weight of the low-speed model (slender body + viscous crossflow + zero-yaw drag curve) in the aerodynamic loads: 1 below aero.low_mach.mach_low, 0 above aero.low_mach.mach_high and for models without the blend" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="aero.magnus_spin_parameter" valueReference="2152" description="Spin parameter nu = (|p| d/2V)(L/d) of the Magnus factor h (thesis 4.2.1.3) at the flight condition, before the bound of aero.magnus.spin_bound; above 2.69 the Magnus model is outside its theory (status.magnus_extrapolated). 0 for models without the Magnus model of 4.2.1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="energy.mechanical" valueReference="2146" description="Mechanical energy in the Earth-fixed frame: energy.translational + energy.rotational + energy.potential; in still air its change equals the sum of aero.work_*, energy.work_control and energy.ablated_mass" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="energy.translational" valueReference="2147" description="Kinetic energy of the Earth-relative motion of the centre of mass, m |v_E|^2 / 2" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="energy.rotational" valueReference="2148" description="Kinetic energy of the rotation relative to the Earth, (omega - Omega)^T I (omega - Omega) / 2" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="energy.potential" valueReference="2149" description="Gravitational (J2) and centrifugal potential energy relative to the launch point, m [W(r) - W(r0)] - Omega^T I Omega / 2" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="energy.work_control" valueReference="2150" description="Cumulative work of the applied control force and moment since the start" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="energy.ablated_mass" valueReference="2151" description="Mechanical energy carried away by the ablated mass since the start (integral of dm/dt [|v_E|^2/2 + W(r) - W(r0)]); the inertias are held constant" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="thermal.q_convective" valueReference="2200" description="Stagnation-point convective heat flux with blowing (Tauber hot wall 5.1.1 x Putz-Bartlett 5.1.3-5.1.6)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="kW/cm2"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="thermal.q_convective_unblown" valueReference="2201" description="Stagnation-point convective heat flux without blowing (Tauber hot wall, 5.1.1)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="kW/cm2"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="thermal.q_radiative" valueReference="2202" description="Stagnation-point radiative heat flux from the shock layer absorbed by the wall, by thermal.radiation_model (default isothermal grey slab; Park-Bowen opacity); the wall's own emission is thermal.q_reradiated" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="kW/cm2"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="thermal.q_radiative_blackbody" valueReference="2203" description="Black-body limit of the radiative flux, sigma (T_s^4 - T_w^4)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="kW/cm2"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="thermal.shock_temperature" valueReference="2204" description="Post-shock (shock-layer) temperature from the enthalpy correlation 5.2.3" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="thermal.stagnation_pressure" valueReference="2205" description="Stagnation (pitot) pressure behind the normal shock" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="thermal.blowing_parameter" valueReference="2206" description="Putz-Bartlett mass-addition parameter B (5.1.3)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="thermal.goulard" valueReference="2207" description="Goulard number 2 sigma T_s^4 / (0.5 rho U^3) (thesis 7.2.6.1)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="thermal.mass_loss_rate" valueReference="2208" description="Ablation mass-loss rate at the tip (convective + radiative); 0 when thermal.ablation is false" causality="output" variability="continuous">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="thermal.mass_lost" valueReference="2209" description="Mass ablated from the nose since the start (the sidewall's is thermal.mass_lost_sidewall)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="thermal.mass_lost_convective" valueReference="2210" description="Mass ablated by convective heating since the start" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="thermal.mass_lost_radiative" valueReference="2211" description="Mass ablated by radiative heating since the start" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="thermal.nose_radius" valueReference="2212" description="Current nose radius (grows as the nose recedes shape-preservingly)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="thermal.nose_radius_ratio" valueReference="2213" description="Current nose radius over base radius r_n/r_b" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="thermal.heat_absorbed" valueReference="2214" description="Heat that has ablated the nose since the start (convective + absorbed radiative - re-radiated), equal to thermal.mass_lost times the heat of ablation while that is constant" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="thermal.q_sidewall_total" valueReference="2230" description="Hot-wall convective heat rate into the sidewall (forebody cone, cylinder, aft segments; the cap excluded) from the boundary layer (reference enthalpy, laminar/turbulent with transition, Reynolds analogy, wall at thermal.wall_temperature); 0 with thermal.sidewall = false" causality="output" variability="continuous">
      <Real unit="W" displayUnit="MW"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="thermal.q_sidewall_net" valueReference="2231" description="Sidewall heat rate that ablates it: thermal.q_sidewall_total less the re-radiation eps sigma T_w^4 (with thermal.reradiation), element by element and not below 0" causality="output" variability="continuous">
      <Real unit="W" displayUnit="MW"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="thermal.heat_load_sidewall" valueReference="2232" description="Net heat absorbed by the sidewall since the start (time integral of thermal.q_sidewall_net)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="thermal.heat_load_total" valueReference="2233" description="Heat absorbed by the vehicle since the start: the nose (thermal.heat_absorbed) plus the sidewall (thermal.heat_load_sidewall)" causality="output" variability="continuous">
      <Real unit="J" displayUnit="MJ"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="thermal.mass_lost_sidewall" valueReference="2234" description="Mass ablated from the sidewall since the start (thermal.heat_load_sidewall / thermal.heat_of_ablation; 0 with thermal.ablation = false); removed from the vehicle's mass" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="thermal.q_cone_mean" valueReference="2235" description="Area-mean hot-wall convective flux on the forebody cone (boundary layer)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="kW/cm2"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="thermal.q_cylinder_mean" valueReference="2236" description="Area-mean hot-wall convective flux on the cylinder (boundary layer)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="kW/cm2"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="thermal.transition_station" valueReference="2237" description="Axial station of the boundary-layer transition behind the current nose tip (aero.bl.transition_re_theta_over_me; the body length when laminar throughout)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="thermal.mass_lost_total" valueReference="2238" description="Mass ablated since the start from the nose (thermal.mass_lost) and the sidewall (thermal.mass_lost_sidewall)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="thermal.q_radiative_low" valueReference="2220" description="Lower reading of the absorbed radiative flux: the thesis's radiatively cooled layer (5.2.1) with the slab's thin limit, eps sigma T_s^4 (1 - 2 E3(tau))/(1 + 3 eps tau/4)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="kW/cm2"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="thermal.q_radiative_high" valueReference="2221" description="Upper reading of the absorbed radiative flux: isothermal grey slab at the post-shock temperature, eps sigma T_s^4 (1 - 2 E3(tau))" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="kW/cm2"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="thermal.q_reradiated" valueReference="2222" description="Emission of the wall subtracted in the ablation energy balance, eps sigma T_w^4 (thermal.reradiation; thesis reading: the -T_w^4 term of 5.2.1)" causality="output" variability="continuous">
      <Real unit="W/m2" displayUnit="kW/cm2"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="thermal.surface_temperature" valueReference="2223" description="Stagnation-point surface temperature used: the ablation temperature (the triple-point temperature above the triple point in the melting regime), or the radiative-equilibrium temperature when the wall does not ablate" causality="output" variability="continuous">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="thermal.heat_of_ablation_effective" valueReference="2224" description="Heat of ablation in use (thermal.heat_of_ablation, or thermal.heat_of_ablation_melting above the triple point in the melting regime)" causality="output" variability="continuous">
      <Real unit="J/kg" displayUnit="MJ/kg"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="thermal.optical_depth" valueReference="2225" description="Optical depth of the shock layer tau = Delta alpha (Billig stand-off, Park-Bowen opacity 5.2.2)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="thermal.shock_layer_density" valueReference="2226" description="Shock-layer (stagnation) density used in the opacity 5.2.2 (thermal.shock_density)" causality="output" variability="continuous">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="thermal.shock_stand_off" valueReference="2227" description="Shock stand-off distance at the stagnation point" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="thermal.stagnation_pressure_coefficient" valueReference="2228" description="Stagnation pressure coefficient C_pmax = (p0 - p)/(0.5 rho V^2) of thermal.gas_model (perfect gas: Rayleigh pitot; equilibrium air: equilibrium normal shock)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="thermal.shock_density_ratio" valueReference="2229" description="Density ratio rho_2/rho across the normal shock of thermal.gas_model" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="vehicle.current_mass" valueReference="2250" description="Current vehicle mass (vehicle.mass less the ablated mass)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="stability.gyroscopic" valueReference="2300" description="Gyroscopic stability factor S_g = P^2/(4M) of linear theory from the current coefficients (equals thesis Eq. 6.1.1); &gt; 1 needed; extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="stability.dynamic" valueReference="2301" description="Dynamic stability factor S_d = 2T/H of linear theory (McCoy; docs/thesis-readings.md, 6.2.1); both modes damped iff 1/S_g &lt; S_d (2 - S_d); extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="stability.dynamic_thesis" valueReference="2302" description="The thesis's printed Eq. 6.2.1 (coefficients converted to its p d/(2V) normalisation), for comparison; extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="stability.margin" valueReference="2303" description="S_g - 1/(S_d (2 - S_d)): positive when linear theory predicts both modes damped; -1e12 when no spin can stabilise (S_d outside (0, 2) or H &lt;= 0), +1e12 when every spin does; extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="stability.required_spin" valueReference="2304" description="Spin for S_g = 1 at the current flight condition (0 for a statically stable body); extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="stability.required_spin_full" valueReference="2305" description="Spin that satisfies the full criterion 1/S_g &lt; S_d (2 - S_d) at the current condition; -1 where none exists; extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="stability.fast_frequency" valueReference="2306" description="Turning rate of the fast (nutation) epicyclic mode; extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="stability.fast_damping" valueReference="2307" description="Damping exponent of the fast mode (negative: damped); extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="stability.slow_frequency" valueReference="2308" description="Turning rate of the slow (precession) epicyclic mode; extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="stability.slow_damping" valueReference="2309" description="Damping exponent of the slow mode (negative: damped); extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="stability.yaw_of_repose" valueReference="2310" description="Yaw of repose 2 I_x p g cos(gamma) / (rho S d V^3 C_M,alpha) (McCoy), clamped to +-pi/2; extrapolated coefficients when status.stability_extrapolated" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="position.ecef_x" valueReference="2003" description="Position in ECEF (x to latitude 0 / longitude 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="position.ecef_y" valueReference="2004" description="Position in ECEF (y to latitude 0 / longitude 90 E)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="position.ecef_z" valueReference="2005" description="Position in ECEF (z to the north pole)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="position.eci_x" valueReference="2006" description="Position in the inertial frame (ECI, aligned with ECEF at t = 0), x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="position.eci_y" valueReference="2007" description="Position in the inertial frame (ECI, aligned with ECEF at t = 0), y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="position.eci_z" valueReference="2008" description="Position in the inertial frame (ECI, aligned with ECEF at t = 0), z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="position.downrange" valueReference="2021" description="Distance along the reference geodesic (launch point, initial heading or navigation.reference_heading) to the foot point of the ground position, on the reference surface (WGS-84 ellipsoid or sphere)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="km"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="position.crossrange" valueReference="2022" description="Geodesic distance of the ground position from the reference geodesic, positive to the right of the reference direction" causality="output" variability="continuous">
      <Real unit="m" displayUnit="km"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="velocity.ecef_x" valueReference="2023" description="Earth-relative velocity in ECEF axes, x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="velocity.ecef_y" valueReference="2024" description="Earth-relative velocity in ECEF axes, y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="velocity.ecef_z" valueReference="2025" description="Earth-relative velocity in ECEF axes, z" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="velocity.eci_x" valueReference="2026" description="Inertial velocity in ECI axes, x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="velocity.eci_y" valueReference="2027" description="Inertial velocity in ECI axes, y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="velocity.eci_z" valueReference="2028" description="Inertial velocity in ECI axes, z" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="attitude.q_w" valueReference="2036" description="Attitude of the body relative to local NED as a unit quaternion, scalar part (v_NED = q v_body q*, q_w &gt;= 0)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="attitude.q_x" valueReference="2037" description="Attitude quaternion (body relative to local NED), x part" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="attitude.q_y" valueReference="2038" description="Attitude quaternion (body relative to local NED), y part" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="attitude.q_z" valueReference="2039" description="Attitude quaternion (body relative to local NED), z part" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="attitude.alpha_nonrolling" valueReference="2040" description="Angle of attack atan2(w, u) of the air-relative velocity in the non-rolling frame (does not oscillate at the spin rate)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="attitude.beta_nonrolling" valueReference="2041" description="Sideslip asin(v/V) of the air-relative velocity in the non-rolling frame" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="attitude.roll_angle" valueReference="2042" description="Roll angle of the body about its axis relative to the non-rolling frame (0 at t = 0), wrapped to (-pi, pi]: v_NR = R_x(roll_angle) v_body" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="control.applied.force_x" valueReference="2400" description="Control force applied after the limit and the lag, x axis of control.frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="control.applied.force_y" valueReference="2401" description="Control force applied after the limit and the lag, y axis of control.frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="control.applied.force_z" valueReference="2402" description="Control force applied after the limit and the lag, z axis of control.frame" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="control.applied.moment_x" valueReference="2403" description="Control moment applied after the limit and the lag, x axis of control.frame (without the thruster's r x F)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="control.applied.moment_y" valueReference="2404" description="Control moment applied after the limit and the lag, y axis of control.frame (without the thruster's r x F)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="control.applied.moment_z" valueReference="2405" description="Control moment applied after the limit and the lag, z axis of control.frame (without the thruster's r x F)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="imu.specific_force_x" valueReference="2410" description="Specific force (non-gravitational acceleration: aerodynamic + control) at the cg, body x axis; 0 in free fall" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="imu.specific_force_y" valueReference="2411" description="Specific force at the cg, body y axis" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="imu.specific_force_z" valueReference="2412" description="Specific force at the cg, body z axis" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="imu.angular_acceleration_x" valueReference="2413" description="Angular acceleration relative to inertial space, body x axis" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="imu.angular_acceleration_y" valueReference="2414" description="Angular acceleration relative to inertial space, body y axis" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="imu.angular_acceleration_z" valueReference="2415" description="Angular acceleration relative to inertial space, body z axis" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="loads.axial_load_factor" valueReference="2420" description="Axial load factor in g: -imu.specific_force_x / 9.80665 (positive when the vehicle decelerates along its axis)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="loads.lateral_load_factor" valueReference="2421" description="Lateral load factor in g: |(imu.specific_force_y, imu.specific_force_z)| / 9.80665" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="structure.rim_speed" valueReference="2430" description="Rim speed of the spin: |rates.p| times the body's largest radius" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="structure.hoop_stress" valueReference="2431" description="Largest spin stress in the body (hoop stress at the axis of a solid body or at the bore of a hollow one; structure.stress_model)" causality="output" variability="continuous">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="structure.spin_margin" valueReference="2432" description="structure.allowable_stress / structure.hoop_stress: below 1 the spin breaks the structure (1e12 at zero spin)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="structure.stress_ratio" valueReference="2433" description="structure.hoop_stress / structure.allowable_stress (0 at zero spin)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="status.impact" valueReference="2900" description="True once the vehicle has reached the ground (altitude 0); the step that hits it ends there with fmi2Discard" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="status.tumbling" valueReference="2901" description="True once the total angle of attack has exceeded analysis.tumble_threshold (latched)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="status.aft_body_extrapolated" valueReference="2950" description="True when the surface aerodynamics (aero.model embedded_newtonian or modified_newtonian) are applied to a boattail or flare (vehicle.boattail_length_to_diameter or vehicle.flare_length_to_diameter &gt; 0): the Vaughn-Reis Magnus loading (cone and cylinder theory) is extrapolated there, and on a boattail the embedded-Newtonian correlations (fitted on positive body angles) are too. Warned at initialization, or when aero.model is switched to a surface model at a communication point" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="status.structural_limit" valueReference="2960" description="True while the spin stress exceeds structure.allowable_stress, |loads.axial_load_factor| exceeds structure.axial_load_limit or loads.lateral_load_factor exceeds structure.lateral_load_limit (a warning once per crossing)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="status.aero_low_mach_model" valueReference="2930" description="True while the low-speed aerodynamic model carries weight (Mach number below aero.low_mach.mach_high)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="status.aero_extrapolated" valueReference="2931" description="True while an aerodynamic correlation is used outside its range: Newtonian model below Mach 3 or outside its table, base-drag correlation below Mach 0.5, linear damping derivatives beyond small rates, the Magnus model outside its theory (status.magnus_extrapolated)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="status.magnus_extrapolated" valueReference="2925" description="True while the Magnus model (Vaughn-Reis, thesis 4.2.1) is used outside its theory's range: spin parameter (p d/2V)(L/d) above 2.69 (bounded per aero.magnus.spin_bound), Mach number below 2 (supersonic factor held), body-length Reynolds number below 5e5 (turbulent law in a non-turbulent boundary layer), total angle of attack beyond 0.2 rad (saturated loading); each logged once per crossing" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="status.stability_extrapolated" valueReference="2926" description="True while a coefficient feeding the stability.* outputs is extrapolated: the Magnus model outside its theory (status.magnus_extrapolated), the Newtonian model below Mach 3 or clamped, the low-speed model's base drag below Mach 0.5, linear damping derivatives beyond small rates (status.aero_extrapolated), or the user aero table outside its axes (status.aero_table_extrapolated)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="status.aero_rates_beyond_linear" valueReference="2932" description="True while the rate-induced incidence at the body ends (|omega_transverse| max(x_cg, L - x_cg) / V) exceeds 0.1 rad, beyond the small-perturbation range of the linear damping derivatives" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="status.aero_table_extrapolated" valueReference="2955" description="True while the flow state lies outside the Mach, alpha_t or spin axis of the user aero table (aero.model = table, aero.table_extrapolation = clamp): the coefficients are held at the table's edge" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="status.heating_extrapolated" valueReference="2910" description="True while a heating correlation is used outside its stated range or clamped (Tauber speed or wall-temperature range, Putz-Bartlett clamp, Park-Bowen fits below 1 atm, 5.2.3 clamp, thesis 5.2.1 at tau &lt; 1); each is also logged once per crossing" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="status.surface_above_triple_point" valueReference="2911" description="True while the stagnation pressure is above graphite's triple point (thermal.triple_point_pressure): the surface melts rather than sublimes" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="status.bl_extrapolated" valueReference="2920" description="True while the sidewall boundary layer is used outside its range: Reynolds number outside the skin-friction laws, subsonic free stream or edge Mach number above 20, reference temperature above 3000 K (perfect-gas Sutherland properties); each is also logged once per crossing (with thermal.sidewall)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="status.bl_turbulent" valueReference="2921" description="True while the boundary layer transitions to turbulent on the body (thermal.transition_station below the body length; with thermal.sidewall)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="status.wall_below_ablation_temperature" valueReference="2912" description="True while the absorbed heating is below the re-radiation at the ablation temperature: the nose is in radiative equilibrium and does not ablate" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
