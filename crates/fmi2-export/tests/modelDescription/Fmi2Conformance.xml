<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Fmi2Conformance" guid="{11164460-67a0-08b7-bd4d-e3bb0d67ed66}" description="Conformance model of the FMI 2.0 layer: first-order lag x' = -k x + u" author="vdcs_crash developers" version="1.0" generationTool="vdcs_crash 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Fmi2Conformance" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always reported, whatever the settings)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always reported, whatever the settings)"/>
    <Category name="logCalls" description="Every call of an fmi2 function, with its arguments"/>
    <Category name="logAll" description="Enables every category"/>
    <Category name="logModel" description="Messages of the lag model"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" description="State of the lag" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="1" description="Input, held constant over a step" causality="input" variability="continuous">
      <Real unit="1" start="1" min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" description="Rate constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="2" min="1e-6" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="3" description="Initial state" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gain" valueReference="4" description="Output gain, tunable between steps" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="5" description="gain * x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="step_limit" valueReference="0" description="Steps after which do_step discards; 0 = never" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="step_count" valueReference="1" description="Number of completed steps" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="fault" valueReference="2" description="Fault injection for conformance tests: 0 none, 1 step returns an error, 2 step panics" causality="parameter" variability="tunable" initial="exact">
      <Integer start="0" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="hold" valueReference="0" description="Freeze the state while true" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="positive" valueReference="1" description="x &gt; 0" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="0" description="Free text, logged at initialization" causality="parameter" variability="fixed" initial="exact">
      <String start="lag"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="6"/>
      <Unknown index="8"/>
      <Unknown index="11"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="6"/>
      <Unknown index="8"/>
      <Unknown index="11"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
