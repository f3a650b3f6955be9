<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="AbsController" instantiationToken="{1dd8e3b2-f4e3-dfe9-d6c0-d888d5b7037a}" description="Anti-lock braking controller: bang-bang wheel slip control in a slip band with a lagged brake actuator" author="vdcs_crash contributors" version="0.1.0" generationTool="vdcs_crash 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="AbsController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N.m">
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
    <Category name="logEvents" description="Activation, deactivation and standstill transitions"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4000000" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="slip_low" valueReference="0" description="Lower edge of the desired slip band: below it the brake torque builds up" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="1" start="0.18"/>
    <Float64 name="slip_high" valueReference="1" description="Upper edge of the desired slip band: above it the brake torque is released" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="1" start="0.3"/>
    <Float64 name="wheel_radius" valueReference="2" description="Rolling radius used to estimate the slip from the wheel spin" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.3"/>
    <Float64 name="max_torque_front" valueReference="3" description="Maximum brake torque of one front wheel" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0" start="2500"/>
    <Float64 name="max_torque_rear" valueReference="4" description="Maximum brake torque of one rear wheel" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0" start="1100"/>
    <Float64 name="torque_time_constant" valueReference="5" description="Time constant of the brake's first-order lag (0 = ideal brake)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.01"/>
    <Float64 name="slip_lead_time" valueReference="6" description="Look-ahead of the slip prediction the switching acts on (0 = switch on the measured slip)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.01"/>
    <Float64 name="activation_time" valueReference="7" description="Time from which the ABS brakes (t = 0 is the VDCS trigger, 1.5 s before the nominal impact)" causality="parameter" variability="fixed" initial="exact" unit="s" start="0"/>
    <Float64 name="min_speed" valueReference="8" description="Below this |vehicle_speed| the slip is not controlled and standstill_torque is held (left again above 1.5 x min_speed)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" start="1"/>
    <Float64 name="standstill_torque" valueReference="9" description="Brake torque per wheel held near standstill (clipped to the axle maximum)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0" start="300"/>
    <Float64 name="sample_period" valueReference="23" description="The ECU's sampling period, independent of the communication step: a step of any length runs the samples that fall inside it (inputs held over the step)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.001"/>
    <Float64 name="computation_delay" valueReference="24" description="From a sample to its command reaching the brakes (0 .. sample_period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0"/>
    <Float64 name="vehicle_speed" valueReference="10" description="Vehicle speed reference, forward positive (negative when the car rebounds)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="wheel_speed_fR" valueReference="11" description="Wheel spin of corner fR, positive when rolling forward" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="wheel_speed_fL" valueReference="12" description="Wheel spin of corner fL, positive when rolling forward" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="wheel_speed_rR" valueReference="13" description="Wheel spin of corner rR, positive when rolling forward" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="wheel_speed_rL" valueReference="14" description="Wheel spin of corner rL, positive when rolling forward" causality="input" variability="continuous" unit="rad/s" start="0"/>
    <Float64 name="brake_torque_fR" valueReference="15" description="Brake torque magnitude at corner fR (&gt;= 0, applied against the wheel's spin)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="brake_torque_fL" valueReference="16" description="Brake torque magnitude at corner fL (&gt;= 0, applied against the wheel's spin)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="brake_torque_rR" valueReference="17" description="Brake torque magnitude at corner rR (&gt;= 0, applied against the wheel's spin)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="brake_torque_rL" valueReference="18" description="Brake torque magnitude at corner rL (&gt;= 0, applied against the wheel's spin)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="slip_fR" valueReference="19" description="Estimated longitudinal slip (v - omega rw) / v of corner fR (0 when not estimated)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="slip_fL" valueReference="20" description="Estimated longitudinal slip (v - omega rw) / v of corner fL (0 when not estimated)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="slip_rR" valueReference="21" description="Estimated longitudinal slip (v - omega rw) / v of corner rR (0 when not estimated)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="slip_rL" valueReference="22" description="Estimated longitudinal slip (v - omega rw) / v of corner rL (0 when not estimated)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Int32 name="abs_phase_fR" valueReference="1000000" description="ABS phase of corner fR: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="abs_phase_fL" valueReference="1000001" description="ABS phase of corner fL: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="abs_phase_rR" valueReference="1000002" description="ABS phase of corner rR: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="abs_phase_rL" valueReference="1000003" description="ABS phase of corner rL: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="enable" valueReference="2000000" description="ABS enabled (and activation_time reached): brakes are controlled; false releases them" causality="input" variability="discrete" start="true"/>
    <Boolean name="abs_active" valueReference="2000001" description="The ABS is enabled and past activation_time" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="1000000" dependencies=""/>
    <Output valueReference="1000001" dependencies=""/>
    <Output valueReference="1000002" dependencies=""/>
    <Output valueReference="1000003" dependencies=""/>
    <Output valueReference="2000001" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="16" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="17" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="18" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="19" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="20" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="21" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="22" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="1000000" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="1000001" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="1000002" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="1000003" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
    <InitialUnknown valueReference="2000001" dependencies="0 1 2 3 4 5 6 7 8 9 23 24"/>
  </ModelStructure>
</fmiModelDescription>
