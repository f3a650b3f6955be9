<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Fmi2Conformance" instantiationToken="{4e6b3b52-8fa9-7b7d-5cd0-2328507af1fd}" description="Conformance model of the FMI 2.0 layer: first-order lag x' = -k x + u" author="vdcs_crash developers" version="1.0" generationTool="vdcs_crash 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Fmi2Conformance" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
    <Category name="logCalls" description="Every call of an fmi3 function, with its arguments"/>
    <Category name="logAll" description="Enables every category"/>
    <Category name="logModel" description="Messages of the lag model"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4000000" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="0" description="State of the lag" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="u" valueReference="1" description="Input, held constant over a step" causality="input" variability="continuous" unit="1" min="-1000000" max="1000000" start="1"/>
    <Float64 name="k" valueReference="2" description="Rate constant" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="1000000" start="2"/>
    <Float64 name="x0" valueReference="3" description="Initial state" causality="parameter" variability="fixed" initial="exact" unit="1" start="0"/>
    <Float64 name="gain" valueReference="4" description="Output gain, tunable between steps" causality="parameter" variability="tunable" initial="exact" unit="1" start="1"/>
    <Float64 name="y" valueReference="5" description="gain * x" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Int32 name="step_limit" valueReference="1000000" description="Steps after which do_step discards; 0 = never" causality="parameter" variability="fixed" initial="exact" min="0" max="1000000000" start="0"/>
    <Int32 name="step_count" valueReference="1000001" description="Number of completed steps" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="fault" valueReference="1000002" description="Fault injection for conformance tests: 0 none, 1 step returns an error, 2 step panics" causality="parameter" variability="tunable" initial="exact" min="0" max="2" start="0"/>
    <Boolean name="hold" valueReference="2000000" description="Freeze the state while true" causality="input" variability="discrete" start="false"/>
    <Boolean name="positive" valueReference="2000001" description="x &gt; 0" causality="output" variability="discrete" initial="calculated"/>
    <String name="label" valueReference="3000000" description="Free text, logged at initialization" causality="parameter" variability="fixed" initial="exact">
      <Start value="lag"/>
    </String>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0"/>
    <Output valueReference="5"/>
    <Output valueReference="1000001"/>
    <Output valueReference="2000001"/>
    <InitialUnknown valueReference="0"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="1000001"/>
    <InitialUnknown valueReference="2000001"/>
  </ModelStructure>
</fmiModelDescription>
