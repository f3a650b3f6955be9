<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CrashPlant" instantiationToken="{bd85342b-1637-09c9-c551-c1f06e5f3dde}" description="6-DOF vehicle crash plant (Elkady &amp; Elmarakbi 2012): rails, suspension, tyres, full and offset frontal impact" author="vdcs_crash developers" version="1.0" generationTool="vdcs_crash 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="CrashPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
    <Category name="logCalls" description="Every call of an fmi3 function, with its arguments"/>
    <Category name="logAll" description="Enables every category"/>
    <Category name="logEvents" description="Located switching events (contact, rail release, lift-off ...)"/>
    <Category name="logWarnings" description="Inputs outside their documented range"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3.5" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4000000" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="brake_torque_fR" valueReference="0" description="Brake torque magnitude fR (&gt;= 0, applied against the spin)" causality="input" variability="continuous" unit="N.m" min="0" start="0"/>
    <Float64 name="brake_torque_fL" valueReference="1" description="Brake torque magnitude fL" causality="input" variability="continuous" unit="N.m" min="0" start="0"/>
    <Float64 name="brake_torque_rR" valueReference="2" description="Brake torque magnitude rR" causality="input" variability="continuous" unit="N.m" min="0" start="0"/>
    <Float64 name="brake_torque_rL" valueReference="3" description="Brake torque magnitude rL" causality="input" variability="continuous" unit="N.m" min="0" start="0"/>
    <Float64 name="as_force_fR" valueReference="4" description="Active suspension force fR, positive pushes the body up" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="as_force_fL" valueReference="5" description="Active suspension force fL" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="as_force_rR" valueReference="6" description="Active suspension force rR" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="as_force_rL" valueReference="7" description="Active suspension force rL" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="v0" valueReference="8" description="Initial speed at t = 0 (the VDCS trigger)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="-100" max="100" start="19.444444444444443"/>
    <Float64 name="d0" valueReference="9" description="Initial gap between bumper face and barrier at t = 0" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="100000" start="29.166666666666664"/>
    <Float64 name="m" valueReference="10" description="Vehicle mass (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1" max="100000" start="1200"/>
    <Float64 name="Iyy" valueReference="11" description="Pitch inertia about the CG (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.001" max="10000000" start="1490"/>
    <Float64 name="Ixx" valueReference="12" description="Roll inertia about the CG (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.001" max="10000000" start="350"/>
    <Float64 name="Izz" valueReference="13" description="Yaw inertia (Table 1): about the point of impact in the paper formulation (as the paper defines it), about the CG in the rigid body (whose edge constraint adds m d^2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.001" max="10000000" start="1750"/>
    <Float64 name="Izzb" valueReference="14" description="Yaw inertia of the rotating bumper part about the impact point (Table 1)" causality="parameter" variability="tunable" initial="exact" unit="kg.m2" min="1e-6" max="100000" start="40"/>
    <Float64 name="ks_f" valueReference="15" description="Suspension stiffness per front corner (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="18250"/>
    <Float64 name="ks_r" valueReference="16" description="Suspension stiffness per rear corner (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" max="1000000000" start="13750"/>
    <Float64 name="c_f" valueReference="17" description="Suspension damping per front corner (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="100000000" start="500"/>
    <Float64 name="c_r" valueReference="18" description="Suspension damping per rear corner (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="100000000" start="425"/>
    <Float64 name="lf" valueReference="19" description="CG to front axle (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="1.185"/>
    <Float64 name="lr" valueReference="20" description="CG to rear axle (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="1.58"/>
    <Float64 name="h" valueReference="21" description="CG height above the ground (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="0.452"/>
    <Float64 name="la" valueReference="22" description="Rail length (Table 1; crush beyond it intrudes the compartment)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="1.2"/>
    <Float64 name="lb" valueReference="23" description="Bumper face to front wheel centre (Table 1); braking of a front wheel ends at this crush" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="0.85"/>
    <Float64 name="bi" valueReference="24" description="CG to the left wheels (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="0.8"/>
    <Float64 name="bo" valueReference="25" description="CG to the right wheels (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="0.8"/>
    <Float64 name="e1" valueReference="26" description="Height of the upper rails' force line above the CG (calibrated)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="20" start="0.1485"/>
    <Float64 name="e2" valueReference="27" description="Depth of the lower rails' force line below the CG (calibrated)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="20" start="0.3266"/>
    <Float64 name="rail_x" valueReference="28" description="Rail attachment (centre of rotation of the force line) ahead of the CG" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="20" start="1.185"/>
    <Float64 name="rail_reload_gap" valueReference="29" description="Extra deformation beyond the previous maximum before an unloaded rail reloads" causality="parameter" variability="tunable" initial="exact" unit="m" min="0" max="1" start="0.001"/>
    <Float64 name="mu_o" valueReference="30" description="Peak tyre friction coefficient of the mu-slip curve" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-6" max="10" start="1"/>
    <Float64 name="lambda_o" valueReference="31" description="Slip at the peak of the mu-slip curve" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-6" max="0.99" start="0.22"/>
    <Float64 name="mu_lat" valueReference="32" description="Lateral tyre friction coefficient (offset); the lateral force gets what the friction circle leaves after the longitudinal force" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="10" start="0.93"/>
    <Float64 name="v_lat_eps" valueReference="33" description="Lateral sliding speed of the friction smoothing" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="100" start="0.34"/>
    <Float64 name="rw" valueReference="34" description="Wheel radius" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="0.3"/>
    <Float64 name="Iw" valueReference="35" description="Wheel spin inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-6" max="100000" start="1"/>
    <Float64 name="slip_v_eps" valueReference="36" description="Floor of the slip denominator (v -&gt; 0 guard)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="100" start="1"/>
    <Float64 name="brake_omega_eps" valueReference="37" description="Wheel speed scale of the brake torque reversal smoothing" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="1e-9" max="1000" start="1"/>
    <Float64 name="susp_stop" valueReference="38" description="Suspension compression at which the hard bump stop engages" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0001" max="10" start="1"/>
    <Float64 name="k_stop" valueReference="39" description="Bump stop stiffness" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="10000000000" start="1000000"/>
    <Float64 name="ai" valueReference="40" description="Offset: impact point to the impacted rails' line" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="0.39"/>
    <Float64 name="ao" valueReference="41" description="Offset: impact point to the outer rails' line" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="20" start="0.61"/>
    <Float64 name="lo" valueReference="42" description="Offset: arm of the outer rails' load on the rotating bumper part" causality="parameter" variability="tunable" initial="exact" unit="m" min="0.001" max="20" start="0.51"/>
    <Float64 name="bumper_max_rot" valueReference="43" description="Offset: rotation of the bumper part relative to the body at which it tears off (the outer rails lose their load path)" causality="parameter" variability="tunable" initial="exact" unit="rad" displayUnit="deg" min="1e-6" max="1.57" start="1.2"/>
    <Float64 name="bumper_hinge_moment" valueReference="44" description="Offset: plastic bending moment of the bumper beam at the barrier edge" causality="parameter" variability="tunable" initial="exact" unit="N.m" min="0" max="100000000" start="11400"/>
    <Float64 name="rtol" valueReference="45" description="Relative tolerance of the internal adaptive integrator" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-14" max="0.01" start="1e-6"/>
    <Float64 name="rail_upper_k1" valueReference="46" description="Stiffness of stage 1 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 1)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="283800"/>
    <Float64 name="rail_upper_k2" valueReference="47" description="Stiffness of stage 2 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 2)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="135500"/>
    <Float64 name="rail_upper_k3" valueReference="48" description="Stiffness of stage 3 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 3)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="99600"/>
    <Float64 name="rail_upper_k4" valueReference="49" description="Stiffness of stage 4 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 4)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="63200"/>
    <Float64 name="rail_upper_k5" valueReference="50" description="Stiffness of stage 5 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 5)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="63200"/>
    <Float64 name="rail_upper_k6" valueReference="51" description="Stiffness of stage 6 of ONE upper rail (uR/uL or lR/lL) force-deformation curve (used if rail_upper_stages &gt;= 6)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="63200"/>
    <Float64 name="rail_upper_d1" valueReference="52" description="Deformation at the end of stage 1 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="0.0611"/>
    <Float64 name="rail_upper_d2" valueReference="53" description="Deformation at the end of stage 2 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="0.2013"/>
    <Float64 name="rail_upper_d3" valueReference="54" description="Deformation at the end of stage 3 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="0.7812"/>
    <Float64 name="rail_upper_d4" valueReference="55" description="Deformation at the end of stage 4 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="1.2812000000000001"/>
    <Float64 name="rail_upper_d5" valueReference="56" description="Deformation at the end of stage 5 of one upper rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="1.7812000000000001"/>
    <Float64 name="rail_lower_k1" valueReference="57" description="Stiffness of stage 1 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 1)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="499800"/>
    <Float64 name="rail_lower_k2" valueReference="58" description="Stiffness of stage 2 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 2)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="178600"/>
    <Float64 name="rail_lower_k3" valueReference="59" description="Stiffness of stage 3 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 3)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="55300"/>
    <Float64 name="rail_lower_k4" valueReference="60" description="Stiffness of stage 4 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 4)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="19700"/>
    <Float64 name="rail_lower_k5" valueReference="61" description="Stiffness of stage 5 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 5)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="19700"/>
    <Float64 name="rail_lower_k6" valueReference="62" description="Stiffness of stage 6 of ONE lower rail (uR/uL or lR/lL) force-deformation curve (used if rail_lower_stages &gt;= 6)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="19700"/>
    <Float64 name="rail_lower_d1" valueReference="63" description="Deformation at the end of stage 1 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="0.0463"/>
    <Float64 name="rail_lower_d2" valueReference="64" description="Deformation at the end of stage 2 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="0.4619"/>
    <Float64 name="rail_lower_d3" valueReference="65" description="Deformation at the end of stage 3 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="0.6995"/>
    <Float64 name="rail_lower_d4" valueReference="66" description="Deformation at the end of stage 4 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="1.1995"/>
    <Float64 name="rail_lower_d5" valueReference="67" description="Deformation at the end of stage 5 of one lower rail (strictly increasing)" causality="parameter" variability="tunable" initial="exact" unit="m" min="1e-6" max="100" start="1.6995"/>
    <Float64 name="vehicle_speed" valueReference="68" description="Longitudinal speed of the body, forward positive" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="wheel_speed_fR" valueReference="69" description="Wheel spin fR, positive rolling forward" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="wheel_speed_fL" valueReference="70" description="Wheel spin fL, positive rolling forward" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="wheel_speed_rR" valueReference="71" description="Wheel spin rR, positive rolling forward" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="wheel_speed_rL" valueReference="72" description="Wheel spin rL, positive rolling forward" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="slip_fR" valueReference="73" description="Longitudinal slip fR, (v - omega rw)/max(|v|,|omega rw|,slip_v_eps)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="slip_fL" valueReference="74" description="Longitudinal slip fL" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="slip_rR" valueReference="75" description="Longitudinal slip rR" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="slip_rL" valueReference="76" description="Longitudinal slip rL" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="tyre_load_fR" valueReference="77" description="Tyre vertical load fR (0 when the wheel is in the air)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tyre_load_fL" valueReference="78" description="Tyre vertical load fL" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tyre_load_rR" valueReference="79" description="Tyre vertical load rR" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tyre_load_rL" valueReference="80" description="Tyre vertical load rL" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tyre_force_fR" valueReference="81" description="Tyre longitudinal force fR, positive braking (backwards on the car)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tyre_force_fL" valueReference="82" description="Tyre longitudinal force fL" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tyre_force_rR" valueReference="83" description="Tyre longitudinal force rR" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tyre_force_rL" valueReference="84" description="Tyre longitudinal force rL" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rail_crush_uR" valueReference="85" description="Deformation of the upper right rail" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rail_crush_uL" valueReference="86" description="Deformation of the upper left rail" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rail_crush_lR" valueReference="87" description="Deformation of the lower right rail" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rail_crush_lL" valueReference="88" description="Deformation of the lower left rail" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rail_force_uR" valueReference="89" description="Force of the upper right rail" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rail_force_uL" valueReference="90" description="Force of the upper left rail" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rail_force_lR" valueReference="91" description="Force of the lower right rail" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rail_force_lL" valueReference="92" description="Force of the lower left rail" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="front_crush" valueReference="93" description="Crush of the front end: travel into the barrier since the first contact (full: CG line; offset: impacted rails' line)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="intrusion" valueReference="94" description="Crush beyond the rail length la (compartment intrusion)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="accel_x" valueReference="95" description="Body longitudinal acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="decel_g" valueReference="96" description="Body longitudinal deceleration in g (positive decelerating)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="pitch" valueReference="97" description="Body pitch, positive nose down" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pitch_rate" valueReference="98" description="d(pitch)/dt" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="pitch_acc" valueReference="99" description="Pitch acceleration" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="yaw" valueReference="100" description="Yaw about the impact point, positive nose left (offset only)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="yaw_rate" valueReference="101" description="d(yaw)/dt" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="yaw_acc" valueReference="102" description="Yaw acceleration" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="roll" valueReference="103" description="Roll, positive right side down (offset only)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="roll_rate" valueReference="104" description="d(roll)/dt" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="bumper_rotation" valueReference="105" description="Rotation of the bumper part beyond the barrier edge (offset only)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="vertical_displacement" valueReference="106" description="CG vertical displacement from static equilibrium, up positive" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_defl_fR" valueReference="107" description="Suspension deflection fR from static equilibrium, positive compressed" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_defl_fL" valueReference="108" description="Suspension deflection fL, positive compressed" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_defl_rR" valueReference="109" description="Suspension deflection rR, positive compressed" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_defl_rL" valueReference="110" description="Suspension deflection rL, positive compressed" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_defl_rate_fR" valueReference="111" description="Rate of susp_defl_fR" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="susp_defl_rate_fL" valueReference="112" description="Rate of susp_defl_fL" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="susp_defl_rate_rR" valueReference="113" description="Rate of susp_defl_rR" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="susp_defl_rate_rL" valueReference="114" description="Rate of susp_defl_rL" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="distance_to_barrier" valueReference="115" description="Gap between the barrier and the nearest rail front, pitch included (contact when it reaches 0); after contact minus the largest rail deformation" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_crush" valueReference="116" description="Front-end deformation: running maximum of front_crush while a rail is being crushed (internal steps and events); the rails do not recoil, so it never decreases" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_decel_g" valueReference="117" description="Running maximum of decel_g" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="max_pitch" valueReference="118" description="Running maximum of pitch (nose-down, the paper's maximum pitch)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="max_pitch_up" valueReference="119" description="Running maximum of -pitch (nose-up)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="max_pitch_acc" valueReference="120" description="Running maximum of pitch_acc (nose-down, the paper's maximum pitch acceleration)" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="max_pitch_acc_up" valueReference="121" description="Running maximum of -pitch_acc (nose-up, at the release of the rails)" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="max_yaw" valueReference="122" description="Running maximum of |yaw|" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="max_yaw_rate" valueReference="123" description="Running maximum of |yaw_rate|" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="max_yaw_acc" valueReference="124" description="Running maximum of |yaw_acc|" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="impact_time" valueReference="125" description="Time of first contact; -1 before contact" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="impact_speed" valueReference="126" description="Vehicle speed at first contact; -1 before contact" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="energy_rails" valueReference="127" description="Work absorbed by the rails so far" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="cg_x" valueReference="128" description="World longitudinal position of the CG, barrier face at 0 (negative before it); for drawing the run" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="cg_lateral_speed" valueReference="129" description="World lateral (y, left positive) speed of the CG (offset; 0 in the full case); integrated, it places the body in a top view" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="km/h"/>
    <Float64 name="edge_k" valueReference="130" description="Offset: stiffness of the load path on the barrier edge's line (bumper beam and cross member bearing on the edge, both levels); 0 removes it" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" max="5000000" start="400000"/>
    <Float64 name="edge_force_max" valueReference="131" description="Offset: force at which the barrier-edge load path collapses (flat beyond; no recoil)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="300000" start="27000"/>
    <Float64 name="edge_depth" valueReference="132" description="Offset: depth of the barrier-edge load path's force line below the CG" causality="parameter" variability="fixed" initial="exact" unit="m" min="-0.4" max="0.4" start="0.17"/>
    <Float64 name="edge_gap" valueReference="133" description="Offset: crush at the barrier edge's line before the edge load path meets the edge" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="0.6" start="0.075"/>
    <Float64 name="energy_residual" valueReference="134" description="Energy audit: initial kinetic and potential energy plus the active suspension's work, minus the kinetic, potential and dissipated energy now (near 0 for the rigid body; the paper's equations do not conserve it)" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="max_energy_residual" valueReference="135" description="Running maximum of |energy_residual| as a fraction of the initial kinetic energy" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Int32 name="scenario" valueReference="1000000" description="0 = full frontal, 1 = offset frontal" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Int32 name="offset_side" valueReference="1000001" description="Offset: impacted side, +1 left, -1 right" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="1"/>
    <Int32 name="rail_upper_stages" valueReference="1000002" description="Number of stages of the upper rail curves" causality="parameter" variability="tunable" initial="exact" min="1" max="6" start="4"/>
    <Int32 name="rail_lower_stages" valueReference="1000003" description="Number of stages of the lower rail curves" causality="parameter" variability="tunable" initial="exact" min="1" max="6" start="4"/>
    <Int32 name="formulation" valueReference="1000004" description="Equations of motion: 1 = the paper's eqs. [1]-[38] as printed (6 DOF, yaw about the point of impact with Izz there, brake moment (sum Fb)(z + h); the default), 2 = rigid body (Newton-Euler about the CG, lateral translation, unilateral constraint at the barrier edge; closes its energy balance)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="internal_step_budget" valueReference="1000005" description="Most internal integrator steps in one communication step; beyond it the step is discarded with the time reached (raise it for stiff parameter sets, see the initialization warning)" causality="parameter" variability="fixed" initial="exact" min="1" max="2000000000" start="2000000"/>
    <Boolean name="contact" valueReference="2000000" description="A rail carries force" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies=""/>
    <Output valueReference="78" dependencies=""/>
    <Output valueReference="79" dependencies=""/>
    <Output valueReference="80" dependencies=""/>
    <Output valueReference="81" dependencies=""/>
    <Output valueReference="82" dependencies=""/>
    <Output valueReference="83" dependencies=""/>
    <Output valueReference="84" dependencies=""/>
    <Output valueReference="85" dependencies=""/>
    <Output valueReference="86" dependencies=""/>
    <Output valueReference="87" dependencies=""/>
    <Output valueReference="88" dependencies=""/>
    <Output valueReference="89" dependencies=""/>
    <Output valueReference="90" dependencies=""/>
    <Output valueReference="91" dependencies=""/>
    <Output valueReference="92" dependencies=""/>
    <Output valueReference="93" dependencies=""/>
    <Output valueReference="94" dependencies=""/>
    <Output valueReference="95" dependencies=""/>
    <Output valueReference="96" dependencies=""/>
    <Output valueReference="97" dependencies=""/>
    <Output valueReference="98" dependencies=""/>
    <Output valueReference="99" dependencies=""/>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="117" dependencies=""/>
    <Output valueReference="118" dependencies=""/>
    <Output valueReference="119" dependencies=""/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies=""/>
    <Output valueReference="127" dependencies=""/>
    <Output valueReference="128" dependencies=""/>
    <Output valueReference="129" dependencies=""/>
    <Output valueReference="134" dependencies=""/>
    <Output valueReference="135" dependencies=""/>
    <Output valueReference="2000000" dependencies=""/>
    <InitialUnknown valueReference="68" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="69" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="70" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="71" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="72" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="73" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="74" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="75" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="76" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="77" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="78" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="79" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="80" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="81" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="82" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="83" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="84" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="85" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="86" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="87" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="88" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="89" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="90" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="91" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="92" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="93" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="94" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="95" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="96" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="97" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="98" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="99" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="100" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="101" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="102" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="103" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="104" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="105" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="106" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="107" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="108" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="109" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="110" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="111" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="112" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="113" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="114" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="115" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="116" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="117" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="118" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="119" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="120" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="121" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="122" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="123" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="124" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="125" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="126" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="127" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="128" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="129" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="134" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="135" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
    <InitialUnknown valueReference="2000000" dependencies="8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 130 131 132 133 1000000 1000001 1000002 1000003 1000004 1000005"/>
  </ModelStructure>
</fmiModelDescription>
