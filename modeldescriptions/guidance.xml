<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="guidance" guid="{3b8e2f71-5c4d-4a9e-b1f6-7d2c9e0a4b58}" description="Spaceplane guidance from the runway to orbit: takeoff, rotation, climb, constant-dynamic-pressure acceleration, pull-up, PEG linear-tangent steering to a transfer orbit, coast and insertion, with a pitch PID blending elevon and reaction control" author="arcc-cosim" version="0.1.0" generationTool="arcc-cosim 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="guidance" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="K"><BaseUnit K="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="kg/s"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m2/rad"><BaseUnit m="2" rad="-1"/></Unit>
    <Unit name="m3/rad"><BaseUnit m="3" rad="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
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
  <DefaultExperiment startTime="0" stopTime="3000" stepSize="0.1"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="target_periapsis_altitude_m" valueReference="0" description="Target periapsis altitude above the equatorial radius (80..2000 km, not above the apoapsis)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="100000"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="target_apoapsis_altitude_m" valueReference="1" description="Target apoapsis altitude above the equatorial radius" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="400000"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="target_inclination_rad" valueReference="2" description="Target inclination; reached by the runway heading (no out-of-plane steering), so it must not be below |launch_latitude_rad|" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.5305800926062761"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="launch_latitude_rad" valueReference="3" description="Geodetic latitude of the runway (as in vehicle_dynamics)" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.5305800926062761"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="burnout_altitude_m" valueReference="4" description="Altitude of the ascent burn's cutoff, the transfer orbit's periapsis (60 km .. target periapsis)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="100000"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="transfer_apoapsis_bias_m" valueReference="5" description="Transfer orbit apoapsis above the target apoapsis; the insertion starts at the target radius" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="20000"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="climb_dynamic_pressure_pa" valueReference="6" description="Dynamic pressure held in the constant-q acceleration" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="50000"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="max_dynamic_pressure_pa" valueReference="7" description="Largest dynamic pressure; thrust is bled above it" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="60000"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="rotation_speed_m_s" valueReference="8" description="Runway speed at which the rotation starts" causality="parameter" variability="fixed" initial="exact"><Real unit="m/s" start="120"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="rotation_pitch_rad" valueReference="9" description="Pitch held in the rotation" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.17453292519943295"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="climb_flight_path_angle_rad" valueReference="10" description="Flight-path angle of the climb-out" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.20943951023931956"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="transition_mach" valueReference="11" description="Mach number that ends the constant-q acceleration" causality="parameter" variability="fixed" initial="exact"><Real start="6"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="transition_altitude_m" valueReference="12" description="Altitude that ends the constant-q acceleration (whichever comes first)" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="40000"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="transition_air_flow_kg_s" valueReference="13" description="Engine criterion: transition when the air flow falls below this after exceeding it (0: off)" causality="parameter" variability="fixed" initial="exact"><Real unit="kg/s" start="0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="flight_path_gain_1_s" valueReference="14" description="Flight-path loop gain, d(gamma)/dt = k (gamma_cmd - gamma)" causality="parameter" variability="fixed" initial="exact"><Real unit="1/s" start="0.5"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="q_time_constant_s" valueReference="15" description="Time constant of the dynamic-pressure loop" causality="parameter" variability="fixed" initial="exact"><Real unit="s" start="4"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="q_integral_gain_1_s2" valueReference="16" description="Integral gain of the dynamic-pressure loop" causality="parameter" variability="fixed" initial="exact"><Real unit="1/s2" start="0.02"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="max_q_flight_path_angle_rad" valueReference="17" description="Steepest flight-path angle the constant-q law asks for" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.7853981633974483"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="q_throttle_gain" valueReference="18" description="Throttle reduction per unit relative dynamic-pressure excess" causality="parameter" variability="fixed" initial="exact"><Real start="30"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="pullup_flight_path_angle_rad" valueReference="19" description="Flight-path angle that ends the pull-up" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.2617993877991494"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="max_alpha_rad" valueReference="20" description="Largest angle of attack commanded in the air" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.17453292519943295"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="max_normal_load_factor" valueReference="21" description="Largest normal load factor (g) of the lift plus the engine normal force thrust_normal_n" causality="parameter" variability="fixed" initial="exact"><Real start="2.5"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="max_axial_load_factor" valueReference="22" description="Largest axial acceleration in rocket flight (g), by throttling" causality="parameter" variability="fixed" initial="exact"><Real start="4"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="lift_slope_area_m2_rad" valueReference="23" description="Guidance lift model: reference area times lift-curve slope" causality="parameter" variability="fixed" initial="exact"><Real unit="m2/rad" start="1750"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="elevon_moment_m3_rad" valueReference="24" description="Elevon moment per dynamic pressure per radian, S c Cm_delta (its sign sets the elevon convention)" causality="parameter" variability="fixed" initial="exact"><Real unit="m3/rad" start="-21000"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="max_elevon_rad" valueReference="25" description="Largest elevon deflection" causality="parameter" variability="fixed" initial="exact"><Real unit="rad" start="0.3490658503988659"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="max_control_moment_nm" valueReference="26" description="Largest reaction-control pitching moment" causality="parameter" variability="fixed" initial="exact"><Real unit="N.m" start="5000000"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="blend_low_dynamic_pressure_pa" valueReference="27" description="Below this dynamic pressure only reaction control is used" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="500"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="blend_high_dynamic_pressure_pa" valueReference="28" description="Above this dynamic pressure only the elevon is used" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="5000"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="pitch_inertia_kg_m2" valueReference="29" description="Pitch moment of inertia the controller assumes" causality="parameter" variability="fixed" initial="exact"><Real unit="kg.m2" start="80000000"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="pitch_natural_frequency_rad_s" valueReference="30" description="Natural frequency of the pitch loop" causality="parameter" variability="fixed" initial="exact"><Real unit="rad/s" start="1.5"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="pitch_damping_ratio" valueReference="31" description="Damping ratio of the pitch loop" causality="parameter" variability="fixed" initial="exact"><Real start="0.9"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="pitch_integral_rate_1_s" valueReference="32" description="Integral gain of the pitch loop relative to the proportional one" causality="parameter" variability="fixed" initial="exact"><Real unit="1/s" start="0.3"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="max_integral_rad_s2" valueReference="33" description="Anti-windup clamp of the pitch integral (angular acceleration)" causality="parameter" variability="fixed" initial="exact"><Real unit="rad/s2" start="0.05"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="design_mixture_ratio" valueReference="34" description="Rocket mixture ratio (O/F) commanded" causality="parameter" variability="fixed" initial="exact"><Real start="6"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="insertion_throttle" valueReference="35" description="Throttle of the orbit insertion burn" causality="parameter" variability="fixed" initial="exact"><Real start="0.1"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="altitude_m" valueReference="36" description="Geodetic altitude" causality="input" variability="continuous"><Real unit="m" min="-10000000" max="10000000000" start="0"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="speed_m_s" valueReference="37" description="Earth-relative speed" causality="input" variability="continuous"><Real unit="m/s" min="0" max="100000" start="0"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="flight_path_angle_rad" valueReference="38" description="Flight-path angle" causality="input" variability="continuous"><Real unit="rad" min="-3.141592653589793" max="3.141592653589793" start="0"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="pitch_rad" valueReference="39" description="Pitch above the local horizontal" causality="input" variability="continuous"><Real unit="rad" start="0"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="pitch_rate_rad_s" valueReference="40" description="Inertial pitch rate" causality="input" variability="continuous"><Real unit="rad/s" min="-100" max="100" start="0"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="mach" valueReference="41" description="Mach number" causality="input" variability="continuous"><Real min="0" max="40" start="0"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="dynamic_pressure_pa" valueReference="42" description="Dynamic pressure" causality="input" variability="continuous"><Real unit="Pa" min="0" max="10000000" start="0"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="ambient_temperature_k" valueReference="43" description="Ambient temperature (density scale height)" causality="input" variability="continuous"><Real unit="K" min="0" max="10000" start="288.15"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="mass_kg" valueReference="44" description="Vehicle mass" causality="input" variability="continuous"><Real unit="kg" min="0" max="100000000" start="350000"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="position_eci_x_m" valueReference="45" description="ECI position x" causality="input" variability="continuous"><Real unit="m" min="-10000000000" max="10000000000" start="0"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="position_eci_y_m" valueReference="46" description="ECI position y" causality="input" variability="continuous"><Real unit="m" min="-10000000000" max="10000000000" start="0"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="position_eci_z_m" valueReference="47" description="ECI position z" causality="input" variability="continuous"><Real unit="m" min="-10000000000" max="10000000000" start="0"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="velocity_eci_x_m_s" valueReference="48" description="ECI velocity x" causality="input" variability="continuous"><Real unit="m/s" min="-100000" max="100000" start="0"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="velocity_eci_y_m_s" valueReference="49" description="ECI velocity y" causality="input" variability="continuous"><Real unit="m/s" min="-100000" max="100000" start="0"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="velocity_eci_z_m_s" valueReference="50" description="ECI velocity z" causality="input" variability="continuous"><Real unit="m/s" min="-100000" max="100000" start="0"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="on_ground" valueReference="51" description="Rolling on the runway" causality="input" variability="discrete"><Boolean start="true"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="specific_impulse_s" valueReference="52" description="Engine specific impulse" causality="input" variability="continuous"><Real unit="s" min="0" max="100000" start="0"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="thrust_axial_n" valueReference="53" description="Engine thrust along body x" causality="input" variability="continuous"><Real unit="N" min="-1000000000" max="1000000000" start="0"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="air_flow_kg_s" valueReference="54" description="Engine air mass flow" causality="input" variability="continuous"><Real unit="kg/s" min="0" max="1000000" start="0"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="throttle" valueReference="55" description="Engine throttle 0..1" causality="output" variability="discrete" initial="calculated"><Real/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="mixture_ratio" valueReference="56" description="Rocket mixture ratio (O/F)" causality="output" variability="discrete" initial="calculated"><Real/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="elevon_rad" valueReference="57" description="Elevon deflection (sign as elevon_moment_m3_rad)" causality="output" variability="discrete" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="control_moment_nm" valueReference="58" description="Reaction-control pitching moment, nose-up positive" causality="output" variability="discrete" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="pitch_command_rad" valueReference="59" description="Pitch the attitude loop tracks" causality="output" variability="discrete" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="phase" valueReference="60" description="Flight phase: 0 takeoff roll, 1 rotation, 2 climb, 3 constant-q, 4 transition, 5 rocket ascent, 6 coast, 7 insertion, 8 done" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="mission_complete" valueReference="61" description="The target orbit is reached" causality="output" variability="discrete" initial="calculated"><Boolean/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="airbreathing_equivalence_ratio" valueReference="62" description="Equivalence ratio of the duct air with all the engine's hydrogen at full throttle (the duct_equivalence_ratio output is this times the throttle)" causality="parameter" variability="fixed" initial="exact"><Real min="0" max="4" start="1"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="airbreathing_rocket_throttle" valueReference="63" description="Factor on the rockets' throttle in the constant-q climb and transition from airbreathing_rocket_mach on (the duct fuel keeps the full command)" causality="parameter" variability="fixed" initial="exact"><Real min="1e-6" max="1" start="1"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="airbreathing_rocket_mach" valueReference="64" description="Mach number from which airbreathing_rocket_throttle applies" causality="parameter" variability="fixed" initial="exact"><Real min="0" start="3"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="thrust_normal_n" valueReference="65" description="Engine force along body z, upward (an ARCC's nozzle ramp), counted with the lift by the flight-path law" causality="input" variability="continuous"><Real unit="N" min="-1000000000" max="1000000000" start="0"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="duct_equivalence_ratio" valueReference="66" description="Overall equivalence ratio of the engine's duct air with all its hydrogen: airbreathing_equivalence_ratio times the throttle (ARCC engines; a pure rocket ignores it)" causality="output" variability="discrete" initial="calculated"><Real/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="min_throttle" valueReference="67" description="The engine's lowest running throttle (connect from the engine's min_throttle; start: the default engines' 10/100 bar); no throttle command falls inside (0, min_throttle)" causality="input" variability="discrete"><Real min="0" max="0.999" start="0.1"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="periapsis_altitude_m" valueReference="68" description="Osculating periapsis altitude above the equatorial radius (from vehicle_dynamics)" causality="input" variability="continuous"><Real unit="m" min="-10000000000" max="10000000000" start="0"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="j2_periapsis_altitude_m" valueReference="69" description="Lowest altitude over one J2 revolution (from vehicle_dynamics): the target periapsis means this; the insertion aims the osculating periapsis higher by periapsis_altitude_m - j2_periapsis_altitude_m" causality="input" variability="continuous"><Real unit="m" min="-10000000000" max="10000000000" start="0"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="transonic_dynamic_pressure_pa" valueReference="70" description="Dynamic pressure the constant-q law holds up to transonic_end_mach (the transonic drag rise is crossed at it)" causality="parameter" variability="fixed" initial="exact"><Real unit="Pa" start="50000"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="transonic_end_mach" valueReference="71" description="Mach number up to which transonic_dynamic_pressure_pa is held" causality="parameter" variability="fixed" initial="exact"><Real min="0" start="1.2"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="climb_q_mach" valueReference="72" description="Mach number from which climb_dynamic_pressure_pa is held (the target rises linearly in Mach from transonic_end_mach)" causality="parameter" variability="fixed" initial="exact"><Real start="2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="67" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="67"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
