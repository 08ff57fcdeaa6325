<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="aerodynamics" guid="{5d1c3a52-7f0e-4b8e-9a57-ae20d9a3c004}" description="Aerodynamics of the ARCC propulsive lifting body from subsonic to hypersonic flow (Polhamus, Ackeret, tangent wedge), with turbulent compressible skin friction, base drag, elevon and nozzle jet interference" author="arcc-cosim" version="0.1.0" generationTool="arcc-cosim 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="aerodynamics" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="K"><BaseUnit K="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m3"><BaseUnit m="3"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps and state changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.1"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="mach" valueReference="0" description="Free-stream Mach number" causality="input" variability="continuous"><Real min="0" max="40" start="0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="dynamic_pressure_pa" valueReference="1" description="Free-stream dynamic pressure" causality="input" variability="continuous"><Real unit="Pa" min="0" max="10000000" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="ambient_density_kg_m3" valueReference="2" description="Free-stream density, for the Reynolds number" causality="input" variability="continuous"><Real unit="kg/m3" min="0" max="100" start="1.225"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="ambient_temperature_k" valueReference="3" description="Free-stream static temperature, for viscosity and the skin-friction reference temperature" causality="input" variability="continuous"><Real unit="K" min="1" max="10000" start="288.15"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="speed_m_s" valueReference="4" description="Earth-relative airspeed, for the Reynolds number" causality="input" variability="continuous"><Real unit="m/s" min="0" max="100000" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="alpha_rad" valueReference="5" description="Angle of attack" causality="input" variability="continuous"><Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="elevon_rad" valueReference="6" description="Elevon deflection, trailing edge down positive" causality="input" variability="continuous"><Real unit="rad" min="-0.7853981633974483" max="0.7853981633974483" start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="nozzle_exit_pressure_ratio" valueReference="7" description="Nozzle exit static pressure over ambient pressure (0: engine off)" causality="input" variability="continuous"><Real min="0" max="1000000" start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="nozzle_exit_mach" valueReference="8" description="Nozzle exit Mach number (below 1: no plume)" causality="input" variability="continuous"><Real min="0" max="100" start="0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="lift_n" valueReference="9" description="Lift, normal to the free stream in the pitch plane, upward positive" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="drag_n" valueReference="10" description="Drag, along the free stream, rearward positive" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="aero_moment_nm" valueReference="11" description="Aerodynamic pitching moment about the centre of gravity, nose-up positive" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="lift_coefficient" valueReference="12" description="Lift coefficient on reference_area_m2" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="drag_coefficient" valueReference="13" description="Drag coefficient on reference_area_m2" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="moment_coefficient" valueReference="14" description="Pitching-moment coefficient about the cg on reference_area_m2 and reference_length_m" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="lift_to_drag" valueReference="15" description="Lift over drag" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="reference_area_m2" valueReference="16" description="Reference (planform) area of the delta with body" causality="parameter" variability="fixed" initial="exact"><Real unit="m2" min="1" start="780"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="reference_length_m" valueReference="17" description="Body length: reference length of Cm and of the Reynolds number" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="1" start="65"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="span_m" valueReference="18" description="Wing span (root chord 2 S / b ends at the base)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0.1" start="30"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="volume_m3" valueReference="19" description="Internal volume, for the supersonic thickness wave drag" causality="parameter" variability="fixed" initial="exact"><Real unit="m3" min="0" start="2400"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="wave_drag_factor" valueReference="20" description="Wave drag over the Sears-Haack body's" causality="parameter" variability="fixed" initial="exact"><Real min="0.1" start="1.4"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="wetted_area_ratio" valueReference="21" description="Wetted area over reference area" causality="parameter" variability="fixed" initial="exact"><Real min="0.1" start="2.4"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="friction_form_factor" valueReference="22" description="Form factor and excrescence allowance on skin friction" causality="parameter" variability="fixed" initial="exact"><Real min="0.1" start="1.25"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="base_area_m2" valueReference="23" description="Base area" causality="parameter" variability="fixed" initial="exact"><Real unit="m2" min="0" start="15"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="nose_radius_m" valueReference="24" description="Nose-cap radius" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="0.5"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="ramp_angle_rad" valueReference="25" description="Forebody (inlet) compression-ramp angle" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" min="0" max="0.6" start="0.10471975511965977"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="ramp_area_fraction" valueReference="26" description="Fraction of the planform under the forebody ramp" causality="parameter" variability="fixed" initial="exact"><Real min="0" max="1" start="0.3825"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="nozzle_ramp_angle_rad" valueReference="27" description="External-nozzle ramp angle of the aft underbody" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" min="0" max="0.6" start="0.2792526803190927"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="nozzle_area_fraction" valueReference="28" description="Fraction of the planform under the external nozzle ramp" causality="parameter" variability="fixed" initial="exact"><Real min="0" max="1" start="0.2769"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="elevon_area_m2" valueReference="29" description="Total elevon area, both sides" causality="parameter" variability="fixed" initial="exact"><Real unit="m2" min="0" start="60"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="elevon_span_m" valueReference="30" description="Total elevon span, both sides (hinge line one chord ahead of the base)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="15"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="elevon_chord_ratio" valueReference="31" description="Elevon chord over local wing chord (subsonic flap effectiveness)" causality="parameter" variability="fixed" initial="exact"><Real min="0" max="1" start="0.25"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="jet_interference_factor" valueReference="32" description="Share of the plume boundary pressure felt on the nozzle ramp" causality="parameter" variability="fixed" initial="exact"><Real min="0" start="0.5"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="wall_temperature_max_k" valueReference="33" description="Highest wall temperature of the radiation-cooled skin" causality="parameter" variability="fixed" initial="exact"><Real unit="K" min="1" start="1500"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="cg_m" valueReference="34" description="Centre of gravity, aft of the nose" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="41.5"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="drag_scale" valueReference="35" description="Factor on the drag and its coefficient (dispersion studies)" causality="parameter" variability="fixed" initial="exact"><Real min="0.1" max="10" start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="13" dependencies="1 3 4 5 6 7 8 9"/>
      <Unknown index="14" dependencies="1 3 4 5 6 7 8 9"/>
      <Unknown index="15" dependencies="1 3 4 5 6 7 8 9"/>
      <Unknown index="16" dependencies="1 3 4 5 6 7 8 9"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
