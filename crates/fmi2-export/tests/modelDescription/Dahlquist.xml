<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Dahlquist" guid="{5c3c7a31-fd54-b796-fed4-bc07ec9275ee}" description="This model implements the Dahlquist test equation" author="fmi2-export developers" version="1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Dahlquist" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logModel" description="Messages of the Dahlquist model"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" description="the only state" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="1" description="its derivative -k x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" description="rate constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="3" description="initial state" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1" min="-1000000000000" max="1000000000000"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="3 4"/>
      <Unknown index="2" dependencies="3 4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
