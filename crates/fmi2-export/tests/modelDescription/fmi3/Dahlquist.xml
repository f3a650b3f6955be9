<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Dahlquist" instantiationToken="{900a2f86-99a7-482f-f7e0-50e5906f65b1}" description="This model implements the Dahlquist test equation" author="fmi2-export developers" version="1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Dahlquist" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logModel" description="Messages of the Dahlquist model"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4000000" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="0" description="the only state" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="der(x)" valueReference="1" description="its derivative -k x" causality="output" variability="continuous" initial="calculated" unit="1/s"/>
    <Float64 name="k" valueReference="2" description="rate constant" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" max="10" start="1"/>
    <Float64 name="x0" valueReference="3" description="initial state" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000000000" max="1000000000000" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="2 3"/>
    <InitialUnknown valueReference="1" dependencies="2 3"/>
  </ModelStructure>
</fmiModelDescription>
