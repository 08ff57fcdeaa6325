<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="arcc_engine" guid="{8a41c6d2-93b7-4e05-b1f8-2d6e7c90a4b3}" description="The ARCC engine: LO2/LH2 strut rockets in a constant-area underbody duct as ejector, ram, scram and rocket, on one fixed geometry" author="arcc-cosim" version="0.1.0" generationTool="arcc-cosim 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="arcc_engine" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.1"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="ramp_angle_rad" valueReference="0" description="Forebody compression-ramp angle" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" min="0" max="0.5" start="0.10471975511965977"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="ramp_length_m" valueReference="1" description="Forebody ramp length, nose to inlet lip" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="25"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="capture_width_m" valueReference="2" description="Capture (duct) width b" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="12"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="capture_height_m" valueReference="3" description="Capture (duct) height h; A1 = b h, the duct's constant area" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="1.5"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="strut_count" valueReference="4" description="Number of struts, one rocket engine each" causality="parameter" variability="fixed" initial="exact"><Integer min="1" max="64" start="8"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="strut_blockage_m2" valueReference="5" description="Strut frontal area besides the rocket exits, all struts" causality="parameter" variability="fixed" initial="exact"><Real unit="m2" min="0" start="1"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="strut_drag_coefficient" valueReference="6" description="Strut drag coefficient on its frontal area and the station-1 dynamic pressure" causality="parameter" variability="fixed" initial="exact"><Real min="0" start="0.1"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="rocket_throat_area_m2" valueReference="7" description="Throat area of one rocket engine" causality="parameter" variability="fixed" initial="exact"><Real unit="m2" min="0" start="0.035"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="rocket_expansion_ratio" valueReference="8" description="Rocket nozzle area ratio Ae/A*" causality="parameter" variability="fixed" initial="exact"><Real min="1" max="400" start="10"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="chamber_pressure_max_pa" valueReference="9" description="Chamber pressure at full throttle" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" min="100000" max="30000000" start="10000000"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="chamber_pressure_min_pa" valueReference="10" description="Lowest running chamber pressure" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" min="0" max="30000000" start="1000000"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="mixing_length_m" valueReference="11" description="Mixing length, stations 3 to 4" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="6"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="combustor_length_m" valueReference="12" description="Combustor length, stations 4 to 5" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="10"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="nozzle_ramp_angle_rad" valueReference="13" description="External-nozzle ramp angle of the aft underbody" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" min="0" max="0.35" start="0.2792526803190927"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="nozzle_ramp_length_m" valueReference="14" description="External-nozzle ramp length" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="18"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="nozzle_ramp_start_aft_of_cg_m" valueReference="15" description="Start of the external-nozzle ramp aft of the centre of gravity" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="5.5"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="thrust_offset_m" valueReference="16" description="Thrust line below the c.g. (nose-up moment for positive thrust)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="wall_roughness_m" valueReference="17" description="Equivalent sand roughness of the duct walls" causality="parameter" variability="fixed" initial="exact"><Real unit="m" min="0" start="2e-5"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="wall_temperature_k" valueReference="18" description="Duct wall temperature" causality="parameter" variability="fixed" initial="exact"><Real unit="K" min="0" start="1000"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="heat_release_shape" valueReference="19" description="Heat-release shape theta of the burner's mixing efficiency theta x/(1 + (theta - 1) x), x the fraction of the burner length" causality="parameter" variability="fixed" initial="exact"><Real min="1" max="10" start="5"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="inlet_subsonic_recovery" valueReference="20" description="Total-pressure recovery of the subsonic inlet" causality="parameter" variability="fixed" initial="exact"><Real min="0" max="1" start="0.97"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="airbreathing_q_min_pa" valueReference="21" description="In supersonic flight below this dynamic pressure the duct takes no air" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" min="0" start="1000"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="mach" valueReference="22" description="Flight Mach number" causality="input" variability="continuous"><Real min="0" max="40" start="0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="ambient_pressure_pa" valueReference="23" description="Ambient pressure" causality="input" variability="continuous"><Real unit="Pa" min="0" max="10000000" start="101325"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="ambient_temperature_k" valueReference="24" description="Ambient temperature" causality="input" variability="continuous"><Real unit="K" min="100" max="3000" start="288.15"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="alpha_rad" valueReference="25" description="Angle of attack (beyond 0.7 rad the duct is taken to be closed: the rockets fire alone)" causality="input" variability="continuous"><Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="throttle" valueReference="26" description="Throttle: chamber pressure over its maximum (0 = off)" causality="input" variability="continuous"><Real min="0" max="1" start="0"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="mixture_ratio" valueReference="27" description="Rocket oxidizer-to-fuel mass ratio O/F" causality="input" variability="continuous"><Real min="3" max="8" start="6"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="duct_equivalence_ratio" valueReference="28" description="Overall equivalence ratio of the air with all the hydrogen (rocket excess plus duct fuel, which is injected up to it)" causality="input" variability="continuous"><Real min="0" max="4" start="1"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="propellant_exhausted" valueReference="29" description="The tanks are empty (from vehicle_dynamics): the engine gives nothing" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="thrust_axial_n" valueReference="30" description="Thrust along body x (stream thrust of the internal flow from station 1 to the end of the expansion)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="thrust_normal_n" valueReference="31" description="Force along body z: the external-nozzle ramp pressure, upward" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="thrust_moment_nm" valueReference="32" description="Engine pitching moment about the c.g., nose-up positive" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="propellant_flow_kg_s" valueReference="33" description="All propellant: LOX, rocket LH2, duct LH2 and coolant" causality="output" variability="continuous" initial="calculated"><Real unit="kg/s"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="lox_flow_kg_s" valueReference="34" description="Liquid oxygen flow" causality="output" variability="continuous" initial="calculated"><Real unit="kg/s"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="lh2_flow_kg_s" valueReference="35" description="Liquid hydrogen flow: rockets, duct injection and transpiration coolant" causality="output" variability="continuous" initial="calculated"><Real unit="kg/s"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="air_flow_kg_s" valueReference="36" description="Air through the duct" causality="output" variability="continuous" initial="calculated"><Real unit="kg/s"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="specific_impulse_s" valueReference="37" description="Specific impulse on all propellant (0 when off)" causality="output" variability="continuous" initial="calculated"><Real unit="s"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="thrust_augmentation" valueReference="38" description="Thrust over the same rockets' thrust alone at the same ambient pressure" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="operating_phase" valueReference="39" description="0 ejector, 1 ram, 2 scram, 3 rocket" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="chamber_pressure_pa" valueReference="40" description="Rocket chamber pressure (0 when off)" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="nozzle_exit_pressure_ratio" valueReference="41" description="Exit pressure of the expansion over ambient (capped at 1e6; 0 when off)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="nozzle_exit_mach" valueReference="42" description="Mach number at the end of the expansion (0 when off)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="nozzle_separated" valueReference="43" description="The rocket-phase jet has separated from the duct and ramp it cannot fill (false while the duct breathes)" causality="output" variability="discrete" initial="calculated"><Boolean/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="station_1_pressure_pa" valueReference="44" description="Static pressure at station 1 (inlet, air)" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="station_1_temperature_k" valueReference="45" description="Static temperature at station 1 (inlet, air)" causality="output" variability="continuous" initial="calculated"><Real unit="K"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="station_1_mach" valueReference="46" description="Mach number at station 1 (inlet, air)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="station_2_pressure_pa" valueReference="47" description="Static pressure at station 2 (rocket exit)" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="station_2_temperature_k" valueReference="48" description="Static temperature at station 2 (rocket exit)" causality="output" variability="continuous" initial="calculated"><Real unit="K"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="station_2_mach" valueReference="49" description="Mach number at station 2 (rocket exit)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="station_3_pressure_pa" valueReference="50" description="Static pressure at station 3 (start of mixing, air side)" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="station_3_temperature_k" valueReference="51" description="Static temperature at station 3 (start of mixing, air side)" causality="output" variability="continuous" initial="calculated"><Real unit="K"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="station_3_mach" valueReference="52" description="Mach number at station 3 (start of mixing, air side)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="station_4_pressure_pa" valueReference="53" description="Static pressure at station 4 (start of burning)" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="station_4_temperature_k" valueReference="54" description="Static temperature at station 4 (start of burning)" causality="output" variability="continuous" initial="calculated"><Real unit="K"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="station_4_mach" valueReference="55" description="Mach number at station 4 (start of burning)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="station_5_pressure_pa" valueReference="56" description="Static pressure at station 5 (burner exit)" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="station_5_temperature_k" valueReference="57" description="Static temperature at station 5 (burner exit)" causality="output" variability="continuous" initial="calculated"><Real unit="K"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="station_5_mach" valueReference="58" description="Mach number at station 5 (burner exit)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="station_e_pressure_pa" valueReference="59" description="Static pressure at station e (end of the external expansion)" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="station_e_temperature_k" valueReference="60" description="Static temperature at station e (end of the external expansion)" causality="output" variability="continuous" initial="calculated"><Real unit="K"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="station_e_mach" valueReference="61" description="Mach number at station e (end of the external expansion)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="thrust_scale" valueReference="62" description="Factor on the thrust, forces and moment (dispersion studies; the flows follow thrust over Isp)" causality="parameter" variability="fixed" initial="exact"><Real min="0.5" max="2" start="1"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="isp_scale" valueReference="63" description="Factor on the specific impulse (dispersion studies: the propellant flows are divided by it)" causality="parameter" variability="fixed" initial="exact"><Real min="0.5" max="2" start="1"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="min_throttle" valueReference="64" description="Lowest running throttle, chamber_pressure_min_pa / chamber_pressure_max_pa: a throttle in (0, min_throttle) runs at min_throttle (docs/interfaces.md, throttle floor)" causality="output" variability="discrete" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="31" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="32" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="33" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="34" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="35" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="36" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="37" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="38" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="39" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="40" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="41" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="42" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="43" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="44" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="45" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="46" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="47" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="48" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="49" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="50" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="51" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="52" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="53" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="54" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="55" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="56" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="57" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="58" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="59" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="60" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="61" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="62" dependencies="23 24 25 26 27 28 29 30"/>
      <Unknown index="65" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="65"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
