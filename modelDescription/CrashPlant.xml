<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CrashPlant" guid="{32366a14-1eb5-7a58-20b2-cec087d93402}" description="6-DOF vehicle crash plant (Elkady &amp; Elmarakbi 2012): rails, suspension, tyres, full and offset frontal impact" author="vdcs_crash developers" version="1.0" generationTool="vdcs_crash 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CrashPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always reported, whatever the settings)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always reported, whatever the settings)"/>
    <Category name="logCalls" description="Every call of an fmi2 function, with its arguments"/>
    <Category name="logAll" description="Enables every category"/>
    <Category name="logEvents" description="Located switching events (contact, rail release, lift-off ...)"/>
    <Category name="logWarnings" description="Inputs outside their documented range"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3.5" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="brake_torque_fR" valueReference="0" description="Brake torque magnitude fR (&gt;= 0, applied against the spin)" causality="input" variability="continuous">
      <Real unit="N.m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_fL" valueReference="1" description="Brake torque magnitude fL" causality="input" variability="continuous">
      <Real unit="N.m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_rR" valueReference="2" description="Brake torque magnitude rR" causality="input" variability="continuous">
      <Real unit="N.m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_rL" valueReference="3" description="Brake torque magnitude rL" causality="input" variability="continuous">
      <Real unit="N.m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="as_force_fR" valueReference="4" description="Active suspension force fR, positive pushes the body up" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="as_force_fL" valueReference="5" description="Active suspension force fL" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="as_force_rR" valueReference="6" description="Active suspension force rR" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="as_force_rL" valueReference="7" description="Active suspension force rL" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="8" description="Initial speed at t = 0 (the VDCS trigger)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="19.444444444444443" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="d0" valueReference="9" description="Initial gap between bumper face and barrier at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="29.166666666666664" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="10" description="Vehicle mass (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1200" min="1" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy" valueReference="11" description="Pitch inertia about the CG (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1490" min="0.001" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx" valueReference="12" description="Roll inertia about the CG (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="350" min="0.001" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="Izz" valueReference="13" description="Yaw inertia (Table 1): about the point of impact in the paper formulation (as the paper defines it), about the CG in the rigid body (whose edge constraint adds m d^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1750" min="0.001" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="Izzb" valueReference="14" description="Yaw inertia of the rotating bumper part about the impact point (Table 1)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="40" min="1e-6" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="ks_f" valueReference="15" description="Suspension stiffness per front corner (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="18250" min="1" max="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="ks_r" valueReference="16" description="Suspension stiffness per rear corner (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="13750" min="1" max="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="c_f" valueReference="17" description="Suspension damping per front corner (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="500" min="0" max="100000000"/>
    </ScalarVariable>
    <ScalarVariable name="c_r" valueReference="18" description="Suspension damping per rear corner (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="425" min="0" max="100000000"/>
    </ScalarVariable>
    <ScalarVariable name="lf" valueReference="19" description="CG to front axle (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.185" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="lr" valueReference="20" description="CG to rear axle (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.58" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="21" description="CG height above the ground (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.452" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="la" valueReference="22" description="Rail length (Table 1; crush beyond it intrudes the compartment)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.2" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="lb" valueReference="23" description="Bumper face to front wheel centre (Table 1); braking of a front wheel ends at this crush" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.85" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="bi" valueReference="24" description="CG to the left wheels (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.8" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="bo" valueReference="25" description="CG to the right wheels (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.8" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="e1" valueReference="26" description="Height of the upper rails' force line above the CG (calibrated)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1485" min="0" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="e2" valueReference="27" description="Depth of the lower rails' force line below the CG (calibrated)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3266" min="0" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="rail_x" valueReference="28" description="Rail attachment (centre of rotation of the force line) ahead of the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.185" min="0" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="rail_reload_gap" valueReference="29" description="Extra deformation beyond the previous maximum before an unloaded rail reloads" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.001" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="mu_o" valueReference="30" description="Peak tyre friction coefficient of the mu-slip curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1" min="1e-6" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_o" valueReference="31" description="Slip at the peak of the mu-slip curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.22" min="1e-6" max="0.99"/>
    </ScalarVariable>
    <ScalarVariable name="mu_lat" valueReference="32" description="Lateral tyre friction coefficient (offset); the lateral force gets what the friction circle leaves after the longitudinal force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.93" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="v_lat_eps" valueReference="33" description="Lateral sliding speed of the friction smoothing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.34" min="1e-9" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rw" valueReference="34" description="Wheel radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="Iw" valueReference="35" description="Wheel spin inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1" min="1e-6" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="slip_v_eps" valueReference="36" description="Floor of the slip denominator (v -&gt; 0 guard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="1" min="1e-9" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="brake_omega_eps" valueReference="37" description="Wheel speed scale of the brake torque reversal smoothing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1" min="1e-9" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="susp_stop" valueReference="38" description="Suspension compression at which the hard bump stop engages" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1" min="0.0001" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="k_stop" valueReference="39" description="Bump stop stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1000000" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="ai" valueReference="40" description="Offset: impact point to the impacted rails' line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.39" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="ao" valueReference="41" description="Offset: impact point to the outer rails' line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.61" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="lo" valueReference="42" description="Offset: arm of the outer rails' load on the rotating bumper part" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.51" min="0.001" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="bumper_max_rot" valueReference="43" description="Offset: rotation of the bumper part relative to the body at which it tears off (the outer rails lose their load path)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.2" min="1e-6" max="1.57"/>
    </ScalarVariable>
    <ScalarVariable name="bumper_hinge_moment" valueReference="44" description="Offset: plastic bending moment of the bumper beam at the barrier edge" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="11400" min="0" max="100000000"/>
    </ScalarVariable>
    <ScalarVariable name="rtol" valueReference="45" description="Relative tolerance of the internal adaptive integrator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-14" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_k1" valueReference="46" description="Stiffness of stage 1 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 1)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="283800" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_k2" valueReference="47" description="Stiffness of stage 2 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="135500" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_k3" valueReference="48" description="Stiffness of stage 3 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="99600" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_k4" valueReference="49" description="Stiffness of stage 4 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 4)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="63200" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_k5" valueReference="50" description="Stiffness of stage 5 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 5)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="63200" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_k6" valueReference="51" description="Stiffness of stage 6 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 6)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="63200" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_d1" valueReference="52" description="Deformation at the end of stage 1 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0611" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_d2" valueReference="53" description="Deformation at the end of stage 2 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.2013" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_d3" valueReference="54" description="Deformation at the end of stage 3 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.7812" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_d4" valueReference="55" description="Deformation at the end of stage 4 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1.2812000000000001" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_d5" valueReference="56" description="Deformation at the end of stage 5 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1.7812000000000001" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_k1" valueReference="57" description="Stiffness of stage 1 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 1)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="499800" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_k2" valueReference="58" description="Stiffness of stage 2 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="178600" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_k3" valueReference="59" description="Stiffness of stage 3 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="55300" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_k4" valueReference="60" description="Stiffness of stage 4 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 4)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="19700" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_k5" valueReference="61" description="Stiffness of stage 5 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 5)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="19700" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_k6" valueReference="62" description="Stiffness of stage 6 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 6)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="19700" min="0" max="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_d1" valueReference="63" description="Deformation at the end of stage 1 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.0463" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_d2" valueReference="64" description="Deformation at the end of stage 2 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.4619" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_d3" valueReference="65" description="Deformation at the end of stage 3 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.6995" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_d4" valueReference="66" description="Deformation at the end of stage 4 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1.1995" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_d5" valueReference="67" description="Deformation at the end of stage 5 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1.6995" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="68" description="Longitudinal speed of the body, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_fR" valueReference="69" description="Wheel spin fR, positive rolling forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_fL" valueReference="70" description="Wheel spin fL, positive rolling forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_rR" valueReference="71" description="Wheel spin rR, positive rolling forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_rL" valueReference="72" description="Wheel spin rL, positive rolling forward" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="slip_fR" valueReference="73" description="Longitudinal slip fR, (v - omega rw)/max(|v|,|omega rw|,slip_v_eps)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slip_fL" valueReference="74" description="Longitudinal slip fL" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slip_rR" valueReference="75" description="Longitudinal slip rR" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slip_rL" valueReference="76" description="Longitudinal slip rL" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tyre_load_fR" valueReference="77" description="Tyre vertical load fR (0 when the wheel is in the air)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre_load_fL" valueReference="78" description="Tyre vertical load fL" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre_load_rR" valueReference="79" description="Tyre vertical load rR" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre_load_rL" valueReference="80" description="Tyre vertical load rL" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre_force_fR" valueReference="81" description="Tyre longitudinal force fR, positive braking (backwards on the car)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre_force_fL" valueReference="82" description="Tyre longitudinal force fL" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre_force_rR" valueReference="83" description="Tyre longitudinal force rR" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre_force_rL" valueReference="84" description="Tyre longitudinal force rL" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rail_crush_uR" valueReference="85" description="Deformation of the upper right rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rail_crush_uL" valueReference="86" description="Deformation of the upper left rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rail_crush_lR" valueReference="87" description="Deformation of the lower right rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rail_crush_lL" valueReference="88" description="Deformation of the lower left rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rail_force_uR" valueReference="89" description="Force of the upper right rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rail_force_uL" valueReference="90" description="Force of the upper left rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rail_force_lR" valueReference="91" description="Force of the lower right rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rail_force_lL" valueReference="92" description="Force of the lower left rail" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front_crush" valueReference="93" description="Crush of the front end: travel into the barrier since the first contact (full: CG line; offset: impacted rails' line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="intrusion" valueReference="94" description="Crush beyond the rail length la (compartment intrusion)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="accel_x" valueReference="95" description="Body longitudinal acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="decel_g" valueReference="96" description="Body longitudinal deceleration in g (positive decelerating)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="pitch" valueReference="97" description="Body pitch, positive nose down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="98" description="d(pitch)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_acc" valueReference="99" description="Pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="yaw" valueReference="100" description="Yaw about the impact point, positive nose left (offset only)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate" valueReference="101" description="d(yaw)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_acc" valueReference="102" description="Yaw acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="roll" valueReference="103" description="Roll, positive right side down (offset only)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate" valueReference="104" description="d(roll)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="bumper_rotation" valueReference="105" description="Rotation of the bumper part beyond the barrier edge (offset only)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="vertical_displacement" valueReference="106" description="CG vertical displacement from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_fR" valueReference="107" description="Suspension deflection fR from static equilibrium, positive compressed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_fL" valueReference="108" description="Suspension deflection fL, positive compressed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_rR" valueReference="109" description="Suspension deflection rR, positive compressed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_rL" valueReference="110" description="Suspension deflection rL, positive compressed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_rate_fR" valueReference="111" description="Rate of susp_defl_fR" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_rate_fL" valueReference="112" description="Rate of susp_defl_fL" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_rate_rR" valueReference="113" description="Rate of susp_defl_rR" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_rate_rL" valueReference="114" description="Rate of susp_defl_rL" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="distance_to_barrier" valueReference="115" description="Gap between the barrier and the nearest rail front, pitch included (contact when it reaches 0); after contact minus the largest rail deformation" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_crush" valueReference="116" description="Front-end deformation: running maximum of front_crush while a rail is being crushed (internal steps and events); the rails do not recoil, so it never decreases" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_decel_g" valueReference="117" description="Running maximum of decel_g" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_pitch" valueReference="118" description="Running maximum of pitch (nose-down, the paper's maximum pitch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="max_pitch_up" valueReference="119" description="Running maximum of -pitch (nose-up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="max_pitch_acc" valueReference="120" description="Running maximum of pitch_acc (nose-down, the paper's maximum pitch acceleration)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_pitch_acc_up" valueReference="121" description="Running maximum of -pitch_acc (nose-up, at the release of the rails)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_yaw" valueReference="122" description="Running maximum of |yaw|" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="max_yaw_rate" valueReference="123" description="Running maximum of |yaw_rate|" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="max_yaw_acc" valueReference="124" description="Running maximum of |yaw_acc|" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="impact_time" valueReference="125" description="Time of first contact; -1 before contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="impact_speed" valueReference="126" description="Vehicle speed at first contact; -1 before contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="energy_rails" valueReference="127" description="Work absorbed by the rails so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="cg_x" valueReference="128" description="World longitudinal position of the CG, barrier face at 0 (negative before it); for drawing the run" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cg_lateral_speed" valueReference="129" description="World lateral (y, left positive) speed of the CG (offset; 0 in the full case); integrated, it places the body in a top view" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="edge_k" valueReference="130" description="Offset: stiffness of the load path on the barrier edge's line (bumper beam and cross member bearing on the edge, both levels); 0 removes it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="400000" min="0" max="5000000"/>
    </ScalarVariable>
    <ScalarVariable name="edge_force_max" valueReference="131" description="Offset: force at which the barrier-edge load path collapses (flat beyond; no recoil)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="27000" min="0" max="300000"/>
    </ScalarVariable>
    <ScalarVariable name="edge_depth" valueReference="132" description="Offset: depth of the barrier-edge load path's force line below the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.17" min="-0.4" max="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="edge_gap" valueReference="133" description="Offset: crush at the barrier edge's line before the edge load path meets the edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.075" min="0" max="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="energy_residual" valueReference="134" description="Energy audit: initial kinetic and potential energy plus the active suspension's work, minus the kinetic, potential and dissipated energy now (near 0 for the rigid body; the paper's equations do not conserve it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="max_energy_residual" valueReference="135" description="Running maximum of |energy_residual| as a fraction of the initial kinetic energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="scenario" valueReference="0" description="0 = full frontal, 1 = offset frontal" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="offset_side" valueReference="1" description="Offset: impacted side, +1 left, -1 right" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="rail_upper_stages" valueReference="2" description="Number of stages of the upper rail curves" causality="parameter" variability="tunable" initial="exact">
      <Integer start="4" min="1" max="6"/>
    </ScalarVariable>
    <ScalarVariable name="rail_lower_stages" valueReference="3" description="Number of stages of the lower rail curves" causality="parameter" variability="tunable" initial="exact">
      <Integer start="4" min="1" max="6"/>
    </ScalarVariable>
    <ScalarVariable name="formulation" valueReference="4" description="Equations of motion: 1 = the paper's eqs. [1]-[38] as printed (6 DOF, yaw about the point of impact with Izz there, brake moment (sum Fb)(z + h); the default), 2 = rigid body (Newton-Euler about the CG, lateral translation, unilateral constraint at the barrier edge; closes its energy balance)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step_budget" valueReference="5" description="Most internal integrator steps in one communication step; beyond it the step is discarded with the time reached (raise it for stiff parameter sets, see the initialization warning)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2000000" min="1" max="2000000000"/>
    </ScalarVariable>
    <ScalarVariable name="contact" valueReference="0" description="A rail carries force" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="143" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="69" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="70" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="71" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="72" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="73" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="74" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="75" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="76" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="77" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="78" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="79" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="80" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="81" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="82" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="83" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="84" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="85" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="86" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="87" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="88" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="89" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="90" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="91" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="92" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="93" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="94" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="95" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="96" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="97" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="98" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="99" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="100" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="101" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="102" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="103" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="104" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="105" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="106" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="107" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="108" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="109" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="110" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="111" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="112" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="113" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="114" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="115" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="116" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="117" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="118" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="119" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="120" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="121" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="122" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="123" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="124" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="125" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="126" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="127" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="128" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="129" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="130" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="135" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="136" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
      <Unknown index="143" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 131 132 133 134 137 138 139 140 141 142"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
