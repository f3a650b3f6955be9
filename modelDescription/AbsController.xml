<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AbsController" guid="{4e45bf35-9614-9240-b444-095693218908}" description="Anti-lock braking controller: bang-bang wheel slip control in a slip band with a lagged brake actuator" author="vdcs_crash contributors" version="0.1.0" generationTool="vdcs_crash 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AbsController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always reported, whatever the settings)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always reported, whatever the settings)"/>
    <Category name="logCalls" description="Every call of an fmi2 function, with its arguments"/>
    <Category name="logAll" description="Enables every category"/>
    <Category name="logEvents" description="Activation, deactivation and standstill transitions"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="slip_low" valueReference="0" description="Lower edge of the desired slip band: below it the brake torque builds up" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.18" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="slip_high" valueReference="1" description="Upper edge of the desired slip band: above it the brake torque is released" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_radius" valueReference="2" description="Rolling radius used to estimate the slip from the wheel spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="max_torque_front" valueReference="3" description="Maximum brake torque of one front wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="2500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="max_torque_rear" valueReference="4" description="Maximum brake torque of one rear wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="1100" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_time_constant" valueReference="5" description="Time constant of the brake's first-order lag (0 = ideal brake)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="slip_lead_time" valueReference="6" description="Look-ahead of the slip prediction the switching acts on (0 = switch on the measured slip)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="activation_time" valueReference="7" description="Time from which the ABS brakes (t = 0 is the VDCS trigger, 1.5 s before the nominal impact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="min_speed" valueReference="8" description="Below this |vehicle_speed| the slip is not controlled and standstill_torque is held (left again above 1.5 x min_speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="standstill_torque" valueReference="9" description="Brake torque per wheel held near standstill (clipped to the axle maximum)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="300" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="23" description="The ECU's sampling period, independent of the communication step: a step of any length runs the samples that fall inside it (inputs held over the step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="computation_delay" valueReference="24" description="From a sample to its command reaching the brakes (0 .. sample_period)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle_speed" valueReference="10" description="Vehicle speed reference, forward positive (negative when the car rebounds)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_fR" valueReference="11" description="Wheel spin of corner fR, positive when rolling forward" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_fL" valueReference="12" description="Wheel spin of corner fL, positive when rolling forward" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_rR" valueReference="13" description="Wheel spin of corner rR, positive when rolling forward" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_speed_rL" valueReference="14" description="Wheel spin of corner rL, positive when rolling forward" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_fR" valueReference="15" description="Brake torque magnitude at corner fR (&gt;= 0, applied against the wheel's spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_fL" valueReference="16" description="Brake torque magnitude at corner fL (&gt;= 0, applied against the wheel's spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_rR" valueReference="17" description="Brake torque magnitude at corner rR (&gt;= 0, applied against the wheel's spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque_rL" valueReference="18" description="Brake torque magnitude at corner rL (&gt;= 0, applied against the wheel's spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="slip_fR" valueReference="19" description="Estimated longitudinal slip (v - omega rw) / v of corner fR (0 when not estimated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slip_fL" valueReference="20" description="Estimated longitudinal slip (v - omega rw) / v of corner fL (0 when not estimated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slip_rR" valueReference="21" description="Estimated longitudinal slip (v - omega rw) / v of corner rR (0 when not estimated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slip_rL" valueReference="22" description="Estimated longitudinal slip (v - omega rw) / v of corner rL (0 when not estimated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="abs_phase_fR" valueReference="0" description="ABS phase of corner fR: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="abs_phase_fL" valueReference="1" description="ABS phase of corner fL: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="abs_phase_rR" valueReference="2" description="ABS phase of corner rR: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="abs_phase_rL" valueReference="3" description="ABS phase of corner rL: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="enable" valueReference="0" description="ABS enabled (and activation_time reached): brakes are controlled; false releases them" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="abs_active" valueReference="1" description="The ABS is enabled and past activation_time" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="31" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
