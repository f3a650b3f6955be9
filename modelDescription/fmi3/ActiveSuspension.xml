<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ActiveSuspension" instantiationToken="{23645a9f-b0c3-4641-b209-028d74660526}" description="Fuzzy (Mamdani) active suspension: anti-pitch (mode 1) or under-pitch (mode 2) pitch control with force, travel and response-time limits" author="vdcs_crash contributors" version="0.1.0" generationTool="vdcs_crash 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="ActiveSuspension" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad.s/m">
      <BaseUnit m="-1" s="1" rad="1"/>
    </Unit>
    <Unit name="s2/m">
      <BaseUnit m="-1" s="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
    <Category name="logCalls" description="Every call of an fmi3 function, with its arguments"/>
    <Category name="logAll" description="Enables every category"/>
    <Category name="logEvents" description="Activation and target changes"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4000000" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="force_max" valueReference="0" description="Force limit of each corner's actuator" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" start="2000"/>
    <Float64 name="travel_limit" valueReference="1" description="Suspension travel limit from static equilibrium (both directions): no force pushes a corner beyond it" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.1"/>
    <Float64 name="travel_margin" valueReference="2" description="Band before the travel limit over which a force pushing further is faded out (avoids chatter at the limit)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.01"/>
    <Float64 name="response_time" valueReference="3" description="Time constant of the actuators' first-order lag (0 = ideal actuator)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.04"/>
    <Float64 name="activation_time" valueReference="4" description="Time from which the active suspension acts (t = 0 is the VDCS trigger, 1.5 s before the nominal impact)" causality="parameter" variability="fixed" initial="exact" unit="s" start="0"/>
    <Float64 name="pitch_error_range" valueReference="5" description="Pitch error (pitch - target) at the peak of the outer fuzzy sets NB / PB (default 0.50 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0" start="0.008726646259971648"/>
    <Float64 name="pitch_rate_range" valueReference="6" description="Pitch rate at the peak of the outer fuzzy sets NB / PB (default 5.0 deg/s)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" min="0" start="0.08726646259971647"/>
    <Float64 name="target_pitch" valueReference="7" description="Under-pitch: target pitch at or below target_pitch_offset_speed (negative = nose up); with target_pitch_gain = 0 a fixed target" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="target_pitch_gain" valueReference="8" description="Under-pitch: extra nose-up target per m/s of impact speed above target_pitch_offset_speed (default 0.170 deg per m/s)" causality="parameter" variability="fixed" initial="exact" unit="rad.s/m" min="0" start="0.0029670597283903604"/>
    <Float64 name="target_pitch_offset_speed" valueReference="9" description="Under-pitch: impact speed below which only target_pitch applies (default 8 km/h)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="2.2222222222222223"/>
    <Float64 name="target_pitch_knee_speed" valueReference="30" description="Under-pitch: knee of the target schedule (default 0 km/h): above it the target gets more nose-up by target_pitch_gain_high per m/s, beyond what the actuators can hold, so they work at full authority with the fuzzy rate action still damping; 0 = no knee" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" start="0"/>
    <Float64 name="target_pitch_gain_high" valueReference="31" description="Under-pitch: extra nose-up target per m/s of impact speed above target_pitch_knee_speed (default 1.00 deg per m/s)" causality="parameter" variability="fixed" initial="exact" unit="rad.s/m" min="0" start="0.017453292519943295"/>
    <Float64 name="target_pitch_min" valueReference="10" description="Under-pitch: most nose-up target allowed" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" max="0" start="-0.026179938779914945"/>
    <Float64 name="impact_speed" valueReference="11" description="Expected impact speed (known to the driver-assistance system that triggers the VDCS): under-pitch target and anti-pitch error range schedules; 0 (default) = under-pitch schedules on the measured vehicle_speed instead (ratcheted nose-up), anti-pitch uses pitch_error_range" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" start="0"/>
    <Float64 name="error_range_slope" valueReference="25" description="Anti-pitch with impact_speed &gt; 0: extra pitch_error_range per m/s of impact speed below error_range_speed (default 0.60 deg per m/s)" causality="parameter" variability="fixed" initial="exact" unit="rad.s/m" min="0" start="0.010471975511965976"/>
    <Float64 name="error_range_speed" valueReference="26" description="Anti-pitch: impact speed from which pitch_error_range applies unchanged" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="16.666666666666668"/>
    <Float64 name="impact_time" valueReference="27" description="Expected time of the impact after the VDCS trigger (known to the driver-assistance system; the paper: 1.5 s); 0 = unknown, no crash window" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="1.5"/>
    <Float64 name="crash_lead" valueReference="28" description="Crash window: full nose-up demand from this long before impact_time (the actuator lag is then at full force when the rails load)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.01"/>
    <Float64 name="crash_hold" valueReference="29" description="Crash window: full nose-up demand until this long after impact_time, then the fuzzy engine again" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.1"/>
    <Float64 name="approach_speed" valueReference="34" description="Under-pitch with impact_speed and impact_time &gt; 0: impact speed above which the approach phase is used (default 40 km/h)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0" start="11.11111111111111"/>
    <Float64 name="approach_time_gain" valueReference="35" description="Under-pitch: length of the approach phase before impact_time per m/s of impact speed above approach_speed; in the approach phase the target is approach_target" causality="parameter" variability="fixed" initial="exact" unit="s2/m" min="0" start="0.055"/>
    <Float64 name="approach_time_max" valueReference="38" description="Under-pitch: longest approach phase" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.6"/>
    <Float64 name="approach_target" valueReference="36" description="Under-pitch: target in the approach phase, beyond what the actuators hold against braking (full nose-up demand, the fuzzy rate action still damping)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" max="0" start="-0.06981317007977318"/>
    <Float64 name="approach_rate" valueReference="37" description="Under-pitch: rate at which the target moves from the schedule's to approach_target in the approach phase (0: at once)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" min="0" start="0"/>
    <Float64 name="sample_period" valueReference="32" description="The ECU's sampling period, independent of the communication step: a step of any length runs the samples that fall inside it (inputs held over the step)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.001"/>
    <Float64 name="computation_delay" valueReference="33" description="From a sample to its command reaching the actuators (0 .. sample_period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0"/>
    <Float64 name="pitch" valueReference="12" description="Body pitch, positive nose down" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="pitch_rate" valueReference="13" description="Body pitch rate" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="susp_defl_fR" valueReference="14" description="Suspension deflection of corner fR from static equilibrium, positive = compressed" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="susp_defl_fL" valueReference="15" description="Suspension deflection of corner fL from static equilibrium, positive = compressed" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="susp_defl_rR" valueReference="16" description="Suspension deflection of corner rR from static equilibrium, positive = compressed" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="susp_defl_rL" valueReference="17" description="Suspension deflection of corner rL from static equilibrium, positive = compressed" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="vehicle_speed" valueReference="18" description="Vehicle speed, forward positive; used only when impact_speed = 0" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="as_force_fR" valueReference="19" description="Active suspension force at corner fR, positive pushes the body up (and the wheel down)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="as_force_fL" valueReference="20" description="Active suspension force at corner fL, positive pushes the body up (and the wheel down)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="as_force_rR" valueReference="21" description="Active suspension force at corner rR, positive pushes the body up (and the wheel down)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="as_force_rL" valueReference="22" description="Active suspension force at corner rL, positive pushes the body up (and the wheel down)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="pitch_target" valueReference="23" description="Pitch target in use (0 in anti-pitch and passive modes)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pitch_moment_demand" valueReference="24" description="Fuzzy output: nose-up pitch moment demand as a fraction of full authority (-1 .. 1)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Int32 name="mode" valueReference="1000000" description="0 passive (no force), 1 anti-pitch (keep level), 2 under-pitch (nose-up target)" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="1"/>
    <Int32 name="rule_eNB_rNB" valueReference="1000001" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NB and pitch rate is NB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-2"/>
    <Int32 name="rule_eNB_rNS" valueReference="1000002" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NB and pitch rate is NS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-2"/>
    <Int32 name="rule_eNB_rZE" valueReference="1000003" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NB and pitch rate is ZE" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-2"/>
    <Int32 name="rule_eNB_rPS" valueReference="1000004" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NB and pitch rate is PS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-2"/>
    <Int32 name="rule_eNB_rPB" valueReference="1000005" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NB and pitch rate is PB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="0"/>
    <Int32 name="rule_eNS_rNB" valueReference="1000006" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NS and pitch rate is NB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-2"/>
    <Int32 name="rule_eNS_rNS" valueReference="1000007" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NS and pitch rate is NS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-2"/>
    <Int32 name="rule_eNS_rZE" valueReference="1000008" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NS and pitch rate is ZE" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-1"/>
    <Int32 name="rule_eNS_rPS" valueReference="1000009" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NS and pitch rate is PS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="0"/>
    <Int32 name="rule_eNS_rPB" valueReference="1000010" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is NS and pitch rate is PB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="1"/>
    <Int32 name="rule_eZE_rNB" valueReference="1000011" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is ZE and pitch rate is NB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-2"/>
    <Int32 name="rule_eZE_rNS" valueReference="1000012" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is ZE and pitch rate is NS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-1"/>
    <Int32 name="rule_eZE_rZE" valueReference="1000013" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is ZE and pitch rate is ZE" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="0"/>
    <Int32 name="rule_eZE_rPS" valueReference="1000014" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is ZE and pitch rate is PS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="1"/>
    <Int32 name="rule_eZE_rPB" valueReference="1000015" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is ZE and pitch rate is PB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="2"/>
    <Int32 name="rule_ePS_rNB" valueReference="1000016" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PS and pitch rate is NB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="-1"/>
    <Int32 name="rule_ePS_rNS" valueReference="1000017" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PS and pitch rate is NS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="0"/>
    <Int32 name="rule_ePS_rZE" valueReference="1000018" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PS and pitch rate is ZE" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="1"/>
    <Int32 name="rule_ePS_rPS" valueReference="1000019" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PS and pitch rate is PS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="2"/>
    <Int32 name="rule_ePS_rPB" valueReference="1000020" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PS and pitch rate is PB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="2"/>
    <Int32 name="rule_ePB_rNB" valueReference="1000021" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PB and pitch rate is NB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="0"/>
    <Int32 name="rule_ePB_rNS" valueReference="1000022" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PB and pitch rate is NS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="2"/>
    <Int32 name="rule_ePB_rZE" valueReference="1000023" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PB and pitch rate is ZE" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="2"/>
    <Int32 name="rule_ePB_rPS" valueReference="1000024" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PB and pitch rate is PS" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="2"/>
    <Int32 name="rule_ePB_rPB" valueReference="1000025" description="Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is PB and pitch rate is PB" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="2"/>
    <Int32 name="crash_modes" valueReference="1000026" description="Modes that hold full nose-up moment in the crash window (bit set): 0 none, 1 anti-pitch, 2 under-pitch, 3 both" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="1"/>
    <Boolean name="enable" valueReference="2000000" description="Active suspension enabled (and activation_time reached); false gives zero force" causality="input" variability="discrete" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="19" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 25 26 27 28 29 30 31 32 33 34 35 36 37 38 1000000 1000001 1000002 1000003 1000004 1000005 1000006 1000007 1000008 1000009 1000010 1000011 1000012 1000013 1000014 1000015 1000016 1000017 1000018 1000019 1000020 1000021 1000022 1000023 1000024 1000025 1000026"/>
    <InitialUnknown valueReference="20" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 25 26 27 28 29 30 31 32 33 34 35 36 37 38 1000000 1000001 1000002 1000003 1000004 1000005 1000006 1000007 1000008 1000009 1000010 1000011 1000012 1000013 1000014 1000015 1000016 1000017 1000018 1000019 1000020 1000021 1000022 1000023 1000024 1000025 1000026"/>
    <InitialUnknown valueReference="21" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 25 26 27 28 29 30 31 32 33 34 35 36 37 38 1000000 1000001 1000002 1000003 1000004 1000005 1000006 1000007 1000008 1000009 1000010 1000011 1000012 1000013 1000014 1000015 1000016 1000017 1000018 1000019 1000020 1000021 1000022 1000023 1000024 1000025 1000026"/>
    <InitialUnknown valueReference="22" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 25 26 27 28 29 30 31 32 33 34 35 36 37 38 1000000 1000001 1000002 1000003 1000004 1000005 1000006 1000007 1000008 1000009 1000010 1000011 1000012 1000013 1000014 1000015 1000016 1000017 1000018 1000019 1000020 1000021 1000022 1000023 1000024 1000025 1000026"/>
    <InitialUnknown valueReference="23" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 25 26 27 28 29 30 31 32 33 34 35 36 37 38 1000000 1000001 1000002 1000003 1000004 1000005 1000006 1000007 1000008 1000009 1000010 1000011 1000012 1000013 1000014 1000015 1000016 1000017 1000018 1000019 1000020 1000021 1000022 1000023 1000024 1000025 1000026"/>
    <InitialUnknown valueReference="24" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 25 26 27 28 29 30 31 32 33 34 35 36 37 38 1000000 1000001 1000002 1000003 1000004 1000005 1000006 1000007 1000008 1000009 1000010 1000011 1000012 1000013 1000014 1000015 1000016 1000017 1000018 1000019 1000020 1000021 1000022 1000023 1000024 1000025 1000026"/>
  </ModelStructure>
</fmiModelDescription>
