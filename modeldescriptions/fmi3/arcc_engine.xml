<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="arcc_engine" instantiationToken="{8a41c6d2-93b7-4e05-b1f8-2d6e7c90a4b3}" description="The ARCC engine: LO2/LH2 strut rockets in a constant-area underbody duct as ejector, ram, scram and rocket, on one fixed geometry" author="arcc-cosim" version="0.1.0" generationTool="arcc-cosim 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="arcc_engine" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="K"><BaseUnit K="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="kg/s"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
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
    <Float64 name="time" valueReference="65" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="ramp_angle_rad" valueReference="0" description="Forebody compression-ramp angle" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0" max="0.5" start="0.10471975511965977"/>
    <Float64 name="ramp_length_m" valueReference="1" description="Forebody ramp length, nose to inlet lip" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="25"/>
    <Float64 name="capture_width_m" valueReference="2" description="Capture (duct) width b" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="12"/>
    <Float64 name="capture_height_m" valueReference="3" description="Capture (duct) height h; A1 = b h, the duct's constant area" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="1.5"/>
    <Int32 name="strut_count" valueReference="4" description="Number of struts, one rocket engine each" causality="parameter" variability="fixed" initial="exact" min="1" max="64" start="8"/>
    <Float64 name="strut_blockage_m2" valueReference="5" description="Strut frontal area besides the rocket exits, all struts" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" start="1"/>
    <Float64 name="strut_drag_coefficient" valueReference="6" description="Strut drag coefficient on its frontal area and the station-1 dynamic pressure" causality="parameter" variability="fixed" initial="exact" min="0" start="0.1"/>
    <Float64 name="rocket_throat_area_m2" valueReference="7" description="Throat area of one rocket engine" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" start="0.035"/>
    <Float64 name="rocket_expansion_ratio" valueReference="8" description="Rocket nozzle area ratio Ae/A*" causality="parameter" variability="fixed" initial="exact" min="1" max="400" start="10"/>
    <Float64 name="chamber_pressure_max_pa" valueReference="9" description="Chamber pressure at full throttle" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="100000" max="30000000" start="10000000"/>
    <Float64 name="chamber_pressure_min_pa" valueReference="10" description="Lowest running chamber pressure" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="30000000" start="1000000"/>
    <Float64 name="mixing_length_m" valueReference="11" description="Mixing length, stations 3 to 4" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="6"/>
    <Float64 name="combustor_length_m" valueReference="12" description="Combustor length, stations 4 to 5" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="10"/>
    <Float64 name="nozzle_ramp_angle_rad" valueReference="13" description="External-nozzle ramp angle of the aft underbody" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0" max="0.35" start="0.2792526803190927"/>
    <Float64 name="nozzle_ramp_length_m" valueReference="14" description="External-nozzle ramp length" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="18"/>
    <Float64 name="nozzle_ramp_start_aft_of_cg_m" valueReference="15" description="Start of the external-nozzle ramp aft of the centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="m" start="5.5"/>
    <Float64 name="thrust_offset_m" valueReference="16" description="Thrust line below the c.g. (nose-up moment for positive thrust)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="wall_roughness_m" valueReference="17" description="Equivalent sand roughness of the duct walls" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="2e-5"/>
    <Float64 name="wall_temperature_k" valueReference="18" description="Duct wall temperature" causality="parameter" variability="fixed" initial="exact" unit="K" min="0" start="1000"/>
    <Float64 name="heat_release_shape" valueReference="19" description="Heat-release shape theta of the burner's mixing efficiency theta x/(1 + (theta - 1) x), x the fraction of the burner length" causality="parameter" variability="fixed" initial="exact" min="1" max="10" start="5"/>
    <Float64 name="inlet_subsonic_recovery" valueReference="20" description="Total-pressure recovery of the subsonic inlet" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.97"/>
    <Float64 name="airbreathing_q_min_pa" valueReference="21" description="In supersonic flight below this dynamic pressure the duct takes no air" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" start="1000"/>
    <Float64 name="mach" valueReference="22" description="Flight Mach number" causality="input" variability="continuous" min="0" max="40" start="0"/>
    <Float64 name="ambient_pressure_pa" valueReference="23" description="Ambient pressure" causality="input" variability="continuous" unit="Pa" min="0" max="10000000" start="101325"/>
    <Float64 name="ambient_temperature_k" valueReference="24" description="Ambient temperature" causality="input" variability="continuous" unit="K" min="100" max="3000" start="288.15"/>
    <Float64 name="alpha_rad" valueReference="25" description="Angle of attack (beyond 0.7 rad the duct is taken to be closed: the rockets fire alone)" causality="input" variability="continuous" unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="throttle" valueReference="26" description="Throttle: chamber pressure over its maximum (0 = off)" causality="input" variability="continuous" min="0" max="1" start="0"/>
    <Float64 name="mixture_ratio" valueReference="27" description="Rocket oxidizer-to-fuel mass ratio O/F" causality="input" variability="continuous" min="3" max="8" start="6"/>
    <Float64 name="duct_equivalence_ratio" valueReference="28" description="Overall equivalence ratio of the air with all the hydrogen (rocket excess plus duct fuel, which is injected up to it)" causality="input" variability="continuous" min="0" max="4" start="1"/>
    <Boolean name="propellant_exhausted" valueReference="29" description="The tanks are empty (from vehicle_dynamics): the engine gives nothing" causality="input" variability="discrete" start="false"/>
    <Float64 name="thrust_axial_n" valueReference="30" description="Thrust along body x (stream thrust of the internal flow from station 1 to the end of the expansion)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="thrust_normal_n" valueReference="31" description="Force along body z: the external-nozzle ramp pressure, upward" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="thrust_moment_nm" valueReference="32" description="Engine pitching moment about the c.g., nose-up positive" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="propellant_flow_kg_s" valueReference="33" description="All propellant: LOX, rocket LH2, duct LH2 and coolant" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="lox_flow_kg_s" valueReference="34" description="Liquid oxygen flow" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="lh2_flow_kg_s" valueReference="35" description="Liquid hydrogen flow: rockets, duct injection and transpiration coolant" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="air_flow_kg_s" valueReference="36" description="Air through the duct" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="specific_impulse_s" valueReference="37" description="Specific impulse on all propellant (0 when off)" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="thrust_augmentation" valueReference="38" description="Thrust over the same rockets' thrust alone at the same ambient pressure" causality="output" variability="continuous" initial="calculated"/>
    <Int32 name="operating_phase" valueReference="39" description="0 ejector, 1 ram, 2 scram, 3 rocket" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="chamber_pressure_pa" valueReference="40" description="Rocket chamber pressure (0 when off)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="nozzle_exit_pressure_ratio" valueReference="41" description="Exit pressure of the expansion over ambient (capped at 1e6; 0 when off)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="nozzle_exit_mach" valueReference="42" description="Mach number at the end of the expansion (0 when off)" causality="output" variability="continuous" initial="calculated"/>
    <Boolean name="nozzle_separated" valueReference="43" description="The rocket-phase jet has separated from the duct and ramp it cannot fill (false while the duct breathes)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="station_1_pressure_pa" valueReference="44" description="Static pressure at station 1 (inlet, air)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="station_1_temperature_k" valueReference="45" description="Static temperature at station 1 (inlet, air)" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="station_1_mach" valueReference="46" description="Mach number at station 1 (inlet, air)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="station_2_pressure_pa" valueReference="47" description="Static pressure at station 2 (rocket exit)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="station_2_temperature_k" valueReference="48" description="Static temperature at station 2 (rocket exit)" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="station_2_mach" valueReference="49" description="Mach number at station 2 (rocket exit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="station_3_pressure_pa" valueReference="50" description="Static pressure at station 3 (start of mixing, air side)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="station_3_temperature_k" valueReference="51" description="Static temperature at station 3 (start of mixing, air side)" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="station_3_mach" valueReference="52" description="Mach number at station 3 (start of mixing, air side)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="station_4_pressure_pa" valueReference="53" description="Static pressure at station 4 (start of burning)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="station_4_temperature_k" valueReference="54" description="Static temperature at station 4 (start of burning)" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="station_4_mach" valueReference="55" description="Mach number at station 4 (start of burning)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="station_5_pressure_pa" valueReference="56" description="Static pressure at station 5 (burner exit)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="station_5_temperature_k" valueReference="57" description="Static temperature at station 5 (burner exit)" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="station_5_mach" valueReference="58" description="Mach number at station 5 (burner exit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="station_e_pressure_pa" valueReference="59" description="Static pressure at station e (end of the external expansion)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="station_e_temperature_k" valueReference="60" description="Static temperature at station e (end of the external expansion)" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="station_e_mach" valueReference="61" description="Mach number at station e (end of the external expansion)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="thrust_scale" valueReference="62" description="Factor on the thrust, forces and moment (dispersion studies; the flows follow thrust over Isp)" causality="parameter" variability="fixed" initial="exact" min="0.5" max="2" start="1"/>
    <Float64 name="isp_scale" valueReference="63" description="Factor on the specific impulse (dispersion studies: the propellant flows are divided by it)" causality="parameter" variability="fixed" initial="exact" min="0.5" max="2" start="1"/>
    <Float64 name="min_throttle" valueReference="64" description="Lowest running throttle, chamber_pressure_min_pa / chamber_pressure_max_pa: a throttle in (0, min_throttle) runs at min_throttle (docs/interfaces.md, throttle floor)" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="31" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="32" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="33" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="34" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="35" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="36" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="37" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="38" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="39" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="40" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="41" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="42" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="43" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="44" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="45" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="46" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="47" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="48" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="49" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="50" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="51" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="52" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="53" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="54" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="55" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="56" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="57" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="58" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="59" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="60" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="61" dependencies="22 23 24 25 26 27 28 29"/>
    <Output valueReference="64" dependencies=""/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="64"/>
  </ModelStructure>
</fmiModelDescription>
