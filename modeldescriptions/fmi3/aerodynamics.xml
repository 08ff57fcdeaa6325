<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="aerodynamics" instantiationToken="{5d1c3a52-7f0e-4b8e-9a57-ae20d9a3c004}" description="Aerodynamics of the ARCC propulsive lifting body from subsonic to hypersonic flow (Polhamus, Ackeret, tangent wedge), with turbulent compressible skin friction, base drag, elevon and nozzle jet interference" author="arcc-cosim" version="0.1.0" generationTool="arcc-cosim 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="aerodynamics" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false"/>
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
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps and state changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi3Discard"/>
    <Category name="logStatusError" description="Calls that return fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="36" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="mach" valueReference="0" description="Free-stream Mach number" causality="input" variability="continuous" min="0" max="40" start="0"/>
    <Float64 name="dynamic_pressure_pa" valueReference="1" description="Free-stream dynamic pressure" causality="input" variability="continuous" unit="Pa" min="0" max="10000000" start="0"/>
    <Float64 name="ambient_density_kg_m3" valueReference="2" description="Free-stream density, for the Reynolds number" causality="input" variability="continuous" unit="kg/m3" min="0" max="100" start="1.225"/>
    <Float64 name="ambient_temperature_k" valueReference="3" description="Free-stream static temperature, for viscosity and the skin-friction reference temperature" causality="input" variability="continuous" unit="K" min="1" max="10000" start="288.15"/>
    <Float64 name="speed_m_s" valueReference="4" description="Earth-relative airspeed, for the Reynolds number" causality="input" variability="continuous" unit="m/s" min="0" max="100000" start="0"/>
    <Float64 name="alpha_rad" valueReference="5" description="Angle of attack" causality="input" variability="continuous" unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    <Float64 name="elevon_rad" valueReference="6" description="Elevon deflection, trailing edge down positive" causality="input" variability="continuous" unit="rad" min="-0.7853981633974483" max="0.7853981633974483" start="0"/>
    <Float64 name="nozzle_exit_pressure_ratio" valueReference="7" description="Nozzle exit static pressure over ambient pressure (0: engine off)" causality="input" variability="continuous" min="0" max="1000000" start="0"/>
    <Float64 name="nozzle_exit_mach" valueReference="8" description="Nozzle exit Mach number (below 1: no plume)" causality="input" variability="continuous" min="0" max="100" start="0"/>
    <Float64 name="lift_n" valueReference="9" description="Lift, normal to the free stream in the pitch plane, upward positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="drag_n" valueReference="10" description="Drag, along the free stream, rearward positive" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="aero_moment_nm" valueReference="11" description="Aerodynamic pitching moment about the centre of gravity, nose-up positive" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="lift_coefficient" valueReference="12" description="Lift coefficient on reference_area_m2" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="drag_coefficient" valueReference="13" description="Drag coefficient on reference_area_m2" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="moment_coefficient" valueReference="14" description="Pitching-moment coefficient about the cg on reference_area_m2 and reference_length_m" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="lift_to_drag" valueReference="15" description="Lift over drag" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="reference_area_m2" valueReference="16" description="Reference (planform) area of the delta with body" causality="parameter" variability="fixed" initial="exact" unit="m2" min="1" start="780"/>
    <Float64 name="reference_length_m" valueReference="17" description="Body length: reference length of Cm and of the Reynolds number" causality="parameter" variability="fixed" initial="exact" unit="m" min="1" start="65"/>
    <Float64 name="span_m" valueReference="18" description="Wing span (root chord 2 S / b ends at the base)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" start="30"/>
    <Float64 name="volume_m3" valueReference="19" description="Internal volume, for the supersonic thickness wave drag" causality="parameter" variability="fixed" initial="exact" unit="m3" min="0" start="2400"/>
    <Float64 name="wave_drag_factor" valueReference="20" description="Wave drag over the Sears-Haack body's" causality="parameter" variability="fixed" initial="exact" min="0.1" start="1.4"/>
    <Float64 name="wetted_area_ratio" valueReference="21" description="Wetted area over reference area" causality="parameter" variability="fixed" initial="exact" min="0.1" start="2.4"/>
    <Float64 name="friction_form_factor" valueReference="22" description="Form factor and excrescence allowance on skin friction" causality="parameter" variability="fixed" initial="exact" min="0.1" start="1.25"/>
    <Float64 name="base_area_m2" valueReference="23" description="Base area" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" start="15"/>
    <Float64 name="nose_radius_m" valueReference="24" description="Nose-cap radius" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.5"/>
    <Float64 name="ramp_angle_rad" valueReference="25" description="Forebody (inlet) compression-ramp angle" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0" max="0.6" start="0.10471975511965977"/>
    <Float64 name="ramp_area_fraction" valueReference="26" description="Fraction of the planform under the forebody ramp" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.3825"/>
    <Float64 name="nozzle_ramp_angle_rad" valueReference="27" description="External-nozzle ramp angle of the aft underbody" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0" max="0.6" start="0.2792526803190927"/>
    <Float64 name="nozzle_area_fraction" valueReference="28" description="Fraction of the planform under the external nozzle ramp" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.2769"/>
    <Float64 name="elevon_area_m2" valueReference="29" description="Total elevon area, both sides" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" start="60"/>
    <Float64 name="elevon_span_m" valueReference="30" description="Total elevon span, both sides (hinge line one chord ahead of the base)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="15"/>
    <Float64 name="elevon_chord_ratio" valueReference="31" description="Elevon chord over local wing chord (subsonic flap effectiveness)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.25"/>
    <Float64 name="jet_interference_factor" valueReference="32" description="Share of the plume boundary pressure felt on the nozzle ramp" causality="parameter" variability="fixed" initial="exact" min="0" start="0.5"/>
    <Float64 name="wall_temperature_max_k" valueReference="33" description="Highest wall temperature of the radiation-cooled skin" causality="parameter" variability="fixed" initial="exact" unit="K" min="1" start="1500"/>
    <Float64 name="cg_m" valueReference="34" description="Centre of gravity, aft of the nose" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="41.5"/>
    <Float64 name="drag_scale" valueReference="35" description="Factor on the drag and its coefficient (dispersion studies)" causality="parameter" variability="fixed" initial="exact" min="0.1" max="10" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9" dependencies="0 1 2 3 4 5 6 7 8"/>
    <Output valueReference="10" dependencies="0 1 2 3 4 5 6 7 8"/>
    <Output valueReference="11" dependencies="0 1 2 3 4 5 6 7 8"/>
    <Output valueReference="12" dependencies="0 2 3 4 5 6 7 8"/>
    <Output valueReference="13" dependencies="0 2 3 4 5 6 7 8"/>
    <Output valueReference="14" dependencies="0 2 3 4 5 6 7 8"/>
    <Output valueReference="15" dependencies="0 2 3 4 5 6 7 8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
  </ModelStructure>
</fmiModelDescription>
